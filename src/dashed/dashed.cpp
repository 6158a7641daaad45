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

namespace {

using LM = linear_model<idouble, 2>;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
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

// A special point that could not be located, with the reason (the search's note).
special_point not_located(special_kind kind, const std::string& why) {
  special_point p;
  p.kind = kind;
  p.note = "not located: " + why;
  return p;
}

}  // namespace

special_point locate_special_point(special_kind kind, double a, double b) {
  special_point p;
  p.kind = kind;
  try {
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
  } catch (const std::domain_error& e) {  // Newton's iterates left the elliptic part of the plane: not located
    return not_located(kind, e.what());
  } catch (const std::invalid_argument& e) {  // or left a, b > 0
    return not_located(kind, e.what());
  }
  return p;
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
