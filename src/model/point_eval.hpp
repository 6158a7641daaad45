#pragma once
// One evaluation request, as `eval` makes it and `check` repeats it: a point given by its texts.
//
// evaluate_request<I>(r), in the arithmetic I at the current working precision:
//   r.region set : the point of the resonance curve of region r.region at the decimal or box
//                  r.b_text (evaluate_resonant_text).  If b is a thick box (radius above 2^-40 of
//                  its magnitude) and delta or rho is asked for, they are also enclosed by the
//                  second-order form in b of the certification (curve_functions.hpp), valid on the
//                  whole box, and intersected with the direct enclosures; the verdict is re-read
//                  from the intersection.
//   r.a_text set : the point (a, b) (evaluate_point), a and b enclosed from their texts.
// Every returned interval encloses the exact quantity for all (a, b) the texts denote.
// Throws input_error for bad input (a text that is no decimal or box, a or b not > 0, a region
// outside 1..max_region, a point outside every region); other exceptions mean the arithmetic
// could not finish (overflow in double, the quadrature's work limit).
#include <optional>
#include <string>

#include "model/evaluate.hpp"

namespace diskcert {

struct point_request {
  std::optional<int> region;          // a point of the resonance curve of this region ...
  std::optional<std::string> a_text;  // ... or the point (a, b)
  std::string b_text;
  unsigned want = q_all;
};

template <class I>
evaluation<I> evaluate_request(const point_request& r);

}  // namespace diskcert
