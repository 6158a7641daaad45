#include "report/plane_report.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "certify/certify.hpp"
#include "interval/decimal.hpp"
#include "report/enclosure.hpp"
#include "report/svg_plot.hpp"
#include "util/input.hpp"
#include "report/report_index.hpp"

namespace diskcert {

namespace {
json::value exact_pair(const idouble& x) { return json::object{{"lo", exact_hex(mp_real(x.lower()))}, {"hi", exact_hex(mp_real(x.upper()))}}; }
// JSON numbers are for statistics only (6 digits); bounds are outward decimal strings.
std::string up(double x) { return decimal_up(mp_real(x), 17); }
std::string down(double x) { return decimal_down(mp_real(x), 17); }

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

std::string plane_text(const plane_result& r) {
  std::ostringstream s;
  // the printed set lies inside the one certified: eta and b_min rounded up, b_max down
  s << "diskcert plane: region " << r.options.region << ", S = {|A| <= 1 - " << decimal_for_people(r.options.eta, MPFR_RNDU) << ", "
    << decimal_for_people(r.options.b_min, MPFR_RNDU) << " <= b <= " << decimal_for_people(r.options.b_max, MPFR_RNDD) << "}: " << (r.certified ? "certified" : "undecided")
    << "\n";
  if (r.merged_tiles > 0) s << "  merged from " << r.merged_tiles << " tiles (exact cover of the rectangle checked)\n";
  else if (r.options.tiles > 1)
    s << "  tile " << r.options.tile << " of " << r.options.tiles << ": a in [" << decimal_down(mp_real(r.tile_a.lower()), 8) << ", " << decimal_up(mp_real(r.tile_a.upper()), 8) << "]\n";
  for (size_t k = 0; k < r.count.size(); ++k)
    s << "  " << plane_kind_text(static_cast<plane_kind>(k)) << ": " << r.count[k] << " boxes, area <= " << decimal_up(mp_real(r.area[k]), 6) << "\n";
  s << "  delta = 0 chains: " << r.chains.size() << "\n";
  const auto next = [](const plane_chain_end& e) {
    if (e.next_to.empty()) return std::string("the rectangle's edge");
    std::string t;
    for (plane_kind k : e.next_to) t += (t.empty() ? "" : "/") + std::string(plane_kind_text(k));
    return t;
  };
  for (const auto& c : r.chains)
    s << "    " << c.boxes << " boxes, a in [" << decimal_down(mp_real(c.a_lo), 8) << ", " << decimal_up(mp_real(c.a_hi), 8) << "]"
      << (c.graph ? ", a graph over a" : ", not a graph over a") << "; ends next to " << next(c.left) << " and " << next(c.right) << "\n";
  s << "  " << r.evaluated << " boxes evaluated, " << r.seconds << " s" << (r.merged_tiles > 0 ? " (summed over the tiles)" : "") << "\n";
  return s.str();
}

namespace {
std::string ends_text(const plane_chain_end& e) {
  if (e.next_to.empty()) return "the rectangle's edge";
  std::string t;
  for (plane_kind k : e.next_to) t += (t.empty() ? "" : "/") + std::string(plane_kind_text(k));
  return t;
}
}  // namespace

std::string plane_markdown(const plane_result& r) {
  const plane_options& o = r.options;
  std::ostringstream s;
  s << "# Certificate: the plane of region " << o.region << "\n\n";
  s << "S = {(a, b) in region " << o.region << " : |A(a, b)| <= 1 - eta, b_min <= b <= b_max} with eta <= " << decimal_for_people(o.eta, MPFR_RNDU) << ", b_min <= " << decimal_for_people(o.b_min, MPFR_RNDU)
    << ", b_max >= " << decimal_for_people(o.b_max, MPFR_RNDD) << " (the decimals asked for were enclosed so that S only grows). **Verdict: "
    << (r.certified ? "certified" : "undecided") << "**: "
    << (r.certified ? "every box of S is stable (delta != 0: orbitally stable by (6.8)), on a resonance curve's box, or crossed by a delta = 0 curve that "
                      "is the graph of one function of a per chain; only boxes meeting the boundary of S are excluded."
                    : "some box is undecided or a chain is not a graph over a, so the claim is not proved on S.")
    << "\n\n";
  if (r.merged_tiles > 0) s << "Merged from " << r.merged_tiles << " tile certificates (exact cover of the rectangle checked).\n\n";
  else if (o.tiles > 1) s << "Tile " << o.tile << " of " << o.tiles << ": a in [" << decimal_down(mp_real(r.tile_a.lower()), 17) << ", " << decimal_up(mp_real(r.tile_a.upper()), 17) << "] only.\n\n";
  s << "| kind | boxes | area (rounded up) | what it proves |\n|---|---|---|---|\n";
  const char* what[6] = {"|A| > 1 - eta on the whole box: outside S",
                         "delta != 0 on the whole box (kappa^4 delta has a certified sign): orbitally stable by (6.8)",
                         "as stable, but A = 0 may meet the box: its points on the resonance curve are decided by the curve's certificate (6.9)",
                         "d(kappa^4 delta)/db != 0 and opposite signs on the bottom and top edges: one zero of delta on each vertical line",
                         "meets the boundary of S (at the boundary resolution): not claimed",
                         "none of these at the smallest width or within the work limit"};
  for (size_t k = 0; k < r.count.size(); ++k)
    s << "| " << plane_kind_text(static_cast<plane_kind>(k)) << " | " << r.count[k] << " | " << decimal_up(mp_real(r.area[k]), 6) << " | " << md_cell(what[k]) << " |\n";
  s << "\n## delta = 0 in S: " << r.chains.size() << " chain(s)\n\n";
  if (!r.chains.empty()) {
    s << "| boxes | a from | a to | a graph over a | left end next to | right end next to |\n|---|---|---|---|---|---|\n";
    for (const auto& c : r.chains)
      s << "| " << c.boxes << " | " << down(c.a_lo) << " | " << up(c.a_hi) << " | " << (c.graph ? "yes" : "**no**") << " | " << md_cell(ends_text(c.left)) << " | "
        << md_cell(ends_text(c.right)) << " |\n";
    s << "\n";
  }
  s << "**What lies outside S** is not claimed: |A| > 1 - eta (the first approximation's instability, |A| > 1, and the strip 1 - eta < |A| <= 1 "
       "next to it), b < b_min, b > b_max, the excluded boxes along the boundary of S, and the points of the resonance curves themselves "
       "(the `section` certificates decide those).\n\n";
  s << "**Method.** " << method_text << ". The function enclosed is kappa^4 delta, kappa^2 = sin 2 pi lambda / sin 2a "
       "(6.3) certified > 0 on every box, which has the signs and zeros of delta. " << r.evaluated << " boxes evaluated in " << r.seconds << " s.\n";
  return s.str();
}

std::string plane_svg(const plane_result& r) {
  svg_axes ax;
  ax.title = "Region " + std::to_string(r.options.region) + ": the certified plane (b on a log scale)";
  ax.subtitle = std::string(r.certified ? "certified" : "undecided") + ", " + std::to_string(r.boxes.size()) + " boxes; white: outside S";
  ax.x_label = "a";
  ax.y_label = "log10 b";
  ax.id = "plane" + std::to_string(r.options.region);
  ax.x_lo = r.a_range.lower();
  ax.x_hi = r.a_range.upper();
  ax.y_lo = std::log10(r.b_range.lower());
  ax.y_hi = std::log10(r.b_range.upper());
  const char* colour[6] = {"#ffffff", palette::stable, palette::resonance, palette::delta_zero, palette::excluded, palette::border};
  const char* label[6] = {"", "stable (delta != 0)", "resonance box", "zero_curve (delta = 0 crosses)", "excluded (boundary of S)", "undecided"};
  std::vector<svg_boxes> layers;
  for (size_t k = 1; k < 6; ++k) {
    svg_boxes layer{label[k], colour[k], {}};
    for (auto c : plane_columns(r.boxes, plane_kind_bit(static_cast<plane_kind>(k)))) {
      c[2] = std::log10(c[2]);
      c[3] = std::log10(c[3]);
      layer.boxes.push_back(c);
    }
    if (!layer.boxes.empty()) layers.push_back(std::move(layer));
  }
  return render_plot(ax, {}, layers, {}, {});
}

// ---- reading a plane certificate back (for plane merge) -------------------------------------------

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
  for (int i = 0; i < 6; ++i)
    if (k == plane_kind_text(static_cast<plane_kind>(i))) return static_cast<plane_kind>(i);
  bad("unknown box kind '" + k + "'");
}
plane_box<idouble> box_of(const json::value& v) {
  plane_box<idouble> x{exact_pair_of(v, "a"), exact_pair_of(v, "b")};
  x.kind = kind_of(text_of(v, "kind"));
  if (x.kind == plane_kind::zero_curve) {
    x.bottom_sign = static_cast<int>(integer_of(v, "bottom_sign"));
    const auto m = field(v, "meets_resonance").as_bool();
    if (!m || (x.bottom_sign != 1 && x.bottom_sign != -1)) bad("a zero_curve box without bottom_sign +-1 or meets_resonance");
    x.meets_resonance = *m;
  }
  return x;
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
  o.b_max = exact_double(set, "b_max");
  const json::value& rect = field(j, "rectangle");
  r.a_range = exact_pair_of(rect, "a");
  r.b_range = exact_pair_of(rect, "b");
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
  return r;
}

}  // namespace diskcert
