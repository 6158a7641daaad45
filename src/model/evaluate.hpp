#pragma once
// The evaluation chain at one parameter point: what `diskcert eval` computes.
//
// evaluate_resonant<I>(l, b, want): the point of the resonance curve of region l at b
//   (b a box, b > 0).  a is enclosed by resonance.hpp; on the curve A = 0 exactly, so
//   lambda = (2l-1)/4 and n = 2l-1 exactly, and kappa = |sin 2a|^(-1/2).
// evaluate_point<I>(a, b, want): any point.  The strip l follows from a; A by (5.3);
//   if |A| >= 1 is certain, only a, A, |A| and the verdict unstable_first_approximation
//   are returned; if |A| < 1 is certain, lambda by (5.5), kappa by (6.3), and d, e, rho
//   only when the enclosure of 4 lambda contains an integer n (the point may be resonant).
//
// Every returned interval encloses the exact quantity for all (a, b) in the input boxes.
// `want` lists the quantities asked for; only those and what they depend on are computed
// (A and lambda need no integral; c11 needs K2 only; c02, d, e need K4).
//
// Verdicts (the conclusion of (5.3), (6.8), (6.9), never stronger than the enclosures):
//   unstable_first_approximation : |A| > 1 certified;
//   stable   : on the curve, |delta| - rho > 0 certified; off it, 4 lambda excludes every
//              integer and 0 is not in delta, or both tests hold;
//   unstable : on the curve, |delta| - rho < 0 certified;
//   undecided: anything else (an enclosure straddles the decision boundary, or the point
//              cannot be placed), or a quantity the verdict needs was not asked for.
#include <optional>
#include <string>
#include <vector>

#include "interval/interval.hpp"
#include "interval/sign.hpp"
#include "quadrature/validated_integral.hpp"

namespace diskcert {

enum quantity : unsigned {
  q_a = 1u << 0, q_A = 1u << 1, q_abs_A = 1u << 2, q_lambda = 1u << 3, q_kappa = 1u << 4, q_c20 = 1u << 5,
  q_c11 = 1u << 6, q_c02 = 1u << 7, q_delta = 1u << 8, q_d = 1u << 9, q_e = 1u << 10, q_rho = 1u << 11,
  q_all = (1u << 12) - 1
};

// Quantity names as used by --only and the JSON keys, in output order.
const std::vector<std::pair<std::string, quantity>>& quantity_names();
// The closure of `want` under "needs".
unsigned quantity_closure(unsigned want);

struct step_time {
  std::string step;
  double seconds;
};

// The conclusion of (5.3), (6.8), (6.9) at a point or on a box.
enum class stability {
  not_asked,                     // the quantities asked for do not decide it
  unstable_first_approximation,  // |A| > 1 certified
  stable,
  unstable,
  undecided
};
// A criterion of the form "stable where X > 0, unstable where X < 0" on an enclosure of X: stable
// when it is certainly positive, unstable when certainly negative, undecided when it may be 0.  Used
// for |delta| - rho (6.9), sgn(beta1) Delta6 at a section end and |beta2| - 2 |g60| at 1:6 / 1:3.
template <class I>
stability verdict_of_sign(const I& x) {
  return certainly_positive(x) ? stability::stable : (certainly_negative(x) ? stability::unstable : stability::undecided);
}
// The contract names ("stable", ...; empty for not_asked), used by every report.
inline const char* stability_text(stability s) {
  switch (s) {
    case stability::not_asked: return "";
    case stability::unstable_first_approximation: return "unstable_first_approximation";
    case stability::stable: return "stable";
    case stability::unstable: return "unstable";
    case stability::undecided: return "undecided";
  }
  return "";
}

template <class I>
struct evaluation {
  int region = 0;
  std::optional<int> n;  // resonance order used for d, e (on the curve: 2l-1)
  bool on_resonance_curve = false;
  std::optional<I> a, b, A, abs_A, lambda, kappa, c20, c11, c02, delta, d, e, rho;
  stability verdict = stability::not_asked;
  std::string verdict_reason;
  // proof data
  std::optional<I> resonance_box;     // X0 of the interval Newton test (on the curve)
  int newton_steps = 0;
  std::optional<I> stability_margin;  // |delta| - rho (on the curve)
  quadrature_stats quad;
  bool integrals_done = false;
  std::string node_arithmetic;  // how the quadrature's node sums were evaluated (empty: in the arithmetic itself)
  std::vector<step_time> timings;
};

// The verdict on a resonance curve (6.9) from an enclosure of |delta| - rho, stored with it in ev;
// `where` says on what the enclosure holds ("on the resonance curve", "on the whole b-box ...").
template <class I>
void set_resonant_verdict(evaluation<I>& ev, const I& margin, const std::string& where) {
  ev.stability_margin = margin;
  ev.verdict = verdict_of_sign(margin);
  if (ev.verdict == stability::stable) {
    ev.verdict_reason = "|delta| - rho > 0 certified " + where + " (6.9)";
  } else if (ev.verdict == stability::unstable) {
    ev.verdict_reason = "|delta| - rho < 0 certified " + where + " (6.9)";
  } else {
    ev.verdict_reason = "the enclosure of |delta| - rho " + where + " contains 0: fourth-order terms do not decide";
  }
}

// The verdict off the resonance curve from ev.delta (and ev.rho, ev.n), given the integers n the
// enclosure of 4 lambda may equal: (6.8) when there are none, both (6.8) and (6.9) when there is one.
template <class I>
void set_point_verdict(evaluation<I>& ev, const std::vector<int>& candidates);

template <class I>
evaluation<I> evaluate_resonant(int l, const I& b, unsigned want);
template <class I>
evaluation<I> evaluate_point(const I& a, const I& b, unsigned want);

// The point of the resonance curve of region l at the decimal b_text, in double intervals, with
// the accuracy of the node sums raised: b is enclosed from its text and a(b), kappa and the
// parameters computed in MPFR at 160 bits, the quadrature's node sums in double-double balls
// (interval/ddball.hpp, flight_integrals.hpp), the truncation bounds in double intervals.  Every
// returned quantity is a double interval enclosing the exact one, typically within a few ulps
// (evaluate_resonant<idouble>: a few hundred).  b_text must be a decimal; thick boxes go to
// evaluate_resonant.
evaluation<idouble> evaluate_resonant_accurate(int l, const std::string& b_text, unsigned want);

// The point of the resonance curve of region l at a decimal or box b_text, as `eval` computes it:
// in double intervals by evaluate_resonant_accurate when b_text is a decimal and an integral is
// wanted (and by evaluate_resonant, with the reason in node_arithmetic, if that fails); otherwise,
// and in MPFR intervals, by evaluate_resonant on the enclosure of b_text.
template <class I>
evaluation<I> evaluate_resonant_text(int l, const std::string& b_text, unsigned want);

}  // namespace diskcert
