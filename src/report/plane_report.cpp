#include "report/plane_report.hpp"

#include "records/plane_record.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "verify/curve_certificate.hpp"
#include "interval/decimal.hpp"
#include "records/enclosure.hpp"
#include "report/svg_plot.hpp"
#include "util/input.hpp"
#include "report/report_index.hpp"

namespace diskcert {

std::string plane_text(const plane_result& r) {
  std::ostringstream s;
  // the printed set lies inside the one certified: eta and b_min rounded up, b_max down
  s << "diskcert plane: region " << r.options.region << ", S = {|A| <= 1 - " << decimal_for_people(r.options.eta, MPFR_RNDU) << ", "
    << decimal_for_people(r.options.b_min, MPFR_RNDU) << " <= b" << (r.options.b_infinite ? "" : " <= " + decimal_for_people(r.options.b_max, MPFR_RNDD)) << "}: " << (r.certified ? "certified" : "undecided")
    << "\n";
  if (!plane_has_boxes(r.options)) s << "  no boxes in (a, b): the set lies beyond b = 20\n";
  else if (r.options.b_infinite) s << "  boxes in (a, b) for b <= " << decimal_for_people(r.options.b_max, MPFR_RNDD) << ":\n";
  if (r.merged_tiles > 0) s << "  merged from " << r.merged_tiles << " tiles (exact cover of the rectangle checked)\n";
  else if (r.options.tiles > 1)
    s << "  tile " << r.options.tile << " of " << r.options.tiles << ": a in [" << decimal_down(mp_real(r.tile_a.lower()), 8) << ", " << decimal_up(mp_real(r.tile_a.upper()), 8) << "]\n";
  if (plane_has_boxes(r.options)) {
    for (size_t k = 0; k < r.count.size(); ++k)
      s << "  " << plane_kind_text(static_cast<plane_kind>(k)) << ": " << r.count[k] << " boxes, area <= " << decimal_up(mp_real(r.area[k]), 6) << "\n";
    s << "  delta = 0 chains: " << r.chains.size() << "\n";
  }
  const auto next = [](const plane_chain_end& e) {
    if (e.next_to.empty()) return std::string("the rectangle's edge");
    std::string t;
    for (plane_kind k : e.next_to) t += (t.empty() ? "" : "/") + std::string(plane_kind_text(k));
    return t;
  };
  for (const auto& c : r.chains)
    s << "    " << c.boxes << " boxes, a in [" << decimal_down(mp_real(c.a_lo), 8) << ", " << decimal_up(mp_real(c.a_hi), 8) << "]"
      << (c.graph ? ", a graph over a" : ", not a graph over a") << "; ends next to " << next(c.left) << " and " << next(c.right) << "\n";
  if (r.large_b) s << large_b_text(*r.large_b);
  s << "  " << r.evaluated << " boxes evaluated in (a, b), " << r.seconds << " s in all" << (r.merged_tiles > 0 ? " (summed over the tiles)" : "") << "\n";
  return s.str();
}

std::string large_b_text(const plane_large_b& c) {
  std::ostringstream s;
  s << "  beyond b = " << decimal_for_people(c.chart.b_from, MPFR_RNDD) << ", in the chart (1/b, tau = (l pi/2 - a) ab) of the large-b limit: "
    << (c.certified ? "certified" : "undecided") << "\n";
  for (size_t k = 0; k < c.count.size(); ++k)
    if (c.count[k] > 0) s << "    " << plane_kind_text(static_cast<plane_kind>(k)) << ": " << c.count[k] << " boxes, area in (1/b, tau) <= " << decimal_up(mp_real(c.area[k]), 6) << "\n";
  s << "    delta = 0 chains: " << c.chains.size() << "; excluded boxes at most 2^-16 wide in tau\n";
  s << "    " << c.evaluated << " boxes evaluated, " << c.seconds << " s\n";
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
    << (o.b_infinite ? std::string(", b_max = inf") : ", b_max >= " + decimal_for_people(o.b_max, MPFR_RNDD)) << " (the decimals asked for were enclosed so that S only grows). **Verdict: "
    << (r.certified ? "certified" : "undecided") << "**: "
    << (r.certified ? "every box of S is stable (delta != 0: orbitally stable by (6.8)), on a resonance curve's box, or crossed by a delta = 0 curve that "
                      "is the graph of one function of a per chain; only boxes meeting the boundary of S are excluded."
                    : "some box is undecided or a chain is not a graph over a, so the claim is not proved on S.")
    << "\n\n";
  if (r.merged_tiles > 0) s << "Merged from " << r.merged_tiles << " tile certificates (exact cover of the rectangle checked).\n\n";
  else if (o.tiles > 1) s << "Tile " << o.tile << " of " << o.tiles << ": a in [" << decimal_down(mp_real(r.tile_a.lower()), 17) << ", " << decimal_up(mp_real(r.tile_a.upper()), 17) << "] only.\n\n";
  if (!plane_has_boxes(o)) s << "No boxes in (a, b): the set lies beyond b = 20, in the chart below.\n\n";
  else s << "| kind | boxes | area (rounded up) | what it proves |\n|---|---|---|---|\n";
  const char* what[6] = {"|A| > 1 - eta on the whole box: outside S",
                         "delta != 0 on the whole box (kappa^4 delta has a certified sign): orbitally stable by (6.8)",
                         "as stable, but A = 0 may meet the box: its points on the resonance curve are decided by the curve's certificate (6.9)",
                         "d(kappa^4 delta)/db != 0 and opposite signs on the bottom and top edges: one zero of delta on each vertical line",
                         "meets the boundary of S (at the boundary resolution): not claimed",
                         "none of these at the smallest width or within the work limit"};
  if (plane_has_boxes(o)) {
    for (size_t k = 0; k < r.count.size(); ++k)
      s << "| " << plane_kind_text(static_cast<plane_kind>(k)) << " | " << r.count[k] << " | " << decimal_up(mp_real(r.area[k]), 6) << " | " << md_cell(what[k]) << " |\n";
    s << "\n## delta = 0 in S: " << r.chains.size() << " chain(s)\n\n";
  }
  if (!r.chains.empty()) {
    s << "| boxes | a from | a to | a graph over a | left end next to | right end next to |\n|---|---|---|---|---|---|\n";
    for (const auto& c : r.chains)
      s << "| " << c.boxes << " | " << plane_decimal_down(c.a_lo) << " | " << plane_decimal_up(c.a_hi) << " | " << (c.graph ? "yes" : "**no**") << " | " << md_cell(ends_text(c.left)) << " | "
        << md_cell(ends_text(c.right)) << " |\n";
    s << "\n";
  }
  if (r.large_b) {
    const plane_large_b& c = *r.large_b;
    s << "## Beyond b = " << decimal_for_people(c.chart.b_from, MPFR_RNDD) << ": the chart of the large-b limit\n\n"
      << "Verdict **" << (c.certified ? "certified" : "undecided") << "**, in the variables 1/b and tau = (l pi/2 - a) ab, which hold every point of S "
      << "beyond b_from (doc/tails.md, section 4). " << c.chains.size() << " delta = 0 chain(s).\n\n| kind | boxes | area in (1/b, tau), rounded up |\n|---|---|---|\n";
    for (size_t k = 0; k < c.count.size(); ++k)
      s << "| " << plane_kind_text(static_cast<plane_kind>(k)) << " | " << c.count[k] << " | " << decimal_up(mp_real(c.area[k]), 6) << " |\n";
    s << "\n**Method beyond b = " << decimal_for_people(c.chart.b_from, MPFR_RNDD) << ".** " << plane_chart_method_text() << ". " << c.evaluated << " boxes evaluated in "
      << c.seconds << " s.\n\n";
  }
  s << "**What lies outside S** is not claimed: |A| > 1 - eta (the first approximation's instability, |A| > 1, and the strip 1 - eta < |A| <= 1 "
       "next to it), b < b_min, b > b_max (none when b_max is inf), the excluded boxes along the boundary of S, and the points of the resonance curves themselves "
       "(the `section` certificates decide those).\n\n";
  s << "**Method.** " << plane_method_text() << ". The function enclosed is kappa^4 delta, kappa^2 = sin 2 pi lambda / sin 2a "
       "(6.3) certified > 0 on every box, which has the signs and zeros of delta. " << r.evaluated << " boxes evaluated in " << r.seconds << " s.\n";
  return s.str();
}

namespace {
// The boxes as coloured layers by kind (outside left white), each rectangle's b-ends mapped by `y`.
std::vector<svg_boxes> kind_layers(const std::vector<plane_box<idouble>>& boxes, double (*y)(double)) {
  const char* colour[6] = {"#ffffff", palette::stable, palette::resonance, palette::delta_zero, palette::excluded, palette::border};
  const char* label[6] = {"", "stable (delta != 0)", "resonance box", "zero_curve (delta = 0 crosses)", "excluded (boundary of S)", "undecided"};
  std::vector<svg_boxes> layers;
  for (size_t k = 1; k < 6; ++k) {
    svg_boxes layer{label[k], colour[k], {}};
    for (auto q : plane_columns(boxes, plane_kind_bit(static_cast<plane_kind>(k)))) {
      q[2] = y(q[2]);
      q[3] = y(q[3]);
      layer.boxes.push_back(q);
    }
    if (!layer.boxes.empty()) layers.push_back(std::move(layer));
  }
  return layers;
}

// A set beyond b = 20 alone: its chart's boxes, x = 1/b, y = tau (= t - 1).
std::string chart_svg(const plane_result& r) {
  const plane_large_b& c = *r.large_b;
  svg_axes ax;
  ax.title = "Region " + std::to_string(r.options.region) + " beyond b = " + decimal_for_people(c.chart.b_from, MPFR_RNDD) + ": the certified chart";
  ax.subtitle = std::string(c.certified ? "certified" : "undecided") + ", " + std::to_string(c.boxes.size()) + " boxes; white: outside S";
  ax.x_label = "1/b";
  ax.y_label = "tau = (l pi/2 - a) ab";
  ax.id = "chart" + std::to_string(r.options.region);
  ax.x_lo = c.chart.beta.lower();
  ax.x_hi = c.chart.beta.upper();
  ax.y_lo = 0;
  ax.y_hi = 1;
  return render_plot(ax, {}, kind_layers(c.boxes, [](double t) { return t - 1; }), {}, {});
}
}  // namespace

std::string plane_svg(const plane_result& r) {
  if (!plane_has_boxes(r.options) && r.large_b) return chart_svg(r);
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
  return render_plot(ax, {}, kind_layers(r.boxes, [](double b) { return std::log10(b); }), {}, {});
}

}  // namespace diskcert
