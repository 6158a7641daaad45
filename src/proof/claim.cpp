#include "proof/claim.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "records/plane_record.hpp"
#include "util/input.hpp"
#include "util/enum_text.hpp"

namespace diskcert {

namespace {

std::optional<claim_kind> claim_kind_of(const std::string& s) {
  for (claim_kind k : {claim_kind::endpoint, claim_kind::section, claim_kind::delta_zero_inside_section, claim_kind::end_stability, claim_kind::plane,
                       claim_kind::perturbed_hamiltonian, claim_kind::series_3_4})
    if (s == claim_kind_text(k)) return k;
  return std::nullopt;
}

}  // namespace

const char* claim_kind_text(claim_kind k) {
  switch (k) {
    case claim_kind::endpoint: return "endpoint";
    case claim_kind::section: return "section";
    case claim_kind::delta_zero_inside_section: return "delta_zero_inside_section";
    case claim_kind::end_stability: return "end_stability";
    case claim_kind::plane: return "plane";
    case claim_kind::perturbed_hamiltonian: return "perturbed_hamiltonian";
    case claim_kind::series_3_4: return "series_3_4";
  }
  return "";
}

const char* claim_outcome_text(claim_outcome o) {
  switch (o) {
    case claim_outcome::certified: return "certified";
    case claim_outcome::refuted: return "refuted";
    case claim_outcome::undecided: return "undecided";
  }
  return "";
}

std::optional<claim_outcome> claim_outcome_of(std::string_view t) {
  return enum_of_text(t, std::array{claim_outcome::certified, claim_outcome::refuted, claim_outcome::undecided}, claim_outcome_text);
}

claim parse_claim(const std::string& path) {
  const std::optional<std::string> text = try_read_text_file(path);
  if (!text) throw input_error("cannot read " + path);
  return parse_claim_text(*text, path);
}

claim parse_claim_text(const std::string& text, const std::string& file) {
  std::istringstream f(text);
  claim c;
  c.file = file;
  c.name = std::filesystem::path(file).stem().string();
  c.text = text;
  std::string line;
  int no = 0;
  std::map<std::string, int> seen;
  bool have_kind = false;
  const auto bad = [&](const std::string& why) { return input_error(file + ":" + std::to_string(no) + ": " + why); };
  while (std::getline(f, line)) {
    ++no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) throw bad("expected 'key: value'");
    std::string key = line.substr(0, colon), val = line.substr(colon + 1);
    const auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    key = trim(key);
    val = trim(val);
    if (seen[key]++) throw bad("key '" + key + "' given twice");
    std::istringstream vs(val);
    std::vector<std::string> words;
    for (std::string w; vs >> w;) words.push_back(w);
    if (key == "claim") {
      const auto k = claim_kind_of(val);
      if (!k) throw bad("claim must be endpoint, section, delta_zero_inside_section, end_stability, plane, perturbed_hamiltonian or series_3_4");
      c.kind = *k;
      have_kind = true;
    } else if (key == "region") {
      try { c.region = static_cast<int>(parse_integer(val, 1, max_region, "region")); } catch (const input_error& e) { throw bad(e.what()); }
    } else if (key == "side") {
      const std::optional<curve_fn> side = curve_side_of(val);
      if (!side) throw bad("side must be left or right");
      c.side = *side;
    } else if (key == "published") {
      for (const auto& w : words)
        if (!is_printed_value(w)) throw bad("published value '" + w + "' is not a plain decimal as printed (digits, one point, digits: no sign, exponent or leading zero)");
      c.published = words;
    } else if (key == "range") {
      if (words.size() != 2) throw bad("range must be two decimals LO HI");
      try { std::tie(c.range_lo, c.range_hi) = parse_b_range(words[0], words[1], "range", 1e300, true, true); } catch (const input_error& e) { throw bad(e.what()); }
    } else if (key == "width") {
      try { c.width = parse_decimal(val, 1e-300, 1, "width"); } catch (const input_error& e) { throw bad(e.what()); }
    } else if (key == "verdict") {
      c.verdict = enum_of_text(val, std::array{stability::stable, stability::unstable}, stability_text);
      if (!c.verdict) throw bad("verdict must be stable or unstable");
    } else if (key == "eta" || key == "b_min" || key == "b_max") {
      if (!(key == "b_max" && is_infinite_end(val)))
        try { parse_decimal(val, key == "eta" ? 0x1p-40 : 1e-12, key == "eta" ? 0.5 : 1e6, key); } catch (const input_error& e) { throw bad(e.what()); }
      (key == "eta" ? c.eta : key == "b_min" ? c.b_min : c.b_max) = val;
    } else if (key == "source") {
      c.source = val;
    } else if (key == "witness") {
      const auto w = witness_of(val);
      if (!w) throw bad("witness must be paper, map or both");
      c.witnesses = *w;
    } else if (key == "points") {
      try { c.derivation.points = parse_derivation_points(val); } catch (const std::invalid_argument& e) { throw bad(e.what()); }
    } else if (key == "v_samples") {
      try { c.derivation.v_samples = static_cast<int>(parse_integer(val, 1, 4096, "v_samples")); } catch (const input_error& e) { throw bad(e.what()); }
    } else if (key == "precision") {
      try { c.derivation.precision_bits = static_cast<int>(parse_integer(val, 53, 4096, "precision")); } catch (const input_error& e) { throw bad(e.what()); }
    } else if (key == "tolerance") {
      try { c.derivation.tolerance = parse_decimal(val, 0, 1, "tolerance"); } catch (const input_error& e) { throw bad(e.what()); }
    } else {
      throw bad("unknown key '" + key + "'");
    }
  }
  no = 0;
  if (!have_kind) throw bad("missing 'claim:'");
  if (c.is_derivation()) {
    const std::string kind = claim_kind_text(c.kind);
    if (c.derivation.points.empty()) throw bad("a " + kind + " claim needs 'points:'");
    if (c.region != 0 || !c.range_lo.empty() || !c.published.empty() || seen.count("side") || seen.count("witness"))
      throw bad("a " + kind + " claim takes no region, range, published, side or witness");
    return c;
  }
  for (const char* k : {"points", "v_samples", "precision", "tolerance"})
    if (seen.count(k)) throw bad(std::string("'") + k + ":' belongs to the derivation claims only");
  if (c.region == 0) throw bad("missing 'region:'");
  if (c.kind == claim_kind::endpoint && (!seen.count("side") || c.published.size() != 1)) throw bad("an endpoint claim needs 'side:' and one 'published:' value");
  if (c.kind == claim_kind::end_stability && (!seen.count("side") || c.published.size() != 1 || !c.verdict || !c.range_lo.empty()))
    throw bad("an end_stability claim needs 'side:', one 'published:' value and 'verdict:', and takes no range");
  if (c.kind != claim_kind::end_stability && seen.count("verdict")) throw bad("'verdict:' belongs to end_stability claims only");
  const bool plane_keys = seen.count("eta") || seen.count("b_min") || seen.count("b_max");
  if (c.kind != claim_kind::plane && plane_keys) throw bad("'eta:', 'b_min:' and 'b_max:' belong to plane claims only");
  if (c.kind == claim_kind::plane) {
    if (!c.published.empty() || !c.range_lo.empty() || seen.count("side") || seen.count("witness") || seen.count("width"))
      throw bad("a plane claim takes region, eta, b_min, b_max and source only");
    if (const plane_options o = plane_job(c); !o.b_infinite && !(o.b_min < o.b_max)) throw bad("b_min must be below b_max");
  }
  if (c.kind == claim_kind::section && (c.published.size() != 2 || c.range_lo.empty())) throw bad("a section claim needs two 'published:' values and 'range:'");
  if (c.kind == claim_kind::delta_zero_inside_section && c.range_lo.empty()) throw bad("a delta_zero_inside_section claim needs 'range:'");
  return c;
}

