#pragma once
// The parts of a dashed-curve certificate (report/dashed_report.hpp) that the checker derives again
// (check/check_dashed.cpp), from one place: a special point (what prove_special_point gives for its box),
// a leaf and a split of a chain box's tree (what test_dashed_box gives for its box), the statement and
// the method, and a box's exact (hexadecimal) ends.
#include <string>

#include "json/json.hpp"
#include "verify/dashed_box.hpp"

namespace diskcert {

// The function psi whose zero is a special point of kind k, in words ("A - 1/2").
const char* psi_text(special_kind k);
// The criterion of a special point in words (the reports' one place for it).
std::string special_criterion_text(const special_point& p);
json::value special_point_json(const special_point& p);
json::value dashed_leaf_json(const dashed_box& x);
json::value dashed_split_json(const dashed_box& x);
const char* dashed_statement_text();
const char* dashed_method_text();
json::value exact_box_json(const curve_box& x);

}  // namespace diskcert
