#pragma once
// The perturbed Hamiltonian (4.4)-(4.7) derived from first principles, as jets.
//
// Units m = R = omega2 = 1 (alpha = omega2 = 1, beta = 0), so g = b/4 and h = a^2 b / 8 by (4.8).
// The chain, each step the paper's formula and nothing else:
//   (2.8)  the action of the unperturbed bounce, I = (1/2pi) oint p_zeta dzeta = 2 sqrt(2g) h^(3/2) / (3 pi)
//   (4.3)  J = I + r/4,  xi = x1,  eta = x2/4 (valency 4/(m R^2 omega2) = 4)
//   (4.1)  P = (3 pi g)^(1/3) J^(1/3) f1(v),  Q = (9 pi^2/(8 g))^(1/3) J^(2/3) f2(v)   (J^(2/3): MODEL.md section 6)
//   (3.3)  q from xi at zeta = Q:  tan(q/2) e^(-4 cos q) = e^(4 zeta) tan(xi/2) e^(-4 cos xi)
//   (3.2)  p = eta df/dq,  p_zeta = P + eta df/dzeta,  with f = xi(zeta, q) of (3.3):
//            df/dq = (1 + 4 sin^2 q) sin xi / (sin q (1 + 4 sin^2 xi)),  df/dzeta = -4 sin xi / (1 + 4 sin^2 xi)
//          (implicit differentiation of (3.3): d/dq ln tan(q/2) = 1/sin q)
//   (1.6)  H = 2 p^2 + 4 sin q p p_zeta + (1/2)(1 + 4 sin^2 q) p_zeta^2 + 1/(8 cos^2 q) + g (zeta + cos q)
//   and K = 4 H (valency 4, time omega2 t = t): the Hamiltonian of the perturbed motion (4.4).
//
// q is odd in xi, so q = xi w with w = e^(4Q) (1 + O(xi^2)); w solves
//   w psi(xi w) = e^(4Q) psi(xi),   psi(x) = (tan(x/2)/x) e^(-4 cos x),
// by the chord iteration w <- w - (w psi(xi w) - e^(4Q) psi(xi)) / psi(0).  In exact jet
// arithmetic each step raises the order in xi of the error by 2 (the derivative of the left side
// in w is psi(0) + O(xi^2)), and the start e^(4Q) is exact to O(xi^2): two steps give w exactly to
// weight 4, three are taken.  In interval jet arithmetic each step encloses the exact one, so the
// final coefficients enclose the Taylor coefficients of the true w.
//
// derived_hamiltonian<I>(a, b, t) returns the jet of K in (x1, x2, r) at v = pi t, its
// coefficients enclosing the exact Taylor coefficients for every a, b, t in their boxes
// (0 <= t < 2: one free flight).  The constant term (4 Gamma(I) + 4 g) is included.
#include <array>
#include <string>
#include <vector>

#include "autodiff/jet.hpp"
#include "interval/interval.hpp"

namespace diskcert {

// The space of the perturbed Hamiltonian's jets: (x1, x2, r), weights 1, 1, 2, weighted degree <= 4
// (22 monomials), the grading of (4.4) in which H2 + H4 is exactly the truncation.
inline const jet_space& hamiltonian_space() { return jet_space::get({1, 1, 2}, 4); }

// The v-independent constants of the chain.
template <class I>
struct derivation_constants {
  I g, h, action, cP, cQ;
  static derivation_constants make(const I& a, const I& b) {
    const I pi = constant_pi<I>();
    derivation_constants c;
    c.g = b / I(4);
    c.h = a * a * b / I(8);
    c.action = I(2) * sqrt(I(2) * c.g) * c.h * sqrt(c.h) / (I(3) * pi);  // (2.8), m = 1
    c.cP = exp(log(I(3) * pi * c.g) / I(3));                             // (3 m^2 pi g)^(1/3)
    c.cQ = exp(log(I(9) * pi * pi / (I(8) * c.g)) / I(3));                // (9 pi^2 / (8 m^2 g))^(1/3)
    return c;
  }
};

// psi(x) = (tan(x/2)/x) e^(-4 cos x) for x without constant term.
template <class I>
jet<I> implicit_relation_psi(const jet<I>& x) {
  return half_tan_over_x_nilpotent(x) * exp(cos(x) * I(-4));
}

// w = q / xi for q solving (3.3) at zeta (a jet without x-dependence, e.g. Q); xi without constant term.
template <class I>
jet<I> solve_implicit_relation(const jet<I>& zeta, const jet<I>& xi) {
  const jet<I> rhs = exp(zeta * I(4)) * implicit_relation_psi(xi);
  const I psi0 = exp(I(-4)) / I(2);
  jet<I> w = exp(zeta * I(4));
  for (int step = 0; step < 3; ++step) w = w - (w * implicit_relation_psi(xi * w) - rhs) / psi0;
  return w;
}

// The canonical change (3.2) at zeta: p and p_zeta - P as jets, from xi, eta and w = q/xi.
template <class I>
struct section3_momenta {
  jet<I> q, p, pzeta_minus_P;
};

template <class I>
section3_momenta<I> section3_change(const jet<I>& xi, const jet<I>& eta, const jet<I>& w) {
  section3_momenta<I> m;
  m.q = xi * w;
  const jet<I> sq = sin(m.q), sxi = sin(xi);
  const jet<I> one(I(1));
  const jet<I> wq = (one + sq * sq * I(4)), wxi = (one + sxi * sxi * I(4));
  // sin xi / sin q = sinc(xi) / (w sinc(q)): the removable singularity at xi = 0 taken out exactly
  const jet<I> dfdq = wq * sinc_nilpotent(xi) / (wxi * w * sinc_nilpotent(m.q));
  const jet<I> dfdzeta = sxi * I(-4) / wxi;
  m.p = eta * dfdq;
  m.pzeta_minus_P = eta * dfdzeta;
  return m;
}

template <class I>
jet<I> derived_hamiltonian(const I& a, const I& b, const I& t) {
  const derivation_constants<I> c = derivation_constants<I>::make(a, b);
  const jet<I> x1 = jet<I>::variable(hamiltonian_space(), 0), x2 = jet<I>::variable(hamiltonian_space(), 1), r = jet<I>::variable(hamiltonian_space(), 2);
  const jet<I> J = jet<I>(c.action) + r / I(4);
  const I f1 = I(1) - t, f2 = t * (I(2) - t);
  const jet<I> P = rational_power(J, 1, 3) * (c.cP * f1);
  const jet<I> Q = rational_power(J, 2, 3) * (c.cQ * f2);
  const jet<I> xi = x1, eta = x2 / I(4);
  const jet<I> w = solve_implicit_relation(Q, xi);
  const section3_momenta<I> m = section3_change(xi, eta, w);
  const jet<I> sq = sin(m.q), cq = cos(m.q);
  const jet<I> pz = P + m.pzeta_minus_P;
  const jet<I> H = m.p * m.p * I(2) + sq * m.p * pz * I(4) + (jet<I>(I(1)) + sq * sq * I(4)) * pz * pz / I(2) + reciprocal(cq * cq * I(8)) +
                   (Q + cq) * c.g;
  return H * I(4);
}

}  // namespace diskcert
