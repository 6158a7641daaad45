// The regions table as JSON, text, Markdown, CSV and SVG (see regions_report.hpp).
#include "report/regions_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "interval/decimal.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"
#include "records/regions_record.hpp"
#include "report/certificate.hpp"
#include "report/dashed_report.hpp"
#include "report/svg_plot.hpp"

namespace diskcert {

namespace {

const json::value& at(const json::value& v, const std::string& key) { return row_member(v, key); }
std::string text_at(const json::value& v, const std::string& key) { return at(v, key).is_null() ? "-" : *at(v, key).as_string(); }
long long int_at(const json::value& v, const std::string& key) { return at(v, key).as_integer().value(); }

// A decimal end re-rounded outward to `digits` (0: as it is): shortened, still an enclosure.
std::string shorter(const std::string& dec, int digits, bool down) {
  if (digits == 0) return dec;
  mpfr_scratch x(400);
  mpfr_set_str(x.v, dec.c_str(), 10, down ? MPFR_RNDD : MPFR_RNDU);
  return format_mpfr(x.v, digits, down ? MPFR_RNDD : MPFR_RNDU);
}

// The row's first zero of a function ("left", "right", "delta_zero"), or null.
const json::value* zero_of(const json::value& row, const char* f) {
  for (const auto& z : *at(row, "zeros").as_array())
    if (text_at(z, "function") == f) return &z;
  return nullptr;
}
std::string bracket_display(const json::value* z) {
  if (!z) return "-";
  const json::value& b = at(*z, "b");
  return common_digits(shorter(text_at(b, "lo"), display_digits(), true), shorter(text_at(b, "hi"), display_digits(), false));
}
std::string sixth(const json::value* z) { return z ? text_at(*z, "sixth_order") : "-"; }
double centre(const json::value* z) {
  if (!z) return NAN;
  const json::value& b = at(*z, "b");
  return 0.5 * (std::stod(text_at(b, "lo")) + std::stod(text_at(b, "hi")));
}

std::string whole_curve_cell(const json::value& row) {
  return at(row, "whole_curve_certified").as_bool().value() ? "certified" : "NOT certified (" + text_at(row, "not_certified_because") + ")";
}
std::string dashed_cell(const json::value& row) {
  const json::value& d = at(row, "dashed");
  const long long l = int_at(row, "region");
  if (d.is_null()) return l <= dashed_max_region ? "not followed (--dashed)" : "not followed (regions 1-" + std::to_string(dashed_max_region) + ")";
  std::string s = text_at(d, "verdict_along_curve");
  for (const auto& p : *at(d, "special_points").as_array()) s += "; " + text_at(p, "kind") + " " + text_at(p, "verdict");
  return s;
}

std::string range_words(const json::value& doc) {
  std::string s = "regions " + std::to_string(int_at(doc, "from")) + " to " + std::to_string(int_at(doc, "to"));
  const json::value& t = at(doc, "tile");
  if (!t.is_null()) s += ", tile " + std::to_string(int_at(t, "index")) + " of " + std::to_string(int_at(t, "count"));
  return s;
}

struct row_cells {
  const json::value& row;
  const json::value *L, *R, *D;
  double seconds;
};
std::vector<row_cells> cells_of(const json::value& doc) {
  std::vector<row_cells> out;
  for (const auto& e : *at(doc, "rows").as_array()) {
    const json::value& row = at(e, "row");
    out.push_back({row, zero_of(row, "left"), zero_of(row, "right"), zero_of(row, "delta_zero"), at(e, "seconds").as_number().value_or(0)});
  }
  return out;
}

json::value document(int from, int to, json::value tile, json::array entries, std::vector<json::value> rows, double seconds) {
  json::object o{{"certificate", "regions"}, {"from", from}, {"to", to}, {"tile", std::move(tile)}, {"statement", regions_statement_text()}, {"method", regions_method_text()}};
  o.emplace_back("rows", std::move(entries));
  o.emplace_back("totals", regions_totals_json(rows));
  o.emplace_back("software", software_json());
  o.emplace_back("run", run_json());
  o.emplace_back("seconds", seconds);
  return o;
}

}  // namespace

json::value regions_json(const regions_result& r) {
  json::array entries;
  std::vector<json::value> rows;
  for (const auto& x : r.rows) {
    const json::value dashed = x.dashed ? dashed_json(*x.dashed) : json::value(nullptr);
    rows.push_back(region_row_json(x.curve, dashed));
    entries.push_back(json::object{{"row", rows.back()}, {"certificate", certify_json(x.curve)}, {"dashed", dashed}, {"seconds", x.seconds}});
  }
  const json::value tile = r.options.tiles == 1 ? json::value(nullptr) : json::value(json::object{{"index", r.options.tile}, {"count", r.options.tiles}});
  return document(r.options.from, r.options.to, tile, std::move(entries), std::move(rows), r.seconds);
}

json::value merged_regions_json(const std::vector<json::value>& tiles) {
  if (tiles.empty()) throw std::invalid_argument("regions merge: no tiles");
  std::vector<const json::value*> entries;
  double seconds = 0;
  for (const auto& t : tiles) {
    for (const auto& e : *at(t, "rows").as_array()) entries.push_back(&e);
    seconds += at(t, "seconds").as_number().value_or(0);
  }
  std::sort(entries.begin(), entries.end(), [](const json::value* x, const json::value* y) { return int_at(at(*x, "row"), "region") < int_at(at(*y, "row"), "region"); });
  json::array list;
  std::vector<json::value> rows;
  for (const auto* e : entries) {
    list.push_back(*e);
    rows.push_back(at(*e, "row"));
  }
  return document(static_cast<int>(int_at(tiles[0], "from")), static_cast<int>(int_at(tiles[0], "to")), nullptr, std::move(list), std::move(rows), seconds);
}

std::string regions_text(const json::value& doc) {
  std::ostringstream s;
  s << "diskcert regions: the resonance curves of " << range_words(doc) << ", each on b in (0, inf)\n";
  for (const auto& c : cells_of(doc))
    s << "region " << int_at(c.row, "region") << ": " << whole_curve_cell(c.row) << ", " << int_at(c.row, "sections") << " section(s); left end " << bracket_display(c.L) << " ("
      << sixth(c.L) << "), right end " << bracket_display(c.R) << " (" << sixth(c.R) << "), delta = 0 at " << bracket_display(c.D) << "; dashed curve: " << dashed_cell(c.row)
      << "; " << c.seconds << " s\n";
  const json::value& t = at(doc, "totals");
  s << "totals: " << int_at(t, "rows") << " regions, " << int_at(t, "whole_curve_certified") << " certified on (0, inf), " << int_at(t, "exactly_one_section")
    << " with exactly one section, " << int_at(t, "left_end_stable_right_end_unstable") << " with the left end stable and the right end unstable at sixth order\n";
  s << "time: " << at(doc, "seconds").as_number().value_or(0) << " s\n";
  return s.str();
}

std::string regions_markdown(const json::value& doc) {
  std::ostringstream s;
  s << "# The resonance curves of " << range_words(doc) << ", each on b in (0, inf)\n\n";
  s << "Each row is derived by `diskcert check` from the certificates in the regions certificate. Ends: the certified zeros of delta + rho "
       "(left) and delta - rho (right), existence and uniqueness proved, each decided by the sixth-order test (Delta6).\n\n";
  s << "| region | whole curve | sections | left end | right end | delta = 0 crossing | sixth order: left / right | dashed curve | s |\n";
  s << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cells_of(doc))
    s << "| " << int_at(c.row, "region") << " | " << whole_curve_cell(c.row) << " | " << int_at(c.row, "sections") << " | " << bracket_display(c.L) << " | " << bracket_display(c.R)
      << " | " << bracket_display(c.D) << " | " << sixth(c.L) << " / " << sixth(c.R) << " | " << dashed_cell(c.row) << " | " << c.seconds << " |\n";
  const json::value& t = at(doc, "totals");
  s << "\nTotals: " << int_at(t, "rows") << " regions, " << int_at(t, "whole_curve_certified") << " certified on (0, inf), " << int_at(t, "exactly_one_section")
    << " with exactly one section, " << int_at(t, "left_end_stable_right_end_unstable") << " with the left end stable and the right end unstable.\n";
  return s.str();
}