std::vector<published_endpoint> own_printed_values(const claim& c, const std::vector<published_endpoint>& file) {
  std::vector<published_endpoint> own;
  for (size_t i = 0; i < c.published.size(); ++i) {
    const std::string& v = c.published[i];
    const bool known = std::any_of(file.begin(), file.end(), [&](const published_endpoint& p) { return p.region == c.region && p.printed == v; });
    if (known) continue;
    const curve_fn side = (c.kind == claim_kind::endpoint || c.kind == claim_kind::end_stability) ? c.side : (i == 0 ? curve_fn::left : curve_fn::right);
    own.push_back({c.region, side, v, "stated by " + c.file + " (not in the published values file)", false});
  }
  return own;
}

std::vector<published_endpoint> published_for(const claim& c, const std::vector<published_endpoint>& file) {
  std::vector<published_endpoint> published;
  for (const auto& p : file)
    if (p.region == c.region) published.push_back(p);
  for (const auto& p : own_printed_values(c, file)) published.push_back(p);
  return published;
}

// One certify run per distinct (region, range or endpoints-only, width, witness, sixth-order test,
// the claim's own printed values).
std::string certify_job_key(const claim& c) {
  std::ostringstream k;
  k << c.region << "|" << (c.range_lo.empty() ? "endpoints" : c.range_lo + "," + c.range_hi) << "|" << c.width << "|" << witness_text(c.witnesses)
    << (c.kind == claim_kind::end_stability ? "|higher-order" : "");
  for (const auto& v : c.published) k << "|" << v;
  return k.str();
}

