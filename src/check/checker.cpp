#include "check/checker.hpp"

#include <mpfr.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "certify/branch_and_bound.hpp"
#include "certify/certify.hpp"
#include "certify/curve_functions.hpp"
#include "certify/root_refine.hpp"
#include "map/map_route.hpp"
#include "derivation/check_derivation.hpp"
#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "proof/claim.hpp"
#include "check/parts.hpp"
#include "check/reading.hpp"
#include "util/input.hpp"
#include "util/parallel.hpp"

namespace diskcert {

namespace {

using namespace check_detail;

// Significant digits of a decimal written by format_lower/format_upper ("1.2345e+00": 5).
int significant_digits(const std::string& dec) {
  int n = 0;
  for (char c : dec) {
    if (c == 'e' || c == 'E') break;
    if (c >= '0' && c <= '9') ++n;
  }
  return n;
}

curve_fn function_of(const std::string& formula) {
  for (curve_fn k : {curve_fn::left, curve_fn::right, curve_fn::delta})
    if (formula == curve_fn_formula(k)) return k;
  fail(check_item::format, "unknown curve function '" + formula + "'");
}

// ---- zeros -----------------------------------------------------------------------------------

// One bracket: decimal ends, representability, existence, uniqueness, width.
// The map route's witness of one bracket, recomputed at the recorded precision: the recorded values
// must contain the recomputed ones and the sign change must be the recomputed one.
route_witness check_map_witness(int l, curve_fn kind, const mp_real& lo, const mp_real& hi, const json::value& m, const std::string& name, int& items) {
  route_witness w;
  w.precision_bits = static_cast<int>(need_integer(m, "precision_bits"));
  w.sign_change = need_bool(m, "sign_change");
  if (w.precision_bits < 2 || w.precision_bits > 1 << 16 || mpfr_min_prec(lo.get()) > w.precision_bits || mpfr_min_prec(hi.get()) > w.precision_bits)
    fail(check_item::zero_precision, name + ": the map witness's precision cannot hold the exact ends");
  const route_witness again = map_witness(l, kind, lo, hi, w.precision_bits, w.precision_bits);
  if (again.sign_change != w.sign_change)
    fail(check_item::zero_existence, name + ": the map route's sign change computed again is " + (again.sign_change ? "certified" : "not certified"));
  if (!again.at_lo || !again.at_hi || !recorded_contains(need(m, "value_at_lo"), *again.at_lo) || !recorded_contains(need(m, "value_at_hi"), *again.at_hi))
    fail(check_item::enclosure, name + ": a recorded map-route value does not contain the recomputed one");
  ++items;
  return w;
}

certified_root check_zero(int l, const json::value& z, double width, witness wit, int& items) {
  certified_root cr;
  cr.kind = function_of(need_string(z, "function"));
  const std::string name = std::string(curve_fn_name(cr.kind)) + " zero";
  const json::value& ex = need(z, "b_exact");
  cr.lo = exact_of(need_string(ex, "lo"), name + " b_exact.lo");
  cr.hi = exact_of(need_string(ex, "hi"), name + " b_exact.hi");
  if (!(cr.lo < cr.hi)) fail(check_item::zero_decimal, name + ": b_exact.lo is not below b_exact.hi");
  const json::value& dec = need(z, "b");
  const std::string dlo = need_string(dec, "lo"), dhi = need_string(dec, "hi");
  if (dlo != decimal_down(cr.lo, significant_digits(dlo)) || dhi != decimal_up(cr.hi, significant_digits(dhi)))
    fail(check_item::zero_decimal, name + " near " + dlo + ": the decimal ends are not the exact ends rounded outward");
  ++items;
  cr.exists = need_bool(z, "exists");
  cr.unique = need_bool(z, "unique");
  const json::value& proof = need(z, "proof");
  cr.precision_bits = static_cast<int>(need_integer(proof, "precision_bits"));
  if (const json::value* m = z.find("map_witness")) cr.map = check_map_witness(l, cr.kind, cr.lo, cr.hi, *m, name, items);
  if (const json::value* h = z.find("higher_order")) {  // the sixth-order test, computed again over the bracket
    const higher_order_result again = higher_order_at_end(l, cr.lo, cr.hi, cr.precision_bits);
    if (need_string(*h, "verdict") != stability_text(again.verdict))
      fail(check_item::verdict, name + ": the sixth-order verdict computed again is '" + std::string(stability_text(again.verdict)) + "'");
    const json::value& v = need(*h, "value");
    if (!v.is_null() && (!again.value || !recorded_contains(v, *again.value)))
      fail(check_item::enclosure, name + ": the recorded Delta6 does not contain the recomputed one");
    cr.higher_order = again;  // what a claim on this end is judged on again
    ++items;
  }
  if (needs_map(wit) && cr.exists && !(cr.map && cr.map->sign_change))
    fail(check_item::zero_existence, name + ": the witness '" + witness_text(wit) + "' needs the map route's sign change, which is not recorded");
  if (!cr.exists || !needs_paper(wit)) return cr;  // nothing (more) is claimed for this bracket
  if (cr.precision_bits < 2 || cr.precision_bits > 1 << 16 || mpfr_min_prec(cr.lo.get()) > cr.precision_bits ||
      mpfr_min_prec(cr.hi.get()) > cr.precision_bits)
    fail(check_item::zero_precision, name + " near " + dlo + ": the exact ends are not representable at the recorded " +
                                         std::to_string(cr.precision_bits) + " bits");
  {
    precision_guard g(cr.precision_bits);
    const curve_root_function<imp> f{l, cr.kind};
    const int s_lo = certain_sign(f.value(imp(cr.lo))), s_hi = certain_sign(f.value(imp(cr.hi)));
    if (s_lo == 0 || s_hi == 0 || s_lo == s_hi)
      fail(check_item::zero_existence, name + " near " + dlo + ": no certified sign change of " + curve_fn_formula(cr.kind) + " at the exact ends at " +
                                           std::to_string(cr.precision_bits) + " bits");
  }
  ++items;
  if (cr.unique) {
    const idouble box(mpfr_get_d(cr.lo.get(), MPFR_RNDD), mpfr_get_d(cr.hi.get(), MPFR_RNDU));
    idouble der(0);
    if (!prove_unique_zero(curve_root_function<idouble>{l, cr.kind}, box, der))
      fail(check_item::zero_uniqueness, name + " near " + dlo + ": the derivative over the bracket does not exclude 0");
    ++items;
    if (!width_at_most(cr.lo, cr.hi, width)) fail(check_item::zero_width, name + " near " + dlo + ": the bracket is wider than the recorded width");
    ++items;
  }
  return cr;
}

// ---- boxes of a whole curve ------------------------------------------------------------------

struct box_record {
  mp_real lo, hi;
  int bits = 53;
  box_route route = box_route::paper;
  std::array<box_sign, 3> sign{};
};

box_record read_box(const json::value& b) {
  box_record r;
  const json::value& e = need(b, "b");
  r.lo = exact_of(need_string(e, "lo"), "box end");
  r.hi = exact_of(need_string(e, "hi"), "box end");
  const std::string arith = need_string(b, "arithmetic");
  if (arith == "53 bits") r.bits = 53;
  else if (arith == "128 bits") r.bits = 128;
  else if (arith == "256 bits") r.bits = 256;
  else fail(check_item::format, "box arithmetic '" + arith + "'");
  const std::string route = need_string(b, "route");
  if (route == box_route_text(box_route::paper)) r.route = box_route::paper;
  else if (route == box_route_text(box_route::map)) r.route = box_route::map;
  else fail(check_item::format, "box route '" + route + "' (paper or map)");
  const json::array& fns = need_array(b, "functions");
  if (fns.size() != 3) fail(check_item::format, "a box needs three functions");
  for (size_t k = 0; k < 3; ++k) {
    if (need_string(fns[k], "function") != curve_fn_formula(static_cast<curve_fn>(k))) fail(check_item::format, "box functions out of order");
    const json::value& s = need(fns[k], "sign");
    if (const auto i = s.as_integer(); i && (*i == 1 || *i == -1)) r.sign[k] = static_cast<box_sign>(*i);
    else if (s.as_string() && *s.as_string() == "one simple zero") r.sign[k] = box_sign::one_simple_zero;
    else fail(check_item::format, "box sign must be 1, -1 or \"one simple zero\"");
  }
  return r;
}

template <class I, class F>
bool box_gives(const F& f, const box_record& r) {
  const I B(interval_traits<I>::from_mpfr(r.lo.get(), MPFR_RNDN), interval_traits<I>::from_mpfr(r.hi.get(), MPFR_RNDN));
  for (int form = 0; form < f.forms(); ++form) {
    box_failure why = box_failure::none;
    int comp = -1;
    const auto p = decide_box(f, B, form, why, comp);
    if (p && p->sign == r.sign) return true;
  }
  return false;
}

// The box evaluated again by the route that decided it.
template <class I>
bool box_gives(int l, const box_record& r) {
  if (r.route == box_route::map) return box_gives<I>(map_curve_box_functions<I>{l}, r);
  return box_gives<I>(curve_box_functions<I>(l, 24), r);
}

// Every decided box again, in its arithmetic; they and the undecided ones must tile the exact range.
void check_boxes(int l, const json::value& c, certify_result& r, const check_options& opts, int& items) {
  const json::array& list = need_array(need(c, "boxes"), "list");
  std::vector<box_record> boxes;
  for (const auto& b : list) boxes.push_back(read_box(b));
  for (const auto& b : boxes)  // the box evaluated must be exactly the recorded one
    if (mpfr_min_prec(b.lo.get()) > b.bits || mpfr_min_prec(b.hi.get()) > b.bits || !(b.lo < b.hi))
      fail(check_item::box, "a box end is not representable in the box's recorded arithmetic (" + std::to_string(b.bits) + " bits)");
  std::vector<char> good(boxes.size(), 0);
  parallel_for(boxes.size(), opts.threads, [&](size_t i) {
    const box_record& b = boxes[i];
    try {
      if (b.bits == 53) good[i] = box_gives<idouble>(l, b);
      else { precision_guard g(b.bits); good[i] = box_gives<imp>(l, b); }
    } catch (const std::exception&) {
      good[i] = 0;
    }
  });
  for (size_t i = 0; i < boxes.size(); ++i)
    if (!good[i])
      fail(check_item::box, "the box [" + decimal_down(boxes[i].lo, 17) + ", " + decimal_up(boxes[i].hi, 17) + "] does not give its recorded signs in " +
                                std::to_string(boxes[i].bits) + " bits");
  items += static_cast<int>(boxes.size());
  for (const auto& b : boxes) {
    decided_box d;
    d.b_lo = b.lo;
    d.b_hi = b.hi;
    r.decided.push_back(d);
  }
  for (const auto& u : need_array(c, "undecided")) {
    const json::value& e = need(u, "b_exact");
    r.undecided.push_back({exact_of(need_string(e, "lo"), "undecided box end"), exact_of(need_string(e, "hi"), "undecided box end"), "", "", ""});
  }
  r.boxes = static_cast<int>(boxes.size());
  r.cover = cover_of(r);
  if (!r.cover.ok()) fail(check_item::cover, std::string("the boxes do not tile the range: ") + cover_status_text(r.cover.status) + " (box " + std::to_string(r.cover.index) + ")");
  ++items;
}

// The small-b tail: its Taylor form on (0, b1] computed again (from the exact value -2, whatever the
// file says), with the recorded status.
small_b_tail check_tail(int l, const json::value& t, const certify_result& r, int& items) {
  const mp_real b1 = exact_of(need_string(t, "b1_exact"), "small_b_tail.b1_exact");
  const double b1d = mpfr_get_d(b1.get(), MPFR_RNDN);
  if (!(r.range_lo_exact == mp_real(0.0)) || mpfr_cmp_d(b1.get(), b1d) != 0 || !(b1d > 0) || !(b1 <= r.range_hi_exact))
    fail(check_item::tail, "the tail (0, b1] does not start the range, or b1 is not a double inside it");
  const small_b_tail again = small_b_tail_on(l, b1d);
  if (need_string(t, "status") != tail_status_text(again.status))
    fail(check_item::tail, std::string("the small-b tail recomputes to '") + tail_status_text(again.status) + "', the certificate says '" + need_string(t, "status") + "'");
  ++items;
  return again;
}

void check_range(int l, const json::value& c, certify_result& r, int& items) {
  const json::value& range = need(c, "range");
  r.range_lo = need_string(range, "lo");
  r.range_hi = need_string(range, "hi");
  const json::value& ex = need(c, "range_exact");
  r.range_lo_exact = exact_of(need_string(ex, "lo"), "range_exact.lo");
  r.range_hi_exact = exact_of(need_string(ex, "hi"), "range_exact.hi");
  precision_guard g(256);
  const imp lo = parse_interval<imp>(r.range_lo), hi = parse_interval<imp>(r.range_hi);
  if (!(r.range_lo_exact <= lo.lower() && hi.upper() <= r.range_hi_exact && r.range_lo_exact < r.range_hi_exact))
    fail(check_item::range, "the exact range does not contain the decimal range [" + r.range_lo + ", " + r.range_hi + "]");
  ++items;
  if (const json::value* t = c.find("small_b_tail")) r.tail = check_tail(l, *t, r, items);
  r.at_range_lo = motion_at_range_lo(r);
  r.at_range_hi = motion_at(l, r.range_hi_exact);
  if (need_string(c, "state_at_range_lo") != range_end_state_text(r.at_range_lo) || need_string(c, "state_at_range_hi") != range_end_state_text(r.at_range_hi))
    fail(check_item::range_state, "the motion at an end of the range is not the recorded one");
  ++items;
}

// The recorded sections against those read off the zeros again.
void check_sections(const json::value& c, const certify_result& r, int& items) {
  const json::array& rec = need_array(c, "sections");
  if (rec.size() != r.sections.size()) fail(check_item::structure, "the zeros give " + std::to_string(r.sections.size()) + " sections, the certificate " + std::to_string(rec.size()));
  for (size_t i = 0; i < rec.size(); ++i)
    if (need_bool(rec[i], "cut_by_range_start") != !r.sections[i].left || need_bool(rec[i], "cut_by_range_end") != !r.sections[i].right)
      fail(check_item::structure, "section " + std::to_string(i) + " is cut differently");
  if (need_bool(c, "whole_curve_certified") != r.whole_curve_certified) fail(check_item::structure, "whole_curve_certified differs from what the boxes and zeros prove");
  ++items;
}

std::optional<bool> opt_bool(const json::value& v) { return v.is_null() ? std::nullopt : v.as_bool(); }

// Every published comparison again, from the exact brackets.
void check_published(const json::value& c, certify_result& r, int& items) {
  for (const auto& e : need_array(c, "published_checks")) {
    const std::string side = need_string(e, "side");
    if (side != "left" && side != "right") fail(check_item::format, "published side '" + side + "'");
    published_endpoint p{r.region, side == "left" ? curve_fn::left : curve_fn::right, need_string(e, "printed"), need_string(e, "source")};
    if (!is_decimal_literal(p.printed)) fail(check_item::published, "published value '" + p.printed + "' is not a decimal");
    const published_check pc = compare_published(p, r);
    const json::value& end = need(e, "endpoint_b_exact");
    const bool same_root = end.is_null() ? !pc.root
                                         : (pc.root && r.roots[*pc.root].lo == exact_of(need_string(end, "lo"), "endpoint") &&
                                            r.roots[*pc.root].hi == exact_of(need_string(end, "hi"), "endpoint"));
    const json::value& rounded = need(e, "correctly_rounded");
    const bool same = same_root && opt_bool(need(e, "published_correctly_rounded")) == pc.published_correctly_rounded &&
                      opt_bool(need(e, "published_inside_section")) == pc.inside_section &&
                      (rounded.is_null() ? !pc.correctly_rounded : (pc.correctly_rounded && rounded.as_string() && *rounded.as_string() == *pc.correctly_rounded));
    if (!same) fail(check_item::published, "the comparison of the published " + p.printed + " with its certified end differs when recomputed");
    r.published.push_back(pc);
    ++items;
  }
  // each endpoint's own "published" field is one of those comparisons, with its own end
  for (const auto& e : need_array(c, "endpoints")) {
    const json::value& printed = need(e, "published");
    if (printed.is_null()) continue;
    const mp_real lo = exact_of(need_string(need(e, "b_exact"), "lo"), "endpoint");
    const bool listed = printed.as_string() && std::any_of(r.published.begin(), r.published.end(), [&](const published_check& pc) {
                          return pc.pub.printed == *printed.as_string() && pc.root && r.roots[*pc.root].lo == lo;
                        });
    if (!listed) fail(check_item::published, "an endpoint's published value is not among the recomputed comparisons");
  }
}

}  // namespace

certify_result check_detail::check_certify(const json::value& c, const check_options& opts, int& items) {
  certify_result r;
  const long long l = need_integer(c, "region");
  if (l < 1 || l > max_region || need_integer(c, "n") != 2 * l - 1) fail(check_item::region, "region " + std::to_string(l) + " with n " + std::to_string(need_integer(c, "n")));
  r.region = static_cast<int>(l);
  r.n = static_cast<int>(2 * l - 1);
  ++items;
  r.whole_curve = need_bool(c, "whole_curve_checked");
  r.width = mpfr_get_d(exact_of(need_string(c, "width_exact"), "width_exact").get(), MPFR_RNDN);
  const json::value* wit = c.find("witness");
  const std::string wtext = wit ? need_string(c, "witness") : "paper";
  const auto w = witness_of(wtext);
  if (!w) fail(check_item::format, "unknown witness '" + wtext + "'");
  r.witnesses = *w;
  for (const char* key : {"endpoints", "delta_zero"})
    for (const auto& z : need_array(c, key)) r.roots.push_back(check_zero(r.region, z, r.width, r.witnesses, items));
  std::sort(r.roots.begin(), r.roots.end(), [](const certified_root& x, const certified_root& y) { return x.lo < y.lo; });
  if (r.whole_curve) {
    check_range(r.region, c, r, items);
    check_boxes(r.region, c, r, opts, items);
  }
  const std::string note = pair_sections(r, r.whole_curve);
  if (r.whole_curve) r.whole_curve_certified = r.undecided.empty() && r.cover.ok() && note.empty();
  r.structure_note = note;
  check_sections(c, r, items);
  check_published(c, r, items);
  return r;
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
  return r;
}

// ---- documents -------------------------------------------------------------------------------

bool is_derivation_certificate(const json::value& c) { return c.has("checks") && c.has("v_samples"); }

void check_claim_report(const json::value& doc, const check_options& opts, int& items, bool& reused) {
  claim cl;
  try {
    cl = parse_claim_text(need_string(doc, "claim_text"), need_string(doc, "file"));
  } catch (const input_error& e) {
    fail(check_item::format, std::string("claim text: ") + e.what());
  }
  const json::value& cert = need(doc, "certificate");
  claim_verdict v;
  if (cl.kind == claim_kind::plane) {
    // -- the box list, from its own file, read as strictly as a plane certificate (check_plane.cpp)
    const json::value list = read_box_list_file(cert, opts);
    v = judge_plane(cl, check_plane(list, opts, items));
    if (reads_strictly(certificate_kind::plane)) refuse_unread(list, need_string(cert, "box_list_file") + ": ");
    // --
  } else if (cl.is_derivation()) {
    if (!is_derivation_certificate(cert)) fail(check_item::format, "a derivation claim needs a derivation certificate");
    v = judge_derivation(cl, check_derivation_doc(cert, &cl.derivation, items));
  } else {
    std::shared_ptr<const certify_result> rp;
    const std::string key = opts.cache ? cert.dump(-1) : "";
    if (opts.cache && opts.cache->count(key)) {
      rp = opts.cache->at(key);
      reused = true;
    } else {
      rp = std::make_shared<const certify_result>(check_certify(cert, opts, items));
      if (opts.cache) opts.cache->emplace(key, rp);
    }
    const certify_result& r = *rp;
    if (r.region != cl.region || r.whole_curve != !cl.range_lo.empty() || (r.whole_curve && (r.range_lo != cl.range_lo || r.range_hi != cl.range_hi)))
      fail(check_item::verdict, "the certificate is not the one the claim asks for (region or range)");
    v = judge(cl, r);
  }
  if (need_string(doc, "verdict") != claim_outcome_text(v.outcome))
    fail(check_item::verdict, std::string("the claim judged again is ") + claim_outcome_text(v.outcome) + ", the certificate says " + need_string(doc, "verdict"));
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
  if (is_physical_certificate(doc)) return certificate_kind::physical;
  if (is_evaluation_certificate(doc)) return certificate_kind::evaluation;
  return certificate_kind::none;
}

// The kinds whose every field the checker reads (refuse_unread); the others are rechecked item by item.
bool check_detail::reads_strictly(certificate_kind k) {
  switch (k) {
    case certificate_kind::evaluation:
    case certificate_kind::physical:
    case certificate_kind::dashed:
    case certificate_kind::diagram:
    case certificate_kind::plane: return true;
    default: return false;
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
      case certificate_kind::claim_report: check_claim_report(doc, opts, res.items, res.reused); break;
      case certificate_kind::derivation: check_derivation_doc(doc, nullptr, res.items); break;
      case certificate_kind::certify: check_certify(doc, opts, res.items); break;
      case certificate_kind::diagram: check_diagram(doc, opts, res.items); break;
      case certificate_kind::plane: check_plane(doc, opts, res.items); break;
      case certificate_kind::dashed: check_dashed(doc, opts, res.items); break;
      case certificate_kind::physical: check_physical(doc, res.items); break;
      case certificate_kind::evaluation: check_evaluation(doc, res.items); break;
      case certificate_kind::none:
        fail(check_item::not_a_certificate, "not a certificate diskcert writes (a claim report, certify, derive, eval, physical, diagram, plane or dashed JSON)");
    }
    if (reads_strictly(kind)) refuse_unread(doc, "");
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
