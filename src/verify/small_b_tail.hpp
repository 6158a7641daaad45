#pragma once
// The small-b tail of a resonance curve: |delta| > rho (orbital stability by (6.9)) for every b in
// (0, b1], proved by one first-order Taylor form at b = 0 in scaled quantities.
//
// The scaled quantities (model/normal_form.hpp, coefficient_scale::ab_squared) along the curve of
// region l, with a = a(b) its abscissa (model/resonance.hpp, a(0) = (2l-1) pi/4):
//     Dl(b) = (ab)^2 delta,   Dd(b) = (ab)^2 d,   De(b) = (ab)^2 e,
// computed from the Hamiltonian's coefficients times (ab)^2, formed without any division by b, so
// that every integrand, hence Dl, Dd, De, is analytic in b on a neighbourhood of [0, b1] (the
// integrands are entire in v and analytic in (a, b) there; a(b) is analytic by the implicit function
// theorem, phi_a = b - 2/sin^2 2a < 0 certified on the box).  For b > 0 they are (ab)^2 times
// delta, d, e, so |delta| > rho iff |Dl| > (Dd^2 + De^2)^(1/2).
//
// Exact values at b = 0 (algebra, doc/tails.md): S = dS1/dv vanishes identically (lambda/2 = a/2pi
// on the curve at b = 0, and X(v) is a rotation, kappa = 1), h20, h02, h22, h40 carry a factor ab,
// so Dd(0) = De(0) = 0 and Dl(0) = c20 (ab)^2 lambda^2 = -2 pi^2 lambda^2 / a^2 = -2: the paper's
// asymptotic law delta (ab)^2 -> -2, exactly.  The computed enclosures at b = 0 must contain these
// exact values (else the tail is refused: leading_mismatch); the Taylor form uses the exact ones.
//
// The Taylor form (mean value theorem on [0, b]): for 0 < b <= b1,
//     Dl(b) in -2 + b Dl'([0, b1]),   |Dd(b)| <= b max|Dd'([0, b1])|,   |De(b)| likewise,
// so -Dl - (Dd^2 + De^2)^(1/2) >= 2 - b (Dl'.hi + R) >= margin := 2 - b1 max(0, Dl'.hi + R),
// R = (max|Dd'|^2 + max|De'|^2)^(1/2), with the derivative enclosures over the whole box [0, b1]
// (forward differentiation along the curve, model/curve_jet.hpp).  margin > 0 (rounded down)
// proves delta < 0 and |delta| > rho on all of (0, b1].
#include <string>

#include "interval/interval.hpp"

namespace diskcert {

enum class tail_status { certified, leading_mismatch, margin_not_positive, evaluation_failed };
const char* tail_status_text(tail_status s);

struct small_b_tail {
  int region = 0;
  double b1 = 0;               // the tail is (0, b1]; b1 a power of two
  double leading_delta = -2;   // the exact value of (ab)^2 delta at b = 0 used by the form
  idouble at_zero_delta{0}, at_zero_d{0}, at_zero_e{0};  // (ab)^2 delta, d, e computed at b = 0
  idouble slope_delta{0}, slope_d{0}, slope_e{0};        // their b-derivatives over [0, b1]
  idouble margin{0};           // 2 - b1 max(0, slope_delta.hi + R), enclosed
  tail_status status = tail_status::evaluation_failed;
  std::string note;            // why it failed, if it did
  double seconds = 0;
  bool certified() const { return status == tail_status::certified; }
};

// The Taylor form on (0, b1] for region l (b1 > 0 exactly representable), in double intervals.
// leading_delta is the exact value the form starts from: -2 (the mathematics); any other value is
// refused by the check at b = 0 (the tests pass a wrong one to see that).
small_b_tail small_b_tail_on(int l, double b1, double leading_delta = -2);

// The form's decision from t's enclosures (at_zero_*, slope_*, over [0, t.b1]) and t.leading_delta:
// sets t.margin, t.status and t.note (leading_mismatch if an enclosure at b = 0 misses its exact
// value; margin_not_positive unless the margin is certainly > 0).  small_b_tail_on computes the
// enclosures and calls it; the checker and the tests call it on enclosures they supply.
void decide_small_b_tail(small_b_tail& t);

// The largest b1 = 2^-k, k = 1 .. 40, with b1 <= b_cap, whose Taylor form is certified; if none is,
// the attempt at the smallest b1 (not certified).  A cap below 2^-40 gives the largest power of two
// not above it.  b_cap > 0.
small_b_tail certify_small_b_tail(int l, double b_cap);

}  // namespace diskcert
