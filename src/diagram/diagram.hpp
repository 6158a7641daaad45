#pragma once
// The paper's Fig. 3 redrawn from certified box chains.
//
// make_diagram(options) computes, for regions 1..options.regions, the chains of trace.hpp (the
// border |A| = 1, the resonance curve A = 0, the zeros of delta = 0 on each vertical), the certified instability
// sections and delta = 0 crossings on the resonance curve over b in [0.05, b_max] (certify.hpp,
// brackets of width <= 1e-12), and the a of each crossing (resonance.hpp, MPFR at 128 bits).
// Regions run in parallel; the result does not depend on the number of threads.
//
// diagram_svg draws them: hatched = instability in the first approximation, certified (above the
// upper ends of the border boxes); solid black = border boxes; blue = resonance boxes; dashed
// green = delta = 0 boxes (the polyline joins box centres); red = the certified instability
// sections (through certified points a(b) of the resonance curve); circles = the crossings.
// diagram_csv: every box, one per line, ends printed outward (lower ends rounded down, upper up).
// diagram_json: the same boxes with their exact ends, for the checker (check/check_diagram.cpp).
#include <array>
#include <string>
#include <vector>

#include "certify/certify.hpp"
#include "diagram/trace.hpp"
#include "verify/plane_certificate.hpp"
#include "json/json.hpp"

namespace diskcert {

struct diagram_options {
  int regions = 3;
  double b_max = 2.5;
  int threads = 1;
  int cells = 160;  // a-cells per strip for delta = 0 (trace.hpp)
  progress_fn progress;  // may be empty
};

struct diagram_point {
  std::string a_lo, a_hi, b_lo, b_hi;  // outward decimals
  double a = 0, b = 0;                 // midpoints, for drawing only
};

struct region_diagram {
  int region = 0;
  traced_curve border, resonance, delta_zero;
  std::vector<std::pair<diagram_point, diagram_point>> sections;  // certified ends (left, right)
  std::vector<std::vector<diagram_point>> section_points;         // certified points of each section, for drawing
  std::vector<diagram_point> crossings;                            // delta = 0 on the resonance curve
  certify_result resonance_certificate;  // the sections and crossings: certify_region on [0.05, b_max]
  bool whole_curve_certified = false;
  int undecided_boxes = 0;
  double certify_seconds = 0;
};

// The certified-stable area of one plane certificate (verify/plane_certificate.hpp), shaded in the figure: its
// stable and resonance boxes (delta != 0 on each box, whatever the certificate's overall verdict),
// runs of boxes on one a-range joined into one rectangle.  An illustration of a certificate that
// `diskcert check` rereads on its own; nothing here is recomputed.
struct plane_shading {
  int region = 0;
  std::string source;  // the file it was read from
  double eta = 0, b_min = 0, b_max = 0;
  bool certified = false;
  long boxes = 0;           // stable and resonance boxes
  double area = 0;          // their area, rounded up
  std::vector<std::array<double, 4>> rects;  // a_lo, a_hi, b_lo, b_hi
};
plane_shading shading_of(const plane_result& r, const std::string& source);

struct diagram_result {
  diagram_options options;
  std::vector<region_diagram> regions;
  std::vector<plane_shading> planes;  // set by the caller (diagram --plane DIR), drawn under the chains
  double seconds = 0;
};

diagram_result make_diagram(const diagram_options& options);
}  // namespace diskcert
