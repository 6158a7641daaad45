#pragma once
// The decision of one box and of one bracket, generic over the functions (the part of the branch and
// bound and of the root refinement that proves something; the searches that choose the boxes are
// branch_and_bound.hpp and root_refine.hpp).  What is shared by every search and by the checker,
// which proves each recorded box and zero again with these and nothing else.
//
// decide_box(f, B, form, why, component), for F as in branch_and_bound.hpp: for every component k,
// either the sign of f_k is certain on the whole box B (its enclosure over B excludes 0), or an
// enclosure of f_k' over B excludes 0 and f_k has certified signs at the exactly representable ends
// of B: equal, no zero; opposite, exactly one zero, and it is simple.  Anything else is no decision
// (nullopt, with the reason and the component).  The enclosures are f's; this adds no rounding.
// prove_unique_zero(f, X, d): an enclosure d of f' over the whole box X excludes 0 (so f has at most
// one zero in X).
#include <array>
#include <exception>
#include <optional>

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

template <class I, size_t K>
struct box_proof {
  std::array<box_sign, K> sign{};
  std::array<I, K> value;       // enclosure of f_k over the box
  std::array<I, K> derivative;  // enclosure of f_k' over the box (meaningful where value contains 0)
  std::array<bool, K> monotone{};  // the sign was decided by the derivative and the end values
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

// Uniqueness of the zero in X: an enclosure of f' over the whole box X excludes 0.
template <class I, class F>
bool prove_unique_zero(const F& f, const I& X, I& derivative) {
  derivative = f.derivative(X);
  return certainly_nonzero(derivative);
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
