#include "report/plane_report.hpp"

#include <sstream>

#include "certify/certify.hpp"
#include "interval/decimal.hpp"
#include "report/enclosure.hpp"

namespace diskcert {

namespace {
json::value exact_pair(const idouble& x) { return json::object{{"lo", exact_hex(mp_real(x.lower()))}, {"hi", exact_hex(mp_real(x.upper()))}}; }
// JSON numbers are for statistics only (6 digits); bounds are outward decimal strings.
std::string up(double x) { return decimal_up(mp_real(x), 17); }
std::string down(double x) { return decimal_down(mp_real(x), 17); }

json::value box_json(const plane_box<idouble>& x) {
  json::object o{{"a", exact_pair(x.a)}, {"b", exact_pair(x.b)}, {"kind", plane_kind_text(x.kind)}, {"A", enclosure_json(x.A)}};
  if (x.kind == plane_kind::stable || x.kind == plane_kind::resonance) o.emplace_back("delta", enclosure_json(x.value));
  if (x.kind == plane_kind::zero_curve) {
    o.emplace_back("d_delta_db", enclosure_json(x.value));
    o.emplace_back("bottom_sign", x.bottom_sign);
    o.emplace_back("meets_resonance", x.meets_resonance);
  }
  return o;
}
}  // namespace

json::value plane_json(const plane_result& r, bool with_list) {
  const plane_options& o = r.options;
  json::object counts, area;
  for (size_t k = 0; k < r.count.size(); ++k) {
    counts.emplace_back(plane_kind_text(static_cast<plane_kind>(k)), r.count[k]);
    area.emplace_back(plane_kind_text(static_cast<plane_kind>(k)), up(r.area[k]));
  }
  json::array chains;
  for (const auto& c : r.chains)
    chains.push_back(json::object{{"boxes", static_cast<long>(c.boxes)}, {"a", json::object{{"lo", down(c.a_lo)}, {"hi", up(c.a_hi)}}}, {"graph", c.graph}});
  json::object out{
      {"region", o.region},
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
      {"method", "2-D branch and bound in double intervals: A (5.3) and delta by mean value forms in a and b over each box (delta by forward "
                 "differentiation through (5.3)-(6.8) and the validated quadrature); zero_curve: d delta/db != 0 on the box and opposite "
                 "certified signs of delta on its bottom and top edges (centred form in a)"},
      {"software", software_json()},
      {"seconds", r.seconds}};
  if (with_list) {
    json::array list;
    for (const auto& x : r.boxes) list.push_back(box_json(x));
    out.emplace_back("box_list", list);
  }
  return out;
}

std::string plane_text(const plane_result& r) {
  std::ostringstream s;
  s << "diskcert plane: region " << r.options.region << ", S = {|A| <= 1 - " << r.options.eta << ", " << r.options.b_min << " <= b <= " << r.options.b_max
    << "}: " << (r.certified ? "certified" : "undecided") << "\n";
  for (size_t k = 0; k < r.count.size(); ++k)
    s << "  " << plane_kind_text(static_cast<plane_kind>(k)) << ": " << r.count[k] << " boxes, area <= " << decimal_up(mp_real(r.area[k]), 6) << "\n";
  s << "  delta = 0 chains: " << r.chains.size() << "\n";
  for (const auto& c : r.chains) s << "    " << c.boxes << " boxes, a in [" << decimal_down(mp_real(c.a_lo), 8) << ", " << decimal_up(mp_real(c.a_hi), 8) << "]" << (c.graph ? ", a graph over a" : ", not a graph over a") << "\n";
  s << "  " << r.evaluated << " boxes evaluated, " << r.seconds << " s\n";
  return s.str();
}

}  // namespace diskcert
