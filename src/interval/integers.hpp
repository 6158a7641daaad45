#pragma once
// Integers from enclosures, proved in range or refused.
//
// integers_in(x, lo, hi): every integer k in the enclosure x, when x is finite, |x| < 2^52 and
//   every such k lies in [lo, hi]; nullopt otherwise (refused: too large to be placed, or out of
//   the caller's range).  Each k is checked against x in the arithmetic of x (k is exactly
//   representable), and the search window [round(lower) - 1, round(upper) + 1] holds every integer
//   of x because a double estimate of an endpoint below 2^52 is within 1/2 of it.
// strict_floor_in(x, lo, hi): the integer k with k < x < k + 1 for every point of x, when it exists
//   and lies in [lo, hi] (lower(x) > k and upper(x) < k + 1 checked in the arithmetic of x);
//   nullopt otherwise.
#include <cmath>
#include <optional>
#include <vector>

#include "interval/interval.hpp"
#include "interval/sign.hpp"

namespace diskcert {

namespace detail {
template <class I>
bool placeable(const I& x) {
  constexpr double limit = 0x1p52;
  const double lo = mid_estimate(I(x.lower())), hi = mid_estimate(I(x.upper()));
  return std::isfinite(lo) && std::isfinite(hi) && std::fabs(lo) < limit && std::fabs(hi) < limit;
}
}  // namespace detail

template <class I>
std::optional<std::vector<long long>> integers_in(const I& x, long long lo, long long hi, int max_count = 8) {
  if (!detail::placeable(x)) return std::nullopt;
  const double first = std::ceil(mid_estimate(I(x.lower()))) - 1, last = std::floor(mid_estimate(I(x.upper()))) + 1;
  if (last - first > max_count + 2) return std::nullopt;
  std::vector<long long> out;
  for (double k = first; k <= last; ++k) {
    if (!boost::numeric::in(I(k).lower(), x)) continue;
    if (k < static_cast<double>(lo) || k > static_cast<double>(hi)) return std::nullopt;
    out.push_back(static_cast<long long>(k));  // exact: |k| < 2^52 + 2 and k in [lo, hi]
  }
  return out;
}

template <class I>
std::optional<long long> strict_floor_in(const I& x, long long lo, long long hi) {
  if (!detail::placeable(x)) return std::nullopt;
  const double k = std::floor(mid_estimate(I(x.lower())));
  if (!certainly_between(x, I(k), I(k + 1))) return std::nullopt;
  if (k < static_cast<double>(lo) || k > static_cast<double>(hi)) return std::nullopt;
  return static_cast<long long>(k);
}

}  // namespace diskcert
