// diskcert plane: the plane of one stability region certified box by box (plane/plane.hpp), one tile
// of it (--tiles N --tile I), or the merge of a directory of tile certificates (plane/merge.hpp).
#include <chrono>
#include <filesystem>
#include <regex>
#include <sstream>

#include "plane/plane.hpp"
#include "check/plane_reader.hpp"
#include "certify/certify.hpp"
#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "plane/merge.hpp"
#include "report/plane_report.hpp"
#include "records/provenance.hpp"
#include "report/svg_plot.hpp"
#include "util/input.hpp"
#include "util/output.hpp"
#include "util/progress.hpp"

namespace diskcert {

namespace {

std::string tile_file_name(const plane_options& o) {
  return "plane_region" + std::to_string(o.region) + "_tile" + std::to_string(o.tile) + "of" + std::to_string(o.tiles) + ".json";
}

// Region, set, threads and work limit (everything but the tiles).
plane_options parse_plane_set(const option_map& o) {
  if (!o.has("region")) throw usage_error("--region L is required");
  plane_options po;
  po.region = static_cast<int>(parse_integer(*o.get("region"), 1, 1000, "--region (this release certifies the plane of regions 1 to 1000)"));
  set_plane_set(po, o.get("eta").value_or("1e-3"), o.get("b-min").value_or("1e-3"), o.get("b-max").value_or("20"));
  if (!po.b_infinite && !(po.b_min < po.b_max)) throw usage_error("--b-min must be below --b-max");
  po.threads = parse_threads(o);
  po.bnb.max_boxes = parse_integer(o.get("max-boxes").value_or("4000000"), 1, 1000000000, "--max-boxes");
  return po;
}

plane_options parse_plane_options(const option_map& o) {
  plane_options po = parse_plane_set(o);
  if (o.has("tiles") != o.has("tile")) throw usage_error("--tiles N and --tile I go together");
  if (o.has("tiles") && po.b_infinite) throw usage_error("--b-max inf is not tiled: the chart beyond b = 20 takes seconds; tile the part below with --b-max 20");
  if (o.has("tiles")) {
    po.tiles = static_cast<int>(parse_integer(*o.get("tiles"), 1, 100000, "--tiles"));
    po.tile = static_cast<int>(parse_integer(*o.get("tile"), 0, po.tiles - 1, "--tile (0..N-1)"));
    if (!o.has("out")) throw usage_error("--tiles needs --out DIR: a tile's certificate is what plane merge reads");
  }
  return po;
}

output_format checked_format(const option_map& o) { return format_option(o, std::array{output_format::text, output_format::json, output_format::md}, output_format::text); }

std::string rendered(const plane_result& r, output_format format) {
  if (format == output_format::json) return plane_json(r, false).dump() + "\n";
  if (format == output_format::md) return plane_markdown(r) + "\n" + provenance_markdown();
  return plane_text(r);
}

plane_result parsed_tile(const std::string& text, const std::string& where) {
  try {
    return read_plane_certificate(json::parse(text));
  } catch (const std::exception& e) {
    throw input_error(where + ": " + e.what());
  }
}

// The merge of tile results (plane/merge.hpp), every box proved again on `threads` threads: the merged
// certificate written to `target`, printed; exit 0 certified, 5 undecided, 7 refused (what fails on out).
// Where a merged certificate is written: the file itself, or plane_regionL.json and .svg in a directory.
struct merge_target {
  enum class kind { file, directory } into;
  std::string path;
};

int merge_and_print(std::vector<plane_result> tiles, const std::optional<merge_target>& target, output_format format, int threads, std::ostream& out) {
  const plane_merge_result m = plane_merge(std::move(tiles), threads);
  if (!m.ok()) {
    std::ostringstream why;
    why << "diskcert plane merge: refused: " << plane_merge_status_text(m.status);
    if (m.tile >= 0) why << " (tile " << m.tile << ")";
    if (m.status == plane_merge_status::cover_fails) why << ": " << plane_cover_text(m.cover.status) << " near a = " << exact_hex(mp_real(m.cover.a)) << ", b = " << exact_hex(mp_real(m.cover.b));
    if (m.box)
      why << ": the " << plane_kind_text(m.box->kind) << " box a in [" << exact_hex(mp_real(m.box->a.lower())) << ", " << exact_hex(mp_real(m.box->a.upper())) << "], b in ["
          << exact_hex(mp_real(m.box->b.lower())) << ", " << exact_hex(mp_real(m.box->b.upper())) << "]";
    out << why.str() << "\n";
    return 7;
  }
  if (target && target->into == merge_target::kind::directory) {
    const std::string stem = "plane_region" + std::to_string(m.merged.options.region);
    write_into(target->path, stem + ".json", plane_json(m.merged, true).dump() + "\n");
    write_into(target->path, stem + ".svg", plane_svg(m.merged));
  } else if (target) {
    write_output_file(target->path, plane_json(m.merged, true).dump() + "\n");
  }
  out << rendered(m.merged, format);
  return m.merged.certified ? 0 : 5;
}

// plane merge DIR [--out FILE] [--format text|json|md]: every plane_region*_tile*of*.json in DIR.
int cmd_plane_merge(const std::vector<std::string>& args, std::ostream& out) {
  if (args.size() < 2 || args[1].rfind("--", 0) == 0) throw usage_error("plane merge DIR: the directory of tile certificates is required");
  const std::string dir = args[1];
  const option_map o(std::vector<std::string>(args.begin() + 2, args.end()), {{"out", true}, {"format", true}, {"threads", true}});
  const int threads = parse_threads(o);
  const output_format format = checked_format(o);
  if (!std::filesystem::is_directory(dir)) throw usage_error("plane merge: '" + dir + "' is not a directory");
  const std::regex name(R"(plane_region[0-9]+_tile[0-9]+of[0-9]+\.json)");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), name)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<plane_result> tiles;
  for (const auto& f : files) tiles.push_back(parsed_tile(read_text_file(f.string()), f.string()));
  if (o.has("out")) return merge_and_print(std::move(tiles), merge_target{merge_target::kind::file, *o.get("out")}, format, threads, out);
  return merge_and_print(std::move(tiles), merge_target{merge_target::kind::directory, dir}, format, threads, out);
}

