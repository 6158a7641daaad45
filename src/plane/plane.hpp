#pragma once
// The plane of one stability region (the paper's last sentence: "orbitally stable for the remaining
// values of the parameters a and b"), certified box by box on the set
//     S = {(a, b) in region l : |A(a, b)| <= 1 - eta, b_min <= b <= b_max}
// by plane_branch_and_bound (plane_bnb.hpp) with the disk's functions: A (5.3) over the box, delta by
// the mean value form in both parameters (model/delta_slope.hpp), delta on thick-a edges by the centred
// form in a.  Double intervals throughout.
//
// plane_certify(opts): the boxes of the strip's rectangle [(l-1) pi/2, l pi/2] x [b_min, b_max] (ends
// rounded inward in a, outward in b), each classified (plane_bnb.hpp), with counts and areas by kind
// (rounded outward) and the chains of zero_curve boxes.  verdict certified iff no box is undecided.
// What lies between the rectangle's a-ends and the strip's ends is outside S: for region 1 the sliver
// (0, 2^-40), where A >= cos 2a >= 1 - 2a^2 > 1 - 2^-79; otherwise less than one ulp next to a line
// a = k pi/2, where |A| = 1 and |dA/da| <= 2 + 2 b_max + 2 a b_max, so |A| > 1 - eta there.
#include "plane/plane_bnb.hpp"
#include "verify/plane_certificate.hpp"

namespace diskcert {

// The boxes of the strip's rectangle (or of tile opts.tile of opts.tiles), found by
// plane_branch_and_bound_columns with disk_plane_functions and tallied by plane_tally; with
// opts.b_infinite also the large-b chart from b = opts.b_max (none of the rectangle when b_min >= 20).
// A set to infinity is not tiled (std::invalid_argument).
plane_result plane_certify(const plane_options& opts);

// The large-b chart of region l from b_from (>= 20) for the border eta (verify/large_b_plane.hpp): its
// boxes found by plane_branch_and_bound_columns with large_b_chart_functions over 16 columns in 1/b.
plane_large_b plane_large_b_certify(int region, double eta, double b_from, long max_boxes, int threads);

}  // namespace diskcert
