#pragma once
// Certified box chains of the curves of the paper's Fig. 3, for one stability region l.
//
// Every box of a chain carries the guarantee of its kind (verify/chain_box.hpp).
// The cells of a chain are consecutive in a (a_hi of one box is a_lo of the next), so the chain
// covers its whole a-range without gaps, except where a gap is reported.
// Chains stop where the curve leaves b <= b_max or where the cells come too close to the region
// border for the normal form to be enclosed (kappa -> 0 at |A| = 1); where they stop, and why, is
// stated in start_note / end_note.
#include <functional>
#include <string>
#include <vector>

#include "verify/chain_box.hpp"

namespace diskcert {

struct traced_curve {
  std::string kind;   // border | resonance | delta_zero
  int region = 0;
  std::vector<curve_box> boxes;
  int gaps = 0;       // consecutive cells that could not be certified (delta_zero only)
  std::string guarantee, start_note, end_note;
  int evaluations = 0;
  double seconds = 0;
};

using progress_fn = std::function<void(const std::string&)>;

traced_curve trace_border(int l, double b_max);
traced_curve trace_resonance(int l, double b_max);
// cells: the number of equal a-cells of the strip (each may be bisected 6 times); the resolution.
traced_curve trace_delta_zero(int l, double b_max, const progress_fn& progress = {}, int cells = 160);

}  // namespace diskcert
