// Box chains of Fig. 3 (see trace.hpp).
#include "diagram/trace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "interval/decimal.hpp"
#include "interval/interval.hpp"
#include "interval/sign.hpp"
#include "model/delta_slope.hpp"
#include "model/evaluate.hpp"
#include "model/first_approximation.hpp"
#include "model/resonance.hpp"

namespace diskcert {

namespace {
using I = idouble;

double elapsed(std::chrono::steady_clock::time_point t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

std::string num(double x) {  // a position, for the notes (6 digits, an estimate)
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// A box's b-range for the notes: 6 digits, rounded outward.
std::string b_range(double lo, double hi) { return "[" + format_lower(I(lo), 6) + ", " + format_upper(I(hi), 6) + "]"; }


// Chain of an increasing explicit curve b = f(a) on [a0, a1]: on a cell [lo, hi] the graph lies in
// [lower f([lo]), upper f([hi])] (f increasing); cells split until the b-extent is at most
// b_max / 400, stopped once the curve is certainly above b_max.  The three curves are increasing
// for every a > 0 inside their strips: (tan a / a)' = (a - sin a cos a)/(a cos a)^2,
// (-cot a / a)' = (a + sin a cos a)/(a sin a)^2, (-cot 2a / a)' = (2a + sin 2a cos 2a)/(a sin 2a)^2,
// and the numerators are positive because |sin x cos x| = |sin 2x|/2 < x for x > 0.
traced_curve trace_explicit(const std::function<I(const I&)>& f, double a0, double a1, double b_max) {
  traced_curve c;
  const auto t0 = std::chrono::steady_clock::now();
  const double tol = b_max / 400;
  const int n0 = 64;
  std::vector<double> grid(n0 + 1);
  for (int i = 0; i <= n0; ++i) grid[i] = a0 + (a1 - a0) * i / n0;
  bool above = false;
  const std::function<void(double, double, int)> cell = [&](double lo, double hi, int depth) {
    if (above) return;
    const I B(f(I(lo)).lower(), f(I(hi)).upper());
    c.evaluations += 2;
    if (certainly_above(B, b_max)) { above = true; return; }
    if (B.upper() - B.lower() > tol && depth < 30) {
      const double mid = lo + (hi - lo) / 2;
      cell(lo, mid, depth + 1);
      cell(mid, hi, depth + 1);
      return;
    }
    c.boxes.push_back({lo, hi, B.lower(), B.upper()});
  };
  for (int i = 0; i < n0 && !above; ++i) cell(grid[i], grid[i + 1], 0);
  c.start_note = "from a = " + num(a0);
  c.end_note = above ? "leaves the range b <= " + num(b_max) + " at a = " + num(c.boxes.empty() ? a0 : c.boxes.back().a_hi)
                     : "to a = " + num(a1);
  c.seconds = elapsed(t0);
  return c;
}

// The chain of an explicit curve (border or resonance) of region l, on the tracer's a-range.
traced_curve trace_explicit_kind(chain_kind k, int l, double b_max) {
  const auto [lo, hi] = explicit_domain(k, l);
  traced_curve c = trace_explicit(explicit_curve(k, l), lo, hi, b_max);
  c.kind = chain_kind_text(k);
  c.region = l;
  c.guarantee = chain_guarantee_text(k, l);
  return c;
}
}  // namespace

traced_curve trace_border(int l, double b_max) { return trace_explicit_kind(chain_kind::border, l, b_max); }
traced_curve trace_resonance(int l, double b_max) { return trace_explicit_kind(chain_kind::resonance, l, b_max); }

namespace {

// The delta = 0 chain of one region, in named steps: estimates of the zero on a grid of verticals,
// certification cell by cell (chain_box_holds), the chain assembled from the certified cells.
struct delta_zero_tracer {
  int l;
  double b_max;
  const progress_fn& progress;
  traced_curve& c;

  // the certified sign of delta at a point: +1, -1, or 0 (not decided / not computable)
  int sign(double a, double b) {
    ++c.evaluations;
    try {
      const evaluation<I> ev = evaluate_point(I(a), I(b), q_delta);
      if (!ev.delta) return 0;
      return certain_sign(*ev.delta);
    } catch (const std::exception&) {
      return 0;
    }
  }
  // an estimate of the b of delta = 0 above a (bisection on certified signs), or NaN
  double beta(double a) {
    const double border = mid_estimate(region_border_b(l, I(a)));
    double lo = 1e-3, hi = NAN;
    for (double f : {1e-3, 1e-2, 5e-2}) {  // just below the border delta may not be enclosed (kappa -> 0)
      const double top = std::min(b_max, border * (1 - f));
      if (top > lo && sign(a, top) == 1) { hi = top; break; }
    }
    if (std::isnan(hi) || sign(a, lo) != -1) return NAN;
    for (int it = 0; it < 40 && hi - lo > 1e-7; ++it) {
      const double m = lo + (hi - lo) / 2;
      const int s = sign(a, m);
      if (s == 0) break;
      (s < 0 ? lo : hi) = m;
    }
    return lo + (hi - lo) / 2;
  }
  // certifies the cell [lo, hi] with zero estimates blo, bhi into `out`, bisecting up to depth 6
  bool cell(double lo, double hi, double blo, double bhi, int depth, std::vector<curve_box>& out) {
    const double m = 0.5 * std::fabs(bhi - blo) + 3e-3 * (1 + std::max(blo, bhi));
    const curve_box box{lo, hi, std::min(blo, bhi) - m, std::max(blo, bhi) + m};
    c.evaluations += 4;
    if (chain_box_holds(chain_kind::delta_zero, l, box)) {
      out.push_back(box);
      return true;
    }
    if (depth >= 6) return false;
    const double mid = lo + (hi - lo) / 2, bm = beta(mid);
    if (std::isnan(bm)) return false;
    return cell(lo, mid, blo, bm, depth + 1, out) && cell(mid, hi, bm, bhi, depth + 1, out);
  }
  void say(const std::string& what, int i, int n) {
    if (progress) progress("region " + std::to_string(l) + ": delta = 0, " + what + " " + std::to_string(i) + "/" + std::to_string(n));
  }
  // the certified cells, each kept whole or not at all; gaps counted between the first and last
  void assemble(const std::vector<std::vector<curve_box>>& cell_boxes, const std::vector<char>& ok) {
    const long n0 = static_cast<long>(ok.size());
    const long first = std::find(ok.begin(), ok.end(), 1) - ok.begin();
    const long last = n0 - 1 - (std::find(ok.rbegin(), ok.rend(), 1) - ok.rbegin());
    for (long i = first; i <= last && first < n0; ++i) {
      if (!ok[i]) {
        if (i == first || ok[i - 1]) ++c.gaps;
        continue;
      }
      c.boxes.insert(c.boxes.end(), cell_boxes[i].begin(), cell_boxes[i].end());
    }
  }
  void notes(double s_hi) {
    if (c.boxes.empty()) {
      c.start_note = "no certified box: no sign change of delta found in this region below b = " + num(b_max);
      return;
    }
    const auto& f = c.boxes.front();
    const auto& b = c.boxes.back();
    const double border_at = mid_estimate(region_border_b(l, I(f.a_lo)));
    c.start_note = "starts at a = " + num(f.a_lo) + ", b in " + b_range(f.b_lo, f.b_hi) + "; the border |A| = 1 is at b = " + num(border_at) +
                   " there (estimate): nearer to it the normal form (kappa -> 0) is not enclosed at these cell sizes";
    c.end_note = "ends at a = " + num(b.a_hi) + " (the strip ends at a = " + num(s_hi) + "), b in " + b_range(b.b_lo, b.b_hi);
    if (c.gaps) c.end_note += "; " + std::to_string(c.gaps) + " gap(s) inside the chain: cells that could not be certified";
  }
};

}  // namespace

traced_curve trace_delta_zero(int l, double b_max, const progress_fn& progress, int cells) {
  traced_curve c;
  c.kind = chain_kind_text(chain_kind::delta_zero);
  c.region = l;
  c.guarantee = chain_guarantee_text(chain_kind::delta_zero, l);
  const auto t0 = std::chrono::steady_clock::now();
  const auto [s_lo, s_hi] = strip_inner(l);
  const double margin = (s_hi - s_lo) * 1e-3;
  const double a0 = s_lo + margin, a1 = s_hi - margin;
  delta_zero_tracer t{l, b_max, progress, c};
  const int n0 = cells;
  std::vector<double> grid(n0 + 1), est(n0 + 1);
  for (int i = 0; i <= n0; ++i) {
    grid[i] = a0 + (a1 - a0) * i / n0;
    est[i] = t.beta(grid[i]);
    t.say("locating", i + 1, n0 + 1);
  }
  std::vector<std::vector<curve_box>> cell_boxes(n0);
  std::vector<char> ok(n0, 0);
  for (int i = 0; i < n0; ++i) {
    t.say("certifying cell", i + 1, n0);
    if (!std::isnan(est[i]) && !std::isnan(est[i + 1])) ok[i] = t.cell(grid[i], grid[i + 1], est[i], est[i + 1], 0, cell_boxes[i]);
  }
  t.assemble(cell_boxes, ok);
  t.notes(s_hi);
  c.seconds = elapsed(t0);
  return c;
}

}  // namespace diskcert
