#pragma once
// Sections 4 and 6 of the paper: the Hamiltonian coefficients along one free flight, the
// normalising transformation and the integrands of (6.7) and (6.9).
//
// Everything here is generic in two types: I, the real interval type of the parameters,
// and V, the type of the flight variable v (I itself at quadrature nodes, cinterval<I>
// on the Bernstein-ellipse boxes of the error bound).  Every function returns an
// enclosure of the exact expression for all parameters in the parameter boxes and all
// v in the V box.  One formula, one place (the unscaled forms are built on the scaled ones,
// except h40, kept as printed for the tests):
//   scaled_flight / flight : f1, f2, 1/f3, f4 (4.2), (4.7), cos s, sin s (s = a v/pi); flight adds f3, f3^(+-1/2)
//   scaled_fundamental_matrix / fundamental_matrix : X(v) (5.2) without / with its row factors f3^(-+1/2),
//       misprints corrected (MODEL.md section 6)
//   normalising_matrix : N(v) (6.3)
//   scaled_hamiltonian / hamiltonian : h20, h02, h22, h40 (4.7) without / with their powers of f3
//   normal_form_integrands / printed_integrands : the k_ij of K2 and K4 (6.6) combined into
//       [0] k20 + k02                         (integrand of 2 pi c11)
//       [1] 3 k40 + k22 + 3 k04               (integrand of 4 pi c02)
//       [2] F sin nv - G cos nv               (integrand of 4 pi d)
//       [3] F cos nv + G sin nv               (integrand of 4 pi e)
//     with F = k40 - k22 + k04, G = k13 - k31.
//   large_b_split : the row differences w_i w_j - f4 u_i u_j with their cancelling leading terms expanded out,
//       for the large-ab form of the closed form (integrand_form)
#include <Eigen/Core>
#include <array>
#include <type_traits>

#include "autodiff/dual.hpp"
#include "interval/eigen_support.hpp"
#include "interval/interval.hpp"

namespace diskcert {

// c20 = -2 pi^2 / (a^4 b^2) (4.7), as a stand-alone formula for callers without params.
template <class I>
I c20_of(const I& a, const I& b) {
  return -(I(2) * sq(constant_pi<I>())) / (sq(sq(a)) * sq(b));
}

// Which multiple of the Hamiltonian's nonlinear coefficients finish() stores.
//   none       : c20, h20, h02, h22, h40 as (4.7) prints them;
//   ab_squared : each of them times (a b)^2, formed without dividing by b:
//                c20 (ab)^2 = -2 pi^2 / a^2,  h20c (ab)^2 = 4 pi ab,  h02c (ab)^2 = -4 pi ab,
//                and the constants of h22, h40 times (ab)^2.
// K2, K4 (6.6), hence every integrand here and c11, c02, d, e, delta (6.8), are linear in these
// coefficients, so with ab_squared they come out exactly (ab)^2 times the unscaled ones for b > 0,
// and every formula stays analytic at b = 0 (no 1/b left): that is what lets the small-b tail be
// enclosed over a box [0, b0] (verify/small_b_tail.hpp).
enum class coefficient_scale { none, ab_squared };

// Which of two algebraically equal forms normal_form_integrands_t evaluates (large_b_split below):
// direct, or large_ab, where the terms that cancel to ~(ab)^-1 of their size at large ab are removed by
// hand.  finish() picks large_ab when ab >= large_ab_threshold is certain; the choice affects cost and
// width only, never validity (both forms are exact).
enum class integrand_form { direct, large_ab };
inline constexpr int large_ab_threshold = 32;

// The v-independent quantities of one parameter point, as enclosures.
// kappa_scaled (model_params::scale_by_kappa): the parameters with which normal_form_integrands_t
// returns kappa^2 times the integrand of c11 and kappa^4 times the others.  In the closed form below
// u, w carry 1/kappa and kappa, and lambda/2 enters only beside <A>, <B> ~ |u|^2, |w|^2, so with
// kappa u, kappa w in their place (kappa slot = kappa^2, inv_kappa slot = 1) and kappa^2 lambda/2 for
// lambda/2 the c11 integrand (degree 1 in these) gets the factor kappa^2 and the quartic ones kappa^4:
// polynomials in kappa^2 = sin 2 pi lambda / sin 2a, with no 1/kappa left.  That is what keeps them
// bounded as |A| -> 1, where delta itself grows like 1/sin^2 2 pi lambda.
template <class I>
struct model_params {
  int region = 0;   // l
  int n = 0;        // resonance order 4 lambda = n used for d, e (0: none)
  bool detuned = false;  // true unless 4 lambda = n holds exactly (the point is on a resonance curve)
  integrand_form form = integrand_form::direct;  // set by finish()
  I a, b, lambda, kappa;
  // derived, computed once by finish()
  I ab, a2b2, a2b, half_a2b, inv_kappa, inv_pi, a_over_2pi, c20, h20c, h02c, half_lambda, inv24, c17_4, c25_4;

