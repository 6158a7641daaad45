#pragma once
// One box of the (a, b) plane of a stability region and the guarantee of its kind (plane/plane_bnb.hpp
// finds the boxes; the checker proves each recorded box again with verify_plane_box, from its ends alone).
// The kinds, for the set S = {|A| <= 1 - eta} and a box X = a x b:
//   outside    : |A| > 1 - eta certified on X (X lies outside S);
//   stable     : X lies in S, A = 0 does not meet it, and delta != 0 on the whole box (by the mean value
//                form, or, where d delta/db != 0 on X, by certified equal signs on its bottom and top
//                edges: delta is monotone on each vertical line);
//   resonance  : as stable, but A = 0 may meet X (its points off A = 0 are stable by (6.8), those on it
//                are decided by the resonance curve's certificate);
//   zero_curve : X lies in S, d delta/db != 0 on X and delta has certified opposite signs on its bottom
//                and top edges, so every vertical line meets delta = 0 exactly once in X (meets_resonance:
//                whether A = 0 may meet it too);
//   excluded   : X meets the boundary of S (one corner certainly inside S, another certainly outside);
//   undecided  : none of these.
// The function object F provides, for boxes X = a x b (I intervals):
//   I first_approximation(a, b) const;                // an enclosure of A over the box (cheap)
//   plane_enclosure<I> delta(a, b) const;             // delta, d delta/da, d delta/db over the box (may throw)
//   I delta_edge(a, b) const;                         // delta over a thick-a, thin-b edge (may throw)
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <functional>
#include <vector>

#include "interval/interval.hpp"
#include "interval/sign.hpp"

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
  I at_mid;         // delta at the box's midpoint (only to estimate where delta = 0 passes)
  // estimates of the enclosure's width due to a and to b, for the cuts only (NaN: from da, db instead)
  double share_a = std::nan(""), share_b = std::nan("");
};

template <class I>
struct plane_box {
  I a, b;
  plane_kind kind = plane_kind::undecided;
  I A{0}, value{0};      // the enclosures that decide it (A; delta or, for zero_curve, d delta / db)
  I bottom{0}, top{0};   // delta on the bottom and top edges, where they were needed (d delta/db != 0)
  bool by_edges = false; // stable/resonance: value is the hull of the edge enclosures (monotone in b)
  int bottom_sign = 0;   // zero_curve: the sign of delta on the bottom edge (the top has the other)
  bool meets_resonance = false;
  double share_a = 1, share_b = 1;  // |d delta/da| width(a), |d delta/db| width(b): which side to split
  // an estimate of where delta = 0 passes: at height curve_b on the middle vertical, within curve_span
  // of it over the box's a-range (NaN: no estimate); monotone: d delta/db != 0 certified on the box
  double curve_b = std::nan(""), curve_span = std::nan("");
  bool monotone = false;
};

struct plane_bnb_options {
  double eta = 1e-3;
  double min_a_width = 1e-7, min_b_rel_width = 1e-7;  // below these a box is not split further
  double boundary_a_width = 0x1p-9, boundary_b_rel_width = 0x1p-6;  // boxes meeting the boundary of S
  long max_boxes = 4000000;
  // Called now and then (every 256 boxes, under the workers' lock) with the share of the rectangle's area
  // in finished boxes (an estimate in double arithmetic, for a progress line only) and the boxes evaluated.
  std::function<void(double done_share, long evaluated)> progress;
};

// The boxes put in order (of a, then b), counted and their areas summed by kind (rounded up): the same for
// every order the boxes came in (the search's, a merge's and the checker's, which reads them as written).
template <class I>
void order_and_count(std::vector<plane_box<I>>& boxes, std::array<long, 6>& count, std::array<double, 6>& area) {
  std::stable_sort(boxes.begin(), boxes.end(), [](const auto& x, const auto& y) {
    return x.a.lower() < y.a.lower() || (x.a.lower() == y.a.lower() && x.b.lower() < y.b.lower());
  });
  count.fill(0);
  area.fill(0);
  for (const auto& x : boxes) {
    const size_t kind = static_cast<size_t>(x.kind);
    ++count[kind];
    area[kind] = (I(area[kind]) + (I(x.a.upper()) - I(x.a.lower())) * (I(x.b.upper()) - I(x.b.lower()))).upper();
  }
}

