#pragma once
// The regions table (regions/regions.hpp) as JSON, text, Markdown, CSV and an SVG plot.
//
// JSON keys (a contract): certificate ("regions"), from, to, tile (null, or {index, count}: the regions
// of that tile, regions_of_tile), statement, method, rows (each: row, the summary that
// records/regions_record.hpp derives; certificate, region l's certify certificate of the whole curve
// (0, inf) with the sixth-order test; dashed, its dashed certificate or null; seconds), totals (derived
// from the rows), software, run, seconds.  Every row and total is derived by the checker from the
// certificates it rechecks; provenance (software, run, seconds) is carried unchecked.
// The SVG illustrates (doubles); the JSON and CSV carry the rigorous brackets.
#include <string>

#include "json/json.hpp"
#include "regions/regions.hpp"

namespace diskcert {

json::value regions_json(const regions_result& r);
// One regions certificate from the certificates of a complete set of its tiles (each rechecked by the
// caller), rows in the order of l, totals derived again; tile null.
json::value merged_regions_json(const std::vector<json::value>& tiles);
// The renderings, from a regions certificate (as regions_json or merged_regions_json made it): what
// they print is the rows' derived brackets, re-rounded outward to display_digits() in text and Markdown.
std::string regions_text(const json::value& doc);
std::string regions_markdown(const json::value& doc);
std::string regions_csv(const json::value& doc);
std::string regions_svg(const json::value& doc);

}  // namespace diskcert
