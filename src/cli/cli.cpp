#include "cli/cli.hpp"
#include "util/parallel.hpp"

#include <mpfr.h>

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "diskcert_version.hpp"
#include "interval/decimal.hpp"
#include "interval/selftest.hpp"

namespace diskcert {

option_map::option_map(const std::vector<std::string>& args, const std::map<std::string, bool>& allowed) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) throw usage_error("unexpected argument '" + a + "'");
    std::string name = a.substr(2), val;
    bool inline_val = false;
    if (const auto eq = name.find('='); eq != std::string::npos) { val = name.substr(eq + 1); name = name.substr(0, eq); inline_val = true; }
    const auto it = allowed.find(name);
    if (it == allowed.end()) throw usage_error("unknown option '--" + name + "'");
    if (values_.count(name)) throw usage_error("option '--" + name + "' given twice");
    if (it->second && !inline_val) {
      if (i + 1 >= args.size()) throw usage_error("option '--" + name + "' needs a value");
      val = args[++i];
    }
    values_[name] = val;
  }
}

std::optional<std::string> option_map::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

int parse_threads(const option_map& o) {
  return static_cast<int>(parse_integer(o.get("threads").value_or(std::to_string(default_threads())), 1, 256, "--threads"));
}

namespace {
const char* kUsage =
    "usage: diskcert <command> [options]\n"
    "commands:\n"
    "  eval   --region L --b B | --a A --b B  [--prec BITS] [--format json|text] [--only LIST]\n"
    "         rigorous enclosures of A, lambda, kappa, c20, c11, c02, delta, d, e, rho\n"
    "  certify --region L [--width W] [--range LO,HI] [--endpoints-only] [--format json|md|text]\n"
    "         certified instability sections of the resonance curve of region L\n"
    "  prove  DIR [--out REPORTS] [--threads N]   rerun every claim file DIR/*.claim, write certificates\n"
    "  table  --region L [--points N] [--range LO,HI] [--out FILE]   CSV of enclosures along the curve\n"
    "  derive [--points 'A B; A B'] [--samples N] [--prec BITS] [--tol T] [--format md|json]\n"
    "         check (4.4)-(4.7), (3.4), (4.1) and the linear theory from the Hamiltonian (1.6)\n"
    "  diagram [--regions L] [--b-max B] [--cells N] [--out DIR] [--threads N]\n"
    "         Fig. 3 from certified box chains: SVG (+PNG), CSV of boxes, report index\n"
    "  physical --radius R --spin W --axis vertical|horizontal --height H [--g G] [--prec BITS] [--format text|json]\n"
    "         verdict for a physical disk (SI units), with its certificate\n"
    "  bench  [--repeat N]   median time and radius of one (delta, rho) evaluation\n"
    "  version\n";
}

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args[0] == "--help" || args[0] == "help") {
    (args.empty() ? err : out) << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (cmd == "version") {
    out << "diskcert " << DISKCERT_VERSION << " (" << DISKCERT_GIT_COMMIT << ")\n";
    return 0;
  }
  const std::string failure = rounding_self_test();
  if (!failure.empty()) {
    err << "diskcert: rounding self-test failed, refusing to certify: " << failure << "\n";
    return 3;
  }
  try {
    if (cmd == "eval") return cmd_eval(rest, out);
    if (cmd == "bench") return cmd_bench(rest, out);
    if (cmd == "certify") return cmd_certify(rest, out);
    if (cmd == "prove") return cmd_prove(rest, out, err);
    if (cmd == "table") return cmd_table(rest, out);
    if (cmd == "derive") return cmd_derive(rest, out);
    if (cmd == "diagram") return cmd_diagram(rest, out);
    if (cmd == "physical") return cmd_physical(rest, out);
    if (cmd == "check") return cmd_check(rest, out);
    throw usage_error("unknown command '" + cmd + "' (try diskcert --help)");
  } catch (const usage_error& e) {
    err << "diskcert " << cmd << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "diskcert " << cmd << ": verification failed: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace diskcert
