#pragma once
// An independent, non-interval reference evaluation of the model for the tests.
//
// Written separately from src/model (no shared code): plain round-to-nearest arithmetic in
// Boost.Multiprecision's mpfr_float at 60 decimal digits, the formulas of MODEL.md exactly as
// printed there (N(v) of (6.3) with cos(lambda v), sin(lambda v), and the factors sin nv, cos nv
// of (6.9)), the resonance root by bisection, and a different quadrature rule (Boost.Math's
// adaptive Gauss-Kronrod, 61 points).  Its values carry an error of order 1e-40; the tests
// compare them with the enclosures up to a tolerance of 1e-30 relative.
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include <array>
#include <string>

namespace reference {

using real = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<60>, boost::multiprecision::et_off>;

inline real pi() { return boost::math::constants::pi<real>(); }

struct values {
  real a, b, A, lambda, kappa, c20, c11, c02, delta, d, e, rho;
  int n = 0;
};

// k20 + k02, 3k40 + k22 + 3k04, F sin nv - G cos nv, F cos nv + G sin nv at v.
inline std::array<real, 4> integrands(const real& a, const real& b, const real& lambda, const real& kappa, int n, const real& v) {
  using std::cos; using std::sin; using std::exp;
  const real f1 = 1 - v / pi();
  const real f2 = (v / pi()) * (2 - v / pi());
  const real f3 = exp(a * a * b * f2);
  const real f4 = a * a * b * b * f1 * f1 - b + 1;
  const real s = a * v / pi();
  const real x11 = (cos(s) + a * b * sin(s)) / sqrt(f3);
  const real x12 = sin(s) / sqrt(f3);
  const real x21 = sqrt(f3) * (a * b * (1 - f1) * cos(s) - (1 + a * a * b * b * f1) * sin(s));
  const real x22 = sqrt(f3) * (cos(s) - a * b * f1 * sin(s));
  const real cl = cos(lambda * v), sl = sin(lambda * v);
  const real n11 = kappa * x12 * cl - x11 * sl / kappa, n12 = -kappa * x12 * sl - x11 * cl / kappa;
  const real n21 = kappa * x22 * cl - x21 * sl / kappa, n22 = -kappa * x22 * sl - x21 * cl / kappa;
  const real c20 = -2 * pi() * pi() / (a * a * a * a * b * b);
  const real h20 = 4 * pi() * f3 * (b * f1 * f1 + f2 * f4) / (a * b);
  const real h02 = -4 * pi() * f2 / (a * b * f3);
  const real h22 = (17 - 25 / f3) / 4;
  const real h40 = f3 * (2 * (25 - 21 * f3) + 2 * a * a * b * b * f1 * f1 * (25 - 27 * f3) - b * (50 - 51 * f3)) / 24;
  // quadratic forms as coefficient triples (y1^2, y1 y2, y2^2)
  const std::array<real, 3> X1 = {n11 * n11, 2 * n11 * n12, n12 * n12}, X2 = {n21 * n21, 2 * n21 * n22, n22 * n22};
  const real g = a / (2 * pi() * f3);
  std::array<real, 3> S, Q;
  for (int i = 0; i < 3; ++i) {
    S[i] = -g * (f3 * f3 * f4 * X1[i] + X2[i]) + (i != 1 ? lambda / 2 : real(0));
    Q[i] = h20 * X1[i] + h02 * X2[i];
  }
  const auto mul = [](const std::array<real, 3>& p, const std::array<real, 3>& q) {
    return std::array<real, 5>{p[0] * q[0], p[0] * q[1] + p[1] * q[0], p[0] * q[2] + p[1] * q[1] + p[2] * q[0], p[1] * q[2] + p[2] * q[1], p[2] * q[2]};
  };
  const auto SS = mul(S, S), QS = mul(Q, S), XX = mul(X1, X2), X11 = mul(X1, X1);
  std::array<real, 5> k4;
  for (int i = 0; i < 5; ++i) k4[i] = c20 * SS[i] + QS[i] + h22 * XX[i] + h40 * X11[i];
  const real k20 = 2 * c20 * S[0] + Q[0], k02 = 2 * c20 * S[2] + Q[2];
  const real F = k4[0] - k4[2] + k4[4], G = k4[3] - k4[1];
  return {k20 + k02, 3 * k4[0] + k4[2] + 3 * k4[4], F * sin(n * v) - G * cos(n * v), F * cos(n * v) + G * sin(n * v)};
}

inline real integrate_component(const real& a, const real& b, const real& lambda, const real& kappa, int n, int k) {
  const auto f = [&](const real& v) { return integrands(a, b, lambda, kappa, n, v)[static_cast<size_t>(k)]; };
  return boost::math::quadrature::gauss_kronrod<real, 61>::integrate(f, real(0), 2 * pi(), 15, real("1e-45"));
}

// Fills c20, c11, c02, delta and (n > 0) d, e, rho from a, b, lambda, kappa.
inline void nonlinear(values& r, bool with_de) {
  r.c20 = -2 * pi() * pi() / (r.a * r.a * r.a * r.a * r.b * r.b);
  r.c11 = integrate_component(r.a, r.b, r.lambda, r.kappa, r.n, 0) / (2 * pi());
  r.c02 = integrate_component(r.a, r.b, r.lambda, r.kappa, r.n, 1) / (4 * pi());
  r.delta = r.c20 * r.lambda * r.lambda - r.c11 * r.lambda + r.c02;
  if (with_de) {
    r.d = integrate_component(r.a, r.b, r.lambda, r.kappa, r.n, 2) / (4 * pi());
    r.e = integrate_component(r.a, r.b, r.lambda, r.kappa, r.n, 3) / (4 * pi());
    r.rho = sqrt(r.d * r.d + r.e * r.e);
  }
}

// The resonance curve of region l at b (b given as a decimal string).
inline values on_resonance(int l, const std::string& b_text) {
  values r;
  r.b = real(b_text);
  real lo = (2 * l - 1) * pi() / 4, hi = l * pi() / 2;
  for (int i = 0; i < 220; ++i) {  // bisection on a b + cot 2a (positive left of the root)
    const real m = (lo + hi) / 2;
    (m * r.b + cos(2 * m) / sin(2 * m) > 0 ? lo : hi) = m;
  }
  r.a = (lo + hi) / 2;
  r.A = cos(2 * r.a) + r.a * r.b * sin(2 * r.a);
  r.n = 2 * l - 1;
  r.lambda = real(2 * l - 1) / 4;
  r.kappa = sqrt(sin(2 * pi() * r.lambda) / sin(2 * r.a));
  nonlinear(r, true);
  return r;
}

// Any point of region l (no d, e).
inline values at_point(const std::string& a_text, const std::string& b_text, int l) {
  values r;
  r.a = real(a_text);
  r.b = real(b_text);
  r.A = cos(2 * r.a) + r.a * r.b * sin(2 * r.a);
  const real t = acos(r.A) / (2 * pi());
  r.lambda = (l % 2 == 1) ? t + real(l - 1) / 2 : real(l) / 2 - t;
  r.kappa = sqrt(sin(2 * pi() * r.lambda) / sin(2 * r.a));
  nonlinear(r, false);
  return r;
}

}  // namespace reference
