#pragma once
// Validated quadrature of vector-valued integrands that are analytic in a neighbourhood of
// the interval of integration (diskcert's integrands are entire functions of v).
//
// integrate<I, K>(f, lo, hi, opts) returns, for each of the K components, an interval
// that CONTAINS the exact integral of f_k over [lo, hi] (lo, hi are enclosures of the
// exact limits; the result is valid for the exact ones).
//
// Method (Gauss-Legendre with an analytic error bound, as Arb's acb_calc_integrate):
// on a panel [c - h, c + h],
//     int f = h * sum_i w_i f(c + h x_i)  +  E,
//     |E| <= h * (64/15) * M * rho^(2-2m) / (rho^2 - 1),
// where m is the number of Gauss nodes and M bounds |f| on the Bernstein ellipse
// E_rho = {(w + 1/w)/2 : |w| = rho} mapped to the panel.  Source: L. N. Trefethen,
// Approximation Theory and Approximation Practice, Thm 19.3 (eq. 19.8, stated there for
// n+1 points with rho^(-2n); here m = n+1), valid for m >= 2.  M is obtained by one
// evaluation of f in rectangular complex interval arithmetic on a box containing the
// ellipse; by the maximum principle that box bound holds on the ellipse.  The node sum
// is evaluated in interval arithmetic with rigorous nodes and weights
// (gauss_legendre.hpp), and [-E, E] is added.
//
// The choice of rho, m and the panel subdivision only affects cost and width, never
// validity: several rho are tried, m is the smallest size in a fixed ladder whose bound
// meets the panel's share of the tolerance, and a panel whose best m exceeds
// opts.max_nodes is bisected (up to opts.max_depth times, and within a total of
// opts.max_bound_evaluations box evaluations; past either an exception is thrown).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "interval/complex_interval.hpp"
#include "interval/interval.hpp"
#include "quadrature/gauss_legendre.hpp"

