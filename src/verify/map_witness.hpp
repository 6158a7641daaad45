#pragma once
// The map route's part in a certificate of a resonance curve (verify/curve_certificate.hpp): its
// witness of a zero (a sign change at the bracket's exact ends), its decision of a b-box of the whole
// curve (signs only), and the sixth-order test at a section's end.  Run by the search (certify/) and
// again by the checker (check/); the map route itself is map/map_route.hpp.
#include <array>
#include <limits>

#include "map/map_route.hpp"
#include "roots/decide.hpp"
#include "verify/curve_certificate.hpp"

namespace diskcert {

// The three curve functions of region l over b-boxes by the map route, for branch_and_bound: the
// enclosures of map_curve_point over the box (a over the box from resonance.hpp), one form, no
// derivative (entire): a box is decided only where all three signs are certain on it, so the map
// route certifies boxes without zeros (the curve at large b), never a zero.  The flight is written
// relative to the periodic bounce (map/impact_map.hpp), so over a box of relative width w the
// enclosures of delta and rho widen by a relative ~43 w, whatever b is (up to b ~ 1e8 in double
// intervals, where a's own rounding, relative b ulps, takes over).
template <class I>
struct map_curve_box_functions {
  static constexpr size_t components = 3;
  int l;
  int forms() const { return 1; }
  box_enclosure<I, 3> over_box(const I& B, int) const {
    const I whole(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    return {map_curve_point<I>(l, B).g, {whole, whole, whole}};
  }
  std::array<I, 3> at_point(const I& x) const { return map_curve_point<I>(l, x).g; }
};

// The map route's sign change of the function of `kind` (delta + rho, delta - rho, delta) at the
// exact ends lo < hi of a zero's bracket on the curve of region l, in MPFR intervals from `bits`,
// doubling up to cap_bits, until both signs are certain and opposite (sign_change) or the cap is
// reached (sign_change false, note says why).
route_witness map_witness(int l, curve_fn kind, const mp_real& lo, const mp_real& hi, int bits, int cap_bits);

// The sixth-order test at an end of a section of the curve of region l, over the whole bracket
// [lo, hi] (exact ends) at `bits`: a over the bracket (resonance.hpp), the impact map's jets of degree 5,
// the Lie normal form at 1:4 and Delta6 (lie_normal_form.hpp).  sgn(beta1) Delta6 > 0: stable (the
// normal form of the fourth iterate is sign-definite to order 6), < 0: unstable, else undecided; the
// criteria and their sources are in doc/higher-order.md.
higher_order_result higher_order_at_end(int l, const mp_real& lo, const mp_real& hi, int bits);
// The end's verdict from an enclosure of Delta6 and the sign of beta1 (positive or not; a certain sign,
// as delta6 requires): sgn(beta1) Delta6 certainly > 0 stable, certainly < 0 unstable, else undecided;
// the enclosure is recorded at the decimals of `bits`.  higher_order_at_end computes Delta6 and calls it.
higher_order_result higher_order_decision(const imp& d6, bool beta1_positive, int bits);

}  // namespace diskcert
