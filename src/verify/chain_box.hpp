#pragma once
// A box of a certified chain of one of the curves of the paper's Fig. 3 in region l, and the guarantee
// of its kind, proved from its exact ends alone (the tracers of diagram/trace.hpp keep only boxes that
// have it; the checker proves every recorded box again with chain_box_holds).
//
// Every box [a_lo, a_hi] x [b_lo, b_hi] (doubles, exact ends) of a chain carries a guarantee,
// proved in double intervals:
//   border    (|A| = 1: b = tan a / a for l odd, -cot a / a for l even; (5.4)): the graph of the
//             border over [a_lo, a_hi] lies in the box (interval evaluation of the border function
//             on the a-cell);
//   resonance (A = 0 on the branch of region l, b = -cot 2a / a): likewise;
//   delta_zero (delta = 0 of (6.8)): delta < 0 on the whole bottom edge and delta > 0 on the whole
//             top edge (interval evaluation of the normal form on the thick edges), so for every a in
//             [a_lo, a_hi] the box holds a point of delta = 0 (intermediate values along the vertical;
//             the vertical segment lies in the stability region, where delta is analytic, because
//             |A| < 1 is certified on the top edge and, at fixed a in the strip, the stable b form the
//             interval (0, border(a)) by (5.4)).
//             So delta = 0 meets every vertical line of the chain's a-range inside the chain; it is not
//             proved that these zeros form one graph (d delta/db != 0 is not checked), nor that delta = 0
//             has no other points in the region.
#include <functional>
#include <string>
#include <utility>

#include "interval/interval.hpp"

namespace diskcert {

struct curve_box {
  double a_lo, a_hi, b_lo, b_hi;
};

enum class chain_kind { border, resonance, delta_zero };
// The contract names: "border", "resonance", "delta_zero" (traced_curve::kind, the CSV's and JSON's kind).
const char* chain_kind_text(chain_kind k);
// What every box of a chain of kind k in region l guarantees, in words (the one text of the tracers,
// the certificates and the checker, which requires a recorded chain's guarantee to be this one).
std::string chain_guarantee_text(chain_kind k, int l);

// Whether the box has the guarantee of its kind in region l (above), proved again from its exact
// ends: what the tracers require of every box they keep, and what the checker asks of every box of
// a recorded chain.  For border and resonance the a-range must also lie where the curve is
// increasing (the tracer's a-range); for delta_zero inside the open strip of region l, with b_lo > 0.
bool chain_box_holds(chain_kind k, int l, const curve_box& b);

// The ends (doubles, rounded inward) of the open strip (l-1) pi/2 < a < l pi/2.
std::pair<double, double> strip_inner(int l);
// The explicit curve of a border or resonance chain, b = f(a), and the a-range where it is increasing
// inside the open strip (the tracer's a-range, on which chain_box_holds accepts its boxes).
std::function<idouble(const idouble&)> explicit_curve(chain_kind k, int l);
std::pair<double, double> explicit_domain(chain_kind k, int l);

}  // namespace diskcert
