#pragma once
// Section 5 of the paper: the linear problem.  All functions return enclosures of the
// exact quantity for every (a, b) in the given boxes.
//
//   A(a, b)        = cos 2a + a b sin 2a                                     (5.3)
//   strip l        : (l-1) pi/2 < a < l pi/2
//   lambda(A, l)   = arccos(A)/(2 pi) + (l-1)/2   (l odd)
//                  = -arccos(A)/(2 pi) + l/2      (l even)                  (5.5)
//   X(v)           : the fundamental matrix (5.2) with the misprints of the source
//                    corrected as in MODEL.md section 6 (x11 = f3^(-1/2)(cos s + ab sin s)).
#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>

#include "interval/eigen_support.hpp"
#include "interval/integers.hpp"
#include "interval/interval.hpp"

namespace diskcert {

template <class I>
I monodromy_half_trace(const I& a, const I& b) {
  const I two_a = I(2) * a;
  return cos(two_a) + a * b * sin(two_a);
}

// The regions diskcert computes in, the same for every command: 1 .. max_region.
constexpr int max_region = 100000;

// The strip index l with (l-1) pi/2 < a < l pi/2 for every a in the box, or nullopt if the
// box touches a line a = k pi/2 (then the region cannot be decided at this precision).  A box
// that lies in a strip beyond max_region, or too far out to be placed, is refused
// (std::invalid_argument): the index is proved in range before it becomes an int.
template <class I>
std::optional<int> strip_of(const I& a) {
  if (!certainly_positive(a)) return std::nullopt;
  const I q = I(2) * a / constant_pi<I>();
  const auto fl = strict_floor_in(q, 0, (1LL << 52));
  if (!fl) {
    if (detail::placeable(q)) return std::nullopt;  // the box meets a border (or spans several strips)
    throw std::invalid_argument("a is too large to place it in a region at this precision (diskcert computes regions 1 to " + std::to_string(max_region) + ")");
  }
  if (*fl + 1 > max_region)
    throw std::invalid_argument("a lies in region " + std::to_string(*fl + 1) + "; diskcert computes regions 1 to " + std::to_string(max_region));
  return static_cast<int>(*fl + 1);  // in [1, max_region]
}

// The border |A| = 1 of region l as a graph over its strip, (5.4): b = tan a / a (l odd),
// b = -cot a / a (l even); the region lies below it.
template <class I>
I region_border_b(int l, const I& a) {
  if (l % 2 == 1) return tan(a) / a;
  return -(cos(a) / (sin(a) * a));
}

// sin(2 pi lambda) = (-1)^(l-1) sqrt(1 - A^2): exact identity given (5.5), and much
// tighter than evaluating sin of an enclosure of lambda.
template <class I>
I sin_two_pi_lambda(const I& A, int l) {
  const I s = sqrt((I(1) - A) * (I(1) + A));
  return (l % 2 == 1) ? s : -s;
}

template <class I>
I characteristic_exponent(const I& A, int l) {
  const I t = acos(A) / (I(2) * constant_pi<I>());
  return (l % 2 == 1) ? t + I(l - 1) / I(2) : I(l) / I(2) - t;
}

// kappa = (sin 2 pi lambda / sin 2a)^(1/2), (6.3).  In region l both sines have the sign
// (-1)^(l-1), so the quotient is positive; a box too close to a border (sin 2a or
// sin 2 pi lambda near 0) is rejected rather than given a meaningless enclosure.
// kappa_squared_of: the quotient itself, checked positive; kappa_of: its square root.
template <class I>
I kappa_squared_of(const I& sin2pilambda, const I& a) {
  const I q = sin2pilambda / sin(I(2) * a);
  if (!(lower_of(q) > 0)) throw std::domain_error("kappa: sin 2 pi lambda / sin 2a is not certainly positive (too close to a region border)");
  return q;
}
template <class I>
I kappa_of(const I& sin2pilambda, const I& a) {
  return sqrt(kappa_squared_of(sin2pilambda, a));
}

// On the resonance curve of region l: sin 2 pi lambda = sin((2l-1) pi/2) = (-1)^(l-1) exactly.
template <class I>
I resonant_kappa(const I& a, int l) {
  return kappa_of(I(l % 2 == 1 ? 1 : -1), a);
}

}  // namespace diskcert
