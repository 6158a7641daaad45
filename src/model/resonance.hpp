#pragma once
// The resonance curves 4 lambda = n of the paper (Section 6): in region l the branch of
//     phi(a) = a b + cot 2a = 0,    (l-1) pi/2 + pi/4 < a < l pi/2,
// on which A = 0, lambda = (2l-1)/4 and n = 2l-1.
//
// resonance_abscissa<I>(l, b) returns an enclosure of the a of that branch for every b
// in the box b (b >= 0; at b = 0 the root is a = (2l-1) pi/4, the branch's closed left end, where
// the small-b tail starts), together with the proof data.
// Existence and uniqueness in the returned box: the interval Newton operator
//     N(X) = m - phi(m) / phi'(X),   phi'(a) = b - 2 / sin^2 2a,
// satisfies N(X0) inside the interior of X0 for the first box X0 (so X0 holds exactly
// one root, for each b), and later boxes are N(X) intersected with X.
// Uniqueness on the whole branch (the reason no other root is searched for): on the
// branch -cot 2a is convex and increasing from 0 to +inf while a b is linear and
// positive, so phi is concave, positive at the left end and -> -inf at the right end,
// hence has exactly one zero.  The Newton boxes are kept inside the strip ((l-1) pi/2, l pi/2),
// not the branch: for b >= 0, phi = ab + cot 2a > 0 on the strip's first half (cot 2a > 0 there,
// and ab > 0 at its end a = (2l-1) pi/4 unless b = 0), so a root in the strip is the branch's root
// (or, for b = 0, its end).  Errors (b not > 0, l < 1, verification failure) throw
// std::invalid_argument / std::runtime_error.
#include <cmath>
#include <stdexcept>
#include <string>

#include "interval/interval.hpp"
#include "interval/sign.hpp"

namespace diskcert {

template <class I>
struct resonance_root {
  I a;
  I X0;                 // the box on which N(X0) subset int(X0) was checked
  int newton_steps = 0;
  bool existence_and_uniqueness = false;
};

// The resonance curve A = 0 as a graph over a: b = -cot 2a / a (on the branch of region l).
template <class I>
I resonance_curve_b(const I& a) {
  const I t = I(2) * a;
  return -(cos(t) / (sin(t) * a));
}

template <class I>
I resonance_phi(const I& a, const I& b) {
  const I t = I(2) * a;
  return a * b + cos(t) / sin(t);
}

template <class I>
I resonance_phi_derivative(const I& a, const I& b) {
  return b - I(2) / boost::numeric::square(sin(I(2) * a));
}

namespace detail {
// A floating-point approximation (not a bound) of the root for b = mid(b), by bisection.
inline long double resonance_guess(int l, long double b) {
  const long double pi = 3.14159265358979323846264338327950288L;
  long double lo = (l - 1) * pi / 2 + pi / 4, hi = l * pi / 2;
  for (int i = 0; i < 200; ++i) {
    const long double m = (lo + hi) / 2;
    if (m <= lo || m >= hi) break;
    const long double phi = m * b + std::cos(2 * m) / std::sin(2 * m);
    (phi > 0 ? lo : hi) = m;
  }
  return (lo + hi) / 2;
}
}  // namespace detail

template <class I>
resonance_root<I> resonance_abscissa(int l, const I& b) {
  if (l < 1) throw std::invalid_argument("region must be an integer >= 1");
  if (!(b.lower() >= 0)) throw std::invalid_argument("b must be >= 0");
  const I pi = constant_pi<I>();
  const I strip_lo = I(l - 1) * pi / I(2), branch_hi = I(l) * pi / I(2);
  const long double guess = detail::resonance_guess(l, static_cast<long double>(mid_estimate(b)));
  const I m0(static_cast<double>(guess));
  resonance_root<I> out;
  // Initial radius: floating-point error plus the spread of the root over the b box.
  const double dphi = std::fabs(mid_estimate(resonance_phi_derivative(m0, b)));
  double r = std::ldexp(1.0, -40) * std::fabs(static_cast<double>(guess)) +
             2.0 * static_cast<double>(guess) * radius_upper(b) / std::max(dphi, 1e-300);
  I X = m0;
  bool ok = false;
  for (int attempt = 0; attempt < 60 && !ok; ++attempt, r *= 4) {
    X = m0 + I(-r, r);
    if (!certainly_between(X, strip_lo, branch_hi)) {
      // keep the box inside the open strip
      X = I(std::max(X.lower(), strip_lo.upper()), std::min(X.upper(), branch_hi.lower()));
    }
    // the theorem's preconditions: the expansion point m0 inside X (the mean value theorem links
    // phi(m0) to a root in X only then), X non-degenerate
    if (!(X.lower() < X.upper() && boost::numeric::in(m0.lower(), X) && boost::numeric::in(m0.upper(), X))) continue;
    const I d = resonance_phi_derivative(X, b);
    if (possibly_zero(d)) continue;
    const I N = m0 - resonance_phi(m0, b) / d;
    if (inside_interior(N, X)) {
      out.X0 = X;
      X = N;
      ok = true;
    }
  }
  if (!ok) throw std::runtime_error("could not verify the resonance root for region " + std::to_string(l));
  out.existence_and_uniqueness = true;
  // Quadratic refinement until the width stops shrinking.
  for (int it = 0; it < 100; ++it) {
    const I m = midpoint_interval(X);
    const I d = resonance_phi_derivative(X, b);
    I N = m - resonance_phi(m, b) / d;
    if (!boost::numeric::overlap(N, X)) throw std::runtime_error("interval Newton left the verified box (internal error)");
    N = boost::numeric::intersect(N, X);
    ++out.newton_steps;
    const bool shrunk = log2_radius(N) < log2_radius(X) - 0.4;
    X = N;
    if (!shrunk) break;
  }
  out.a = X;
  return out;
}

}  // namespace diskcert
