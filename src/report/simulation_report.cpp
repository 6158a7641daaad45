// The simulation's outputs (simulation_report.hpp).
#include "report/simulation_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "interval/decimal.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"
#include "report/svg_plot.hpp"

namespace diskcert {

const char* const evidence_label = "numerical evidence, not a proof: IEEE double precision, round to nearest";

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

// ---- a sweep in b ----------------------------------------------------------------------------------

std::string sweep_csv(const std::vector<simulation_result>& rs) {
  std::ostringstream s;
  s.precision(17);
  s << "# " << evidence_label << "\nb,a,growth_factor,escaped_orbits,orbits\n";
  for (const auto& r : rs) {
    int escaped = 0;
    for (const auto& orbit : r.orbits) escaped += orbit.escaped_at >= 0;
    s << r.b << "," << r.a << "," << r.growth_factor << "," << escaped << "," << r.orbits.size() << "\n";
  }
  return s.str();
}

// The growth factor over b, with the published ends of the region's section as vertical lines.
std::string sweep_svg(const std::vector<simulation_result>& rs, const std::vector<published_endpoint>& ends) {
  svg_axes ax;
  const simulation_options& o = rs.front().options;
  ax.title = "Growth factor across b on the resonance curve of region " + std::to_string(o.region);
  ax.subtitle = std::string(evidence_label) + "; " + std::to_string(o.iterates) + " bounces from amplitude " + std::to_string(o.amplitude);
  ax.x_label = "b";
  ax.y_label = "growth factor (log scale)";
  ax.y_log10 = true;
  ax.x_lo = rs.front().b;
  ax.x_hi = rs.back().b;
  svg_series g;
  g.label = "growth factor";
  g.colour = "#3366aa";
  double ymax = 1;
  for (const auto& r : rs) {
    g.points.push_back({r.b, std::log10(std::max(r.growth_factor, 1e-300))});
    ymax = std::max(ymax, std::log10(std::max(r.growth_factor, 1.0)));
  }
  ax.y_lo = -0.5;
  ax.y_hi = std::ceil(ymax + 0.5);
  std::vector<svg_series> series{g};
  for (const auto& e : ends) {
    svg_series v;
    v.label = "published " + std::string(curve_fn_name(e.side)) + " end " + e.printed;
    v.colour = e.side == curve_fn::left ? "#228833" : "#cc3311";
    v.markers = false;
    const double x = std::stod(e.printed);
    v.points = {{x, ax.y_lo}, {x, ax.y_hi}};
    series.push_back(v);
  }
  return render_line_plot(ax, series);
}

}  // namespace diskcert
