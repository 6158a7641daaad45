#pragma once
// The certificate of diskcert plane as JSON and text (numbers from plane/plane.hpp, words here).
#include <string>

#include "plane/plane.hpp"
#include "report/json.hpp"

namespace diskcert {

// JSON keys: region, set {eta, b_min, b_max, definition}, rectangle, boxes (counts by kind),
// undecided_boxes, chains (each: boxes, a {lo, hi}, graph), area (certified_stable = the stable boxes, and by kind; rounded up), verdict
// (certified | undecided), evaluated, method, software, seconds; with_list adds box_list (each box: exact
// ends and kind; a zero_curve box its bottom edge's sign and meets_resonance).  Every key is derived by
// the checker from the set and the boxes (plane_json of the rechecked result), but the provenance:
// software, seconds, and the run's statistics evaluated, max_boxes and merged_from_tiles.
json::value plane_json(const plane_result& r, bool with_list);
std::string plane_text(const plane_result& r);
// The certificate in words (Markdown): the set, the verdict, the boxes by kind with what each proves,
// the delta = 0 chains, what lies outside S, the method.
std::string plane_markdown(const plane_result& r);
// The boxes drawn in (a, log10 b), coloured by kind (the certified-stable area shaded green; white is
// outside S).  An illustration: the certificate is the box list.
std::string plane_svg(const plane_result& r);

// A plane certificate written by plane_json(r, true) read back: options (region, the exact set,
// tile), rectangle, evaluated, merged_from_tiles, seconds and every box with its kind (and a zero_curve
// box's bottom_sign and meets_resonance).  Counts, areas, chains and the verdict are not read: they are
// recomputed from the boxes (plane_tally).  input_error on anything malformed.
plane_result read_plane_certificate(const json::value& j);

}  // namespace diskcert
