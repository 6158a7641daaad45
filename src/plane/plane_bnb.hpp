#pragma once
// Two-dimensional branch and bound over a parameter rectangle, generic over the function it works
// on (in the manner of arb_calc, in two variables): it covers the rectangle R = [a0, a1] x [b0, b1]
// (exact double ends) by boxes, each proved to be one of
//   outside    : the box lies outside the set S = {|A| <= 1 - eta} (|A| > 1 - eta certified on it);
//   stable     : the box lies in S, A = 0 does not meet it, and delta != 0 on the whole box;
//   resonance  : the box lies in S, A = 0 may meet it, and delta != 0 on the whole box (its points off
//                A = 0 are stable by (6.8), those on it are decided by the resonance curve's certificate);
//   zero_curve : the box lies in S, d delta / db != 0 on the whole box and delta has certified opposite
//                signs on its bottom and top edges, so every vertical line meets delta = 0 exactly once in
//                it (meets_resonance says whether A = 0 may meet it too);
//   excluded   : the box meets the boundary of S (one corner certified inside S, another certified
//                outside), at the smallest width;
//   undecided  : none of these at the smallest width (or the work limit reached).
// Boxes are bisected at exactly representable midpoints, along the side whose share of the enclosure's
// width is larger, so the boxes tile R exactly, with no gaps and no overlaps.  A box whose evaluation
// throws is bisected too.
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
#include <deque>
#include <string>
#include <vector>

#include "interval/interval.hpp"

