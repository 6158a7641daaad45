// diskcert regions --from L1 --to L2: the resonance curves of many regions certified one by one
// (regions/regions.hpp), as one regions certificate (report/regions_report.hpp) in text, Markdown, JSON
// or CSV, and with --out DIR as DIR/regions_L1-L2.json, .md, .csv and .svg; a tile of the regions alone
// (--tiles N --tile I), the tiles of a folder merged (regions merge DIR), or the tiles handed out over
// MPI (mpirun, through the tile driver of the plane).
#include <algorithm>
#include <filesystem>
#include <regex>

#include "check/checker.hpp"
#include "cli/cli.hpp"
#include "model/first_approximation.hpp"
#include "records/regions_record.hpp"
#include "regions/regions.hpp"
#include "report/regions_report.hpp"
#include "util/input.hpp"
#include "util/output.hpp"
#include "util/progress.hpp"

namespace diskcert {

namespace {

output_format table_format_option(const option_map& o) {
  return format_option(o, std::array{output_format::text, output_format::json, output_format::md, output_format::csv}, output_format::text);
}

std::string base_name(int from, int to) { return "regions_" + std::to_string(from) + "-" + std::to_string(to); }
std::string tile_name(int from, int to, int tile, int tiles) {
  return base_name(from, to) + "_tile" + std::to_string(tile) + "of" + std::to_string(tiles) + ".json";
}

// Exit 0 when every row is certified (whole curve; the dashed curve, where followed, stable), else 5.
int exit_code_of(const json::value& doc) {
  for (const auto& e : *doc.peek("rows")->as_array()) {
    const json::value& row = *e.peek("row");
    if (!row.peek("whole_curve_certified")->as_bool().value()) return 5;
    const json::value& d = *row.peek("dashed");
    if (!d.is_null() && *d.peek("verdict_along_curve")->as_string() != stability_text(stability::stable)) return 5;
  }
  return 0;
}

void write_table(const json::value& doc, const std::string& dir, const std::string& base) {
  write_into(dir, base + ".json", doc.dump(-1) + "\n");
  write_into(dir, base + ".md", regions_markdown(doc));
  write_into(dir, base + ".csv", regions_csv(doc));
  write_into(dir, base + ".svg", regions_svg(doc));
}

int print(const json::value& doc, output_format f, std::ostream& out) {
  if (f == output_format::json) out << doc.dump() << "\n";
  else if (f == output_format::md) out << regions_markdown(doc);
  else if (f == output_format::csv) out << regions_csv(doc);
  else out << regions_text(doc);
  return exit_code_of(doc);
}

// Every tile rechecked by the checker (check/checker.hpp), then one complete set required: the same
// regions, the same count, each index once.  A refusal names the first tile that fails.
struct refusal {
  std::string why;
};
json::value merge_tiles(const std::vector<std::pair<std::string, std::string>>& texts, int threads) {
  if (texts.empty()) throw usage_error("regions merge: no tile certificates (regions_L1-L2_tileIofN.json)");
  check_options co;
  co.threads = threads;
  std::vector<json::value> tiles;
  std::vector<int> seen;
  long long from = 0, to = 0, count = 0;
  for (const auto& [where, text] : texts) {
    json::value doc;
    try {
      doc = json::parse(text);
    } catch (const std::invalid_argument& e) {
      throw refusal{where + " is not JSON: " + e.what()};
    }
    const check_result r = check_document(doc, co);
    if (!r.ok()) throw refusal{where + " fails the check: " + check_item_text(r.failed) + ": " + r.detail};
    if (!is_regions_document(doc)) throw refusal{where + " is not a regions certificate"};
    const json::value& t = *doc.peek("tile");
    if (t.is_null()) throw refusal{where + " is not a tile"};
    const long long f = doc.peek("from")->as_integer().value(), g = doc.peek("to")->as_integer().value(), n = t.peek("count")->as_integer().value();
    if (tiles.empty()) from = f, to = g, count = n, seen.assign(static_cast<size_t>(n), 0);
    if (f != from || g != to || n != count) throw refusal{where + " is a tile of another set"};
    if (seen[static_cast<size_t>(t.peek("index")->as_integer().value())]++) throw refusal{where + ": its tile is there twice"};
    tiles.push_back(std::move(doc));
  }
  if (const auto missing = std::count(seen.begin(), seen.end(), 0); missing > 0)
    throw refusal{std::to_string(missing) + " of the " + std::to_string(count) + " tiles are missing"};
  return merged_regions_json(tiles);
}

int cmd_regions_merge(const std::vector<std::string>& args, std::ostream& out) {
  if (args.size() < 2 || args[1].rfind("--", 0) == 0) throw usage_error("regions merge DIR: the directory of tile certificates is required");
  const std::string dir = args[1];
  const option_map o(std::vector<std::string>(args.begin() + 2, args.end()), {{"format", true}, {"threads", true}, {"digits", true}});
  apply_digits(o);
  const output_format format = table_format_option(o);
  if (!std::filesystem::is_directory(dir)) throw usage_error("regions merge: '" + dir + "' is not a directory");
  const std::regex name(R"(regions_[0-9]+-[0-9]+_tile[0-9]+of[0-9]+\.json)");
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), name)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<std::pair<std::string, std::string>> texts;
  for (const auto& f : files) texts.emplace_back(f, read_text_file(f));
  json::value doc;
  try {
    doc = merge_tiles(texts, parse_threads(o));
  } catch (const refusal& r) {
    out << "diskcert regions merge: refused: " << r.why << "\n";
    return 7;
  }
  write_table(doc, dir, base_name(static_cast<int>(doc.peek("from")->as_integer().value()), static_cast<int>(doc.peek("to")->as_integer().value())));
  return print(doc, format, out);
}

}  // namespace

