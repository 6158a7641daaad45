#pragma once
// Merging tile results of `plane --tiles N --tile I` into the certificate of the whole rectangle: a
// checking step.  The tiles are read back from their certificates (report/plane_report.hpp): the tile
// set is checked to be complete and consistent, each tile's a-range to be its share of the columns (from
// its index and count), the union of the boxes to tile the rectangle exactly (verify/plane_cover.hpp:
// comparisons of exact double ends), and every box of every tile is proved again from its ends alone
// (first_unproved_box, on `threads` threads): merged, and so certified, only if all hold.  The chains
// are formed again over the union, so that zero_curve boxes join across tile edges by the same rule as
// inside a tile (plane/plane.hpp).
#include <optional>
#include <vector>

#include "verify/plane_cover.hpp"
#include "verify/plane_certificate.hpp"

namespace diskcert {

enum class plane_merge_status {
  merged,          // a complete tile set whose boxes tile the rectangle
  no_tiles,        // nothing to merge
  mixed_sets,      // the tiles are not of one region, set S and tile count
  duplicate_tile,  // a tile index occurs twice
  missing_tile,    // a tile index in 0..N-1 is absent
  wrong_tile_range,// a tile's a-range is not its share of the columns
  cover_fails,     // the union of the boxes does not tile the rectangle (cover says where)
  unproved_box     // a box does not have the guarantee of its kind when proved again (box says which)
};
const char* plane_merge_status_text(plane_merge_status s);

struct plane_merge_result {
  plane_merge_status status = plane_merge_status::no_tiles;
  int tile = -1;             // the tile concerned (duplicate, missing, wrong range)
  plane_cover_result cover;  // cover_fails: what and where
  std::optional<plane_box<idouble>> box;  // unproved_box: the box
  plane_result merged;       // merged: the region's result (seconds and evaluated: sums over the tiles)
  bool ok() const { return status == plane_merge_status::merged; }
};

plane_merge_result plane_merge(std::vector<plane_result> tiles, int threads = 1);

}  // namespace diskcert