std::string regions_csv(const json::value& doc) {
  std::ostringstream s;
  s << "region,n,whole_curve_certified,sections,left_lo,left_hi,right_lo,right_hi,delta_zero_lo,delta_zero_hi,width_lo,width_hi,sixth_left,sixth_right,dashed,seconds\n";
  const auto ends = [](const json::value* b) { return b && !b->is_null() ? text_at(*b, "lo") + "," + text_at(*b, "hi") : std::string(","); };
  const auto bracket = [](const json::value* z) { return z ? &at(*z, "b") : nullptr; };
  for (const auto& c : cells_of(doc)) {
    const auto& list = *at(c.row, "section_list").as_array();
    const json::value* width = list.size() == 1 ? &at(list[0], "width") : nullptr;
    const json::value& d = at(c.row, "dashed");
    s << int_at(c.row, "region") << "," << int_at(c.row, "n") << "," << (at(c.row, "whole_curve_certified").as_bool().value() ? "true" : "false") << "," << int_at(c.row, "sections")
      << "," << ends(bracket(c.L)) << "," << ends(bracket(c.R)) << "," << ends(bracket(c.D)) << "," << ends(width) << "," << sixth(c.L) << "," << sixth(c.R) << ","
      << (d.is_null() ? "" : text_at(d, "verdict_along_curve")) << "," << c.seconds << "\n";
  }
  return s.str();
}

