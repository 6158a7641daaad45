// A regions certificate (report/regions_report.hpp): every row's certify certificate and dashed
// certificate rechecked, and the row, the totals and the set of regions derived from them.
#include <string>
#include <vector>

#include "check/parts.hpp"
#include "check/reading.hpp"
#include "model/first_approximation.hpp"
#include "records/regions_record.hpp"

namespace diskcert::check_detail {

namespace {

void require_derived(const json::value& stated, const json::value& derived, const std::string& what) {
  if (stated.dump(-1) != derived.dump(-1)) fail(check_item::derived, what + " differs from the one derived from the rechecked certificates");
  stated.mark_read();
}

// The regions the document must hold: from..to, or its tile's (regions_of_tile).
std::vector<int> expected_regions(const json::value& doc) {
  const long long from = need_integer(doc, "from"), to = need_integer(doc, "to");
  if (!(1 <= from && from <= to && to <= max_region)) fail(check_item::region, "from " + std::to_string(from) + " to " + std::to_string(to) + " (1 <= from <= to <= " + std::to_string(max_region) + ")");
  const json::value& t = need(doc, "tile");
  long long index = 0, count = 1;
  if (!t.is_null()) {
    index = need_integer(t, "index");
    count = need_integer(t, "count");
    if (!(count >= 2 && count <= 100000 && 0 <= index && index < count)) fail(check_item::format, "tile " + std::to_string(index) + " of " + std::to_string(count));
  }
  return regions_of_tile(static_cast<int>(from), static_cast<int>(to), static_cast<int>(index), static_cast<int>(count));
}

// One row: its certify certificate rechecked (a whole curve on (0, inf) with the sixth-order test), its
// dashed certificate rechecked where there is one (region <= dashed_max_region), the row derived.
json::value check_row(const json::value& entry, int l, const check_options& opts, int& items) {
  const json::value& d = need(entry, "dashed");
  if (!d.is_null() && l > dashed_max_region)
    fail(check_item::region, "a dashed certificate for region " + std::to_string(l) + " (this release follows regions 1-" + std::to_string(dashed_max_region) + ")");
  certify_expectation e = bare_certify_expectation(opts);
  e.higher_order = true;
  const certify_result r = check_certify(need(entry, "certificate"), e, opts, items);
  if (r.region != l) fail(check_item::region, "the row of region " + std::to_string(l) + " holds the certificate of region " + std::to_string(r.region));
  if (!r.whole_curve || r.range_lo != "0" || r.range_hi != "inf")
    fail(check_item::range, "the row of region " + std::to_string(l) + " is not a whole curve on (0, inf)");
  if (!d.is_null()) {
    check_dashed(d, opts, items);
    if (need_integer(d, "region") != l) fail(check_item::region, "the row of region " + std::to_string(l) + " holds another region's dashed certificate");
  }
  const json::value row = region_row_json(r, d);
  require_derived(need(entry, "row"), row, "the row of region " + std::to_string(l));
  provenance(entry, "seconds");
  if (!need(entry, "seconds").as_number()) fail(check_item::format, "the row of region " + std::to_string(l) + ": seconds is not a number");
  ++items;
  return row;
}

}  // namespace

bool is_regions_certificate(const json::value& doc) { return is_regions_document(doc); }

void check_regions(const json::value& doc, const check_options& opts, int& items) {
  need_string(doc, "certificate");  // "regions": the kind (kind_of)
  const std::vector<int> ls = expected_regions(doc);
  if (need_string(doc, "statement") != regions_statement_text()) fail(check_item::derived, "the statement is not the one the rows prove");
  if (need_string(doc, "method") != regions_method_text()) fail(check_item::derived, "the method is not the one the rows are certified by");
  const json::array& entries = need_array(doc, "rows");
  if (entries.size() != ls.size()) fail(check_item::structure, "the regions need " + std::to_string(ls.size()) + " rows, the file has " + std::to_string(entries.size()));
  std::vector<json::value> rows;
  for (size_t i = 0; i < ls.size(); ++i) rows.push_back(check_row(entries[i], ls[i], opts, items));
  require_derived(need(doc, "totals"), regions_totals_json(rows), "the totals");
  for (const char* key : {"software", "run", "seconds"}) provenance(doc, key);
  if (!need(doc, "seconds").as_number()) fail(check_item::format, "seconds is not a number");
  ++items;
}

}  // namespace diskcert::check_detail
