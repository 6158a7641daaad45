// diskcert bench error: error against run time along a precision ladder.
//
// For one point inside each published section of regions 1-3 (the same points as `bench`) and for
// each arithmetic of the ladder (double intervals, MPFR at 64 ... 1024 bits, the quadrature
// tolerance following the precision: 2^-(p-4) relative to the integrand):
//   * the radius of delta and rho at the point, and the median wall time of one evaluation;
//   * for each endpoint of the section, the narrowest certified bracket this arithmetic reaches
//     (refinement from a common starting bracket until a sign can no longer be decided), and the
//     median wall time of that refinement.
// The sizes are those of certified enclosures (rigorous); they are reported as log10 estimates;
// times are wall-clock medians, measured with --threads jobs running at once.
#include <atomic>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "certify/certify.hpp"
#include "roots/root_refine.hpp"
#include "cli/cli.hpp"
#include "util/progress.hpp"
#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "diskcert_version.hpp"
#include "records/provenance.hpp"
#include "report/svg_plot.hpp"
#include "util/parallel.hpp"
#include "util/output.hpp"

namespace diskcert {

namespace {

using clock_type = std::chrono::steady_clock;

// What a job of the ladder measures: the radii of delta and rho at the point, or one endpoint's bracket width.
enum class ladder_quantity { point, left_end, right_end };
const char* ladder_quantity_text(ladder_quantity q) { return q == ladder_quantity::point ? "point" : (q == ladder_quantity::left_end ? "left_end" : "right_end"); }

struct ladder_job {
  int region = 0;
  int bits = 53;  // 53: double intervals
  ladder_quantity quantity = ladder_quantity::point;
};

struct ladder_result {
  double median_s = 0;
  int runs = 0;
  double log2_size = 0;  // log2 of the radius (point) or width (endpoint): an estimate of a rigorous size
  std::string note;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class I>
std::pair<ladder_result, ladder_result> point_job(int l, const std::string& b_text, int runs) {
  std::vector<double> t;
  evaluation<I> ev = evaluate_resonant_text<I>(l, b_text, q_delta | q_rho);  // warm-up: Gauss-Legendre rules are computed once per thread
  for (int r = 0; r < runs; ++r) {
    const auto t0 = clock_type::now();
    ev = evaluate_resonant_text<I>(l, b_text, q_delta | q_rho);
    t.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
  }
  ladder_result d, rh;
  d.median_s = rh.median_s = median(t);
  d.runs = rh.runs = runs;
  d.log2_size = log2_radius(*ev.delta);
  rh.log2_size = log2_radius(*ev.rho);
  return {d, rh};
}

template <class I>
ladder_result endpoint_job(int l, curve_fn kind, const mp_real& lo, const mp_real& hi, int runs) {
  const I start(interval_traits<I>::from_mpfr(lo.get(), MPFR_RNDD), interval_traits<I>::from_mpfr(hi.get(), MPFR_RNDU));
  std::vector<double> t;
  root_result<I> r;
  const double unreachable = -static_cast<double>(interval_traits<I>::precision()) - 64;
  r = refine_root(curve_root_function<I>{l, kind}, start, unreachable, false);  // warm-up (rules, caches)
  for (int k = 0; k < runs; ++k) {
    const auto t0 = clock_type::now();
    r = refine_root(curve_root_function<I>{l, kind}, start, unreachable, false);
    t.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
  }
  ladder_result out;
  out.median_s = median(t);
  out.runs = runs;
  out.log2_size = std::log2(radius_upper(r.bracket)) + 1;  // width = 2 * radius
  out.note = root_status_text(r.status);
  return out;
}

using bench_point = std::pair<int, std::string>;  // region, b
using bracket_pair = std::array<std::pair<mp_real, mp_real>, 2>;  // left and right end

// The common starting brackets: the endpoints certified (existence, uniqueness) to width 1e-6.
std::vector<bracket_pair> starting_brackets(const std::vector<bench_point>& points, int threads) {
  const auto published = read_published(default_published_path());
  std::vector<bracket_pair> brackets(points.size());
  parallel_for(points.size(), threads, [&](size_t i) {
    certify_options c;
    c.region = points[i].first;
    c.whole_curve = false;
    c.published = published;
    c.width = 1e-6;
    const certify_result res = certify_region(c);
    int found = 0;
    for (const auto& r : res.roots) {
      if (!(r.exists && r.unique)) continue;
      if (r.kind == curve_fn::left) { brackets[i][0] = {r.lo, r.hi}; found |= 1; }
      if (r.kind == curve_fn::right) { brackets[i][1] = {r.lo, r.hi}; found |= 2; }
    }
    if (found != 3) throw std::runtime_error("bench error: the endpoints of region " + std::to_string(points[i].first) + " were not certified");
  });
  return brackets;
}

using job_results = std::vector<std::pair<std::string, ladder_result>>;

// One job of the ladder: the point's radii, or one endpoint's narrowest bracket.
job_results run_job(const ladder_job& job, const bench_point& point, const bracket_pair& brackets, int repeat) {
  const int runs = job.bits >= 512 ? std::max(1, repeat / 2) : repeat;
  if (job.quantity == ladder_quantity::point) {
    std::pair<ladder_result, ladder_result> r;
    if (job.bits == 53) r = point_job<idouble>(job.region, point.second, runs);
    else { precision_guard g(job.bits); r = point_job<imp>(job.region, point.second, runs); }
    return {{"delta", r.first}, {"rho", r.second}};
  }
  const int side = job.quantity == ladder_quantity::left_end ? 0 : 1;
  const curve_fn kind = side == 0 ? curve_fn::left : curve_fn::right;
  const auto& [lo, hi] = brackets[static_cast<size_t>(side)];
  const int eruns = std::max(1, runs / 2);
  ladder_result r;
  if (job.bits == 53) r = endpoint_job<idouble>(job.region, kind, lo, hi, eruns);
  else { precision_guard g(job.bits); r = endpoint_job<imp>(job.region, kind, lo, hi, eruns); }
  return {{ladder_quantity_text(job.quantity), r}};
}

// The CSV, the text table and the plot's series of the results.
struct rendered_ladder {
  std::ostringstream csv, txt;
  std::vector<svg_series> series;
};

void render_results(const std::vector<bench_point>& points, const std::vector<ladder_job>& jobs, const std::vector<job_results>& results,
                    rendered_ladder& out) {
  out.csv << "# diskcert bench error: size = radius (delta, rho at the point b) or certified bracket width (endpoints); "
             "log10_size is its log10 rounded to 2 decimals (an estimate of that rigorous size, for plotting); median wall time in seconds\n";
  out.csv << "region,b,quantity,arithmetic,precision_bits,median_seconds,runs,log10_size\n";
  out.txt << "region  b      quantity    arithmetic  median_ms   size (radius or width; estimate of log10, 1 decimal)\n";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
  const std::vector<std::pair<std::string, std::string>> styles = {{"delta", ""}, {"rho", "6,3"}, {"left_end", "2,3"}, {"right_end", "8,3,2,3"}};
  for (size_t pi = 0; pi < points.size(); ++pi)
    for (const auto& [q, dash] : styles)
      out.series.push_back({"region " + std::to_string(points[pi].first) + " " + q, colours[pi], dash, true, {}});
  for (size_t j = 0; j < jobs.size(); ++j) {
    const ladder_job& job = jobs[j];
    const size_t pi = static_cast<size_t>(job.region - 1);
    const std::string arith = job.bits == 53 ? "double" : "mpfr-" + std::to_string(job.bits);
    for (const auto& [q, r] : results[j]) {
      const double l10 = r.log2_size * std::log10(2.0);
      char line[256];
      std::snprintf(line, sizeof line, "%d,%s,%s,%s,%d,%.6g,%d,%.2f\n", job.region, points[pi].second.c_str(), q.c_str(), arith.c_str(),
                    job.bits, r.median_s, r.runs, l10);
      out.csv << line;
      std::snprintf(line, sizeof line, "%-7d %-6s %-11s %-11s %9.3f   1e%.1f  %s\n", job.region, points[pi].second.c_str(), q.c_str(), arith.c_str(),
                    r.median_s * 1e3, l10, r.note.c_str());
      out.txt << line;
      for (size_t s = 0; s < styles.size(); ++s)
        if (styles[s].first == q) out.series[pi * styles.size() + s].points.push_back({std::log10(r.median_s), l10});
    }
  }
}

}  // namespace

int bench_error(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"out", true}, {"repeat", true}, {"threads", true}, {"max-bits", true}});
  const std::string dir = o.get("out").value_or("reports/bench");
  prepare_output_dir(dir);  // before the work
  const int repeat = static_cast<int>(parse_integer(o.get("repeat").value_or("5"), 1, 1000, "--repeat"));
  const int threads = parse_threads(o);
  const long max_bits = parse_integer(o.get("max-bits").value_or("1024"), 53, 4096, "--max-bits");
  std::vector<int> ladder = {53};
  for (int b : {64, 128, 256, 512, 1024, 2048, 4096})
    if (b <= max_bits) ladder.push_back(b);
  const std::vector<bench_point> points = {{1, "1.22"}, {2, "0.626"}, {3, "0.42"}};
  const auto t_all = clock_type::now();
  const std::vector<bracket_pair> brackets = starting_brackets(points, threads);
  std::vector<ladder_job> jobs;
  for (const auto& [l, b] : points)
    for (int bits : ladder)
      for (ladder_quantity q : {ladder_quantity::point, ladder_quantity::left_end, ladder_quantity::right_end}) jobs.push_back({l, bits, q});
  std::vector<job_results> results(jobs.size());
  progress_line progress("diskcert bench error");
  std::atomic<int> done{0};
  parallel_for(jobs.size(), threads, [&](size_t j) {
    progress(std::to_string(done++) + "/" + std::to_string(jobs.size()) + " jobs done");
    const size_t pi = static_cast<size_t>(jobs[j].region - 1);
    results[j] = run_job(jobs[j], points[pi], brackets[pi], repeat);
  });
  progress.clear();
  rendered_ladder r;
  r.txt << "diskcert bench error: precision ladder, " << threads << " concurrent jobs, medians of up to " << repeat << " runs\n";
  render_results(points, jobs, results, r);
  svg_axes ax;
  ax.title = "diskcert: certified size against wall time (double, MPFR 64 ... " + std::to_string(ladder.back()) + " bits)";
  ax.subtitle = std::string("diskcert ") + DISKCERT_VERSION + " (" + DISKCERT_GIT_COMMIT + ", " + DISKCERT_GIT_TREE + "), bench error, " + run_brief();
  ax.x_label = "median wall time per evaluation or endpoint refinement [s]";
  ax.y_label = "radius of delta, rho / width of the endpoint bracket";
  ax.x_log10 = ax.y_log10 = true;
  fit_axes(ax, r.series);
  write_output_file(dir + "/error_vs_time.csv", r.csv.str());
  write_output_file(dir + "/error_vs_time.svg", render_line_plot(ax, r.series));
  const double total = std::chrono::duration<double>(clock_type::now() - t_all).count();
  r.txt << "wrote " << dir << "/error_vs_time.csv and " << dir << "/error_vs_time.svg (" << total << " s)\n";
  out << r.txt.str();
  return 0;
}

}  // namespace diskcert
