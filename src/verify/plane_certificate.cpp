#include "verify/plane_certificate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "interval/decimal.hpp"
#include "model/delta_slope.hpp"
#include "model/first_approximation.hpp"
#include "util/input.hpp"
#include "util/parallel.hpp"

namespace diskcert {

// A (5.3) by the mean value form, A_a = (b - 2) sin 2a + 2ab cos 2a, A_b = a sin 2a, with the naive form
idouble disk_plane_functions::first_approximation(const idouble& a, const idouble& b) const {
  const idouble ma(boost::numeric::median(a)), mb(boost::numeric::median(b));
  const idouble s = sin(idouble(2) * a), c = cos(idouble(2) * a);
  const idouble Aa = (b - idouble(2)) * s + idouble(2) * a * b * c, Ab = a * s;
  return boost::numeric::intersect(monodromy_half_trace(a, b), monodromy_half_trace(ma, mb) + Aa * (a - ma) + Ab * (b - mb));
}
plane_enclosure<idouble> disk_plane_functions::delta(const idouble& a, const idouble& b) const {
  const delta_box<idouble> d = delta_on_box_second_order(a, b, quad_bits, delta_form::kappa4);
  return {d.value, d.da, d.db, d.at_mid};
}
idouble disk_plane_functions::delta_edge(const idouble& a, const idouble& b) const {
  return delta_on_a_edge_second_order(a, b, quad_bits, delta_form::kappa4);
}

void set_plane_set(plane_options& o, const std::string& eta, const std::string& b_min, const std::string& b_max) {
  const auto enclosed = [](const std::string& text, const char* what, double lo, double hi) {
    parse_decimal(text, lo, hi, what);
    return parse_interval<idouble>(text);
  };
  o.eta = enclosed(eta, "eta", 0x1p-40, 0.5).lower();
  o.b_min = enclosed(b_min, "b_min", 1e-12, 1e6).lower();
  o.b_infinite = is_infinite_end(b_max);
  o.b_max = o.b_infinite ? std::max(o.b_min, large_b_plane_from) : enclosed(b_max, "b_max", 1e-12, 1e6).upper();
}

bool plane_set_valid(const plane_options& o) {
  const bool eta = o.eta >= 0x1p-41 && o.eta <= 0.5, b_min = o.b_min >= 1e-13 && o.b_min <= 1e6;
  const bool b_max = o.b_infinite ? o.b_max == std::max(o.b_min, large_b_plane_from) : (o.b_min < o.b_max && o.b_max <= 1.0000001e6);
  return eta && b_min && b_max;
}

plane_rectangle plane_rectangle_of(int region, double b_min, double b_max) {
  const idouble pi = constant_pi<idouble>();
  const idouble strip_lo = idouble(region - 1) * pi / idouble(2), strip_hi = idouble(region) * pi / idouble(2);
  return {idouble(region == 1 ? 0x1p-40 : strip_lo.upper(), strip_hi.lower()), idouble(b_min, b_max)};
}

std::vector<idouble> plane_columns(const plane_rectangle& R, int tiles) {
  const int n = tiles <= 32 ? 32 : tiles;
  const double lo = R.a.lower(), hi = R.a.upper();
  std::vector<double> ae(n + 1);
  for (int i = 0; i <= n; ++i) ae[i] = i == 0 ? lo : (i == n ? hi : boost::numeric::median(idouble(lo) + idouble(hi - lo) * idouble(i) / idouble(n)));
  std::vector<idouble> cols;
  for (int i = 0; i < n; ++i) cols.emplace_back(ae[i], ae[i + 1]);
  return cols;
}

std::pair<size_t, size_t> tile_columns(size_t columns, int tiles, int tile) {
  const size_t t = static_cast<size_t>(tiles), i = static_cast<size_t>(tile);
  return {i * columns / t, (i + 1) * columns / t};
}

void plane_tally(plane_result& r) {
  order_and_count(r.boxes, r.count, r.area);
  r.chains = zero_curve_chains(r.boxes);
  r.certified = plane_verdict(r.count, r.chains);
  if (r.large_b) {
    large_b_tally(*r.large_b);
    r.certified = r.certified && r.large_b->certified;
  }
}

std::optional<size_t> first_unproved_box(const plane_result& r, int threads) {
  const disk_plane_functions f;
  std::vector<char> ok(r.boxes.size(), 0);
  parallel_for(r.boxes.size(), threads, [&](size_t k) { ok[k] = detail::verify_plane_box(f, r.boxes[k], r.options.eta); });
  for (size_t k = 0; k < ok.size(); ++k)
    if (!ok[k]) return k;
  return std::nullopt;
}

}  // namespace diskcert
