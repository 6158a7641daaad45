#pragma once
// Certification of the instability sections of one resonance curve (the product's main job).
//
// certify_region(opts):
//  1. whole curve (opts.whole_curve): branch and bound over opts.range in double intervals
//     (branch_and_bound.hpp), started from 16 equal chunks (so that the boxes, and hence the
//     report, are the same for any number of threads); boxes it cannot decide are retried in
//     MPFR intervals at 128 and then 256 bits; what is still undecided is reported, never hidden;
//     endpoints only (whole_curve = false): branch and bound on a bracket of +-bracket_units
//     units of the last printed digit around each published value;
//  2. every zero of delta + rho (left ends), delta - rho (right ends) and delta is refined by
//     root_refine.hpp to a bracket of width <= opts.width, in MPFR intervals at a precision
//     chosen from the width and raised (twice at most) when a sign cannot be decided;
//  3. the sections are read off the zeros in order, starting from the certified state at the
//     range's lower end (a left end opens one, a right end closes it; a range that starts or ends
//     inside a section gives a section cut by the range); the state reached must be the certified
//     state at the upper end, and the boxes must tile the range exactly (check_cover), or the
//     whole curve is not certified.  Each published endpoint is compared
//     with its certified counterpart: inside the section?  correctly rounded to its printed
//     digits?  at what certified distance?
#include <functional>
#include <string>
#include <vector>

#include "verify/curve_certificate.hpp"

namespace diskcert {

struct certify_options {
  int region = 1;
  std::string range_lo = "0.05", range_hi = "20";
  double width = 1e-30;
  std::string tolerance;  // --tol as given (then width = 2 tol), empty otherwise
  bool whole_curve = true;
  // endpoints-only mode: half-width of the search bracket around a printed value, in units of its
  // last printed digit (10: 1.18188 is searched in [1.18178, 1.18198])
  int bracket_units = 10;
  std::vector<published_endpoint> published;  // those of this region are used
  std::function<void(const std::string&)> progress;  // may be empty
  int threads = 1;  // the result does not depend on it
  witness witnesses = witness::paper;
  bool higher_order = false;  // decide each end by the sixth-order test
  // the whole curve's boxes on [max(lo, map_boxes_from), hi] by the map route, below by the paper
  // route (infinity: the paper route everywhere)
  double map_boxes_from = map_boxes_from_default;
};

certify_result certify_region(const certify_options& opts);

}  // namespace diskcert
