#include "plane/merge.hpp"

#include <algorithm>

namespace diskcert {

const char* plane_merge_status_text(plane_merge_status s) {
  switch (s) {
    case plane_merge_status::merged: return "the tiles are complete and their boxes tile the rectangle exactly";
    case plane_merge_status::no_tiles: return "no tile certificates";
    case plane_merge_status::mixed_sets: return "the tiles are not of one region, one set S and one tile count";
    case plane_merge_status::duplicate_tile: return "a tile occurs twice";
    case plane_merge_status::missing_tile: return "a tile is missing";
    case plane_merge_status::wrong_tile_range: return "a tile's a-range is not its share of the columns";
    case plane_merge_status::cover_fails: return "the boxes do not tile the rectangle";
    case plane_merge_status::unproved_box: return "a box does not have the guarantee of its kind when proved again";
  }
  return "";
}

namespace {
bool same(const idouble& x, const idouble& y) { return x.lower() == y.lower() && x.upper() == y.upper(); }
bool same_set(const plane_result& x, const plane_result& y) {
  const plane_options &o = x.options, &p = y.options;
  return o.region == p.region && o.eta == p.eta && o.b_min == p.b_min && o.b_max == p.b_max && !o.b_infinite && !p.b_infinite && o.tiles == p.tiles && same(x.a_range, y.a_range) &&
         same(x.b_range, y.b_range);
}
}  // namespace

plane_merge_result plane_merge(std::vector<plane_result> tiles, int threads) {
  plane_merge_result m;
  if (tiles.empty()) return m;
  for (const auto& t : tiles)
    if (!same_set(t, tiles.front())) { m.status = plane_merge_status::mixed_sets; return m; }
  const plane_options set = tiles.front().options;  // a copy: the sort below moves the tiles
  const plane_rectangle R = plane_rectangle_of(set.region, set.b_min, set.b_max);
  if (!same(tiles.front().a_range, R.a) || !same(tiles.front().b_range, R.b)) { m.status = plane_merge_status::mixed_sets; return m; }
  const int n = set.tiles;
  std::sort(tiles.begin(), tiles.end(), [](const auto& x, const auto& y) { return x.options.tile < y.options.tile; });
  const auto fail = [&](plane_merge_status s, int tile) {
    m.status = s;
    m.tile = tile;
    return m;
  };
  for (size_t k = 1; k < tiles.size(); ++k)
    if (tiles[k].options.tile == tiles[k - 1].options.tile) return fail(plane_merge_status::duplicate_tile, tiles[k].options.tile);
  const std::vector<idouble> cols = plane_columns(R, n);
  for (int i = 0; i < n; ++i) {  // sorted and without repeats: tile i, if present, is at position i
    if (i >= static_cast<int>(tiles.size()) || tiles[i].options.tile != i) return fail(plane_merge_status::missing_tile, i);
    const auto [first, last] = tile_columns(cols.size(), n, i);
    if (!same(tiles[i].tile_a, idouble(cols[first].lower(), cols[last - 1].upper()))) return fail(plane_merge_status::wrong_tile_range, i);
  }
  if (static_cast<int>(tiles.size()) != n) return fail(plane_merge_status::mixed_sets, tiles.back().options.tile);  // an index >= n
  plane_result& r = m.merged;
  r.options = set;
  r.options.tile = 0;
  r.a_range = R.a;
  r.b_range = R.b;
  r.tile_a = R.a;
  r.merged_tiles = n;
  std::vector<cover_box> cover;
  for (auto& t : tiles) {
    r.evaluated += t.evaluated;
    r.seconds += t.seconds;
    for (auto& x : t.boxes) {
      cover.push_back({x.a.lower(), x.a.upper(), x.b.lower(), x.b.upper()});
      r.boxes.push_back(std::move(x));
    }
  }
  m.cover = check_plane_cover(cover, {R.a.lower(), R.a.upper(), R.b.lower(), R.b.upper()});
  if (m.cover.status != plane_cover_status::tiles) { m.status = plane_merge_status::cover_fails; return m; }
  if (const auto k = first_unproved_box(r, threads)) {  // nothing of a tile is taken on trust
    m.box = r.boxes[*k];
    m.status = plane_merge_status::unproved_box;
    return m;
  }
  plane_tally(r);
  m.status = plane_merge_status::merged;
  return m;
}

}  // namespace diskcert
