#pragma once
// The four integrals over one flight [0, 2 pi] behind c11, c02, d, e, by validated
// quadrature (quadrature/validated_integral.hpp), and the coefficients they give.
//
// flight_integrals<I>(p, mask, stats): p holds the parameters as intervals (P = I) or as
// dual numbers in b (P = dual<I>, or dual<dual<I>> for second derivatives).  With duals the
// integrand is differentiated under the integral sign (it is entire in v and smooth in the
// parameters), and every derivative component is integrated separately, each with its own
// truncation bound: the result encloses (integral, d/db integral, ...) for every b in the box.
//
// quad_bits > 0 asks for a truncation error of about 2^-quad_bits relative to the integrand's
// size instead of the working precision: cheaper, still rigorous (the bound is added).
//
// accurate (double intervals only): the same parameters as double-double balls of tiny radius
// (computed in MPFR, interval/ddball.hpp).  The node sums are then evaluated in ddball
// arithmetic with double-double Gauss-Legendre nodes and weights, and only the truncation bound
// (complex boxes) in double intervals.  The panels' node terms are summed in double-double as well
// and rounded to double once: at large b the integrals are ~(ab)^-2 times the integrands (the bulk
// of the flight nearly cancels), so a rounding per panel would cost (ab)^2 ulps.  The truncation
// tolerance is set 2^-56 (ab)^-2 below the integrand's size (at most 2^-100).  The result is still an
// enclosure in double intervals, now within a few ulps instead of ~1000, and keeps that up to b = 1e6
// (bench extremes).
//
// Returned: {Int(k20+k02), Int(3k40+k22+3k04), 4 pi d, 4 pi e} of normal_form.hpp; the
// entries not in `mask` are 0.
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "autodiff/dual.hpp"
#include "interval/ddball.hpp"
#include "model/normal_form.hpp"
#include "quadrature/validated_integral.hpp"

