// Many resonance curves at once (see regions.hpp).
#include "regions/regions.hpp"

#include <chrono>
#include <stdexcept>

#include "interval/interval.hpp"

namespace diskcert {

double regions_map_boxes_from(int l) {
  if (l < 1) throw std::invalid_argument("regions: region l >= 1");
  return (idouble(4) / idouble(l)).lower();
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); }

certify_options curve_options(const regions_options& o, int l) {
  certify_options c;
  c.region = l;
  c.range_lo = "0";
  c.range_hi = "inf";
  c.width = o.width;
  c.higher_order = true;
  c.threads = o.threads;
  c.published = o.published;
  c.progress = o.progress;
  c.map_boxes_from = regions_map_boxes_from(l);
  return c;
}
}  // namespace

regions_result certify_regions(const regions_options& options) {
  const auto t0 = std::chrono::steady_clock::now();
  regions_result res;
  res.options = options;
  for (const int l : regions_of_tile(options.from, options.to, options.tile, options.tiles)) {
    const auto t1 = std::chrono::steady_clock::now();
    region_outcome row;
    row.region = l;
    row.curve = certify_region(curve_options(options, l));
    if (options.dashed && l <= dashed_max_region) {
      dashed_options d;
      d.region = l;
      d.threads = options.threads;
      d.progress = options.progress;
      row.dashed = follow_dashed(d);
    }
    row.seconds = seconds_since(t1);
    res.rows.push_back(std::move(row));
  }
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace diskcert
