// The map route (see map_route.hpp).
#include "map/map_route.hpp"

#include <limits>
#include <stdexcept>
#include <vector>

#include "interval/decimal.hpp"
#include "interval/integers.hpp"
#include "map/impact_map.hpp"
#include "map/lie_normal_form.hpp"
#include "map/scaled_map.hpp"
#include "map/twist.hpp"
#include "model/first_approximation.hpp"
#include "util/input.hpp"
#include "model/stopwatch.hpp"

namespace diskcert {

namespace {

// Both ends finite numbers (log2 of |x|'s bound is finite or -inf for 0; NaN ends are refused first).
template <class I>
bool is_finite_enclosure(const I& x) {
  return is_valid_enclosure(x) && log2_magnitude(x) < std::numeric_limits<double>::infinity();
}

// lambda mod 1 from the rotation (cos theta, sin theta), and its representative in region l.
template <class I>
void set_lambda(map_evaluation<I>& m, int l) {
  const I two_pi = I(2) * constant_pi<I>();
  const I t = acos(m.nf->A) / two_pi;
  const bool positive = certainly_positive(m.nf->sin_theta);
  m.lambda_mod_1 = positive ? t : I(1) - t;
  const I lam = *m.lambda_mod_1 + I(positive ? (l - 1) / 2 : (l - 2) / 2);
  const I lo = I(l - 1) / I(2), hi = I(l) / I(2);  // exact (small integers halved)
  if (!certainly_between(lam, lo, hi))
    throw std::logic_error("map route: the rotation of the map disagrees with region " + std::to_string(l));
  m.ev.lambda = lam;
}

// delta and rho from the normal form (whose Re c21 contains 0: normalise_map checks area preservation).
template <class I>
void set_invariants(map_evaluation<I>& m, const I& a) {
  const cinterval<I>& c21 = m.nf->c(2, 1);
  const I scale = I(8) * a;
  m.ev.delta = c21.im / scale;
  if (m.nf->resonance == 4) {
    const cinterval<I>& c03 = m.nf->c(0, 3);
    m.ev.rho = sqrt(square(c03.re) + square(c03.im)) / scale;
  }
}

}  // namespace

template <class I>
map_evaluation<I> evaluate_map(const I& a, const I& b, int l, bool on_curve, int degree) {
  map_evaluation<I> m;
  m.degree = degree;
  evaluation<I>& ev = m.ev;
  stopwatch sw(ev.timings);
  ev.region = l;
  ev.a = a;
  ev.b = b;
  ev.on_resonance_curve = on_curve;
  const impact_map_jets<I> P = impact_map(a, b, degree);
  m.newton_steps = P.newton_steps;
  sw.lap("impact map jets");
  const I A = (P.q1.coefficient({1, 0}) + P.p1.coefficient({0, 1})) / I(2);
  ev.A = A;
  ev.abs_A = abs(A);
  if (certainly_above(A, 1) || certainly_below(A, -1)) {
    ev.verdict = stability::unstable_first_approximation;
    ev.verdict_reason = "|tr DP / 2| > 1 certified (the map's monodromy; (5.3))";
    return m;
  }
  std::vector<int> candidates{2 * l - 1};
  if (!on_curve) {
    // 4 lambda in (2(l-1), 2l): the only integer it may equal is 2l - 1 (A = 0), else none
    candidates.clear();
    if (possibly_zero(A)) candidates.push_back(2 * l - 1);
  }
  try {
    m.nf = normalise_map(P.q1, P.p1, candidates.empty() ? 0 : 4);
  } catch (const small_divisor& e) {
    ev.verdict = stability::undecided;
    ev.verdict_reason = e.what();
    return m;
  }
  sw.lap("normal form");
  set_lambda(m, l);
  set_invariants(m, a);
  if (!candidates.empty()) ev.n = candidates.front();
  if (on_curve) {
    set_resonant_verdict(ev, I(abs(*ev.delta) - *ev.rho), "on the resonance curve (map route)");
  } else {
    set_point_verdict(ev, candidates);
  }
  return m;
}

template <class I>
map_evaluation<I> evaluate_map_request(const point_request& r, int degree) {
  point_request first = r;
  first.want = q_a;
  const evaluation<I> where = evaluate_request<I>(first);  // a (on the curve: resonance.hpp), b, region
  try {
    map_evaluation<I> m = evaluate_map<I>(*where.a, *where.b, where.region, r.region.has_value(), degree);
    m.ev.resonance_box = where.resonance_box;  // how a was enclosed on the curve
    m.ev.newton_steps = where.newton_steps;
    return m;
  } catch (const std::domain_error& e) {
    throw std::domain_error(std::string("map route: ") + e.what());
  }
}

template <class I>
scaled_evaluation<I> evaluate_scaled_request(const point_request& r) {
  if (!r.region) throw input_error("the scaled form is for points of a resonance curve: give --region L");
  const int l = *r.region;
  scaled_evaluation<I> s;
  evaluation<I>& ev = s.ev;
  stopwatch sw(ev.timings);
  ev.region = l;
  ev.on_resonance_curve = true;
  ev.n = 2 * l - 1;
  const I b = parse_interval<I>(r.b_text);
  if (!certainly_positive(b)) throw input_error("b must be > 0");
  ev.b = b;
  s.eps = curve_eps<I>(l, b);
  const scaled_invariants<I> v = scaled_curve_invariants<I>(l, s.eps, s.degree);
  sw.lap("scaled map and its normal form");
  s.delta_scaled = v.delta_scaled;
  s.rho_scaled = v.rho_scaled;
  ev.a = v.a;
  ev.A = I(0);  // on the curve, exactly
  ev.abs_A = I(0);
  ev.lambda = I(2 * l - 1) / I(4);
  const I e2 = s.eps * s.eps;
  ev.delta = s.delta_scaled / e2;
  ev.rho = s.rho_scaled / e2;
  // (ab)^2 = eps^-2 leaves the double range near b ~ 1e154: refused there, not printed as infinite
  if (!is_finite_enclosure(*ev.delta) || !is_finite_enclosure(*ev.rho) || !certainly_positive(e2))
    throw std::overflow_error("scaled form: delta = (ab)^2 delta/(ab)^2 overflows this arithmetic at this b (MPFR intervals do not: give --prec 64 or more)");
  // |delta| - rho = (|delta_scaled| - rho_scaled) / eps^2: the sign of the scaled difference
  set_resonant_verdict(ev, I((abs(s.delta_scaled) - s.rho_scaled) / e2), "on the resonance curve (scaled form in eps = 1/(ab))");
  return s;
}

template <class I>
curve_values<I> map_curve_point(int l, const I& b) {
  const evaluation<I> where = evaluate_resonant<I>(l, b, q_a);
  const map_evaluation<I> m = evaluate_map<I>(*where.a, b, l, true, 3);
  if (!m.ev.delta || !m.ev.rho) throw std::domain_error("map route: no delta, rho at this point of the curve (" + m.ev.verdict_reason + ")");
  return make_values(*m.ev.delta, *m.ev.rho);
}

template scaled_evaluation<idouble> evaluate_scaled_request<idouble>(const point_request&);
template scaled_evaluation<imp> evaluate_scaled_request<imp>(const point_request&);
template curve_values<idouble> map_curve_point<idouble>(int, const idouble&);
template curve_values<imp> map_curve_point<imp>(int, const imp&);
template map_evaluation<idouble> evaluate_map<idouble>(const idouble&, const idouble&, int, bool, int);
template map_evaluation<imp> evaluate_map<imp>(const imp&, const imp&, int, bool, int);
template map_evaluation<idouble> evaluate_map_request<idouble>(const point_request&, int);
template map_evaluation<imp> evaluate_map_request<imp>(const point_request&, int);

}  // namespace diskcert
