// diskcert table: rigorous enclosures of |A|, lambda, delta, rho at points along a resonance curve,
// as CSV.  Points are decimals (6 significant digits) spaced geometrically over the range; each row
// is computed in double intervals, or in MPFR intervals at 128 bits where double cannot decide
// the verdict.  Rows are computed on --threads threads (default: every core) and written in
// order, so the file does not depend on the thread count.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "cli/cli.hpp"
#include "model/first_approximation.hpp"
#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "report/svg_plot.hpp"
#include "util/parallel.hpp"
#include "util/output.hpp"

namespace diskcert {

namespace {
template <class I>
std::string row(int l, const std::string& b, const std::string& arith) {
  const auto ev = evaluate_resonant_text<I>(l, b, q_all);
  const int dg = 17;
  std::ostringstream s;
  const auto both = [&](const I& x) { s << "," << format_lower(x, dg) << "," << format_upper(x, dg); };
  s << b;
  both(*ev.a);
  both(*ev.abs_A);
  both(*ev.lambda);
  both(*ev.delta);
  both(*ev.rho);
  both(*ev.stability_margin);
  s << "," << stability_text(ev.verdict) << "," << arith << "\n";
  return s.str();
}
}  // namespace

int cmd_table(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"region", true}, {"points", true}, {"range", true}, {"out", true}, {"threads", true}});
  if (!o.has("region")) throw usage_error("--region is required");
  const int l = static_cast<int>(parse_integer(*o.get("region"), 1, max_region, "--region"));
  const int n = static_cast<int>(parse_integer(o.get("points").value_or("60"), 2, 100000, "--points"));
  std::string lo = "0.05", hi = "20";
  if (o.has("range")) {
    const std::string r = *o.get("range");
    const auto c = r.find(',');
    if (c == std::string::npos) throw usage_error("--range must be LO,HI");
    std::tie(lo, hi) = parse_b_range(r.substr(0, c), r.substr(c + 1), "--range");
  }
  std::ostringstream s;
  // one comment line without commas (a csv reader that does not skip comments reads it as one field)
  s << "# diskcert table: resonance curve of region " << l << " (n = " << 2 * l - 1 << ") lambda = " << 2 * l - 1 << "/4; " << n
    << " values of b from " << lo << " to " << hi << " spaced logarithmically (printed to 6 digits: each row is exact at its printed b); "
    << "every _lo/_hi column pair is a rigorous enclosure (decimals rounded outward)\n";
  s << "b,a_lo,a_hi,abs_A_lo,abs_A_hi,lambda_lo,lambda_hi,delta_lo,delta_hi,rho_lo,rho_hi,abs_delta_minus_rho_lo,abs_delta_minus_rho_hi,verdict,arithmetic\n";
  const int threads = parse_threads(o);
  const double L = std::log(parse_decimal(lo, 0, 1e300, "--range")), H = std::log(parse_decimal(hi, 0, 1e300, "--range"));
  std::vector<std::string> rows(static_cast<size_t>(n));
  parallel_for(rows.size(), threads, [&](size_t i) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", std::exp(L + (H - L) * static_cast<double>(i) / (n - 1)));
    std::string r;
    try {
      r = row<idouble>(l, b, "double");
    } catch (const std::exception&) {
      r.clear();
    }
    if (r.empty() || r.find(",undecided,") != std::string::npos) {
      precision_guard g(128);
      r = row<imp>(l, b, "mpfr-128");
    }
    rows[i] = r;
  });
  for (const auto& r : rows) s << r;
  if (o.has("out")) {
    const std::string path = *o.get("out");
    write_output_file(path, s.str());
    out << "wrote " << n << " rows to " << path << "\n";
  } else {
    out << s.str();
  }
  return 0;
}

}  // namespace diskcert
