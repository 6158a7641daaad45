// A plane certificate read back (plane_reader.hpp).
#include "check/plane_reader.hpp"

#include <algorithm>
#include <cmath>

#include "interval/decimal.hpp"
#include "util/input.hpp"
#include "verify/curve_certificate.hpp"
#include "util/enum_text.hpp"

namespace diskcert {

namespace {
[[noreturn]] void bad(const std::string& what) { throw input_error("not a plane certificate: " + what); }
const json::value& field(const json::value& v, const std::string& key) { return json::need(v, key, bad); }
std::string text_of(const json::value& v, const std::string& key) { return json::need_string(v, key, bad); }
long long integer_of(const json::value& v, const std::string& key) { return json::need_integer(v, key, bad); }
// An exact double written by exact_hex: parsed, and written again to the same string.
double exact_double(const json::value& v, const std::string& key) {
  const std::string t = text_of(v, key);
  char* end = nullptr;
  const double d = std::strtod(t.c_str(), &end);
  if (t.empty() || !end || *end != '\0' || !std::isfinite(d) || exact_hex(mp_real(d)) != t) bad("'" + t + "' (" + key + ") is not an exact double");
  return d;
}
idouble exact_pair_of(const json::value& v, const std::string& key) {
  const json::value& p = field(v, key);
  const double lo = exact_double(p, "lo"), hi = exact_double(p, "hi");
  if (!(lo <= hi)) bad(key + ": lo above hi");
  return idouble(lo, hi);
}
plane_kind kind_of(const std::string& k) {
  if (const auto x = enum_of_text(k, std::array{plane_kind::outside, plane_kind::stable, plane_kind::resonance, plane_kind::zero_curve, plane_kind::excluded, plane_kind::undecided}, plane_kind_text)) return *x;
  bad("unknown box kind '" + k + "'");
}
// The kind, and a zero_curve box's bottom_sign and meets_resonance.
void zero_curve_fields(const json::value& v, plane_box<idouble>& x) {
  x.kind = kind_of(text_of(v, "kind"));
  if (x.kind == plane_kind::zero_curve) {
    x.bottom_sign = static_cast<int>(integer_of(v, "bottom_sign"));
    const auto m = field(v, "meets_resonance").as_bool();
    if (!m || (x.bottom_sign != 1 && x.bottom_sign != -1)) bad("a zero_curve box without bottom_sign +-1 or meets_resonance");
    x.meets_resonance = *m;
  }
}
plane_box<idouble> box_of(const json::value& v) {
  plane_box<idouble> x{exact_pair_of(v, "a"), exact_pair_of(v, "b")};
  zero_curve_fields(v, x);
  return x;
}
// A chart box: 1/b and tau exact, t = 1 + tau exact (else it is not a box of the chart's t-grid).
plane_box<idouble> chart_box_of(const json::value& v) {
  const idouble beta = exact_pair_of(v, "inv_b"), tau = exact_pair_of(v, "tau");
  const idouble t_lo = idouble(1) + idouble(tau.lower()), t_hi = idouble(1) + idouble(tau.upper());
  if (!(tau.lower() >= 0) || width(t_lo) != 0 || width(t_hi) != 0) bad("a large-b box's t = 1 + tau is not exact");
  plane_box<idouble> x{beta, idouble(t_lo.lower(), t_hi.upper())};
  zero_curve_fields(v, x);
  return x;
}

// The large-b chart: b_from derived from the set (options.b_max), its boxes read; the rest is recomputed.
plane_large_b large_b_of(const json::value& j, const plane_options& o) {
  plane_large_b c;
  try {
    c.chart = large_b_chart_of(o.region, o.b_max);
  } catch (const std::exception& e) {
    bad(e.what());
  }
  if (exact_double(j, "b_from_exact") != c.chart.b_from) bad("large_b.b_from_exact is not max(b_min, 20) of the set");
  c.evaluated = integer_of(j, "evaluated");
  if (const auto sec = field(j, "seconds").as_number()) c.seconds = *sec;
  const json::array* boxes = field(j, "box_list").as_array();
  if (!boxes) bad("large_b.box_list is not an array");
  for (const auto& b : *boxes) c.boxes.push_back(chart_box_of(b));
  return c;
}
}  // namespace

plane_result read_plane_certificate(const json::value& j) {
  plane_result r;
  plane_options& o = r.options;
  const long long region = integer_of(j, "region");
  if (region < 1 || region > 1000) bad("region out of 1..1000");
  o.region = static_cast<int>(region);
  const json::value& set = field(j, "set_exact");
  o.eta = exact_double(set, "eta");
  o.b_min = exact_double(set, "b_min");
  o.b_infinite = text_of(set, "b_max") == "inf";
  o.b_max = o.b_infinite ? std::max(o.b_min, large_b_plane_from) : exact_double(set, "b_max");
  if (!plane_set_valid(o)) bad("the set is not one diskcert plane makes (eta in [2^-40, 0.5], 1e-12 <= b_min < b_max <= 1e6 or b_max inf)");
  const json::value& rect = field(j, "rectangle");
  if (plane_has_boxes(o)) {
    r.a_range = exact_pair_of(rect, "a");
    r.b_range = exact_pair_of(rect, "b");
  } else if (!rect.is_null()) {
    bad("a set beyond b = 20 alone has no rectangle in (a, b) (null)");
  }
  r.tile_a = r.a_range;
  if (const json::value* t = j.find("tile")) {
    const long long index = integer_of(*t, "index"), of = integer_of(*t, "of");
    if (!(of >= 1 && of <= 100000 && index >= 0 && index < of)) bad("tile index out of range");
    o.tile = static_cast<int>(index);
    o.tiles = static_cast<int>(of);
    r.tile_a = exact_pair_of(*t, "a");
  }
  if (const json::value* m = j.find("merged_from_tiles")) {
    const auto n = m->as_integer();
    if (!n || *n < 1 || *n > 100000) bad("merged_from_tiles out of 1..100000");
    r.merged_tiles = static_cast<int>(*n);
  }
  r.evaluated = integer_of(j, "evaluated");
  if (const auto sec = field(j, "seconds").as_number()) r.seconds = *sec;
  const json::value& list = field(j, "box_list");
  const json::array* boxes = list.as_array();
  if (!boxes) bad("box_list is not an array");
  for (const auto& b : *boxes) r.boxes.push_back(box_of(b));
  if (!plane_has_boxes(o) && !r.boxes.empty()) bad("boxes in (a, b) for a set beyond b = 20 alone");
  if (const json::value* lb = j.find("large_b")) {
    if (!o.b_infinite) bad("large_b in a set that stops at a finite b_max");
    r.large_b = large_b_of(*lb, o);
  } else if (o.b_infinite) {
    bad("a set to b = infinity without its large_b chart");
  }
  return r;
}

}  // namespace diskcert
