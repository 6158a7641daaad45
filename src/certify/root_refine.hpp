#pragma once
// Certified refinement of a simple zero of one curve function (curve_functions.hpp).
//
// refine_root<I>(l, k, bracket, W): given a bracket [p, q] (p, q exactly representable in I)
// on which g_k has certified opposite signs at p and q and a derivative enclosure excluding 0
// (so exactly one zero), returns a sub-bracket [p', q'] of width <= W with the same two
// properties, checked again at the end:
//   existence  : g_k(p') and g_k(q') have certified opposite signs (point evaluations at
//                the exactly representable p', q');
//   uniqueness : g_k' over [p', q'] (second-order centred form, curve_sample) excludes 0.
// Steps are interval Newton steps N = m - g(m)/g'(X) intersected with X and widened a little,
// with bisection as the fallback; each accepted bracket is re-checked by signs.
// If the arithmetic cannot decide a sign, ok = false and `note` says so (the caller raises
// the precision and calls again from the last bracket).
#include <cmath>
#include <string>

#include "certify/curve_functions.hpp"
#include "interval/decimal.hpp"

namespace diskcert {

template <class I>
struct root_result {
  bool ok = false;
  I bracket;             // [p', q']
  I g_lo, g_hi;          // g at p' and at q'
  I derivative;          // g' over the bracket
  int steps = 0;
  std::string note;
};

template <class I>
root_result<I> refine_root(int l, curve_fn k, const I& bracket, double log2_width) {
  using boost::numeric::median;
  const int ki = static_cast<int>(k);
  root_result<I> r;
  I X = bracket;
  const auto sign_at = [&](const I& x, I& g) {
    g = curve_point(l, x).g[ki];
    return certain_sign(g);
  };
  I g_p(0), g_q(0);
  const int s_p = sign_at(I(X.lower()), g_p), s_q = sign_at(I(X.upper()), g_q);
  if (s_p == 0 || s_q == 0 || s_p == s_q) {
    r.note = "no certified sign change at the ends of the initial bracket";
    return r;
  }
  for (int it = 0; it < 200 && log2_radius(X) + 1 > log2_width; ++it) {
    ++r.steps;
    const I m(median(X));
    I gm(0);
    const int s_m = sign_at(m, gm);
    I next = X;
    bool accepted = false;
    // Newton proposal
    try {
      const I dX = curve_sample(l, X).derivative[ki];
      if (!boost::numeric::zero_in(dX)) {
        const I N = boost::numeric::intersect(m - gm / dX, X);
        // widen by a quarter of its width plus 2^(24 - precision) |m|: far enough from the zero
        // for the signs at the new ends to be decidable in this arithmetic
        const I ulps = I(1) / boost::numeric::pow(I(2), static_cast<int>(interval_traits<I>::precision()) - 24) *
                       I(std::max(1.0, std::fabs(mid_estimate(m))));
        const I pad = (N - I(median(N))) * I(0.25) + I(-ulps.upper(), ulps.upper());
        I cand = N + pad;
        cand = I(std::max(cand.lower(), X.lower()), std::min(cand.upper(), X.upper()));
        I ga(0), gb(0);
        const int sa = sign_at(I(cand.lower()), ga), sb = sign_at(I(cand.upper()), gb);
        if (sa == s_p && sb == s_q && cand.lower() < cand.upper() && log2_radius(cand) < log2_radius(X) - 0.5) {
          next = cand;
          g_p = ga;
          g_q = gb;
          accepted = true;
        }
      }
    } catch (const std::exception&) {
      // fall through to bisection
    }
    if (!accepted) {  // bisection at the midpoint, whose sign we know
      if (s_m == 0) {
        r.note = "sign undecided at a bisection point: precision too low";
        r.bracket = X;
        return r;
      }
      if (s_m == s_p) { next = I(m.lower(), X.upper()); g_p = gm; }
      else { next = I(X.lower(), m.upper()); g_q = gm; }
    }
    X = next;
  }
  r.bracket = X;
  r.g_lo = g_p;
  r.g_hi = g_q;
  // final uniqueness check on the bracket itself
  r.derivative = curve_sample(l, X).derivative[ki];
  if (boost::numeric::zero_in(r.derivative)) {
    r.note = "derivative over the final bracket encloses 0";
    return r;
  }
  r.ok = log2_radius(X) + 1 <= log2_width;
  if (!r.ok) r.note = "width not reached";
  return r;
}

}  // namespace diskcert
