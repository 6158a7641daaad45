#pragma once
// The four integrals over one flight [0, 2 pi] behind c11, c02, d, e, by validated
// quadrature (quadrature/validated_integral.hpp), and the coefficients they give.
//
// flight_integrals<I>(p, mask, stats): p holds the parameters as intervals (P = I) or as
// dual numbers in b (P = dual<I>).  In the dual case the integrand is differentiated
// under the integral sign (it is entire in v and smooth in the parameters), and value and
// derivative are integrated as separate components, each with its own truncation bound:
// the result encloses (integral, d/db integral) for every b in the box.
//
// Returned: {Int(k20+k02), Int(3k40+k22+3k04), 4 pi d, 4 pi e} of normal_form.hpp; the
// entries not in `mask` are 0.
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "autodiff/dual.hpp"
#include "model/normal_form.hpp"
#include "quadrature/validated_integral.hpp"

namespace diskcert {

template <class P>
struct scalar_base { using type = P; };
template <class T>
struct scalar_base<dual<T>> { using type = T; };

template <class P>
std::array<P, 4> flight_integrals(const model_params<P>& p, unsigned mask, quadrature_stats& stats) {
  using I = typename scalar_base<P>::type;
  constexpr bool is_jet = is_dual<P>::value;
  constexpr size_t K = is_jet ? 8 : 4;
  // f(v) for v in I (nodes) or cinterval<I> (ellipse boxes), flattened to K components
  const auto f = [&](const auto& v) {
    using VV = std::decay_t<decltype(v)>;
    if constexpr (is_jet) {
      const auto vals = normal_form_integrands(p, dual<VV>(v), mask);
      std::array<VV, 8> out;
      for (size_t k = 0; k < 4; ++k) { out[k] = vals[k].v; out[4 + k] = vals[k].d; }
      return out;
    } else {
      return normal_form_integrands(p, v, mask);
    }
  };
  const I two_pi = I(2) * constant_pi<I>();
  // Tolerance from the integrand's size: truncation error below the rounding level.
  std::array<double, K> log2_scale;
  log2_scale.fill(-std::numeric_limits<double>::infinity());
  for (int j = 0; j < 5; ++j) {
    const auto vals = f(two_pi * I(2 * j + 1) / I(10));
    for (size_t k = 0; k < K; ++k) log2_scale[k] = std::max(log2_scale[k], log2_magnitude(vals[k]));
  }
  const double prec = static_cast<double>(interval_traits<I>::precision());
  std::array<double, K> tol;
  for (size_t k = 0; k < K; ++k) tol[k] = std::isfinite(log2_scale[k]) ? log2_scale[k] - prec + 4.0 : 0.0;
  quadrature_options opts;
  opts.max_nodes = prec <= 53 ? 48 : (prec <= 512 ? 128 : 256);
  const auto res = integrate<I, K>(f, I(0), two_pi, tol, opts);
  stats = res.stats;
  std::array<P, 4> out;
  for (size_t k = 0; k < 4; ++k) {
    if constexpr (is_jet) out[k] = P(res.value[k], res.value[4 + k]);
    else out[k] = res.value[k];
  }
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