plane_tile_driver& tile_driver() {
  static plane_tile_driver d;
  return d;
}

// Under a tile driver: the run split into --tiles N (default: one tile per column), each tile's
// certificate computed where the driver puts it; on the process that gets them all, each written to
// --out DIR (if given) as plane_regionL_tileIofN.json and the set merged as plane merge does.
int run_driven(plane_options po, const option_map& o, output_format format, std::ostream& out) {
  if (po.b_infinite) throw usage_error("--b-max inf is not distributed: the chart beyond b = 20 takes seconds; distribute the part below with --b-max 20");
  if (o.has("tile")) throw usage_error("--tile I is for one tile run alone; under an MPI launcher the tiles are handed out (give --tiles N only)");
  po.tiles = o.has("tiles") ? static_cast<int>(parse_integer(*o.get("tiles"), 1, 100000, "--tiles")) : 32;
  const int merge_threads = parse_threads(o);  // the merge proves every box again: every core (or --threads) of the merging process
  if (!o.has("threads")) po.threads = 1;  // one process per core
  const auto tile = [po](int i) {
    plane_options t = po;
    t.tile = i;
    return plane_json(plane_certify(t), true).dump() + "\n";
  };
  const std::optional<std::vector<std::string>> texts = tile_driver()(po.tiles, tile);
  if (!texts) return 0;  // this process computed tiles only; the one that merges prints
  std::vector<plane_result> tiles;
  for (size_t i = 0; i < texts->size(); ++i) {
    po.tile = static_cast<int>(i);
    if (o.has("out")) write_into(*o.get("out"), tile_file_name(po), (*texts)[i]);
    tiles.push_back(parsed_tile((*texts)[i], "tile " + std::to_string(i)));
  }
  std::optional<merge_target> target;
  if (o.has("out")) target = merge_target{merge_target::kind::directory, *o.get("out")};
  return merge_and_print(std::move(tiles), target, format, merge_threads, out);
}

}  // namespace

void set_plane_tile_driver(plane_tile_driver d) { tile_driver() = std::move(d); }
const plane_tile_driver& current_tile_driver() { return tile_driver(); }

int cmd_plane(const std::vector<std::string>& args, std::ostream& out) {
  if (!args.empty() && args[0] == "merge") return cmd_plane_merge(args, out);
  const option_map o(args, {{"region", true}, {"eta", true}, {"b-min", true}, {"b-max", true}, {"threads", true}, {"format", true},
                            {"out", true}, {"max-boxes", true}, {"tiles", true}, {"tile", true}});
  const output_format format = checked_format(o);
  if (tile_driver()) return run_driven(parse_plane_set(o), o, format, out);
  plane_options po = parse_plane_options(o);
  if (o.has("out")) prepare_output_dir(*o.get("out"));  // before the work
  progress_line progress("diskcert plane");
  const auto start = std::chrono::steady_clock::now();
  if (progress.enabled())
    po.bnb.progress = [&](double share, long boxes) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::ostringstream m;
      m << boxes << " boxes, " << static_cast<int>(100 * share) << " % of the area decided";
      if (share > 0.01) m << ", about " << static_cast<long>(s * (1 - share) / share) << " s left (estimate)";
      progress(m.str());
    };
  const plane_result r = plane_certify(po);
  progress.clear();
  if (o.has("out")) {
    const std::string whole = "plane_region" + std::to_string(po.region);
    write_into(*o.get("out"), po.tiles > 1 ? tile_file_name(po) : whole + ".json", plane_json(r, true).dump() + "\n");
    if (po.tiles == 1) write_into(*o.get("out"), whole + ".svg", plane_svg(r));
  }
  out << rendered(r, format);
  return r.certified ? 0 : 5;
}

}  // namespace diskcert
