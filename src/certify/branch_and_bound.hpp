#pragma once
// Branch and bound along one resonance curve: covers a range of b by boxes on each of which,
// for each of the three curve functions (curve_functions.hpp), either
//   * the sign is certain on the whole box (the enclosure over the box excludes 0), or
//   * there is exactly one zero, and it is simple: the derivative enclosure over the box
//     excludes 0 (so at most one zero) and the function has certified opposite signs at the
//     two ends of the box, which are exactly representable numbers (so at least one zero);
// or the box is reported undecided (it reached the minimal width or every arithmetic failed).
// Boxes are bisected at their (exactly representable) midpoint, so they tile the range with
// no gaps; a box whose evaluation fails (overflow, a vanishing rho) is bisected too.
#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "certify/curve_functions.hpp"
#include "interval/decimal.hpp"

namespace diskcert {

// sign of f on a box: -1 / +1 certain; 0 exactly one simple zero.
struct box_verdict {
  std::array<int, 3> sign{};
  std::array<std::string, 3> value_lo, value_hi;            // enclosure of each function over the box
  // where the enclosure over the box contains 0: the derivative enclosure (excluding 0), and the
  // sign is that of the certified values at both ends (equal: no zero; opposite: one zero)
  std::array<std::string, 3> derivative_lo, derivative_hi;
};

template <class I>
struct bnb_box {
  I B;
  bool decided = false;
  box_verdict verdict;
  std::string note;  // why undecided
};

struct bnb_options {
  double min_log2_width = -30;  // below this a box is not split further (undecided)
  int max_boxes = 200000;
  int quad_bits = 24;  // quadrature accuracy relative to the integrand (cost, not validity)
};

struct bnb_counters {
  int evaluated = 0, decided = 0, undecided = 0, split = 0, failed_evaluations = 0;
};

// Decide one box; nullopt means "split it".
template <class I>
std::optional<box_verdict> decide_box(int l, const I& B, std::string& note, int quad_bits, int order,
                                      const curve_jet<I>* mid_jet = nullptr) {
  curve_box_sample<I> s;
  try {
    s = curve_sample(l, B, quad_bits, order, mid_jet);
  } catch (const std::exception& e) {
    note = std::string("evaluation failed: ") + e.what();
    return std::nullopt;
  }
  box_verdict v;
  std::optional<curve_values<I>> at_lo, at_hi;
  const int digits = output_digits(interval_traits<I>::precision());
  for (int k = 0; k < 3; ++k) {
    v.value_lo[k] = format_lower(s.value.g[k], digits);
    v.value_hi[k] = format_upper(s.value.g[k], digits);
    const int sg = certain_sign(s.value.g[k]);
    if (sg != 0) { v.sign[k] = sg; continue; }
    if (boost::numeric::zero_in(s.derivative[k])) { note = std::string(curve_fn_name(static_cast<curve_fn>(k))) + ": derivative encloses 0"; return std::nullopt; }
    try {
      if (!at_lo) at_lo = curve_point(l, I(B.lower()), quad_bits);
      if (!at_hi) at_hi = curve_point(l, I(B.upper()), quad_bits);
    } catch (const std::exception& e) {
      note = std::string("end-point evaluation failed: ") + e.what();
      return std::nullopt;
    }
    const int s_lo = certain_sign(at_lo->g[k]), s_hi = certain_sign(at_hi->g[k]);
    if (s_lo == 0 || s_hi == 0) { note = std::string(curve_fn_name(static_cast<curve_fn>(k))) + ": sign at an end undecided"; return std::nullopt; }
    // monotone on the box: the same certified sign at both ends means no zero, opposite signs one
    v.sign[k] = (s_lo == s_hi) ? s_lo : 0;
    v.derivative_lo[k] = format_lower(s.derivative[k], digits);
    v.derivative_hi[k] = format_upper(s.derivative[k], digits);
  }
  return v;
}

// Cover [lo, hi] (a box whose ends are exactly representable) by decided boxes.
template <class I>
std::vector<bnb_box<I>> branch_and_bound(int l, const I& range, const bnb_options& opts, bnb_counters& cnt) {
  std::vector<bnb_box<I>> done;
  std::deque<I> todo = {range};
  while (!todo.empty()) {
    const I B = todo.front();
    todo.pop_front();
    ++cnt.evaluated;
    std::string note;
    // the cheaper first-order form first, the second-order one where it does not decide
    // (sharing the jet at the midpoint)
    std::optional<curve_jet<I>> mid;
    try { mid = resonance_curve_jet(l, midpoint_interval(B), 1, opts.quad_bits); } catch (const std::exception&) {}
    auto v = decide_box(l, B, note, opts.quad_bits, 1, mid ? &*mid : nullptr);
    if (!v) v = decide_box(l, B, note, opts.quad_bits, 2, mid ? &*mid : nullptr);
    if (v) {
      done.push_back({B, true, *v, ""});
      ++cnt.decided;
    } else if (log2_radius(B) + 1 > opts.min_log2_width && cnt.evaluated < opts.max_boxes) {
      if (note.rfind("evaluation failed", 0) == 0) ++cnt.failed_evaluations;
      const I m = midpoint_interval(B);
      todo.push_front(I(m.lower(), B.upper()));
      todo.push_front(I(B.lower(), m.lower()));
      ++cnt.split;
    } else {
      done.push_back({B, false, {}, note});
      ++cnt.undecided;
    }
  }
  return done;
}

}  // namespace diskcert
