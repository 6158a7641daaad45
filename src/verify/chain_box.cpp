#include "verify/chain_box.hpp"

#include <cmath>
#include <exception>

#include "interval/sign.hpp"
#include "model/delta_slope.hpp"
#include "model/evaluate.hpp"
#include "model/first_approximation.hpp"
#include "model/resonance.hpp"

namespace diskcert {

namespace {
using I = idouble;

// The sign of delta on the thick a-edge [lo, hi] x {b}: the centred form in a (model/delta_slope.hpp);
// 0 where it is not decided or not computable (|A| < 1 not certain, the normal form not enclosed).
int edge_sign(double lo, double hi, double b) {
  try {
    const I d = delta_on_a_box(I(lo, hi), I(b));
    return certain_sign(d);
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

// The ends (doubles, rounded inward) of the open strip (l-1) pi/2 < a < l pi/2.
std::pair<double, double> strip_inner(int l) {
  const I lo = I(l - 1) * constant_pi<I>() / I(2), hi = I(l) * constant_pi<I>() / I(2);
  return {std::nextafter(lo.upper(), INFINITY), std::nextafter(hi.lower(), 0.0)};
}

std::function<I(const I&)> explicit_curve(chain_kind k, int l) {
  if (k == chain_kind::border) return [l](const I& a) { return region_border_b(l, a); };
  return resonance_curve_b<I>;
}

// The a-range of the tracer for an explicit curve: inside the open strip, where the curve is increasing.
std::pair<double, double> explicit_domain(chain_kind k, int l) {
  const auto [lo, hi] = strip_inner(l);
  if (k == chain_kind::border) return {l == 1 ? 1e-3 : lo, hi};  // region 1: tan a / a -> 1 as a -> 0, a = 0 is not in the strip
  const double left = (I(2 * l - 1) * constant_pi<I>() / I(4)).upper();  // (l-1) pi/2 + pi/4
  return {std::nextafter(left, INFINITY), hi};
}

std::string chain_guarantee_text(chain_kind k, int l) {
  switch (k) {
    case chain_kind::border: return std::string("the graph of b = ") + (l % 2 ? "tan a / a" : "-cot a / a") + " (|A| = 1, (5.4)) over each a-cell lies in its box";
    case chain_kind::resonance: return "the graph of b = -cot 2a / a (A = 0, 4 lambda = " + std::to_string(2 * l - 1) + ") over each a-cell lies in its box";
    case chain_kind::delta_zero:
      return "delta < 0 on the whole bottom edge and delta > 0 on the whole top edge of each box (double intervals, thick edges): "
             "every vertical line of the box meets delta = 0";
  }
  return "";
}

const char* chain_kind_text(chain_kind k) {
  switch (k) {
    case chain_kind::border: return "border";
    case chain_kind::resonance: return "resonance";
    case chain_kind::delta_zero: return "delta_zero";
  }
  return "";
}

bool chain_box_holds(chain_kind k, int l, const curve_box& b) {
  if (!(b.a_lo < b.a_hi) || !(b.b_lo <= b.b_hi)) return false;
  if (k == chain_kind::delta_zero) {
    const auto [s_lo, s_hi] = strip_inner(l);
    return b.a_lo >= s_lo && b.a_hi <= s_hi && b.b_lo > 0 && edge_sign(b.a_lo, b.a_hi, b.b_lo) == -1 && edge_sign(b.a_lo, b.a_hi, b.b_hi) == 1;
  }
  const auto [d_lo, d_hi] = explicit_domain(k, l);
  const auto f = explicit_curve(k, l);
  return b.a_lo >= d_lo && b.a_hi <= d_hi && certainly_at_least(f(I(b.a_lo)), b.b_lo) && certainly_at_most(f(I(b.a_hi)), b.b_hi);
}

}  // namespace diskcert
