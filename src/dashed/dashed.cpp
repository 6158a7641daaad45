// The dashed curves decided beyond fourth order (see dashed.hpp).
#include "dashed/dashed.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "autodiff/dual.hpp"
#include "autodiff/linear_model.hpp"
#include "map/twist.hpp"
#include "util/parallel.hpp"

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

namespace {

using LM = linear_model<idouble, 2>;
using DLM = dual<LM>;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}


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

// The function whose zero on the dashed curve is the special point, and the normal form it needs.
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
twist_level psi_level(special_kind k) { return k == special_kind::beta2_zero ? twist_level::beta2 : twist_level::beta1; }
int psi_order(special_kind k) { return k == special_kind::beta2_zero ? 0 : 4; }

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

// A numerical point of beta1 = psi = 0 near (a, b), by Newton's method with central differences
// (round to nearest: a place to put the box X, not a proof), and the curve's slope there.
struct approximate_point {
  double a, b, slope;
};
std::optional<approximate_point> newton_point(special_kind kind, double a, double b) {
  const auto F = [&](double x, double y) {
    const twist_values<idouble> v = twist_at(idouble(x), idouble(y), psi_level(kind), psi_order(kind));
    return std::array<double, 2>{median(v.beta1), median(psi_of(kind, v))};
  };
  for (int it = 0; it < 40; ++it) {
    const double ha = 1e-7 * std::max(1.0, std::fabs(a)), hb = 1e-7 * std::max(1.0, std::fabs(b));
    const auto f = F(a, b), fa1 = F(a + ha, b), fa0 = F(a - ha, b), fb1 = F(a, b + hb), fb0 = F(a, b - hb);
    const double j00 = (fa1[0] - fa0[0]) / (2 * ha), j01 = (fb1[0] - fb0[0]) / (2 * hb);
    const double j10 = (fa1[1] - fa0[1]) / (2 * ha), j11 = (fb1[1] - fb0[1]) / (2 * hb);
    const double det = j00 * j11 - j01 * j10;
    if (!std::isfinite(det) || det == 0) return std::nullopt;
    const double da = (f[0] * j11 - f[1] * j01) / det, db = (j00 * f[1] - j10 * f[0]) / det;
    a -= da;
    b -= db;
    if (!std::isfinite(a) || !std::isfinite(b)) return std::nullopt;
    if (std::fabs(da) < 1e-14 * std::max(1.0, std::fabs(a)) && std::fabs(db) < 1e-14 * std::max(1.0, std::fabs(b)))
      return approximate_point{a, b, j01 != 0 ? -j00 / j01 : 0};
  }
  return std::nullopt;
}

}  // namespace

