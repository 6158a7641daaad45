#pragma once
// Rigorous m-point Gauss-Legendre rules on [-1, 1].
//
// gauss_legendre<I>(m) returns enclosures x_i of the m roots of the Legendre polynomial
// P_m and enclosures w_i of the weights w_i = 2 / ((1 - x_i^2) P_m'(x_i)^2).
// Guarantee: each exact node lies in its x_i and each exact weight in its w_i; the node boxes
// are pairwise disjoint (verify_distinct_nodes), so the m boxes hold the m distinct roots.
// Method (as Arb's arb_hypgeom_legendre_p_ui_root): a Newton iteration in plain MPFR (with
// the precision doubled at each step, no enclosure: it only chooses where to look) gives an
// approximation t; the interval Newton operator
//     N(X) = t - P_m(t) / P_m'(X),   X = [t - r, t + r]
// is evaluated with P_m, P_m' from the three-term recurrence in interval arithmetic;
// N(X) inside the interior of X proves that X holds exactly one root (and the root lies
// in N(X)).  The roots are symmetric, so only the non-negative ones are computed; for
// odd m the middle node is exactly 0.  A failure to verify throws std::runtime_error.
// The interval recurrence widens by up to a factor 3 per step near x = 1 (wrapping), so the
// rule is computed in MPFR intervals with 2 m + 40 guard bits and then rounded outward to
// the target type, and P' over a box is taken in mean-value form: tight nodes and
// weights at any m.
// Rules are cached per thread by (m, precision).
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "interval/ddball.hpp"
#include "interval/interval.hpp"
#include "interval/sign.hpp"

