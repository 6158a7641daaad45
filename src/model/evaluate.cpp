#include "model/evaluate.hpp"
#include "model/stopwatch.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "model/first_approximation.hpp"
#include "model/flight_integrals.hpp"
#include "model/normal_form.hpp"
#include "model/resonance.hpp"
#include "interval/ddball.hpp"
#include "interval/decimal.hpp"
#include "interval/integers.hpp"

namespace diskcert {

const std::vector<std::pair<std::string, quantity>>& quantity_names() {
  static const std::vector<std::pair<std::string, quantity>> names = {
      {"a", q_a},         {"A", q_A},     {"abs_A", q_abs_A}, {"lambda", q_lambda}, {"kappa", q_kappa}, {"c20", q_c20},
      {"c11", q_c11},     {"c02", q_c02}, {"delta", q_delta}, {"d", q_d},           {"e", q_e},         {"rho", q_rho}};
  return names;
}

unsigned quantity_closure(unsigned w) {
  w |= q_a;
  if (w & q_rho) w |= q_d | q_e;
  if (w & q_delta) w |= q_c20 | q_c11 | q_c02 | q_lambda;
  if (w & (q_c11 | q_c02 | q_d | q_e)) w |= q_kappa;
  if (w & q_kappa) w |= q_lambda;
  if (w & q_lambda) w |= q_A;
  if (w & q_abs_A) w |= q_A;
  return w;
}

namespace {

// c11, c02, d, e by validated quadrature over one flight [0, 2 pi].
template <class I>
void compute_integrals(evaluation<I>& ev, const model_params<I>& p, unsigned want, const model_params<ddball>* accurate = nullptr) {
  const unsigned mask = ((want & q_c11) ? want_c11 : 0u) | ((want & q_c02) ? want_c02 : 0u) | ((want & (q_d | q_e)) ? want_de : 0u);
  if (mask == 0) return;
  const auto c = coefficients_from_integrals(flight_integrals(p, mask, ev.quad, 0, accurate));
  ev.integrals_done = true;
  if (want & q_c11) ev.c11 = c.c11;
  if (want & q_c02) ev.c02 = c.c02;
  if (want & q_d) ev.d = c.d;
  if (want & q_e) ev.e = c.e;
}

template <class I>
void finish_nonlinear(evaluation<I>& ev, model_params<I>& p, unsigned want, stopwatch& sw, const model_params<ddball>* accurate = nullptr) {
  if ((want & q_c20) && !ev.c20) ev.c20 = c20_of(p.a, p.b);
  if (!(want & (q_c11 | q_c02 | q_d | q_e))) return;
  p.finish();
  compute_integrals(ev, p, want, accurate);
  sw.lap("quadrature of c11, c02, d, e");
  if (want & q_delta) ev.delta = delta_of(*ev.c20, *ev.c11, *ev.c02, *ev.lambda);
  if (want & q_rho) ev.rho = rho_of(*ev.d, *ev.e);
}

// The parameter-level part of a point of the resonance curve of region l at the box b: a(b) by
// interval Newton, A, lambda, kappa, stored in ev; returns the (unfinished) parameters.
template <class I>
model_params<I> resonant_setup(int l, const I& b, unsigned want, evaluation<I>& ev, stopwatch& sw) {
  ev.region = l;
  ev.on_resonance_curve = true;
  ev.n = 2 * l - 1;
  ev.b = b;
  const resonance_root<I> root = resonance_abscissa<I>(l, b);
  ev.a = root.a;
  ev.resonance_box = root.X0;
  ev.newton_steps = root.newton_steps;
  sw.lap("resonance abscissa a(b) by interval Newton");
  ev.A = monodromy_half_trace(root.a, b);
  if (want & q_abs_A) ev.abs_A = abs(*ev.A);
  model_params<I> p;
  p.region = l;
  p.n = 2 * l - 1;
  p.a = root.a;
  p.b = b;
  p.lambda = I(2 * l - 1) / I(4);  // exact on the curve
  ev.lambda = p.lambda;
  if (want & q_kappa) {
    p.kappa = resonant_kappa(root.a, l);
    ev.kappa = p.kappa;
  }
  sw.lap("A, lambda, kappa");
  return p;
}

}  // namespace

template <class I>
evaluation<I> evaluate_resonant(int l, const I& b, unsigned want) {
  want = quantity_closure(want);
  evaluation<I> ev;
  stopwatch sw(ev.timings);
  model_params<I> p = resonant_setup(l, b, want, ev, sw);
  finish_nonlinear(ev, p, want, sw);
  if (ev.delta && ev.rho) set_resonant_verdict(ev, I(abs(*ev.delta) - *ev.rho), "on the resonance curve");
  return ev;
}

template <class I>
void set_point_verdict(evaluation<I>& ev, const std::vector<int>& candidates) {
  if (!ev.delta) return;
  const bool delta_nonzero = certainly_nonzero(*ev.delta);
  if (candidates.empty()) {
    ev.verdict = delta_nonzero ? stability::stable : stability::undecided;
    ev.verdict_reason = delta_nonzero ? "4 lambda is not an integer and delta != 0 certified (6.8)"
                                      : "the enclosure of delta contains 0 (6.8): fourth-order terms do not decide";
  } else if (candidates.size() == 1 && ev.rho) {
    ev.stability_margin = abs(*ev.delta) - *ev.rho;
    if (delta_nonzero && certainly_positive(*ev.stability_margin)) {
      ev.verdict = stability::stable;
      ev.verdict_reason = "4 lambda may be the integer n; both delta != 0 (6.8) and |delta| > rho (6.9) certified";
    } else {
      ev.verdict = stability::undecided;
      ev.verdict_reason = "4 lambda may equal " + std::to_string(candidates[0]) +
                          " (resonance not excluded) and the tests (6.8), (6.9) do not agree on stability";
    }
  } else {
    ev.verdict = stability::undecided;
    ev.verdict_reason = candidates.size() > 1 ? "the enclosure of 4 lambda contains several integers" : "resonance possible; rho not computed";
  }
}

template <class I>
evaluation<I> evaluate_point(const I& a, const I& b, unsigned want) {
  if (!(a.lower() > 0)) throw std::invalid_argument("a must be > 0");
  if (!(b.lower() > 0)) throw std::invalid_argument("b must be > 0");
  want = quantity_closure(want);
  evaluation<I> ev;
  stopwatch sw(ev.timings);
  ev.a = a;
  ev.b = b;
  const auto l = strip_of(a);
  if (!l) throw std::invalid_argument("a is too close to a line a = k pi/2 (a border between regions) to place it at this precision");
  ev.region = *l;
  const I A = monodromy_half_trace(a, b);
  ev.A = A;
  ev.abs_A = abs(A);
  sw.lap("A");
  if (certainly_above(A, 1) || certainly_below(A, -1)) {
    ev.verdict = stability::unstable_first_approximation;
    ev.verdict_reason = "|A| > 1 certified (5.3)";
    return ev;
  }
  if (!certainly_between(A, -1, 1)) {
    ev.verdict = stability::undecided;
    ev.verdict_reason = "the enclosure of A contains -1 or 1: on the border of the stability region";
    return ev;
  }
  if (!(want & q_abs_A)) ev.abs_A.reset();
  model_params<I> p;
  p.region = *l;
  p.a = a;
  p.b = b;
  p.lambda = characteristic_exponent(A, *l);
  ev.lambda = p.lambda;
  // resonance 4 lambda = n possible?
  // the integers n that 4 lambda may equal (lambda < max_region/2 in region l, so each fits an int)
  const auto found = integers_in(I(4) * p.lambda, 0, 2LL * max_region, 2);
  if (!found) {
    ev.verdict = stability::undecided;
    ev.verdict_reason = "the enclosure of 4 lambda is too wide to list the resonances it may contain";
    return ev;
  }
  std::vector<int> candidates;
  for (long long k : *found) candidates.push_back(static_cast<int>(k));  // in [0, 2 max_region]
  if (candidates.size() == 1) { ev.n = candidates[0]; p.n = candidates[0]; p.detuned = true; }
  if (want & q_kappa) {
    p.kappa = kappa_of(sin_two_pi_lambda(A, *l), a);
    ev.kappa = p.kappa;
  }
  sw.lap("lambda, kappa");
  const unsigned want_nl = ev.n ? want : (want & ~(q_d | q_e | q_rho));
  finish_nonlinear(ev, p, want_nl, sw);
  set_point_verdict(ev, candidates);
  return ev;
}

namespace {
// Finished MPFR parameters as double-double balls, field by field (ddball has no division, so
// finish() is done in MPFR, where it is also tightest).
model_params<ddball> to_ddball(const model_params<imp>& m) {
  const auto conv = [](const imp& x) { return ddball_from(x); };
  model_params<ddball> p;
  p.region = m.region;
  p.n = m.n;
  p.detuned = m.detuned;
  p.form = m.form;
  for (auto [to, from] : {std::pair{&p.a, &m.a}, {&p.b, &m.b}, {&p.lambda, &m.lambda}, {&p.kappa, &m.kappa}, {&p.ab, &m.ab}, {&p.a2b2, &m.a2b2},
                          {&p.a2b, &m.a2b}, {&p.half_a2b, &m.half_a2b}, {&p.inv_kappa, &m.inv_kappa}, {&p.inv_pi, &m.inv_pi},
                          {&p.a_over_2pi, &m.a_over_2pi}, {&p.c20, &m.c20}, {&p.h20c, &m.h20c}, {&p.h02c, &m.h02c},
                          {&p.half_lambda, &m.half_lambda}, {&p.inv24, &m.inv24}, {&p.c17_4, &m.c17_4}, {&p.c25_4, &m.c25_4}})
    *to = conv(*from);
  return p;
}

}  // namespace

evaluation<idouble> evaluate_resonant_accurate(int l, const std::string& b_text, unsigned want) {
  want = quantity_closure(want) | q_kappa;
  evaluation<idouble> ev;
  stopwatch sw(ev.timings);
  const idouble bd = parse_interval<idouble>(b_text);
  if (!(bd.lower() > 0)) throw std::invalid_argument("b must be > 0");
  precision_guard guard(160);
  // the parameters in MPFR at 160 bits, b enclosed from its text
  evaluation<imp> em;
  model_params<imp> m = resonant_setup(l, parse_interval<imp>(b_text), want, em, sw);
  m.finish();
  ev.region = em.region;
  ev.on_resonance_curve = true;
  ev.n = em.n;
  ev.b = bd;
  ev.newton_steps = em.newton_steps;
  for (auto [to, from] : {std::pair{&ev.a, &em.a}, {&ev.resonance_box, &em.resonance_box}, {&ev.A, &em.A}, {&ev.abs_A, &em.abs_A}, {&ev.lambda, &em.lambda},
                          {&ev.kappa, &em.kappa}})
    if (from->has_value()) *to = outward<idouble>(**from);
  if (want & q_c20) ev.c20 = outward<idouble>(m.c20);
  const model_params<ddball> pdd = to_ddball(m);
  // the double parameters serve the truncation bound only (finish_nonlinear derives the rest)
  model_params<idouble> p;
  p.region = m.region;
  p.n = m.n;
  p.a = outward<idouble>(m.a);
  p.b = outward<idouble>(m.b);
  p.lambda = outward<idouble>(m.lambda);
  p.kappa = outward<idouble>(m.kappa);
  sw.lap("the parameters to double and double-double");
  finish_nonlinear(ev, p, want, sw, &pdd);
  if (ev.integrals_done)
    ev.node_arithmetic = ev.quad.accurate_panels == ev.quad.panels ? "double-double balls (interval/ddball.hpp), parameters from MPFR at 160 bits"
                                                                   : "double-double balls on " + std::to_string(ev.quad.accurate_panels) + " of " +
                                                                         std::to_string(ev.quad.panels) + " panels, double intervals on the others";
  if (ev.delta && ev.rho) set_resonant_verdict(ev, idouble(abs(*ev.delta) - *ev.rho), "on the resonance curve");
  return ev;
}

template <>
evaluation<idouble> evaluate_resonant_text<idouble>(int l, const std::string& b_text, unsigned want) {
  const unsigned w = quantity_closure(want);
  if (is_decimal_literal(b_text) && (w & (q_c11 | q_c02 | q_d | q_e))) {
    try {
      return evaluate_resonant_accurate(l, b_text, want);
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      evaluation<idouble> ev = evaluate_resonant<idouble>(l, parse_interval<idouble>(b_text), want);
      ev.node_arithmetic = std::string("double intervals (the double-double node sums failed: ") + e.what() + ")";
      return ev;
    }
  }
  return evaluate_resonant<idouble>(l, parse_interval<idouble>(b_text), want);
}

template <>
evaluation<imp> evaluate_resonant_text<imp>(int l, const std::string& b_text, unsigned want) {
  return evaluate_resonant<imp>(l, parse_interval<imp>(b_text), want);
}

template evaluation<idouble> evaluate_resonant<idouble>(int, const idouble&, unsigned);
template evaluation<imp> evaluate_resonant<imp>(int, const imp&, unsigned);
template evaluation<idouble> evaluate_point<idouble>(const idouble&, const idouble&, unsigned);
template void set_point_verdict<idouble>(evaluation<idouble>&, const std::vector<int>&);
template void set_point_verdict<imp>(evaluation<imp>&, const std::vector<int>&);
template evaluation<imp> evaluate_point<imp>(const imp&, const imp&, unsigned);

}  // namespace diskcert
