// The zero_curve chains of a cover (plane/plane.hpp: the join rule and what graph means).
#include <algorithm>
#include <map>
#include <numeric>

#include "verify/plane_certificate.hpp"

namespace diskcert {

namespace {

using box = plane_box<idouble>;

bool b_overlap(const box& x, const box& y) { return x.b.lower() < y.b.upper() && y.b.lower() < x.b.upper(); }

size_t find(std::vector<size_t>& parent, size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// The kinds across the line a = x.a_hi (right) or x.a_lo (left) next to box x.
plane_chain_end end_of(const std::vector<box>& boxes, const std::multimap<double, size_t>& by_lo, const std::multimap<double, size_t>& by_hi,
                       const box& x, bool right) {
  plane_chain_end e{right ? x.a.upper() : x.a.lower(), x.b.lower(), x.b.upper(), {}};
  const auto [from, to] = right ? by_lo.equal_range(e.a) : by_hi.equal_range(e.a);
  for (auto it = from; it != to; ++it)
    if (b_overlap(x, boxes[it->second]) && std::find(e.next_to.begin(), e.next_to.end(), boxes[it->second].kind) == e.next_to.end())
      e.next_to.push_back(boxes[it->second].kind);
  return e;
}

}  // namespace

std::vector<plane_chain> zero_curve_chains(const std::vector<box>& boxes) {
  std::multimap<double, size_t> by_lo, by_hi, zero_by_lo;
  std::vector<size_t> zero;
  for (size_t i = 0; i < boxes.size(); ++i) {
    by_lo.emplace(boxes[i].a.lower(), i);
    by_hi.emplace(boxes[i].a.upper(), i);
    if (boxes[i].kind == plane_kind::zero_curve) {
      zero.push_back(i);
      zero_by_lo.emplace(boxes[i].a.lower(), i);
    }
  }
  std::vector<size_t> parent(boxes.size());
  std::iota(parent.begin(), parent.end(), size_t{0});
  for (size_t i : zero) {
    const auto [from, to] = zero_by_lo.equal_range(boxes[i].a.upper());
    for (auto it = from; it != to; ++it)
      if (b_overlap(boxes[i], boxes[it->second]) && boxes[i].bottom_sign == boxes[it->second].bottom_sign) parent[find(parent, it->second)] = find(parent, i);
  }
  std::map<size_t, std::vector<size_t>> members;
  for (size_t i : zero) members[find(parent, i)].push_back(i);
  std::vector<plane_chain> chains;
  for (auto& [root, m] : members) {
    std::sort(m.begin(), m.end(), [&](size_t i, size_t j) { return boxes[i].a.lower() < boxes[j].a.lower(); });
    plane_chain c;
    c.boxes = m.size();
    c.a_lo = boxes[m.front()].a.lower();
    c.a_hi = boxes[m.front()].a.upper();
    size_t last = m.front();
    for (size_t k = 1; k < m.size(); ++k) {
      c.graph = c.graph && boxes[m[k - 1]].a.upper() == boxes[m[k]].a.lower();
      if (boxes[m[k]].a.upper() > c.a_hi) { c.a_hi = boxes[m[k]].a.upper(); last = m[k]; }
    }
    c.left = end_of(boxes, by_lo, by_hi, boxes[m.front()], false);
    c.right = end_of(boxes, by_lo, by_hi, boxes[last], true);
    chains.push_back(std::move(c));
  }
  std::sort(chains.begin(), chains.end(), [](const auto& x, const auto& y) { return x.a_lo < y.a_lo; });
  return chains;
}

std::vector<std::array<double, 4>> plane_columns(const std::vector<box>& boxes, unsigned kinds) {
  std::vector<std::array<double, 4>> v;
  for (const auto& x : boxes) {
    if (!(kinds & plane_kind_bit(x.kind))) continue;
    if (!v.empty() && v.back()[0] == x.a.lower() && v.back()[1] == x.a.upper() && v.back()[3] == x.b.lower())
      v.back()[3] = x.b.upper();
    else
      v.push_back({x.a.lower(), x.a.upper(), x.b.lower(), x.b.upper()});
  }
  return v;
}

bool plane_verdict(const std::array<long, 6>& count, const std::vector<plane_chain>& chains) {
  return count[static_cast<size_t>(plane_kind::undecided)] == 0 && std::all_of(chains.begin(), chains.end(), [](const auto& c) { return c.graph; });
}

}  // namespace diskcert