// Can the true end t, known to lie beyond the range's end `bound` (below it for a left end cut by the
// range's start, above it for a right end cut by its end), round to the printed value?  It can unless
// every number rounding to the printed digits lies on the wrong side of bound (claim.hpp).
bool printed_end_possible(const std::string& printed, const mp_real& bound, bool below) {
  precision_guard g(std::max<mpfr_prec_t>(bound.precision(), 64) + 64);
  const imp half = parse_interval<imp>("5e-" + std::to_string(decimals_of(printed) + 1));
  const imp p = parse_interval<imp>(printed);
  return below ? !((p - half).lower() >= bound) : !((p + half).upper() <= bound);
}

namespace {

const certified_root* root_of(const certify_result& r, curve_fn side, const std::string& printed, const published_check** pc) {
  for (const auto& p : r.published)
    if (p.pub.side == side && p.pub.printed == printed && p.root) { *pc = &p; return &r.roots[*p.root]; }
  return nullptr;
}

// section: exactly one instability section on the range, and its ends round to the printed ones.
// An end cut by the range lies outside it: it is consistent with the printed value or refutes it,
// but it is not certified.
claim_verdict judge_section(const claim& c, const certify_result& r, claim_verdict& v) {
  const auto check = [&](const std::string& what, const std::string& result) { v.checks.push_back({what, result}); };
  if (r.sections.size() > 1) {
    v.outcome = claim_outcome::refuted;
    v.reasons.push_back("the range holds " + std::to_string(r.sections.size()) + " instability sections, not one");
    return v;
  }
  if (r.sections.empty()) {
    const bool outside = !printed_end_possible(c.published[1], r.range_lo_exact, true) || !printed_end_possible(c.published[0], r.range_hi_exact, false);
    v.outcome = outside ? claim_outcome::undecided : claim_outcome::refuted;
    v.reasons.push_back(outside ? "the range holds no instability section and the printed section may lie outside it: not checked"
                                : "the range holds 0 instability sections, not one");
    return v;
  }
  const section& sec = r.sections[0];
  std::vector<std::string> rounded(2), unchecked;
  bool refuted = false, undecided = false;
  for (int side = 0; side < 2; ++side) {
    const std::optional<size_t>& end = side == 0 ? sec.left : sec.right;
    const std::string& printed = c.published[static_cast<size_t>(side)];
    if (!end) {  // cut by the range: the true end lies beyond the range's end
      const bool possible = printed_end_possible(printed, side == 0 ? r.range_lo_exact : r.range_hi_exact, side == 0);
      rounded[static_cast<size_t>(side)] = side == 0 ? "(below " + c.range_lo + ")" : "(above " + c.range_hi + ")";
      check(std::string("the range ") + (side == 0 ? "starts" : "ends") + " inside the section: the printed " + printed + " is consistent with it",
            possible ? "yes" : "no");
      if (possible) unchecked.push_back(printed);
      else refuted = true;
      continue;
    }
    const auto& root = r.roots[*end];
    const auto rd = round_decimals(root.lo, root.hi, decimals_of(printed));
    if (!rd) { undecided = true; continue; }
    rounded[static_cast<size_t>(side)] = *rd;
    if (*rd != printed) refuted = true;
  }
  check("certified section rounded to the printed digits", rounded[0] + " < b < " + rounded[1]);
  const std::string got = rounded[0] + " < b < " + rounded[1], printed = c.published[0] + " < b < " + c.published[1];
  if (refuted) {
    v.outcome = claim_outcome::refuted;
    v.reasons.push_back("exactly one instability section, " + got + " to the printed digits, not " + printed);
  } else if (undecided) {
    v.outcome = claim_outcome::undecided;
    v.reasons.push_back("rounding of the certified section to the printed digits not decided");
  } else if (!unchecked.empty()) {
    v.outcome = claim_outcome::undecided;
    v.reasons.push_back("one instability section, cut by the range; consistent with " + printed + ", but the printed end " + unchecked[0] +
                        " lies outside the range and is not checked");
  } else {
    v.outcome = claim_outcome::certified;
    v.reasons.push_back("exactly one instability section, and its ends round to the printed ones");
  }
  return v;
}

}  // namespace