  // After finish(), with kappa2 = kappa^2 > 0: the kappa-scaled parameters (see above); kappa is then
  // no longer kappa.
  void scale_by_kappa(const I& kappa2) {
    kappa = kappa2;
    inv_kappa = I(1);
    half_lambda = kappa2 * lambda / I(2);
  }

  void finish(coefficient_scale scale = coefficient_scale::none) {
    const I pi = constant_pi<I>();
    ab = a * b;
    {
      const auto& ab0 = value_part(ab);
      using B = std::decay_t<decltype(ab0)>;
      form = certainly_nonnegative(ab0 - B(large_ab_threshold)) ? integrand_form::large_ab : integrand_form::direct;
    }
    a2b2 = sq(ab);
    a2b = a * a * b;
    half_a2b = a2b / I(2);
    inv_kappa = I(1) / kappa;
    inv_pi = I(1) / pi;
    a_over_2pi = a / (I(2) * pi);
    half_lambda = lambda / I(2);
    if (scale == coefficient_scale::none) {
      c20 = c20_of(a, b);
      h20c = I(4) * pi / ab;
      h02c = -(I(4) * pi / ab);
      inv24 = I(1) / I(24);
      c17_4 = I(17) / I(4);
      c25_4 = I(25) / I(4);
    } else {
      c20 = -(I(2) * sq(pi)) / sq(a);
      h20c = I(4) * pi * ab;
      h02c = -(I(4) * pi * ab);
      inv24 = a2b2 / I(24);
      c17_4 = I(17) * a2b2 / I(4);
      c25_4 = I(25) * a2b2 / I(4);
    }
  }
};

// delta = c20 lambda^2 - c11 lambda + c02  (6.8)
template <class T>
T delta_of(const T& c20, const T& c11, const T& c02, const T& lambda) { return c20 * sq(lambda) - c11 * lambda + c02; }
// rho = sqrt(d^2 + e^2)  (6.9)
template <class T>
T rho_of(const T& d, const T& e) { return sqrt(sq(d) + sq(e)); }

// The scaled flight quantities: everything the closed form needs, with the growing factor
// f3 = exp(a^2 b f2) divided out.  Only inv_f3 = exp(-a^2 b f2) <= 1 is evaluated, so nothing
// overflows for any b (a^2 b f2 reaches 1e5 at b = 1e4), and products f3 * inv_f3 are never
// formed, which on the complex boxes of the error bound would widen by dependency.
template <class V>
struct scaled_flight_functions {
  V f1, f2, inv_f3, f4, cos_s, sin_s;
};

// t = v / pi in [0, 2] is the argument: the quadrature runs in t, where panel centres and
// half-widths are dyadic and the nodes carry only their own rounding (in v they would carry
// pi's as well, times the integrand's slope).
template <class I, class V>
scaled_flight_functions<V> scaled_flight(const model_params<I>& p, const V& t) {
  scaled_flight_functions<V> r;
  r.f1 = I(1) - t;
  r.f2 = t * (I(2) - t);
  r.inv_f3 = exp(-(r.f2 * p.a2b));
  r.f4 = r.f1 * r.f1 * p.a2b2 + (I(1) - p.b);
  const V s = t * p.a;
  r.cos_s = cos(s);
  r.sin_s = sin(s);
  return r;
}

// The flight quantities with the growing factors as well (for the printed forms and the linear
// theory, where f3 itself appears): the scaled ones plus f3 and f3^(+-1/2).
template <class V>
struct flight_functions : scaled_flight_functions<V> {
  V f3, sqrt_f3, inv_sqrt_f3;
};

template <class I, class V>
flight_functions<V> flight(const model_params<I>& p, const V& v) {
  flight_functions<V> r;
  static_cast<scaled_flight_functions<V>&>(r) = scaled_flight(p, v * p.inv_pi);
  const V e = r.f2 * p.half_a2b;  // f3 = exp(2e)
  r.sqrt_f3 = exp(e);
  r.inv_sqrt_f3 = exp(-e);
  r.f3 = r.sqrt_f3 * r.sqrt_f3;
  return r;
}

template <class V>
using mat2 = Eigen::Matrix<V, 2, 2>;

// X (5.2) without its row factors: row 1 times f3^(1/2), row 2 times f3^(-1/2).
template <class I, class V>
mat2<V> scaled_fundamental_matrix(const model_params<I>& p, const scaled_flight_functions<V>& ff) {
  mat2<V> X;
  X(0, 0) = ff.cos_s + ff.sin_s * p.ab;
  X(0, 1) = ff.sin_s;
  X(1, 0) = (I(1) - ff.f1) * ff.cos_s * p.ab - (I(1) + ff.f1 * p.a2b2) * ff.sin_s;
  X(1, 1) = ff.cos_s - ff.f1 * ff.sin_s * p.ab;
  return X;
}

// X (5.2), misprints corrected (MODEL.md section 6).
template <class I, class V>
mat2<V> fundamental_matrix(const model_params<I>& p, const flight_functions<V>& ff) {
  mat2<V> X = scaled_fundamental_matrix(p, ff);
  X(0, 0) = ff.inv_sqrt_f3 * X(0, 0);
  X(0, 1) = ff.inv_sqrt_f3 * X(0, 1);
  X(1, 0) = ff.sqrt_f3 * X(1, 0);
  X(1, 1) = ff.sqrt_f3 * X(1, 1);
  return X;
}

template <class I, class V>
mat2<V> normalising_matrix(const model_params<I>& p, const mat2<V>& X, const V& v) {
  const V lv = v * p.lambda;
  const V cl = cos(lv), sl = sin(lv);
  mat2<V> N;
  N(0, 0) = X(0, 1) * cl * p.kappa - X(0, 0) * sl * p.inv_kappa;
  N(0, 1) = -(X(0, 1) * sl * p.kappa) - X(0, 0) * cl * p.inv_kappa;
  N(1, 0) = X(1, 1) * cl * p.kappa - X(1, 0) * sl * p.inv_kappa;
  N(1, 1) = -(X(1, 1) * sl * p.kappa) - X(1, 0) * cl * p.inv_kappa;
  return N;
}

template <class V>
struct hamiltonian_coefficients {
  V h20, h02, h22, h40;
};

// h20, h02, h22 and h40 with their powers of f3 divided out: h20 / f3, h02 f3, h22, h40 / f3^2.
template <class I, class V>
hamiltonian_coefficients<V> scaled_hamiltonian(const model_params<I>& p, const scaled_flight_functions<V>& ff, bool with_h40) {
  hamiltonian_coefficients<V> h;
  const V f1sq = ff.f1 * ff.f1;
  h.h20 = (f1sq * p.b + ff.f2 * ff.f4) * p.h20c;
  h.h02 = ff.f2 * p.h02c;
  h.h22 = p.c17_4 - ff.inv_f3 * p.c25_4;
  if (with_h40) {
    const V g = I(50) * ff.inv_f3;
    h.h40 = ((g - I(42)) + f1sq * p.a2b2 * (g - I(54)) - (g - I(51)) * p.b) * p.inv24;
  } else {
    h.h40 = V(I(0));
  }
  return h;
}

// h20, h02, h22, h40 of (4.7).  h40 is kept in the form the paper prints, with every f3, so that
// the tests compare the rescaled h40 / f3^2 of the closed form against it.
template <class I, class V>
hamiltonian_coefficients<V> hamiltonian(const model_params<I>& p, const flight_functions<V>& ff) {
  hamiltonian_coefficients<V> h = scaled_hamiltonian(p, ff, false);
  h.h20 = ff.f3 * h.h20;
  h.h02 = ff.inv_f3 * h.h02;
  const V f1sq = ff.f1 * ff.f1;
  h.h40 = ff.f3 * ((I(50) - ff.f3 * I(42)) + f1sq * p.a2b2 * (I(50) - ff.f3 * I(54)) - (I(50) - ff.f3 * I(51)) * p.b) * p.inv24;
  return h;
}

// Binary forms in (y1, y2): quadratic {c_20, c_11, c_02}, quartic {c_40, c_31, c_22, c_13, c_04}.
template <class V> using form2 = std::array<V, 3>;
template <class V> using form4 = std::array<V, 5>;

namespace detail {
template <class V>
form4<V> product(const form2<V>& A, const form2<V>& B) {
  return {A[0] * B[0], A[0] * B[1] + A[1] * B[0], A[0] * B[2] + A[1] * B[1] + A[2] * B[0], A[1] * B[2] + A[2] * B[1], A[2] * B[2]};
}
}  // namespace detail

enum integrand_mask : unsigned { want_c11 = 1u, want_c02 = 2u, want_de = 4u };

namespace detail {
// The combinations of the k_ij that (6.7) and (6.9) integrate, from the two rows (r1, r2)
// of a matrix M with x = M z:  x1 = r1 . z, x2 = r2 . z.  Returns
//   [0] k20 + k02, [1] 3 k40 + k22 + 3 k04, and F = k40 - k22 + k04, G = k13 - k31 in [2], [3].
template <class I, class V>
std::array<V, 4> form_combinations(const model_params<I>& p, const flight_functions<V>& ff, const hamiltonian_coefficients<V>& h,
                                   const V& r11, const V& r12, const V& r21, const V& r22, unsigned mask) {
  const I two(2);
  const form2<V> X1 = {r11 * r11, r11 * r12 * two, r12 * r12};  // x1^2
  const form2<V> X2 = {r21 * r21, r21 * r22 * two, r22 * r22};  // x2^2
  const V P = ff.f3 * ff.f4 * p.a_over_2pi;  // h2 = P x1^2 + Q x2^2   (5.1)
  const V Q = ff.inv_f3 * p.a_over_2pi;
  // dS1/dv by (6.4); |y|^2 = |z|^2 since the two differ by a rotation
  const form2<V> S = {p.half_lambda - (P * X1[0] + Q * X2[0]), -(P * X1[1] + Q * X2[1]), p.half_lambda - (P * X1[2] + Q * X2[2])};
  const form2<V> Q1 = {h.h20 * X1[0] + h.h02 * X2[0], h.h20 * X1[1] + h.h02 * X2[1], h.h20 * X1[2] + h.h02 * X2[2]};
  std::array<V, 4> out;
  out.fill(V(I(0)));
  if (mask & want_c11) out[0] = (S[0] + S[2]) * (two * p.c20) + Q1[0] + Q1[2];
  if (mask & (want_c02 | want_de)) {
    const form4<V> SS = product(S, S), QS = product(Q1, S), XX = product(X1, X2), X11 = product(X1, X1);
    form4<V> k;
    for (int i = 0; i < 5; ++i) k[i] = SS[i] * p.c20 + QS[i] + XX[i] * h.h22 + X11[i] * h.h40;
    out[1] = (k[0] + k[4]) * I(3) + k[2];
    out[2] = k[0] - k[2] + k[4];
    out[3] = k[3] - k[1];
  }
  return out;
}
}  // namespace detail

namespace detail {
// The differences of the rows u = (k X01, -X00/k), w = (k X11, -X10/k) of N0 (k = p.kappa, 1/k = p.inv_kappa,
// X the scaled X of (5.2), X = ab below):
//   d11 = w1^2 - f4 u1^2,  d22 = w2^2 - f4 u2^2,  d12 = w1 w2 - f4 u1 u2,
// with the cancelling leading terms removed by hand (exact algebra; f4 = X^2 f1^2 + 1 - b, t = 1 - f1,
// C = cos s, S = sin s; checked against the plain differences by the tests):
//   d11 = k^2 (C^2 - (1 - b) S^2 - 2 f1 X S C)
//   d22 = k^-2 (X^2 ((1 - 2 f1)(C^2 - S^2) + b S^2) - 2 X C S (f1 X^2 + t + 1 - b) + S^2 - (1 - b) C^2)
//   d12 = k k^-1 (2 f1 X^2 C S - X (t C^2 + (f1 - 1 + b) S^2) + (2 - b) C S)   (k k^-1 = 1, or kappa^2 once kappa-scaled)
// Why.  At large ab the integrands' two largest terms, alpha <A^2> and beta <B^2> (and alpha W^4, beta V^4),
// are ~(ab)^5 and cancel to ~(ab)^4: beta ~ 2 f2/b and alpha ~ -f4^2 (2 f2/b), while |w|^2 ~ f4 |u|^2 ~ (ab)^3.
// With beta_lead = -h02 Q (= 2 f2/b unscaled) and h20c = -h02c, exactly
//   alpha = alpha_r - f4^2 beta_lead,  alpha_r = (c20 P - f1^2 b h20c) P + h40,   beta = c20 Q^2 + beta_lead,
// so alpha A^2 + beta B^2 = beta_lead (B - f4 A)(B + f4 A) + alpha_r A^2 + c20 Q^2 B^2, and B - f4 A is a sum
// of these differences, each one power of ab below the terms it replaces.  That power is what the double
// intervals (and the double-double node sums of flight_integrals.hpp) no longer lose at large b.
template <class V>
struct large_b_differences {
  V d11, d22, d12;
};
template <class I, class V>
large_b_differences<V> large_b_split(const model_params<I>& p, const scaled_flight_functions<V>& ff) {
  const V &C = ff.cos_s, &S = ff.sin_s, &f1 = ff.f1;
  const V CC = C * C, SS = S * S, CS = C * S;
  const V t = I(1) - f1;
  const I one_minus_b = I(1) - p.b;
  large_b_differences<V> d;
  d.d11 = (CC - SS * one_minus_b - f1 * CS * (I(2) * p.ab)) * (p.kappa * p.kappa);
  d.d22 = ((((I(1) - I(2) * f1) * (CC - SS) + SS * p.b) * p.a2b2 - CS * (I(2) * p.ab) * (f1 * p.a2b2 + t + one_minus_b)) + SS -
           CC * one_minus_b) * (p.inv_kappa * p.inv_kappa);
  d.d12 = ((f1 * CS * (I(2) * p.a2b2) - (t * CC + (f1 - one_minus_b) * SS) * p.ab) + CS * (I(2) - p.b)) * (p.kappa * p.inv_kappa);
  return d;
}
}  // namespace detail

// The integrands as the paper prints them: x = N(v) y with N of (6.3), and the factors
// sin nv, cos nv of (6.9).  Kept as the reference the invariant form is tested against.
template <class I, class V>
std::array<V, 4> printed_integrands(const model_params<I>& p, const V& v, unsigned mask) {
  const flight_functions<V> ff = flight(p, v);
  const mat2<V> X = fundamental_matrix(p, ff);
  const mat2<V> N = normalising_matrix(p, X, v);
  const hamiltonian_coefficients<V> h = hamiltonian(p, ff);
  auto c = detail::form_combinations(p, ff, h, N(0, 0), N(0, 1), N(1, 0), N(1, 1), mask);
  std::array<V, 4> out = {c[0], c[1], V(I(0)), V(I(0))};
  if (mask & want_de) {
    const V nv = v * I(p.n);
    const V cn = cos(nv), sn = sin(nv);
    out[2] = c[2] * sn - c[3] * cn;  // F sin nv - G cos nv
    out[3] = c[2] * cn + c[3] * sn;  // F cos nv + G sin nv
  }
  return out;
}

// The same integrands (same integrals over [0, 2 pi]), in the rotated variables
// z = R(lambda v) y.  Since N(v) = N0(v) R(lambda v) with N0 = [[k x12, -x11/k], [k x22, -x21/k]],
// x = N0 z, and |y| = |z|:
//   * k20 + k02 and 3 k40 + k22 + 3 k04 are rotation invariants: the same function of v in
//     y and in z, pointwise;
//   * F + iG is 16 times the zeta^4 coefficient (zeta = y1 + i y2) of K4, so it picks up
//     exp(4 i lambda v) under the rotation: F + iG = (F_z + i G_z) exp(4 i lambda v), and
//     e - i d = (1/4 pi) Int (F_z + i G_z) exp(i (4 lambda - n) v) dv.
// On the resonance curve 4 lambda = n exactly and the oscillating factors cancel: the
// integrands [2], [3] are -G_z and F_z.  Off it (p.detuned) the phase psi = (4 lambda - n) v
// is kept.  No cos(lambda v), sin(lambda v), sin nv or cos nv remain: fewer enclosures to
// widen, no growth on the Bernstein ellipse, and no oscillation in high regions.
// The same integrands (the same functions of v) in closed form.  With x1 = u . z, x2 = w . z
// (u, w the rows of N0), A = x1^2, B = x2^2 and z = (cos t, sin t), K2 and K4 are polynomials
// in A, B (|z| = 1):
//   S = lambda/2 - P A - Q B,  K2 = 2 c20 S + h20 A + h02 B,
//   K4 = c20 S^2 + (h20 A + h02 B) S + h22 A B + h40 A^2,
// and the integrands are averages over t and the e^{4it} Fourier coefficient:
//   k20 + k02 = 2 <K2>,   3k40 + k22 + 3k04 = 8 <K4>,   F + iG = alpha W^4 + beta V^4 + gamma W^2 V^2,
// where W = u1 - i u2, V = w1 - i w2, <A> = |u|^2/2, <A^2> = 3|u|^4/8, <AB> = (|u|^2|w|^2)/4 + Re(W^2 conj V^2)/8,
//   alpha = c20 P^2 - h20 P + h40,  beta = c20 Q^2 - h02 Q,  gamma = 2 c20 P Q - h20 Q - h02 P + h22.
// Every term is homogeneous of degree 0 in f3: u, W ~ f3^(-1/2), w, V ~ f3^(1/2), P, h20 ~ f3,
// Q, h02 ~ 1/f3, h40 ~ f3^2, so alpha ~ f3^2, beta ~ f3^(-2), gamma ~ 1.  Each factor is
// therefore evaluated with its power of f3 divided out (hats below), which is exact algebra:
//   u^ = f3^(1/2) u,  w^ = f3^(-1/2) w  (the rows of X (5.2) without their prefactors),
//   P^ = f4 a/2pi,  Q^ = a/2pi,  h20^ = (4 pi/ab)(f1^2 b + f2 f4),  h02^ = -(4 pi/ab) f2,
//   h40^ = h40/f3^2 = ((50/f3 - 42) + f1^2 a^2b^2 (50/f3 - 54) - (50/f3 - 51) b)/24  (4.7).
// Far fewer operations than expanding the forms, hence tighter enclosures and faster; the tests
// check it pointwise against the printed form, which keeps every f3.
// normal_form_integrands_t takes t = v / pi (see scaled_flight); normal_form_integrands takes v.
template <class I, class V>
std::array<V, 4> normal_form_integrands_t(const model_params<I>& p, const V& t, unsigned mask) {
  const scaled_flight_functions<V> ff = scaled_flight(p, t);
  const mat2<V> X = scaled_fundamental_matrix(p, ff);
  const hamiltonian_coefficients<V> h = scaled_hamiltonian(p, ff, (mask & (want_c02 | want_de)) != 0);
  const V u1 = X(0, 1) * p.kappa, u2 = -(X(0, 0) * p.inv_kappa);
  const V w1 = X(1, 1) * p.kappa, w2 = -(X(1, 0) * p.inv_kappa);
  const V &h02 = h.h02, &h22 = h.h22, &h40 = h.h40;
  const V P = ff.f4 * p.a_over_2pi;  // h2 = P x1^2 + Q x2^2 (5.1), scaled
  const I& Q = p.a_over_2pi;
  const V uu = u1 * u1 + u2 * u2, ww = w1 * w1 + w2 * w2;
  const V mA = uu * I(0.5), mB = ww * I(0.5);  // <A>, <B> (scaled)
  std::array<V, 4> out;
  out.fill(V(I(0)));
  const I two(2);
  // The large-ab form (large_b_split): P = f4 Q, h20 = (f1^2 b + f2 f4) h20c, h02 = f2 h02c, h20c = -h02c give
  //   h20 <A> + h02 <B> = h20c (f1^2 b <A> - f2 (<B> - f4 <A>)),  <B> - f4 <A> = (d11 + d22)/2,
  //   alpha = alpha_r - f4^2 beta_lead,  beta = beta_r + beta_lead,
  // exactly, without the cancelling ~(ab)^5 terms; the direct form is cheaper where ab is small.
  const bool split = p.form == integrand_form::large_ab;
  const V zero(I(0));
  const detail::large_b_differences<V> D = split ? detail::large_b_split(p, ff) : detail::large_b_differences<V>{zero, zero, zero};
  const V f1sq_b = ff.f1 * ff.f1 * p.b;
  const V M = (ff.f4 * mA + mB) * Q;  // P <A> + Q <B>
  const V hAB = split ? (f1sq_b * mA - ff.f2 * (D.d11 + D.d22) * I(0.5)) * p.h20c : h.h20 * mA + h02 * mB;  // h20 <A> + h02 <B>
  if (mask & want_c11) out[0] = ((p.half_lambda - M) * (two * p.c20) + hAB) * two;
  if (mask & (want_c02 | want_de)) {
    // alpha, beta (direct) or alpha_r, beta_r (split, plus the beta_lead terms below); and, by the same
    // identities, gamma = 2 c20 P Q - h20 Q - h02 P + h22 = 2 c20 P Q - f1^2 b h20c Q + h22 (the ~ab terms cancel exactly)
    const V beta_lead = split ? V(-(h02 * Q)) : zero;  // used by the split form only
    const V alpha_x = split ? (p.c20 * P - f1sq_b * p.h20c) * P + h40 : (p.c20 * P - h.h20) * P + h40;
    const V beta_x = split ? V(p.c20 * Q * Q) : (V(p.c20 * Q) - h02) * Q;
    const V gamma = (P * (two * p.c20) - f1sq_b * p.h20c) * Q + h22;
    // W^2 = (u1^2 - u2^2) - 2 i u1 u2,  V^2 likewise
    const V W2r = u1 * u1 - u2 * u2, W2i = -(two * u1 * u2);
    const V V2r = w1 * w1 - w2 * w2, V2i = -(two * w1 * w2);
    if (mask & want_c02) {
      const V mA2 = uu * uu * I(0.375), mB2 = ww * ww * I(0.375);
      const V mAB = uu * ww * I(0.25) + (W2r * V2r + W2i * V2i) * I(0.125);
      // c20 <S^2> + <Q1 S> + h22 <AB> + h40 <A^2>, collected by <A^2>, <B^2>, <AB>:
      //   c20 (l/2)(l/2 - 2M) + (l/2)(h20 <A> + h02 <B>) + alpha <A^2> + beta <B^2> + gamma <AB>,  M = P<A> + Q<B>,
      // split: alpha <A^2> + beta <B^2> = (3/8) beta_lead (|w|^2 - f4 |u|^2)(|w|^2 + f4 |u|^2) + alpha_r <A^2> + beta_r <B^2>
      V K4avg = (p.half_lambda - M * two) * (p.c20 * p.half_lambda) + hAB * p.half_lambda + alpha_x * mA2 + beta_x * mB2 + gamma * mAB;
      if (split) K4avg = K4avg + beta_lead * (D.d11 + D.d22) * (ww + ff.f4 * uu) * I(0.375);
      out[1] = K4avg * I(8);
    }
    if (mask & want_de) {
      const V W4r = W2r * W2r - W2i * W2i, W4i = two * W2r * W2i;
      const V V4r = V2r * V2r - V2i * V2i, V4i = two * V2r * V2i;
      const V WVr = W2r * V2r - W2i * V2i, WVi = W2r * V2i + W2i * V2r;
      V F = alpha_x * W4r + beta_x * V4r + gamma * WVr;
      V G = alpha_x * W4i + beta_x * V4i + gamma * WVi;
      if (split) {
        // alpha W^4 + beta V^4 = beta_lead (V^2 - f4 W^2)(V^2 + f4 W^2) + alpha_r W^4 + beta_r V^4,
        // V^2 - f4 W^2 = (d11 - d22) - 2 i d12
        const V Dr = D.d11 - D.d22, Di = -(two * D.d12);
        const V Sr = V2r + ff.f4 * W2r, Si = V2i + ff.f4 * W2i;
        F = F + beta_lead * (Dr * Sr - Di * Si);
        G = G + beta_lead * (Dr * Si + Di * Sr);
      }
      if (p.detuned) {
        const V psi = t * ((I(4) * p.lambda - I(p.n)) * constant_pi<I>());
        const V cp = cos(psi), sp = sin(psi);
        out[2] = -(F * sp + G * cp);
        out[3] = F * cp - G * sp;
      } else {
        out[2] = -G;
        out[3] = F;
      }
    }
  }
  return out;
}

template <class I, class V>
std::array<V, 4> normal_form_integrands(const model_params<I>& p, const V& v, unsigned mask) {
  return normal_form_integrands_t(p, v * p.inv_pi, mask);
}

// The rotated-form route (expanding the quadratic and quartic forms in z), kept as a second
// reference for the tests.
template <class I, class V>
std::array<V, 4> rotated_form_integrands(const model_params<I>& p, const V& v, unsigned mask) {
  const flight_functions<V> ff = flight(p, v);
  const mat2<V> X = fundamental_matrix(p, ff);
  const hamiltonian_coefficients<V> h = hamiltonian(p, ff);
  auto c = detail::form_combinations(p, ff, h, X(0, 1) * p.kappa, -(X(0, 0) * p.inv_kappa), X(1, 1) * p.kappa,
                                     -(X(1, 0) * p.inv_kappa), mask);
  std::array<V, 4> out = {c[0], c[1], V(I(0)), V(I(0))};
  if (mask & want_de) {
    if (p.detuned) {
      const V psi = v * (I(4) * p.lambda - I(p.n));
      const V cp = cos(psi), sp = sin(psi);
      out[2] = -(c[2] * sp + c[3] * cp);
      out[3] = c[2] * cp - c[3] * sp;
    } else {
      out[2] = -c[3];
      out[3] = c[2];
    }
  }
  return out;
}

}  // namespace diskcert
