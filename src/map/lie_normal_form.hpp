#pragma once
// Symplectic (Lie-series) Birkhoff normal form of an area-preserving map: P = R o exp(X_H), with R the
// rotation w -> mu w and H a real polynomial Hamiltonian in normal form (resonant monomials only).
//
// Conventions.  w = X - iY with (X, Y) canonical (map_normal_form.hpp, step 1); a real Hamiltonian
// H = sum h_ab w^a conj(w)^b (h_ba = conj h_ab) has the vector field dw/dt = 2i dH/dconj(w) (X' = H_Y,
// Y' = -H_X; H = |w|^2/2 turns w by e^(it), the positive frequency); exp(X_H) is
// its time-one map, sum_k L^k(w)/k! with L f = X df/dw + conj(X) df/dconj(w), a finite sum in the ring
// because X has degree >= 3 (H of degree >= 4) and each L raises the degree by >= 2.
//
// Algorithm, each step exact in the truncated ring (degree D of the map, D + 1 of H):
//   log:   H = log(T) for T = R^-1 o P = id + O(3): H += the Hamiltonian of the lowest-degree part of
//          T - exp(X_H), degree by degree (that part is a Hamiltonian vector field, because T and
//          exp(X_H) are symplectic and agree below it); h_{j,k+1} = -i r_jk / (2 (k + 1)), h_{a,0} = conj h_{0,a}.
//   normalise: at Hamiltonian degree d = 4 .. D + 1, chi_ab = -h_ab / (1 - mu^(a-b)) for the non-resonant
//          (a, b) of degree d, P <- exp(-X_chi) o P o exp(X_chi) (exactly symplectic: exp(-X_chi) is the
//          inverse flow), since R^-1 o exp(-X_chi) o R = exp(-X_(chi o R)) and so the degree-d part of H
//          becomes h + chi - chi o R.  Resonant: a = b, and a - b divisible by N at 1:N.
// The result H is R-invariant, so P^N = exp(N X_H) + O(D + 1) at 1:N (R^N = id): the N-th iterate is the
// time-N map of H.  Coefficients: beta_k = h_{k+1,k+1} (I^(k+1) with I = |w|^2), and at 1:4 the resonant
// g40 = h_40, g51 = h_51, ...  They relate to the polynomial normal form by c21 = 4 i h22, c03 = 8 i h04
// (so h22 = Im c21 / 4 = 2 a delta, |h40| = |c03| / 8 = a rho).
//
// Invariance.  The normal form to degree 4 (h22, h40) is unique; at degree 6 (h33, h51) it depends on
// the resonant part of chi at degree 4, which this algorithm sets to 0; combinations invariant under
// that freedom (Delta6 at the ends of a section, doc/higher-order.md) are what verdicts use.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "map/map_normal_form.hpp"

