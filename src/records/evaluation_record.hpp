#pragma once
// The JSON record of one evaluation (model/evaluate.hpp), shared by `eval`, `physical` (their writers)
// and the checker, which derives it again from what it re-proves.  Keys of the JSON are a contract (see doc/reference.md, "JSON of eval"): add, never rename.
#include <algorithm>
#include <limits>
#include <optional>
#include <utility>
#include <sstream>
#include <string>

#include "records/provenance.hpp"
#include "model/evaluate.hpp"
#include "model/physical.hpp"
#include "records/assumptions.hpp"
#include "records/enclosure.hpp"

namespace diskcert {

template <class I>
inline const std::optional<I>* field(const evaluation<I>& ev, quantity q) {
  switch (q) {
    case q_a: return &ev.a;
    case q_A: return &ev.A;
    case q_abs_A: return &ev.abs_A;
    case q_lambda: return &ev.lambda;
    case q_kappa: return &ev.kappa;
    case q_c20: return &ev.c20;
    case q_c11: return &ev.c11;
    case q_c02: return &ev.c02;
    case q_delta: return &ev.delta;
    case q_d: return &ev.d;
    case q_e: return &ev.e;
    case q_rho: return &ev.rho;
    default: return nullptr;
  }
}

// The route an evaluation certificate records (its "route" key): the blocks it carries are those of
// that route (paper: the paper route's enclosures at the top level; map: the map route's at the top
// level and its normal form under "map"; both: the paper route's at the top level, the map route's
// under "map", and routes_agree; scaled: the scaled form's at the top level, its own values under
// "scaled" and, where the direct map route also evaluates the point, its values under "map" and
// routes_agree).
enum class eval_route { paper, map, both, scaled };
inline const char* eval_route_text(eval_route r) {
  switch (r) {
    case eval_route::paper: return "paper";
    case eval_route::map: return "map";
    case eval_route::both: return "both";
    case eval_route::scaled: return "scaled";
  }
  return "";
}

// --tol: the precision ladder's cap, and whether every radius asked for (a excepted) is certainly <= t
// (radius_upper is rounded up), with log2 of the largest radius (an estimate, for the report).
inline constexpr long eval_tolerance_cap_bits = 4096;
template <class I>
std::pair<double, bool> worst_radius(const evaluation<I>& ev, unsigned want, double t) {
  double worst = -std::numeric_limits<double>::infinity();
  bool within = true;
  for (const auto& [name, q] : quantity_names()) {
    const auto* f = field(ev, q);
    if (f && f->has_value() && (want & q) && q != q_a) {
      worst = std::max(worst, log2_radius(**f));
      within = within && radius_upper(**f) <= t;
    }
  }
  return {worst, within};
}
// Why the ladder stopped: the tolerance met at `bits`, or the cap reached.
inline std::string tolerance_stop_text(bool met, const std::string& tol, long bits) {
  return met ? "radius <= " + tol + " reached at " + std::to_string(bits) + " bits"
             : "precision cap of " + std::to_string(eval_tolerance_cap_bits) + " bits reached";
}

template <class I>
inline json::value evaluation_json(const evaluation<I>& ev, unsigned want, const std::string& b_text,
                            const std::optional<std::string>& a_text, double seconds, const json::object& tolerance = {},
                            const json::object& extra = {}, eval_route route = eval_route::paper) {
  json::object o;
  o.emplace_back("mode", ev.on_resonance_curve ? "resonance_curve" : "point");
  json::object inputs{{"b", b_text}};
  if (a_text) inputs.emplace_back("a", *a_text);
  if (ev.on_resonance_curve) inputs.emplace_back("region", ev.region);
  o.emplace_back("inputs", inputs);
  o.emplace_back("region", ev.region);
  o.emplace_back("n", ev.n ? json::value(*ev.n) : json::value(nullptr));
  o.emplace_back("b", enclosure_json(*ev.b));
  for (const auto& [name, q] : quantity_names()) {
    const auto* f = field(ev, q);
    if (f && f->has_value() && ((want & q) || q == q_a || (q == q_A && !ev.lambda)))
      o.emplace_back(name, enclosure_json(**f));
  }
  if (ev.stability_margin && (want & (q_delta | q_rho))) o.emplace_back("abs_delta_minus_rho", enclosure_json(*ev.stability_margin));
  o.emplace_back("precision_bits", static_cast<long>(interval_traits<I>::precision()));
  o.emplace_back("arithmetic", interval_traits<I>::name);
  const bool decided = ev.verdict != stability::not_asked;
  o.emplace_back("verdict", decided ? json::value(stability_text(ev.verdict)) : json::value(nullptr));
  o.emplace_back("verdict_reason", decided ? ev.verdict_reason : "the quantities asked for do not decide the verdict");
  json::object proof;
  if (ev.resonance_box) {
    proof.emplace_back("resonance_root",
                       json::object{{"equation", "a b + cot 2a = 0 on ((2l-1) pi/4, l pi/2)"},
                                    {"interval_newton_box", enclosure_json(*ev.resonance_box)},
                                    {"check", "N(X0) inside interior(X0): exactly one root in X0"},
                                    {"branch_uniqueness", "phi(a) = ab + cot 2a is concave on the branch, positive at its left end, -> -inf at its right end"},
                                    {"newton_refinements", ev.newton_steps}});
  }
  if (ev.integrals_done) {
    proof.emplace_back("quadrature",
                       json::object{{"method", "Gauss-Legendre with rigorous nodes; truncation bound h*64/15*M*rho^(2-2m)/(rho^2-1) (Trefethen ATAP Thm 19.3), M from complex interval evaluation on a box containing the Bernstein ellipse"},
                                    {"panels", ev.quad.panels},
                                    {"node_evaluations", ev.quad.evaluations},
                                    {"bound_evaluations", ev.quad.bound_evaluations},
                                    {"node_arithmetic", ev.node_arithmetic.empty() ? std::string(interval_traits<I>::name) : ev.node_arithmetic},
                                    {"log2_truncation_bound_estimate", ev.quad.log2_error_bound},
                                    {"integrands", integrand_basis()},
                                    {"model", model_basis()}});
  }
  o.emplace_back("proof", proof);
  json::array timings;
  for (const auto& t : ev.timings) timings.push_back(json::object{{"step", t.step}, {"seconds", t.seconds}});
  o.emplace_back("timings", timings);
  if (!tolerance.empty()) o.emplace_back("tolerance", tolerance);
  o.emplace_back("route", eval_route_text(route));  // the route whose blocks follow (extra: the map route's)
  for (const auto& kv : extra) o.push_back(kv);
  o.emplace_back("software", software_json());
  o.emplace_back("run", run_json());
  o.emplace_back("seconds", seconds);
  return o;
}

// ---- physical --format json: the disk's SI inputs, (4.8) and the evaluation at (a, b) -------------

struct physical_inputs {
  std::string radius_m, spin_rad_per_s, axis, height_m, g_m_per_s2;  // as given
};
inline const char* physical_mapping_text(spin_axis axis) {
  return axis == spin_axis::vertical ? "a = omega2 (2h/g)^(1/2), b = 4g/(omega2^2 R) (4.8), omega2 = spin"
                                     : "a = omega2 (2h/g)^(1/2), b = 4g/(omega2^2 R) (4.8) with omega2 = 2 omega1 (closing note), omega1 = spin";
}
inline std::string physical_plain_text(stability verdict, const std::string& reason) {
  switch (verdict) {
    case stability::unstable_first_approximation: return "UNSTABLE already in the first approximation (|A| > 1): the periodic bounce is unstable";
    case stability::stable:
      return "ORBITALLY STABLE: stable in the first approximation, and the fourth-order normal form decides (delta != 0, no resonance 4 lambda = n)";
    case stability::unstable: return "UNSTABLE: on a resonance curve inside an instability section";
    default: return "UNDECIDED: " + reason;
  }
}
inline json::value physical_inputs_json(const physical_inputs& in) {
  return json::object{{"radius_m", in.radius_m}, {"spin_rad_per_s", in.spin_rad_per_s}, {"axis", in.axis}, {"height_m", in.height_m}, {"g_m_per_s2", in.g_m_per_s2}};
}
// The certificate of one disk (every key derived by the checker from the inputs, but seconds).
inline json::value physical_json(const physical_inputs& in, spin_axis axis, const physical_point<imp>& pp, const evaluation<imp>& ev, double seconds) {
  return json::object{{"inputs", physical_inputs_json(in)},
                      {"mapping", physical_mapping_text(axis)},
                      {"a", enclosure_json(pp.a)},
                      {"b", enclosure_json(pp.b)},
                      {"verdict", stability_text(ev.verdict)},
                      {"verdict_reason", ev.verdict_reason},
                      {"plain", physical_plain_text(ev.verdict, ev.verdict_reason)},
                      {"evaluation", evaluation_json(ev, q_all, format_lower(pp.b, 20) + ".." + format_upper(pp.b, 20), format_lower(pp.a, 20) + ".." + format_upper(pp.a, 20), seconds)},
                      {"seconds", seconds}};
}

}  // namespace diskcert
