// Fig. 3 drawn, tabled and written as a certificate (diagram_report.hpp).
#include "report/diagram_report.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "diskcert_version.hpp"
#include "interval/decimal.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"
#include "report/certificate.hpp"
#include "report/report_index.hpp"
#include "report/svg_plot.hpp"

namespace diskcert {

namespace {

std::vector<std::array<double, 4>> as_rects(const traced_curve& c) {
  std::vector<std::array<double, 4>> v;
  for (const auto& b : c.boxes) v.push_back({b.a_lo, b.a_hi, b.b_lo, b.b_hi});
  return v;
}

std::vector<std::pair<double, double>> centres(const traced_curve& c) {
  std::vector<std::pair<double, double>> v;
  for (const auto& b : c.boxes) v.emplace_back((b.a_lo + b.a_hi) / 2, (b.b_lo + b.b_hi) / 2);
  return v;
}

std::string outward(double x, bool up) { return up ? format_upper(idouble(x), 17) : format_lower(idouble(x), 17); }

}  // namespace

namespace {

struct diagram_layers {
  std::vector<svg_polygon> polys;
  std::vector<svg_boxes> boxes;
  std::vector<svg_series> lines;
  std::vector<svg_text> labels;
};

// Everything drawn, in data coordinates; `legend`: label the entries (the main plot only).
diagram_layers layers_of(const diagram_result& d, bool legend) {
  diagram_layers g;
  for (size_t i = 0; i < d.planes.size(); ++i)
    g.boxes.push_back({legend && i == 0 ? "certified stable, delta != 0 (plane certificates)" : "", palette::stable, d.planes[i].rects});
  const double top = d.options.b_max * 1.1;
  for (const auto& r : d.regions) {
    const bool lab = legend && r.region == 1;
    const double left = (r.region - 1) * M_PI / 2;
    svg_polygon hatch;
    hatch.label = lab ? "|A| > 1 certified: unstable (first approximation)" : "";
    hatch.fill = "#888888";
    hatch.hatched = true;
    const auto& bx = r.border.boxes;
    if (!bx.empty()) {
      hatch.points.emplace_back(left, r.region == 1 ? bx.front().b_hi : 0.0);
      for (const auto& b : bx) {
        hatch.points.emplace_back(b.a_lo, b.b_hi);
        hatch.points.emplace_back(b.a_hi, b.b_hi);
      }
      hatch.points.emplace_back(bx.back().a_hi, top);
      hatch.points.emplace_back(left, top);
      g.polys.push_back(hatch);
    }
    g.boxes.push_back({lab ? "boxes of the border |A| = 1" : "", "#000000", as_rects(r.border)});
    g.boxes.push_back({lab ? "boxes of the resonance curve A = 0" : "", palette::resonance, as_rects(r.resonance)});
    g.boxes.push_back({lab ? "boxes meeting delta = 0 on every vertical" : "", palette::delta_zero, as_rects(r.delta_zero)});
    g.lines.push_back({lab ? "|A| = 1 (region border)" : "", "#000000", "", false, centres(r.border), 1.4});
    g.lines.push_back({lab ? "resonance curve A = 0 (4 lambda = 2l - 1)" : "", palette::resonance, "", false, centres(r.resonance), 1.4});
    g.lines.push_back({lab ? "delta = 0, joining box centres (dashed)" : "", palette::delta_zero_line, "6,4", false, centres(r.delta_zero), 1.4});
    g.lines.push_back({"", "#000000", "", false, {{r.region * M_PI / 2, 0.0}, {r.region * M_PI / 2, top}}, 1.0});
    for (const auto& pts : r.section_points) {
      svg_series sec{lab ? "instability section (certified)" : "", palette::section, "", false, {}, 4.0};
      for (const auto& p : pts) sec.points.emplace_back(p.a, p.b);
      g.lines.push_back(sec);
    }
    svg_series cross{lab ? "delta = 0 on the resonance curve (certified)" : "", "#000000", "", true, {}, 0.0};
    for (const auto& p : r.crossings) cross.points.emplace_back(p.a, p.b);
    g.lines.push_back(cross);
    if (legend) g.labels.push_back({left + M_PI / 4, d.options.b_max * 0.06, std::to_string(r.region)});
  }
  return g;
}

// The zoomed inset around region r's sections and crossings, or nothing when it has none.
std::optional<svg_axes> inset_axes(const region_diagram& r, int width, int height) {
  double a0 = INFINITY, a1 = -INFINITY, b0 = INFINITY, b1 = -INFINITY;
  for (const auto& pts : r.section_points)
    for (const auto& p : pts) a0 = std::min(a0, p.a), a1 = std::max(a1, p.a), b0 = std::min(b0, p.b), b1 = std::max(b1, p.b);
  for (const auto& p : r.crossings) a0 = std::min(a0, p.a), a1 = std::max(a1, p.a), b0 = std::min(b0, p.b), b1 = std::max(b1, p.b);
  if (!(a0 <= a1 && b0 <= b1)) return std::nullopt;
  const double ma = std::max(0.6 * (a1 - a0), 1e-4), mb = std::max(0.6 * (b1 - b0), 1e-4);
  svg_axes ax;
  ax.title = "region " + std::to_string(r.region) + ": the instability section, zoomed";
  ax.x_label = "a";
  ax.y_label = "b";
  ax.x_lo = a0 - ma, ax.x_hi = a1 + ma, ax.y_lo = b0 - mb, ax.y_hi = b1 + mb;
  ax.width = width, ax.height = height, ax.legend_width = 20;
  ax.id = "inset" + std::to_string(r.region);
  return ax;
}

}  // namespace

std::string diagram_svg(const diagram_result& d) {
  svg_axes ax;
  ax.title = "Stability regions 1-" + std::to_string(d.options.regions) + " of the bouncing disk (Fig. 3), from certified box chains";
  ax.subtitle = "diskcert " DISKCERT_VERSION " (" DISKCERT_GIT_COMMIT "); zoomed insets below: the sections are too short to see at this scale";
  ax.x_label = "a = omega2 (2h/g)^(1/2)";
  ax.y_label = "b = 4g / (omega2^2 R)";
  ax.x_lo = 0;
  ax.x_hi = d.options.regions * M_PI / 2;
  ax.y_lo = 0;
  ax.y_hi = d.options.b_max;
  ax.width = 1250;
  ax.legend_width = 380;
  ax.height = 620;
  ax.id = "main";
  const diagram_layers main = layers_of(d, true), plain = layers_of(d, false);
  std::vector<svg_panel> panels{{render_plot(ax, main.polys, main.boxes, main.lines, main.labels), 0, 0}};
  const int per_row = 3, iw = ax.width / per_row, ih = 340;
  int k = 0;
  for (const auto& r : d.regions) {
    const auto in = inset_axes(r, iw, ih);
    if (!in) continue;
    panels.push_back({render_plot(*in, plain.polys, plain.boxes, plain.lines, {}), static_cast<double>((k % per_row) * iw),
                      static_cast<double>(ax.height + (k / per_row) * ih)});
    ++k;
  }
  return compose_svg(panels, ax.width, ax.height + ((k + per_row - 1) / per_row) * ih);
}

std::string diagram_csv(const diagram_result& d) {
  std::ostringstream s;
  s << "# diskcert diagram: certified boxes (ends rounded outward). kind: border (|A| = 1), resonance (A = 0), delta_zero (delta changes sign on every vertical of the box),\n"
    << "# section_end / crossing (certified points on the resonance curve, MPFR)\n"
    << "kind,region,a_lo,a_hi,b_lo,b_hi\n";
  for (const auto& r : d.regions) {
    for (const traced_curve* c : {&r.border, &r.resonance, &r.delta_zero})
      for (const auto& b : c->boxes)
        s << c->kind << "," << r.region << "," << outward(b.a_lo, false) << "," << outward(b.a_hi, true) << "," << outward(b.b_lo, false) << ","
          << outward(b.b_hi, true) << "\n";
    for (const auto& [L, R] : r.sections)
      for (const diagram_point* p : {&L, &R}) s << "section_end," << r.region << "," << p->a_lo << "," << p->a_hi << "," << p->b_lo << "," << p->b_hi << "\n";
    for (const auto& p : r.crossings) s << "crossing," << r.region << "," << p.a_lo << "," << p.a_hi << "," << p.b_lo << "," << p.b_hi << "\n";
  }
  return s.str();
}

json::value diagram_json(const diagram_result& d) {
  json::array regions;
  for (const auto& r : d.regions) {
    json::array chains;
    for (const traced_curve* c : {&r.border, &r.resonance, &r.delta_zero}) {
      json::array boxes;
      for (const auto& b : c->boxes)
        boxes.push_back(json::object{{"a_lo", exact_hex(mp_real(b.a_lo))}, {"a_hi", exact_hex(mp_real(b.a_hi))},
                                     {"b_lo", exact_hex(mp_real(b.b_lo))}, {"b_hi", exact_hex(mp_real(b.b_hi))}});
      // the tracer's notes on where and why a chain stops are in diagram.md only: the checker derives neither
      chains.push_back(json::object{{"kind", c->kind}, {"guarantee", c->guarantee}, {"gaps", c->gaps}, {"boxes", boxes}});
    }
    regions.push_back(json::object{{"region", r.region}, {"chains", chains}, {"resonance_certificate", certify_json(r.resonance_certificate)}});
  }
  return json::object{{"kind", "diagram"},
                      {"box_arithmetic", interval_traits<idouble>::name},
                      {"regions", regions},
                      {"software", software_json()},
                      {"run", run_json()},
                      {"seconds", d.seconds}};
}

std::string diagram_markdown(const diagram_result& d) {
  std::ostringstream s;
  s << "# Fig. 3 from certified box chains\n\n![diagram](diagram.svg)\n\n"
    << "Regions 1-" << d.options.regions << ", b in (0, " << d.options.b_max << "]. Boxes in `diagram_boxes.csv` (ends rounded outward). "
    << "Box chains in double intervals; sections and crossings certified in MPFR (brackets of width <= 1e-12). Total " << d.seconds << " s.\n\n";
  for (const auto& r : d.regions) {
    s << "## Region " << r.region << "\n\n| curve | boxes | guarantee | from | to |\n|---|---|---|---|---|\n";
    for (const traced_curve* c : {&r.border, &r.resonance, &r.delta_zero})
      s << "| " << c->kind << " | " << c->boxes.size() << " | " << md_cell(c->guarantee) << " | " << md_cell(c->start_note) << " | " << md_cell(c->end_note) << " |\n";
    s << "\nResonance curve on b in [0.05, " << d.options.b_max << "]: "
      << (r.whole_curve_certified ? "decided box by box" : std::to_string(r.undecided_boxes) + " undecided boxes (not certified)") << ", " << r.sections.size()
      << " instability section(s):\n\n";
    for (const auto& [L, R] : r.sections)
      s << "- from b in [" << L.b_lo << ", " << L.b_hi << "] (a in [" << L.a_lo << ", " << L.a_hi << "]) to b in [" << R.b_lo << ", " << R.b_hi << "] (a in ["
        << R.a_lo << ", " << R.a_hi << "])\n";
    s << "\ndelta = 0 crosses the resonance curve at:\n\n";
    for (const auto& p : r.crossings) s << "- b in [" << p.b_lo << ", " << p.b_hi << "], a in [" << p.a_lo << ", " << p.a_hi << "]\n";
    s << "\n";
  }
  if (!d.planes.empty()) {
    s << "## The certified-stable area (shaded green)\n\nFrom the plane certificates read (`diskcert plane`, the `plane` claims): every shaded box "
         "has delta != 0 on the whole box, so orbital stability by (6.8) off the resonance curve. Outside each certificate's set S = {|A| <= 1 - eta, "
         "b_min <= b <= b_max} nothing is shaded, and nothing is claimed there.\n\n| region | certificate | eta | b_min | b_max | verdict | stable boxes | their area |\n"
         "|---|---|---|---|---|---|---|---|\n";
    for (const auto& p : d.planes)
      s << "| " << p.region << " | `" << md_cell(p.source) << "` | " << decimal_down(mp_real(p.eta), 6) << " | " << decimal_down(mp_real(p.b_min), 6) << " | " << decimal_up(mp_real(p.b_max), 6) << " | " << (p.certified ? "certified" : "undecided")
        << " | " << p.boxes << " | " << decimal_up(mp_real(p.area), 6) << " |\n";
    s << "\n";
  }
  s << "> **What the picture does not prove**\n>\n"
       "> - that the zeros in a delta = 0 chain form one curve: a chain proves that delta = 0 meets every vertical line of each box (delta changes "
       "sign across every box, on thick edges), not d delta / db != 0\n"
       "> - that delta has no other zeros in the region, or anything between a chain's ends and the region border (the notes say where the chains stop)\n"
       "> - anything above b = " << d.options.b_max << " or, on the resonance curves, below b = 0.05; the stability at the sections' ends "
       "(|delta| = rho) and on the dashed curves (delta = 0), which fourth order cannot decide: `diskcert certify --higher-order` "
       "decides the ends, `diskcert dashed --region L` the dashed curves\n\n"
    << "Every box is rechecked from `diagram.json` (exact ends) by `diskcert check diagram.json`.\n\n"
    << provenance_markdown();
  return s.str();
}

}  // namespace diskcert
