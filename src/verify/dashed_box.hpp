#pragma once
// One box of a dashed curve of Fig. 3 (delta = 0 off resonance, dashed/dashed.hpp) and its decision, and
// the proof of a special point in a box X: what follow_dashed keeps, and what the checker proves again
// from the recorded boxes alone.
//   test_dashed_box(x): x narrowed to the part where the linear model of beta1 can vanish (one
//     contraction step in b and in a); then empty (no such part: no point of the curve), stable (A
//     excludes 0, +-1/2, +-1 and beta2 excludes 0 on the narrowed box: every point of the curve in it is
//     stable by the sixth-order twist) or undecided (with the direction to bisect).
//   prove_special_point(kind, X): beta1 has opposite certain signs on the bottom and top edges of X and
//     d beta1/db != 0 on X; psi has opposite certain signs on the left and right edges and
//     d/da psi(a, phi(a)) != 0 on X; so X holds exactly one point of beta1 = psi = 0, whose verdict is
//     then enclosed over X.
// Every enclosure is over the whole box (linear models in double intervals, map route).
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "interval/interval.hpp"
#include "map/twist.hpp"
#include "model/evaluate.hpp"
#include "verify/chain_box.hpp"

namespace diskcert {

enum class special_kind { crossing, resonance_1_6, resonance_1_3, beta2_zero };
// The contract names: "crossing", "1:6", "1:3", "beta2_zero".
const char* special_kind_text(special_kind k);

struct special_point {
  special_kind kind = special_kind::crossing;
  bool located = false;
  curve_box box{};  // X: exact double ends
  // the proof of existence and uniqueness in X (enclosures over the named part of X)
  idouble beta1_bottom, beta1_top;  // beta1 on the bottom and top edges
  idouble beta1_b;                  // d beta1 / db on X
  idouble psi_left, psi_right;      // psi on the left and right edges
  idouble psi_along;                // d/da psi(a, phi(a)) on X
  // the decision
  std::string criterion;  // short name: "(6.9)", "1:6", "1:3", "beta3"
  int order = 0;          // the degree of the normal form that decides: 4, 6 or 8
  idouble value;          // the criterion's quantity over X
  stability verdict = stability::undecided;
  std::string note;       // why it was not located or not decided
};

enum class box_outcome { stable, empty, special, undecided };
// The contract names: "stable", "empty", "special", "undecided".
const char* box_outcome_text(box_outcome o);

// Why a box stays undecided.
enum class undecided_reason { none, resonance, beta2_may_vanish, budget, failed };

struct dashed_box {
  curve_box box{};     // the part of a chain box this leaf answers for
  curve_box tested{};  // where beta1 = 0 can be in it (the linear model of beta1 excludes 0 elsewhere)
  box_outcome outcome = box_outcome::undecided;
  idouble A, beta2;  // over `tested` (stable boxes; A also for the others where computed)
  undecided_reason reason = undecided_reason::none;
  std::string note;  // undecided: the last reason, in words
  int split = -1;    // undecided: the direction to bisect next (0: a, 1: b), from the models' slopes
};

// The function psi whose zero on the dashed curve is the special point of kind k, and the normal form
// it needs (level and order of twist_at).
template <class T>
T psi_of(special_kind k, const twist_values<T>& v) {
  switch (k) {
    case special_kind::crossing: return v.A;
    case special_kind::resonance_1_6: return v.A - T(0.5);
    case special_kind::resonance_1_3: return v.A + T(0.5);
    case special_kind::beta2_zero: return *v.beta2;
  }
  throw std::logic_error("psi_of: unknown kind");
}
inline twist_level psi_level(special_kind k) { return k == special_kind::beta2_zero ? twist_level::beta2 : twist_level::beta1; }
inline int psi_order(special_kind k) { return k == special_kind::beta2_zero ? 0 : 4; }


// The verdict along the curve, from what was proved (the one rule follow_dashed and the checker apply):
// stable only when the chain has boxes and no gap (every point of delta = 0 over the covered a-range
// lies in a chain box), no leaf is undecided and every special point found was located; else undecided.
stability along_curve_verdict(size_t chain_boxes, int gaps, long undecided_boxes, bool all_special_located);

// Whether the box x lies inside X (a leaf inside a located special point's box belongs to that point).
inline bool inside(const curve_box& x, const curve_box& X) {
  return x.a_lo >= X.a_lo && x.a_hi <= X.a_hi && x.b_lo >= X.b_lo && x.b_hi <= X.b_hi;
}

// The rules that turn the enclosures into the steps' answers, each from certain signs only (an
// enclosure touching or containing the threshold gives the cautious answer), for the tests' known
// answers as well as for the steps:
// step 3's contraction in one parameter t of [-1, 1]: the part of t where g t can equal num (num / g
// intersected with t), nullopt where that part is certainly empty, t itself where g may be 0;
std::optional<idouble> narrow_by(const idouble& num, const idouble& g, const idouble& t);
// step 3's verdict on the narrowed box (A already apart from the resonances): stable where beta2 is
// certainly nonzero, else undecided;
box_outcome beta2_outcome(const idouble& beta2);
// step 2's conditions for a special point: opposite certain signs of beta1 on the bottom and top edges,
// d beta1 / db certainly nonzero, opposite certain signs of psi on the left and right edges (edge_conditions,
// on those five enclosures of p), and d/da psi along the curve certainly nonzero (along_condition).
enum class location_check { located, beta1_edges_not_opposite, beta1_b_may_vanish, psi_edges_not_opposite, psi_along_may_vanish };
const char* location_check_text(location_check c);  // the note of a special point that is not located
location_check edge_conditions(const special_point& p);
location_check along_condition(const idouble& psi_along);

// The building blocks, for tests.
// One box without bisection (step 3).
dashed_box test_dashed_box(const curve_box& x);
// The two halves of an undecided box's tested part across its split direction (step 3's bisection).
std::pair<curve_box, curve_box> halves(const dashed_box& t);
// The proof of step 2 for the special point of `kind` in X, and its decision.
special_point prove_special_point(special_kind kind, const curve_box& X);
}  // namespace diskcert
