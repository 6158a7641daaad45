// diskcert diagram: Fig. 3 from certified box chains (diagram/diagram.hpp), written to DIR:
// diagram.svg (and diagram.png where rsvg-convert is installed), diagram_boxes.csv, diagram.md,
// then the report index of DIR.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <cmath>

#include "check/plane_reader.hpp"
#include "cli/cli.hpp"
#include "report/diagram_report.hpp"
#include "interval/decimal.hpp"
#include "report/plane_report.hpp"
#include "report/report_index.hpp"
#include "report/svg_plot.hpp"
#include "util/input.hpp"
#include "util/progress.hpp"
#include "util/output.hpp"

namespace fs = std::filesystem;

namespace diskcert {

namespace {
// Every plane certificate in dir (a plane claim's NAME.boxes.json, plane --out's plane_regionL.json;
// not the tiles, which a merged certificate covers), in name order, as shadings.
std::vector<plane_shading> plane_shadings(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw usage_error("--plane: '" + dir.string() + "' is not a directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ".json" && n.find("_tile") == std::string::npos) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<plane_shading> out;
  for (const auto& f : files) {
    const std::string text = read_text_file(f.string());
    if (text.find("\"box_list\"") == std::string::npos || text.find("\"set_exact\"") == std::string::npos) continue;  // not a plane certificate
    try {
      out.push_back(shading_of(read_plane_certificate(json::parse(text)), f.filename().string()));
    } catch (const std::exception& e) {
      throw input_error(f.string() + ": " + e.what());
    }
  }
  return out;
}
}  // namespace

int cmd_diagram(const std::vector<std::string>& args, std::ostream& out) {
  const option_map o(args, {{"regions", true}, {"b-max", true}, {"out", true}, {"threads", true}, {"cells", true}, {"plane", true}});
  diagram_options d;
  d.regions = static_cast<int>(parse_integer(o.get("regions").value_or("3"), 1, 12, "--regions"));
  const std::string bmax = o.get("b-max").value_or("2.5");
  d.b_max = parse_decimal(bmax, 0.1, std::nextafter(20.0, 21.0), "--b-max");  // the drawing range only: every box is certified whatever its value
  d.threads = parse_threads(o);
  d.cells = static_cast<int>(parse_integer(o.get("cells").value_or("160"), 4, 4096, "--cells"));
  const fs::path dir = o.get("out").value_or("reports");
  progress_line progress("diskcert diagram");
  if (progress.enabled()) d.progress = [&](const std::string& m) { progress(m); };
  const std::vector<plane_shading> planes = o.has("plane") ? plane_shadings(*o.get("plane")) : std::vector<plane_shading>{};  // bad input: nothing written
  prepare_output_dir(dir.string());  // before any work
  diagram_result r = make_diagram(d);
  r.planes = planes;
  progress.clear();
  write_output_file((dir / "diagram.svg").string(), diagram_svg(r));
  write_output_file((dir / "diagram_boxes.csv").string(), diagram_csv(r));
  write_output_file((dir / "diagram.md").string(), diagram_markdown(r));
  write_output_file((dir / "diagram.json").string(), diagram_json(r).dump(-1) + "\n");  // compact: thousands of boxes
  // PNG where a converter is installed (optional: the SVG is the figure)
  bool png = false;
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
    const std::string tmp = (dir / "diagram.png.tmp").string(), cmd = "rsvg-convert -o '" + tmp + "' '" + (dir / "diagram.svg").string() + "' 2>/dev/null";
    if (std::system(cmd.c_str()) == 0 && fs::exists(tmp)) {
      fs::rename(tmp, dir / "diagram.png");
      png = true;
    } else {
      std::error_code ec;
      fs::remove(tmp, ec);
    }
  }
  write_report_index(dir.string());
  std::ostringstream s;
  for (const auto& g : r.regions) {
    s << "region " << g.region << ": border " << g.border.boxes.size() << " boxes, resonance " << g.resonance.boxes.size() << ", delta = 0 "
      << g.delta_zero.boxes.size() << " (" << g.delta_zero.start_note.substr(0, g.delta_zero.start_note.find(';')) << ", " << g.delta_zero.end_note << "); "
      << g.sections.size() << " section(s), " << g.crossings.size() << " crossing(s)" << (g.whole_curve_certified ? "" : " [resonance curve NOT fully decided]") << "\n";
  }
  for (const auto& p : r.planes)
    s << "region " << p.region << ": certified-stable area shaded from " << p.source << " (" << p.boxes << " boxes, " << (p.certified ? "certified" : "undecided") << ")\n";
  s << "wrote " << (dir / "diagram.svg").string() << (png ? " (+ .png)" : "") << ", diagram_boxes.csv, diagram.md, diagram.json, index.md, index.html in " << r.seconds << " s\n";
  out << s.str();
  for (const auto& g : r.regions)
    if (!g.whole_curve_certified) return 5;
  return 0;
}

}  // namespace diskcert
