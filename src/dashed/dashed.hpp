#pragma once
// The dashed curves of the paper's Fig. 3 (delta = 0 off resonance), decided point by point beyond the
// fourth-order test.
//
// On delta = 0 the fourth-order twist beta1 = h22 = 2 a delta of the map's Birkhoff normal form
// vanishes, and the sixth-order twist beta2 = h33 decides (doc/higher-order.md, section 5): where the
// map is non-resonant to order 6 (A = tr DP / 2 not 0, +1/2, -1/2 for this odd map) and beta2 != 0, the
// point is stable (Moser's twist theorem).  The special points are apart:
//   crossing    A = 0 (4 lambda an integer): on the resonance curve, (6.9): |delta| = 0 < rho, unstable;
//   1:6, 1:3    A = 1/2, A = -1/2: H = I^3 (beta2 + 2 |g60| cos(6 phi + psi)) + ..., stable if
//               |beta2| > 2 |g60|, unstable if < (the same argument as at 1:4);
//   beta2_zero  beta1 = beta2 = 0: the eighth-order twist beta3 = h44 decides, stable if != 0.
//
// follow_dashed(options):
//  1. traces the chain of region l (diagram/trace.hpp: every box holds a point of delta = 0 on each of
//     its verticals, by the paper route);
//  2. scans the chain boxes' centres (numerically) for the places where A - c or beta2 changes sign, and
//     there locates each special point by Newton's method and proves, in a box X around it, by the map
//     route (linear models and their derivatives over X, autodiff/linear_model.hpp):
//       beta1 has opposite certain signs on the bottom and top edges of X and d beta1/db != 0 on X (so
//       beta1 = 0 is, in X, the graph of a C^1 function phi over X's a-range);
//       psi has opposite certain signs on the left and right edges, and
//       d/da psi(a, phi(a)) = psi_a - psi_b beta1_a / beta1_b != 0 on X;
//     so X holds exactly one point of beta1 = psi = 0, whose verdict is then enclosed over X;
//  3. decides every chain box, bisecting to max_depth: first the box is narrowed to the part where the
//     linear model of beta1 can vanish (one contraction step in b and in a: beta1(t) in c + g.t + e = 0
//     puts t_b in -(c + e + g_a t_a) / g_b); then it is empty (no such part: no point of the curve),
//     stable (A excludes 0, +-1/2, +-1 and beta2 excludes 0 on the narrowed box: every point of the
//     curve in it is stable), special (inside a special point's X) or, at the depth limit, undecided;
//     an undecided box is bisected (its narrowed part, across the direction in which the model of the
//     deciding quantity varies most).  Special points found only here (a zero of beta2 between two
//     centres of the scan) are located from the undecided boxes and the chain boxes holding them are decided again.
// Every enclosure is over the whole box (linear models in double intervals).  verdict_along_curve is
// stable when no box is undecided and every special point was located; the statement is about the
// points of delta = 0 inside the chain's boxes (the chain does not prove that the curve has no other
// points in the region).  Boxes and special points do not depend on the number of threads.
#include <string>
#include <vector>

#include "diagram/trace.hpp"
#include "verify/dashed_box.hpp"
#include "interval/interval.hpp"
#include "model/evaluate.hpp"

namespace diskcert {

struct dashed_options {
  int region = 1;
  double b_max = 2.5;  // as the diagram's
  int cells = 160;     // a-cells of the chain (trace_delta_zero)
  int threads = 1;
  int max_depth = 24;  // bisections of a chain box
  progress_fn progress;
};

struct dashed_result {
  dashed_options options;
  traced_curve chain;
  std::vector<dashed_box> boxes;   // the leaves, chain box by chain box
  std::vector<dashed_box> splits;  // the bisected boxes (undecided, halved across `split`): with the leaves, the tree a checker walks
  long stable_boxes = 0, empty_boxes = 0, special_boxes = 0, undecided_boxes = 0;
  std::vector<special_point> special_points;
  stability verdict_along_curve = stability::undecided;
  double covered_lo = 0, covered_hi = 0;  // the chain's a-range
  double seconds = 0, trace_seconds = 0, special_seconds = 0, boxes_seconds = 0;
};

dashed_result follow_dashed(const dashed_options& options);

// Newton's method from (a, b) (numerical), then prove_special_point in square-ish boxes of half-width
// 1e-7, 1e-6, 1e-8, 1e-5, 1e-9 in a around the point found, the first that succeeds.
special_point locate_special_point(special_kind kind, double a, double b);

}  // namespace diskcert
