#pragma once
// Two-dimensional branch and bound over a parameter rectangle, generic over the function it works
// on (in the manner of arb_calc, in two variables): it covers the rectangle R = [a0, a1] x [b0, b1]
// (exact double ends) by boxes, each proved to be one of
//   outside    : the box lies outside the set S = {|A| <= 1 - eta} (|A| > 1 - eta certified on it);
//   stable     : the box lies in S, A = 0 does not meet it, and delta != 0 on the whole box (its
//                enclosure `value` excludes 0: by the mean value form, or, where d delta/db != 0 on the
//                box, by the hull of the enclosures on its bottom and top edges: delta is monotone on
//                each vertical line, so it lies between its values on the two edges);
//   resonance  : the box lies in S, A = 0 may meet it, and delta != 0 on the whole box (its points off
//                A = 0 are stable by (6.8), those on it are decided by the resonance curve's certificate);
//   zero_curve : the box lies in S, d delta / db != 0 on the whole box and delta has certified opposite
//                signs on its bottom and top edges, so every vertical line meets delta = 0 exactly once in
//                it (meets_resonance says whether A = 0 may meet it too);
//   excluded   : the box meets the boundary of S (one corner certified inside S, another certified
//                outside), at the smallest width;
//   undecided  : none of these at the smallest width (or the work limit reached).
// Boxes are cut at representable points strictly inside them, so the boxes tile R exactly, with no gaps
// and no overlaps.  a is bisected.  A box in S is cut in b only along segments on which delta has a
// certified sign (the enclosure is kept: both boxes next to the cut inherit it as an edge, and boxes cut
// from them in a inherit it on their part), tried at the middle (the geometric mean when b1 > 2 b0) and
// away from where delta = 0 is estimated to pass; a box with d delta/db != 0 is cut into three, the
// middle one a band around the zero curve's estimated span over its a-range.  So the zero curve never
// runs along a cut, and a box it crosses is crossed from bottom to top.  Where a cut goes only changes
// how many boxes are needed, never what a box proves.  A box whose evaluation throws is bisected too.
//
// Boxes that meet the boundary of S are split only down to boundary_a_width x boundary_b_rel_width;
// then they are excluded (when the corners prove that they meet it) or undecided.
//
// The function object F provides, for boxes X = a x b (I intervals):
//   I first_approximation(a, b) const;                // an enclosure of A over the box (cheap)
//   plane_enclosure<I> delta(a, b) const;             // delta, d delta/da, d delta/db over the box (may throw)
//   I delta_edge(a, b) const;                         // delta over a thick-a, thin-b edge (may throw)
#include <array>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "interval/interval.hpp"
#include "interval/sign.hpp"
#include "verify/plane_box.hpp"

