// diskcert bench extremes: the extreme and stiff cases as a table (Markdown and
// CSV): b -> 0, b -> infinity, high regions, the borders of the stability regions.  Each point is
// evaluated in double intervals and, while the relative radius of delta or rho exceeds 1e-10 and
// the cap (512 bits) is not reached, again in MPFR intervals at 128, 256, 512 bits.  Enclosures
// are printed rounded outward; the arithmetic that met the target is named.  A second table: the map
// route's enclosures over thick b-boxes at large b (what `certify` uses above b = 20).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "map/map_route.hpp"
#include "model/evaluate.hpp"
#include "report/svg_plot.hpp"
#include "util/parallel.hpp"
#include "util/output.hpp"
#include "report/report_index.hpp"

namespace diskcert {

namespace {

struct extreme_case {
  std::string family, region, a, b;  // region empty for a point given by (a, b)
  bool small_b = false;  // the b -> 0 family: delta (ab)^2 is reported too (its limit as b -> 0)
};

struct extreme_row {
  std::string arithmetic, delta, rho, rel_delta, rel_rho, verdict, extra;
  double seconds = 0;
};

template <class I>
bool fill_row(const extreme_case& c, extreme_row& row) {
  const auto t0 = std::chrono::steady_clock::now();
  const I b = parse_interval<I>(c.b);
  const evaluation<I> ev = c.region.empty() ? evaluate_point<I>(parse_interval<I>(c.a), b, q_all)
                                            : evaluate_resonant_text<I>(std::stoi(c.region), c.b, q_all);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.verdict = stability_text(ev.verdict);
  row.arithmetic = interval_traits<I>::precision() == 53 ? "double" : "mpfr-" + std::to_string(interval_traits<I>::precision());
  bool tight = true;
  const auto rel = [&](const std::optional<I>& x, std::string& text, std::string& r) {
    if (!x) { text = "-"; r = "-"; return; }
    text = "[" + format_lower(*x, 8) + ", " + format_upper(*x, 8) + "]";
    const double l2 = log2_radius(*x) - log2_magnitude(*x);
    char buf[32];
    std::snprintf(buf, sizeof buf, "1e%.1f", l2 * std::log10(2.0));
    r = buf;
    tight = tight && l2 * std::log10(2.0) <= -10;
  };
  rel(ev.delta, row.delta, row.rel_delta);
  rel(ev.rho, row.rho, row.rel_rho);
  if (c.small_b && ev.delta && ev.a) {
    const I x = *ev.delta * sq(*ev.a * b);
    row.extra = "delta (ab)^2 in [" + format_lower(x, 10) + ", " + format_upper(x, 10) + "]";
  }
  if (!ev.delta) tight = true;  // nothing to refine (|A| >= 1 decided)
  return tight && ev.verdict != stability::undecided;
}

// Thick b-boxes at large b by the map route (the boxes `certify` decides above b = 20): the relative
// radius of delta and rho over [b, b (1 + w)], in double intervals, and the time of one box.
std::string thick_box_table(int threads) {
  struct box_case { int l; double b, w; };
  std::vector<box_case> cases;
  for (int l = 1; l <= 3; ++l)
    for (double b : {1e2, 1e4, 1e6, 1e8})
      for (double w : {1e-3, 1e-2}) cases.push_back({l, b, w});
  std::vector<std::string> rows(cases.size());
  parallel_for(cases.size(), threads, [&](size_t i) {
    const box_case& c = cases[i];
    const idouble B(c.b, mid_estimate(idouble(c.b) * idouble(1 + c.w)));
    char line[320];
    try {
      const auto t0 = std::chrono::steady_clock::now();
      const curve_values<idouble> v = map_curve_point<idouble>(c.l, B);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto rel = [&](const idouble& x) { return (log2_radius(x) - log2_magnitude(v.delta)) * std::log10(2.0); };
      std::snprintf(line, sizeof line, "| %d | %g | %g | 1e%.1f | 1e%.1f | %s | %.4f |\n", c.l, c.b, c.w, rel(v.delta), rel(v.rho),
                    certainly_positive(v.g[1]) ? "yes" : "no", sec);
    } catch (const std::exception& e) {
      std::snprintf(line, sizeof line, "| %d | %g | %g | - | - | failed: %s | - |\n", c.l, c.b, c.w, md_cell(e.what()).c_str());
    }
    rows[i] = line;
  });
  std::string md = "\n## Thick b-boxes at large b (map route, double intervals)\n\n"
                   "Over the box [b, b (1 + w)] of the resonance curve: relative radii of delta and rho (relative to delta; estimates, log10 to "
                   "1 decimal), whether delta - rho > 0 is certified on the whole box, and the time of the box (s).\n\n"
                   "| region | b | w | delta rel. radius | rho rel. radius | delta - rho > 0 | s |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) md += r;
  return md;
}

}  // namespace

int bench_extremes(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"out", true}, {"threads", true}});
  const std::string dir = o.get("out").value_or("reports/bench");
  prepare_output_dir(dir);  // before the work
  const int threads = parse_threads(o);
  std::vector<extreme_case> cases;
  for (const char* b : {"1e-2", "1e-4", "1e-6", "1e-8"})
    for (const char* l : {"1", "2", "3"}) cases.push_back({"b -> 0", l, "", b, true});
  for (const char* b : {"10", "100", "1000", "1e4", "1e5", "1e6"})
    for (const char* l : {"1", "2", "3"}) cases.push_back({"b -> infinity", l, "", b});
  for (const char* l : {"10", "20", "50"})
    for (const char* b : {"0.1", "1"}) cases.push_back({"high region", l, "", b});
  for (const auto& [a, b] : std::vector<std::pair<const char*, const char*>>{
           {"1", "1.5574077"}, {"1", "1.56"}, {"2", "0.22837"}, {"1.5707953", "1"}, {"1.5707953", "0.01"}, {"3.1415916", "0.5"}})
    cases.push_back({"border (off the curve)", "", a, b});
  std::vector<extreme_row> rows(cases.size());
  parallel_for(cases.size(), threads, [&](size_t i) {
    extreme_row r;
    bool done = false;
    try { done = fill_row<idouble>(cases[i], r); } catch (const std::exception& e) { r.verdict = std::string("failed: ") + e.what(); }
    for (int bits : {128, 256, 512}) {
      if (done) break;
      precision_guard g(bits);
      try { done = fill_row<imp>(cases[i], r); } catch (const std::exception& e) { r.verdict = std::string("failed: ") + e.what(); }
    }
    rows[i] = r;
  });
  std::ostringstream md, csv;
  md << "Enclosures rounded outward (rigorous); relative radii are estimates (log10 to 1 decimal); s is the time of the arithmetic shown.\n\n";
  md << "| case | region | a | b | arithmetic | delta | rel. radius (est.) | rho | rel. radius (est.) | verdict | s (this arithmetic) | note |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "case,region,a,b,arithmetic,delta_lo_hi,delta_relative_radius,rho_lo_hi,rho_relative_radius,verdict,seconds,note\n";
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const auto& r = rows[i];
    char s[32];
    std::snprintf(s, sizeof s, "%.3f", r.seconds);
    md << "| " << md_cell(c.family) << " | " << (c.region.empty() ? "-" : c.region) << " | " << (c.a.empty() ? "on the curve" : c.a) << " | " << c.b
       << " | " << r.arithmetic << " | " << md_cell(r.delta) << " | " << r.rel_delta << " | " << md_cell(r.rho) << " | " << r.rel_rho << " | " << r.verdict
       << " | " << s << " | " << md_cell(r.extra) << " |\n";
    csv << "\"" << c.family << "\"," << c.region << "," << c.a << "," << c.b << "," << r.arithmetic << ",\"" << r.delta << "\"," << r.rel_delta
        << ",\"" << r.rho << "\"," << r.rel_rho << "," << r.verdict << "," << s << ",\"" << r.extra << "\"\n";
  }
  md << thick_box_table(threads);
  write_output_file(dir + "/extremes.md", md.str());
  write_output_file(dir + "/extremes.csv", csv.str());
  out << md.str() << "wrote " << dir << "/extremes.md and " << dir << "/extremes.csv\n";
  return 0;
}

}  // namespace diskcert
