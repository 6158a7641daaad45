// diskcert simulate: the exact impact map iterated in double precision from small tilts (numerical
// evidence, not a proof): growth factor, CSV and SVG of the amplitude over the iterates; with --sweep,
// the growth factor across a range of b on the resonance curve (CSV and SVG, the published ends marked).
#include <cmath>
#include <iomanip>
#include <sstream>

#include "certify/certify.hpp"
#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "map/simulate.hpp"
#include "model/first_approximation.hpp"
#include "json/json.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"
#include "report/simulation_report.hpp"
#include "util/output.hpp"

namespace diskcert {

namespace {

int simulate_sweep_command(const option_map& o, const simulation_options& so, std::ostream& out) {
  const std::string spec = *o.get("sweep");
  const auto c1 = spec.find(','), c2 = spec.find(',', c1 == std::string::npos ? c1 : c1 + 1);
  if (c1 == std::string::npos) throw usage_error("--sweep must be LO,HI or LO,HI,N, got '" + spec + "'");
  const double lo = parse_decimal(spec.substr(0, c1), 1e-300, 1e300, "--sweep LO");
  const double hi = parse_decimal(spec.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1), 1e-300, 1e300, "--sweep HI");
  const int n = c2 == std::string::npos ? 21 : static_cast<int>(parse_integer(spec.substr(c2 + 1), 2, 10000, "--sweep N"));
  if (!(lo < hi)) throw usage_error("--sweep needs LO < HI, got '" + spec + "'");
  if (o.has("out")) prepare_output_dir(*o.get("out"));  // before the work
  const std::vector<simulation_result> rs = simulate_sweep(so, lo, hi, n, parse_threads(o));
  std::vector<published_endpoint> ends;
  for (const auto& p : read_published(default_published_path()))
    if (p.region == so.region && std::stod(p.printed) >= lo && std::stod(p.printed) <= hi) ends.push_back(p);
  if (o.has("out")) {
    write_into(*o.get("out"), "sweep.csv", sweep_csv(rs));
    write_into(*o.get("out"), "sweep.svg", sweep_svg(rs, ends));
  }
  std::ostringstream s;
  s.precision(6);
  s << "diskcert simulate --sweep: " << evidence_label << "\n  region " << so.region << ", the resonance curve, " << so.directions
    << " orbits from |(x1, x2)| = " << so.amplitude << ", " << so.iterates << " bounces each\n  b            a            growth factor\n";
  for (const auto& r : rs) s << "  " << std::left << std::setw(12) << r.b << " " << std::setw(12) << r.a << " " << r.growth_factor << "\n";
  for (const auto& e : ends) s << "  published " << curve_fn_name(e.side) << " end: " << e.printed << "\n";
  out << s.str();
  return 0;
}

}  // namespace

int cmd_simulate(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"b", true}, {"a", true}, {"amplitude", true}, {"iterates", true}, {"directions", true}, {"out", true},
                            {"format", true}, {"sweep", true}, {"threads", true}});
  if (!o.has("region") || o.has("b") == o.has("sweep")) throw usage_error("--region L and one of --b B, --sweep LO,HI[,N] are required");
  if (o.has("sweep") && (o.has("a") || o.has("format"))) throw usage_error("--sweep follows the resonance curve and prints text: no --a, no --format");
  simulation_options so;
  so.region = static_cast<int>(parse_integer(*o.get("region"), 1, max_region, "--region"));
  if (o.has("a")) {  // the point's own region must be the one named: the labels and the curve's data are region L's
    so.a = parse_decimal(*o.get("a"), 1e-300, 1e300, "--a");
    const std::optional<int> strip = strip_of(idouble(*so.a));
    if (!strip) throw usage_error("--a " + *o.get("a") + " lies on a region border a = k pi/2 (no region to simulate in)");
    if (*strip != so.region)
      throw usage_error("--a " + *o.get("a") + " lies in region " + std::to_string(*strip) + ", not in region " + std::to_string(so.region) +
                        " given by --region: give --region " + std::to_string(*strip) + " (or no --a, for the resonance curve of region " +
                        std::to_string(so.region) + ")");
  }
  so.amplitude = parse_decimal(o.get("amplitude").value_or("0.01"), 1e-12, 0.5, "--amplitude");
  so.iterates = parse_integer(o.get("iterates").value_or("10000"), 1, 100000000, "--iterates");
  so.directions = static_cast<int>(parse_integer(o.get("directions").value_or("24"), 1, 1000, "--directions"));
  if (o.has("sweep")) return simulate_sweep_command(o, so, out);
  so.b = parse_decimal(*o.get("b"), 1e-300, 1e300, "--b");
  const output_format format = format_option(o, std::array{output_format::text, output_format::json}, output_format::text);
  if (o.has("out")) prepare_output_dir(*o.get("out"));  // before the work
  const simulation_result r = simulate_map(so);
  if (o.has("out")) {
    write_into(*o.get("out"), "simulation.csv", simulation_csv(r));
    write_into(*o.get("out"), "simulation.svg", simulation_svg(r));
    write_into(*o.get("out"), "simulation.json", simulation_json(r).dump() + "\n");
  }
  if (format == output_format::json) {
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
