#include "report/svg_plot.hpp"
#include "util/input.hpp"
#include "util/output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace diskcert {

std::string xml_escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '&': r += "&amp;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

void write_file_atomically(const std::string& path, const std::string& text) { write_output_file(path, text); }

void fit_axes(svg_axes& ax, const std::vector<svg_series>& series) {
  double xl = std::numeric_limits<double>::infinity(), xh = -xl, yl = xl, yh = -xl;
  for (const auto& s : series)
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      xl = std::min(xl, x); xh = std::max(xh, x); yl = std::min(yl, y); yh = std::max(yh, y);
    }
  if (!(xl <= xh)) { xl = 0; xh = 1; }
  if (!(yl <= yh)) { yl = 0; yh = 1; }
  const auto pad = [](double& lo, double& hi, bool decades) {
    if (decades) { lo = std::floor(lo); hi = std::ceil(hi); if (lo == hi) hi = lo + 1; return; }
    const double m = (hi - lo) * 0.05 + (hi == lo ? 0.5 : 0.0);
    lo -= m; hi += m;
  };
  pad(xl, xh, ax.x_log10);
  pad(yl, yh, ax.y_log10);
  ax.x_lo = xl; ax.x_hi = xh; ax.y_lo = yl; ax.y_hi = yh;
}

namespace {
std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", x);
  return b;
}
// A tenth of a pixel without trailing zeros ("1", "5.4", "362.2"): coordinates of a box path.
std::string short_num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", x);
  std::string t = b;
  while (t.back() == '0') t.pop_back();
  if (t.back() == '.') t.pop_back();
  return t == "-0" ? "0" : t;
}
// Boxes in pixels (x, y of the top left corner, width, height; at least 1 px each way), those of one
// column (the same x and width to a tenth of a pixel) that touch or overlap vertically merged into one:
// the union drawn is the same.
// The plot's frame in pixels, widened by a pixel: what lies wholly outside it is clipped away by the
// frame's clipPath, so it is not written (the picture is the same, the file smaller).
struct pixel_frame {
  double x0, x1, y0, y1;
  bool meets(double a0, double a1, double b0, double b1) const {
    return std::max(a0, a1) >= x0 && std::min(a0, a1) <= x1 && std::max(b0, b1) >= y0 && std::min(b0, b1) <= y1;
  }
  bool inside(double x, double y, int edge) const {
    switch (edge) {
      case 0: return x >= x0;
      case 1: return x <= x1;
      case 2: return y >= y0;
      default: return y <= y1;
    }
  }
};

// A polygon clipped to the frame (Sutherland-Hodgman: exact for any polygon against a rectangle, the
// result possibly with zero-width edges along the frame, which fill nothing).
std::vector<std::pair<double, double>> clip_polygon(std::vector<std::pair<double, double>> poly, const pixel_frame& f) {
  for (int edge = 0; edge < 4 && !poly.empty(); ++edge) {
    std::vector<std::pair<double, double>> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const auto p = poly[i], q = poly[(i + 1) % poly.size()];
      const bool pin = f.inside(p.first, p.second, edge), qin = f.inside(q.first, q.second, edge);
      if (pin) out.push_back(p);
      if (pin != qin) {
        const double c = edge == 0 ? f.x0 : edge == 1 ? f.x1 : edge == 2 ? f.y0 : f.y1;
        const double t = edge < 2 ? (c - p.first) / (q.first - p.first) : (c - p.second) / (q.second - p.second);
        out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
      }
    }
    poly = std::move(out);
  }
  return poly;
}

// A polyline cut into the runs of its segments that meet the frame (a segment whose bounding box misses
// the frame is invisible).
std::vector<std::vector<std::pair<double, double>>> clip_polyline(const std::vector<std::pair<double, double>>& pts, const pixel_frame& f) {
  std::vector<std::vector<std::pair<double, double>>> runs;
  bool open = false;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto p = pts[i], q = pts[i + 1];
    if (!f.meets(p.first, q.first, p.second, q.second)) { open = false; continue; }
    if (!open) runs.push_back({p});
    runs.back().push_back(q);
    open = true;
  }
  if (pts.size() == 1 && f.meets(pts[0].first, pts[0].first, pts[0].second, pts[0].second)) runs.push_back(pts);
  return runs;
}

