#pragma once
// Certified refinement of a simple zero of a real function of one variable, generic over the
// function.
//
// refine_root<I>(f, bracket, log2_width, final_derivative): given a bracket [p, q] (p, q exactly
// representable in I) on which f has certified opposite signs at p and q, returns a sub-bracket
// [p', q'] of width <= 2^log2_width (when status == ok) with, checked on the final bracket:
//   existence  : f(p') and f(q') have certified opposite signs (point evaluations at the exactly
//                representable p', q'), so [p', q'] holds a zero;
//   uniqueness : (final_derivative) an enclosure of f' over the WHOLE bracket [p', q'] excludes 0,
//                so f is strictly monotone there and the zero is unique in [p', q'].
// Without final_derivative the caller proves uniqueness itself (prove_unique_zero below).
// Steps: a floating-point Newton estimate (a guess, never trusted), and a small bracket around it
// that is accepted only if f has the same certified signs at its ends as at the ends of the
// current bracket (so brackets only shrink, and always hold a zero); bisection as the fallback.
// If the arithmetic cannot decide a sign, the status says so (the caller raises the precision and
// calls again from the last bracket).
//
// The function object F provides
//   I value(const I& x) const;                              // x a point box; may throw
//   bool estimate(const I& x, double& g, double& dg) const; // floating-point f(x), f'(x); may throw
//   I derivative(const I& X) const;                         // enclosure of f' over the box X
#include <cmath>
#include <string>

#include "roots/decide.hpp"
#include "interval/decimal.hpp"

namespace diskcert {

enum class root_status { ok, no_sign_change, sign_undecided, width_not_reached, derivative_encloses_zero };
inline const char* root_status_text(root_status s) {
  switch (s) {
    case root_status::ok: return "certified";
    case root_status::no_sign_change: return "no certified sign change at the ends of the initial bracket";
    case root_status::sign_undecided: return "sign undecided near the zero: precision too low";
    case root_status::width_not_reached: return "width not reached";
    case root_status::derivative_encloses_zero: return "derivative over the final bracket encloses 0";
  }
  return "";
}

template <class I>
struct root_result {
  root_status status = root_status::no_sign_change;
  bool ok() const { return status == root_status::ok; }
  I bracket;             // [p', q'] (the initial bracket if no sign change was certified)
  I g_lo, g_hi;          // f at p' and at q'
  I derivative;          // f' over the bracket (final_derivative only)
  int steps = 0;
};

namespace detail {
// The refinement state: the current bracket X with the certified signs and values at its ends.
template <class I, class F>
struct bracket_state {
  const F& f;
  I X;
  int s_p = 0, s_q = 0;
  I g_p{0}, g_q{0};
  int sign_at(const I& x, I& g) const {
    g = f.value(x);
    return certain_sign(g);
  }
  enum try_result { accepted = 1, undecided_end = 0, wrong_side = -1, not_narrower = -2 };
  // [c - pad, c + pad], clipped to X, replaces X if it is narrower and f has at its ends the
  // certified signs of X's ends (so it holds a zero).
  try_result try_bracket(const I& c, const I& pad) {
    const I cand(std::max((c - pad).lower(), X.lower()), std::min((c + pad).upper(), X.upper()));
    if (!(cand.lower() < cand.upper()) || !(log2_radius(cand) < log2_radius(X) - 0.5)) return not_narrower;
    I ga(0), gb(0);
    const int sa = sign_at(I(cand.lower()), ga), sb = sign_at(I(cand.upper()), gb);
    if (sa == s_p && sb == s_q) {
      X = cand;
      g_p = ga;
      g_q = gb;
      return accepted;
    }
    return (sa == 0 || sb == 0) ? undecided_end : wrong_side;
  }
  // One Newton guess from the midpoint m, verified by signs.
  bool newton_step(const I& m) {
    double g = 0, dg = 0;
    try { if (!f.estimate(m, g, dg)) dg = 0; } catch (const std::exception&) { dg = 0; }
    if (dg == 0 || !std::isfinite(g / dg)) return false;
    const double newton = -g / dg;
    const I x = m + I(newton);
    // a small bracket around the estimate: quadratic convergence puts the zero within about
    // step^2 * |f''/f'|; start from |newton| / 2^12 plus a few ulps and widen
    const I ulps = I(1) / boost::numeric::pow(I(2), static_cast<int>(interval_traits<I>::precision()) - 24) *
                   I(std::max(1.0, std::fabs(mid_estimate(m))));
    double rad = std::fabs(newton) * std::ldexp(1.0, -12);
    for (int w = 0; w < 6; ++w, rad *= 64) {
      const try_result t = try_bracket(x, I(rad) + ulps);
      if (t == not_narrower) return false;
      if (t == accepted) return true;  // otherwise (an end too close to the zero, or on the wrong side): widen
    }
    return false;
  }
};
}  // namespace detail

template <class I, class F>
root_result<I> refine_root(const F& f, const I& bracket, double log2_width, bool final_derivative = true) {
  using boost::numeric::median;
  root_result<I> r;
  r.bracket = bracket;
  detail::bracket_state<I, F> st{f, bracket};
  st.s_p = st.sign_at(I(bracket.lower()), st.g_p);
  st.s_q = st.sign_at(I(bracket.upper()), st.g_q);
  if (st.s_p == 0 || st.s_q == 0 || st.s_p == st.s_q) {
    r.status = root_status::no_sign_change;
    return r;
  }
  for (int it = 0; it < 300 && log2_radius(st.X) + 1 > log2_width; ++it) {
    ++r.steps;
    const I m(median(st.X));
    if (st.newton_step(m)) continue;
    I gm(0);
    const int s_m = st.sign_at(m, gm);
    if (s_m == 0) {
      // The zero is within the enclosure's resolution of m (after Newton steps the bracket is
      // centred on it).  Shrink symmetrically around m while both ends keep their signs.
      bool shrunk = false;
      for (I d = I(radius_upper(st.X)) / I(2); log2_radius(st.X) + 1 > log2_width; d = d / I(8)) {
        if (st.try_bracket(m, d) != detail::bracket_state<I, F>::accepted) break;
        shrunk = true;
      }
      if (!shrunk) {
        r.status = root_status::sign_undecided;
        r.bracket = st.X;
        r.g_lo = st.g_p;
        r.g_hi = st.g_q;
        return r;
      }
      continue;
    }
    if (s_m == st.s_p) { st.X = I(m.lower(), st.X.upper()); st.g_p = gm; }
    else { st.X = I(st.X.lower(), m.upper()); st.g_q = gm; }
  }
  r.bracket = st.X;
  r.g_lo = st.g_p;
  r.g_hi = st.g_q;
  if (final_derivative && !prove_unique_zero(f, st.X, r.derivative)) {
    r.status = root_status::derivative_encloses_zero;
    return r;
  }
  r.status = log2_radius(st.X) + 1 <= log2_width ? root_status::ok : root_status::width_not_reached;
  return r;
}

}  // namespace diskcert