namespace diskcert {

template <class I>
struct gl_rule {
  int m = 0;
  std::vector<I> nodes;    // ascending
  std::vector<I> weights;
};

namespace detail {
// P_m(x) and P_m'(x) by the recurrences
//   P_{k+1} = alpha_k x P_k - beta_k P_{k-1},
//   P'_{k+1} = alpha_k (P_k + x P'_k) - beta_k P'_{k-1},
// alpha_k = (2k+1)/(k+1), beta_k = k/(k+1) (enclosures, computed once per rule).
template <class I>
struct legendre_recurrence {
  std::vector<I> alpha, beta;
  explicit legendre_recurrence(int m) {
    for (int k = 1; k < m; ++k) {
      alpha.push_back(I(2 * k + 1) / I(k + 1));
      beta.push_back(I(k) / I(k + 1));
    }
    second_bound = I(m - 1) * I(m) * I(m + 1) * I(m + 2) / I(8);
  }
  int degree() const { return static_cast<int>(alpha.size()) + 1; }
  std::pair<I, I> operator()(const I& x) const {
    I p0(1), p1 = x, d0(0), d1(1);
    for (size_t k = 0; k < alpha.size(); ++k) {
      I p2 = alpha[k] * x * p1 - beta[k] * p0;
      I d2 = alpha[k] * (p1 + x * d1) - beta[k] * d0;
      p0 = std::move(p1); p1 = std::move(p2); d0 = std::move(d1); d1 = std::move(d2);
    }
    return {p1, d1};
  }
  // P_m'' over x, with P''_{k+1} = alpha_k (2 P'_k + x P''_k) - beta_k P''_{k-1}.
  I second_derivative(const I& x) const {
    I p0(1), p1 = x, d0(0), d1(1), s0(0), s1(0);
    for (size_t k = 0; k < alpha.size(); ++k) {
      I p2 = alpha[k] * x * p1 - beta[k] * p0;
      I d2 = alpha[k] * (p1 + x * d1) - beta[k] * d0;
      I s2 = alpha[k] * (I(2) * d1 + x * s1) - beta[k] * s0;
      p0 = std::move(p1); p1 = std::move(p2); d0 = std::move(d1); d1 = std::move(d2); s0 = std::move(s1); s1 = std::move(s2);
    }
    return s1;
  }
  // P_m' over the box X from P'(c) = dc at a point c, by the mean-value form P'(c) + P''(xi) (X - c).
  // Inside [-1, 1], |P_m''| <= P_m''(1) = (m-1) m (m+1) (m+2) / 8: P_m'' is 3 times the Gegenbauer
  // polynomial C_{m-2}^{(5/2)}, and |C_n^(lambda)| attains its maximum on [-1, 1] at x = 1 for
  // lambda > 0 (Szego, Orthogonal Polynomials, Theorem 7.33.1), so one recurrence at the point c
  // suffices, c not necessarily inside X (the bound holds on all of [-1, 1], so the form needs only
  // X and c in it).  Outside [-1, 1], P''(hull(X, c)) by its own recurrence.  The direct recurrence
  // over X widens like 3^m * width(X); this form like width(X) times a fixed bound.
  I derivative_near(const I& dc, const I& c, const I& X) const {
    const I H = boost::numeric::hull(X, c);
    const I second = certainly_at_least(H, -1) && certainly_at_most(H, 1) ? I(-second_bound.upper(), second_bound.upper()) : second_derivative(H);
    return dc + second * (X - c);
  }
  I second_bound = I(0);  // P_m''(1), set by the constructor
};
}  // namespace detail

namespace detail {

// The k-th largest root of P_m to about `bits` bits, as a plain MPFR number (not an enclosure: it
// only chooses where the proof looks).  Tricomi's approximation, Newton in long double, then Newton
// in MPFR with the precision doubled at each step (quadratic convergence) and two steps at `bits`.
// Raw MPFR with preallocated variables: no allocation per operation.
inline void approximate_root(int m, int k, mpfr_prec_t bits, mpfr_ptr out) {
  long double x = std::cos(M_PI * (k - 0.25) / (m + 0.5));
  for (int it = 0; it < 100; ++it) {
    long double p0 = 1, p1 = x;
    for (int j = 1; j < m; ++j) { const long double p2 = ((2 * j + 1) * x * p1 - j * p0) / (j + 1); p0 = p1; p1 = p2; }
    const long double dx = (p1 * (x * x - 1)) / (m * (x * p1 - p0));  // P/P' with P' = m (x P - P_{m-1}) / (x^2 - 1)
    x -= dx;
    if (std::fabs(dx) < 1e-19L) break;
  }
  mpfr_scratch p0(bits), p1(bits), p2(bits), t(bits), u(bits);
  mpfr_set_prec(out, bits);
  mpfr_set_ld(out, x, MPFR_RNDN);
  std::vector<mpfr_prec_t> ladder{bits, bits};
  for (mpfr_prec_t q = bits; q > 64; q = q / 2 + 1) ladder.push_back(q / 2 + 1);
  for (auto it = ladder.rbegin(); it != ladder.rend(); ++it) {
    for (mpfr_ptr v : {p0.v, p1.v, p2.v, t.v, u.v}) mpfr_set_prec(v, *it);
    mpfr_set_ui(p0.v, 1, MPFR_RNDN);
    mpfr_set(p1.v, out, MPFR_RNDN);
    for (int j = 1; j < m; ++j) {  // p2 = ((2j+1) x p1 - j p0) / (j+1)
      mpfr_mul(t.v, out, p1.v, MPFR_RNDN);
      mpfr_mul_ui(t.v, t.v, static_cast<unsigned long>(2 * j + 1), MPFR_RNDN);
      mpfr_mul_ui(u.v, p0.v, static_cast<unsigned long>(j), MPFR_RNDN);
      mpfr_sub(t.v, t.v, u.v, MPFR_RNDN);
      mpfr_div_ui(p2.v, t.v, static_cast<unsigned long>(j + 1), MPFR_RNDN);
      mpfr_swap(p0.v, p1.v);
      mpfr_swap(p1.v, p2.v);
    }
    // dx = P (x^2 - 1) / (m (x P - P_{m-1}))
    mpfr_sqr(t.v, out, MPFR_RNDN);
    mpfr_sub_ui(t.v, t.v, 1, MPFR_RNDN);
    mpfr_mul(t.v, t.v, p1.v, MPFR_RNDN);
    mpfr_mul(u.v, out, p1.v, MPFR_RNDN);
    mpfr_sub(u.v, u.v, p0.v, MPFR_RNDN);
    mpfr_mul_ui(u.v, u.v, static_cast<unsigned long>(m), MPFR_RNDN);
    mpfr_div(t.v, t.v, u.v, MPFR_RNDN);
    mpfr_sub(out, out, t.v, MPFR_RNDN);
  }
}

// A root of P near t proved by interval Newton: N(X) = t - P(t) / P'(X) inside the interior of
// X = [t - r, t + r] proves that X holds exactly one root, and the root lies in N(X); nullopt when no
// box of the 60 tried (radius from 4 Newton steps, times 4 each time) passes.  Generic over the
// function: legendre(x) gives (P(x), P'(x)) at a point, legendre.derivative_near(P'(t), t, X) an
// enclosure of P' over X (for P_m: from the one recurrence at t in mean-value form, so every attempt
// reuses it).  Tested also on functions with known answers (a root, no root).
template <class I>
struct verified_root {
  I node;        // N(X): holds the root
  I derivative;  // P' over the node box (mean-value form about t)
};
template <class I, class P>
std::optional<verified_root<I>> newton_verified_root(const P& legendre, const I& t, mpfr_prec_t prec) {
  const auto [pt, dt] = legendre(t);
  I r = abs(pt) / abs(dt) * I(4) + I(1) / boost::numeric::pow(I(2), static_cast<int>(prec) - 8);
  for (int attempt = 0; attempt < 60; ++attempt, r = r * I(4)) {
    const I X = t + I(-r.upper(), r.upper());
    const I dX = legendre.derivative_near(dt, t, X);
    if (boost::numeric::zero_in(dX)) continue;
    const I N = t - pt / dX;
    if (inside_interior(N, X)) return verified_root<I>{N, legendre.derivative_near(dt, t, N)};
  }
  return std::nullopt;
}

}  // namespace detail

// Computes the rule in I itself (the caller supplies the guard bits through the precision).
// Each positive node: an approximation t (detail::approximate_root, plain MPFR), a box X around it
// proved by interval Newton to hold exactly one root (detail::newton_verified_root: one recurrence at
// t); the node is N(X), and its weight 2 / ((1 - x^2) P'(x)^2) with P' over N(X) in mean-value form
// about t (the guard bits make N(X) far narrower than the target precision: no contraction needed).
// The roots are symmetric (P_m has the parity of m): the negative nodes are the mirrored boxes, and
// for odd m the middle node is exactly 0.
template <class I>
gl_rule<I> compute_gauss_legendre_direct(int m) {
  if (m < 1) throw std::invalid_argument("Gauss-Legendre rule needs at least one node");
  const mpfr_prec_t prec = interval_traits<I>::precision();
  std::vector<I> pos_nodes, pos_weights;
  const detail::legendre_recurrence<I> legendre(m);
  const int half = m / 2;
  mpfr_scratch approx(prec);
  for (int k = 1; k <= half; ++k) {
    detail::approximate_root(m, k, prec, approx.v);
    const I t = interval_traits<I>::from_mpfr(approx.v, MPFR_RNDN);
    const auto verified = detail::newton_verified_root(legendre, t, prec);
    if (!verified)
      throw std::runtime_error("could not verify node " + std::to_string(k) + " of the " + std::to_string(m) + "-point Gauss-Legendre rule at " +
                               std::to_string(prec) + " bits");
    const I& X = verified->node;
    pos_nodes.push_back(X);
    pos_weights.push_back(I(2) / ((I(1) - boost::numeric::square(X)) * boost::numeric::square(verified->derivative)));
  }
  gl_rule<I> rule;
  rule.m = m;
  for (int i = 0; i < half; ++i) { rule.nodes.push_back(-pos_nodes[i]); rule.weights.push_back(pos_weights[i]); }
  if (m % 2 == 1) {
    const I zero(0);
    const I d = legendre(zero).second;
    rule.nodes.push_back(zero);
    rule.weights.push_back(I(2) / boost::numeric::square(d));
  }
  for (int i = half - 1; i >= 0; --i) { rule.nodes.push_back(pos_nodes[i]); rule.weights.push_back(pos_weights[i]); }
  return rule;
}

// The m node boxes of a rule each hold exactly one root of P_m (interval Newton); they enclose
// all m roots, each its own, only if they are pairwise disjoint.  Checked for every rule built
// (every order and precision the product uses): ascending with nodes[i].upper < nodes[i+1].lower,
// inside (-1, 1).  Throws std::runtime_error otherwise.
template <class I>
void verify_distinct_nodes(const gl_rule<I>& rule) {
  if (static_cast<int>(rule.nodes.size()) != rule.m || static_cast<int>(rule.weights.size()) != rule.m)
    throw std::runtime_error("Gauss-Legendre rule: wrong number of nodes or weights");
  for (int i = 0; i < rule.m; ++i) {
    const I& x = rule.nodes[static_cast<size_t>(i)];
    if (!certainly_between(x, -1, 1)) throw std::runtime_error("Gauss-Legendre rule: a node box leaves (-1, 1)");
    if (i + 1 < rule.m && !certainly_below(x, rule.nodes[static_cast<size_t>(i) + 1].lower()))
      throw std::runtime_error("Gauss-Legendre rule of " + std::to_string(rule.m) + " nodes: node boxes " + std::to_string(i) + " and " +
                               std::to_string(i + 1) + " are not disjoint");
  }
}

template <class I>
gl_rule<I> compute_gauss_legendre(int m) {
  gl_rule<imp> wide;
  {
    const int guard_bits = 2 * m + 40;
    precision_guard guard(interval_traits<I>::precision() + guard_bits);
    wide = compute_gauss_legendre_direct<imp>(m);
  }
  gl_rule<I> rule;
  rule.m = m;
  for (int i = 0; i < m; ++i) {
    rule.nodes.push_back(outward<I>(wide.nodes[static_cast<size_t>(i)]));
    rule.weights.push_back(outward<I>(wide.weights[static_cast<size_t>(i)]));
  }
  verify_distinct_nodes(wide);
  verify_distinct_nodes(rule);
  return rule;
}

template <class I>
const gl_rule<I>& gauss_legendre(int m) {
  thread_local std::map<std::pair<int, long>, gl_rule<I>> cache;
  const auto key = std::make_pair(m, static_cast<long>(interval_traits<I>::precision()));
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, compute_gauss_legendre<I>(m)).first;
  return it->second;
}

// Gauss-Legendre nodes and weights as double-double balls (from the MPFR rule at 200 bits),
// per thread and per size.
struct dd_rule {
  std::vector<ddball> nodes, weights;
};
inline const dd_rule& dd_gauss_legendre(int m) {
  thread_local std::map<int, dd_rule> cache;
  auto it = cache.find(m);
  if (it == cache.end()) {
    precision_guard guard(200);
    const gl_rule<imp>& r = gauss_legendre<imp>(m);
    dd_rule d;
    for (int i = 0; i < m; ++i) {
      d.nodes.push_back(ddball_from(r.nodes[static_cast<size_t>(i)]));
      d.weights.push_back(ddball_from(r.weights[static_cast<size_t>(i)]));
    }
    it = cache.emplace(m, std::move(d)).first;
  }
  return it->second;
}

}  // namespace diskcert