template <class FX, class FY>
std::vector<std::array<double, 4>> merged_pixel_boxes(const std::vector<std::array<double, 4>>& boxes, const FX& X, const FY& Y,
                                                       const pixel_frame& frame) {
  std::vector<std::array<double, 4>> px;  // x0, x1, y0, y1 (y0 < y1: pixels grow downwards)
  for (const auto& b : boxes) {
    const double x0 = std::round(X(b[0]) * 10) / 10, y0 = Y(b[3]);
    const std::array<double, 4> q{x0, x0 + std::max(1.0, std::round((X(b[1]) - X(b[0])) * 10) / 10), y0, y0 + std::max(1.0, Y(b[2]) - y0)};
    if (frame.meets(q[0], q[1], q[2], q[3])) px.push_back(q);  // a box outside the frame is clipped away: not written
  }
  std::sort(px.begin(), px.end());
  std::vector<std::array<double, 4>> merged;
  for (const auto& p : px) {
    if (!merged.empty() && merged.back()[0] == p[0] && merged.back()[1] == p[1] && p[2] <= merged.back()[3] + 0.05)
      merged.back()[3] = std::max(merged.back()[3], p[3]);
    else
      merged.push_back(p);
  }
  std::vector<std::array<double, 4>> out;
  for (const auto& q : merged) out.push_back({q[0], q[2], q[1] - q[0], q[3] - q[2]});
  return out;
}

std::string tick_label(double v, bool log10) {
  char b[32];
  if (log10) std::snprintf(b, sizeof b, "1e%d", static_cast<int>(std::lround(v)));
  else std::snprintf(b, sizeof b, "%g", v);
  return b;
}
std::vector<double> ticks(double lo, double hi, bool log10) {
  std::vector<double> t;
  if (log10) {  // whole decades at a round step, multiples of the step
    double step = 1;
    for (double c : {1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
      step = c;
      if ((hi - lo) / c <= 12) break;
    }
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9; v += step) t.push_back(v);
    return t;
  }
  const double raw = (hi - lo) / 8;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / p < 2 ? 2 * p : (raw / p < 5 ? 5 * p : 10 * p);
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) t.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}
}  // namespace

std::string compose_svg(const std::vector<svg_panel>& panels, double width, double height) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height) << "\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const auto& p : panels) s << "<g transform=\"translate(" << num(p.x) << "," << num(p.y) << ")\">\n" << p.svg << "</g>\n";
  s << "</svg>\n";
  return s.str();
}

std::string render_line_plot(const svg_axes& ax, const std::vector<svg_series>& series) { return render_plot(ax, {}, {}, series, {}); }

