#pragma once
// A small SVG line-plot writer for the figures diskcert emits (error against time, diagrams).
// Coordinates are plain doubles: the figures illustrate certified numbers (the CSV beside each
// figure carries the rigorous values), they are not themselves certificates.
#include <string>
#include <vector>

namespace diskcert {

struct svg_series {
  std::string label;
  std::string colour = "#000000";
  std::string dash;   // stroke-dasharray, empty for solid
  bool markers = true;
  std::vector<std::pair<double, double>> points;  // in data coordinates (after any log)
};

struct svg_axes {
  std::string title, x_label, y_label;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  bool x_log10 = false, y_log10 = false;  // tick labels as 10^k (the data are already log10)
  int width = 820, height = 560;
};

// Fits the ranges to the data (with a margin), whole decades on log axes.
void fit_axes(svg_axes& ax, const std::vector<svg_series>& series);

std::string render_line_plot(const svg_axes& ax, const std::vector<svg_series>& series);

// Writes text to path via a temporary file and a rename: never half a file.
void write_file_atomically(const std::string& path, const std::string& text);

std::string xml_escape(const std::string& s);

}  // namespace diskcert
