#pragma once
// A small SVG line-plot writer for the figures diskcert emits (error against time, diagrams).
// Coordinates are plain doubles: the figures illustrate certified numbers (the CSV beside each
// figure carries the rigorous values), they are not themselves certificates.
#include <array>
#include <string>
#include <vector>

namespace diskcert {

struct svg_series {
  std::string label;
  std::string colour = "#000000";
  std::string dash;   // stroke-dasharray, empty for solid
  bool markers = true;
  std::vector<std::pair<double, double>> points;  // in data coordinates (after any log)
  double width = 1.6;  // stroke width in pixels
};

struct svg_axes {
  std::string title, x_label, y_label;
  std::string subtitle;  // a small line under the title (e.g. which run produced the figure), or empty
  std::string id;        // prefix of the SVG ids (clip path, patterns): distinct for plots composed into one figure
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  bool x_log10 = false, y_log10 = false;  // tick labels as 10^k (the data are already log10)
  int width = 820, height = 560;
  int legend_width = 230;  // right margin, where the legend goes
};

// Filled areas and boxes drawn under the line series (a diagram's hatched regions, box chains).
struct svg_polygon {
  std::string label;   // legend entry (empty: none)
  std::string fill = "#cccccc";
  bool hatched = false;  // diagonal hatching in `fill` instead of a solid fill
  std::vector<std::pair<double, double>> points;
};
struct svg_boxes {
  std::string label;
  std::string colour = "#000000";
  std::vector<std::array<double, 4>> boxes;  // x_lo, x_hi, y_lo, y_hi in data coordinates
};
struct svg_text {
  double x, y;
  std::string text;
};

// Fits the ranges to the data (with a margin), whole decades on log axes.
void fit_axes(svg_axes& ax, const std::vector<svg_series>& series);

std::string render_line_plot(const svg_axes& ax, const std::vector<svg_series>& series);
// The same frame with polygons, then boxes, then line series, then labels; everything clipped to
// the frame.  Boxes are drawn at least 1 pixel wide and high so thin ones stay visible.  What lies
// wholly outside the frame (widened by a pixel) is not written: boxes outside it are dropped, polygons
// are clipped to it, line series are cut to the runs of their segments that meet it (the picture is
// the one the clip path shows; zoomed insets of large data stay small).
std::string render_plot(const svg_axes& ax, const std::vector<svg_polygon>& polygons, const std::vector<svg_boxes>& boxes,
                        const std::vector<svg_series>& series, const std::vector<svg_text>& labels);

// Plots side by side and below each other in one SVG: each (svg, x, y) placed at its offset.
struct svg_panel {
  std::string svg;
  double x = 0, y = 0;
};
std::string compose_svg(const std::vector<svg_panel>& panels, double width, double height);

// One colour per meaning, the same in every figure, told apart also in grey scale (luminance from
// light to dark: stable, delta = 0, excluded, resonance, section, the border black; any two differ by
// at least 0.1 in luminance).
namespace palette {
inline constexpr const char* stable = "#b8e186";      // certified stable (delta != 0): light green
inline constexpr const char* delta_zero = "#e69f00";  // delta = 0: its boxes and the dashed curve: orange
inline constexpr const char* delta_zero_line = "#995f00";
inline constexpr const char* resonance = "#0072b2";   // the resonance curves A = 0 and their boxes: blue
inline constexpr const char* section = "#a50026";     // instability sections (certified): dark red, thick
inline constexpr const char* border = "#000000";      // |A| = 1 and the undecided boxes: black
inline constexpr const char* excluded = "#808080";    // boxes at the boundary of S: grey
}  // namespace palette

// Writes text to path: util/output.hpp write_output_file (this name is kept for its callers).
void write_file_atomically(const std::string& path, const std::string& text);

std::string xml_escape(const std::string& s);

}  // namespace diskcert
