// diskcert bench: wall time of one (delta, rho) evaluation on the resonance curves.
// Prints medians over repeated runs (the machines are shared and noisy) and the radius
// reached, for double intervals and MPFR intervals at 128 and 256 bits.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <type_traits>

#include "certify/certify.hpp"
#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "map/map_route.hpp"
#include "model/evaluate.hpp"
#include "records/evaluation_record.hpp"

namespace diskcert {

namespace {

struct bench_row {
  eval_route route;
  std::string arithmetic;
  int region;
  double median_ms, min_ms, radius_delta, radius_rho;
  int evaluations;
  bool double_intervals;  // the row of double intervals (the ratios' base)
};

template <class I>
bench_row bench_one(const std::string& name, int l, const std::string& b_text, int repeat) {
  std::vector<double> ms;
  evaluation<I> ev;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    ev = evaluate_resonant_text<I>(l, b_text, q_delta | q_rho);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {eval_route::paper, name, l, ms[ms.size() / 2], ms.front(), radius_upper(*ev.delta), radius_upper(*ev.rho), ev.quad.evaluations, std::is_same_v<I, idouble>};
}

// The map route at the same point: a enclosed once (resonance.hpp), then the impact map's jets and
// normal form timed.
template <class I>
bench_row bench_one_map(const std::string& name, int l, const std::string& b_text, int repeat) {
  const evaluation<I> where = evaluate_resonant_text<I>(l, b_text, q_a);
  std::vector<double> ms;
  map_evaluation<I> m;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    m = evaluate_map<I>(*where.a, *where.b, l, true, 3);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {eval_route::map, name, l, ms[ms.size() / 2], ms.front(), radius_upper(*m.ev.delta), radius_upper(*m.ev.rho), 0, std::is_same_v<I, idouble>};
}

}  // namespace

// diskcert bench certify: wall time to certify the six published endpoints of regions 1-3
// (endpoints-only mode, width 1e-30, existence and uniqueness), one thread, median of runs.
int bench_certify(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"repeat", true}});
  const int repeat = static_cast<int>(parse_integer(o.get("repeat").value_or("3"), 1, 1000, "--repeat"));
  const auto published = read_published(default_published_path());
  std::ostringstream s;
  s << "diskcert bench certify: the six published endpoints of regions 1-3, width <= 1e-30, existence and uniqueness, one thread, "
    << repeat << " runs\n";
  s << "region  median_s   min_s  endpoints_certified  refinement_steps\n";
  double total = 0;
  for (int l = 1; l <= 3; ++l) {
    std::vector<double> t;
    int certified = 0, steps = 0;
    for (int r = 0; r < repeat; ++r) {
      certify_options c;
      c.region = l;
      c.whole_curve = false;
      c.published = published;
      const auto t0 = std::chrono::steady_clock::now();
      const certify_result res = certify_region(c);
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      certified = 0;
      steps = 0;
      for (const auto& root : res.roots) { certified += root.exists && root.unique; steps += root.steps; }
    }
    std::sort(t.begin(), t.end());
    total += t[t.size() / 2];
    char line[160];
    std::snprintf(line, sizeof line, "%-7d %8.3f %7.3f %20d %17d\n", l, t[t.size() / 2], t.front(), certified, steps);
    s << line;
  }
  char line[120];
  std::snprintf(line, sizeof line, "total (sum of medians): %.3f s (target: 0.3 s)\n", total);
  s << line;
  out << s.str();
  return 0;
}

// --arith: both arithmetics, or one.
enum class bench_arith { all, double_only, mpfr_only };
const char* bench_arith_text(bench_arith a) { return a == bench_arith::all ? "all" : (a == bench_arith::double_only ? "double" : "mpfr"); }

int cmd_bench(const std::vector<std::string>& args, std::ostream& out) {
  if (!args.empty() && args[0] == "extremes") return bench_extremes(std::vector<std::string>(args.begin() + 1, args.end()), out);
  if (!args.empty() && args[0] == "error") return bench_error(std::vector<std::string>(args.begin() + 1, args.end()), out);
  if (!args.empty() && args[0] == "certify") return bench_certify(std::vector<std::string>(args.begin() + 1, args.end()), out);
  const option_map o(args, {{"repeat", true}, {"arith", true}});
  const int repeat = static_cast<int>(parse_integer(o.get("repeat").value_or("21"), 1, 100000, "--repeat"));
  const bench_arith arith = choice_option(o, "arith", std::array{bench_arith::all, bench_arith::double_only, bench_arith::mpfr_only}, bench_arith_text, bench_arith::all);
  // One point inside each published section (the paper's midpoints, as decimals).
  const std::vector<std::pair<int, std::string>> points = {{1, "1.22"}, {2, "0.626"}, {3, "0.42"}};
  std::vector<bench_row> rows;
  for (const auto& [l, b] : points) {
    if (arith != bench_arith::mpfr_only) {
      rows.push_back(bench_one<idouble>("double", l, b, repeat));
      rows.push_back(bench_one_map<idouble>("double", l, b, repeat));
    }
    if (arith != bench_arith::double_only) for (int bits : {128, 256}) {
      precision_guard g(bits);
      rows.push_back(bench_one<imp>("mpfr-" + std::to_string(bits), l, b, repeat));
      rows.push_back(bench_one_map<imp>("mpfr-" + std::to_string(bits), l, b, repeat));
    }
  }
  std::ostringstream s;
  s << "diskcert bench: one evaluation of (delta, rho) on the resonance curve, " << repeat << " runs each, one thread\n";
  s << "route: paper = reduction (4.5)-(4.7) and validated quadrature; map = the impact map's degree-3 jets and normal form\n";
  s << "region  b      route  arithmetic   median_ms   min_ms  node_evals  radius(delta)  radius(rho)  ratio_to_double  map/paper\n";
  double base = 0, paper = 0;
  for (const auto& r : rows) {
    if (r.double_intervals && r.route == eval_route::paper) base = r.median_ms;
    if (r.route == eval_route::paper) paper = r.median_ms;
    char ratio[32] = "";
    if (r.route == eval_route::map && paper > 0) std::snprintf(ratio, sizeof ratio, "%.3f", r.median_ms / paper);
    char line[256];
    std::snprintf(line, sizeof line, "%-7d %-6s %-6s %-12s %9.3f %8.3f %11d %14.3e %12.3e %16.1f %10s\n", r.region,
                  points[static_cast<size_t>(r.region - 1)].second.c_str(), eval_route_text(r.route), r.arithmetic.c_str(), r.median_ms, r.min_ms,
                  r.evaluations, r.radius_delta, r.radius_rho, base > 0 ? r.median_ms / base : 0.0, ratio);
    s << line;
  }
  out << s.str();
  return 0;
}

}  // namespace diskcert
