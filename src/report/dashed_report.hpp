#pragma once
// The certificate of `diskcert dashed` (dashed/dashed.hpp) as JSON, Markdown and text.
//
// JSON keys (a contract): region, boxes (leaves), undecided_boxes, special_points (each: kind, a {lo, hi},
// b {lo, hi}, criterion, value {lo, hi}, verdict, order, located, and the inequalities of its proof),
// verdict_along_curve, covered {lo, hi} (the chain's a-range), seconds; beside them box_counts, the
// leaves with exact (hexadecimal) ends, the chain (kind, boxes, gaps, guarantee), timings, method, software
// and run.  Every key but the provenance (timings, software, run, seconds) is derived or rechecked by the
// checker; what it cannot derive (the search's notes, its options) is in the text and Markdown only.
#include <string>

#include "dashed/dashed.hpp"
#include "records/dashed_record.hpp"
#include "json/json.hpp"

namespace diskcert {

json::value dashed_json(const dashed_result& r);
std::string dashed_markdown(const dashed_result& r);
std::string dashed_text(const dashed_result& r);
// The decision of one box of a dashed curve (test_dashed_box) as JSON: verdict, criterion, beta2, and
// for an undecided box what is needed next.
json::value dashed_box_decision_json(const dashed_box& x);
std::string dashed_box_decision_text(const dashed_box& x);

}  // namespace diskcert