namespace diskcert {

enum class plane_kind { outside, stable, resonance, zero_curve, excluded, undecided };
inline const char* plane_kind_text(plane_kind k) {
  switch (k) {
    case plane_kind::outside: return "outside";
    case plane_kind::stable: return "stable";
    case plane_kind::resonance: return "resonance";
    case plane_kind::zero_curve: return "zero_curve";
    case plane_kind::excluded: return "excluded";
    case plane_kind::undecided: return "undecided";
  }
  return "";
}

template <class I>
struct plane_enclosure {
  I value, da, db;  // delta and its partial derivatives, each over the whole box
};

template <class I>
struct plane_box {
  I a, b;
  plane_kind kind = plane_kind::undecided;
  I A{0}, value{0};      // the enclosures that decide it (A; delta or, for zero_curve, d delta / db)
  int bottom_sign = 0;   // zero_curve: the sign of delta on the bottom edge (the top has the other)
  bool meets_resonance = false;
  double share_a = 1, share_b = 1;  // |d delta/da| width(a), |d delta/db| width(b): which side to split
  bool narrow = false;  // d delta/db != 0 but the curve leaves through a side: split a, so it crosses bottom to top
};

struct plane_bnb_options {
  double eta = 1e-3;
  double min_a_width = 1e-7, min_b_rel_width = 1e-7;  // below these a box is not split further
  double boundary_a_width = 0x1p-9, boundary_b_rel_width = 0x1p-8;  // boxes meeting the boundary of S
  long max_boxes = 4000000;
};

namespace detail {

// 1 - eta is rounded (to nearest, or faithfully in any mode): still the strict comparisons of a double
// end with it are exact decisions, since a double below fl(1 - eta) is at most fl(1 - eta) - ulp <
// 1 - eta, and a double above it is > 1 - eta likewise.
template <class I>
bool certainly_outside(const I& A, double eta) { return A.lower() > 1 - eta || A.upper() < -(1 - eta); }
template <class I>
bool certainly_inside(const I& A, double eta) { return A.upper() < 1 - eta && A.lower() > -(1 - eta); }

// One box: its kind if decided at this size, else undecided (the caller splits it).
template <class I, class F>
plane_box<I> classify(const F& f, const I& a, const I& b, const plane_bnb_options& o, bool smallest) {
  plane_box<I> x{a, b};
  x.A = f.first_approximation(a, b);
  if (certainly_outside(x.A, o.eta)) { x.kind = plane_kind::outside; return x; }
  // 1 - eta <= 1 - 2^-60 is required so that |A| < 1 holds wherever |A| <= 1 - eta (delta exists there)
  if (!certainly_inside(x.A, o.eta)) {
    const bool fine = a.upper() - a.lower() <= o.boundary_a_width && b.upper() - b.lower() <= o.boundary_b_rel_width * b.upper();
    if (!fine && !smallest) return x;
    int in = 0, out = 0;
    for (double ca : {a.lower(), a.upper()})
      for (double cb : {b.lower(), b.upper()}) {
        const I c = f.first_approximation(I(ca), I(cb));
        in += certainly_inside(c, o.eta);
        out += certainly_outside(c, o.eta);
      }
    if (in > 0 && out > 0) x.kind = plane_kind::excluded;
    return x;
  }
  const bool may_resonate = boost::numeric::zero_in(x.A);
  try {
    const plane_enclosure<I> e = f.delta(a, b);
    x.value = e.value;
    const auto mag = [](const I& y) { return std::max(-y.lower(), y.upper()); };
    x.share_a = mag(e.da) * (a.upper() - a.lower());
    x.share_b = mag(e.db) * (b.upper() - b.lower());
    if (x.value.lower() > 0 || x.value.upper() < 0) {
      x.kind = may_resonate ? plane_kind::resonance : plane_kind::stable;
      return x;
    }
    const I slope = e.db;
    if (boost::numeric::zero_in(slope)) return x;
    const I bottom = f.delta_edge(a, I(b.lower())), top = f.delta_edge(a, I(b.upper()));
    const int sb = bottom.lower() > 0 ? 1 : (bottom.upper() < 0 ? -1 : 0), st = top.lower() > 0 ? 1 : (top.upper() < 0 ? -1 : 0);
    if (sb != 0 && st == -sb) {
      x.kind = plane_kind::zero_curve;
      x.value = slope;
      x.bottom_sign = sb;
      x.meets_resonance = may_resonate;
    } else {
      x.narrow = true;
    }
  } catch (const std::exception&) {
  }
  return x;
}

}  // namespace detail

// Covers R = a x b by classified boxes (in the order they were finished).
template <class I, class F>
std::vector<plane_box<I>> plane_branch_and_bound(const F& f, const I& a, const I& b, const plane_bnb_options& o, long& evaluated) {
  std::vector<plane_box<I>> done;
  std::deque<std::array<I, 2>> todo = {{a, b}};
  while (!todo.empty()) {
    const auto [xa, xb] = todo.front();
    todo.pop_front();
    ++evaluated;
    const double wa = xa.upper() - xa.lower(), wb = xb.upper() - xb.lower();
    const bool can_a = wa > o.min_a_width, can_b = wb > o.min_b_rel_width * xb.upper();
    const bool smallest = (!can_a && !can_b) || evaluated >= o.max_boxes;
    plane_box<I> x = detail::classify(f, xa, xb, o, smallest);
    if (x.kind != plane_kind::undecided || smallest) {
      done.push_back(x);
      continue;
    }
    bool split_a = can_a;
    if (can_a && can_b) {
      if (!detail::certainly_inside(x.A, o.eta)) {  // a box meeting the boundary of S: split until it is fine
        split_a = !(wb > o.boundary_b_rel_width * xb.upper()) || (wa > o.boundary_a_width && wa / o.boundary_a_width > wb / (o.boundary_b_rel_width * xb.upper()));
      } else {
        split_a = x.narrow || !(x.share_b > x.share_a);  // NaN shares (a failed evaluation): split a
      }
    }
    const I& side = split_a ? xa : xb;
    const double m = boost::numeric::median(side);
    if (!(side.lower() < m && m < side.upper())) { done.push_back(x); continue; }
    if (split_a) {
      todo.push_front({I(m, xa.upper()), xb});
      todo.push_front({I(xa.lower(), m), xb});
    } else {
      todo.push_front({xa, I(m, xb.upper())});
      todo.push_front({xa, I(xb.lower(), m)});
    }
  }
  return done;
}

}  // namespace diskcert
