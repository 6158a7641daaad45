#pragma once
// The plane of region l beyond b = b_from (>= 20), to b = infinity, in the variables of the large-b limit
// (map/scaled_map.hpp, doc/tails.md section 4):
//     beta = 1/b,   tau = (l pi/2 - a) ab,   eps = 1/(ab) = beta/a,   a = l pi/2 - eps tau,
// so that a is the larger root of a^2 - (l pi/2) a + beta tau = 0, a = (l pi/2 + sqrt((l pi/2)^2 - 4 beta tau))/2.
// With u = l pi/2 - a, (-1)^l A = cos 2u - ab sin 2u = 2 cos^2 u (1 - ab tan u) - 1.
//
// The chart holds the set.  Every point of S = {(a, b) in region l : |A| <= 1 - eta, b >= b_from} has
// (beta, tau) in [0, 1/b_from] x (0, 1), and a is the larger root:
//   - (-1)^l A >= -1 + eta > -1 needs ab tan u < 1 (u in (0, pi/2); at u = 0 and u = pi/2, |A| = 1);
//   - so u < pi/4: for u >= pi/4, tan u >= 1 and ab tan u >= ab >= 10 pi when l >= 2 (a >= pi/2), and for
//     l = 1, ab tan u = b (a cot a) >= 20 (pi/4) (a cot a decreases on (0, pi/2)); hence a > (2l-1) pi/4 >
//     l pi/4, the larger root's side (the roots add up to l pi/2);
//   - tau = u ab < u / tan u <= 1.
// The chart's edges tau = 0 and tau = 1 lie outside S (|A| >= 1 there), so S is inside it.
//
// The boxes are in (beta, t), t = 1 + tau in [1, 2] (plane_bnb.hpp's cuts and resolutions are relative to the
// second variable, which must stay away from 0; tau = t - 1 is exact for doubles t in [1, 2], Sterbenz), and
// beta in [0, beta_max], beta_max = 1/b_from rounded up (so the chart reaches down to b = 1/beta_max <= b_from).
// The functions for plane_bnb.hpp and verify_plane_box, over a box (a and eps = beta/a enclosed over it):
//   A       = (-1)^l (cos x - 2 tau sinc x),  x = 2 eps tau,  sinc_enclosure (map/scaled_map.hpp);
//   "delta" = delta/(ab)^2 = Im c21'/(8a), the scaled band map's normal form (scaled_band_map), which encloses
//             it for every (eps, tau) of the boxes, eps = 0 included (the limit 3/(4(1 - A^2)) there); it has
//             delta's sign, since delta = delta_scaled (ab)^2.  Its derivative in tau (= in t) over the box by
//             dual numbers through the same map; none in beta is claimed (whole).  So zero_curve boxes are
//             crossed from bottom to top in tau, and their chains are graphs over 1/b: the dashed curve
//             delta = 0 that runs on into the chart next to the border |A| = 1 - eta (region 1, b ~ 20-40).
// A stable box's image is in S with delta != 0 (orbital stability by (6.8)); a resonance box's points off
// A = 0 likewise, those on it lie on the resonance curve beyond b_from, decided by its large-b tail
// (certify --range B,inf); a zero_curve box's points off its one zero per line 1/b = const likewise; an
// excluded box meets the border |A| = 1 - eta at width <= 2^-16 in tau.
#include <array>
#include <optional>
#include <vector>

#include "interval/interval.hpp"
#include "verify/plane_box.hpp"
#include "verify/plane_chains.hpp"

namespace diskcert {

// Where the chart starts when boxes in (a, b) run below it; every b_from must be at least this.
inline constexpr double large_b_plane_from = 20;

struct large_b_chart {
  int region = 1;
  double b_from = large_b_plane_from;
  idouble beta{0};      // [0, 1/b_from rounded up]
  idouble t{1, 2};      // t = 1 + tau, tau in [0, 1]
};
// Throws std::invalid_argument unless region is in 1..1000 and b_from >= 20 is finite.
large_b_chart large_b_chart_of(int region, double b_from);

struct large_b_chart_functions {
  int region = 1;
  idouble first_approximation(const idouble& beta, const idouble& t) const;
  plane_enclosure<idouble> delta(const idouble& beta, const idouble& t) const;  // may throw (not elliptic, ...)
  idouble delta_edge(const idouble& beta, const idouble& t) const;
  // d/dtau of delta/(ab)^2 over the box (dual numbers through the band map), for every point of it.
  idouble delta_tau_slope(const idouble& beta, const idouble& t) const;
};

// The branch and bound's resolutions in the chart: a box meeting the border is split to 2^-16 in tau and
// 2^-9 in 1/b; no box below 1e-9 in either.
inline constexpr double chart_border_tau = 0x1p-16;
plane_bnb_options large_b_chart_options(double eta, long max_boxes);

struct plane_large_b {
  large_b_chart chart;
  std::vector<plane_box<idouble>> boxes;  // a = beta = 1/b, b = t = 1 + tau; in order of beta, then t, after tallying
  std::array<long, 6> count{};            // by plane_kind
  std::array<double, 6> area{};           // in (1/b, tau), by plane_kind, rounded up
  std::vector<plane_chain> chains;        // of zero_curve boxes: graphs over 1/b when certified
  long evaluated = 0;
  bool certified = false;                 // no box undecided and every chain a graph (plane_verdict)
  double seconds = 0;
};

// Order, counts, areas, chains and the verdict, from r.boxes.
void large_b_tally(plane_large_b& r);

// The checker's side: every box's kind proved again from its ends alone (verify_plane_box with the chart's
// functions); the first that fails, or nullopt.
std::optional<size_t> first_unproved_chart_box(const plane_large_b& r, double eta, int threads);

}  // namespace diskcert
