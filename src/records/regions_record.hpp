#pragma once
// The row of a regions table (regions/regions.hpp), from one place: the search's writer
// (report/regions_report.hpp) and the checker (check/check_regions.cpp) both call it, the checker on
// what it has rechecked, so a row states nothing its certificates do not prove.
//   region_row_json(curve, dashed): region l's whole curve (certified or not, the undecided boxes, the
//     number of sections, every zero of delta + rho, delta - rho and delta in the order of b with its
//     decimal bracket, existence, uniqueness and, at section ends, the sixth-order verdict), where the
//     boxes changed route, the tails' reach; and, from the dashed certificate (null: not followed), its
//     verdict along the curve and its special points (kind, a, b, verdict).
//   regions_totals_json(rows): how many rows, certified, with exactly one section, with the ends' verdicts
//     "left stable, right unstable", and the regions of the rows that are not all of that.
#include <string>
#include <vector>

#include "json/json.hpp"
#include "verify/curve_certificate.hpp"

namespace diskcert {

// The dashed curves this release follows (the delta = 0 chain of the diagram, dashed --region).
inline constexpr int dashed_max_region = 12;

// The regions of tile `tile` (0..tiles-1) of from..to: every tiles-th one from from + tile, so that the
// cost, which grows with l, is shared out evenly.
std::vector<int> regions_of_tile(int from, int to, int tile, int tiles);

json::value region_row_json(const certify_result& curve, const json::value& dashed_certificate);
json::value regions_totals_json(const std::vector<json::value>& rows);

// A member of a regions row or certificate that this program made or the checker rechecked, present by
// construction (std::logic_error otherwise); it leaves the read marks (json::value::find) as they are.
const json::value& row_member(const json::value& v, const std::string& key);

// Whether a document is a regions certificate (its "certificate" is "regions"), without marking it read.
bool is_regions_document(const json::value& doc);

// The statement and the method of a regions certificate, in one place (the writer writes them, the
// checker requires them).
const char* regions_statement_text();
const char* regions_method_text();

// A row's pattern: certified, one section, its left end stable and its right end unstable at sixth order.
bool row_has_the_pattern(const json::value& row);

}  // namespace diskcert