namespace diskcert {

template <class I>
struct lie_normal_form {
  cinterval<I> mu;
  int resonance = 0;
  detail::cjet<I> H;  // in (w, conj w), degree D + 1, resonant terms only (up to rounding of the others: 0)
  const cinterval<I>& h(int a, int b) const { return H.coefficient({a, b}); }
};

namespace detail {

// The w-component of X_H = 2i dH/dconj(w), in the map's space S (degree one less than H's).
template <class I>
cjet<I> hamiltonian_field(const cjet<I>& H, const jet_space& S) {
  const jet_space& SH = *H.space();
  cjet<I> X(S);
  const cinterval<I> two_i(I(0), I(2));
  for (int m = 0; m < SH.size(); ++m) {
    const int a = SH.exponent(m, 0), b = SH.exponent(m, 1);
    if (b == 0 || a + b - 1 > S.max_weight()) continue;
    X[S.index({a, b - 1})] = H[m] * cinterval<I>(I(b)) * two_i;
  }
  return X;
}

// exp(X_H)(w): the time-one map, as the w-component.
template <class I>
cjet<I> lie_exp(const cjet<I>& H, const jet_space& S) {
  const cjet<I> X = hamiltonian_field(H, S), Xb = conjugate_jet<I>(X);
  cjet<I> term = cjet<I>::variable(S, 0), sum = term;
  for (int k = 1; k <= S.max_weight(); ++k) {
    term = (X * term.partial(0) + Xb * term.partial(1)) / I(k);
    bool zero = true;
    for (int m = 0; m < S.size(); ++m) zero = zero && exactly_zero(term[m]);
    if (zero) break;
    sum += term;
  }
  return sum;
}

// The real Hamiltonian whose field's w-component is the homogeneous r (degree d) of the space S; in SH.
template <class I>
cjet<I> hamiltonian_of_field(const cjet<I>& r, int d, const jet_space& SH) {
  const jet_space& S = *r.space();
  cjet<I> H(SH);
  const cinterval<I> minus_i_half(I(0), I(-1) / I(2));
  for (int m = 0; m < S.size(); ++m) {
    if (S.weight(m) != d) continue;
    const int j = S.exponent(m, 0), k = S.exponent(m, 1);
    H[SH.index({j, k + 1})] = r[m] * minus_i_half / I(k + 1);
    if (j == 0) H[SH.index({k + 1, 0})] = conj(H[SH.index({j, k + 1})]);
  }
  return H;
}

// H with exp(X_H) = T, T(w) = w + O(|w|^3), to degree D + 1.
template <class I>
cjet<I> map_log(const cjet<I>& T, const jet_space& SH) {
  const jet_space& S = *T.space();
  cjet<I> H(SH);
  for (int d = 2; d <= S.max_weight(); ++d) {
    const cjet<I> r = (T - lie_exp(H, S)).homogeneous_part(d);
    if (d == 2) {
      for (int m = 0; m < S.size(); ++m)
        if (!exactly_zero(r[m])) throw std::domain_error("map_log: the map has terms of degree 2 (normalise them first)");
      continue;
    }
    H += hamiltonian_of_field(r, d, SH);
  }
  return H;
}

}  // namespace detail

// exp(-X_chi) o P o exp(X_chi): P conjugated by the time-one map of chi (exactly symplectic).
template <class I>
detail::cjet<I> conjugate_by_flow(const detail::cjet<I>& P, const detail::cjet<I>& chi) {
  const jet_space& S = *P.space();
  const detail::cjet<I> phi = detail::lie_exp(chi, S), phi_inverse = detail::lie_exp(-chi, S);
  const detail::cjet<I> PPhi = compose(P, std::vector<detail::cjet<I>>{phi, detail::conjugate_jet<I>(phi)});
  return compose(phi_inverse, std::vector<detail::cjet<I>>{PPhi, detail::conjugate_jet<I>(PPhi)});
}

// The Lie normal form of a map given in the coordinate w (linear part exactly mu w, degree-2 terms
// exactly 0, as for odd maps) at resonance 1:order (0: non-resonant).  Throws small_divisor for a
// divisor whose enclosure contains 0.
//
// top (when >= 4) normalises the Hamiltonian degrees 4 .. top only and leaves the terms of degree
// above top as they come.  The resonant terms of degree top + 1 and top + 2 are then already final: the
// generator of degree d changes H by chi - chi o R at degree d (non-resonant terms only) and otherwise
// only at degrees >= d + 2 (its brackets with H4 and with itself), so the twist h33 (top = 5) or h44 (top = 7)
// and the resonant coefficients of those degrees are the ones of the full normal form, and a near-
// resonance at degree top + 1 (1:6, 1:3 for top = 5) does not divide.
template <class I>
lie_normal_form<I> lie_normalise_w(detail::cjet<I> P, const cinterval<I>& mu, int order, int top = -1) {
  using C = cinterval<I>;
  const jet_space& S = *P.space();
  const jet_space& SH = jet_space::get({1, 1}, S.max_weight() + 1);
  lie_normal_form<I> nf;
  nf.mu = mu;
  nf.resonance = order;
  const C mu_inverse = conj(mu);
  detail::cjet<I> H = detail::map_log(P * mu_inverse, SH);  // recomputed only when P changes
  const int last = top >= 4 ? std::min(top, SH.max_weight()) : SH.max_weight();
  for (int d = 4; d <= last; ++d) {
    detail::cjet<I> chi(SH);
    bool any = false;
    for (int m = 0; m < SH.size(); ++m) {
      if (SH.weight(m) != d || exactly_zero(H[m])) continue;
      const int a = SH.exponent(m, 0), b = SH.exponent(m, 1);
      if (a == b || (order > 0 && (a - b) % order == 0)) continue;
      try {
        chi[m] = -(H[m] / (C(I(1)) - detail::power_of(mu, a - b)));
      } catch (const std::domain_error&) {
        throw small_divisor("Lie normal form: the divisor of w^" + std::to_string(a) + " conj(w)^" + std::to_string(b) + " may be 0");
      }
      any = true;
    }
    if (!any) continue;
    P = conjugate_by_flow(P, chi);
    H = detail::map_log(P * mu_inverse, SH);
  }
  nf.H = H;
  return nf;
}

// The same for real jets (X1, X2) in (x, y), through the linear normalisation of map_normal_form.hpp.
template <class I>
lie_normal_form<I> lie_normalise_map(const jet<I>& X1, const jet<I>& X2, int order, int top = -1) {
  map_normal_form<I> linear;
  return lie_normalise_w(detail::map_in_w(X1, X2, linear), linear.mu, order, top);
}

// At a 1:4 resonance with beta1 = h22 != 0 and g40 = h40 != 0: the sixth-order quantity on the
// directions where beta1 + 2 |g40| cos(4 phi + arg g40) has its extremum of the sign opposite to beta1,
//   Delta6 = h33 - 2 sgn(h22) Re(h51 conj(h40)) / |h40|,
// the value of I^-3 H6 there (criteria: doc/higher-order.md).  Throws domain_error when the sign of h22
// or |h40| > 0 is not certified.
template <class I>
I delta6(const lie_normal_form<I>& nf) {
  const I b1 = nf.h(2, 2).re;
  if (!certainly_nonzero(b1)) throw std::domain_error("Delta6: the sign of beta1 = h22 is not certified");
  const cinterval<I>& g40 = nf.h(4, 0);
  const cinterval<I>& g51 = nf.h(5, 1);
  const I modulus = sqrt(square(g40.re) + square(g40.im));
  if (!certainly_positive(modulus)) throw std::domain_error("Delta6: |g40| > 0 is not certified");
  const I re = g51.re * g40.re + g51.im * g40.im;  // Re(g51 conj(g40))
  return nf.h(3, 3).re - I(certainly_positive(b1) ? 2 : -2) * re / modulus;
}

}  // namespace diskcert
