#pragma once
// The three functions of b whose zeros the certification of a resonance curve looks for:
//   left  : g-(b) = delta + rho   (a zero with delta < 0 is a left end of an instability section)
//   right : g+(b) = delta - rho   (a zero with delta > 0 is a right end)
//   delta : delta(b)              (where the dashed curves delta = 0 cross the resonance curve)
// The motion on the curve is unstable exactly where g- > 0 and g+ < 0 (|delta| < rho).
//
// curve_sample<I>(l, B) gives, for a b-box B, enclosures over B of the three functions (the
// centred form around the midpoint m of B intersected with the naive box evaluation) and of
// their derivatives; curve_point<I>(l, b) their values at a point (a thin box).
// curve_box_functions and curve_root_function adapt them to the generic branch and bound
// (roots/branch_and_bound.hpp) and root refinement (roots/root_refine.hpp).
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "roots/decide.hpp"
#include "model/curve_jet.hpp"
#include "model/evaluate.hpp"
#include "util/enum_text.hpp"

namespace diskcert {

enum class curve_fn { left = 0, right = 1, delta = 2 };
inline const char* curve_fn_name(curve_fn f) { return f == curve_fn::left ? "left" : (f == curve_fn::right ? "right" : "delta_zero"); }
// A section's side as written ("left" or "right"), or nullopt.
inline std::optional<curve_fn> curve_side_of(std::string_view t) {
  return enum_of_text(t, std::array{curve_fn::left, curve_fn::right}, curve_fn_name);
}
inline const char* curve_fn_formula(curve_fn f) {
  return f == curve_fn::left ? "delta + rho" : (f == curve_fn::right ? "delta - rho" : "delta");
}

template <class I>
struct curve_values {
  I delta, rho;
  std::array<I, 3> g;  // left, right, delta
};

template <class I>
curve_values<I> make_values(const I& delta, const I& rho) {
  return {delta, rho, {delta + rho, delta - rho, delta}};
}

template <class I>
curve_values<I> curve_point(int l, const I& b, int quad_bits = 0) {
  if (quad_bits == 0) {  // plain evaluation: no derivative needed for a value at a point
    const auto ev = evaluate_resonant<I>(l, b, q_delta | q_rho);
    return make_values(*ev.delta, *ev.rho);
  }
  const curve_jet<I> j = resonance_curve_jet(l, b, 1, quad_bits);
  return make_values(j.delta[0], rho_of(j.d[0], j.e[0]));
}

template <class I>
struct curve_box_sample {
  curve_values<I> value;       // over the box
  std::array<I, 3> derivative;  // over the box; entire where not differentiable
  int quad_nodes = 0;
};

// Enclosures over the box B with midpoint m, t = B - m, for q = delta, d, e:
//   order 1 (centred form):      q(B) in q(m) + q'(B) t,                 q'(B) from a first-order jet over B;
//   order 2 (second-order form): q(B) in q(m) + q'(m) t + q''(B) t^2/2,  q'(B) in q'(m) + q''(B) t,
// with q(m), q'(m) from a first-order jet at the point m (tight) and q''(B) from a second-order
// jet over the box (wide, but multiplied by t^2); each intersected with the naive enclosure.
// rho and g+- follow; rho' = (d d' + e e') / rho only where rho > 0 is certain on the box;
// elsewhere the derivatives of g+- are left entire (unknown).  mid_jet, if given, is the
// first-order jet at the midpoint (callers trying both orders compute it once).
template <class I>
curve_box_sample<I> curve_sample(int l, const I& B, int quad_bits = 0, int order = 2, const curve_jet<I>* mid_jet = nullptr) {
  const I m = midpoint_interval(B);
  const I t = B - m;
  const curve_jet<I> at_mid = mid_jet ? *mid_jet : resonance_curve_jet(l, m, 1, quad_bits);
  const curve_jet<I> box = resonance_curve_jet(l, B, order, quad_bits);
  const I half_t2 = sq(t) / I(2);
  const auto value = [&](const std::array<I, 3>& pm, const std::array<I, 3>& pb) {
    if (order == 1) return boost::numeric::intersect(pb[0], pm[0] + pb[1] * t);
    return boost::numeric::intersect(pb[0], pm[0] + pm[1] * t + pb[2] * half_t2);
  };
  const auto slope = [&](const std::array<I, 3>& pm, const std::array<I, 3>& pb) {
    if (order == 1) return pb[1];
    return boost::numeric::intersect(pb[1], pm[1] + pb[2] * t);
  };
  const I delta = value(at_mid.delta, box.delta), d = value(at_mid.d, box.d), e = value(at_mid.e, box.e);
  const I ddelta = slope(at_mid.delta, box.delta), dd = slope(at_mid.d, box.d), de = slope(at_mid.e, box.e);
  const I rho = rho_of(d, e);
  curve_box_sample<I> s;
  s.value = make_values(delta, rho);
  if (certainly_positive(sq(d) + sq(e))) {
    const I drho = (d * dd + e * de) / rho;
    s.derivative = {ddelta + drho, ddelta - drho, ddelta};
  } else {
    const I whole(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    s.derivative = {whole, whole, ddelta};
  }
  s.quad_nodes = box.quad.evaluations + at_mid.quad.evaluations;
  return s;
}

// The three curve functions of region l for branch_and_bound: form 0 the centred (first-order)
// form, form 1 the second-order form, both sharing the first-order jet at the box's midpoint.
template <class I>
class curve_box_functions {
public:
  static constexpr size_t components = 3;
  curve_box_functions(int l, int quad_bits) : l_(l), quad_bits_(quad_bits) {}
  int forms() const { return 2; }
  box_enclosure<I, 3> over_box(const I& B, int form) const {
    const curve_box_sample<I> s = curve_sample(l_, B, quad_bits_, form + 1, mid_jet(B));
    return {s.value.g, s.derivative};
  }
  std::array<I, 3> at_point(const I& x) const { return curve_point(l_, x, quad_bits_).g; }

private:
  // the jet at the midpoint of B, computed once per box (nullptr if its evaluation fails)
  const curve_jet<I>* mid_jet(const I& B) const {
    if (!(have_ && box_.lower() == B.lower() && box_.upper() == B.upper())) {
      have_ = true;
      box_ = B;
      try { jet_ = resonance_curve_jet(l_, midpoint_interval(B), 1, quad_bits_); } catch (const std::exception&) { jet_.reset(); }
    }
    return jet_ ? &*jet_ : nullptr;
  }
  int l_, quad_bits_;
  mutable bool have_ = false;
  mutable I box_{0};
  mutable std::optional<curve_jet<I>> jet_;
};

// One curve function of region l for refine_root.
template <class I>
struct curve_root_function {
  int l;
  curve_fn k;
  int index() const { return static_cast<int>(k); }
  I value(const I& x) const { return curve_point(l, x).g[index()]; }
  // floating-point value and slope at x, from a first-order jet (rho' = (d d' + e e') / rho)
  bool estimate(const I& x, double& g, double& dg) const {
    const curve_jet<I> j = resonance_curve_jet(l, x, 1);
    const I rho = rho_of(j.d[0], j.e[0]);
    const I drho = (j.d[0] * j.d[1] + j.e[0] * j.e[1]) / rho;
    const I gv = k == curve_fn::left ? j.delta[0] + rho : (k == curve_fn::right ? j.delta[0] - rho : j.delta[0]);
    const I gd = k == curve_fn::left ? j.delta[1] + drho : (k == curve_fn::right ? j.delta[1] - drho : j.delta[1]);
    g = mid_estimate(gv);
    dg = mid_estimate(gd);
    return true;
  }
  I derivative(const I& X) const { return curve_sample(l, X, 0, 1).derivative[index()]; }
};

}  // namespace diskcert
