#pragma once
// The certificate of `diskcert dashed` (dashed/dashed.hpp) as JSON, Markdown and text.
//
// JSON keys (a contract): region, boxes (leaves), undecided_boxes, special_points (each: kind, a {lo, hi},
// b {lo, hi}, criterion, value {lo, hi}, verdict, order, located, and the inequalities of its proof),
// verdict_along_curve, covered {lo, hi} (the chain's a-range), seconds; beside them box_counts, the
// leaves with exact (hexadecimal) ends, the chain's notes, timings, method, software and run.
#include <string>

#include "dashed/dashed.hpp"
#include "report/json.hpp"

namespace diskcert {

json::value dashed_json(const dashed_result& r);
std::string dashed_markdown(const dashed_result& r);
std::string dashed_text(const dashed_result& r);
// The criterion of a special point in words (the reports' one place for it).
std::string special_criterion_text(const special_point& p);
// The decision of one box of a dashed curve (test_dashed_box) as JSON: verdict, criterion, beta2, and
// for an undecided box what is needed next.
json::value dashed_box_decision_json(const dashed_box& x);
std::string dashed_box_decision_text(const dashed_box& x);

}  // namespace diskcert