namespace {
// end_stability: the sixth-order verdict at the certified end against the one stated.
claim_verdict judge_end_stability(const claim& c, const certify_result& r) {
  claim_verdict v;
  const auto check = [&](const std::string& what, const std::string& result) { v.checks.push_back({what, result}); };
  const published_check* pc = nullptr;
  const certified_root* root = root_of(r, c.side, c.published[0], &pc);
  const std::string side = curve_fn_name(c.side);
  if (!root || !root->exists || !root->unique || !root->higher_order) {
    v.outcome = claim_outcome::undecided;
    v.reasons.push_back("no certified unique " + side + " end near " + c.published[0] + " with a sixth-order test");
    return v;
  }
  const higher_order_result& h = *root->higher_order;
  check(std::string("a unique zero of ") + curve_fn_formula(root->kind) + " in the bracket [" + decimal_down(root->lo, 20) + ", " + decimal_up(root->hi, 20) + "]", "yes");
  check(h.criterion + " over the whole bracket (order " + std::to_string(h.order) + ")", "[" + h.value_lo + ", " + h.value_hi + "]");
  check("sign of beta1 (h22 = 2 a delta)", beta1_sign_text(h));
  check("sgn(beta1) Delta6 > 0: stable; < 0: unstable", stability_text(h.verdict));
  if (h.verdict != stability::stable && h.verdict != stability::unstable) {
    v.outcome = claim_outcome::undecided;
    v.reasons.push_back("the sixth-order test does not decide at this end" + (h.note.empty() ? "" : ": " + h.note));
  } else if (h.verdict == *c.verdict) {
    v.outcome = claim_outcome::certified;
    v.reasons.push_back(std::string("the sixth-order test gives ") + stability_text(h.verdict) + " over the whole bracket of the end");
  } else {
    v.outcome = claim_outcome::refuted;
    v.reasons.push_back(std::string("the sixth-order test gives ") + stability_text(h.verdict) + ", not " + stability_text(*c.verdict));
  }
  return v;
}
}  // namespace

namespace {
claim_verdict judge_curve_claim(const claim& c, const certify_result& r) {
  if (c.kind == claim_kind::end_stability) return judge_end_stability(c, r);
  claim_verdict v;
  const auto check = [&](const std::string& what, const std::string& result) { v.checks.push_back({what, result}); };
  if (c.kind == claim_kind::endpoint) {
    const published_check* pc = nullptr;
    const certified_root* root = root_of(r, c.side, c.published[0], &pc);
    const std::string side = curve_fn_name(c.side);
    if (!root || !root->exists || !root->unique) {
      v.outcome = claim_outcome::undecided;
      v.reasons.push_back("no certified unique " + side + " end near " + c.published[0]);
      return v;
    }
    if (needs_paper(r.witnesses)) check(std::string("a zero of ") + curve_fn_formula(root->kind) + " exists in the bracket (certified sign change, paper route)", "yes");
    if (needs_map(r.witnesses))
      check(std::string("a zero of ") + curve_fn_formula(root->kind) + " exists in the same bracket by the map route (certified sign change of the exact impact map's normal form)", "yes");
    check("it is unique in the bracket (derivative enclosure excludes 0)", "yes");
    if (!pc->correctly_rounded) {
      v.outcome = claim_outcome::undecided;
      v.reasons.push_back("the rounding of the certified endpoint to the printed digits is not decided at this width");
      return v;
    }
    check("certified endpoint rounded to the printed digits", *pc->correctly_rounded);
    check("printed value inside the certified instability section", pc->inside_section ? (*pc->inside_section ? "yes" : "no") : "undecided");
    v.outcome = *pc->published_correctly_rounded ? claim_outcome::certified : claim_outcome::refuted;
    v.reasons.push_back(v.outcome == claim_outcome::certified ? "the printed " + c.published[0] + " is the correctly rounded certified endpoint"
                                              : "the certified endpoint rounds to " + *pc->correctly_rounded + ", not to the printed " + c.published[0]);
    return v;
  }
  if (!r.whole_curve_certified) {
    v.outcome = claim_outcome::undecided;
    v.reasons.push_back(std::to_string(r.undecided.size()) + " undecided boxes on the range; " + structure_note(r));
    return v;
  }
  check("whole curve on the range decided box by box", "yes (" + std::to_string(r.boxes) + " boxes)");
  check("number of instability sections on the range", std::to_string(r.sections.size()));
  if (c.kind == claim_kind::section) return judge_section(c, r, v);
  // delta_zero_inside_section
  int inside = 0, outside = 0;
  for (size_t i = 0; i < r.roots.size(); ++i) {
    if (r.roots[i].kind != curve_fn::delta) continue;
    bool in = false;
    for (const auto& sec : r.sections) {
      const mp_real& lo = sec.left ? r.roots[*sec.left].hi : r.range_lo_exact;
      const mp_real& hi = sec.right ? r.roots[*sec.right].lo : r.range_hi_exact;
      if (lo < r.roots[i].lo && r.roots[i].hi < hi) in = true;
    }
    (in ? inside : outside)++;
  }
  check("zeros of delta on the range inside an instability section", std::to_string(inside));
  check("zeros of delta on the range outside every instability section", std::to_string(outside));
  v.outcome = (inside > 0 && outside == 0) ? claim_outcome::certified : claim_outcome::refuted;
  v.reasons.push_back(v.outcome == claim_outcome::certified ? "every crossing of a delta = 0 curve lies inside the instability section"
                                            : "not every crossing of delta = 0 lies inside an instability section");
  return v;
}
}  // namespace

