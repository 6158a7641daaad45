#pragma once
// Many resonance curves at once: the regions from..to, each one's whole curve b in (0, inf) certified
// with its section ends decided at sixth order, and, where asked, its dashed curve delta = 0 followed.
//
// certify_regions(options), for each region l of the tile (regions_of_tile):
//  1. certify_region on the range (0, inf) with the sixth-order test at the ends (certify/certify.hpp:
//     the small-b tail, the boxes, the large-b tail, every zero refined to width <= options.width with
//     existence and uniqueness); the boxes change route at regions_map_boxes_from(l): the paper route's
//     below (the one that finds and proves zeros), the exact impact map's above (signs only, and at a
//     cost that does not grow with l, where the paper route's grows with the flight's length 2a);
//  2. with options.dashed and l <= dashed_max_region, follow_dashed with its defaults (dashed/dashed.hpp).
// Guarantee: each row is what certify_region and follow_dashed certify, nothing added.  The route
// change is a choice of method, not an assumption: were a zero of the curve functions above it, the
// map route could not decide its box (it proves no zeros) and the row would say "not certified".
// Rows come in the order of l and do not depend on the number of threads.
#include <optional>
#include <string>
#include <vector>

#include "certify/certify.hpp"
#include "dashed/dashed.hpp"
#include "records/regions_record.hpp"

namespace diskcert {

// Where region l's boxes change from the paper route to the map route: 4/l rounded down to a double
// (region l's sections and delta = 0 crossing lie below 1.28/l: data/benchmarks/regions.md).
double regions_map_boxes_from(int l);

struct regions_options {
  int from = 1, to = 1;
  int tile = 0, tiles = 1;
  int threads = 1;
  double width = 1e-30;
  bool dashed = false;
  std::vector<published_endpoint> published;  // compared where a region has them (certify_options)
  std::function<void(const std::string&)> progress;  // may be empty
};

struct region_outcome {
  int region = 0;
  certify_result curve;
  std::optional<dashed_result> dashed;  // with options.dashed and region <= dashed_max_region
  double seconds = 0;
};

struct regions_result {
  regions_options options;
  std::vector<region_outcome> rows;  // in the order of l
  double seconds = 0;
};

regions_result certify_regions(const regions_options& options);

}  // namespace diskcert
