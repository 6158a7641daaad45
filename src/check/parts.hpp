#pragma once
// The checker's parts, one per certificate kind (see checker.hpp).  Each throws
// check_detail::failure (reading.hpp) at the first item that fails; `items` counts those that held.
// Not an API: check_document is the entry point.
#include "check/checker.hpp"
#include "report/json.hpp"

namespace diskcert {
struct certify_result;
struct plane_result;
}

namespace diskcert::check_detail {

bool is_evaluation_certificate(const json::value& doc);
bool is_physical_certificate(const json::value& doc);
bool is_diagram_certificate(const json::value& doc);
bool is_plane_certificate(const json::value& doc);

void check_evaluation(const json::value& doc, int& items);  // check_eval.cpp
void check_physical(const json::value& doc, int& items);    // check_eval.cpp
void check_diagram(const json::value& doc, const check_options& opts, int& items);  // check_diagram.cpp
// A plane certificate with its box list: every box proved again, the exact cover of its rectangle
// (a tile's: its a-range), and the counts, chains and verdict recomputed against the recorded ones.
plane_result check_plane(const json::value& doc, const check_options& opts, int& items);  // check_plane.cpp
// A plane claim's box list, read from the file its certificate names (in opts.directory).
json::value read_box_list_file(const json::value& cert, const check_options& opts);        // check_plane.cpp
certify_result check_certify(const json::value& c, const check_options& opts, int& items);  // checker.cpp

}  // namespace diskcert::check_detail
