#include "records/certify_words.hpp"

#include "records/assumptions.hpp"
#include "records/enclosure.hpp"

namespace diskcert {

json::value certify_method_json() {
  return json::object{
      {"curve", "resonance curve a b + cot 2a = 0 of region l, a(b) by interval Newton; lambda = (2l-1)/4, n = 2l-1"},
      {"functions", "left ends: zeros of delta + rho; right ends: zeros of delta - rho; unstable exactly where |delta| < rho (6.9)"},
      {"existence", "a zero exists in [b_exact.lo, b_exact.hi] when its function has certified opposite signs at the two exactly representable "
                    "ends, evaluated at proof.precision_bits (proof.paper_sign_change: by the paper route; map_witness: by the exact impact map's "
                    "jets and normal form, no quadrature)"},
      {"uniqueness", "the b-derivative of the function over [b_exact.lo, b_exact.hi] excludes 0 (second-order centred form of forward-mode "
                     "derivatives through a(b) and the integrals, in double intervals over the bracket rounded outward)"},
      {"higher_order", "Delta6 of the impact map's Lie normal form at 1:4, enclosed over the whole bracket [b_exact.lo, b_exact.hi]"},
      {"whole_curve", "branch and bound over b: on every box each of delta + rho, delta - rho, delta has a certified sign or exactly one simple "
                      "zero; each box records its route: paper (enclosures over the box by first/second-order centred forms of the quadrature "
                      "and its b-derivatives; signs and simple zeros) or map (the exact impact map's normal form enclosed over the box, the "
                      "flight written relative to the periodic bounce; signs only, used at large b); a box's enclosures are not recorded: the "
                      "checker evaluates each box again in its arithmetic by its route"},
      {"arithmetic", "double intervals for the branch and bound (MPFR at 128/256 bits for boxes it cannot decide), MPFR intervals for the zeros"},
      {"tolerance", "each zero is refined in MPFR from start_bits, doubling up to cap_bits, until its bracket is <= width"},
      {"integrands", integrand_basis()},
      {"model", model_basis()}};
}

const std::vector<std::string>& certify_provenance_paths() {
  static const std::vector<std::string> paths = {
      "software", "run", "timings", "seconds",
      "endpoints[].proof.stopped_because", "endpoints[].proof.refinement_steps", "endpoints[].proof.seconds", "endpoints[].proof.note",
      "delta_zero[].proof.stopped_because", "delta_zero[].proof.refinement_steps", "delta_zero[].proof.seconds", "delta_zero[].proof.note",
      "boxes.evaluated", "boxes.evaluated_in_mpfr", "tolerance.requested", "tolerance.start_bits", "tolerance.cap_bits", "undecided[].why",
      "small_b_tail.seconds", "large_b_tail.seconds"};
  return paths;
}

json::object tail_words() {
  return json::object{
      {"open_at", "0"},
      {"quantities", "Dl = (ab)^2 delta, Dd = (ab)^2 d, De = (ab)^2 e along the curve, from the coefficients times (ab)^2 (no division by b; analytic at b = 0)"},
      {"form", "Taylor form at b = 0: for 0 < b <= b1, Dl(b) in Dl(0) + b Dl'([0, b1]), |Dd(b)| <= b max|Dd'([0, b1])|, |De(b)| likewise"},
      {"leading_note", "exact values at b = 0 (S = dS1/dv = 0 there, h20, h02, h22, h40 carry a factor ab): Dl(0) = -2 pi^2 lambda^2 / a^2 = -2"},
      {"inequality", "margin = -Dl(0) - b1 max(0, Dl'.hi + R) > 0, R = (max|Dd'|^2 + max|De'|^2)^(1/2): then -Dl > (Dd^2 + De^2)^(1/2), i.e. delta < 0 "
                     "and |delta| > rho, on all of (0, b1]"},
      {"arithmetic", "53 bits (double intervals)"}};
}

json::object large_tail_words() {
  return json::object{
      {"open_at", "inf"},
      {"variable", "eps = 1/(ab); along the curve a = l pi/2 - atan(eps)/2, b = 1/(eps a), and b >= b_from iff 0 < eps <= eps(b_from) <= eps_max = 1/(a_lo b_from)"},
      {"quantities", "delta_scaled = delta/(ab)^2 = Im c21'/(8a), rho_scaled = rho/(ab)^2 = |c03'|/(8a), from the normal form of the impact map in the scaled "
                     "coordinates q = eps^(3/2) X, p + (ab/4) sin q = eps^(1/2) Y (no division by eps; analytic at eps = 0)"},
      {"form", "the scaled map's normal form in intervals over each piece E of a cover of [0, eps_max]: for every eps in E, delta_scaled(eps) and "
               "rho_scaled(eps) lie in the enclosures over E (every order in eps, the remainder included)"},
      {"limit_note", "exact values at eps = 0 (the map there is the shear X -> X + 64 a Y^3 followed by a linear map of order 4): delta_scaled = 3/4, rho_scaled = 1/4"},
      {"inequality", "margin = delta_scaled.lo - rho_scaled.hi > 0 on every piece: then delta > 0 and |delta| > rho, i.e. orbital stability by (6.9), for every b >= b_from"},
      {"arithmetic", "53 bits (double intervals)"}};
}

json::object large_tail_computed_json(const large_b_tail& t) {
  json::array pieces;
  for (const auto& p : t.pieces)
    pieces.push_back(json::object{{"eps_exact", json::object{{"lo", exact_hex(mp_real(p.eps_lo))}, {"hi", exact_hex(mp_real(p.eps_hi))}}},
                                  {"delta_scaled", enclosure_json(p.delta_scaled)},
                                  {"rho_scaled", enclosure_json(p.rho_scaled)},
                                  {"margin", enclosure_json(p.margin)}});
  return json::object{
      {"a_lo_exact", exact_hex(mp_real(t.a_lo))},
      {"eps_max", decimal_up(mp_real(t.eps_max), 17)},
      {"eps_max_exact", exact_hex(mp_real(t.eps_max))},
      {"degree", t.degree},
      {"limit", json::object{{"delta_scaled", t.limit_delta}, {"rho_scaled", t.limit_rho}}},
      {"at_eps_zero", json::object{{"delta_scaled", enclosure_json(t.at_zero_delta)}, {"rho_scaled", enclosure_json(t.at_zero_rho)}}},
      {"enclosure", json::object{{"delta_scaled", enclosure_json(t.delta_scaled)}, {"rho_scaled", enclosure_json(t.rho_scaled)}, {"margin", enclosure_json(t.margin)}}},
      {"pieces", std::move(pieces)},
      {"status", large_tail_status_text(t.status)},
      {"verdict", t.certified() ? "stable" : "undecided"},
      {"note", t.note}};
}

std::string end_criterion_text(const higher_order_result& h) {
  return "Delta6 = h33 - 2 sgn(h22) Re(h51 conj h40)/|h40| of the impact map's Lie normal form at 1:4, enclosed over the bracket in [" + h.value_lo +
         ", " + h.value_hi + "], sgn(beta1) = " + beta1_sign_text(h) +
         (h.verdict == stability::stable ? ": sgn(beta1) Delta6 > 0, the normal form of the fourth iterate is sign-definite to order 6 (stable)"
                                         : ": sgn(beta1) Delta6 < 0, it changes sign on the directions where the fourth-order part vanishes (unstable)");
}

// Only the ends of the sections need higher-order terms: a crossing of delta = 0 lies on the
// resonance curve, where (6.9) applies and gives |delta| = 0 < rho, unstable at fourth order.
std::pair<json::array, json::array> point_decisions_json(const std::vector<certified_root>& roots, const std::vector<json::value>& brackets) {
  json::array flagged, decided_points;
  for (size_t i = 0; i < roots.size(); ++i) {
    const certified_root& c = roots[i];
    const json::value& b = brackets[i];
    if (!(c.exists && c.unique)) continue;  // not a proved zero: no point is decided or flagged there
    if (c.kind == curve_fn::delta)
      decided_points.push_back(json::object{
          {"b", b},
          {"why", "delta = 0 (a dashed curve of Fig. 3 crosses the resonance curve); on the curve the resonant test (6.9) applies"},
          {"verdict", "unstable"},
          {"criterion", "(6.9): |delta| < rho, certified on every box around the crossing (it lies inside an instability section)"}});
    else if (c.higher_order && c.higher_order->verdict != stability::undecided)
      decided_points.push_back(json::object{{"b", b},
                                            {"why", "|delta| = rho (an end of an instability section): decided at sixth order"},
                                            {"verdict", stability_text(c.higher_order->verdict)},
                                            {"criterion", end_criterion_text(*c.higher_order)}});
    else
      flagged.push_back(json::object{
          {"b", b},
          {"why", "|delta| = rho (an end of an instability section): the resonant fourth-order test (6.9) does not decide" +
                      std::string(c.higher_order ? "; the sixth-order test does not either (" + c.higher_order->note + ")" : "")},
          {"higher_order_terms_needed", true},
          {"next_order", c.higher_order ? 8 : 6}});
  }
  return {flagged, decided_points};
}

}  // namespace diskcert
