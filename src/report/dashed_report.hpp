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

// The parts of dashed_json that the checker derives again (check/check_dashed.cpp), from one place:
// a special point (what prove_special_point gives for its box), a leaf and a split of a chain box's
// tree (what test_dashed_box gives for its box), the statement and the method.
json::value special_point_json(const special_point& p);
json::value dashed_leaf_json(const dashed_box& x);
json::value dashed_split_json(const dashed_box& x);
const char* dashed_statement_text();
const char* dashed_method_text();
json::value exact_box_json(const curve_box& x);

}  // namespace diskcert
