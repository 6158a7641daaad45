#pragma once
// The Birkhoff twist coefficients of the exact impact map at (a, b), for any number type T that the
// jets accept: intervals (a point), linear models over a parameter box (autodiff/linear_model.hpp:
// enclosures over the whole box with first-order dependence kept), or dual numbers over those (the
// same with a derivative in a or b, for uniqueness proofs).
//
// With H = beta1 I^2 + beta2 I^3 + beta3 I^4 + (resonant terms) the Lie normal form of the map
// (map/lie_normal_form.hpp, I = |w|^2), beta1 = h22 = 2 a delta (so beta1 = 0 is the dashed curve
// delta = 0 of the paper's Fig. 3), beta2 = h33, beta3 = h44.  Which coefficients are asked for fixes
// the jets' degree and how far the normal form is taken (its `top`: the degree-6 coefficients are
// final after normalising degree 4, the degree-8 ones after degrees 4 and 6):
//   twist_level::beta1   degree 3, H to degree 4             A, beta1, g40
//   twist_level::beta2   degree 5, H to degree 6 (top 5)     + beta2, g60 (at 1:6 or 1:3)
//   twist_level::beta3   degree 7, H to degree 8 (top 7)     + beta3
// `order` is the resonance kept (lie_normal_form.hpp): 4 keeps g40 (no divisor at A = 0, where it
// would be 1 - mu^4), 6 or 3 keeps g60, 0 none.  Non-resonant twists (beta2 with order 0 off 1:4, beta3 off
// 1:4, 1:6, 1:8) are invariants of the map: the normal form's free resonant part commutes with them.
// Throws small_divisor near a resonance that is not kept, std::domain_error where an enclosure does
// not decide a step (the box is too large).
#include <optional>

#include "map/impact_map.hpp"
#include "map/lie_normal_form.hpp"

namespace diskcert {

enum class twist_level { beta1, beta2, beta3 };

template <class T>
struct twist_values {
  T A;                    // tr DP / 2 (5.3)
  T beta1;                // h22
  std::optional<T> beta2;  // h33
  std::optional<T> beta3;  // h44
  cinterval<T> g40, g60;  // resonant coefficients where kept (else 0)
};

template <class T>
twist_values<T> twist_at(const T& a, const T& b, twist_level level, int order) {
  const int degree = level == twist_level::beta1 ? 3 : (level == twist_level::beta2 ? 5 : 7);
  const impact_map_jets<T> P = impact_map(a, b, degree);
  twist_values<T> v;
  v.A = (P.q1.coefficient({1, 0}) + P.p1.coefficient({0, 1})) / T(2);
  const lie_normal_form<T> nf = lie_normalise_map(P.q1, P.p1, order, degree);
  v.beta1 = nf.h(2, 2).re;
  if (order == 4) v.g40 = nf.h(4, 0);
  if (level != twist_level::beta1) v.beta2 = nf.h(3, 3).re;
  if (level != twist_level::beta1 && (order == 6 || order == 3)) v.g60 = nf.h(6, 0);
  if (level == twist_level::beta3) v.beta3 = nf.h(4, 4).re;
  return v;
}

// |z| for a complex enclosure (sqrt(re^2 + im^2)).
template <class T>
T modulus(const cinterval<T>& z) { return sqrt(square(z.re) + square(z.im)); }

}  // namespace diskcert
