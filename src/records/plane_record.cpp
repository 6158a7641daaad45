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
const char* const chart_method_text =
    "2-D branch and bound in double intervals in the chart (1/b, t = 1 + tau), a and eps = 1/(ab) enclosed over each box: A = (-1)^l (cos x - 2 tau sinc x), x = 2 eps tau, "
    "sinc x within [-x^6/5040, 0] of 1 - x^2/6 + x^4/120, over each box; delta/(ab)^2 = Im c21'/(8a) from the normal form of the scaled impact map at "
    "a = l pi/2 - eps tau (scaled_band_map: jets of degree 3 in the scaled coordinates, analytic at eps = 0), over each box, and its "
    "tau-derivative by dual numbers through the same map; zero_curve: d/dtau != 0 on the box and opposite certified signs on its "
    "lower- and upper-tau edges";
const char* const chart_lemma_text =
    "every (a, b) of region l with |A| <= 1 - eta and b >= b_from has 1/b in (0, 1/b_from] and tau = (l pi/2 - a) ab in (0, 1), and "
    "a is the larger root of a^2 - (l pi/2) a + tau/b = 0: with u = l pi/2 - a, (-1)^l A = 2 cos^2 u (1 - ab tan u) - 1 > -1 needs "
    "ab tan u < 1, so u < pi/4 (a > (2l-1) pi/4) and tau = u ab < u / tan u <= 1 (doc/tails.md, section 4)";

// The large-b chart's box: exact ends in 1/b and tau = t - 1 (exact for t in [1, 2]) and its kind; a
// zero_curve box also the sign of delta on its lower-tau edge and whether A = 0 may meet it.
json::value chart_box_json(const plane_box<idouble>& x) {
  json::object o{{"inv_b", exact_pair(x.a)}, {"tau", exact_pair(x.b - idouble(1))}, {"kind", plane_kind_text(x.kind)}};
  if (x.kind == plane_kind::zero_curve) {
    o.emplace_back("bottom_sign", x.bottom_sign);
    o.emplace_back("meets_resonance", x.meets_resonance);
  }
  return o;
}

// The chart's chains: graphs over 1/b, each with its boxes and 1/b-range.
json::value chart_chains_json(const std::vector<plane_chain>& chains) {
  json::array out;
  for (const auto& ch : chains)
    out.push_back(json::object{{"boxes", static_cast<long>(ch.boxes)}, {"inv_b", json::object{{"lo", down(ch.a_lo)}, {"hi", up(ch.a_hi)}}}, {"graph", ch.graph}});
  return out;
}

// Counts and areas (rounded up) by kind, added to the objects given.
void by_kind(const std::array<long, 6>& count, const std::array<double, 6>& areas, json::object& counts, json::object& area) {
  for (size_t k = 0; k < count.size(); ++k) {
    counts.emplace_back(plane_kind_text(static_cast<plane_kind>(k)), count[k]);
    area.emplace_back(plane_kind_text(static_cast<plane_kind>(k)), up(areas[k]));
  }
}

json::value large_b_json(const plane_large_b& c, bool with_list) {
  json::object counts, area;
  by_kind(c.count, c.area, counts, area);
  json::object out{
      {"b_from", down(c.chart.b_from)},
      {"b_from_exact", exact_hex(mp_real(c.chart.b_from))},
      {"chart", json::object{{"variables", "1/b and tau = (l pi/2 - a) ab; a is the larger root of a^2 - (l pi/2) a + tau/b = 0"},
                             {"inv_b", json::object{{"lo", "0"}, {"hi", up(c.chart.beta.upper())}}},
                             {"inv_b_max_exact", exact_hex(mp_real(c.chart.beta.upper()))},
                             {"tau", json::object{{"lo", "0"}, {"hi", "1"}}},
                             {"holds_the_set", chart_lemma_text}}},
      {"enclosed_function", "delta/(ab)^2 (the sign of delta), bounded at eps = 0, where it is 3/(4(1 - A^2))"},
      {"method", chart_method_text},
      {"border_resolution_tau", exact_hex(mp_real(chart_border_tau))},
      {"boxes", counts},
      {"area_inv_b_tau", area},
      {"chains", chart_chains_json(c.chains)},
      {"verdict", c.certified ? "certified" : "undecided"},
      {"evaluated", c.evaluated},
      {"seconds", c.seconds}};
  if (with_list) {
    json::array list;
    for (const auto& x : c.boxes) list.push_back(chart_box_json(x));
    out.emplace_back("box_list", list);
  }
  return out;
}
}  // namespace

std::string plane_decimal_up(double x) { return decimal_up(mp_real(x), 17); }
std::string plane_decimal_down(double x) { return decimal_down(mp_real(x), 17); }
const char* plane_method_text() { return method_text; }
const char* plane_chart_method_text() { return chart_method_text; }

json::value plane_json(const plane_result& r, bool with_list) {
  const plane_options& o = r.options;
  json::object counts, area{{"certified_stable", up(r.area[static_cast<size_t>(plane_kind::stable)])}};  // the stable boxes' area
  by_kind(r.count, r.area, counts, area);
  json::array chains;
  for (const auto& c : r.chains)
    chains.push_back(json::object{{"boxes", static_cast<long>(c.boxes)}, {"a", json::object{{"lo", down(c.a_lo)}, {"hi", up(c.a_hi)}}}, {"graph", c.graph},
                                  {"ends", json::array{end_json(c.left), end_json(c.right)}}});
  json::object out{
      {"region", o.region},
      {"set_exact", json::object{{"eta", exact_hex(mp_real(o.eta))}, {"b_min", exact_hex(mp_real(o.b_min))},
                                 {"b_max", o.b_infinite ? std::string("inf") : exact_hex(mp_real(o.b_max))}}},
      {"set", json::object{{"eta", down(o.eta)}, {"b_min", down(o.b_min)}, {"b_max", o.b_infinite ? std::string("inf") : up(o.b_max)},
                           {"definition", "S = {(a, b) in region l : |A| <= 1 - eta, b_min <= b <= b_max}"}}},
      {"rectangle", !plane_has_boxes(o) ? json::value(nullptr)
                                        : json::value(json::object{{"a", exact_pair(r.a_range)}, {"b", exact_pair(r.b_range)},
                                 {"note", "the boxes tile this rectangle exactly; the slivers between its a-ends and the strip's ends (a < 2^-40 in region 1, "
                                          "otherwise less than one ulp) lie outside S"}})},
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
  if (r.large_b) out.emplace_back("large_b", large_b_json(*r.large_b, with_list));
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
