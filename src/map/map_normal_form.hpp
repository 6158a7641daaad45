#pragma once
// Birkhoff normal form of an area-preserving map of the plane at an elliptic fixed point.
//
// Input: jets (X1, X2) of degree D in (x, y) with constant terms exactly 0, enclosing the Taylor
// coefficients of a map F that preserves dx ^ dy, for every parameter in its box.
//
// 1. Linear normalisation.  M = DF(0), A = tr M / 2 with |A| < 1 certified.  The rotation angle
//    theta is fixed by the orientation, not by arccos alone: M is conjugate by a real matrix of
//    determinant 1 to the rotation through theta that a Hamiltonian flow with positive frequency
//    makes, and then m12 = sin theta x (a positive quadratic form), so sin theta has the sign of m12:
//    theta = sign(m12) arccos A (mod 2 pi).  (In region 2 of the disk problem m12 = 4 sin 2a < 0 and
//    theta = -arccos A, i.e. lambda = 1 - arccos A / 2pi, as (5.5) says.)  With mu = e^(i theta),
//    u = (mu - m22, m12) is a left eigenvector (u M = mu u, by the characteristic equation and det M
//    = 1); scaled by D^(-1/2), D = m12 sin theta > 0, the coordinate w = u1 x + u2 y has
//    x = (conj(u2) w - u2 conj(w)) / (2i), y = (u1 conj(w) - conj(u1) w) / (2i), Re w and -Im w
//    are canonical, and w o F = mu w + O(2).
// 2. Degree by degree, d = 2 .. D-1, the terms w^j conj(w)^k (j + k = d) of F in w are removed by
//    w -> w + phi(w) with phi_jk = f_jk / (mu^(j-k) - mu), except the resonant ones: j - k = 1
//    always, and j - k - 1 divisible by N when resonance order N > 0 is asked for (1:N, mu^N = 1:
//    taken as exact because the point is certified to lie on the resonance curve, which enclosures
//    cannot show).  A term whose coefficient is exactly 0 needs no removal (phi_jk = 0: the even degrees of
//    an odd map, so its 1:3 resonance is no obstacle); otherwise a divisor whose enclosure contains 0
//    throws small_divisor.  The conjugation
//    G = Phi^-1 o F o Phi is computed in jets, Phi^-1 by the fixed point Psi = w - phi(Psi), which
//    gains d - 1 degrees per step (skipped when every phi_jk is exactly 0, as at even degrees of an odd
//    map).  At degree D the non-resonant terms are dropped, which is what
//    removing them would do at that degree.
// 3. Output: G(w) = mu (w + sum c_jk w^j conj(w)^k) over the resonant (j, k), each c_jk enclosed.
//
// Invariance.  c21 and (at 1:4) c03 are the coefficients of the lowest nonlinear resonant degree:
// every near-identity conjugacy that normalises degree 2 gives the same ones, since the resonant
// part of phi at degree 3 does not change degree-3 resonant terms.  Re c21 = 0 for an area-
// preserving F (checked: std::domain_error otherwise).  Beyond degree 3 the conjugacy used here is polynomial,
// not symplectic, so higher coefficients depend on the free choices and are reported as computed,
// not as invariants.
#include <stdexcept>
#include <string>
#include <vector>

#include "autodiff/jet.hpp"
#include "interval/complex_interval.hpp"
#include "interval/interval.hpp"
#include "interval/sign.hpp"

