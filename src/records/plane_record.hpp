#pragma once
// The JSON record of a plane certificate (verify/plane_certificate.hpp): what `diskcert plane` writes and
// what the checker derives again from the set and the boxes it re-proves.
#include <string>

#include "json/json.hpp"
#include "verify/plane_certificate.hpp"

namespace diskcert {

// JSON keys: region, set {eta, b_min, b_max, definition}, rectangle, boxes (counts by kind),
// undecided_boxes, chains (each: boxes, a {lo, hi}, graph), area (certified_stable = the stable boxes, and by kind; rounded up), verdict
// (certified | undecided), evaluated, method, software, seconds; with_list adds box_list (each box: exact
// ends and kind; a zero_curve box its bottom edge's sign and meets_resonance).  Every key is derived by
// the checker from the set and the boxes (plane_json of the rechecked result), but the provenance:
// software, seconds, and the run's statistics evaluated, max_boxes and merged_from_tiles.
json::value plane_json(const plane_result& r, bool with_list);
// A double end as a decimal of 17 digits rounded up / down (the certificate's bounds; JSON numbers are
// for statistics only), and the method in words.
std::string plane_decimal_up(double x);
std::string plane_decimal_down(double x);
const char* plane_method_text();
// The method of the large-b chart (verify/large_b_plane.hpp) in words.
const char* plane_chart_method_text();

}  // namespace diskcert
