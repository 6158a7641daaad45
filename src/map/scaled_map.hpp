#pragma once
// The impact map along a resonance curve in the variable eps = 1/(ab), analytic at eps = 0 (b = infinity).
//
// On the curve of region l, A = cos 2a + ab sin 2a = 0 with a in ((l-1)pi/2 + pi/4, l pi/2), so
//   tan(l pi - 2a) = 1/(ab) = eps,   a = l pi/2 - atan(eps)/2,   b = 1/(eps a),
// and b -> infinity is eps -> 0 (eps a(eps) = 1/b is increasing in eps: d(eps a)/d eps = a - eps/(2(1+eps^2)) > 0).
// The map of map/impact_map.hpp degenerates there: its linear part has entries of size ab and its cubic
// terms of size (ab)^3.  In the canonical pair (q, r), r = p + zd* sin q (a shear p -> p + d/dq(-zd* cos q),
// zd* = ab/4 = 1/(4 eps) the bounce's take-off speed; r = qd/4 just after an impact), scaled as
//   q = eps^(3/2) X,   r = eps^(1/2) Y,      dX ^ dY = eps^(-2) dq ^ dr,
// every quantity of the flight is a power series in eps with bounded coefficients, and dividing the
// flight's equations by their large factors leaves no division by eps (doc/tails.md, section 3):
//   s0 = sin q0 / eps^(3/2) = X sinc,  c0 = cos q0 = (1 - eps^3 s0^2)^(1/2)
//   dzd = eps^2 D,  D = -8 K / (M + (M^2 - 64 eps^3 A2 K)^(1/2))       (the energy equation times 4 eps)
//     K = 2 Y^2 - eps s0^2 / (4a (1 + c0)) + eps^2 s0^2 / (8 c0^2),  M = 1 + 16 eps^3 s0 Y,  A2 = 1/2 + 2 eps^3 s0^2
//   Qd = qd0 / eps^(1/2) = 4 (Y + eps^3 s0 D),  W = (1 + eps Qd^2 + eps^3 s0^2 / c0^2)^(1/2),
//   Wh = (W - 1) / eps = (Qd^2 + eps^2 s0^2 / c0^2) / (W + 1)
//   T = 2a + eps^3 Th, the impact time, Th the fixed point of
//     Th = 4 D T + 4 eps (sT^2 - s0^2) / (c0 + cT) - eps^3 Th^2 / (2a)   (z(T) = cos q(T), divided by zd* eps^2)
//   psi = W T - l pi = -atan(eps) + eps psi',  psi' = Wh T + eps^2 Th;  with C0 = cos(atan eps) = (1 + eps^2)^(-1/2),
//     cos psi = C0 cos(eps psi') - eps^2 S0 sin(eps psi')/eps,  sin psi / eps = S0 cos(eps psi') + C0 sin(eps psi')/eps,
//     S0 = sin(-atan eps)/eps = -C0 (exact);
//   sT = sin q(T) / eps^(3/2) = sigma [s0 cos psi + c0 Qd (sin psi/eps) / W],   sigma = (-1)^l
//   sdT = (d/dt sin q)(T) / eps^(1/2) = sigma [c0 Qd cos psi - eps^2 s0 W (sin psi/eps)],  cT = (1 - eps^3 sT^2)^(1/2)
//   X1 = arcsin(eps^(3/2) sT) / eps^(3/2),   Y1 = sdT / (4 cT) + sT (1/2 - eps^3 D + eps^3 Th / (4a)).
// The functions of eps^(3/2) X and eps psi' are taken as their exact series in the truncated ring (the
// arguments have no constant term), so only integer powers of eps occur.
//
// At eps = 0 the map is sigma (X - 4Y + 64 a Y^3, X/2 - Y + 32 a Y^3): the linear map L (L^2 = -1) after the
// shear X -> X + 64 a Y^3, whose normal form gives delta/(ab)^2 = 3/4 and rho/(ab)^2 = 1/4 exactly (doc/tails.md).
//
// Invariants.  The map preserves dX ^ dY; a normal form coordinate w' for dX ^ dY has |w'|^2 = eps^-2 |w|^2
// for the coordinate w of (q, p), so Im c21' = eps^2 Im c21 = 8a delta / (ab)^2 and |c03'| = 8a rho / (ab)^2.
//
// Guarantee: scaled_curve_map<I>(l, eps, D) returns jets (X1, X2) in (X, Y), degree D, whose coefficients
// enclose the exact Taylor coefficients of the scaled map at its fixed point for every eps in the interval
// eps (0 <= eps.lower(), eps.upper() <= 1/2), the value at eps = 0 being the limit; a encloses a(eps).
// scaled_band_map<I>(l, eps, tau, D) does the same off the curve, at a = l pi/2 - eps tau, for every (eps, tau)
// in the boxes (the same flight with the tilt's phase 2a - l pi = -2 eps tau in place of -atan eps).
#include <stdexcept>
#include <vector>

