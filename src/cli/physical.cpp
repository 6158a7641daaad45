// diskcert physical: a physical disk (SI units) -> (a, b) by (4.8) (model/physical.hpp) -> the
// verdict with its certificate.
// Every input is a decimal string enclosed from its text; a and b are enclosed in MPFR intervals.
// The flagged points nearby (where the fourth-order test cannot decide): the zero of delta on the
// vertical line a = a0 nearest to b0 (a certified sign change of delta on a bracket), with its decision by
// the sixth-order twist, and the resonance curve at a0, with the verdict there.
#include <chrono>
#include <cmath>
#include <sstream>

#include "cli/cli.hpp"
#include "dashed/dashed.hpp"
#include "report/dashed_report.hpp"
#include "model/nearby.hpp"
#include "model/physical.hpp"
#include "records/evaluation_record.hpp"
#include "report/evaluation_report.hpp"
#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "model/first_approximation.hpp"
#include "model/resonance.hpp"

namespace diskcert {

namespace {

imp positive_input(const option_map& o, const std::string& name) {
  const auto v = o.get(name);
  if (!v) throw usage_error("--" + name + " is required");
  imp x;
  try {
    x = parse_interval<imp>(*v);
  } catch (const std::invalid_argument& e) {
    throw usage_error("--" + name + ": " + e.what());
  }
  if (!(x.lower() > 0)) throw usage_error("--" + name + " must be > 0, got '" + *v + "'");
  return x;
}

// The flagged points near (a, b): the nearest zero of delta on the vertical line, and the resonance
// curve at the same a with the verdict there.
void flagged_points_near(const evaluation<imp>& ev, const imp& a, const imp& b, json::object& flagged, std::ostringstream& ftext) {
  const int l = ev.region;
  const idouble ad = outward<idouble>(a);
  const double b0 = mid_estimate(b);
  const auto best = nearest_delta_zero(l, ad, b0);
  if (best) {
    const std::string lo = format_lower(idouble(best->first), 17), hi = format_upper(idouble(best->second), 17);
    // the point lies on a dashed curve: decided there beyond fourth order (dashed/dashed.hpp)
    const dashed_box on_curve = test_dashed_box({ad.lower(), ad.upper(), best->first, best->second});
    flagged.emplace_back("delta_zero_on_vertical_line",
                         json::object{{"b", json::object{{"lo", lo}, {"hi", hi}}},
                                      {"proof", "delta has opposite certified signs at the two ends (double intervals, a enclosed)"},
                                      {"distance_in_b_estimate", std::fabs((best->first + best->second) / 2 - b0)},
                                      {"relative_distance_estimate", std::fabs((best->first + best->second) / 2 - b0) / b0},
                                      {"decision", dashed_box_decision_json(on_curve)}});
    ftext << "nearest delta = 0 point at this a: b in [" << lo << ", " << hi << "], |b - b0| ~ " << std::fabs((best->first + best->second) / 2 - b0)
          << " (" << 100 * std::fabs((best->first + best->second) / 2 - b0) / b0 << " % of b, estimate); there: " << dashed_box_decision_text(on_curve) << "\n";
  } else {
    flagged.emplace_back("delta_zero_on_vertical_line", json::object{{"b", nullptr}, {"note", "no certified sign change of delta below the border at this a"}});
    ftext << "no zero of delta found on the line a = a0 below the region border (delta keeps one certified sign on the samples)\n";
  }
  const idouble res_b = resonance_curve_b(ad);
  if (certainly_above(ad, idouble(2 * l - 1) * constant_pi<idouble>() / idouble(4)) && certainly_positive(res_b)) {
    std::string rv = "not evaluated";
    try {
      rv = stability_text(evaluate_resonant<idouble>(l, idouble(mid_estimate(res_b)), q_delta | q_rho).verdict);
    } catch (const std::exception& e) {
      rv = std::string("not evaluated: ") + e.what();
    }
    flagged.emplace_back("resonance_curve_at_same_a",
                         json::object{{"b", json::object{{"lo", format_lower(res_b, 17)}, {"hi", format_upper(res_b, 17)}}},
                                      {"distance_in_b_estimate", std::fabs(mid_estimate(res_b) - b0)},
                                      {"verdict_there", rv}});
    ftext << "resonance curve 4 lambda = " << 2 * l - 1 << " at this a: b in " << enclosure_display(res_b) << ", |b - b0| ~ " << std::fabs(mid_estimate(res_b) - b0)
          << " (estimate); verdict there: " << rv << "\n";
  } else {
    ftext << "the resonance curve of region " << l << " does not pass through this a (a < (2l-1) pi/4)\n";
  }
}

}  // namespace

int cmd_physical(const std::vector<std::string>& args, std::ostream& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const option_map o(args, {{"radius", true}, {"spin", true}, {"axis", true}, {"height", true}, {"g", true}, {"prec", true}, {"format", true}, {"digits", true}});
  apply_digits(o);
  std::string missing;
  for (const char* k : {"radius", "spin", "axis", "height"})
    if (!o.has(k)) missing += std::string(missing.empty() ? "" : ", ") + "--" + k;
  if (!missing.empty()) throw usage_error("missing " + missing + " (see diskcert physical --help)");
  const spin_axis axis = choice_option(o, "axis", std::array{spin_axis::vertical, spin_axis::horizontal}, spin_axis_text, spin_axis::vertical);  // required (above)
  const output_format format = format_option(o, std::array{output_format::text, output_format::json}, output_format::text);
  const int bits = static_cast<int>(parse_integer(o.get("prec").value_or("128"), 64, 4096, "--prec"));
  precision_guard guard(bits);
  const imp R = positive_input(o, "radius"), W = positive_input(o, "spin"), H = positive_input(o, "height");
  const std::string g_text = o.get("g").value_or("9.80665");
  imp g;
  try { g = parse_interval<imp>(g_text); } catch (const std::invalid_argument& e) { throw usage_error(std::string("--g: ") + e.what()); }
  if (!(g.lower() > 0)) throw usage_error("--g must be > 0");
  const physical_point<imp> pp = physical_parameters(R, W, axis, H, g);
  const imp& a = pp.a;
  const imp& b = pp.b;

  stability verdict = stability::not_asked;
  std::string reason;
  std::optional<evaluation<imp>> ev;
  try {
    ev = evaluate_point<imp>(a, b, q_all);
    verdict = ev->verdict;
    reason = ev->verdict_reason;
  } catch (const std::invalid_argument& e) {
    verdict = stability::undecided;
    reason = e.what();
  }
  const std::string plain = physical_plain_text(verdict, reason);

  json::object flagged;
  std::ostringstream ftext;
  if (ev && ev->lambda) flagged_points_near(*ev, a, b, flagged, ftext);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream s;
  if (format == output_format::json) {
    // the nearest flagged points are a search's findings, not rechecked: text output only
    const physical_inputs in{*o.get("radius"), *o.get("spin"), spin_axis_text(axis), *o.get("height"), g_text};
    const json::value j = ev ? physical_json(in, axis, pp, *ev, seconds)
                             : json::object{{"inputs", physical_inputs_json(in)}, {"mapping", physical_mapping_text(axis)}, {"a", enclosure_json(a)}, {"b", enclosure_json(b)}, {"verdict", stability_text(verdict)},
                                            {"verdict_reason", reason}, {"plain", plain}, {"evaluation", nullptr}, {"seconds", seconds}};
    s << json::value(j).dump() << "\n";
  } else {
    s << "diskcert physical: " << spin_axis_text(axis) << " spin axis, R = " << *o.get("radius") << " m, spin = " << *o.get("spin") << " rad/s, h = " << *o.get("height")
      << " m, g = " << g_text << " m/s^2\n"
      << "  a = " << enclosure_display(a) << "\n  b = " << enclosure_display(b) << "\n";
    if (ev) s << evaluation_text(*ev, q_all, seconds);
    s << "=> " << plain << "\n" << ftext.str();
  }
  out << s.str();
  return 0;
}

}  // namespace diskcert
