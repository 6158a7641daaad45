#pragma once
// Branch and bound for the signs and simple zeros of K real functions of one variable, generic
// over the functions (in the manner of Arb's arb_calc_isolate_roots).
//
// branch_and_bound<I>(f, range, opts, counters) covers the box `range` (exactly representable
// ends) by boxes on each of which, for each component k < F::components, either
//   * the sign of f_k is certain on the whole box (its enclosure over the box excludes 0), or
//   * f_k has exactly one zero in the box, and it is simple: an enclosure of f_k' over the box
//     excludes 0 (so at most one zero: f_k is strictly monotone) and f_k has certified opposite
//     signs at the two ends of the box, which are exactly representable (so at least one zero);
//     certified equal signs at both ends of a monotone box prove that there is no zero;
// or the box is reported undecided (it reached the minimal width or the work limit).  Boxes are
// bisected at an exactly representable midpoint, so the result tiles the range with no gaps and
// no overlaps, in order.  A box whose evaluation throws is bisected too.
//
// A double zero, or any zero where f_k' vanishes, is never reported as a zero or as no zero: the
// boxes around it stay undecided.
//
// The function object F provides
//   static constexpr size_t components;
//   int forms() const;                               // number of enclosure forms to try, >= 1
//   box_enclosure<I, components> over_box(const I& B, int form) const;  // may throw
//   std::array<I, components> at_point(const I& x) const;               // x a point box; may throw
// over_box(B, form) must return, for every component, an enclosure of f_k over B and of f_k'
// over B (entire where unknown); forms are tried in order until one decides the box (e.g. a
// centred form, then a second-order form).  Every form must be valid; only the cost differs.
#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "interval/interval.hpp"
#include "roots/decide.hpp"

namespace diskcert {

template <class I, size_t K>
struct bnb_box {
  I B;
  bool decided = false;
  box_proof<I, K> proof;
  box_failure failure = box_failure::none;  // why undecided
  int component = -1;                       // the component that failed, if any
};

struct bnb_options {
  double min_log2_width = -30;  // below this a box is not split further (undecided)
  int max_boxes = 200000;
};

struct bnb_counters {
  int evaluated = 0, decided = 0, undecided = 0, split = 0, failed_evaluations = 0;
};

// Cover `range` (a box whose ends are exactly representable) by decided boxes, in order.
template <class I, class F>
std::vector<bnb_box<I, F::components>> branch_and_bound(const F& f, const I& range, const bnb_options& opts, bnb_counters& cnt) {
  std::vector<bnb_box<I, F::components>> done;
  std::deque<I> todo = {range};
  while (!todo.empty()) {
    const I B = todo.front();
    todo.pop_front();
    ++cnt.evaluated;
    box_failure why = box_failure::none;
    int component = -1;
    std::optional<box_proof<I, F::components>> v;
    for (int form = 0; form < f.forms() && !v; ++form) v = decide_box(f, B, form, why, component);
    if (v) {
      done.push_back({B, true, *v, box_failure::none, -1});
      ++cnt.decided;
    } else if (log2_radius(B) + 1 > opts.min_log2_width && cnt.evaluated < opts.max_boxes) {
      if (why == box_failure::evaluation_failed) ++cnt.failed_evaluations;
      const I m = midpoint_interval(B);
      if (!(B.lower() < m.lower() && m.lower() < B.upper())) {  // no representable point inside
        done.push_back({B, false, {}, why, component});
        ++cnt.undecided;
        continue;
      }
      todo.push_front(I(m.lower(), B.upper()));
      todo.push_front(I(B.lower(), m.lower()));
      ++cnt.split;
    } else {
      done.push_back({B, false, {}, why, component});
      ++cnt.undecided;
    }
  }
  return done;
}

}  // namespace diskcert