claim_verdict judge(const claim& c, const certify_result& r) {
  claim_verdict v = judge_curve_claim(c, r);
  // a printed value that the published values file does not list is the claim's own, not the paper's:
  // said beside the verdict, where a reader meets it
  for (const auto& p : r.published)
    if (!p.pub.in_published_file && std::find(c.published.begin(), c.published.end(), p.pub.printed) != c.published.end())
      v.reasons.push_back(p.pub.printed + " is the claim's own value: the published values file does not list it");
  return v;
}

std::string derivation_job_key(const claim& c) {
  std::ostringstream k;
  for (const auto& [a, b] : c.derivation.points) k << a << " " << b << ";";
  k << "|" << c.derivation.v_samples << "|" << c.derivation.precision_bits << "|" << c.derivation.tolerance;
  return k.str();
}

// perturbed_hamiltonian: every check the chain itself rests on agrees; series_3_4: the printed (3.4) agrees.
claim_verdict judge_derivation(const claim& c, const derivation_result& r) {
  claim_verdict v;
  int agree = 0;
  std::vector<std::string> bad, open;
  for (const auto& ch : r.checks) {
    if ((ch.group == derivation_group::series_3_4) != (c.kind == claim_kind::series_3_4)) continue;
    v.checks.push_back({ch.name + " = " + ch.printed + " (" + std::to_string(ch.samples) + " samples)", check_outcome_text(ch.verdict)});
    if (ch.verdict == check_outcome::agrees) ++agree;
    else (ch.verdict == check_outcome::disagrees ? bad : open).push_back(ch.name);
  }
  const auto join = [](const std::vector<std::string>& xs) { std::string s; for (const auto& x : xs) s += (s.empty() ? "" : "; ") + x; return s; };
  if (!bad.empty()) {
    v.outcome = claim_outcome::refuted;
    v.reasons.push_back(std::to_string(bad.size()) + " printed formula(s) disagree with the derivation: " + join(bad));
  } else if (!open.empty()) {
    v.outcome = claim_outcome::undecided;
    v.reasons.push_back(std::to_string(open.size()) + " check(s) not decided at this precision and tolerance: " + join(open));
  } else {
    v.outcome = claim_outcome::certified;
    v.scope = "at the sample points";  // a numerical check at points, not a symbolic identity
    v.reasons.push_back("all " + std::to_string(agree) + " checks agree within " + [&] { std::ostringstream t; t << r.options.tolerance; return t.str(); }() +
                        " at every sample point");
  }
  return v;
}