namespace diskcert {

// The interval type under (possibly nested) dual numbers, and how many interval components
// a value of type P carries: 1 for an interval, 2 for dual<I>, 4 for dual<dual<I>>.
template <class P>
struct scalar_base { using type = P; static constexpr size_t width = 1; };
template <class T>
struct scalar_base<dual<T>> { using type = typename scalar_base<T>::type; static constexpr size_t width = 2 * scalar_base<T>::width; };

// The same nesting of duals over another base type (real -> complex intervals).
template <class P, class B>
struct rebase { using type = B; };
template <class T, class B>
struct rebase<dual<T>, B> { using type = dual<typename rebase<T, B>::type>; };

namespace detail {
template <class X, class Out>
void flatten_into(const X& x, Out* out) {
  if constexpr (is_dual<X>::value) {
    constexpr size_t half = scalar_base<X>::width / 2;
    flatten_into(x.v, out);
    flatten_into(x.d, out + half);
  } else {
    *out = x;
  }
}
template <class P, class I>
P unflatten_from(const I* in) {
  if constexpr (is_dual<P>::value) {
    using T = typename P::value_type;
    constexpr size_t half = scalar_base<P>::width / 2;
    return P(unflatten_from<T>(in), unflatten_from<T>(in + half));
  } else {
    return *in;
  }
}
}  // namespace detail

template <class P>
std::array<P, 4> flight_integrals(const model_params<P>& p, unsigned mask, quadrature_stats& stats, int quad_bits = 0,
                                  const model_params<ddball>* accurate = nullptr) {
  using I = typename scalar_base<P>::type;
  constexpr size_t W = scalar_base<P>::width;
  constexpr size_t K = 4 * W;
  // f(t), t = v / pi, for t in I (nodes) or cinterval<I> (ellipse boxes), flattened to K
  // components.  Int_0^{2 pi} g(v) dv = pi Int_0^2 g(pi t) dt: the rule runs on [0, 2], where
  // every panel end is a dyadic number.
  const auto f = [&](const auto& t) {
    using VV = std::decay_t<decltype(t)>;
    using V = typename rebase<P, VV>::type;
    const auto vals = normal_form_integrands_t(p, V(t), mask);
    std::array<VV, K> out;
    for (size_t k = 0; k < 4; ++k) detail::flatten_into(vals[k], out.data() + k * W);
    return out;
  };
  const I pi = constant_pi<I>();
  // Tolerance from the integrand's size: truncation error below the rounding level.
  std::array<double, K> log2_scale;
  log2_scale.fill(-std::numeric_limits<double>::infinity());
  for (int j = 0; j < 5; ++j) {
    const auto vals = f(I(2 * j + 1) / I(5));
    for (size_t k = 0; k < K; ++k) log2_scale[k] = std::max(log2_scale[k], log2_magnitude(vals[k]));
  }
  const double prec = static_cast<double>(interval_traits<I>::precision());
  double bits = quad_bits > 0 ? std::min<double>(quad_bits, prec - 4.0) : prec - 4.0;
  node_sum_fn<I, K> node_sum;
  // The panels' node terms in double-double, summed there (panel sums cancel: at large b the integral
  // is ~(ab)^-2 times the integrand, so one rounding to double per panel would cost (ab)^2 ulps).
  [[maybe_unused]] std::array<ddball, 4> accurate_sum{};
  if constexpr (std::is_same_v<P, idouble>) {
    if (accurate) {
      // the integral is down to ~(ab)^-2 of the integrand's size: ask that much more of the truncation
      bits = std::min(100.0, 56.0 + 2.0 * std::log2(1.0 + magnitude_upper(p.ab)));
      node_sum = [accurate, mask, &accurate_sum](const I& c, const I& h, int m, std::array<I, K>& out) {
        // panel centres and half-widths are dyadic (exact) and the EFTs need round-to-nearest
        if (c.lower() != c.upper() || h.lower() != h.upper() || !ddw::rounding_is_nearest()) return false;
        const dd_rule& rule = dd_gauss_legendre(m);
        const ddball cc(c.lower()), hh(h.lower());
        std::array<ddball, 4> sum{};
        for (int i = 0; i < m; ++i) {
          const auto vals = normal_form_integrands_t(*accurate, cc + hh * rule.nodes[static_cast<size_t>(i)], mask);
          for (size_t k = 0; k < 4; ++k) sum[k] += rule.weights[static_cast<size_t>(i)] * vals[k];
        }
        for (size_t k = 0; k < 4; ++k) {
          accurate_sum[k] += hh * sum[k];
          const ddball& x = accurate_sum[k];
          if (std::isnan(x.hi()) || std::isnan(x.lo()) || std::isnan(x.rad())) throw std::runtime_error("quadrature: NaN in a node sum");
        }
        out.fill(I(0));  // the term is kept in accurate_sum
        return true;
      };
    }
  }
  std::array<double, K> tol;
  // (the scale is of g; the t-integral is 1/pi of the v-integral)
  for (size_t k = 0; k < K; ++k) tol[k] = std::isfinite(log2_scale[k]) ? log2_scale[k] - bits - std::log2(M_PI) : 0.0;
  quadrature_options opts;
  opts.max_nodes = prec <= 53 ? (node_sum ? 64 : 48) : (prec <= 512 ? 128 : 256);
  const auto res = integrate<I, K>(f, I(0), I(2), tol, opts, node_sum ? &node_sum : nullptr);
  stats = res.stats;
  std::array<I, K> scaled;
  for (size_t k = 0; k < K; ++k) {
    I value = res.value[k];
    if constexpr (std::is_same_v<P, idouble>) value += to_idouble(accurate_sum[k]);
    scaled[k] = value * pi;
  }
  std::array<P, 4> out;
  for (size_t k = 0; k < 4; ++k) out[k] = detail::unflatten_from<P>(scaled.data() + k * W);
  return out;
}

// c11, c02, d, e from the flight integrals (6.7), (6.9).
template <class P>
struct nonlinear_coefficients {
  P c11, c02, d, e;
};

template <class P>
nonlinear_coefficients<P> coefficients_from_integrals(const std::array<P, 4>& J) {
  using I = typename scalar_base<P>::type;
  const I pi = constant_pi<I>();
  const I two_pi = I(2) * pi, four_pi = I(4) * pi;
  return {J[0] * (I(1) / two_pi), J[1] * (I(1) / four_pi), J[2] * (I(1) / four_pi), J[3] * (I(1) / four_pi)};
}

}  // namespace diskcert
