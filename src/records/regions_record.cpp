// The row of a regions table (see regions_record.hpp).
#include "records/regions_record.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "interval/decimal.hpp"
#include "model/evaluate.hpp"

namespace diskcert {

namespace {

const json::value& at(const json::value& v, const std::string& key) { return row_member(v, key); }
const std::string& text_at(const json::value& v, const std::string& key) {
  const std::string* s = at(v, key).as_string();
  if (!s) throw std::logic_error("regions row: '" + key + "' is not a string");
  return *s;
}
long long integer_at(const json::value& v, const std::string& key) { return at(v, key).as_integer().value(); }
bool bool_at(const json::value& v, const std::string& key) { return at(v, key).as_bool().value(); }

json::value bracket_json(const certified_root& c) {
  const int dg = output_digits(std::max(c.lo.precision(), c.hi.precision()));
  return json::object{{"lo", decimal_down(c.lo, dg)}, {"hi", decimal_up(c.hi, dg)}};
}

json::value zero_json(const certified_root& c) {
  json::object o{{"function", curve_fn_name(c.kind)}, {"b", bracket_json(c)}, {"exists", c.exists}, {"unique", c.unique}};
  if (c.kind != curve_fn::delta) o.emplace_back("sixth_order", c.higher_order ? json::value(stability_text(c.higher_order->verdict)) : json::value(nullptr));
  return o;
}

// b_R - b_L over the brackets, rounded outward: [R.lo - L.hi, R.hi - L.lo].
json::value width_json(const certified_root& L, const certified_root& R) {
  const mpfr_prec_t p = std::max({L.lo.precision(), L.hi.precision(), R.lo.precision(), R.hi.precision()});
  mp_real lo = mp_real::with_precision(p), hi = mp_real::with_precision(p);
  mpfr_sub(lo.get(), R.lo.get(), L.hi.get(), MPFR_RNDD);
  mpfr_sub(hi.get(), R.hi.get(), L.lo.get(), MPFR_RNDU);
  const int dg = output_digits(p);
  return json::object{{"lo", decimal_down(lo, dg)}, {"hi", decimal_up(hi, dg)}};
}

// Each section's ends (null where the range cuts it) and, when it has both, its width.
json::array sections_json(const certify_result& r) {
  json::array out;
  for (const auto& sec : r.sections) {
    const auto end = [&](const std::optional<size_t>& k) { return k ? bracket_json(r.roots[*k]) : json::value(nullptr); };
    out.push_back(json::object{{"left", end(sec.left)}, {"right", end(sec.right)},
                               {"width", sec.left && sec.right ? width_json(r.roots[*sec.left], r.roots[*sec.right]) : json::value(nullptr)}});
  }
  return out;
}

// Why a whole curve is not certified, in words (null when it is): the first of the tails, the undecided
// boxes and the structure that fails.
json::value why_not_certified(const certify_result& r) {
  if (r.whole_curve_certified) return nullptr;
  if (r.tail && !r.tail->certified()) return "the small-b tail (0, " + decimal_for_people(r.tail->b1, MPFR_RNDN) + "] is not certified: " + r.tail->note;
  if (r.large_tail && !r.large_tail->certified()) return std::string("the large-b tail is not certified");
  if (!r.undecided.empty()) return std::to_string(r.undecided.size()) + " boxes undecided";
  return structure_note(r);
}

json::value dashed_row_json(const json::value& d) {
  if (d.is_null()) return nullptr;
  json::array points;
  for (const auto& p : *at(d, "special_points").as_array())
    points.push_back(json::object{{"kind", at(p, "kind")}, {"a", at(p, "a")}, {"b", at(p, "b")}, {"verdict", at(p, "verdict")}});
  return json::object{{"verdict_along_curve", at(d, "verdict_along_curve")}, {"undecided_boxes", at(d, "undecided_boxes")}, {"special_points", points}};
}

}  // namespace

bool is_regions_document(const json::value& doc) {
  const json::value* k = doc.peek("certificate");
  return k && k->as_string() && *k->as_string() == "regions";
}

const json::value& row_member(const json::value& v, const std::string& key) {
  const json::value* f = v.peek(key);
  if (!f) throw std::logic_error("regions certificate: no member '" + key + "'");
  return *f;
}

json::value region_row_json(const certify_result& r, const json::value& dashed) {
  json::array zeros;
  for (const auto& c : r.roots) zeros.push_back(zero_json(c));
  json::object o{{"region", r.region}, {"n", r.n}, {"range", b_range_text(r.range_lo, r.range_hi)}, {"whole_curve_certified", r.whole_curve_certified},
                 {"not_certified_because", why_not_certified(r)},
                 {"undecided_boxes", static_cast<long long>(r.undecided.size())}, {"sections", static_cast<long long>(r.sections.size())}, {"section_list", sections_json(r)}, {"zeros", zeros}};
  o.emplace_back("zero_width_at_most", decimal_for_people(r.width, MPFR_RNDU));
  o.emplace_back("map_boxes_from", std::isinf(r.map_boxes_from) ? std::string("inf") : decimal_for_people(r.map_boxes_from, MPFR_RNDN));
  // the tails' reach rounded inward: the tail proved on (0, b1] is stated on (0, small_b_tail_to], the one on
  // [b_from, inf) on [large_b_tail_from, inf)
  o.emplace_back("small_b_tail_to", r.tail ? json::value(decimal_for_people(r.tail->b1, MPFR_RNDD)) : json::value(nullptr));
  o.emplace_back("large_b_tail_from", r.large_tail ? json::value(decimal_for_people(r.large_tail->b_from, MPFR_RNDU)) : json::value(nullptr));
  o.emplace_back("dashed", dashed_row_json(dashed));
  return o;
}

std::vector<int> regions_of_tile(int from, int to, int tile, int tiles) {
  if (!(1 <= from && from <= to)) throw std::invalid_argument("regions: 1 <= from <= to");
  if (!(tiles >= 1 && 0 <= tile && tile < tiles)) throw std::invalid_argument("regions: tile in 0..tiles-1");
  std::vector<int> ls;
  for (long l = static_cast<long>(from) + tile; l <= to; l += tiles) ls.push_back(static_cast<int>(l));
  return ls;
}

const char* regions_statement_text() {
  return "for each region l of the table: the resonance curve A = 0 of region l on the whole of b in (0, inf), its zeros of "
         "delta + rho, delta - rho and delta with existence and uniqueness, the sections they bound, each section end decided "
         "by the sixth-order test; where a dashed certificate is given, the delta = 0 curve of region l decided box by box "
         "beyond fourth order with its special points";
}

const char* regions_method_text() {
  return "per region, the certify certificate of the range (0, inf) with the sixth-order test (the small-b tail by a Taylor "
         "form at b = 0, branch and bound in b by the paper route below map_boxes_from and by the exact impact map's normal "
         "form above it, the large-b tail in eps = 1/(ab) by the scaled map; zeros refined in MPFR) and the dashed "
         "certificate; each row is derived from them";
}

bool row_has_the_pattern(const json::value& row) {
  if (!bool_at(row, "whole_curve_certified") || integer_at(row, "sections") != 1) return false;
  std::string left, right;
  for (const auto& z : *at(row, "zeros").as_array()) {
    const std::string& f = text_at(z, "function");
    if (f == curve_fn_name(curve_fn::delta)) continue;
    (f == curve_fn_name(curve_fn::left) ? left : right) = at(z, "sixth_order").is_null() ? "" : text_at(z, "sixth_order");
  }
  return left == stability_text(stability::stable) && right == stability_text(stability::unstable);
}

json::value regions_totals_json(const std::vector<json::value>& rows) {
  long long certified = 0, one_section = 0, pattern = 0;
  json::array other;
  for (const auto& row : rows) {
    const bool c = bool_at(row, "whole_curve_certified");
    certified += c;
    one_section += c && integer_at(row, "sections") == 1;
    if (row_has_the_pattern(row)) ++pattern;
    else other.push_back(at(row, "region"));
  }
  return json::object{{"rows", static_cast<long long>(rows.size())},
                      {"whole_curve_certified", certified},
                      {"exactly_one_section", one_section},
                      {"left_end_stable_right_end_unstable", pattern},
                      {"regions_without_that_pattern", other}};
}

}  // namespace diskcert