namespace detail {

// 1 - eta is rounded (to nearest, or faithfully in any mode): still the strict comparisons of a double
// end with it are exact decisions, since a double below fl(1 - eta) is at most fl(1 - eta) - ulp <
// 1 - eta, and a double above it is > 1 - eta likewise.
template <class I>
bool certainly_outside(const I& A, double eta) { return certainly_above(A, 1 - eta) || certainly_below(A, -(1 - eta)); }
template <class I>
bool certainly_inside(const I& A, double eta) { return certainly_between(A, -(1 - eta), 1 - eta); }
template <class I>
double magnitude(const I& x) { return std::max(-x.lower(), x.upper()); }

// Whether the box is at the resolution of boxes meeting the boundary of S (the widths in double arithmetic,
// the same expression for the search and the checker): an excluded box must be, so that what is left out
// is a band along the boundary no wider than the resolution.
template <class I>
bool at_border_resolution(const plane_box<I>& x, const plane_bnb_options& o) {
  return x.a.upper() - x.a.lower() <= o.boundary_a_width && x.b.upper() - x.b.lower() <= o.boundary_b_rel_width * x.b.upper();
}

// Whether the box's corners prove that it meets the boundary of S (one certainly inside, one outside).
template <class I, class F>
bool corners_meet_boundary(const F& f, const plane_box<I>& x, double eta) {
  int in = 0, out = 0;
  for (double ca : {x.a.lower(), x.a.upper()})
    for (double cb : {x.b.lower(), x.b.upper()}) {
      const I c = f.first_approximation(I(ca), I(cb));
      in += certainly_inside(c, eta);
      out += certainly_outside(c, eta);
    }
  return in > 0 && out > 0;
}

// ---- rechecking a recorded box (the checker's side: nothing is inherited, everything recomputed) ----

// The sign of delta on the segment a x {b}, certified by its enclosure there or, failing that, on each
// half of the segment (down to `depth` halvings): 0 when not certified.
template <class I, class F>
int edge_sign(const F& f, const I& a, double b, int depth) {
  try {
    const int s = certain_sign(f.delta_edge(a, I(b)));
    if (s != 0 || depth == 0) return s;
  } catch (const std::exception&) {
    if (depth == 0) return 0;
  }
  const double m = boost::numeric::median(a);
  if (!(a.lower() < m && m < a.upper())) return 0;
  const int l = edge_sign(f, I(a.lower(), m), b, depth - 1);
  return l != 0 && l == edge_sign(f, I(m, a.upper()), b, depth - 1) ? l : 0;
}

// Whether the box x has the guarantee of its recorded kind, computed again from its ends alone (o: eta and
// the border resolution):
//   outside: |A| > 1 - eta on it; excluded: at the border resolution, A not certainly inside and one corner
//   certainly inside, one certainly outside; stable / resonance: A certainly inside (stable: and 0 not in A), and delta != 0
//   by the box form, or d delta/db != 0 and the edges of one certified sign; zero_curve: A certainly
//   inside, d delta/db != 0, the bottom edge of sign bottom_sign and the top edge of the other, and
//   meets_resonance exactly when the enclosure of A over the box contains 0 (as the search decides it);
//   undecided: nothing to check (true).
template <class I, class F>
bool verify_plane_box(const F& f, const plane_box<I>& x, const plane_bnb_options& o) {
  const double eta = o.eta;
  const I A = f.first_approximation(x.a, x.b);
  switch (x.kind) {
    case plane_kind::undecided: return true;
    case plane_kind::outside: return certainly_outside(A, eta);
    case plane_kind::excluded: return at_border_resolution(x, o) && !certainly_inside(A, eta) && corners_meet_boundary(f, x, eta);
    default: break;
  }
  if (!certainly_inside(A, eta) || (x.kind == plane_kind::stable && possibly_zero(A))) return false;
  if (x.kind == plane_kind::zero_curve && x.meets_resonance != possibly_zero(A)) return false;
  try {
    const plane_enclosure<I> e = f.delta(x.a, x.b);
    if (x.kind != plane_kind::zero_curve && certain_sign(e.value) != 0) return true;
    if (possibly_zero(e.db)) return false;
    const int sb = edge_sign(f, x.a, x.b.lower(), 6), st = edge_sign(f, x.a, x.b.upper(), 6);
    if (x.kind == plane_kind::zero_curve) return sb != 0 && sb == x.bottom_sign && st == -sb;
    return sb != 0 && st == sb;
  } catch (const std::exception&) {
    return false;
  }
}

// The same with the default resolutions (those of the plane in (a, b)).
template <class I, class F>
bool verify_plane_box(const F& f, const plane_box<I>& x, double eta) {
  plane_bnb_options o;
  o.eta = eta;
  return verify_plane_box(f, x, o);
}

}  // namespace detail

}  // namespace diskcert