int cmd_regions(const std::vector<std::string>& args, std::ostream& out) {
  if (!args.empty() && args[0] == "merge") return cmd_regions_merge(args, out);
  const option_map o(args, {{"from", true}, {"to", true}, {"width", true}, {"dashed", false}, {"threads", true}, {"tiles", true}, {"tile", true}, {"out", true}, {"format", true}, {"digits", true}});
  apply_digits(o);
  if (!o.has("from") || !o.has("to")) throw usage_error("regions: --from L1 and --to L2 are required");
  regions_options r;
  r.from = static_cast<int>(parse_integer(*o.get("from"), 1, max_region, "--from"));
  r.to = static_cast<int>(parse_integer(*o.get("to"), r.from, max_region, "--to (from L1 to L2 >= L1)"));
  if (o.has("width")) r.width = parse_decimal(*o.get("width"), 1e-300, 1, "--width");
  r.dashed = o.has("dashed");
  r.threads = parse_threads(o);
  const output_format format = table_format_option(o);
  if (o.has("tiles") != o.has("tile") && !current_tile_driver()) throw usage_error("give --tiles N and --tile I together");
  if (o.has("tiles")) r.tiles = static_cast<int>(parse_integer(*o.get("tiles"), 1, 100000, "--tiles"));
  if (o.has("tile")) r.tile = static_cast<int>(parse_integer(*o.get("tile"), 0, r.tiles - 1, "--tile (0..N-1)"));
  if (o.has("tile") && !o.has("out")) throw usage_error("--tile needs --out DIR: a tile's certificate is what regions merge reads");
  if (o.has("out")) prepare_output_dir(*o.get("out"));  // a folder that cannot be written fails before the work
  try {
    r.published = read_published(default_published_path());
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  if (current_tile_driver() && !o.has("tile")) {  // under MPI: the tiles handed out, rank 0 merges
    if (!o.has("tiles")) r.tiles = r.to - r.from + 1;
    const auto tile = [r](int i) {
      regions_options t = r;
      t.tile = i;
      t.threads = 1;
      return regions_json(certify_regions(t)).dump(-1) + "\n";
    };
    const std::optional<std::vector<std::string>> texts = current_tile_driver()(r.tiles, tile);
    if (!texts) return 0;  // this process computed tiles only
    std::vector<std::pair<std::string, std::string>> named;
    for (size_t i = 0; i < texts->size(); ++i) {
      named.emplace_back("tile " + std::to_string(i), (*texts)[i]);
      if (o.has("out")) write_into(*o.get("out"), tile_name(r.from, r.to, static_cast<int>(i), r.tiles), (*texts)[i]);
    }
    json::value doc;
    try {
      doc = merge_tiles(named, r.threads);
    } catch (const refusal& x) {
      throw std::runtime_error("regions: a tile computed under MPI fails its check: " + x.why);
    }
    if (o.has("out")) write_table(doc, *o.get("out"), base_name(r.from, r.to));
    return print(doc, format, out);
  }
  progress_line progress("diskcert regions");
  if (progress.enabled()) r.progress = [&](const std::string& m) { progress(m); };
  const json::value doc = regions_json(certify_regions(r));
  progress.clear();
  if (o.has("out")) {
    if (r.tiles > 1) write_into(*o.get("out"), tile_name(r.from, r.to, r.tile, r.tiles), doc.dump(-1) + "\n");
    else write_table(doc, *o.get("out"), base_name(r.from, r.to));
  }
  return print(doc, format, out);
}

}  // namespace diskcert
