// The checker for plane certificates (see parts.hpp): read back alone, every box proved again from its
// exact ends (verify/plane_box.hpp: verify_plane_box), the exact cover of the rectangle, and what is derived
// from the boxes (counts, chains, verdict) recomputed and compared.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "check/plane_reader.hpp"
#include "check/parts.hpp"
#include "check/derived.hpp"
#include "check/reading.hpp"
#include "verify/plane_cover.hpp"
#include "verify/plane_certificate.hpp"
#include "records/plane_record.hpp"
#include "util/input.hpp"

namespace diskcert::check_detail {

bool is_plane_certificate(const json::value& doc) { return doc.has("set_exact") && doc.has("box_list") && doc.has("rectangle"); }

json::value read_box_list_file(const json::value& cert, const check_options& opts) {
  const std::string name = need_string(cert, "box_list_file");
  if (name.find('/') != std::string::npos || name.empty()) fail(check_item::format, "box_list_file '" + name + "' is not a plain file name");
  const std::filesystem::path path = std::filesystem::path(opts.directory) / name;
  const std::optional<std::string> text = try_read_text_file(path.string());
  if (!text) fail(check_item::format, "cannot read the box list " + path.string());
  try {
    return json::parse(*text);
  } catch (const std::exception& e) {
    fail(check_item::format, path.string() + ": " + e.what());
  }
}

namespace {

bool same(const idouble& x, const idouble& y) { return x.lower() == y.lower() && x.upper() == y.upper(); }

// The a-range a result covers, derived: a tile's from its index and count (its share of the columns, as
// plane_certify and plane merge cut them), the whole rectangle's otherwise; the recorded one must be it.
void require_tile_range(const plane_result& r, const plane_rectangle& R) {
  idouble derived = R.a;
  if (r.options.tiles > 1) {
    const std::vector<idouble> cols = plane_columns(R, r.options.tiles);
    const auto [first, last] = tile_columns(cols.size(), r.options.tiles, r.options.tile);
    derived = idouble(cols[first].lower(), cols[last - 1].upper());
  }
  if (!same(derived, r.tile_a))
    fail(check_item::derived, "the a-range of tile " + std::to_string(r.options.tile) + " of " + std::to_string(r.options.tiles) +
                                  " is not its share of the columns (a tile's a-range is derived from its index and count)");
}

// The counts by kind, the number of chains and the verdict, each with its own message.
// The counts by kind of one part (the boxes in (a, b), or the large-b chart's, named by `part`).
void require_counts(const json::value& part_doc, const std::array<long, 6>& count, const std::string& part) {
  const json::value& counts = need(part_doc, "boxes");
  for (size_t k = 0; k < count.size(); ++k)
    if (need_integer(counts, plane_kind_text(static_cast<plane_kind>(k))) != count[k])
      fail(check_item::verdict, part + "count of " + plane_kind_text(static_cast<plane_kind>(k)) + " boxes differs");
}

void require_tally(const json::value& doc, const plane_result& r) {
  require_counts(doc, r.count, "the ");
  if (static_cast<size_t>(need_array(doc, "chains").size()) != r.chains.size()) fail(check_item::verdict, "the number of delta = 0 chains differs");
  if (need_string(doc, "verdict") != (r.certified ? "certified" : "undecided")) fail(check_item::verdict, "the plane's verdict computed again differs");
  if (r.large_b) {
    const json::value& lb = need(doc, "large_b");
    require_counts(lb, r.large_b->count, "the large-b chart's ");
    if (need_string(lb, "verdict") != (r.large_b->certified ? "certified" : "undecided")) fail(check_item::verdict, "the large-b chart's verdict computed again differs");
  }
}

// The boxes in (a, b): the rectangle of the region and set, its exact cover (a tile's: its a-range), and
// every box proved again.  A set beyond b = 20 alone has none (the reader saw to it).
void check_plane_boxes(const plane_result& r, const check_options& opts, int& items) {
  if (!plane_has_boxes(r.options)) return;
  const plane_rectangle R = plane_rectangle_of(r.options.region, r.options.b_min, r.options.b_max);
  if (!same(R.a, r.a_range) || !same(R.b, r.b_range)) fail(check_item::plane_cover, "the rectangle is not the one of the region and set");
  require_tile_range(r, R);
  std::vector<cover_box> cover;
  for (const auto& x : r.boxes) cover.push_back({x.a.lower(), x.a.upper(), x.b.lower(), x.b.upper()});
  const plane_cover_result c = check_plane_cover(cover, {r.tile_a.lower(), r.tile_a.upper(), R.b.lower(), R.b.upper()});
  if (c.status != plane_cover_status::tiles)
    fail(check_item::plane_cover, std::string(plane_cover_text(c.status)) + " near a = " + std::to_string(c.a) + ", b = " + std::to_string(c.b));
  ++items;
  if (const auto k = first_unproved_box(r, opts.threads)) {
    const auto& x = r.boxes[*k];
    fail(check_item::plane_box, std::string("the ") + plane_kind_text(x.kind) + " box a in [" + std::to_string(x.a.lower()) + ", " + std::to_string(x.a.upper()) +
                                    "], b in [" + std::to_string(x.b.lower()) + ", " + std::to_string(x.b.upper()) + "] is not proved again");
  }
  items += static_cast<int>(r.boxes.size());
}

// The large-b chart (verify/large_b_plane.hpp): its boxes tile [0, 1/b_from] x [1, 2] in (1/b, 1 + tau)
// exactly (the chart derived from the region and b_from = max(b_min, 20) by the reader), and each is proved
// again with the chart's functions.
void check_large_b_chart(const plane_result& r, const check_options& opts, int& items) {
  if (!r.large_b) return;
  const plane_large_b& c = *r.large_b;
  std::vector<cover_box> cover;
  for (const auto& x : c.boxes) cover.push_back({x.a.lower(), x.a.upper(), x.b.lower(), x.b.upper()});
  const plane_cover_result k = check_plane_cover(cover, {c.chart.beta.lower(), c.chart.beta.upper(), c.chart.t.lower(), c.chart.t.upper()});
  if (k.status != plane_cover_status::tiles)
    fail(check_item::plane_cover, std::string("the large-b chart: ") + plane_cover_text(k.status) + " near 1/b = " + std::to_string(k.a) + ", tau = " + std::to_string(k.b - 1));
  ++items;
  if (const auto n = first_unproved_chart_box(c, r.options.eta, opts.threads)) {
    const auto& x = c.boxes[*n];
    fail(check_item::plane_box, std::string("the large-b chart's ") + plane_kind_text(x.kind) + " box 1/b in [" + std::to_string(x.a.lower()) + ", " +
                                    std::to_string(x.a.upper()) + "], tau in [" + std::to_string(x.b.lower() - 1) + ", " + std::to_string(x.b.upper() - 1) +
                                    "] is not proved again");
  }
  items += static_cast<int>(c.boxes.size());
}

}  // namespace

plane_result check_plane(const json::value& doc, const check_options& opts, int& items) {
  plane_result r;
  try {
    r = read_plane_certificate(doc);
  } catch (const std::exception& e) {
    fail(check_item::format, e.what());
  }
  check_plane_boxes(r, opts, items);
  check_large_b_chart(r, opts, items);
  plane_tally(r);
  require_tally(doc, r);
  // everything else derived from the set and the proved boxes: the set's decimals, the chains, the
  // areas, the texts; provenance and the run's statistics carried
  require_derived(doc, plane_json(r, true), "", {"software", "run", "timings", "seconds", "evaluated", "max_boxes", "merged_from_tiles"}, enclosure_match::exact);
  ++items;
  return r;
}

}  // namespace diskcert::check_detail