namespace diskcert {

struct quadrature_options {
  int max_nodes = 48;
  // Bisection depth: a boundary layer of width w needs about log2(2 pi / w) levels (at
  // b = 1e4 the factor exp(-a^2 b f2) has w ~ 1e-5).  Bisection is local, so a deep limit
  // costs only where it is used; max_bound_evaluations caps the total work instead.
  int max_depth = 40;
  int max_bound_evaluations = 200000;
  int initial_panels = 1;
  int arcs = 2;  // boxes covering the upper half of each Bernstein ellipse
};

struct quadrature_stats {
  int panels = 0;
  int evaluations = 0;          // real evaluations at nodes
  int bound_evaluations = 0;    // complex box evaluations
  double log2_error_bound = 0;  // log2 of the largest truncation bound over components (estimate of the rigorous bound's size)
  double log2_tolerance = 0;    // log2 of the tolerance used
  int rho_hint = 4;             // index of the last ellipse chosen (search start for the next panel)
  int accurate_panels = 0;      // panels whose node sum came from node_sum (a more accurate arithmetic)
};

// An optional replacement for the node sum of a panel [c - h, c + h]: node_sum(c, h, m, out) returns
// false to let the default interval loop run, or true when it has taken the panel's node term
// T = h * sum_i w_i f(c + h x_i) over the m-point Gauss-Legendre rule (the exact rule, not its
// enclosure): then out must enclose the part of T that the caller is still to add in I.  It lets
// the fast arithmetic evaluate the nodes in a more accurate one (interval/ddball.hpp) while the
// truncation bound, which needs the complex boxes, stays in I; a node_sum that keeps its terms in
// its own accumulator (out = 0) keeps the sum over panels accurate too, and must add that
// accumulator to the returned value itself.
template <class I, size_t K>
using node_sum_fn = std::function<bool(const I& c, const I& h, int m, std::array<I, K>& out)>;

template <class I, size_t K>
struct quadrature_result {
  std::array<I, K> value;
  quadrature_stats stats;
};

namespace detail {

inline double log2_sum(double x, double y) {  // log2(2^x + 2^y), for statistics
  const double hi = std::max(x, y), lo = std::min(x, y);
  if (hi == -std::numeric_limits<double>::infinity()) return hi;
  return hi + std::log2(1.0 + std::exp2(lo - hi));
}

inline const std::vector<int>& gl_ladder() {
  static const std::vector<int> sizes = {2, 3, 4, 6, 8, 10, 12, 14, 16, 20, 24, 28, 32, 40, 48, 56, 64, 80, 96, 112, 128, 160, 192, 256};
  return sizes;
}

// Estimate (for choosing m only) of the smallest m in the ladder with
// log2(h*64/15*M*rho^(2-2m)/(rho^2-1)) <= log2_tol; log2_M = log2 of the bound M.
inline int nodes_needed(double h, double log2_M, double rho, double log2_tol, int max_nodes) {
  if (!(log2_M < std::numeric_limits<double>::infinity())) return std::numeric_limits<int>::max();
  if (log2_M == -std::numeric_limits<double>::infinity()) return gl_ladder().front();  // f == 0 on the box
  for (int m : gl_ladder()) {
    if (m > max_nodes) break;
    const double bound = std::log2(h * 64.0 / 15.0 / (rho * rho - 1.0)) + std::max(log2_M, -1e6) + (2.0 - 2.0 * m) * std::log2(rho);
    if (bound <= log2_tol) return m;
  }
  return std::numeric_limits<int>::max();
}

template <class I, size_t K, class F>
void integrate_panel(const F& f, const I& c, const I& h, double hd, const std::array<double, K>& tol, int depth,
                     const quadrature_options& opts, std::array<I, K>& acc, quadrature_stats& st,
                     std::array<double, K>& err, const node_sum_fn<I, K>* node_sum) {
  static const double rhos[] = {1.5, 2.0, 2.5, 3.2, 4.0, 5.0, 6.5, 8.0, 10.0, 13.0, 16.0, 20.0, 26.0};
  constexpr int n_rhos = sizeof(rhos) / sizeof(rhos[0]);
  constexpr int none = std::numeric_limits<int>::max();
  std::array<int, n_rhos> memo_m;
  memo_m.fill(-1);
  std::array<std::array<I, K>, n_rhos> memo_M;
  // Nodes needed with the ellipse rhos[i] (none if f has no finite bound there).
  const auto try_rho = [&](int i) -> int {
    if (memo_m[i] >= 0) return memo_m[i];
    const I rI(rhos[i]);
    const I A = (rI + I(1) / rI) / I(2), B = (rI - I(1) / rI) / I(2);
    std::array<I, K>& M = memo_M[i];
    M.fill(I(0));
    int m_needed = 0;
    try {
      // |f| is bounded on the closed ellipse by its maximum on the boundary (maximum
      // principle), and f(conj z) = conj f(z) (f is real on the real axis), so boxes
      // covering the upper half of the boundary suffice.  Each box encloses the arc
      // {A cos t + i B sin t : t in [t0, t1]} by interval evaluation of cos and sin.
      const I pi = constant_pi<I>();
      const int arcs = std::max(1, opts.arcs);
      for (int j = 0; j < arcs; ++j) {
        const I t = boost::numeric::hull(pi * I(j) / I(arcs), pi * I(j + 1) / I(arcs));
        const cinterval<I> box(c + h * (A * cos(t)), h * (B * sin(t)));
        if (++st.bound_evaluations > opts.max_bound_evaluations)
          throw std::length_error("quadrature: work limit reached (the integrand needs more panels than allowed at this precision)");
        const auto vals = f(box);
        for (size_t k = 0; k < K; ++k) {
          const I bound = abs_bound(vals[k]);
          if (!is_valid_enclosure(bound) || !is_valid_enclosure(vals[k].re) || !is_valid_enclosure(vals[k].im))
            throw std::domain_error("quadrature: NaN in a bound on the ellipse");  // no bound on this ellipse
          M[k] = boost::numeric::max(M[k], bound);
        }
      }
      for (size_t k = 0; k < K; ++k)
        m_needed = std::max(m_needed, nodes_needed(hd, log2_magnitude(M[k]), rhos[i], tol[k], opts.max_nodes));
    } catch (const std::length_error&) {
      throw;
    } catch (const std::exception&) {
      m_needed = none;  // overflow or NaN on a box: no bound here
    }
    memo_m[i] = m_needed;
    return m_needed;
  };
  // Hill-climb over rho from the last panel's choice: usually two or three box
  // evaluations instead of a full scan.
  int best = std::clamp(st.rho_hint, 0, n_rhos - 1);
  int best_m = try_rho(best);
  for (int dir : {+1, -1}) {
    for (int i = best + dir; i >= 0 && i < n_rhos; i += dir) {
      const int m = try_rho(i);
      if (m < best_m || (best_m == none && m == none && dir > 0 && i - best < 3)) {
        if (m < best_m) { best_m = m; best = i; }
      } else {
        break;
      }
    }
  }
  if (best_m != none) st.rho_hint = best;
  const double best_rho = rhos[best];
  const std::array<I, K>& bestM = memo_M[best];
  if (best_m == std::numeric_limits<int>::max() && depth < opts.max_depth) {
    const I h2 = h / I(2);
    std::array<double, K> tol2;
    for (size_t k = 0; k < K; ++k) tol2[k] = tol[k] - 1.0;
    integrate_panel<I, K>(f, c - h2, h2, hd / 2, tol2, depth + 1, opts, acc, st, err, node_sum);
    integrate_panel<I, K>(f, c + h2, h2, hd / 2, tol2, depth + 1, opts, acc, st, err, node_sum);
    return;
  }
  if (best_m == std::numeric_limits<int>::max()) throw std::runtime_error("quadrature: integrand unbounded on every ellipse at maximal depth");
  std::array<I, K> sum;  // the node term h * sum_i w_i f(c + h x_i) still to add
  if (node_sum && (*node_sum)(c, h, best_m, sum)) {
    st.evaluations += best_m;
    ++st.accurate_panels;
  } else {
    const gl_rule<I>& rule = gauss_legendre<I>(best_m);
    sum.fill(I(0));
    for (int i = 0; i < rule.m; ++i) {
      const auto vals = f(c + h * rule.nodes[i]);
      ++st.evaluations;
      for (size_t k = 0; k < K; ++k) sum[k] += rule.weights[i] * vals[k];
    }
    for (size_t k = 0; k < K; ++k) sum[k] = h * sum[k];
  }
  for (size_t k = 0; k < K; ++k)
    if (!is_valid_enclosure(sum[k])) throw std::runtime_error("quadrature: NaN in a node sum");
  const I rI(best_rho);
  const I factor = h * I(64) / I(15) / (boost::numeric::square(rI) - I(1)) * boost::numeric::pow(I(1) / rI, 2 * best_m - 2);
  for (size_t k = 0; k < K; ++k) {
    const I E = factor * bestM[k];
    const auto Eu = E.upper();
    if (!is_valid_enclosure(E)) throw std::runtime_error("quadrature: NaN in a truncation bound");
    acc[k] += sum[k] + I(-Eu, Eu);
    err[k] = log2_sum(err[k], log2_magnitude(E));
  }
  ++st.panels;
}

}  // namespace detail

// f must be callable with an I and with a cinterval<I>, returning std::array<same, K>.
// log2_tolerance[k]: log2 of the target absolute truncation error of component k (sum
// over panels); it steers the cost only.
template <class I, size_t K, class F>
quadrature_result<I, K> integrate(const F& f, const I& lo, const I& hi, const std::array<double, K>& tolerance /* log2 */,
                                  const quadrature_options& opts = {}, const node_sum_fn<I, K>* node_sum = nullptr) {
  quadrature_result<I, K> res;
  res.value.fill(I(0));
  std::array<double, K> err;
  err.fill(-std::numeric_limits<double>::infinity());
  const int P = std::max(1, opts.initial_panels);
  const I width = hi - lo;
  const double wd = magnitude_upper(width);
  std::array<double, K> tol;
  for (size_t k = 0; k < K; ++k) tol[k] = tolerance[k] - std::log2(static_cast<double>(P));
  for (int j = 0; j < P; ++j) {
    const I a = lo + width * I(j) / I(P), b = lo + width * I(j + 1) / I(P);
    const I c = (a + b) / I(2), h = (b - a) / I(2);
    detail::integrate_panel<I, K>(f, c, h, wd / (2 * P), tol, 0, opts, res.value, res.stats, err, node_sum);
  }
  res.stats.log2_error_bound = *std::max_element(err.begin(), err.end());
  res.stats.log2_tolerance = *std::max_element(tolerance.begin(), tolerance.end());
  return res;
}

}  // namespace diskcert
