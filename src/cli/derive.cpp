// diskcert derive: the check of (4.4)-(4.7) and the linear theory from (1.6) at chosen points
// (derivation/check_derivation.hpp); the same computation as the claims perturbed_hamiltonian
// and series_3_4 of `diskcert prove`, without the claim file.
#include <sstream>

#include "cli/cli.hpp"
#include "derivation/check_derivation.hpp"
#include "report/derivation_report.hpp"
#include "interval/decimal.hpp"

namespace diskcert {

int cmd_derive(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"points", true}, {"samples", true}, {"prec", true}, {"tol", true}, {"format", true}});
  derivation_options d;
  try {
    d.points = parse_derivation_points(o.get("points").value_or("0.9 0.6; 1.2 1.2; 2.4 0.3; 2.9 0.62; 4.2 0.2; 4.5 0.42"));
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("--points: ") + e.what());
  }
  d.v_samples = static_cast<int>(parse_integer(o.get("samples").value_or("16"), 1, 4096, "--samples"));
  d.precision_bits = static_cast<int>(parse_integer(o.get("prec").value_or("128"), 53, 4096, "--prec"));
  const std::string tol = o.get("tol").value_or(d.precision_bits == 53 ? "1e-9" : "1e-25");
  d.tolerance = parse_decimal(tol, 0, 1, "--tol");
  const output_format format = format_option(o, std::array{output_format::md, output_format::json}, output_format::md);
  const derivation_result r = check_derivation(d);
  out << (format == output_format::json ? derivation_json(r).dump() + "\n" : derivation_markdown(r));
  return r.undecided > 0 ? 5 : 0;
}

}  // namespace diskcert
