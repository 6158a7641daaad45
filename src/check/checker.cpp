#include "check/checker.hpp"

#include <mpfr.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "roots/decide.hpp"
#include "verify/curve_certificate.hpp"
#include "model/curve_functions.hpp"
#include "roots/decide.hpp"
#include "map/map_route.hpp"
#include "derivation/check_derivation.hpp"
#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "proof/claim.hpp"
#include "proof/claim_limits.hpp"
#include "check/parts.hpp"
#include "check/reading.hpp"
#include "util/input.hpp"
#include "util/parallel.hpp"

namespace diskcert {
using namespace check_detail;

// The published values file of the check (never the certificate's own list); a file that cannot be
// read fails the published item.
std::vector<published_endpoint> check_detail::published_values_of(const check_options& opts) {
  try {
    return read_published(opts.published_file);
  } catch (const std::invalid_argument& x) {
    fail(check_item::published, std::string("the published values file: ") + x.what());
  }
}

// A certify certificate on its own compares the published values of the file for its region.
certify_expectation check_detail::bare_certify_expectation(const check_options& opts) {
  certify_expectation e;
  e.published = published_values_of(opts);
  return e;
}

namespace {

// ---- derivations -----------------------------------------------------------------------------

derivation_result check_derivation_doc(const json::value& d, const derivation_options* from_claim, int& items) {
  derivation_options o;
  if (from_claim) {
    o = *from_claim;
  } else {
    for (const auto& p : need_array(d, "points")) o.points.emplace_back(need_string(p, "a"), need_string(p, "b"));
    o.v_samples = static_cast<int>(need_integer(d, "v_samples"));
    o.precision_bits = static_cast<int>(need_integer(d, "precision_bits"));
    const auto t = need(d, "tolerance").as_number();
    if (!t) fail(check_item::format, "tolerance is not a number");
    o.tolerance = *t;
  }
  derivation_result r;
  try {
    r = check_derivation(o);
  } catch (const std::invalid_argument& e) {
    fail(check_item::format, std::string("derivation options: ") + e.what());
  }
  const json::array& rec = need_array(d, "checks");
  if (rec.size() != r.checks.size()) fail(check_item::derivation, "the derivation gives " + std::to_string(r.checks.size()) + " checks, the certificate " + std::to_string(rec.size()));
  for (size_t i = 0; i < rec.size(); ++i) {
    if (need_string(rec[i], "quantity") != r.checks[i].name || need_string(rec[i], "verdict") != check_outcome_text(r.checks[i].verdict))
      fail(check_item::derivation, "check '" + r.checks[i].name + "' does not give its recorded outcome");
    ++items;
  }
  // every other field is a projection of the recomputed result (a fixed sequence of operations at
  // the recorded points and precision, no search): it must be the recomputed one, but for provenance
  const json::value again = derivation_json(r);
  for (const auto& [key, v] : *again.as_object()) {
    if (key == "software" || key == "run" || key == "seconds" || key == "step_seconds") {
      provenance(d, key);
      continue;
    }
    if (need(d, key).dump(-1) != v.dump(-1)) fail(check_item::derivation, "the derivation's '" + key + "' differs from the recomputed one");
    need(d, key).mark_read();
  }
  return r;
}

// ---- documents -------------------------------------------------------------------------------

bool is_derivation_certificate(const json::value& c) { return c.has("checks") && c.has("v_samples"); }


// The certificate of a certify claim, rechecked against what the claim and the published values file
// expect (once per run for claims sharing it: the cache is keyed by its text and that expectation).
certify_result checked_certify(const json::value& cert, const claim& cl, const check_options& opts, int& items, bool& reused) {
  certify_expectation e;
  e.published = published_for(cl, published_values_of(opts));
  e.higher_order = cl.kind == claim_kind::end_stability;
  std::string key;
  if (opts.cache) {
    key = cert.dump(-1) + (*e.higher_order ? "|higher" : "");
    for (const auto& p : e.published) key += "|" + p.printed + "|" + p.source;
    if (const auto it = opts.cache->find(key); it != opts.cache->end()) {
      reused = true;
      cert.mark_read();  // the same text, rechecked in full with the same expectation earlier in this run
      return *it->second;
    }
  }
  auto rp = std::make_shared<const certify_result>(check_certify(cert, e, opts, items));
  // the claims' limits say the map route decides boxes above b = 20 only (proof/claim_limits.cpp)
  if (rp->map_boxes_from != map_boxes_from_default)
    fail(check_item::box, "the claim's certificate changes route at b = " + decimal_down(mp_real(rp->map_boxes_from), 6) + ", not at 20 as the claim's limits state");
  if (opts.cache) opts.cache->emplace(key, rp);
  return *rp;
}

// A plane claim's report carries its certificate without the box list, which is in the file it names:
// every field it shows must be that file's (rechecked in full).
// (The large-b chart's block likewise: every field but its own box_list.)
void same_as_box_list(const json::value& cert, const json::value& boxes) {
  for (const auto& [key, v] : *cert.as_object()) {
    if (key == "box_list_file") continue;
    const json::value* b = boxes.peek(key);
    if (key == "large_b" && b && b->as_object() && v.as_object()) {
      same_as_box_list(v, *b);
      v.mark_read();
      continue;
    }
    if (!b || b->dump(-1) != v.dump(-1)) fail(check_item::verdict, "the plane claim report's '" + key + "' is not its box list's");
    v.mark_read();
  }
}

// Everything a claim report states beside its certificate, derived from the claim and the verdict
// judged again: the name, statement, source, verdict, scope, reasons, checks and limits.
void check_claim_words(const json::value& doc, const claim& cl, const claim_verdict& v) {
  const auto same = [&](const char* key, const json::value& derived) {
    if (need(doc, key).dump(-1) != derived.dump(-1)) fail(check_item::verdict, std::string("the claim report's ") + key + " differs from the one derived from the claim and the rechecked certificate");
    need(doc, key).mark_read();
  };
  if (need_string(doc, "verdict") != claim_outcome_text(v.outcome))
    fail(check_item::verdict, std::string("the claim judged again is ") + claim_outcome_text(v.outcome) + ", the certificate says " + need_string(doc, "verdict"));
  json::array reasons, checks, limits;
  for (const auto& r : v.reasons) reasons.push_back(r);
  for (const auto& k : v.checks) checks.push_back(json::object{{"check", k.what}, {"result", k.result}});
  for (const auto& l : claim_limits(cl)) limits.push_back(json::object{{"kind", limit_kind_text(l.kind)}, {"text", l.text}});
  same("claim", cl.name);
  same("statement", claim_statement(cl));
  same("source", cl.source);
  same("verdict_scope", v.scope.empty() ? json::value(nullptr) : json::value(v.scope));
  same("reasons", reasons);
  same("checks", checks);
  same("does_not_prove", limits);
}

void check_claim_report(const json::value& doc, const check_options& opts, check_result& res) {
  int& items = res.items;
  bool& reused = res.reused;
  claim cl;
  try {
    cl = parse_claim_text(need_string(doc, "claim_text"), need_string(doc, "file"));
  } catch (const input_error& e) {
    fail(check_item::format, std::string("claim text: ") + e.what());
  }
  // the claim text against its file, where that file can be read from here (a report checked beside
  // its claims, as the README's main job does); elsewhere the report rests on its own copy of the text
  if (const std::optional<std::string> t = try_read_text_file(cl.file); t && *t != cl.text)
    fail(check_item::verdict, "the claim text is not that of " + cl.file);
  const json::value& cert = need(doc, "certificate");
  claim_verdict v;
  if (cl.kind == claim_kind::plane) {
    // the box list, from its own file, read as strictly as a plane certificate (check_plane.cpp)
    res.box_list_file = need_string(cert, "box_list_file");
    const json::value list = read_box_list_file(cert, opts);
    v = judge_plane(cl, check_plane(list, opts, items));
    refuse_unread(list, res.box_list_file + ": ");
    same_as_box_list(cert, list);
  } else if (cl.is_derivation()) {
    if (!is_derivation_certificate(cert)) fail(check_item::format, "a derivation claim needs a derivation certificate");
    v = judge_derivation(cl, check_derivation_doc(cert, &cl.derivation, items));
  } else {
    if (kind_of(cert) != certificate_kind::certify) fail(check_item::format, "a " + std::string(claim_kind_text(cl.kind)) + " claim needs a certify certificate");
    const certify_result r = checked_certify(cert, cl, opts, items, reused);
    if (r.region != cl.region || r.whole_curve != !cl.range_lo.empty() || (r.whole_curve && (r.range_lo != cl.range_lo || r.range_hi != cl.range_hi)) ||
        r.width != cl.width || r.witnesses != cl.witnesses)
      fail(check_item::verdict, "the certificate is not the one the claim asks for (region, range, width or witness)");
    v = judge(cl, r);
  }
  check_claim_words(doc, cl, v);
  res.claim = cl.name;
  res.verdict = claim_outcome_text(v.outcome);
  ++items;
}

}  // namespace

certificate_kind check_detail::kind_of(const json::value& doc) {
  if (doc.has("claim_text")) return certificate_kind::claim_report;
  if (is_derivation_certificate(doc)) return certificate_kind::derivation;
  if (doc.has("endpoints") && doc.has("region")) return certificate_kind::certify;
  if (is_diagram_certificate(doc)) return certificate_kind::diagram;
  if (is_plane_certificate(doc)) return certificate_kind::plane;
  if (is_dashed_certificate(doc)) return certificate_kind::dashed;
  if (is_regions_certificate(doc)) return certificate_kind::regions;
  if (is_physical_certificate(doc)) return certificate_kind::physical;
  if (is_evaluation_certificate(doc)) return certificate_kind::evaluation;
  return certificate_kind::none;
}

// The kinds whose every field the checker reads (refuse_unread): every kind it knows.
bool check_detail::reads_strictly(certificate_kind k) {
  switch (k) {
    case certificate_kind::none: return false;
    default: return true;
  }
}

void check_detail::refuse_unread(const json::value& doc, const std::string& where) {
  if (const auto u = json::first_unread(doc))
    fail(check_item::unchecked_field, "'" + where + *u + "' is neither rechecked nor derived by the checker (nothing in a certificate is taken on trust)");
}

const char* check_item_text(check_item i) {
  switch (i) {
    case check_item::none: return "every item holds";
    case check_item::not_a_certificate: return "not a certificate";
    case check_item::format: return "format";
    case check_item::unchecked_field: return "unchecked field";
    case check_item::region: return "region";
    case check_item::zero_decimal: return "zero: decimal ends";
    case check_item::zero_precision: return "zero: precision";
    case check_item::zero_existence: return "zero: existence";
    case check_item::zero_uniqueness: return "zero: uniqueness";
    case check_item::zero_width: return "zero: width";
    case check_item::range: return "range";
    case check_item::box: return "box";
    case check_item::cover: return "cover";
    case check_item::range_state: return "state at the range's ends";
    case check_item::tail: return "small-b tail";
    case check_item::large_tail: return "large-b tail";
    case check_item::structure: return "sections";
    case check_item::published: return "published value";
    case check_item::derivation: return "derivation";
    case check_item::enclosure: return "enclosure";
    case check_item::chain_box: return "diagram box";
    case check_item::chain_cover: return "diagram chain";
    case check_item::plane_box: return "plane box";
    case check_item::plane_cover: return "plane cover";
    case check_item::dashed_box: return "dashed box";
    case check_item::dashed_special: return "dashed special point";
    case check_item::derived: return "derived value";
    case check_item::verdict: return "verdict";
  }
  return "";
}

check_result check_document(const json::value& doc, const check_options& opts) {
  check_result res;
  try {
    if (!doc.as_object()) fail(check_item::not_a_certificate, "not a JSON object");
    const certificate_kind kind = kind_of(doc);
    switch (kind) {
      case certificate_kind::claim_report: check_claim_report(doc, opts, res); break;
      case certificate_kind::derivation: check_derivation_doc(doc, nullptr, res.items); break;
      case certificate_kind::certify: check_certify(doc, bare_certify_expectation(opts), opts, res.items); break;
      case certificate_kind::diagram: check_diagram(doc, opts, res.items); break;
      case certificate_kind::plane: check_plane(doc, opts, res.items); break;
      case certificate_kind::dashed: check_dashed(doc, opts, res.items); break;
      case certificate_kind::regions: check_regions(doc, opts, res.items); break;
      case certificate_kind::physical: check_physical(doc, res.items); break;
      case certificate_kind::evaluation: check_evaluation(doc, res.items); break;
      case certificate_kind::none:
        fail(check_item::not_a_certificate, "not a certificate diskcert writes (a claim report, certify, derive, eval, physical, diagram, plane, dashed or regions JSON)");
    }
    if (reads_strictly(kind)) refuse_unread(doc, "");
  } catch (const failure& f) {
    res.failed = f.item;
    res.detail = f.detail;
  }
  return res;
}

check_result check_index(const json::value& index, const std::map<std::string, check_result>& reports, const std::vector<std::string>& files) {
  check_result res;
  try {
    std::map<std::string, int> listed;
    std::set<std::string> box_lists;
    for (const auto& e : need_array(index, "claims")) {
      const std::string cert = need_string(e, "certificate");
      const auto it = reports.find(cert);
      if (it == reports.end() || it->second.claim.empty()) fail(check_item::verdict, "index.json lists " + cert + ", which is not a rechecked claim report of this folder");
      const check_result& r = it->second;
      if (need_string(e, "claim") != r.claim || need_string(e, "verdict") != r.verdict || need_string(e, "report") != r.claim + ".md")
        fail(check_item::verdict, "index.json's entry for " + cert + " is not its rechecked claim and verdict");
      if (++listed[cert] > 1) fail(check_item::verdict, "index.json lists " + cert + " twice");
      if (!r.box_list_file.empty()) box_lists.insert(r.box_list_file);
      ++res.items;
    }
    for (const auto& [file, r] : reports)
      if (!r.claim.empty() && !listed.count(file)) fail(check_item::verdict, "index.json does not list the claim report " + file);
    for (const auto& f : files)
      if (f.size() > 11 && f.ends_with(".boxes.json") && !box_lists.count(f)) fail(check_item::unchecked_field, f + " is the box list of no claim report in this folder");
    provenance(index, "software");
    provenance(index, "run");
    refuse_unread(index, "index.json: ");
  } catch (const failure& f) {
    res.failed = f.item;
    res.detail = f.detail;
  }
  return res;
}

check_result check_file(const std::string& path, const check_options& opts) {
  const std::optional<std::string> text = try_read_text_file(path);
  if (!text) throw std::invalid_argument("cannot read " + path);
  check_options o = opts;
  o.directory = std::filesystem::path(path).parent_path().string();
  if (o.directory.empty()) o.directory = ".";
  return check_document(json::parse(*text), o);
}

}  // namespace diskcert
