#pragma once
// The second route to the invariants: from the exact impact map of the physical model
// (map/impact_map.hpp) and its Birkhoff normal form (map/map_normal_form.hpp), with no quadrature,
// no periodic coefficients and none of the paper's changes of variables (3.2)-(4.3), (6.3)-(6.7).
//
// With G(w) = mu (w + c21 |w|^2 w + c03 conj(w)^3 + ...) the normal form of P in a coordinate w whose
// real and (minus) imaginary parts are canonical in (q, p):
//   A      = tr DP / 2                  (5.3)
//   lambda = theta / 2pi (mod 1), theta = sign(DP_12) arccos A; the representative in
//            ((l-1)/2, l/2) of region l is reported (the integer part is (5.5)'s convention)
//   delta  = Im(c21) / (8a)
//   rho    = |c03| / (8a)                (1:4 normal form, where 4 lambda may be an integer)
// The factor 8a = 4 x 2a: 4 is the valency of the paper's variables (area in (x1, x2) is 4 times
// area in (q, p)) and 2a is the flight time per period in the paper's time omega2 t, over which the
// normal form of (6.8) turns the angle by 2 pi lambda + 4 a delta mu2 (doc/map-route.md).
// Verdicts are read from these by the same tests (6.8), (6.9) as the paper route.
//
// Guarantee: every enclosure holds for all (a, b) in the boxes; lambda is checked to lie in region l's
// range, else std::logic_error (a defect); Re c21 = 0 (area preservation) is checked by normalise_map.
// The normal form throws small_divisor near a resonance it was not asked to keep.
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "model/curve_functions.hpp"
#include "model/point_eval.hpp"
#include "map/map_normal_form.hpp"
#include "model/evaluate.hpp"

namespace diskcert {

template <class I>
struct map_evaluation {
  evaluation<I> ev;                    // a, b, A, abs_A, lambda, delta, rho, verdict: as the paper route's keys
  std::optional<map_normal_form<I>> nf;
  std::optional<I> lambda_mod_1;
  int degree = 3;
  int newton_steps = 0;
};

// The map route at (a, b) in region l; on_curve: the point is certified to lie on A = 0.
template <class I>
map_evaluation<I> evaluate_map(const I& a, const I& b, int l, bool on_curve, int degree = 3);

// The map route for an evaluation request (a of a resonance point from resonance.hpp, as the
// paper route encloses it).
template <class I>
map_evaluation<I> evaluate_map_request(const point_request& r, int degree = 3);

// The map route for the request where it evaluates it in this arithmetic, else nullopt (at large b its
// cancellations grow like (ab)^2): the direct route beside the scaled form, in eval and in the checker alike.
template <class I>
std::optional<map_evaluation<I>> map_request_if_it_evaluates(const point_request& r) {
  try {
    return evaluate_map_request<I>(r);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The scaled form on a resonance curve (map/scaled_map.hpp): the map route in eps = 1/(ab) and the scaled
// coordinates, whose double intervals keep their relative accuracy at every b (the direct routes lose
// ~log2((ab)^2) bits).  ev carries a, b, A = 0, abs_A = 0, lambda = (2l-1)/4, delta = delta_scaled/eps^2,
// rho = rho_scaled/eps^2 and the verdict (6.9) from |delta_scaled| - rho_scaled (same sign as |delta| - rho).
template <class I>
struct scaled_evaluation {
  evaluation<I> ev;
  I eps, delta_scaled, rho_scaled;
  int degree = 3;
};
// For a request on a resonance curve (r.region set; else input_error).  Throws std::domain_error where the
// form is not set up (eps may exceed 1/2: b below ~2.5 / (2l-1)).
template <class I>
scaled_evaluation<I> evaluate_scaled_request(const point_request& r);

// delta + rho, delta - rho and delta at the point b of the resonance curve of region l by the map
// route (a from resonance.hpp), for the map's witness of the zeros that certify finds.
template <class I>
curve_values<I> map_curve_point(int l, const I& b);

// The quantities both routes give (A, lambda, delta, rho), as (name, paper, map) where both have them.
template <class I>
std::vector<std::tuple<const char*, I, I>> route_pairs(const evaluation<I>& paper, const evaluation<I>& map) {
  std::vector<std::tuple<const char*, I, I>> r;
  const std::pair<const char*, std::optional<I> evaluation<I>::*> fields[] = {
      {"A", &evaluation<I>::A}, {"lambda", &evaluation<I>::lambda}, {"delta", &evaluation<I>::delta}, {"rho", &evaluation<I>::rho}};
  for (const auto& [name, f] : fields)
    if ((paper.*f) && (map.*f)) r.emplace_back(name, *(paper.*f), *(map.*f));
  return r;
}

// True when every pair of enclosures of route_pairs overlaps.  Both enclose the same exact numbers,
// so false means a defect in one route (an error exit, never a result).
template <class I>
bool routes_agree(const evaluation<I>& paper, const evaluation<I>& map) {
  for (const auto& [name, x, y] : route_pairs(paper, map))
    if (!boost::numeric::overlap(x, y)) return false;
  return true;
}

}  // namespace diskcert
