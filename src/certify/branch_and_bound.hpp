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
#include "interval/sign.hpp"

namespace diskcert {

template <class I, size_t K>
struct box_enclosure {
  std::array<I, K> value, derivative;
};

// What a decided box proves for one component.
enum class box_sign { negative = -1, one_simple_zero = 0, positive = 1 };

// Why a box was split or left undecided.
enum class box_failure { none, evaluation_failed, derivative_encloses_zero, end_sign_undecided, end_evaluation_failed };
inline const char* box_failure_text(box_failure f);

template <class I, size_t K>
struct box_proof {
  std::array<box_sign, K> sign{};
  std::array<I, K> value;       // enclosure of f_k over the box
  std::array<I, K> derivative;  // enclosure of f_k' over the box (meaningful where value contains 0)
  std::array<bool, K> monotone{};  // the sign was decided by the derivative and the end values
};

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

// The proof for component k from enclosures over the box and (lazily) at its two ends:
// the sign of f_k on the whole box, or nullopt with the reason.
template <class I>
std::optional<box_sign> decide_component(const I& value, const I& derivative, const std::optional<I>& at_lo, const std::optional<I>& at_hi,
                                         box_failure& why) {
  const int s = certain_sign(value);
  if (s != 0) return static_cast<box_sign>(s);
  if (possibly_zero(derivative)) { why = box_failure::derivative_encloses_zero; return std::nullopt; }
  if (!at_lo || !at_hi) { why = box_failure::end_evaluation_failed; return std::nullopt; }
  const int s_lo = certain_sign(*at_lo), s_hi = certain_sign(*at_hi);
  if (s_lo == 0 || s_hi == 0) { why = box_failure::end_sign_undecided; return std::nullopt; }
  // strictly monotone on the box: equal certified signs at both ends, no zero; opposite, one
  return s_lo == s_hi ? static_cast<box_sign>(s_lo) : box_sign::one_simple_zero;
}

// Decide one box with the given form; nullopt means "split it" (why and which component set).
template <class I, class F>
std::optional<box_proof<I, F::components>> decide_box(const F& f, const I& B, int form, box_failure& why, int& component) {
  constexpr size_t K = F::components;
  box_enclosure<I, K> s;
  try {
    s = f.over_box(B, form);
  } catch (const std::exception&) {
    why = box_failure::evaluation_failed;
    return std::nullopt;
  }
  box_proof<I, K> p;
  std::optional<std::array<I, K>> lo, hi;
  bool ends_tried = false;
  for (size_t k = 0; k < K; ++k) {
    p.value[k] = s.value[k];
    p.derivative[k] = s.derivative[k];
    std::optional<I> at_lo, at_hi;
    if (certain_sign(s.value[k]) == 0 && certainly_nonzero(s.derivative[k])) {
      if (!ends_tried) {
        ends_tried = true;
        try { lo = f.at_point(I(B.lower())); hi = f.at_point(I(B.upper())); } catch (const std::exception&) { lo.reset(); hi.reset(); }
      }
      if (lo && hi) { at_lo = (*lo)[k]; at_hi = (*hi)[k]; }
      p.monotone[k] = true;
    }
    const auto sg = decide_component(s.value[k], s.derivative[k], at_lo, at_hi, why);
    if (!sg) { component = static_cast<int>(k); return std::nullopt; }
    p.sign[k] = *sg;
  }
  return p;
}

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

inline const char* box_failure_text(box_failure f) {
  switch (f) {
    case box_failure::none: return "";
    case box_failure::evaluation_failed: return "evaluation failed";
    case box_failure::derivative_encloses_zero: return "derivative encloses 0";
    case box_failure::end_sign_undecided: return "sign at an end undecided";
    case box_failure::end_evaluation_failed: return "end-point evaluation failed";
  }
  return "";
}

}  // namespace diskcert
