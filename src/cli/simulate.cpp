// diskcert simulate: the exact impact map iterated in double precision from small tilts (numerical
// evidence, not a proof): growth factor, CSV and SVG of the amplitude over the iterates.
#include <cmath>
#include <filesystem>
#include <sstream>

#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "map/simulate.hpp"
#include "model/first_approximation.hpp"
#include "report/json.hpp"
#include "report/enclosure.hpp"
#include "report/provenance.hpp"
#include "report/svg_plot.hpp"

namespace diskcert {

namespace {

constexpr const char* evidence_label = "numerical evidence, not a proof: IEEE double precision, round to nearest";

std::string simulation_csv(const simulation_result& r) {
  std::ostringstream s;
  s.precision(17);
  s << "# " << evidence_label << "\n# a = " << r.a << ", b = " << r.b << ", amplitude = " << r.options.amplitude << "\norbit,phi,iterate,max_amplitude\n";
  for (size_t k = 0; k < r.orbits.size(); ++k)
    for (const auto& [n, m] : r.orbits[k].samples) s << k << "," << r.orbits[k].phi << "," << n << "," << m << "\n";
  return s.str();
}

std::string simulation_svg(const simulation_result& r) {
  svg_axes ax;
  ax.title = "Largest |(x1, x2)| reached over the bounces, a = " + std::to_string(r.a) + ", b = " + std::to_string(r.b);
  ax.subtitle = evidence_label;
  ax.x_label = "bounce";
  ax.y_label = "largest amplitude so far (log scale)";
  ax.y_log10 = true;
  std::vector<svg_series> series;
  double ymax = std::log10(r.options.amplitude), ymin = ymax;
  for (size_t k = 0; k < r.orbits.size(); ++k) {
    svg_series s;
    s.label = k == 0 ? "orbits (" + std::to_string(r.orbits.size()) + " directions)" : "";
    s.colour = "#3366aa";
    s.markers = false;
    s.width = 1.0;
    for (const auto& [n, m] : r.orbits[k].samples) {
      s.points.push_back({static_cast<double>(n), std::log10(m)});
      ymax = std::max(ymax, std::log10(m));
    }
    series.push_back(s);
  }
  ax.x_lo = 0;
  ax.x_hi = static_cast<double>(r.options.iterates);
  ax.y_lo = std::floor(ymin - 0.5);
  ax.y_hi = std::ceil(ymax + 0.5);
  return render_line_plot(ax, series);
}

json::value simulation_json(const simulation_result& r) {
  json::array orbits;
  for (const auto& o : r.orbits)
    orbits.push_back(json::object{{"phi", o.phi}, {"max_amplitude", o.max_amplitude}, {"escaped_at", o.escaped_at < 0 ? json::value(nullptr) : json::value(o.escaped_at)}});
  return json::object{{"evidence", evidence_label},
                      {"region", r.options.region},
                      {"a", r.a},
                      {"b", r.b},
                      {"amplitude", r.options.amplitude},
                      {"iterates", r.options.iterates},
                      {"directions", r.options.directions},
                      {"growth_factor", r.growth_factor},
                      {"orbits", orbits},
                      {"seconds", r.seconds},
                      {"software", software_json()},
                      {"run", run_json()}};
}

}  // namespace

int cmd_simulate(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"b", true}, {"a", true}, {"amplitude", true}, {"iterates", true}, {"directions", true}, {"out", true}, {"format", true}});
  if (!o.has("region") || !o.has("b")) throw usage_error("--region L and --b B are required");
  simulation_options so;
  so.region = static_cast<int>(parse_integer(*o.get("region"), 1, max_region, "--region"));
  so.b = parse_decimal(*o.get("b"), 1e-300, 1e300, "--b");
  if (o.has("a")) so.a = parse_decimal(*o.get("a"), 1e-300, 1e300, "--a");
  so.amplitude = parse_decimal(o.get("amplitude").value_or("0.01"), 1e-12, 0.5, "--amplitude");
  so.iterates = parse_integer(o.get("iterates").value_or("10000"), 1, 100000000, "--iterates");
  so.directions = static_cast<int>(parse_integer(o.get("directions").value_or("24"), 1, 1000, "--directions"));
  const std::string format = o.get("format").value_or("text");
  if (format != "text" && format != "json") throw usage_error("--format must be text or json, got '" + format + "'");
  const simulation_result r = simulate_map(so);
  if (o.has("out")) {
    const std::string dir = *o.get("out");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw io_error("cannot create " + dir + ": " + ec.message());
    write_file_atomically(dir + "/simulation.csv", simulation_csv(r));
    write_file_atomically(dir + "/simulation.svg", simulation_svg(r));
    write_file_atomically(dir + "/simulation.json", simulation_json(r).dump() + "\n");
  }
  if (format == "json") {
    out << simulation_json(r).dump() << "\n";
    return 0;
  }
  std::ostringstream s;
  s.precision(6);
  s << "diskcert simulate: " << evidence_label << "\n"
    << "  region " << so.region << ", a = " << r.a << (so.a ? "" : " (the resonance curve at b)") << ", b = " << r.b << "\n"
    << "  " << so.directions << " orbits from |(x1, x2)| = " << so.amplitude << ", " << so.iterates << " bounces each\n"
    << "  growth factor (largest amplitude reached / initial): " << r.growth_factor << "\n";
  int escaped = 0;
  for (const auto& orbit : r.orbits) escaped += orbit.escaped_at >= 0;
  s << "  orbits that left |(x1, x2)| <= 1: " << escaped << "\n  time: " << r.seconds << " s\n";
  out << s.str();
  return 0;
}

}  // namespace diskcert
