#pragma once
// The checker's parts, one per certificate kind (see checker.hpp).  Each throws
// check_detail::failure (reading.hpp) at the first item that fails; `items` counts those that held.
// Not an API: check_document is the entry point.
#include "check/checker.hpp"
#include "report/json.hpp"

namespace diskcert {
struct certify_result;
}

namespace diskcert::check_detail {

bool is_evaluation_certificate(const json::value& doc);
bool is_physical_certificate(const json::value& doc);
bool is_diagram_certificate(const json::value& doc);

void check_evaluation(const json::value& doc, int& items);  // check_eval.cpp
void check_physical(const json::value& doc, int& items);    // check_eval.cpp
void check_diagram(const json::value& doc, const check_options& opts, int& items);  // check_diagram.cpp
certify_result check_certify(const json::value& c, const check_options& opts, int& items);  // checker.cpp

}  // namespace diskcert::check_detail
