// The checker for `eval --format json` and `physical --format json` (see checker.hpp): the point is
// evaluated again from its recorded input texts, in the recorded arithmetic and precision, and every
// recorded enclosure must contain the recomputed one (exact decimal comparison), and the verdict must
// be the recomputed one.  No search is involved: an evaluation is a fixed sequence of operations.
#include "check/parts.hpp"

#include "model/point_eval.hpp"
#include "map/map_route.hpp"
#include "check/reading.hpp"
#include "interval/decimal.hpp"
#include "model/physical.hpp"
#include "records/evaluation_record.hpp"
#include "records/map_record.hpp"
#include "check/derived.hpp"
#include "util/input.hpp"
#include "util/enum_text.hpp"
#include <cmath>

namespace diskcert::check_detail {

namespace {

// The quantities a recorded evaluation shows (its keys), as a `want`.
unsigned recorded_want(const json::value& doc) {
  unsigned want = 0;
  for (const auto& [name, q] : quantity_names())
    if (doc.find(name)) want |= q;
  if (doc.find("abs_delta_minus_rho")) want |= q_delta | q_rho;
  return want;
}

void check_contains(const json::value& doc, const std::string& key, const std::optional<bool>& has, bool ok, int& items) {
  if (!has) return;
  if (!*has) fail(check_item::enclosure, "'" + key + "' is recorded but not computed again");
  if (!ok) fail(check_item::enclosure, "the recorded enclosure of " + key + " [" + need_string(need(doc, key), "lo") + ", " +
                                           need_string(need(doc, key), "hi") + "] does not contain the recomputed one");
  ++items;
}

// Every recorded enclosure contains the recomputed one; the verdict is the recomputed one.
template <class I>
void compare(const json::value& doc, const evaluation<I>& ev, int& items) {
  const auto one = [&](const std::string& key, const std::optional<I>& x) {
    const json::value* rec = doc.find(key);
    if (!rec) return;
    check_contains(doc, key, x.has_value(), x && recorded_contains(*rec, *x), items);
  };
  one("b", ev.b);
  for (const auto& [name, q] : quantity_names()) one(name, *field(ev, q));
  one("abs_delta_minus_rho", ev.stability_margin);
  const json::value& v = need(doc, "verdict");
  const std::string recorded = v.is_null() ? "" : need_string(doc, "verdict");
  if (recorded != stability_text(ev.verdict))
    fail(check_item::verdict, std::string("the verdict computed again is '") + stability_text(ev.verdict) + "', the certificate says '" + recorded + "'");
  ++items;
}

// Runs f.template operator()<I>() in the recorded arithmetic: double intervals, or MPFR intervals
// at the recorded precision.
template <class F>
void in_recorded_arithmetic(const json::value& doc, F&& f) {
  const std::string arith = need_string(doc, "arithmetic");
  const long long bits = need_integer(doc, "precision_bits");
  if (arith == interval_traits<idouble>::name) {
    if (bits != 53) fail(check_item::format, "double intervals with precision_bits " + std::to_string(bits));
    f.template operator()<idouble>();
  } else if (arith == interval_traits<imp>::name) {
    if (bits < 2 || bits > 1 << 16) fail(check_item::format, "precision_bits " + std::to_string(bits) + " out of range");
    precision_guard g(static_cast<mpfr_prec_t>(bits));
    f.template operator()<imp>();
  } else {
    fail(check_item::format, "unknown arithmetic '" + arith + "'");
  }
}

}  // namespace

bool is_evaluation_certificate(const json::value& doc) { return doc.has("mode") && doc.has("inputs") && doc.has("verdict"); }
bool is_physical_certificate(const json::value& doc) { return doc.has("inputs") && doc.has("mapping") && doc.has("evaluation"); }

namespace {

eval_route route_of(const json::value& doc) {
  const std::string t = need_string(doc, "route");  // required: the blocks a certificate carries are its route's
  if (const auto r = enum_of_text(t, std::array{eval_route::paper, eval_route::map, eval_route::both, eval_route::scaled}, eval_route_text)) return *r;
  fail(check_item::format, "unknown route '" + t + "' (paper, map, both or scaled)");
}

// The point asked for, from the recorded inputs (the evidence an evaluation is recomputed from).
point_request request_of(const json::value& doc) {
  const json::value& in = need(doc, "inputs");
  point_request req;
  req.b_text = need_string(in, "b");
  const std::string mode = need_string(doc, "mode");
  if (mode == "resonance_curve") req.region = static_cast<int>(need_integer(in, "region"));
  else if (mode == "point") req.a_text = need_string(in, "a");
  else fail(check_item::format, "unknown mode '" + mode + "'");
  req.want = recorded_want(doc);
  return req;
}

// The --tol record derived again: requested (evidence), met from the recomputed radii, the cap and why
// the ladder stopped; the ladder itself (the runs at lower precisions, their estimates and times) is
// provenance.
template <class I>
json::value derived_tolerance(const json::value& t, const evaluation<I>& ev, unsigned want) {
  const std::string tol = need_string(t, "requested");
  double below = 0;
  try {
    below = std::nextafter(parse_decimal(tol, 0, 1e300, "tolerance.requested"), 0.0);
  } catch (const std::exception& e) {
    fail(check_item::format, e.what());
  }
  const bool met = worst_radius(ev, want, below).second;
  const long bits = static_cast<long>(interval_traits<I>::precision());
  provenance(t, "ladder");
  const json::value* ladder = t.peek("ladder");
  return json::object{{"requested", tol}, {"cap_bits", eval_tolerance_cap_bits}, {"met", met}, {"stopped_because", tolerance_stop_text(met, tol, bits)},
                      {"ladder", ladder ? *ladder : json::value(json::array{})}};
}

// The whole certificate of the recorded route, derived from the recomputed evaluations (the
// enclosures, verdicts and routes_agree were compared with their items before).
template <class I>
json::value derived_evaluation(const json::value& doc, const point_request& req, eval_route route, const std::optional<evaluation<I>>& paper,
                               const std::optional<map_evaluation<I>>& m, const std::optional<scaled_evaluation<I>>& sc) {
  const json::value* t = doc.peek("tolerance");
  const json::object tol = t && paper ? *derived_tolerance(*t, *paper, req.want).as_object() : json::object{};
  return routed_evaluation_json(route, paper ? &*paper : nullptr, m ? &*m : nullptr, req.want, req.b_text, req.a_text, 0.0, 0.0, tol, sc ? &*sc : nullptr);
}

// The scaled route: the scaled form again, and the direct map route where it evaluates the point (as eval
// tried it: its absence is derived too); routes_agree between them.
template <class I>
void check_scaled(const json::value& doc, const point_request& req, std::optional<scaled_evaluation<I>>& sc, std::optional<map_evaluation<I>>& m, int& items) {
  sc = evaluate_scaled_request<I>(req);
  compare(doc, sc->ev, items);
  m = map_request_if_it_evaluates<I>(req);
  if (!m) return;
  const json::value& rec = need(doc, "map");
  if (rec.is_null()) fail(check_item::enclosure, "the direct map route evaluates this point again, but the certificate records map: null");
  compare(rec, m->ev, items);
}

}  // namespace

void check_evaluation(const json::value& doc, int& items) {
  const point_request req = request_of(doc);
  const eval_route route = route_of(doc);
  in_recorded_arithmetic(doc, [&]<class I>() {
    std::optional<evaluation<I>> paper;
    std::optional<map_evaluation<I>> m;
    std::optional<scaled_evaluation<I>> sc;
    try {
      if (route == eval_route::scaled) {
        check_scaled(doc, req, sc, m, items);
      } else if (route != eval_route::map) {
        paper = evaluate_request<I>(req);
        compare(doc, *paper, items);
      }
      if (route == eval_route::map || route == eval_route::both) {
        m = evaluate_map_request<I>(req);
        compare(route == eval_route::map ? doc : need(doc, "map"), m->ev, items);
      }
      if (route == eval_route::both) {
        const bool agree = routes_agree(*paper, m->ev);
        if (need(doc, "routes_agree").as_bool() != std::optional<bool>(agree)) fail(check_item::verdict, "routes_agree differs from the recomputed one");
        ++items;
      }
    } catch (const std::exception& e) {  // a failure{} of a comparison is no std::exception and passes through
      fail(check_item::enclosure, std::string("the point cannot be evaluated again: ") + e.what());
    }
    require_derived(doc, derived_evaluation(doc, req, route, paper, m, sc), "", {"software", "run", "timings", "seconds", "map_seconds"});
    ++items;
  });
}

void check_physical(const json::value& doc, int& items) {
  const json::value& in = need(doc, "inputs");
  const json::value& evd = need(doc, "evaluation");
  const std::string axis_text = need_string(in, "axis");
  const std::optional<spin_axis> parsed = enum_of_text(axis_text, std::array{spin_axis::vertical, spin_axis::horizontal}, spin_axis_text);
  if (!parsed) fail(check_item::format, "axis '" + axis_text + "'");
  const spin_axis axis = *parsed;
  if (evd.is_null()) fail(check_item::format, "no evaluation recorded");
  if (need_string(evd, "arithmetic") != interval_traits<imp>::name) fail(check_item::format, "physical evaluations are in MPFR intervals");
  precision_guard g(static_cast<mpfr_prec_t>(std::clamp<long long>(need_integer(evd, "precision_bits"), 2, 1 << 16)));
  const auto input = [&](const char* key) {
    try {
      return parse_interval<imp>(need_string(in, key));
    } catch (const std::invalid_argument& e) {
      fail(check_item::format, std::string(key) + ": " + e.what());
    }
  };
  physical_point<imp> pp;
  try {
    pp = physical_parameters(input("radius_m"), input("spin_rad_per_s"), axis, input("height_m"), input("g_m_per_s2"));
  } catch (const std::invalid_argument& e) {
    fail(check_item::enclosure, e.what());
  }
  check_contains(doc, "a", true, recorded_contains(need(doc, "a"), pp.a), items);
  check_contains(doc, "b", true, recorded_contains(need(doc, "b"), pp.b), items);
  evaluation<imp> ev;
  try {
    ev = evaluate_point<imp>(pp.a, pp.b, q_all);
  } catch (const std::exception& e) {
    fail(check_item::enclosure, std::string("the point cannot be evaluated again: ") + e.what());
  }
  compare(evd, ev, items);
  if (need_string(doc, "verdict") != stability_text(ev.verdict)) fail(check_item::verdict, "the verdict differs from the evaluation's");
  const physical_inputs given{need_string(in, "radius_m"), need_string(in, "spin_rad_per_s"), axis_text, need_string(in, "height_m"), need_string(in, "g_m_per_s2")};
  require_derived(doc, physical_json(given, axis, pp, ev, 0.0), "");
  ++items;
}

}  // namespace diskcert::check_detail
