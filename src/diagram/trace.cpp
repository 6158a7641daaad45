// Box chains of Fig. 3 (see trace.hpp).
#include "diagram/trace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "interval/decimal.hpp"
#include "interval/interval.hpp"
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
    if (B.lower() > b_max) { above = true; return; }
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
// The ends (doubles, rounded inward) of the open strip (l-1) pi/2 < a < l pi/2.
std::pair<double, double> strip_inner(int l) {
  const I lo = I(l - 1) * constant_pi<I>() / I(2), hi = I(l) * constant_pi<I>() / I(2);
  return {std::nextafter(lo.upper(), INFINITY), std::nextafter(hi.lower(), 0.0)};
}

}  // namespace

traced_curve trace_border(int l, double b_max) {
  const auto [lo, hi] = strip_inner(l);
  // region 1: tan a / a -> 1 as a -> 0, the cell at 0 is left out (a = 0 is not in the strip)
  traced_curve c = trace_explicit([l](const I& a) { return region_border_b(l, a); }, l == 1 ? 1e-3 : lo, hi, b_max);
  c.kind = "border";
  c.region = l;
  c.guarantee = std::string("the graph of b = ") + (l % 2 ? "tan a / a" : "-cot a / a") + " (|A| = 1, (5.4)) over each a-cell lies in its box";
  return c;
}

traced_curve trace_resonance(int l, double b_max) {
  const auto [lo, hi] = strip_inner(l);
  const double left = (I(2 * l - 1) * constant_pi<I>() / I(4)).upper();  // (l-1) pi/2 + pi/4
  traced_curve c = trace_explicit(resonance_curve_b<I>, std::nextafter(left, INFINITY), hi, b_max);
  c.kind = "resonance";
  c.region = l;
  c.guarantee = "the graph of b = -cot 2a / a (A = 0, 4 lambda = " + std::to_string(2 * l - 1) + ") over each a-cell lies in its box";
  return c;
}