// b_L, b_R and the width against l (log-log), and l b_L, l b_R, l^2 (b_R - b_L) against 1/l.
std::string regions_svg(const json::value& doc) {
  svg_series bl{"b_L (left end)", palette::resonance}, br{"b_R (right end)", palette::section}, w{"b_R - b_L", palette::delta_zero_line};
  svg_series sl{"l b_L", palette::resonance}, sr{"l b_R", palette::section}, sw{"l^2 (b_R - b_L)", palette::delta_zero_line};
  for (const auto& c : cells_of(doc)) {
    const double L = centre(c.L), R = centre(c.R), l = static_cast<double>(int_at(c.row, "region"));
    if (!(std::isfinite(L) && std::isfinite(R) && R > L)) continue;
    bl.points.push_back({std::log10(l), std::log10(L)});
    br.points.push_back({std::log10(l), std::log10(R)});
    w.points.push_back({std::log10(l), std::log10(R - L)});
    sl.points.push_back({1 / l, l * L});
    sr.points.push_back({1 / l, l * R});
    sw.points.push_back({1 / l, l * l * (R - L)});
  }
  svg_axes a1{"The section ends of " + range_words(doc), "l", "b"};
  a1.x_log10 = a1.y_log10 = true;
  a1.id = "ends";
  a1.subtitle = "centres of the certified brackets (width <= 1e-30; the brackets are in the JSON and CSV)";
  std::vector<svg_series> s1{bl, br, w};
  fit_axes(a1, s1);
  svg_axes a2{"Scaled, towards l -> infinity", "1/l", "l b_L, l b_R, l^2 (b_R - b_L)"};
  a2.id = "scaled";
  std::vector<svg_series> s2{sl, sr, sw};
  fit_axes(a2, s2);
  return compose_svg({{render_line_plot(a1, s1), 0, 0}, {render_line_plot(a2, s2), 0, static_cast<double>(a1.height)}}, a1.width, a1.height + a2.height);
}

}  // namespace diskcert
