#include "proof/claim_limits.hpp"

#include "interval/decimal.hpp"
#include "util/enum_text.hpp"
#include "util/input.hpp"

namespace diskcert {

const char* limit_kind_text(limit_kind k) {
  switch (k) {
    case limit_kind::rest_of_curve: return "rest_of_curve";
    case limit_kind::beyond_range: return "beyond_range";
    case limit_kind::section_ends: return "section_ends";
    case limit_kind::off_curve: return "off_curve";
    case limit_kind::model: return "model";
    case limit_kind::framework: return "framework";
    case limit_kind::between_samples: return "between_samples";
    case limit_kind::identities: return "identities";
  }
  return "";
}

std::optional<limit_kind> limit_kind_of(std::string_view t) {
  return enum_of_text(t,
                      std::array{limit_kind::rest_of_curve, limit_kind::beyond_range, limit_kind::section_ends, limit_kind::off_curve, limit_kind::model,
                                 limit_kind::framework, limit_kind::between_samples, limit_kind::identities},
                      limit_kind_text);
}

std::vector<claim_limit> claim_limits(const claim& c) {
  std::vector<claim_limit> v;
  if (c.is_derivation()) {
    v.push_back({limit_kind::between_samples, "anything between the sample points: the agreement is checked at " + std::to_string(c.derivation.points.size()) +
                                                  " points (a, b) and " + std::to_string(c.derivation.v_samples) + " values of v each, not on a continuum"});
    v.push_back({limit_kind::identities, "the algebraic identities behind the closed-form integrands (checked numerically, not symbolically)"});
    return v;
  }
  if (c.kind == claim_kind::plane) {
    v.push_back({limit_kind::beyond_range, "the parameters outside S: |A| > 1 - " + c.eta + " (the strips next to the lines |A| = 1, where delta blows up), b < " +
                                               c.b_min + (is_infinite_end(c.b_max) ? std::string("") : " and b > " + c.b_max) +
                                               ", and the excluded boxes at the boundary of S (their area is in the certificate)"});
    v.push_back({limit_kind::off_curve, "the points on the resonance curve A = 0 (the resonance boxes prove delta != 0 next to it): they are decided by "
                                        "the section claims, which certify the curve itself"});
    v.push_back({limit_kind::section_ends, "the points on the dashed curves delta = 0 themselves, where (6.8) does not decide: the sixth-order twist "
                                           "decides them, not this certificate (diskcert dashed --region L: stable along each curve's chain except "
                                           "its crossing with the resonance curve, unstable; doc/higher-order.md, section 5)"});
    if (is_infinite_end(c.b_max))
      v.push_back({limit_kind::model, "the model: below b = 20 every number rests on the paper's reduction (4.4)-(4.7); beyond it on the exact impact map "
                                      "in its scaled form (map/scaled_map.hpp), which is the second route, not the paper's (each part rests on one route)"});
    else
      v.push_back({limit_kind::model, "the model: every number rests on the paper's reduction (4.4)-(4.7) (the second route through the exact impact map is "
                                      "not used for the plane below b = 20)"});
    v.push_back({limit_kind::framework, "stability of the full nonlinear motion beyond the paper's framework (first approximation, fourth-order "
                                        "normal form, the Arnold-Moser theorem as the paper applies it)"});
    return v;
  }
  if (c.range_lo.empty())
    v.push_back({limit_kind::rest_of_curve, "the rest of the resonance curve of region " + std::to_string(c.region) +
                                                ": only brackets around the printed ends were refined; that these are the only ends, and the motion "
                                                "between and beyond them, are not checked by this run"});
  else if (!(is_infinite_end(c.range_hi) && range_starts_at_zero(c.range_lo)))
    v.push_back({limit_kind::beyond_range,
                 is_infinite_end(c.range_hi)  ? "b < " + c.range_lo + ": nothing is claimed below the range (the paper's claim is for every b > 0)"
                 : range_starts_at_zero(c.range_lo) ? "b > " + c.range_hi + ": nothing is claimed beyond the range (the paper's claim is for every b > 0; "
                                                      "certify --range 0,inf certifies the whole curve)"
                                                    : "b outside [" + c.range_lo + ", " + c.range_hi + "]: nothing is claimed beyond the range (the paper's claim is for every b > 0)"});
  if (c.kind == claim_kind::end_stability)
    v.push_back({limit_kind::section_ends, "the criterion itself: the sixth-order test (Delta6 of the impact map's symplectic normal form, "
                                           "doc/higher-order.md) is derived there with a proof sketch and checked on synthetic maps with known "
                                           "answers and by simulation; the published sources it should be compared with (Markeev 2017, Siegel and "
                                           "Moser, Meyer and Schmidt) were not available to this check"});
  else
    v.push_back({limit_kind::section_ends, "stability at the section ends themselves: there |delta| = rho and the fourth-order test (6.9) does not decide; "
                                           "the sixth-order test decides them (claims end_stability, certify --higher-order)"});
  v.push_back({limit_kind::off_curve, "anything off the resonance curves: the verdicts elsewhere in the stability regions ((6.8): delta != 0) "
                                      "are not part of this certificate"});
  // a range beyond map_boxes_from_default: its boxes there are the map route's (certify.hpp)
  const bool to_infinity = is_infinite_end(c.range_hi);
  const bool map_boxes = !c.range_hi.empty() && !to_infinity && parse_interval<idouble>(c.range_hi).upper() > map_boxes_from_default;
  if (c.kind == claim_kind::end_stability)
    v.push_back({limit_kind::model, "the model, in part: the sixth-order verdict rests on the exact impact map of (1.6)-(1.7) alone; the bracket it is "
                                    "computed over is found and proved unique by the paper route (its existence by both routes)"});
  else if (needs_map(c.witnesses))
    v.push_back({limit_kind::model, "the model, in part: the existence of each zero is certified by both routes (the paper's reduction (4.4)-(4.7) "
                                    "and the exact impact map of (1.6)-(1.7)); the search, the uniqueness of each zero and the rounding of its "
                                    "bracket rest on the paper route alone"});
  else
    v.push_back({limit_kind::model, std::string("the model: every number") + (map_boxes || to_infinity ? " below b = 20" : "") +
                                        " rests on the paper's reduction (4.4)-(4.7), which agrees with a derivation from the "
                                        "Hamiltonian (1.6) at sample points (claim perturbed_hamiltonian) but is not proved symbolically; the second "
                                        "route through the exact impact map (witness: both) was not asked for"});
  if (to_infinity)
    v.push_back({limit_kind::model, "the large-b tail [b_from, inf) rests on the exact impact map of (1.6)-(1.7) alone, in the variable eps = 1/(ab) and "
                                    "the scaled coordinates of doc/tails.md (its normal form enclosed over boxes of eps that reach eps = 0)"});
  if (map_boxes)
    v.push_back({limit_kind::model, "the boxes of the curve above b = 20 rest on the exact impact map of (1.6)-(1.7) alone (its normal form "
                                    "enclosed over each box, doc/tails.md): the paper route cannot reach them box by box"});
  v.push_back({limit_kind::framework, "stability of the full nonlinear motion beyond the paper's framework (first approximation, fourth-order "
                                      "normal form (6.1), the Arnold-Moser theorem as the paper applies it)"});
  return v;
}

}  // namespace diskcert