traced_curve trace_delta_zero(int l, double b_max, const progress_fn& progress, int cells) {
  traced_curve c;
  c.kind = "delta_zero";
  c.region = l;
  c.guarantee = "delta < 0 on the whole bottom edge and delta > 0 on the whole top edge of each box (double intervals, thick edges): "
                "every vertical line of the box meets delta = 0";
  const auto t0 = std::chrono::steady_clock::now();
  const auto [s_lo, s_hi] = strip_inner(l);
  const double margin = (s_hi - s_lo) * 1e-3;
  const double a0 = s_lo + margin, a1 = s_hi - margin;
  // sign of delta at a point or on a box: +1, -1, or 0 (not decided / not computable)
  const auto sign = [&](const I& a, const I& b) {
    ++c.evaluations;
    try {
      const evaluation<I> ev = evaluate_point(a, b, q_delta);
      if (!ev.delta) return 0;
      return ev.delta->lower() > 0 ? 1 : ev.delta->upper() < 0 ? -1 : 0;
    } catch (const std::exception&) {
      return 0;
    }
  };
  // the sign of delta on a thick a-edge at height b: the centred form in a (model/delta_slope.hpp)
  const auto edge_sign = [&](double lo, double hi, double b) {
    c.evaluations += 2;
    try {
      const I d = delta_on_a_box(I(lo, hi), I(b));
      return d.lower() > 0 ? 1 : d.upper() < 0 ? -1 : 0;
    } catch (const std::exception&) {
      return 0;
    }
  };
  // an estimate of the b of delta = 0 above a (bisection on certified signs), or NaN
  const auto beta = [&](double a) -> double {
    const double border = mid_estimate(region_border_b(l, I(a)));
    double lo = 1e-3, hi = NAN;
    for (double f : {1e-3, 1e-2, 5e-2}) {  // just below the border delta may not be enclosed (kappa -> 0)
      const double top = std::min(b_max, border * (1 - f));
      if (top > lo && sign(I(a), I(top)) == 1) { hi = top; break; }
    }
    if (std::isnan(hi) || sign(I(a), I(lo)) != -1) return NAN;
    for (int it = 0; it < 40 && hi - lo > 1e-7; ++it) {
      const double m = lo + (hi - lo) / 2;
      const int s = sign(I(a), I(m));
      if (s == 0) break;
      (s < 0 ? lo : hi) = m;
    }
    return lo + (hi - lo) / 2;
  };
  const int n0 = cells;
  std::vector<double> grid(n0 + 1), est(n0 + 1);
  for (int i = 0; i <= n0; ++i) {
    grid[i] = a0 + (a1 - a0) * i / n0;
    est[i] = beta(grid[i]);
    if (progress) progress("region " + std::to_string(l) + ": delta = 0, locating " + std::to_string(i + 1) + "/" + std::to_string(n0 + 1));
  }
  // certify cell [lo, hi] with estimates blo, bhi into `out`; bisect up to depth 6
  const std::function<bool(double, double, double, double, int, std::vector<curve_box>&)> cell =
      [&](double lo, double hi, double blo, double bhi, int depth, std::vector<curve_box>& out) -> bool {
    const double m = 0.5 * std::fabs(bhi - blo) + 3e-3 * (1 + std::max(blo, bhi));
    const double bot = std::min(blo, bhi) - m, top = std::max(blo, bhi) + m;
    if (bot > 0 && edge_sign(lo, hi, bot) == -1 && edge_sign(lo, hi, top) == 1) {
      out.push_back({lo, hi, bot, top});
      return true;
    }
    if (depth >= 6) return false;
    const double mid = lo + (hi - lo) / 2, bm = beta(mid);
    if (std::isnan(bm)) return false;
    return cell(lo, mid, blo, bm, depth + 1, out) && cell(mid, hi, bm, bhi, depth + 1, out);
  };
  std::vector<std::vector<curve_box>> cell_boxes(n0);
  std::vector<char> ok(n0, 0);
  for (int i = 0; i < n0; ++i) {
    if (progress) progress("region " + std::to_string(l) + ": delta = 0, certifying cell " + std::to_string(i + 1) + "/" + std::to_string(n0));
    if (std::isnan(est[i]) || std::isnan(est[i + 1])) continue;
    ok[i] = cell(grid[i], grid[i + 1], est[i], est[i + 1], 0, cell_boxes[i]);  // a cell is kept whole or not at all
  }
  const auto first = std::find(ok.begin(), ok.end(), 1) - ok.begin();
  const auto last = n0 - 1 - (std::find(ok.rbegin(), ok.rend(), 1) - ok.rbegin());
  for (auto i = first; i <= last && first < n0; ++i) {
    if (!ok[i]) {
      if (i == first || ok[i - 1]) ++c.gaps;
      continue;
    }
    c.boxes.insert(c.boxes.end(), cell_boxes[i].begin(), cell_boxes[i].end());
  }
  if (!c.boxes.empty()) {
    const auto& f = c.boxes.front();
    const auto& b = c.boxes.back();
    const double border_at = mid_estimate(region_border_b(l, I(f.a_lo)));
    c.start_note = "starts at a = " + num(f.a_lo) + ", b in " + b_range(f.b_lo, f.b_hi) + "; the border |A| = 1 is at b = " + num(border_at) +
                   " there (estimate): nearer to it the normal form (kappa -> 0) is not enclosed at these cell sizes";
    c.end_note = "ends at a = " + num(b.a_hi) + " (the strip ends at a = " + num(s_hi) + "), b in " + b_range(b.b_lo, b.b_hi);
    if (c.gaps) c.end_note += "; " + std::to_string(c.gaps) + " gap(s) inside the chain: cells that could not be certified";
  } else {
    c.start_note = "no certified box: no sign change of delta found in this region below b = " + num(b_max);
  }
  c.seconds = elapsed(t0);
  return c;
}

}  // namespace diskcert