#include "autodiff/dual.hpp"
#include "autodiff/jet.hpp"
#include "interval/interval.hpp"
#include "interval/sign.hpp"
#include "map/map_normal_form.hpp"

namespace diskcert {

template <class I>
struct scaled_map_jets {
  jet<I> X1, Y1;  // the map in (X, Y)
  I a;            // a(eps) = l pi/2 - atan(eps)/2 over the eps box
  int fixed_point_steps = 0;
};

namespace scaled_detail {
// sum_k f_k t^k x^(2k) for x without constant term (Horner in t x^2; exact in the truncated ring).
template <class I>
jet<I> even_series(const jet<I>& x, const I& t, const std::vector<I>& f) {
  require_nilpotent(x, "scaled map: series");
  const jet<I> x2 = x * x * t;
  jet<I> r(*x.space(), f.back());
  for (std::size_t k = f.size() - 1; k-- > 0;) r = r * x2 + f[k];
  return r;
}
// sum_k f_k t^k x^(2k+1) = x times the even series.
template <class I>
jet<I> odd_series(const jet<I>& x, const I& t, const std::vector<I>& f) {
  return even_series(x, t, f) * x;
}
// Taylor coefficients, exact rationals enclosed: sin y / y, cos y, arcsin y / y in powers of y^2.
template <class I>
std::vector<I> trig_series(int terms, bool sine) {
  std::vector<I> f;
  I c(1);
  for (int k = 0; k < terms; ++k) {
    f.push_back(c);
    const int m = sine ? 2 * k + 2 : 2 * k + 1;
    c = -c / I(m * (m + 1));
  }
  return f;
}
template <class I>
std::vector<I> arcsin_series(int terms) {
  std::vector<I> f;
  I c(1);  // (2k)! / (4^k (k!)^2) for y^(2k+1) / (2k+1)
  for (int k = 0; k < terms; ++k) {
    f.push_back(c / I(2 * k + 1));
    c = c * I((2 * k + 1) * (2 * k + 2)) / I(4 * (k + 1) * (k + 1));
  }
  return f;
}
}  // namespace scaled_detail

// The map at a = l pi/2 - eps tau, b = 1/(eps a), given the phase of the unperturbed tilt over one flight,
// 2a - l pi = -2 eps tau, by C0 = cos(2 eps tau) and S0 = -sin(2 eps tau)/eps (both enclosed by the caller):
// the same flight as on the curve, where tau = atan(eps)/(2 eps).  m.a is set from a.
template <class I>
scaled_map_jets<I> scaled_map_with_phase(int l, const I& eps, const I& a, const I& C0, const I& S0, int degree) {
  using scaled_detail::odd_series;
  using scaled_detail::even_series;
  if (!(eps.lower() >= 0 && eps.upper() <= 0.5)) throw std::invalid_argument("scaled map: eps must lie in [0, 1/2]");
  if (l < 1) throw std::invalid_argument("scaled map: region l >= 1");
  const jet_space& S = jet_space::get({1, 1}, degree);
  const int terms = degree / 2 + 1;
  const std::vector<I> sin_c = scaled_detail::trig_series<I>(terms, true), cos_c = scaled_detail::trig_series<I>(terms, false);
  const jet<I> X = jet<I>::variable(S, 0), Y = jet<I>::variable(S, 1);
  const I e2 = eps * eps, e3 = e2 * eps, sigma((l % 2 == 0) ? 1 : -1);
  scaled_map_jets<I> m;
  m.a = a;
  const jet<I> s0 = odd_series(X, e3, sin_c);
  const jet<I> c0 = sqrt(I(1) - s0 * s0 * e3);
  const jet<I> K = Y * Y * I(2) - s0 * s0 * eps / (I(4) * a * (c0 + I(1))) + s0 * s0 * e2 / (c0 * c0 * I(8));
  const jet<I> M = s0 * Y * (I(16) * e3) + I(1);
  const jet<I> A2 = s0 * s0 * (I(2) * e3) + I(1) / I(2);
  const jet<I> D = -(K * I(8)) / (M + sqrt(M * M - A2 * K * (I(64) * e3)));
  const jet<I> Qd = (Y + s0 * D * e3) * I(4);
  const jet<I> tan2 = s0 * s0 / (c0 * c0);
  const jet<I> W = sqrt(Qd * Qd * eps + tan2 * e3 + I(1));
  const jet<I> Wh = (Qd * Qd + tan2 * e2) / (W + I(1));
  jet<I> Th(S, I(0)), sT, sdT, cT, T;
  m.fixed_point_steps = degree;  // each step gains two degrees; the exact jet is a fixed point
  for (int k = 0; k <= m.fixed_point_steps; ++k) {
    T = Th * e3 + I(2) * a;
    const jet<I> psi = Wh * T + Th * e2;  // (psi - psi0) / eps, psi0 = 2a - l pi: no constant term
    const jet<I> sn = odd_series(psi, e2, sin_c), cs = even_series(psi, e2, cos_c);  // sin(eps psi')/eps, cos(eps psi')
    const jet<I> cos_psi = cs * C0 - sn * (e2 * S0), sin_psi = cs * S0 + sn * C0;      // cos psi, sin psi / eps
    sT = (s0 * cos_psi + c0 * Qd * sin_psi / W) * sigma;
    sdT = (c0 * Qd * cos_psi - s0 * W * sin_psi * e2) * sigma;
    cT = sqrt(I(1) - sT * sT * e3);
    if (k == m.fixed_point_steps) break;
    Th = D * T * I(4) + (sT * sT - s0 * s0) * (I(4) * eps) / (c0 + cT) - Th * Th * e3 / (I(2) * a);
    Th[0] = I(0);
  }
  m.X1 = odd_series(sT, e3, scaled_detail::arcsin_series<I>(terms));
  m.Y1 = sdT / (cT * I(4)) + sT * (I(1) / I(2) - D * e3 + Th * e3 / (I(4) * a));
  m.X1[0] = I(0);
  m.Y1[0] = I(0);
  return m;
}

// On the curve: a = l pi/2 - atan(eps)/2, cos(atan eps) = (1 + eps^2)^(-1/2) and S0 = -cos(atan eps), exactly.
template <class I>
scaled_map_jets<I> scaled_curve_map(int l, const I& eps, int degree) {
  const I C0 = I(1) / sqrt(I(1) + eps * eps);
  return scaled_map_with_phase(l, eps, I(l) * constant_pi<I>() / I(2) - atan(eps) / I(2), C0, I(-C0), degree);
}

// sin x / x for every real x in the interval x: sinc x = int_0^1 cos(t x) dt, and for every real y
// 1 - y^2/2 + y^4/24 - y^6/720 <= cos y <= 1 - y^2/2 + y^4/24 (Taylor's theorem with the Lagrange remainders
// -cos(xi) y^6/720 and cos(xi) y^4/24, |cos xi| <= 1), so
//   1 - x^2/6 + x^4/120 - x^6/5040 <= sinc x <= 1 - x^2/6 + x^4/120.
template <class I>
I sinc_enclosure(const I& x) {
  const I x2 = sq(x);
  const I upper = I(1) - x2 / I(6) + sq(x2) / I(120);
  return hull(upper - x2 * sq(x2) / I(5040), upper);
}

// d/dx (sin x / x) = -int_0^1 t sin(t x) dt, and sin y = y - y^3/6 + cos(xi) y^5/120 for every real y, so
//   d/dx sinc x in -x/3 + x^3/30 + [-1, 1] |x|^5/840.
template <class I>
I sinc_slope_enclosure(const I& x) {
  const I x2 = sq(x), r = sq(x2) * abs(x) / I(840);
  return -x / I(3) + x * x2 / I(30) + hull(-r, r);
}
// sinc and its derivative over a dual number's box (autodiff/dual.hpp): the band map in the derivative's direction.
template <class T>
dual<T> sinc_enclosure(const dual<T>& x) {
  return {sinc_enclosure(x.v), sinc_slope_enclosure(x.v) * x.d};
}

// Off the curve, in the band of region l next to a = l pi/2: a = l pi/2 - eps tau (tau > 0; at eps = 0,
// A = (-1)^l (1 - 2 tau), so the stable band is 0 < tau < 1).
template <class I>
scaled_map_jets<I> scaled_band_map(int l, const I& eps, const I& tau, int degree) {
  const I x = I(2) * eps * tau;
  const I sinc = sinc_enclosure(x);
  return scaled_map_with_phase(l, eps, I(l) * constant_pi<I>() / I(2) - eps * tau, cos(x), I(-(I(2) * tau * sinc)), degree);
}

// The scaled invariants at the point or box eps of region l's curve: delta/(ab)^2 = Im c21'/(8a),
// rho/(ab)^2 = |c03'|/(8a) and a(eps), each enclosing its value for every eps in the box.  Throws
// std::domain_error where the normal form cannot be formed.
template <class I>
struct scaled_invariants {
  I delta_scaled, rho_scaled, a;
};
template <class I>
scaled_invariants<I> scaled_curve_invariants(int l, const I& eps, int degree = 3) {
  const scaled_map_jets<I> m = scaled_curve_map<I>(l, eps, degree);
  const map_normal_form<I> nf = normalise_map(m.X1, m.Y1, 4);  // 1:4 kept: the curve is A = 0 exactly
  const I scale = I(8) * m.a;
  const cinterval<I>& c03 = nf.c(0, 3);
  return {nf.c(2, 1).im / scale, sqrt(square(c03.re) + square(c03.im)) / scale, m.a};
}

// eps = 1/(ab) at the point b (> 0) of region l's curve: the root of g(eps) = eps a(eps) - 1/b,
// a(eps) = l pi/2 - atan(eps)/2, which is increasing (g' = a - eps/(2(1 + eps^2)) > 0 on [0, 1/2]).
// a(eps) lies in ((2l-1) pi/4, l pi/2), so the root lies in X0 = [2/(l pi b), 4/((2l-1) pi b)]; interval
// Newton steps N(X) = m - g(m)/g'(X), intersected with X, keep it (a root in X is in N(X)) and narrow X
// until it stops shrinking.  Throws std::domain_error if X0 reaches above 1/2 (b too small for the form).
template <class I>
I curve_eps(int l, const I& b) {
  using std::max;
  const I pi = constant_pi<I>();
  I X = hull(I(2) / (I(l) * pi * b), I(4) / (I(2 * l - 1) * pi * b));
  if (!certainly_below(X, 0.5)) throw std::domain_error("scaled form: eps = 1/(ab) may exceed 1/2 at this b (b is too small for it)");
  const auto g = [&](const I& e) { return e * (I(l) * pi / I(2) - atan(e) / I(2)) - I(1) / b; };
  for (int k = 0; k < 60; ++k) {
    const I x = X;
    const I m = midpoint_interval(X);
    const I d = I(l) * pi / I(2) - atan(X) / I(2) - X / (I(2) * (I(1) + X * X));
    if (!certainly_positive(d)) break;
    const I N = m - g(m) / d;
    if (!overlap(N, X)) throw std::logic_error("scaled form: the Newton image misses the box that holds the root");
    X = intersect(N, X);
    if (!(width(X) < width(x))) break;
  }
  return X;
}

}  // namespace diskcert
