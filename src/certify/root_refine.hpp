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
// Steps: a floating-point Newton estimate from a first-order jet at the midpoint, and a small
// bracket around it that is accepted only if g has the same certified signs at its ends as at
// the ends of the current bracket (so the zero is inside, and it is the same zero: brackets only
// shrink inside the initial one, on which the zero is unique); bisection as the fallback.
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
root_result<I> refine_root(int l, curve_fn k, const I& bracket, double log2_width, bool final_derivative = true) {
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
  // g and g' at a point from a first-order jet (the derivative of g+- through rho = sqrt(d^2+e^2))
  const auto value_and_slope = [&](const I& x, double& g, double& dg) {
    const curve_jet<I> j = resonance_curve_jet(l, x, 1);
    const I rho = rho_of(j.d[0], j.e[0]);
    const I drho = (j.d[0] * j.d[1] + j.e[0] * j.e[1]) / rho;
    const I gv = ki == 0 ? j.delta[0] + rho : (ki == 1 ? j.delta[0] - rho : j.delta[0]);
    const I gd = ki == 0 ? j.delta[1] + drho : (ki == 1 ? j.delta[1] - drho : j.delta[1]);
    g = mid_estimate(gv);
    dg = mid_estimate(gd);
  };
  // [c - pad, c + pad], clipped to X, replaces X if it is narrower and g has at its ends the
  // certified signs of X's ends (so it holds the same zero).
  enum { accepted_bracket = 1, undecided_end = 0, wrong_side = -1, not_narrower = -2 };
  const auto try_bracket = [&](const I& c, const I& pad) -> int {
    const I cand(std::max((c - pad).lower(), X.lower()), std::min((c + pad).upper(), X.upper()));
    if (!(cand.lower() < cand.upper()) || !(log2_radius(cand) < log2_radius(X) - 0.5)) return not_narrower;
    I ga(0), gb(0);
    const int sa = sign_at(I(cand.lower()), ga), sb = sign_at(I(cand.upper()), gb);
    if (sa == s_p && sb == s_q) {
      X = cand;
      g_p = ga;
      g_q = gb;
      return accepted_bracket;
    }
    return (sa == 0 || sb == 0) ? undecided_end : wrong_side;
  };
  for (int it = 0; it < 300 && log2_radius(X) + 1 > log2_width; ++it) {
    ++r.steps;
    const I m(median(X));
    bool accepted = false;
    // Newton estimate from the midpoint (floating point: a guess, verified below by signs)
    double g = 0, dg = 0;
    try { value_and_slope(m, g, dg); } catch (const std::exception&) { dg = 0; }
    if (dg != 0 && std::isfinite(g / dg)) {
      const double newton = -g / dg;
      const I x = m + I(newton);
      // a small bracket around the estimate: quadratic convergence puts the zero within
      // about step^2 * |g''/g'|; start from |newton| / 2^12 plus a few ulps and widen
      const I ulps = I(1) / boost::numeric::pow(I(2), static_cast<int>(interval_traits<I>::precision()) - 24) *
                     I(std::max(1.0, std::fabs(mid_estimate(m))));
      double rad = std::max(std::fabs(newton) * std::ldexp(1.0, -12), 0.0);
      for (int w = 0; w < 6 && !accepted; ++w, rad *= 64) {
        const int t = try_bracket(x, I(rad) + ulps);
        if (t == not_narrower) break;
        accepted = t == accepted_bracket;  // otherwise (an end too close to the zero, or on the wrong side): widen
      }
    }
    if (!accepted) {  // bisection at the midpoint
      I gm(0);
      const int s_m = sign_at(m, gm);
      if (s_m == 0) {
        // The zero is within the enclosure's resolution of m (after Newton steps the bracket is
        // centred on it).  Shrink symmetrically around m while both ends keep their signs.
        bool shrunk = false;
        for (I d = I(radius_upper(X)) / I(2); log2_radius(X) + 1 > log2_width; d = d / I(8)) {
          if (try_bracket(m, d) != accepted_bracket) break;
          shrunk = true;
        }
        if (!shrunk) {
          r.note = "sign undecided near the zero: precision too low";
          r.bracket = X;
          return r;
        }
        continue;
      }
      if (s_m == s_p) { X = I(m.lower(), X.upper()); g_p = gm; }
      else { X = I(X.lower(), m.upper()); g_q = gm; }
    }
  }
  r.bracket = X;
  r.g_lo = g_p;
  r.g_hi = g_q;
  // uniqueness, stated on the final bracket itself (it holds already on the initial bracket);
  // the caller may check it in a cheaper arithmetic on an outward rounding of the bracket
  if (!final_derivative) {
    r.ok = log2_radius(X) + 1 <= log2_width;
    if (!r.ok) r.note = "width not reached";
    return r;
  }
  r.derivative = curve_sample(l, X, 0, 1).derivative[ki];
  if (boost::numeric::zero_in(r.derivative)) {
    r.note = "derivative over the final bracket encloses 0";
    return r;
  }
  r.ok = log2_radius(X) + 1 <= log2_width;
  if (!r.ok) r.note = "width not reached";
  return r;
}

}  // namespace diskcert
