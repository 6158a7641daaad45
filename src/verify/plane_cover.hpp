#pragma once
// An exact check that boxes tile a rectangle: every point of R = [a0, a1] x [b0, b1] lies in some box,
// no two boxes share an interior point, and no box leaves R.  Exact: only comparisons of the boxes' double
// ends, no arithmetic, so a box shifted by one ulp, a gap of one ulp or a missing box is found.
//
// The sweep: at each distinct a-end x in [a0, a1), the boxes with a_lo <= x < a_hi (the slab just right
// of x) must chain in b from b0 to b1: sorted by b_lo, each starts where the previous ends.  That holds
// on every slab iff the boxes tile R (a point (a, b) lies in the slab of the largest a-end <= a, and the
// chain covers b once).  Only the pairs next to an inserted or removed box are rechecked at each event:
// every other adjacent pair is unchanged.  O(n log n).
#include <cstddef>
#include <map>
#include <set>
#include <vector>

namespace diskcert {

struct cover_box {
  double a_lo, a_hi, b_lo, b_hi;
};

enum class plane_cover_status { tiles, empty_box, outside, overlap, gap };
inline const char* plane_cover_text(plane_cover_status s) {
  switch (s) {
    case plane_cover_status::tiles: return "the boxes tile the rectangle exactly";
    case plane_cover_status::empty_box: return "a box has an empty or inverted side";
    case plane_cover_status::outside: return "a box leaves the rectangle";
    case plane_cover_status::overlap: return "two boxes overlap";
    case plane_cover_status::gap: return "a point of the rectangle is in no box";
  }
  return "";
}

struct plane_cover_result {
  plane_cover_status status = plane_cover_status::tiles;
  double a = 0, b = 0;  // where the check failed (an a-end and a b-end next to the failure)
};

inline plane_cover_result check_plane_cover(const std::vector<cover_box>& boxes, const cover_box& R) {
  std::map<double, std::vector<size_t>> starts, ends;  // boxes by a_lo and by a_hi
  for (size_t i = 0; i < boxes.size(); ++i) {
    const cover_box& x = boxes[i];
    if (!(x.a_lo < x.a_hi && x.b_lo < x.b_hi)) return {plane_cover_status::empty_box, x.a_lo, x.b_lo};
    if (x.a_lo < R.a_lo || x.a_hi > R.a_hi || x.b_lo < R.b_lo || x.b_hi > R.b_hi) return {plane_cover_status::outside, x.a_lo, x.b_lo};
    starts[x.a_lo].push_back(i);
    ends[x.a_hi].push_back(i);
  }
  if (starts.empty() || starts.begin()->first != R.a_lo) return {plane_cover_status::gap, R.a_lo, R.b_lo};
  std::map<double, double> chain;  // the active boxes: b_lo -> b_hi
  std::set<double> events;
  for (const auto& [x, v] : starts) events.insert(x);
  for (const auto& [x, v] : ends) events.insert(x);
  for (double x : events) {
    std::vector<double> touched;  // b-ends next to which the chain changed
    if (auto e = ends.find(x); e != ends.end())
      for (size_t i : e->second) {
        chain.erase(boxes[i].b_lo);
        touched.push_back(boxes[i].b_lo);
      }
    if (auto s = starts.find(x); s != starts.end())
      for (size_t i : s->second) {
        if (!chain.emplace(boxes[i].b_lo, boxes[i].b_hi).second) return {plane_cover_status::overlap, x, boxes[i].b_lo};
        touched.push_back(boxes[i].b_lo);
      }
    if (x == R.a_hi) break;
    if (chain.empty() || chain.begin()->first != R.b_lo || chain.rbegin()->second != R.b_hi) return {plane_cover_status::gap, x, R.b_lo};
    for (double t : touched) {  // the pairs (predecessor, entry at or after t) and (that entry, its successor)
      auto it = chain.lower_bound(t);
      if (it != chain.begin()) it = std::prev(it);
      for (int k = 0; k < 3 && it != chain.end(); ++k, ++it) {
        const auto next = std::next(it);
        if (next == chain.end()) break;
        if (next->first < it->second) return {plane_cover_status::overlap, x, next->first};
        if (next->first > it->second) return {plane_cover_status::gap, x, it->second};
      }
    }
  }
  if (!chain.empty()) return {plane_cover_status::outside, R.a_hi, chain.begin()->first};
  return {};
}

}  // namespace diskcert
