#include "plane/plane.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "model/delta_slope.hpp"
#include "model/first_approximation.hpp"
#include "util/parallel.hpp"

namespace diskcert {

namespace {

// The disk's functions for plane_branch_and_bound.
struct disk_plane_functions {
  // A (5.3) by the mean value form, A_a = (b - 2) sin 2a + 2ab cos 2a, A_b = a sin 2a, with the naive form
  idouble first_approximation(const idouble& a, const idouble& b) const {
    const idouble ma(boost::numeric::median(a)), mb(boost::numeric::median(b));
    const idouble s = sin(idouble(2) * a), c = cos(idouble(2) * a);
    const idouble Aa = (b - idouble(2)) * s + idouble(2) * a * b * c, Ab = a * s;
    return boost::numeric::intersect(monodromy_half_trace(a, b), monodromy_half_trace(ma, mb) + Aa * (a - ma) + Ab * (b - mb));
  }
  plane_enclosure<idouble> delta(const idouble& a, const idouble& b) const {
    const delta_box<idouble> d = delta_on_box(a, b, quad_bits);
    return {d.value, d.da, d.db};
  }
  idouble delta_edge(const idouble& a, const idouble& b) const { return delta_on_a_box(a, b); }
  // quadrature accuracy of the box enclosures: 2^-24 relative (cost, not validity: the bound is added)
  static constexpr int quad_bits = 24;
};

bool touch(const plane_box<idouble>& x, const plane_box<idouble>& y) {
  return x.a.lower() <= y.a.upper() && y.a.lower() <= x.a.upper() && x.b.lower() <= y.b.upper() && y.b.lower() <= x.b.upper();
}

}  // namespace

std::vector<plane_chain> zero_curve_chains(const std::vector<plane_box<idouble>>& boxes) {
  std::vector<size_t> z;
  for (size_t i = 0; i < boxes.size(); ++i)
    if (boxes[i].kind == plane_kind::zero_curve) z.push_back(i);
  std::vector<int> comp(z.size(), -1);
  std::vector<plane_chain> chains;
  for (size_t s = 0; s < z.size(); ++s) {
    if (comp[s] >= 0) continue;
    const int c = static_cast<int>(chains.size());
    plane_chain ch;
    ch.a_lo = boxes[z[s]].a.lower();
    ch.a_hi = boxes[z[s]].a.upper();
    std::vector<size_t> stack = {s}, members;
    comp[s] = c;
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      members.push_back(k);
      for (size_t j = 0; j < z.size(); ++j)
        if (comp[j] < 0 && touch(boxes[z[k]], boxes[z[j]])) { comp[j] = c; stack.push_back(j); }
    }
    for (size_t k : members) {
      const auto& x = boxes[z[k]];
      ch.a_lo = std::min(ch.a_lo, x.a.lower());
      ch.a_hi = std::max(ch.a_hi, x.a.upper());
      for (size_t j : members)
        if (j != k && x.a.lower() < boxes[z[j]].a.upper() && boxes[z[j]].a.lower() < x.a.upper()) ch.graph = false;
    }
    ch.boxes = members.size();
    chains.push_back(ch);
  }
  return chains;
}

plane_result plane_certify(const plane_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.region < 1 || o.region > 1000) throw std::invalid_argument("plane: region must be in 1..1000");
  if (!(o.eta > 0 && o.eta < 1) || !(o.b_min > 0 && o.b_min < o.b_max) || !std::isfinite(o.b_max))
    throw std::invalid_argument("plane: need 0 < eta < 1 and 0 < b_min < b_max");
  plane_result r;
  r.options = o;
  const idouble pi = constant_pi<idouble>();
  const idouble strip_lo = idouble(o.region - 1) * pi / idouble(2), strip_hi = idouble(o.region) * pi / idouble(2);
  r.a_range = idouble(o.region == 1 ? 0x1p-40 : strip_lo.upper(), strip_hi.lower());
  r.b_range = idouble(o.b_min, o.b_max);
  // the initial grid: 16 equal a-parts times 16 geometric b-parts, ends exactly representable
  constexpr int n = 16;
  std::vector<std::array<idouble, 2>> parts;
  std::vector<double> ae(n + 1), be(n + 1);
  for (int i = 0; i <= n; ++i) {
    ae[i] = i == 0 ? r.a_range.lower() : (i == n ? r.a_range.upper() : boost::numeric::median(idouble(r.a_range.lower()) + idouble(r.a_range.upper() - r.a_range.lower()) * idouble(i) / idouble(n)));
    be[i] = i == 0 ? o.b_min : (i == n ? o.b_max : o.b_min * std::pow(o.b_max / o.b_min, static_cast<double>(i) / n));
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) parts.push_back({idouble(ae[i], ae[i + 1]), idouble(be[j], be[j + 1])});
  std::vector<std::vector<plane_box<idouble>>> out(parts.size());
  std::vector<long> evaluated(parts.size(), 0);
  const disk_plane_functions f;
  parallel_for(parts.size(), o.threads, [&](size_t k) { out[k] = plane_branch_and_bound(f, parts[k][0], parts[k][1], o.bnb, evaluated[k]); });
  for (size_t k = 0; k < parts.size(); ++k) {
    r.evaluated += evaluated[k];
    for (auto& x : out[k]) {
      const size_t kind = static_cast<size_t>(x.kind);
      ++r.count[kind];
      r.area[kind] = (idouble(r.area[kind]) + (idouble(x.a.upper()) - idouble(x.a.lower())) * (idouble(x.b.upper()) - idouble(x.b.lower()))).upper();
      r.boxes.push_back(std::move(x));
    }
  }
  std::stable_sort(r.boxes.begin(), r.boxes.end(), [](const auto& x, const auto& y) {
    return x.a.lower() < y.a.lower() || (x.a.lower() == y.a.lower() && x.b.lower() < y.b.lower());
  });
  r.chains = zero_curve_chains(r.boxes);
  r.certified = r.count[static_cast<size_t>(plane_kind::undecided)] == 0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace diskcert
