// A plane certificate's JSON record (plane_record.hpp).
#include "records/plane_record.hpp"

#include <cmath>

#include "interval/decimal.hpp"
#include "records/enclosure.hpp"
#include "verify/curve_certificate.hpp"

namespace diskcert {

namespace {
json::value exact_pair(const idouble& x) { return json::object{{"lo", exact_hex(mp_real(x.lower()))}, {"hi", exact_hex(mp_real(x.upper()))}}; }
// JSON numbers are for statistics only (6 digits); bounds are outward decimal strings.
std::string up(double x) { return plane_decimal_up(x); }
std::string down(double x) { return plane_decimal_down(x); }

// A chain's end: the line it ends on (exact), its last box's b-range there, and what lies across it.
json::value end_json(const plane_chain_end& e) {
  json::array next;
  for (plane_kind k : e.next_to) next.push_back(plane_kind_text(k));
  return json::object{{"a", exact_hex(mp_real(e.a))}, {"b", json::object{{"lo", down(e.b_lo)}, {"hi", up(e.b_hi)}}},
                      {"next_to", e.next_to.empty() ? json::value("the rectangle's edge") : json::value(next)}};
}


const char* const method_text =
    "2-D branch and bound in double intervals: A (5.3) by its mean value form in a and b over each box; kappa^4 delta by "
    "Taylor's theorem to second order (gradient at the midpoint, Hessian over the box by second-order forward differentiation "
    "through (5.3)-(6.8) and the validated quadrature), or, where its b-derivative != 0 on the box, by the hull of its bottom and "
    "top edge enclosures (second order in a); zero_curve: d(kappa^4 delta)/db != 0 on the box and opposite certified signs on its "
    "bottom and top edges";

// A box: its exact ends and kind; a zero_curve box also the sign of kappa^4 delta on its bottom edge and
// whether A = 0 may meet it.  Its deciding enclosures are not written: the checker and plane merge prove
// every kind again from the box's ends alone (verify_plane_box), which also gives those two.
json::value box_json(const plane_box<idouble>& x) {
  json::object o{{"a", exact_pair(x.a)}, {"b", exact_pair(x.b)}, {"kind", plane_kind_text(x.kind)}};
  if (x.kind == plane_kind::zero_curve) {
    o.emplace_back("bottom_sign", x.bottom_sign);
    o.emplace_back("meets_resonance", x.meets_resonance);
  }
  return o;
}
}  // namespace

std::string plane_decimal_up(double x) { return decimal_up(mp_real(x), 17); }
std::string plane_decimal_down(double x) { return decimal_down(mp_real(x), 17); }
const char* plane_method_text() { return method_text; }

json::value plane_json(const plane_result& r, bool with_list) {
  const plane_options& o = r.options;
  json::object counts, area{{"certified_stable", up(r.area[static_cast<size_t>(plane_kind::stable)])}};  // the stable boxes' area
  for (size_t k = 0; k < r.count.size(); ++k) {
    counts.emplace_back(plane_kind_text(static_cast<plane_kind>(k)), r.count[k]);
    area.emplace_back(plane_kind_text(static_cast<plane_kind>(k)), up(r.area[k]));
  }
  json::array chains;
  for (const auto& c : r.chains)
    chains.push_back(json::object{{"boxes", static_cast<long>(c.boxes)}, {"a", json::object{{"lo", down(c.a_lo)}, {"hi", up(c.a_hi)}}}, {"graph", c.graph},
                                  {"ends", json::array{end_json(c.left), end_json(c.right)}}});
  json::object out{
      {"region", o.region},
      {"set_exact", json::object{{"eta", exact_hex(mp_real(o.eta))}, {"b_min", exact_hex(mp_real(o.b_min))}, {"b_max", exact_hex(mp_real(o.b_max))}}},
      {"set", json::object{{"eta", down(o.eta)}, {"b_min", down(o.b_min)}, {"b_max", up(o.b_max)},
                           {"definition", "S = {(a, b) in region l : |A| <= 1 - eta, b_min <= b <= b_max}"}}},
      {"rectangle", json::object{{"a", exact_pair(r.a_range)}, {"b", exact_pair(r.b_range)},
                                 {"note", "the boxes tile this rectangle exactly; the slivers between its a-ends and the strip's ends (a < 2^-40 in region 1, "
                                          "otherwise less than one ulp) lie outside S"}}},
      {"boxes", counts},
      {"undecided_boxes", r.count[static_cast<size_t>(plane_kind::undecided)]},
      {"chains", chains},
      {"area", area},
      {"verdict", r.certified ? "certified" : "undecided"},
      {"evaluated", r.evaluated},
      {"max_boxes", o.bnb.max_boxes},
      {"enclosed_function", "kappa^4 delta, kappa^2 = sin 2 pi lambda / sin 2a (6.3), certified > 0 on every box: it has delta's sign and "
                            "zeros, and stays bounded as |A| -> 1 where delta grows like 1/sin^2 2 pi lambda"},
      {"method", method_text},
      {"software", software_json()},
      {"seconds", r.seconds}};
  if (r.merged_tiles > 0) out.emplace_back("merged_from_tiles", r.merged_tiles);
  else if (o.tiles > 1) out.emplace_back("tile", json::object{{"index", o.tile}, {"of", o.tiles}, {"a", exact_pair(r.tile_a)}});
  if (with_list) {
    json::array list;
    for (const auto& x : r.boxes) list.push_back(box_json(x));
    out.emplace_back("box_list", list);
  }
  return out;
}

}  // namespace diskcert
