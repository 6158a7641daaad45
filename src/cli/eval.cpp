// diskcert eval: enclosures at one parameter point.
#include <chrono>
#include <cmath>
#include <iostream>
#include <functional>
#include <limits>
#include <sstream>

#include "model/point_eval.hpp"
#include "cli/cli.hpp"
#include "model/first_approximation.hpp"
#include "map/map_route.hpp"
#include "records/evaluation_record.hpp"
#include "report/evaluation_report.hpp"
#include "records/map_record.hpp"
#include "util/progress.hpp"
#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "records/enclosure.hpp"

namespace diskcert {

namespace {

unsigned parse_only(const std::string& list) {
  unsigned want = 0;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    bool found = false;
    for (const auto& [name, q] : quantity_names())
      if (name == item) { want |= q; found = true; }
    if (!found) {
      std::string known;
      for (const auto& [name, q] : quantity_names()) known += (known.empty() ? "" : ",") + name;
      throw usage_error("--only: unknown quantity '" + item + "' (known: " + known + ")");
    }
  }
  if (want == 0) throw usage_error("--only needs a non-empty list");
  return want;
}

template <class I>
struct eval_run {
  evaluation<I> ev;
  std::optional<std::string> a_text;
  double seconds = 0;
};

point_request request_of(const option_map& o, unsigned want) {
  point_request req;
  req.b_text = *o.get("b");
  req.want = want;
  if (o.has("region")) req.region = static_cast<int>(parse_integer(*o.get("region"), 1, max_region, "--region"));
  else req.a_text = *o.get("a");
  return req;
}

template <class I>
eval_run<I> compute_eval(const option_map& o, unsigned want) {
  const auto t0 = std::chrono::steady_clock::now();
  const point_request req = request_of(o, want);
  eval_run<I> r;
  r.ev = evaluate_request<I>(req);
  r.a_text = req.a_text;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

template <class I>
std::string render_eval(const eval_run<I>& r, const option_map& o, unsigned want, output_format format, const json::object& tol_info) {
  if (format == output_format::json)
    return routed_evaluation_json<I>(eval_route::paper, &r.ev, nullptr, want, *o.get("b"), r.a_text, r.seconds, 0.0, tol_info).dump() + "\n";
  return evaluation_text(r.ev, want, r.seconds) + tolerance_text(json::value(tol_info));
}

constexpr unsigned map_quantities = map_route_quantities;

// --route map or both: the map route alone, or beside the paper route with routes_agree.
template <class I>
std::string render_routes(const option_map& o, unsigned want, output_format format, bool both, bool& agree) {
  const auto t0 = std::chrono::steady_clock::now();
  const point_request req = request_of(o, want);
  const map_evaluation<I> m = evaluate_map_request<I>(req);
  const double map_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  agree = true;
  if (!both) {
    if (format == output_format::json) return routed_evaluation_json<I>(eval_route::map, nullptr, &m, want, req.b_text, req.a_text, 0.0, map_seconds, {}).dump() + "\n";
    return evaluation_text(m.ev, want & map_quantities, map_seconds) + map_text(m);
  }
  const eval_run<I> p = compute_eval<I>(o, want);
  agree = routes_agree(p.ev, m.ev);
  if (format == output_format::json)
    return routed_evaluation_json<I>(eval_route::both, &p.ev, &m, want, req.b_text, req.a_text, p.seconds, map_seconds, {}).dump() + "\n";
  return routes_text(p.ev, m, want, p.seconds, map_seconds);
}

// --route scaled (and a point of a curve beyond b = 1e6 without --route): the scaled form in eps = 1/(ab),
// beside the direct map route where that evaluates the point too (routes_agree).
template <class I>
std::string render_scaled(const option_map& o, unsigned want, output_format format, bool& agree) {
  const auto t0 = std::chrono::steady_clock::now();
  const point_request req = request_of(o, want);
  const scaled_evaluation<I> s = evaluate_scaled_request<I>(req);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const std::optional<map_evaluation<I>> m = map_request_if_it_evaluates<I>(req);
  const double map_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  agree = !m || routes_agree(s.ev, m->ev);
  if (format == output_format::json)
    return routed_evaluation_json<I>(eval_route::scaled, nullptr, m ? &*m : nullptr, want, req.b_text, req.a_text, seconds, map_seconds, {}, &s).dump() + "\n";
  return evaluation_text(s.ev, want & map_quantities, seconds) + scaled_text(s, m ? &*m : nullptr);
}

// Whether a request without --route goes to the scaled form: a point of a curve with b above 1e6, where
// the paper route's double intervals lose their digits and its quadrature its speed.
bool scaled_by_default(const option_map& o) {
  if (!o.has("region") || o.has("route") || o.has("tol")) return false;
  try {
    precision_guard g(64);  // MPFR's exponent range: b beyond the doubles too
    return parse_interval<imp>(*o.get("b")).upper() > mp_real(1e6);
  } catch (const std::exception&) {
    return false;  // bad input: the paper route reports it
  }
}

// What to try when a direct route cannot evaluate a point of a curve at large b.
std::string scaled_hint(const option_map& o) {
  if (!o.has("region")) return "";
  return "; at large b the direct routes lose ~log2((ab)^2) bits: --route scaled evaluates any point of the curve (or give --prec)";
}

}  // namespace

int cmd_eval(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"a", true}, {"b", true}, {"prec", true}, {"format", true}, {"only", true}, {"tol", true}, {"digits", true}, {"route", true}});
  apply_digits(o);
  if (!o.has("b")) throw usage_error("--b is required");
  if (o.has("region") == o.has("a")) throw usage_error("give exactly one of --region L (a point of the resonance curve) or --a A");
  const output_format format = format_option(o, std::array{output_format::json, output_format::text}, output_format::text);
  const eval_route route = scaled_by_default(o) ? eval_route::scaled
                           : choice_option(o, "route", std::array{eval_route::paper, eval_route::map, eval_route::both, eval_route::scaled}, eval_route_text, eval_route::paper);
  const bool map_only = route == eval_route::map || route == eval_route::scaled;
  const unsigned want = o.has("only") ? parse_only(*o.get("only")) : (map_only ? map_quantities : static_cast<unsigned>(q_all));
  const long start_bits = o.has("prec") ? parse_integer(*o.get("prec"), 64, 4096, "--prec") : 53;
  std::string rendered;
  if (route != eval_route::paper) {
    if (o.has("tol")) throw usage_error(std::string("--tol applies to the paper route only; give --prec with --route ") + eval_route_text(route));
    if (map_only && (want & ~map_quantities)) throw usage_error(std::string("--route ") + eval_route_text(route) + " gives a, A, abs_A, lambda, delta and rho only");
    if (route == eval_route::scaled && !o.has("region")) throw usage_error("--route scaled is for points of a resonance curve: give --region L");
    bool agree = true;
    if (route == eval_route::scaled) {
      if (start_bits > 53) {
        precision_guard g(start_bits);
        rendered = render_scaled<imp>(o, want, format, agree);
      } else {
        rendered = render_scaled<idouble>(o, want, format, agree);
      }
    } else {
      try {
        if (start_bits > 53) {
          precision_guard g(start_bits);
          rendered = render_routes<imp>(o, want, format, route == eval_route::both, agree);
        } else {
          rendered = render_routes<idouble>(o, want, format, route == eval_route::both, agree);
        }
      } catch (const std::length_error&) {
        throw;
      } catch (const std::runtime_error& e) {  // usage and input errors are not runtime errors: they pass unchanged
        throw std::runtime_error(std::string(e.what()) + scaled_hint(o));
      } catch (const std::domain_error& e) {
        throw std::domain_error(std::string(e.what()) + scaled_hint(o));
      }
    }
    out << rendered;
    if (!agree) throw std::runtime_error(std::string(route == eval_route::scaled ? "the scaled form and the map route" : "the paper route and the map route") +
                                         " give disjoint enclosures (a defect in one of them)");
    return 0;
  }
  if (!o.has("tol")) {
    if (start_bits > 53) {
      precision_guard g(start_bits);
      rendered = render_eval(compute_eval<imp>(o, want), o, want, format, {});
    } else {
      rendered = render_eval(compute_eval<idouble>(o, want), o, want, format, {});
    }
    out << rendered;
    return 0;
  }
  // --tol: escalate the precision until the largest radius asked for is <= T, or 4096 bits
  const std::string tol_text = *o.get("tol");
  // the double just below the nearest double to T is certainly <= T: radii are compared with it
  const double tol_below = std::nextafter(parse_decimal(tol_text, 0, 1e300, "--tol"), 0.0);
  json::array ladder;
  bool met = false;
  std::string stopped = tolerance_stop_text(false, "", 0);
  std::function<std::string(const json::object&)> render_last;  // the last rung that finished
  // One rung; a rung whose arithmetic cannot finish (overflow in double, the quadrature's work
  // limit) is recorded and the next precision is tried.
  progress_line progress("diskcert eval --tol");
  const auto rung = [&](auto tag, long bits) {
    using I = decltype(tag);
    progress("evaluating at " + std::to_string(bits) + " bits");
    try {
      const eval_run<I> r = compute_eval<I>(o, want);
      const auto [w, within] = worst_radius(r.ev, want, tol_below);
      ladder.push_back(json::object{{"precision_bits", bits}, {"log2_worst_radius_estimate", w}, {"seconds", r.seconds}});
      met = within;
      if (met) stopped = tolerance_stop_text(true, tol_text, bits);
      render_last = [&o, want, format, r, bits](const json::object& info) {
        precision_guard g(bits);
        return render_eval(r, o, want, format, info);
      };
    } catch (const usage_error&) {
      throw;
    } catch (const std::exception& e) {
      ladder.push_back(json::object{{"precision_bits", bits}, {"failed", std::string(e.what())}});
    }
  };
  if (start_bits == 53) rung(idouble(), 53);
  for (long bits : {64L, 128L, 256L, 512L, 1024L, 2048L, 4096L}) {
    if (met || bits < start_bits) continue;
    precision_guard g(bits);
    rung(imp(), bits);
  }
  progress.clear();
  if (!render_last) throw std::runtime_error("no precision up to 4096 bits could evaluate this point");
  rendered = render_last(json::object{{"requested", tol_text}, {"cap_bits", eval_tolerance_cap_bits}, {"met", met}, {"stopped_because", stopped}, {"ladder", ladder}});
  out << rendered;
  if (!met) std::cerr << "diskcert eval: --tol " << tol_text << " not reached at the cap of 4096 bits\n";
  return 0;
}

}  // namespace diskcert