namespace {

// One contraction step: the part of x where beta1 (its linear model over x) can vanish, from
// beta1(t) in c + g_a t_a + g_b t_b + e = 0 (t in [-1, 1]^2 the parameters of models_of(x)); nullopt
// where there is none.  Every point of x with beta1 = 0 lies in the result.
std::optional<curve_box> narrowed(const curve_box& x, const LM& beta1, const LM& a, const LM& b) {
  const idouble one(-1, 1), rest = -(beta1.c + beta1.e);
  idouble ta = one, tb = one;
  const auto solve = [](const idouble& num, const idouble& g, idouble& t) {
    if (!certainly_nonzero(g)) return true;  // no information
    const idouble s = num / g;
    if (certainly_apart(s, t)) return false;
    t = idouble(std::max(s.lower(), t.lower()), std::min(s.upper(), t.upper()));
    return true;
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
    if (certain_sign(r.beta2) != 0) r.outcome = box_outcome::stable;
    else {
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
    if (!certainly_opposite(p.beta1_bottom, p.beta1_top)) p.note = "beta1 has no certain opposite signs on the bottom and top edges";
    else if (certain_sign(p.beta1_b) == 0) p.note = "d beta1 / db may be 0 on the box";
    else if (!certainly_opposite(p.psi_left, p.psi_right)) p.note = "psi has no certain opposite signs on the left and right edges";
    if (!p.note.empty()) return p;
    p.psi_along = psi_of(kind, da).d.range() - psi_of(kind, db).d.range() * da.beta1.d.range() / p.beta1_b;
    if (certain_sign(p.psi_along) == 0) {
      p.note = "d/da psi along the curve may be 0 on the box";
      return p;
    }
    p.located = true;
    decide_special(p, a, b);
  } catch (const std::exception& e) {
    p.note = e.what();
  }
  return p;
}

namespace {

// Step 2: the special points, from the chain boxes' centres.
struct centre_value {
  bool ok = false, has_beta2 = false;
  double a = 0, b = 0, A = 0, beta2 = 0;
};
centre_value scan_centre(const curve_box& x) {
  centre_value c;
  c.a = x.a_lo + (x.a_hi - x.a_lo) / 2;
  c.b = x.b_lo + (x.b_hi - x.b_lo) / 2;
  try {
    c.A = median(twist_at(idouble(c.a), idouble(c.b), twist_level::beta1, 4).A);
    c.ok = true;
    c.beta2 = median(*twist_at(idouble(c.a), idouble(c.b), twist_level::beta2, 0).beta2);
    c.has_beta2 = std::isfinite(c.beta2);
  } catch (const std::exception&) {
  }
  return c;
}

struct candidate {
  special_kind kind;
  double a, b;  // a starting point between two centres
};
std::vector<candidate> special_candidates(const std::vector<centre_value>& s) {
  std::vector<candidate> out;
  const auto between = [&](special_kind k, size_t i, size_t j, double fi, double fj) {
    const double t = fi / (fi - fj);
    out.push_back({k, s[i].a + t * (s[j].a - s[i].a), s[i].b + t * (s[j].b - s[i].b)});
  };
  const std::pair<special_kind, double> levels[] = {
      {special_kind::crossing, 0.0}, {special_kind::resonance_1_6, 0.5}, {special_kind::resonance_1_3, -0.5}};
  std::optional<size_t> last;  // the last centre with beta2
  for (size_t k = 0; k < s.size(); ++k) {
    if (!s[k].ok) continue;
    if (k + 1 < s.size() && s[k + 1].ok)
      for (const auto& [kind, c] : levels)
        if ((s[k].A - c) * (s[k + 1].A - c) < 0) between(kind, k, k + 1, s[k].A - c, s[k + 1].A - c);
    if (!s[k].has_beta2) continue;
    // a sign change of beta2 with A of one sign in between is a zero (through A = 0 it is the pole)
    if (last && s[*last].beta2 * s[k].beta2 < 0 && s[*last].A * s[k].A > 0) between(special_kind::beta2_zero, *last, k, s[*last].beta2, s[k].beta2);
    last = k;
  }
  return out;
}

bool overlaps(const curve_box& x, const curve_box& y) {
  return x.a_lo <= y.a_hi && y.a_lo <= x.a_hi && x.b_lo <= y.b_hi && y.b_lo <= x.b_hi;
}

// Step 3 for one chain box: bisection, depth first, at most `budget` tests.
struct chain_box_tree {
  std::vector<dashed_box> leaves, splits;
};
chain_box_tree decide_chain_box(const curve_box& box, const std::vector<curve_box>& excluded, int max_depth, int budget) {
  chain_box_tree tree;
  std::vector<std::pair<curve_box, int>> stack{{box, 0}};
  while (!stack.empty()) {
    const auto [x, depth] = stack.back();
    stack.pop_back();
    if (std::any_of(excluded.begin(), excluded.end(), [&](const curve_box& X) { return inside(x, X); })) {
      dashed_box s;
      s.box = s.tested = x;
      s.outcome = box_outcome::special;
      tree.leaves.push_back(s);
      continue;
    }
    if (budget <= 0) {
      dashed_box u;
      u.box = u.tested = x;
      u.reason = undecided_reason::budget;
      u.note = "the test budget of this chain box is spent";
      tree.leaves.push_back(u);
      continue;
    }
    --budget;
    dashed_box t = test_dashed_box(x);
    if (t.outcome != box_outcome::undecided || depth >= max_depth) {
      tree.leaves.push_back(t);
      continue;
    }
    // the untested rest of x holds no point of the curve: the halves cover `tested`
    const auto [first, second] = halves(t);
    stack.push_back({second, depth + 1});
    stack.push_back({first, depth + 1});
    tree.splits.push_back(t);
  }
  const auto by_place = [](const dashed_box& p, const dashed_box& q) {
    return p.box.a_lo != q.box.a_lo ? p.box.a_lo < q.box.a_lo : p.box.b_lo < q.box.b_lo;
  };
  std::sort(tree.leaves.begin(), tree.leaves.end(), by_place);
  std::sort(tree.splits.begin(), tree.splits.end(), by_place);
  return tree;
}

}  // namespace

std::pair<curve_box, curve_box> halves(const dashed_box& t) {
  const curve_box& y = t.tested;
  const bool in_a = t.split == 0 || (t.split < 0 && y.a_hi - y.a_lo >= y.b_hi - y.b_lo);
  const double am = y.a_lo + (y.a_hi - y.a_lo) / 2, bm = y.b_lo + (y.b_hi - y.b_lo) / 2;
  if (in_a) return {{y.a_lo, am, y.b_lo, y.b_hi}, {am, y.a_hi, y.b_lo, y.b_hi}};
  return {{y.a_lo, y.a_hi, y.b_lo, bm}, {y.a_lo, y.a_hi, bm, y.b_hi}};
}

special_point locate_special_point(special_kind kind, double a, double b) {
  special_point p;
  p.kind = kind;
  const std::optional<approximate_point> x = newton_point(kind, a, b);
  if (!x) {
    p.note = "Newton's method did not converge from the estimate";
    return p;
  }
  for (double s : {1e-7, 1e-6, 1e-8, 1e-5, 1e-9}) {
    const double S = s * (2 * std::fabs(x->slope) + 1);
    p = prove_special_point(kind, {x->a - s, x->a + s, x->b - S, x->b + S});
    if (p.located) return p;
  }
  return p;
}

stability along_curve_verdict(size_t chain_boxes, int gaps, long undecided_boxes, bool all_special_located) {
  return chain_boxes > 0 && gaps == 0 && undecided_boxes == 0 && all_special_located ? stability::stable : stability::undecided;
}

dashed_result follow_dashed(const dashed_options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  dashed_result r;
  r.options = o;
  r.chain = trace_delta_zero(o.region, o.b_max, o.progress, o.cells);
  r.trace_seconds = seconds_since(t0);
  const std::vector<curve_box>& chain = r.chain.boxes;
  if (chain.empty()) {
    r.seconds = seconds_since(t0);
    return r;
  }
  r.covered_lo = chain.front().a_lo;
  r.covered_hi = chain.back().a_hi;

  const auto t1 = std::chrono::steady_clock::now();
  std::vector<centre_value> scan(chain.size());
  parallel_for(chain.size(), o.threads, [&](size_t k) { scan[k] = scan_centre(chain[k]); });
  const std::vector<candidate> candidates = special_candidates(scan);
  std::vector<special_point> found(candidates.size());
  parallel_for(candidates.size(), o.threads, [&](size_t k) { found[k] = locate_special_point(candidates[k].kind, candidates[k].a, candidates[k].b); });
  std::vector<curve_box> excluded;
  for (const special_point& p : found) {
    if (p.located && std::any_of(excluded.begin(), excluded.end(), [&](const curve_box& X) { return overlaps(X, p.box); })) continue;  // found twice
    r.special_points.push_back(p);
    if (p.located) excluded.push_back(p.box);
  }
  r.special_seconds = seconds_since(t1);
  if (o.progress) o.progress("dashed curve of region " + std::to_string(o.region) + ": " + std::to_string(r.special_points.size()) + " special points");

  const auto t2 = std::chrono::steady_clock::now();
  std::vector<chain_box_tree> leaves(chain.size());
  const auto decide = [&](size_t k) { leaves[k] = decide_chain_box(chain[k], excluded, o.max_depth, 2000); };
  parallel_for(chain.size(), o.threads, decide);
  // zeros of beta2 the scan did not see: located from the boxes where beta2 may vanish
  for (int round = 0; round < 2; ++round) {
    std::vector<candidate> more;
    std::vector<size_t> again;
    for (size_t k = 0; k < chain.size(); ++k) {
      const auto& l = leaves[k].leaves;
      const auto u = std::find_if(l.begin(), l.end(), [](const dashed_box& x) { return x.reason == undecided_reason::beta2_may_vanish; });
      if (u == l.end()) continue;
      again.push_back(k);
      more.push_back({special_kind::beta2_zero, u->tested.a_lo + (u->tested.a_hi - u->tested.a_lo) / 2, u->tested.b_lo + (u->tested.b_hi - u->tested.b_lo) / 2});
    }
    if (more.empty()) break;
    std::vector<special_point> extra(more.size());
    parallel_for(more.size(), o.threads, [&](size_t k) { extra[k] = locate_special_point(more[k].kind, more[k].a, more[k].b); });
    const size_t before = excluded.size();
    for (const special_point& p : extra) {
      if (!p.located || std::any_of(excluded.begin(), excluded.end(), [&](const curve_box& X) { return overlaps(X, p.box); })) continue;
      r.special_points.push_back(p);
      excluded.push_back(p.box);
    }
    if (excluded.size() == before) break;
    parallel_for(again.size(), o.threads, [&](size_t i) { decide(again[i]); });
  }
  for (auto& part : leaves) {
    for (dashed_box& x : part.splits) r.splits.push_back(std::move(x));
    for (dashed_box& x : part.leaves) {
      switch (x.outcome) {
        case box_outcome::stable: ++r.stable_boxes; break;
        case box_outcome::empty: ++r.empty_boxes; break;
        case box_outcome::special: ++r.special_boxes; break;
        case box_outcome::undecided: ++r.undecided_boxes; break;
      }
      r.boxes.push_back(std::move(x));
    }
  }
  r.boxes_seconds = seconds_since(t2);
  std::sort(r.special_points.begin(), r.special_points.end(), [](const special_point& p, const special_point& q) { return p.box.a_lo < q.box.a_lo; });
  const bool all_located = std::all_of(r.special_points.begin(), r.special_points.end(), [](const special_point& p) { return p.located; });
  r.verdict_along_curve = along_curve_verdict(chain.size(), r.chain.gaps, r.undecided_boxes, all_located);
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace diskcert
