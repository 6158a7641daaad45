#pragma once
// Flagged points near a parameter point (a0, b0) of region l, for `physical`.
//
// nearest_delta_zero(l, a, b0): on the vertical line a (a box) below the region border, a bracket
//   [lo, hi] of b (doubles) on which delta has certified opposite signs at both ends (so the line
//   meets delta = 0 inside), the one nearest to b0 among those found by a scan of 60 points and
//   bisection; nullopt if no certified sign change is found.  The scan is a search: only the
//   returned bracket's sign change is a proof.
#include <cmath>
#include <optional>
#include <utility>

#include "model/evaluate.hpp"
#include "interval/sign.hpp"
#include "model/first_approximation.hpp"

namespace diskcert {

inline std::optional<std::pair<double, double>> nearest_delta_zero(int l, const idouble& a, double b0) {
  const double border = mid_estimate(region_border_b(l, a));  // the scan's range only
  const auto sign = [&](double bb) {
    try {
      const auto e = evaluate_point<idouble>(a, idouble(bb), q_delta);
      return e.delta ? certain_sign(*e.delta) : 0;
    } catch (const std::exception&) {
      return 0;
    }
  };
  std::optional<std::pair<double, double>> best;
  const int n = 60;
  double prev_b = 0;
  int prev_s = 0;
  for (int k = 1; k <= n; ++k) {
    const double bb = border * (0.995 * k / n);
    const int s = sign(bb);
    if (s != 0 && prev_s != 0 && s != prev_s) {
      double lo = prev_b, hi = bb;
      for (int it = 0; it < 40; ++it) {
        const double m = lo + (hi - lo) / 2;
        const int sm = sign(m);
        if (sm == 0) break;
        (sm == prev_s ? lo : hi) = m;
      }
      if (!best || std::fabs((lo + hi) / 2 - b0) < std::fabs((best->first + best->second) / 2 - b0)) best = std::make_pair(lo, hi);
    }
    if (s != 0) { prev_b = bb; prev_s = s; }
  }
  return best;
}

}  // namespace diskcert