std::string render_plot(const svg_axes& ax, const std::vector<svg_polygon>& polygons, const std::vector<svg_boxes>& boxes,
                        const std::vector<svg_series>& series, const std::vector<svg_text>& labels) {
  const double L = 80, R = ax.legend_width, T = 40, B = 60;
  const double W = ax.width - L - R, H = ax.height - T - B;
  const auto X = [&](double x) { return L + (x - ax.x_lo) / (ax.x_hi - ax.x_lo) * W; };
  const auto Y = [&](double y) { return T + H - (y - ax.y_lo) / (ax.y_hi - ax.y_lo) * H; };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << ax.width << "\" height=\"" << ax.height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<defs><clipPath id=\"" << ax.id << "frame\"><rect x=\"" << num(L) << "\" y=\"" << num(T) << "\" width=\"" << num(W) << "\" height=\"" << num(H) << "\"/></clipPath>\n";
  for (size_t i = 0; i < polygons.size(); ++i)
    if (polygons[i].hatched)
      s << "<pattern id=\"" << ax.id << "hatch" << i << "\" width=\"8\" height=\"8\" patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\">"
        << "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" stroke=\"" << polygons[i].fill << "\" stroke-width=\"1.5\"/></pattern>\n";
  s << "</defs>\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << num(L + W / 2) << "\" y=\"" << (ax.subtitle.empty() ? 22 : 17) << "\" text-anchor=\"middle\" font-size=\"15\">" << xml_escape(ax.title) << "</text>\n";
  if (!ax.subtitle.empty())
    s << "<text x=\"" << num(L + W / 2) << "\" y=\"33\" text-anchor=\"middle\" font-size=\"10\" fill=\"#555555\">" << xml_escape(ax.subtitle) << "</text>\n";
  for (double v : ticks(ax.x_lo, ax.x_hi, ax.x_log10)) {
    s << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(T) << "\" x2=\"" << num(X(v)) << "\" y2=\"" << num(T + H)
      << "\" stroke=\"#dddddd\"/>\n";
    s << "<text x=\"" << num(X(v)) << "\" y=\"" << num(T + H + 16) << "\" text-anchor=\"middle\">" << tick_label(v, ax.x_log10) << "</text>\n";
  }
  for (double v : ticks(ax.y_lo, ax.y_hi, ax.y_log10)) {
    s << "<line x1=\"" << num(L) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(L + W) << "\" y2=\"" << num(Y(v))
      << "\" stroke=\"#dddddd\"/>\n";
    s << "<text x=\"" << num(L - 6) << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">" << tick_label(v, ax.y_log10) << "</text>\n";
  }
  s << "<text x=\"" << num(L + W / 2) << "\" y=\"" << num(ax.height - 18) << "\" text-anchor=\"middle\">" << xml_escape(ax.x_label) << "</text>\n";
  s << "<text transform=\"translate(20," << num(T + H / 2) << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(ax.y_label) << "</text>\n";
  s << "<g clip-path=\"url(#" << ax.id << "frame)\">\n";
  const pixel_frame frame{L - 1, L + W + 1, T - 1, T + H + 1}, marker_frame{L - 3, L + W + 3, T - 3, T + H + 3};
  for (size_t i = 0; i < polygons.size(); ++i) {
    std::vector<std::pair<double, double>> px;
    for (const auto& [x, y] : polygons[i].points) px.push_back({X(x), Y(y)});
    px = clip_polygon(std::move(px), frame);
    if (px.size() < 3) continue;
    std::string pts;
    for (const auto& [x, y] : px) pts += num(x) + "," + num(y) + " ";
    const std::string fill = polygons[i].hatched ? "url(#" + ax.id + "hatch" + std::to_string(i) + ")" : polygons[i].fill;
    s << "<polygon fill=\"" << fill << "\" stroke=\"none\" points=\"" << pts << "\"/>\n";
  }
  // the boxes of one kind as one path (a rectangle per box, at least 1 px wide and high): overlapping
  // boxes are filled once, and the file stays small
  for (const auto& bx : boxes) {
    if (bx.boxes.empty()) continue;
    s << "<path fill=\"" << bx.colour << "\" fill-opacity=\"0.35\" stroke=\"none\" d=\"";
    for (const auto& [x0, y0, w, h] : merged_pixel_boxes(bx.boxes, X, Y, frame))
      s << "M" << short_num(x0) << " " << short_num(y0) << "h" << short_num(w) << "v" << short_num(h) << "h-" << short_num(w) << "z";
    s << "\"/>\n";
  }
  for (const auto& se : series) {
    std::vector<std::pair<double, double>> px;
    for (const auto& [x, y] : se.points)
      if (std::isfinite(x) && std::isfinite(y)) px.push_back({X(x), Y(y)});
    const std::string dash = se.dash.empty() ? "" : " stroke-dasharray=\"" + se.dash + "\"";
    for (const auto& run : clip_polyline(px, frame)) {
      std::string pts;
      for (const auto& [x, y] : run) pts += num(x) + "," + num(y) + " ";
      s << "<polyline fill=\"none\" stroke=\"" << se.colour << "\" stroke-width=\"" << num(se.width) << "\"" << dash << " points=\"" << pts << "\"/>\n";
    }
    if (se.markers)
      for (const auto& [x, y] : se.points)
        if (std::isfinite(x) && std::isfinite(y) && marker_frame.meets(X(x), X(x), Y(y), Y(y)))
          s << "<circle cx=\"" << num(X(x)) << "\" cy=\"" << num(Y(y)) << "\" r=\"2.5\" fill=\"" << se.colour << "\"/>\n";
  }
  for (const auto& t : labels)
    s << "<text x=\"" << num(X(t.x)) << "\" y=\"" << num(Y(t.y)) << "\" text-anchor=\"middle\" font-size=\"16\">" << xml_escape(t.text) << "</text>\n";
  s << "</g>\n";
  s << "<rect x=\"" << num(L) << "\" y=\"" << num(T) << "\" width=\"" << num(W) << "\" height=\"" << num(H)
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  double ly = T + 10;
  const auto legend = [&](const std::string& label, const std::string& swatch) {
    if (label.empty()) return;
    s << swatch;
    s << "<text x=\"" << num(L + W + 48) << "\" y=\"" << num(ly + 4) << "\">" << xml_escape(label) << "</text>\n";
    ly += 18;
  };
  for (size_t i = 0; i < polygons.size(); ++i) {
    const std::string fill = polygons[i].hatched ? "url(#" + ax.id + "hatch" + std::to_string(i) + ")" : polygons[i].fill;
    legend(polygons[i].label, "<rect x=\"" + num(L + W + 12) + "\" y=\"" + num(ly - 6) + "\" width=\"30\" height=\"12\" fill=\"" + fill + "\" stroke=\"#888888\"/>\n");
  }
  for (const auto& bx : boxes)
    legend(bx.label, "<rect x=\"" + num(L + W + 12) + "\" y=\"" + num(ly - 4) + "\" width=\"30\" height=\"10\" fill=\"" + bx.colour + "\" fill-opacity=\"0.6\" stroke=\"" + bx.colour + "\"/>\n");
  for (const auto& se : series) {
    const std::string dash = se.dash.empty() ? "" : " stroke-dasharray=\"" + se.dash + "\"";
    const std::string marker = se.markers ? "<circle cx=\"" + num(L + W + 27) + "\" cy=\"" + num(ly) + "\" r=\"2.5\" fill=\"" + se.colour + "\"/>\n" : "";
    legend(se.label, "<line x1=\"" + num(L + W + 12) + "\" y1=\"" + num(ly) + "\" x2=\"" + num(L + W + 42) + "\" y2=\"" + num(ly) + "\" stroke=\"" + se.colour +
                         "\" stroke-width=\"" + num(se.width) + "\"" + dash + "/>\n" + marker);
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace diskcert