std::string claim_statement(const claim& c) {
  const std::string l = std::to_string(c.region);
  switch (c.kind) {
    case claim_kind::perturbed_hamiltonian:
      return "the Hamiltonian (1.6), through (3.2)-(3.3), (4.1) and (4.3), gives (4.4)-(4.7); (4.1) is canonical and the impact law becomes (3.1); "
             "X(v) (5.2) solves (5.1) with det X(2 pi) = 1 and tr X(2 pi) = 2A; N(v) (6.3) reduces (5.1) to (6.1)";
    case claim_kind::series_3_4: return "the series (3.4) for f, p and p_zeta, as printed";
    case claim_kind::endpoint: return std::string("the ") + curve_fn_name(c.side) + " end of the instability section of region " + l + " is " + c.published[0];
    case claim_kind::section:
      return "on the resonance curve of region " + l + ", b in " + b_range_text(c.range_lo, c.range_hi) + ", the motion is unstable exactly on " + c.published[0] +
             " < b < " + c.published[1];
    case claim_kind::end_stability:
      return std::string("at the ") + curve_fn_name(c.side) + " end of the instability section of region " + l + " (the end printed as " + c.published[0] +
             ") the motion is " + stability_text(*c.verdict) + " (the paper is silent there: |delta| = rho and the fourth-order test (6.9) does not decide)";
    case claim_kind::plane:
      return "in region " + l + ", on S = {|A| <= 1 - " + c.eta + ", " + c.b_min + " <= b" + (is_infinite_end(c.b_max) ? std::string("") : " <= " + c.b_max) +
             "}, delta vanishes only on the dashed curves delta = 0 (each the graph of a function of a), so the periodic motion is orbitally "
             "stable in the first approximation at every point of S off them and off the resonance curve A = 0";
    case claim_kind::delta_zero_inside_section:
      return "the delta = 0 curves cross the resonance curve of region " + l + " (b in " + b_range_text(c.range_lo, c.range_hi) + ") inside the instability section";
  }
  return "";
}

plane_options plane_job(const claim& c) {
  plane_options o;
  o.region = c.region;
  set_plane_set(o, c.eta, c.b_min, c.b_max);
  return o;
}

claim_verdict judge_plane(const claim& c, const plane_result& r) {
  claim_verdict v;
  const auto n = [&](plane_kind k) { return std::to_string(r.count[static_cast<size_t>(k)]); };
  const plane_options& o = r.options;
  const plane_options want = plane_job(c);
  if (o.region != want.region || o.eta != want.eta || o.b_min != want.b_min || o.b_max != want.b_max || o.b_infinite != want.b_infinite || o.b_infinite != r.large_b.has_value()) {
    v.reasons.push_back("the plane certificate is not of the set the claim states");
    return v;
  }
  if (o.tiles > 1 && r.merged_tiles == 0) {  // one tile covers a strip of S only
    v.reasons.push_back("the plane certificate is one tile of S (" + std::to_string(o.tile) + " of " + std::to_string(o.tiles) + "), not all of it");
    return v;
  }
  size_t graphs = 0;
  for (const auto& ch : r.chains) graphs += ch.graph;
  v.checks.push_back({"boxes covering the rectangle exactly (stable / resonance / zero_curve / excluded / outside)",
                      n(plane_kind::stable) + " / " + n(plane_kind::resonance) + " / " + n(plane_kind::zero_curve) + " / " + n(plane_kind::excluded) + " / " + n(plane_kind::outside)});
  v.checks.push_back({"undecided boxes", n(plane_kind::undecided)});
  v.checks.push_back({"delta = 0 chains, graphs over a", std::to_string(r.chains.size()) + ", " + std::to_string(graphs)});
  if (r.large_b) {
    const plane_large_b& lb = *r.large_b;
    const auto m = [&](plane_kind k) { return std::to_string(lb.count[static_cast<size_t>(k)]); };
    v.checks.push_back({"beyond b = " + plane_decimal_down(lb.chart.b_from) + ", boxes covering the chart (1/b, tau) exactly (stable / resonance / zero_curve / excluded / outside)",
                        m(plane_kind::stable) + " / " + m(plane_kind::resonance) + " / " + m(plane_kind::zero_curve) + " / " + m(plane_kind::excluded) + " / " + m(plane_kind::outside)});
    v.checks.push_back({"undecided boxes of the chart; its delta = 0 chains", m(plane_kind::undecided) + "; " + std::to_string(lb.chains.size())});
  }
  v.checks.push_back({"points of A = 0 in S (not claimed by the plane)", "decided by the section claim of region " + std::to_string(o.region) + " on its resonance curve (its own certificate)"});
  if (r.certified) {
    v.outcome = claim_outcome::certified;
    v.reasons.push_back("every box of S is stable, resonance or zero_curve (or excluded at the boundary of S), and " +
                        (r.chains.empty() ? std::string("delta has no zero in S") : "the " + std::to_string(r.chains.size()) + " chain(s) of zero_curve boxes are graphs over a"));
  } else {
    v.reasons.push_back(n(plane_kind::undecided) + " box(es) undecided" + (graphs < r.chains.size() ? ", and a chain that is not a graph over a" : ""));
  }
  return v;
}

}  // namespace diskcert
