#pragma once
// Rigorous m-point Gauss-Legendre rules on [-1, 1].
//
// gauss_legendre<I>(m) returns enclosures x_i of the m roots of the Legendre polynomial
// P_m and enclosures w_i of the weights w_i = 2 / ((1 - x_i^2) P_m'(x_i)^2).
// Guarantee: each exact node lies in its x_i and each exact weight in its w_i; the node boxes
// are pairwise disjoint (verify_distinct_nodes), so the m boxes hold the m distinct roots.
// Method (as Arb's arb_hypgeom_legendre_p_ui_root): a Newton iteration on point
// intervals gives an approximation t; the interval Newton operator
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
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "interval/ddball.hpp"
#include "interval/interval.hpp"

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
  // P_m' over the box X, by the mean-value form P'(c) + P''(X) (X - c), c = mid X: the
  // direct recurrence over X widens like 3^m * width(X), this form like 3^m * width(X)^2.
  I derivative_over(const I& X) const {
    const I c = midpoint_interval(X);
    return (*this)(c).second + second_derivative(X) * (X - c);
  }
};
}  // namespace detail

// Computes the rule in I itself (the caller supplies the guard bits through the precision).
template <class I>
gl_rule<I> compute_gauss_legendre_direct(int m) {
  using boost::numeric::median;
  if (m < 1) throw std::invalid_argument("Gauss-Legendre rule needs at least one node");
  const mpfr_prec_t prec = interval_traits<I>::precision();
  std::vector<I> pos_nodes, pos_weights;
  const detail::legendre_recurrence<I> legendre(m);
  const int half = m / 2;
  for (int k = 1; k <= half; ++k) {
    // Tricomi's approximation of the k-th largest root, Newton in long double, then a few
    // Newton steps on point intervals (quadratic convergence: 64 -> 128 -> 256 ... bits).
    long double x = std::cos(M_PI * (k - 0.25) / (m + 0.5));
    for (int it = 0; it < 100; ++it) {
      long double p0 = 1, p1 = x;
      for (int j = 1; j < m; ++j) { const long double p2 = ((2 * j + 1) * x * p1 - j * p0) / (j + 1); p0 = p1; p1 = p2; }
      const long double dx = (p1 * (x * x - 1)) / (m * (x * p1 - p0));  // P/P' with P' = m (x P - P_{m-1}) / (x^2 - 1)
      x -= dx;
      if (std::fabs(dx) < 1e-19L) break;
    }
    I t(static_cast<double>(x));
    const int iters = 2 + static_cast<int>(std::ceil(std::log2(static_cast<double>(prec) / 50.0 + 1.0)));
    for (int it = 0; it < iters; ++it) {
      auto [p, d] = legendre(t);
      t = I(median(t - p / d));
    }
    // Verification by interval Newton.  The first box is a few Newton steps wide: a wider
    // box would be widened enormously by the recurrence (up to 3^m).
    const auto [pt0, dt0] = legendre(t);
    I r = abs(pt0) / abs(dt0) * I(4) + I(1) / boost::numeric::pow(I(2), static_cast<int>(prec) - 8);
    bool ok = false;
    I X = t;
    for (int attempt = 0; attempt < 60 && !ok; ++attempt, r = r * I(4)) {
      X = t + I(-r.upper(), r.upper());
      const auto& pt = pt0;
      const auto dX = legendre.derivative_over(X);
      if (boost::numeric::zero_in(dX)) continue;
      const I N = t - pt / dX;
      if (N.lower() > X.lower() && N.upper() < X.upper()) { X = N; ok = true; }
    }
    if (!ok)
      throw std::runtime_error("could not verify node " + std::to_string(k) + " of the " + std::to_string(m) +
                               "-point Gauss-Legendre rule at " + std::to_string(prec) + " bits");
    for (int it = 0; it < 2; ++it) {  // N(X) with X = N(X) ∩ X still encloses the root
      const I mt = midpoint_interval(X);
      const I N = mt - legendre(mt).first / legendre.derivative_over(X);
      if (!boost::numeric::overlap(N, X)) throw std::runtime_error("Gauss-Legendre refinement left the verified box");
      X = boost::numeric::intersect(N, X);
    }
    const I dX = legendre.derivative_over(X);
    const I w = I(2) / ((I(1) - boost::numeric::square(X)) * boost::numeric::square(dX));
    pos_nodes.push_back(X);
    pos_weights.push_back(w);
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
    if (!(x.lower() > -1 && x.upper() < 1)) throw std::runtime_error("Gauss-Legendre rule: a node box leaves (-1, 1)");
    if (i + 1 < rule.m && !(x.upper() < rule.nodes[static_cast<size_t>(i) + 1].lower()))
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
