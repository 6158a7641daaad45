// diskcert plane: the plane of one stability region certified box by box (plane/plane.hpp), one tile
// of it (--tiles N --tile I), or the merge of a directory of tile certificates (plane/merge.hpp).
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "certify/certify.hpp"
#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "plane/merge.hpp"
#include "report/plane_report.hpp"
#include "report/svg_plot.hpp"
#include "util/input.hpp"

namespace diskcert {

namespace {

std::string tile_file_name(const plane_options& o) {
  return "plane_region" + std::to_string(o.region) + "_tile" + std::to_string(o.tile) + "of" + std::to_string(o.tiles) + ".json";
}

void write_into(const std::string& dir, const std::string& name, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw io_error("cannot create " + dir + ": " + ec.message());
  write_file_atomically(dir + "/" + name, text);
}

plane_options parse_plane_options(const option_map& o) {
  if (!o.has("region")) throw usage_error("--region L is required");
  plane_options po;
  po.region = static_cast<int>(parse_integer(*o.get("region"), 1, 1000, "--region"));
  set_plane_set(po, o.get("eta").value_or("1e-3"), o.get("b-min").value_or("1e-3"), o.get("b-max").value_or("20"));
  if (!(po.b_min < po.b_max)) throw usage_error("--b-min must be below --b-max");
  po.threads = parse_threads(o);
  po.bnb.max_boxes = parse_integer(o.get("max-boxes").value_or("4000000"), 1, 1000000000, "--max-boxes");
  if (o.has("tiles") != o.has("tile")) throw usage_error("--tiles N and --tile I go together");
  if (o.has("tiles")) {
    po.tiles = static_cast<int>(parse_integer(*o.get("tiles"), 1, 100000, "--tiles"));
    po.tile = static_cast<int>(parse_integer(*o.get("tile"), 0, po.tiles - 1, "--tile (0..N-1)"));
    if (!o.has("out")) throw usage_error("--tiles needs --out DIR: a tile's certificate is what plane merge reads");
  }
  return po;
}

// plane merge DIR [--out FILE] [--format text|json]: every plane_region*_tile*of*.json in DIR.
int cmd_plane_merge(const std::vector<std::string>& args, std::ostream& out) {
  if (args.size() < 2 || args[1].rfind("--", 0) == 0) throw usage_error("plane merge DIR: the directory of tile certificates is required");
  const std::string dir = args[1];
  const option_map o(std::vector<std::string>(args.begin() + 2, args.end()), {{"out", true}, {"format", true}});
  const std::string format = o.get("format").value_or("text");
  if (format != "text" && format != "json") throw usage_error("--format must be text or json, got '" + format + "'");
  if (!std::filesystem::is_directory(dir)) throw usage_error("plane merge: '" + dir + "' is not a directory");
  const std::regex name(R"(plane_region[0-9]+_tile[0-9]+of[0-9]+\.json)");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), name)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<plane_result> tiles;
  for (const auto& f : files) {
    std::ifstream in(f);
    if (!in) throw io_error("cannot read " + f.string());
    std::stringstream text;
    text << in.rdbuf();
    try {
      tiles.push_back(read_plane_certificate(json::parse(text.str())));
    } catch (const std::exception& e) {
      throw input_error(f.string() + ": " + e.what());
    }
  }
  const plane_merge_result m = plane_merge(std::move(tiles));
  if (!m.ok()) {
    std::ostringstream why;
    why << "diskcert plane merge: refused: " << plane_merge_status_text(m.status);
    if (m.tile >= 0) why << " (tile " << m.tile << ")";
    if (m.status == plane_merge_status::cover_fails) why << ": " << plane_cover_text(m.cover.status) << " near a = " << exact_hex(mp_real(m.cover.a)) << ", b = " << exact_hex(mp_real(m.cover.b));
    out << why.str() << "\n";
    return 7;
  }
  const std::string target = o.get("out").value_or(dir + "/plane_region" + std::to_string(m.merged.options.region) + ".json");
  write_file_atomically(target, plane_json(m.merged, true).dump() + "\n");
  out << (format == "json" ? plane_json(m.merged, false).dump() + "\n" : plane_text(m.merged));
  return m.merged.certified ? 0 : 5;
}

}  // namespace

int cmd_plane(const std::vector<std::string>& args, std::ostream& out) {
  if (!args.empty() && args[0] == "merge") return cmd_plane_merge(args, out);
  const option_map o(args, {{"region", true}, {"eta", true}, {"b-min", true}, {"b-max", true}, {"threads", true}, {"format", true},
                            {"out", true}, {"max-boxes", true}, {"tiles", true}, {"tile", true}});
  const plane_options po = parse_plane_options(o);
  const std::string format = o.get("format").value_or("text");
  if (format != "text" && format != "json") throw usage_error("--format must be text or json, got '" + format + "'");
  const plane_result r = plane_certify(po);
  if (o.has("out"))
    write_into(*o.get("out"), po.tiles > 1 ? tile_file_name(po) : "plane_region" + std::to_string(po.region) + ".json", plane_json(r, true).dump() + "\n");
  out << (format == "json" ? plane_json(r, false).dump() + "\n" : plane_text(r));
  return r.certified ? 0 : 5;
}

}  // namespace diskcert
