#pragma once
// The chains of zero_curve boxes of a finished cover and the verdict they allow (verify/plane_chains.cpp):
// shared by the plane's boxes in (a, b) and the large-b chart's.
#include <array>
#include <vector>

#include "interval/interval.hpp"
#include "verify/plane_box.hpp"

namespace diskcert {

// One end of a chain: the vertical line a it ends on, the b-range of its last box there, and the kinds
// of the boxes across that line next to it (none: the rectangle's edge).
struct plane_chain_end {
  double a = 0, b_lo = 0, b_hi = 0;
  std::vector<plane_kind> next_to;
};

// A maximal run of joined zero_curve boxes.  Two zero_curve boxes join when one's right edge lies on
// the other's left edge (the same line a = c), their b-ranges overlap in more than a point and delta
// has the same sign on their bottom edges: then delta is monotone in b on the union of the two edge
// segments, so the one zero of each is the same point, and the curve runs on from one to the other.
// graph: the boxes, ordered by a, follow each other with no overlap in a (a_hi of one = a_lo of the
// next): then each vertical line through the chain's a-range meets its zero set exactly once.
struct plane_chain {
  size_t boxes = 0;
  double a_lo = 0, a_hi = 0;
  bool graph = true;
  plane_chain_end left, right;
};

// The zero_curve chains of a finished cover, in order of a_lo (verify/plane_chains.cpp).
std::vector<plane_chain> zero_curve_chains(const std::vector<plane_box<idouble>>& boxes);

// certified: no box undecided and every chain a graph.
bool plane_verdict(const std::array<long, 6>& count, const std::vector<plane_chain>& chains);

}  // namespace diskcert
