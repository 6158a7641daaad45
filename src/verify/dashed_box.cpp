// The decision of one box of a dashed curve and the proof of a special point (see dashed_box.hpp).
#include "verify/dashed_box.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "autodiff/dual.hpp"
#include "autodiff/linear_model.hpp"

namespace diskcert {

const char* special_kind_text(special_kind k) {
  switch (k) {
    case special_kind::crossing: return "crossing";
    case special_kind::resonance_1_6: return "1:6";
    case special_kind::resonance_1_3: return "1:3";
    case special_kind::beta2_zero: return "beta2_zero";
  }
  return "";
}

const char* box_outcome_text(box_outcome o) {
  switch (o) {
    case box_outcome::stable: return "stable";
    case box_outcome::empty: return "empty";
    case box_outcome::special: return "special";
    case box_outcome::undecided: return "undecided";
  }
  return "";
}

std::optional<idouble> narrow_by(const idouble& num, const idouble& g, const idouble& t) {
  if (!certainly_nonzero(g)) return t;  // no information
  const idouble s = num / g;
  if (certainly_apart(s, t)) return std::nullopt;
  return idouble(std::max(s.lower(), t.lower()), std::min(s.upper(), t.upper()));
}

box_outcome beta2_outcome(const idouble& beta2) { return certain_sign(beta2) != 0 ? box_outcome::stable : box_outcome::undecided; }

const char* location_check_text(location_check c) {
  switch (c) {
    case location_check::located: return "";
    case location_check::beta1_edges_not_opposite: return "beta1 has no certain opposite signs on the bottom and top edges";
    case location_check::beta1_b_may_vanish: return "d beta1 / db may be 0 on the box";
    case location_check::psi_edges_not_opposite: return "psi has no certain opposite signs on the left and right edges";
    case location_check::psi_along_may_vanish: return "d/da psi along the curve may be 0 on the box";
  }
  return "";
}

location_check edge_conditions(const special_point& p) {
  if (!certainly_opposite(p.beta1_bottom, p.beta1_top)) return location_check::beta1_edges_not_opposite;
  if (certain_sign(p.beta1_b) == 0) return location_check::beta1_b_may_vanish;
  if (!certainly_opposite(p.psi_left, p.psi_right)) return location_check::psi_edges_not_opposite;
  return location_check::located;
}

location_check along_condition(const idouble& psi_along) {
  return certain_sign(psi_along) == 0 ? location_check::psi_along_may_vanish : location_check::located;
}

namespace {

using LM = linear_model<idouble, 2>;
using DLM = dual<LM>;

// The linear models of a and b over the box: centre m (any double) and radius r rounded up, so that
// [m - r, m + r] contains [lo, hi].
std::pair<LM, LM> models_of(const curve_box& x) {
  const auto one = [](double lo, double hi, int k) {
    const double m = lo + (hi - lo) / 2;
    const double r = std::max((idouble(hi) - idouble(m)).upper(), (idouble(m) - idouble(lo)).upper());
    return LM::parameter(idouble(m), idouble(r), k);
  };
  return {one(x.a_lo, x.a_hi, 0), one(x.b_lo, x.b_hi, 1)};
}

// |z| over the box: in the linear model where its square is certainly positive, else from the ranges.
idouble modulus_range(const cinterval<LM>& z) {
  try {
    return modulus(z).range();
  } catch (const std::domain_error&) {
    return sqrt(square(z.re.range()) + square(z.im.range()));
  }
}

// The decision at a located special point, over its box.
void decide_special(special_point& p, const LM& a, const LM& b) {
  switch (p.kind) {
    case special_kind::crossing: {
      const twist_values<LM> v = twist_at(a, b, twist_level::beta1, 4);
      p.criterion = "(6.9)";
      p.order = 4;
      p.value = crossing_value(v.beta1.range(), modulus_range(v.g40));
      p.verdict = crossing_verdict(p.value);
      if (p.verdict == stability::undecided) p.note = "|beta1| < 2 |g40| is not certain on the box";
      return;
    }
    case special_kind::resonance_1_6:
    case special_kind::resonance_1_3: {
      const bool six = p.kind == special_kind::resonance_1_6;
      const twist_values<LM> v = twist_at(a, b, twist_level::beta2, six ? 6 : 3);
      p.criterion = six ? "1:6" : "1:3";
      p.order = 6;
      p.value = resonance_six_value(v.beta2->range(), modulus_range(v.g60));
      // the box's other points of the curve are decided by the same value (|beta2| > 2 |g60| >= 0 is
      // beta2 != 0) when A keeps off 0, the other of +-1/2 and +-1 there: A of one sign, |A| < 1
      const idouble A = v.A.range();
      p.verdict = resonance_box_verdict(A, p.value, six);
      if (!resonance_box_apart(A, six)) p.note = "A may be 0 or +-1 on the box";
      else if (p.verdict == stability::undecided) p.note = "|beta2| - 2 |g60| may be 0 on the box: order 8 is needed";
      return;
    }
    case special_kind::beta2_zero: {
      const twist_values<LM> v = twist_at(a, b, twist_level::beta3, 0);
      p.criterion = "beta3";
      p.order = 8;
      p.value = v.beta3->range();
      // Moser's theorem with beta3 needs mu^N != 1 for the N that act at degree <= 8 (map/twist.hpp)
      const idouble A = v.A.range();
      p.verdict = beta3_box_verdict(A, p.value);
      if (!non_resonant_to_eight(A)) p.note = "A may be at a resonance of order at most 8 on the box";
      else if (p.verdict == stability::undecided) p.note = "beta3 may be 0 on the box: order 10 is needed";
      return;
    }
  }
}


// One contraction step: the part of x where beta1 (its linear model over x) can vanish, from
// beta1(t) in c + g_a t_a + g_b t_b + e = 0 (t in [-1, 1]^2 the parameters of models_of(x)); nullopt
// where there is none.  Every point of x with beta1 = 0 lies in the result.
std::optional<curve_box> narrowed(const curve_box& x, const LM& beta1, const LM& a, const LM& b) {
  const idouble one(-1, 1), rest = -(beta1.c + beta1.e);
  idouble ta = one, tb = one;
  const auto solve = [](const idouble& num, const idouble& g, idouble& t) {
    const std::optional<idouble> n = narrow_by(num, g, t);
    if (n) t = *n;
    return n.has_value();
  };
  if (!solve(rest - beta1.g[0] * ta, beta1.g[1], tb)) return std::nullopt;
  if (!solve(rest - beta1.g[1] * tb, beta1.g[0], ta)) return std::nullopt;
  const idouble A = a.c + a.g[0] * ta, B = b.c + b.g[1] * tb;
  curve_box y{std::max(x.a_lo, A.lower()), std::min(x.a_hi, A.upper()), std::max(x.b_lo, B.lower()), std::min(x.b_hi, B.upper())};
  if (y.a_lo > y.a_hi || y.b_lo > y.b_hi) return std::nullopt;
  return y;
}

// The direction in which the model varies most over the box (0: a, 1: b).
int steepest(const LM& v) { return boost::numeric::norm(v.g[0]) >= boost::numeric::norm(v.g[1]) ? 0 : 1; }

}  // namespace

dashed_box test_dashed_box(const curve_box& x) {
  dashed_box r;
  r.box = x;
  r.tested = x;
  try {
    // narrow to the curve, twice at most (the second step gains where the first one shrank the box)
    twist_values<LM> v;
    for (int round = 0; round < 2; ++round) {
      const auto [a, b] = models_of(r.tested);
      v = twist_at(a, b, twist_level::beta1, 4);  // degree 3: cheap
      const std::optional<curve_box> y = narrowed(r.tested, v.beta1, a, b);
      if (!y) {
        r.outcome = box_outcome::empty;
        return r;
      }
      r.tested = *y;
    }
    r.A = v.A.range();
    r.split = steepest(v.A);
    if (!non_resonant_to_six(r.A)) {
      r.reason = undecided_reason::resonance;
      r.note = "A may be 0 or +-1/2 on the box (a resonance of order at most 6)";
      return r;
    }
    const auto [a, b] = models_of(r.tested);
    const twist_values<LM> w = twist_at(a, b, twist_level::beta2, 0);
    r.A = w.A.range();
    r.beta2 = w.beta2->range();
    r.split = steepest(*w.beta2);
    r.outcome = beta2_outcome(r.beta2);
    if (r.outcome != box_outcome::stable) {
      r.reason = undecided_reason::beta2_may_vanish;
      r.note = "beta2 may be 0 on the box";
    }
  } catch (const std::exception& e) {
    r.reason = undecided_reason::failed;
    r.note = e.what();
  }
  return r;
}

special_point prove_special_point(special_kind kind, const curve_box& X) {
  special_point p;
  p.kind = kind;
  p.box = X;
  try {
    const twist_level level = psi_level(kind);
    const int order = psi_order(kind);
    const auto [a, b] = models_of(X);
    const auto edge = [&](const curve_box& e) {
      const auto [ea, eb] = models_of(e);
      return twist_at(ea, eb, level, order);
    };
    const twist_values<LM> bottom = edge({X.a_lo, X.a_hi, X.b_lo, X.b_lo}), top = edge({X.a_lo, X.a_hi, X.b_hi, X.b_hi});
    const twist_values<LM> left = edge({X.a_lo, X.a_lo, X.b_lo, X.b_hi}), right = edge({X.a_hi, X.a_hi, X.b_lo, X.b_hi});
    p.beta1_bottom = bottom.beta1.range();
    p.beta1_top = top.beta1.range();
    p.psi_left = psi_of(kind, left).range();
    p.psi_right = psi_of(kind, right).range();
    const twist_values<DLM> da = twist_at(DLM(a, LM(1)), DLM(b, LM(0)), level, order);
    const twist_values<DLM> db = twist_at(DLM(a, LM(0)), DLM(b, LM(1)), level, order);
    p.beta1_b = db.beta1.d.range();
    const location_check edges = edge_conditions(p);
    if (edges != location_check::located) {
      p.note = location_check_text(edges);
      return p;
    }
    p.psi_along = psi_of(kind, da).d.range() - psi_of(kind, db).d.range() * da.beta1.d.range() / p.beta1_b;
    const location_check along = along_condition(p.psi_along);
    if (along != location_check::located) {
      p.note = location_check_text(along);
      return p;
    }
    p.located = true;
    decide_special(p, a, b);
  } catch (const std::exception& e) {
    p.note = e.what();
  }
  return p;
}

std::pair<curve_box, curve_box> halves(const dashed_box& t) {
  const curve_box& y = t.tested;
  const bool in_a = t.split == 0 || (t.split < 0 && y.a_hi - y.a_lo >= y.b_hi - y.b_lo);
  const double am = y.a_lo + (y.a_hi - y.a_lo) / 2, bm = y.b_lo + (y.b_hi - y.b_lo) / 2;
  if (in_a) return {{y.a_lo, am, y.b_lo, y.b_hi}, {am, y.a_hi, y.b_lo, y.b_hi}};
  return {{y.a_lo, y.a_hi, y.b_lo, bm}, {y.a_lo, y.a_hi, bm, y.b_hi}};
}

stability along_curve_verdict(size_t chain_boxes, int gaps, long undecided_boxes, bool all_special_located) {
  return chain_boxes > 0 && gaps == 0 && undecided_boxes == 0 && all_special_located ? stability::stable : stability::undecided;
}

}  // namespace diskcert
