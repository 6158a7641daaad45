// The checker for a dashed-curve certificate (see checker.hpp and dashed/dashed.hpp), from its JSON alone:
//   chain          : every chain box's guarantee, proved again from its exact ends (check_chain);
//   special points : each recorded box X proved again (prove_special_point): located as recorded, the
//                    verdict the recorded one, the recorded value an enclosure of the recomputed one;
//   boxes          : each chain box's tree walked from the chain box itself: every node tested again
//                    (test_dashed_box, deterministic in double intervals); a recorded split must be
//                    undecided with the recorded tested part, and its two halves must be recorded nodes;
//                    a stable or empty leaf must give that outcome (a stable one with the recorded tested
//                    part); a special leaf must lie inside a located special point's box;
//   covered        : inside the chain's a-range (rounded inward);
//   counts, verdict: recomputed from the walk (every recorded node reached, none twice) and compared.
// No search: the tree and the special boxes are read, never chosen.
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "check/parts.hpp"
#include "check/derived.hpp"
#include "check/reading.hpp"
#include "verify/dashed_box.hpp"
#include "records/dashed_record.hpp"
#include "model/first_approximation.hpp"
#include "util/parallel.hpp"
#include "util/enum_text.hpp"

namespace diskcert::check_detail {

namespace {

using box_key = std::tuple<double, double, double, double>;
box_key key_of(const curve_box& b) { return {b.a_lo, b.a_hi, b.b_lo, b.b_hi}; }
bool same(const curve_box& x, const curve_box& y) { return key_of(x) == key_of(y); }
std::string where(const curve_box& b) { return "box a in [" + std::to_string(b.a_lo) + ", " + std::to_string(b.a_hi) + "], b in [" + std::to_string(b.b_lo) + ", " + std::to_string(b.b_hi) + "]"; }

special_kind special_kind_of(const std::string& t) {
  if (const auto k = enum_of_text(t, std::array{special_kind::crossing, special_kind::resonance_1_6, special_kind::resonance_1_3, special_kind::beta2_zero}, special_kind_text)) return *k;
  fail(check_item::format, "unknown special point kind '" + t + "'");
}
box_outcome outcome_of(const std::string& t) {
  if (const auto o = enum_of_text(t, std::array{box_outcome::stable, box_outcome::empty, box_outcome::special, box_outcome::undecided}, box_outcome_text)) return *o;
  fail(check_item::format, "unknown box outcome '" + t + "'");
}

struct node {
  bool split = false;
  box_outcome outcome = box_outcome::undecided;
  curve_box tested{};
  const json::value* recorded = nullptr;  // its leaf or split, required to be the one derived from its test
};

// The recorded leaf or split against the one derived from the box's test (the special and undecided
// leaves are derived from their box and outcome alone).
void require_node(const node& n, const curve_box& x, const dashed_box* t) {
  dashed_box d = t ? *t : dashed_box{};
  d.box = x;
  if (!n.split) d.outcome = n.outcome;
  require_derived(*n.recorded, n.split ? dashed_split_json(d) : dashed_leaf_json(d), where(x) + ": ");
}
using node_map = std::map<box_key, node>;

// The special points' boxes, each proved again.
std::vector<curve_box> check_special_points(const json::value& doc, int threads, bool& all_located, int& items) {
  const json::array& pts = need_array(doc, "special_points");
  std::vector<special_point> again(pts.size());
  std::vector<curve_box> boxes;
  for (const json::value& p : pts) boxes.push_back(exact_curve_box(need(p, "box_exact")));
  parallel_for(pts.size(), threads, [&](size_t i) { again[i] = prove_special_point(special_kind_of(need_string(pts[i], "kind")), boxes[i]); });
  std::vector<curve_box> located;
  all_located = true;
  for (size_t i = 0; i < pts.size(); ++i) {
    const json::value& p = pts[i];
    const std::string name = need_string(p, "kind") + " point (" + where(boxes[i]) + ")";
    if (need_bool(p, "located") != again[i].located) fail(check_item::dashed_special, name + ": located is not what the proof gives again (" + again[i].note + ")");
    all_located = all_located && again[i].located;
    if (again[i].located) {
      if (need_string(p, "verdict") != stability_text(again[i].verdict)) fail(check_item::dashed_special, name + ": the verdict recomputed is " + stability_text(again[i].verdict));
      if (!recorded_contains(need(p, "value"), again[i].value)) fail(check_item::dashed_special, name + ": the recorded value does not contain the recomputed one");
      located.push_back(boxes[i]);
    }
    require_derived(p, special_point_json(again[i]), "special_points[" + std::to_string(i) + "]");
    ++items;
  }
  return located;
}

// One chain box's tree, walked from the root: the counts of its leaves by outcome; the keys of the
// nodes it reached go to `reached` (each at most once).
std::array<long, 4> walk(const curve_box& root, const node_map& nodes, const std::vector<curve_box>& special, std::set<box_key>& reached) {
  std::array<long, 4> counts{};
  std::vector<curve_box> stack{root};
  while (!stack.empty()) {
    const curve_box x = stack.back();
    stack.pop_back();
    const auto it = nodes.find(key_of(x));
    if (it == nodes.end()) fail(check_item::dashed_box, where(x) + ": a node of the tree is not recorded");
    if (!reached.insert(it->first).second) fail(check_item::dashed_box, where(x) + ": recorded twice in the tree");
    const node& n = it->second;
    if (!n.split && n.outcome == box_outcome::special) {
      if (std::none_of(special.begin(), special.end(), [&](const curve_box& X) { return inside(x, X); }))
        fail(check_item::dashed_box, where(x) + ": recorded special, but inside no located special point's box");
      require_node(n, x, nullptr);
      ++counts[static_cast<size_t>(box_outcome::special)];
      continue;
    }
    const dashed_box t = test_dashed_box(x);
    if (n.split) {
      if (t.outcome != box_outcome::undecided || !same(t.tested, n.tested)) fail(check_item::dashed_box, where(x) + ": recorded split, but the test gives " + box_outcome_text(t.outcome) + " or another tested part");
      require_node(n, x, &t);
      const auto [first, second] = halves(t);
      stack.push_back(second);
      stack.push_back(first);
      continue;
    }
    if (n.outcome != box_outcome::undecided && t.outcome != n.outcome) fail(check_item::dashed_box, where(x) + ": recorded " + box_outcome_text(n.outcome) + ", the test gives " + box_outcome_text(t.outcome));
    if (n.outcome == box_outcome::stable && !same(t.tested, n.tested)) fail(check_item::dashed_box, where(x) + ": the tested part differs");
    require_node(n, x, n.outcome == box_outcome::undecided ? nullptr : &t);
    ++counts[static_cast<size_t>(n.outcome)];
  }
  return counts;
}

// The covered a-range: recorded inward of the chain's ends; [0, 0] (nothing) without a chain.
void check_covered(const json::value& doc, const std::vector<curve_box>& roots) {
  const json::value& c = need(doc, "covered");
  if (roots.empty()) {
    const idouble zero(0);
    for (const char* end : {"lo", "hi"})
      if (!decimal_bounds(need_string(c, end), zero, true) || !decimal_bounds(need_string(c, end), zero, false))
        fail(check_item::chain_cover, "covered is not [0, 0] (nothing) for a chain without boxes");
    return;
  }
  if (!decimal_bounds(need_string(c, "lo"), idouble(roots.front().a_lo), false) || !decimal_bounds(need_string(c, "hi"), idouble(roots.back().a_hi), true))
    fail(check_item::chain_cover, "covered is not inside the chain's a-range");
}

}  // namespace

bool is_dashed_certificate(const json::value& doc) {
  const json::value* k = doc.peek("certificate");
  return k && k->as_string() && *k->as_string() == "dashed";
}

// The counts, statement and method: derived from the walk and from the one place of their texts.
void check_derived_totals(const json::value& doc, size_t leaves, long undecided) {
  if (need_integer(doc, "boxes") != static_cast<long long>(leaves)) fail(check_item::structure, "boxes is not the number of leaves, " + std::to_string(leaves));
  if (need_integer(doc, "undecided_boxes") != undecided) fail(check_item::structure, "undecided_boxes is not the recomputed " + std::to_string(undecided));
  if (need_string(doc, "statement") != dashed_statement_text()) fail(check_item::derived, "the statement is not the one the checks prove");
  if (need_string(doc, "method") != dashed_method_text()) fail(check_item::derived, "the method is not the one the boxes are tested by");
  for (const char* key : provenance_keys) provenance(doc, key);
}

void check_dashed(const json::value& doc, const check_options& opts, int& items) {
  need_string(doc, "certificate");  // "dashed": the kind (kind_of)
  const long long l = need_integer(doc, "region");
  if (l < 1 || l > max_region) fail(check_item::region, "region " + std::to_string(l));
  const json::value& chain = need(doc, "chain");
  check_chain(static_cast<int>(l), chain, chain_kind::delta_zero, opts.threads, items);
  bool all_located = true;
  const std::vector<curve_box> special = check_special_points(doc, opts.threads, all_located, items);
  // the tree: leaves and splits by their exact boxes
  node_map nodes;
  const auto add = [&](const json::value& v, bool split) {
    node n;
    n.split = split;
    n.recorded = &v;
    if (!split) n.outcome = outcome_of(need_string(v, "outcome"));
    if (split || n.outcome == box_outcome::stable || n.outcome == box_outcome::empty) n.tested = exact_curve_box(need(v, "tested"));
    if (!nodes.emplace(key_of(exact_curve_box(need(v, "box"))), n).second) fail(check_item::dashed_box, "a box is recorded twice");
  };
  for (const json::value& v : need_array(doc, "leaves")) add(v, false);
  for (const json::value& v : need_array(doc, "splits")) add(v, true);
  std::vector<curve_box> roots;
  for (const json::value& b : need_array(chain, "boxes")) roots.push_back(exact_curve_box(b));
  check_covered(doc, roots);
  // each chain box's tree is walked on its own (in parallel, the map read only)
  std::vector<std::array<long, 4>> counts(roots.size());
  std::vector<std::set<box_key>> reached(roots.size());
  std::vector<std::optional<failure>> failed(roots.size());
  parallel_for(roots.size(), opts.threads, [&](size_t i) {
    try {
      counts[i] = walk(roots[i], nodes, special, reached[i]);
    } catch (const failure& f) {
      failed[i] = f;
    }
  });
  std::array<long, 4> total{};
  std::set<box_key> seen;
  for (size_t i = 0; i < roots.size(); ++i) {
    if (failed[i]) fail(failed[i]->item, "chain box " + std::to_string(i) + ": " + failed[i]->detail);
    for (size_t k = 0; k < 4; ++k) total[k] += counts[i][k];
    for (const box_key& key : reached[i])
      if (!seen.insert(key).second) fail(check_item::dashed_box, "a node is reached from two chain boxes");
    ++items;
  }
  if (seen.size() != nodes.size()) fail(check_item::dashed_box, std::to_string(nodes.size() - seen.size()) + " recorded node(s) are not in any chain box's tree");
  const json::value& c = need(doc, "box_counts");
  for (box_outcome o : {box_outcome::stable, box_outcome::empty, box_outcome::special, box_outcome::undecided})
    if (need_integer(c, box_outcome_text(o)) != total[static_cast<size_t>(o)])
      fail(check_item::structure, std::string("the count of ") + box_outcome_text(o) + " boxes is not the recomputed " + std::to_string(total[static_cast<size_t>(o)]));
  const long long gaps = need_integer(chain, "gaps");
  if (gaps < 0 || gaps > 1000000) fail(check_item::format, "chain gaps " + std::to_string(gaps));
  const stability v = along_curve_verdict(roots.size(), static_cast<int>(gaps), total[static_cast<size_t>(box_outcome::undecided)], all_located);
  check_derived_totals(doc, need_array(doc, "leaves").size(), total[static_cast<size_t>(box_outcome::undecided)]);
  if (need_string(doc, "verdict_along_curve") != stability_text(v)) fail(check_item::verdict, std::string("verdict_along_curve is not the recomputed ") + stability_text(v));
  ++items;
}

}  // namespace diskcert::check_detail