namespace diskcert {

struct small_divisor : std::domain_error {
  using std::domain_error::domain_error;
};

template <class I>
struct normal_form_term {
  int j, k;             // w^j conj(w)^k
  cinterval<I> c;       // coefficient in G(w) = mu (w + sum c_jk w^j conj(w)^k)
};

template <class I>
struct map_normal_form {
  I A, sin_theta;   // cos theta = A
  cinterval<I> mu;  // e^(i theta)
  int resonance = 0;
  std::vector<normal_form_term<I>> terms;  // resonant (j, k), by degree
  const cinterval<I>& c(int j, int k) const {
    for (const auto& t : terms)
      if (t.j == j && t.k == k) return t.c;
    throw std::out_of_range("map normal form: no resonant term w^" + std::to_string(j) + " conj(w)^" + std::to_string(k));
  }
};

namespace detail {
template <class I>
using cjet = jet<cinterval<I>>;

// conj(f(w, conj w)) as a jet in (w, conj w): coefficient (j, k) <- conj of coefficient (k, j).
template <class I>
cjet<I> conjugate_jet(const cjet<I>& f) {
  cjet<I> r = f;
  const jet_space* s = f.space();
  if (!s) return cjet<I>(conj(f.constant()));
  for (int m = 0; m < s->size(); ++m) r[s->index({s->exponent(m, 1), s->exponent(m, 0)})] = conj(f[m]);
  return r;
}

inline bool resonant(int j, int k, int order) {
  const int r = j - k - 1;
  return r == 0 || (order > 0 && r % order == 0);
}

// mu^n for integer n (n may be negative: conj(mu)^|n|, |mu| = 1).
template <class I>
cinterval<I> power_of(const cinterval<I>& mu, int n) {
  cinterval<I> r(I(1)), base = n < 0 ? conj(mu) : mu;
  for (int i = 0; i < (n < 0 ? -n : n); ++i) r = r * base;
  return r;
}

// The map in the complex coordinate w: W(w, conj w) = w o F o (x, y)(w, conj w).
template <class I>
cjet<I> map_in_w(const jet<I>& X1, const jet<I>& X2, map_normal_form<I>& nf) {
  const I m11 = X1.coefficient({1, 0}), m12 = X1.coefficient({0, 1}), m21 = X2.coefficient({1, 0}), m22 = X2.coefficient({0, 1});
  // the construction of u below uses det DF = 1 (area preservation at the linear level): checked
  const I det_minus_1 = m11 * m22 - m12 * m21 - I(1);
  if (certainly_nonzero(det_minus_1)) throw std::domain_error("map normal form: det DF excludes 1 (the map does not preserve area)");
  nf.A = (m11 + m22) / I(2);
  if (!certainly_between(nf.A, -1, 1)) throw std::domain_error("map normal form: |tr DF / 2| < 1 is not certified (not elliptic)");
  if (!certainly_nonzero(m12)) throw std::domain_error("map normal form: the sign of DF_12 is not certified");
  const I root = sqrt((I(1) - nf.A) * (I(1) + nf.A));
  nf.sin_theta = certainly_positive(m12) ? root : -root;
  nf.mu = cinterval<I>(nf.A, nf.sin_theta);
  const I scale = sqrt(m12 * nf.sin_theta);
  const cinterval<I> u1 = (nf.mu - m22) / scale, u2 = cinterval<I>(m12 / scale);
  const jet_space& S = jet_space::get({1, 1}, X1.space()->max_weight());
  const cjet<I> w = cjet<I>::variable(S, 0), wb = cjet<I>::variable(S, 1);
  const cinterval<I> minus_half_i(I(0), I(-1) / I(2));  // 1 / (2i)
  const cjet<I> x = (w * conj(u2) - wb * u2) * minus_half_i, y = (wb * u1 - w * conj(u1)) * minus_half_i;
  cjet<I> W = compose(X1, std::vector<cjet<I>>{x, y}) * u1 + compose(X2, std::vector<cjet<I>>{x, y}) * u2;
  W[S.index({1, 0})] = nf.mu;  // the linear part is exactly mu w (the enclosures contain it)
  W[S.index({0, 1})] = cinterval<I>(I(0));
  return W;
}

// One normalisation step at degree d: F -> Phi^-1 o F o Phi.
template <class I>
cjet<I> normalise_degree(const cjet<I>& F, int d, const cinterval<I>& mu, int order) {
  const jet_space& S = *F.space();
  cjet<I> phi(S);
  for (int m = 0; m < S.size(); ++m) {
    if (S.weight(m) != d) continue;
    const int j = S.exponent(m, 0), k = S.exponent(m, 1);
    if (resonant(j, k, order)) continue;
    if (exactly_zero(F[m])) continue;  // no term to remove (an odd map's even degrees): phi_jk = 0 whatever the divisor
    const cinterval<I> divisor = power_of(mu, j - k) - mu;
    try {
      phi[m] = F[m] / divisor;
    } catch (const std::domain_error&) {
      throw small_divisor("map normal form: the divisor of w^" + std::to_string(j) + " conj(w)^" + std::to_string(k) + " may be 0 (near a 1:" +
                          std::to_string(std::abs(j - k - 1)) + " resonance)");
    }
  }
  bool nothing = true;
  for (int m = 0; m < S.size(); ++m) nothing = nothing && exactly_zero(phi[m]);
  if (nothing) return F;  // Phi is the identity
  const cjet<I> w = cjet<I>::variable(S, 0);
  const cjet<I> Phi = w + phi;
  const cjet<I> FPhi = compose(F, std::vector<cjet<I>>{Phi, conjugate_jet<I>(Phi)});
  cjet<I> Psi = w;  // Phi^-1: error of order d + n (d - 1) after n steps
  for (int order_now = d; order_now <= S.max_weight(); order_now += d - 1) Psi = w - compose(phi, std::vector<cjet<I>>{Psi, conjugate_jet<I>(Psi)});
  return compose(Psi, std::vector<cjet<I>>{FPhi, conjugate_jet<I>(FPhi)});
}
}  // namespace detail

// The normal form of (X1, X2) to its degree D (>= 3), non-resonant (order 0) or at resonance 1:order.
template <class I>
map_normal_form<I> normalise_map(const jet<I>& X1, const jet<I>& X2, int order) {
  if (!X1.space() || X1.space() != X2.space() || X1.space()->variables() != 2) throw std::invalid_argument("normalise_map: two jets in two variables");
  if (!exactly_zero(X1.constant()) || !exactly_zero(X2.constant())) throw std::invalid_argument("normalise_map: the fixed point must be the origin exactly");
  map_normal_form<I> nf;
  nf.resonance = order;
  detail::cjet<I> G = detail::map_in_w(X1, X2, nf);
  const jet_space& S = *G.space();
  for (int d = 2; d < S.max_weight(); ++d) G = detail::normalise_degree(G, d, nf.mu, order);
  for (int m = 0; m < S.size(); ++m) {
    const int j = S.exponent(m, 0), k = S.exponent(m, 1);
    if (S.weight(m) >= 2 && detail::resonant(j, k, order)) nf.terms.push_back({j, k, G[m] / nf.mu});
  }
  // an area-preserving F has Re c21 = 0: an enclosure excluding 0 means the input is not one
  if (certainly_nonzero(nf.c(2, 1).re)) throw std::domain_error("map normal form: Re c21 excludes 0 (the map does not preserve area)");
  return nf;
}

}  // namespace diskcert