namespace diskcert {

namespace detail {
// A box not certainly inside S: outside, excluded (at the boundary resolution: at_border_resolution)
// or left undecided to be split.
template <class I, class F>
void classify_at_boundary(const F& f, plane_box<I>& x, const plane_bnb_options& o) {
  if (!at_border_resolution(x, o)) return;  // the smallest widths are below the resolution: such a box is at it too
  if (corners_meet_boundary(f, x, o.eta)) x.kind = plane_kind::excluded;
}

// Where delta = 0 is estimated to pass (linearised at the midpoint; an estimate only, for the cuts).
template <class I>
void estimate_curve(plane_box<I>& x, const plane_enclosure<I>& e) {
  const double gb = boost::numeric::median(e.db), d0 = boost::numeric::median(e.at_mid);
  if (!(std::isfinite(gb) && std::isfinite(d0)) || gb == 0) return;
  const double half_a = (x.a.upper() - x.a.lower()) / 2;
  const double slope = x.monotone ? magnitude(e.da) / std::min(std::fabs(e.db.lower()), std::fabs(e.db.upper()))
                                  : std::fabs(boost::numeric::median(e.da) / gb);
  x.curve_b = boost::numeric::median(x.b) - d0 / gb;
  x.curve_span = slope * half_a;
}

// A box in S whose delta enclosure meets 0 but d delta/db != 0 on it: zero_curve (opposite edge signs),
// stable or resonance (equal edge signs: monotone on every vertical line), or undecided.  Edge
// enclosures inherited from the cuts are used where they have a sign; the others are computed.
template <class I, class F>
void classify_monotone(const F& f, plane_box<I>& x, bool may_resonate) {
  const auto edge = [&](I& e, double b) {
    if (certain_sign(e) != 0) return;
    try { e = f.delta_edge(x.a, I(b)); } catch (const std::exception&) { e = I(-1, 1); }
  };
  edge(x.bottom, x.b.lower());
  edge(x.top, x.b.upper());
  const int sb = certain_sign(x.bottom), st = certain_sign(x.top);
  if (sb != 0 && st == -sb) {
    x.kind = plane_kind::zero_curve;
    x.bottom_sign = sb;
    x.meets_resonance = may_resonate;
  } else if (sb != 0 && st == sb) {
    x.value = boost::numeric::intersect(x.value, boost::numeric::hull(x.bottom, x.top));
    x.by_edges = true;
    x.kind = may_resonate ? plane_kind::resonance : plane_kind::stable;
  }
}

// A box to be classified, with the enclosures of delta on its bottom and top edges where a cut gave
// them ([-1, 1] standing for none: it has no sign).
template <class I>
struct plane_pending {
  I a, b, bottom{-1, 1}, top{-1, 1};
};

// One box: its kind if decided at this size, else undecided (the caller splits it).
template <class I, class F>
plane_box<I> classify(const F& f, const plane_pending<I>& p, const plane_bnb_options& o) {
  plane_box<I> x{p.a, p.b};
  x.bottom = p.bottom;
  x.top = p.top;
  x.A = f.first_approximation(p.a, p.b);
  if (certainly_outside(x.A, o.eta)) { x.kind = plane_kind::outside; return x; }
  // 1 - eta <= 1 - 2^-60 is required so that |A| < 1 holds wherever |A| <= 1 - eta (delta exists there)
  if (!certainly_inside(x.A, o.eta)) { classify_at_boundary(f, x, o); return x; }
  const bool may_resonate = possibly_zero(x.A);
  try {
    const plane_enclosure<I> e = f.delta(p.a, p.b);
    x.value = e.value;
    x.share_a = magnitude(e.da) * (p.a.upper() - p.a.lower());
    x.share_b = magnitude(e.db) * (p.b.upper() - p.b.lower());
    if (std::isfinite(e.share_a) && std::isfinite(e.share_b)) {
      x.share_a = e.share_a;
      x.share_b = e.share_b;
    }
    if (certain_sign(x.value) != 0) {
      x.kind = may_resonate ? plane_kind::resonance : plane_kind::stable;
      return x;
    }
    x.monotone = certainly_nonzero(e.db);
    estimate_curve(x, e);
    if (!x.monotone) return x;
    classify_monotone(f, x, may_resonate);
    if (x.kind == plane_kind::zero_curve) x.value = e.db;
  } catch (const std::exception&) {
  }
  return x;
}
template <class I, class F>
plane_box<I> classify(const F& f, const I& a, const I& b, const plane_bnb_options& o) {
  return classify(f, plane_pending<I>{a, b}, o);
}

// delta on the segment a x {b} if it has a certified sign there, else nullopt.
template <class I, class F>
std::optional<I> signed_edge(const F& f, const I& a, double b) {
  try {
    const I e = f.delta_edge(a, I(b));
    if (certain_sign(e) != 0) return e;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// The b-cuts of an undecided box in S, each with delta's enclosure on it (certified sign), increasing
// and strictly inside; empty: split a instead.
template <class I, class F>
std::vector<std::pair<double, I>> safe_b_cuts(const F& f, const plane_box<I>& x, bool prefer_b) {
  const double b0 = x.b.lower(), b1 = x.b.upper(), wb = b1 - b0;
  const bool estimated = std::isfinite(x.curve_b) && std::isfinite(x.curve_span);
  const double reach = estimated ? 1.5 * x.curve_span + wb / 64 : 0;
  const double lo = x.curve_b - reach, hi = x.curve_b + reach, keep = wb / 32;
  if (x.monotone && estimated) {  // a band around the curve, when it is thin and well inside; else split a
    if (!(2 * reach < wb / 2 && b0 + keep < lo && hi < b1 - keep)) return {};
    const auto elo = signed_edge(f, x.a, lo), ehi = signed_edge(f, x.a, hi);
    if (elo && ehi) return {{lo, *elo}, {hi, *ehi}};
    return {};
  }
  if (!prefer_b) return {};
  std::vector<double> tries = {b1 > 2 * b0 ? std::sqrt(b0) * std::sqrt(b1) : boost::numeric::median(x.b)};
  if (estimated) tries.insert(tries[0] < lo || tries[0] > hi ? tries.end() : tries.begin(), {lo, hi});
  for (double m : tries)
    if (b0 + keep < m && m < b1 - keep)
      if (const auto e = signed_edge(f, x.a, m)) return {{m, *e}};
  return {};
}

// Whether the zero curve in S cannot cross the segment a x {t}: delta has a certified sign on it, or on
// each of 4 equal parts it has one or |A| > 1 - eta certainly (no point of S there).  Returns delta's
// enclosure on the segment when it has a sign, [-1, 1] when it is safe without one (nothing to inherit:
// the boxes next to the cut compute their own edges), nullopt when it may be crossed.
template <class I, class F>
std::optional<I> safe_cut_edge(const F& f, const I& a, double t, double eta) {
  if (const auto e = signed_edge(f, a, t)) return e;
  constexpr int parts = 4;
  const double lo = a.lower(), w = a.upper() - a.lower();
  for (int k = 0; k < parts; ++k) {
    // consecutive parts share their ends, the first starts at lo and the last ends at hi: they cover a
    const double p0 = k == 0 ? lo : lo + w * k / parts, p1 = k + 1 == parts ? a.upper() : lo + w * (k + 1) / parts;
    const I piece(p0, p1);
    if (certainly_outside(f.first_approximation(piece, I(t)), eta) || signed_edge(f, piece, t)) continue;
    return std::nullopt;
  }
  return I(-1, 1);
}

// A box at the boundary of S (or one that cannot be cut in a) is cut in b at the middle (the geometric
// mean when b1 > 2 b0), or off it by up to a quarter of its height, where the cut is safe (safe_cut_edge:
// so that the zero curve does not cross it inside S, which would leave the box below the crossing
// undecidable: the curve would leave it through its top edge).  No safe cut: empty when
// a_cut_possible (the caller cuts in a: a vertical cut is crossed like any other), else plainly at the
// middle, with no edge enclosure.
template <class I, class F>
std::vector<std::pair<double, I>> boundary_b_cut(const F& f, const plane_box<I>& x, double eta, bool a_cut_possible) {
  const double b0 = x.b.lower(), b1 = x.b.upper(), wb = b1 - b0, m = b1 > 2 * b0 ? std::sqrt(b0) * std::sqrt(b1) : boost::numeric::median(x.b);
  if (!(b0 < m && m < b1)) return {};
  for (double t : {m, m - wb / 8, m + wb / 8, m - wb / 4, m + wb / 4})
    if (b0 < t && t < b1)
      if (const auto e = safe_cut_edge(f, x.a, t, eta)) return {{t, *e}};
  if (a_cut_possible) return {};
  return {{m, I(-1, 1)}};
}

// The boxes an undecided box is cut into (empty: it cannot be cut; it stays undecided).
template <class I, class F>
std::vector<plane_pending<I>> cut(const F& f, const plane_box<I>& x, const plane_bnb_options& o) {
  const double wa = x.a.upper() - x.a.lower(), wb = x.b.upper() - x.b.lower();
  const bool can_a = wa > o.min_a_width, can_b = wb > o.min_b_rel_width * x.b.upper();
  const bool inside = certainly_inside(x.A, o.eta);
  bool prefer_b = can_b && !can_a;
  if (can_a && can_b) {
    if (!inside)  // a box meeting the boundary of S: split until it is fine
      prefer_b = (wb > o.boundary_b_rel_width * x.b.upper()) && !(wa > o.boundary_a_width && wa / o.boundary_a_width > wb / (o.boundary_b_rel_width * x.b.upper()));
    else
      prefer_b = x.share_b > x.share_a;  // NaN shares (a failed evaluation): split a
  }
  std::vector<std::pair<double, I>> cuts;
  if (can_b && inside) cuts = safe_b_cuts(f, x, prefer_b);
  if (can_b && cuts.empty() && (!inside || !can_a) && (prefer_b || !can_a)) cuts = boundary_b_cut(f, x, o.eta, !inside && wa > o.boundary_a_width);
  std::vector<plane_pending<I>> parts;
  if (!cuts.empty()) {
    double lo = x.b.lower();
    I below = x.bottom;
    for (const auto& [m, e] : cuts) {
      parts.push_back({x.a, I(lo, m), below, e});
      lo = m;
      below = e;
    }
    parts.push_back({x.a, I(lo, x.b.upper()), below, x.top});
    return parts;
  }
  const double m = boost::numeric::median(x.a);
  if (can_a && x.a.lower() < m && m < x.a.upper()) return {{I(x.a.lower(), m), x.b, x.bottom, x.top}, {I(m, x.a.upper()), x.b, x.bottom, x.top}};
  return {};
}

}  // namespace detail

namespace detail {
// One step of the branch and bound on the pending box p: classified, then finished (appended to done)
// or cut (its parts appended to parts, in order of a, then b).  at_limit: the work limit is reached, so
// nothing is cut.
template <class I, class F>
void bnb_step(const F& f, const plane_pending<I>& p, const plane_bnb_options& o, bool at_limit, std::vector<plane_box<I>>& done,
              std::vector<plane_pending<I>>& parts) {
  const double wa = p.a.upper() - p.a.lower(), wb = p.b.upper() - p.b.lower();
  // at the smallest width a boundary box is excluded when its corners allow; at the work limit no
  // box is split, and a boundary box not yet at its resolution stays undecided
  const bool smallest = !(wa > o.min_a_width) && !(wb > o.min_b_rel_width * p.b.upper());
  plane_box<I> x = classify(f, p, o);
  if (x.kind != plane_kind::undecided || smallest || at_limit) {
    done.push_back(x);
    return;
  }
  parts = cut(f, x, o);
  if (parts.empty()) done.push_back(x);
}
}  // namespace detail

// Covers R = a x b by classified boxes (in the order they were finished), depth first.
template <class I, class F>
std::vector<plane_box<I>> plane_branch_and_bound(const F& f, const I& a, const I& b, const plane_bnb_options& o, long& evaluated) {
  std::vector<plane_box<I>> done;
  std::vector<detail::plane_pending<I>> todo = {{a, b}}, parts;  // a stack: the last part first
  while (!todo.empty()) {
    const detail::plane_pending<I> p = todo.back();
    todo.pop_back();
    ++evaluated;
    parts.clear();
    detail::bnb_step(f, p, o, evaluated >= o.max_boxes, done, parts);
    todo.insert(todo.end(), parts.rbegin(), parts.rend());
  }
  return done;
}

// The same over several columns at once on `threads` threads sharing one stack of pending boxes, so
// that a column costing far more than the others is still worked on by every thread.  out[k]: the
// boxes of columns[k], in no particular order (callers sort them); evaluated[k]: boxes evaluated in it,
// each column with its own work limit.  Each box's classification depends on that box alone (its ends
// and inherited edges), so the set of boxes does not depend on the threads or the schedule, except
// which boxes are left undecided when a column reaches its work limit.  f must be callable from
// several threads at once.  The first exception thrown is rethrown after every thread has stopped.
template <class I, class F>
std::vector<std::vector<plane_box<I>>> plane_branch_and_bound_columns(const F& f, const std::vector<I>& columns, const I& b, const plane_bnb_options& o,
                                                                      int threads, std::vector<long>& evaluated) {
  struct item {
    size_t column;
    detail::plane_pending<I> p;
  };
  std::vector<std::vector<plane_box<I>>> out(columns.size());
  evaluated.assign(columns.size(), 0);
  std::vector<item> stack;
  for (size_t k = columns.size(); k-- > 0;) stack.push_back({k, {columns[k], b}});
  double total_area = 0, done_area = 0;  // estimates, for o.progress only
  long steps = 0;
  for (const auto& c : columns) total_area += (c.upper() - c.lower()) * (b.upper() - b.lower());
  std::mutex mu;
  std::condition_variable cv;
  int busy = 0;
  std::exception_ptr error;
  const auto worker = [&] {
    std::vector<plane_box<I>> done;
    std::vector<detail::plane_pending<I>> parts;
    std::unique_lock<std::mutex> lock(mu);
    for (;;) {
      cv.wait(lock, [&] { return !stack.empty() || busy == 0; });
      if (stack.empty()) break;  // and nothing is being worked on: the cover is complete
      const item it = stack.back();
      stack.pop_back();
      ++busy;
      const bool at_limit = ++evaluated[it.column] >= o.max_boxes;
      lock.unlock();
      done.clear();
      parts.clear();
      try {
        detail::bnb_step(f, it.p, o, at_limit, done, parts);
      } catch (...) {
        lock.lock();
        if (!error) error = std::current_exception();
        stack.clear();
        parts.clear();
        done.clear();
        lock.unlock();
      }
      lock.lock();
      --busy;
      for (auto& x : done) {
        done_area += (x.a.upper() - x.a.lower()) * (x.b.upper() - x.b.lower());
        out[it.column].push_back(std::move(x));
      }
      if (o.progress && ++steps % 256 == 0) o.progress(total_area > 0 ? done_area / total_area : 0, steps);
      if (!error)
        for (auto q = parts.rbegin(); q != parts.rend(); ++q) stack.push_back({it.column, *q});
      cv.notify_all();
    }
    cv.notify_all();
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < std::max(1, threads); ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace diskcert
