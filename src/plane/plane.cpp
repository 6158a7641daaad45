#include "plane/plane.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "util/parallel.hpp"

namespace diskcert {

plane_large_b plane_large_b_certify(int region, double eta, double b_from, long max_boxes, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  plane_large_b r;
  r.chart = large_b_chart_of(region, b_from);
  // 16 equal columns in 1/b (ends: medians of their enclosures, strictly increasing), worked on by every thread
  std::vector<idouble> cols;
  const double hi = r.chart.beta.upper();
  for (int k = 0; k < 16; ++k) {
    const double lo_end = k == 0 ? 0 : boost::numeric::median(idouble(hi) * idouble(k) / idouble(16));
    const double hi_end = k == 15 ? hi : boost::numeric::median(idouble(hi) * idouble(k + 1) / idouble(16));
    cols.emplace_back(lo_end, hi_end);
  }
  std::vector<long> evaluated;
  const large_b_chart_functions f{region};
  auto out = plane_branch_and_bound_columns(f, cols, r.chart.t, large_b_chart_options(eta, max_boxes), usable_threads(threads), evaluated);
  for (size_t k = 0; k < out.size(); ++k) {
    r.evaluated += evaluated[k];
    for (auto& x : out[k]) r.boxes.push_back(std::move(x));
  }
  large_b_tally(r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

plane_result plane_certify(const plane_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.region < 1 || o.region > 1000) throw std::invalid_argument("plane: region must be in 1..1000");
  if (!(o.eta > 0 && o.eta < 1) || !(o.b_min > 0 && (o.b_infinite || o.b_min < o.b_max)) || !std::isfinite(o.b_max))
    throw std::invalid_argument("plane: need 0 < eta < 1 and 0 < b_min < b_max");
  if (!(o.tiles >= 1 && o.tiles <= 100000 && o.tile >= 0 && o.tile < o.tiles)) throw std::invalid_argument("plane: need 1 <= tiles <= 100000 and 0 <= tile < tiles");
  if (o.b_infinite && o.tiles > 1) throw std::invalid_argument("plane: a set to b = infinity is not tiled (its chart beyond b = 20 takes seconds)");
  plane_result r;
  r.options = o;
  if (plane_has_boxes(o)) {
    const plane_rectangle R = plane_rectangle_of(o.region, o.b_min, o.b_max);
    r.a_range = R.a;
    r.b_range = R.b;
    // the columns: equal a-parts over the whole b-range (b is cut only inside a column, where the cuts
    // can avoid the zero curve), ends exactly representable; this tile's share of them
    const std::vector<idouble> cols = plane_columns(R, o.tiles);
    const auto [first, last] = tile_columns(cols.size(), o.tiles, o.tile);
    r.tile_a = idouble(cols[first].lower(), cols[last - 1].upper());
    std::vector<long> evaluated;
    const disk_plane_functions f;
    plane_bnb_options bnb = o.bnb;
    bnb.eta = o.eta;  // the set's eta decides the boxes (the checker proves them with it)
    auto out = plane_branch_and_bound_columns(f, std::vector<idouble>(cols.begin() + static_cast<long>(first), cols.begin() + static_cast<long>(last)), R.b,
                                              bnb, usable_threads(o.threads), evaluated);
    for (size_t k = 0; k < out.size(); ++k) {
      r.evaluated += evaluated[k];
      for (auto& x : out[k]) r.boxes.push_back(std::move(x));
    }
  }
  if (o.b_infinite) r.large_b = plane_large_b_certify(o.region, o.eta, o.b_max, o.bnb.max_boxes, o.threads);
  plane_tally(r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace diskcert
