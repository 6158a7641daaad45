// The dashed-curve certificate as JSON, Markdown and text (dashed_report.hpp).
#include "report/dashed_report.hpp"

#include <sstream>

#include "certify/certify.hpp"
#include "report/enclosure.hpp"
#include "report/provenance.hpp"
#include "report/report_index.hpp"

namespace diskcert {

namespace {

json::value exact_box(const curve_box& x) { return exact_box_json(x); }

}  // namespace

json::value exact_box_json(const curve_box& x) {
  return json::object{{"a_lo", exact_hex(mp_real(x.a_lo))}, {"a_hi", exact_hex(mp_real(x.a_hi))},
                      {"b_lo", exact_hex(mp_real(x.b_lo))}, {"b_hi", exact_hex(mp_real(x.b_hi))}};
}

json::value special_point_json(const special_point& p) {
  json::object o{{"kind", special_kind_text(p.kind)},
                 {"located", p.located},
                 {"a", enclosure_json(idouble(p.box.a_lo, p.box.a_hi))},
                 {"b", enclosure_json(idouble(p.box.b_lo, p.box.b_hi))},
                 {"box_exact", exact_box(p.box)}};
  if (p.located) {
    o.emplace_back("criterion", p.criterion);
    o.emplace_back("criterion_text", special_criterion_text(p));
    o.emplace_back("order", p.order);
    o.emplace_back("value", enclosure_json(p.value));
    o.emplace_back("verdict", stability_text(p.verdict));
    o.emplace_back("proof", json::object{{"beta1_on_bottom_edge", enclosure_json(p.beta1_bottom)},
                                         {"beta1_on_top_edge", enclosure_json(p.beta1_top)},
                                         {"dbeta1_db_on_box", enclosure_json(p.beta1_b)},
                                         {"psi_on_left_edge", enclosure_json(p.psi_left)},
                                         {"psi_on_right_edge", enclosure_json(p.psi_right)},
                                         {"dpsi_along_curve_on_box", enclosure_json(p.psi_along)}});
    if (!p.note.empty()) o.emplace_back("note", p.note);  // why its verdict is undecided
  } else {
    o.emplace_back("verdict", stability_text(stability::undecided));
  }
  return o;
}

namespace {

const char* psi_text(special_kind k) {
  switch (k) {
    case special_kind::crossing: return "A";
    case special_kind::resonance_1_6: return "A - 1/2";
    case special_kind::resonance_1_3: return "A + 1/2";
    case special_kind::beta2_zero: return "beta2";
  }
  return "";
}

}  // namespace

std::string special_criterion_text(const special_point& p) {
  switch (p.kind) {
    case special_kind::crossing:
      return "on the resonance curve (A = 0), (6.9) at fourth order: |beta1| - 2|g40| = 2a(|delta| - rho) < 0 is unstable";
    case special_kind::resonance_1_6:
    case special_kind::resonance_1_3:
      return std::string("at the ") + (p.kind == special_kind::resonance_1_6 ? "1:6" : "1:3") +
             " resonance with beta1 = 0, H = I^3 (beta2 + 2|g60| cos(6 phi + psi)) + O(I^4): |beta2| - 2|g60| > 0 is stable, < 0 unstable";
    case special_kind::beta2_zero:
      return "beta1 = beta2 = 0, non-resonant to order 8: the eighth-order twist beta3 = h44 != 0 is stable (Moser)";
  }
  return "";
}

namespace {
const char* beta2_criterion = "beta2 != 0: the sixth-order twist, non-resonant to order 6 (Moser's theorem)";
// What an undecided box needs next.
std::string needed_next(const dashed_box& x) {
  switch (x.reason) {
    case undecided_reason::beta2_may_vanish: return "higher-order terms needed: order 8 (beta3) where beta2 = 0";
    case undecided_reason::resonance: return "a special point's own criterion (A may be 0 or +-1/2 here): diskcert dashed locates and decides it";
    default: return "a smaller box or more precision (" + x.note + ")";
  }
}
}  // namespace

json::value dashed_box_decision_json(const dashed_box& x) {
  json::object o{{"outcome", box_outcome_text(x.outcome)}};
  if (x.outcome == box_outcome::stable) {
    o.emplace_back("verdict", "stable");
    o.emplace_back("criterion", beta2_criterion);
    o.emplace_back("beta2", enclosure_json(x.beta2));
  } else if (x.outcome == box_outcome::undecided) {
    o.emplace_back("verdict", "undecided");
    o.emplace_back("needed", needed_next(x));
  }
  return o;
}

std::string dashed_box_decision_text(const dashed_box& x) {
  if (x.outcome == box_outcome::stable) return "stable (beta2 in " + enclosure_display(x.beta2) + ", " + beta2_criterion + ")";
  if (x.outcome == box_outcome::undecided) return "undecided: " + needed_next(x);
  return box_outcome_text(x.outcome);
}

namespace {
// An end of the covered a-range rounded inward (a claim of coverage must not overstate it).
std::string covered_end(const dashed_result& r, bool lower, int digits) {
  return lower ? format_upper(idouble(r.covered_lo), digits) : format_lower(idouble(r.covered_hi), digits);
}
}  // namespace

const char* dashed_statement_text() {
  return "every point of delta = 0 inside the chain's boxes and outside the special points' boxes is stable (beta2 != 0, A not 0, "
                 "+-1/2, +-1); each special point is the only one of its kind in its box and decided by its own criterion; in a 1:6, 1:3 "
                 "or beta2_zero box every point of delta = 0 is stable (the criterion holds over the whole box), in a crossing box only "
                 "the crossing itself is decided (unstable, by (6.9)) and its other points are not";
}

const char* dashed_method_text() {
  return "map route (the exact impact map's jets and their Lie normal form) in first-order linear models over each box, "
         "double intervals with outward rounding; degree 3 for A and beta1, 5 for beta2 and g60, 7 for beta3";
}

// A leaf: its outcome and box; where beta1 = 0 can be in it (tested) unless special or undecided (an
// undecided leaf claims nothing; why it stayed undecided is in the text and Markdown); a stable leaf's A
// and beta2 over its tested part.
json::value dashed_leaf_json(const dashed_box& x) {
  json::object l{{"outcome", box_outcome_text(x.outcome)}, {"box", exact_box(x.box)}};
  if (x.outcome == box_outcome::stable || x.outcome == box_outcome::empty) l.emplace_back("tested", exact_box(x.tested));
  if (x.outcome == box_outcome::stable) {
    l.emplace_back("A", enclosure_json(x.A));
    l.emplace_back("beta2", enclosure_json(x.beta2));
  }
  return l;
}

json::value dashed_split_json(const dashed_box& x) {
  return json::object{{"box", exact_box(x.box)}, {"tested", exact_box(x.tested)}, {"direction", x.split == 0 ? "a" : (x.split == 1 ? "b" : "longer")}};
}

json::value dashed_json(const dashed_result& r) {
  json::object o{{"certificate", "dashed"}, {"region", r.options.region}};
  o.emplace_back("boxes", static_cast<long>(r.boxes.size()));
  o.emplace_back("undecided_boxes", r.undecided_boxes);
  o.emplace_back("box_counts", json::object{{"stable", r.stable_boxes}, {"empty", r.empty_boxes}, {"special", r.special_boxes}, {"undecided", r.undecided_boxes}});
  json::array specials;
  for (const auto& p : r.special_points) specials.push_back(special_point_json(p));
  o.emplace_back("special_points", specials);
  o.emplace_back("verdict_along_curve", stability_text(r.verdict_along_curve));
  o.emplace_back("covered", json::object{{"lo", covered_end(r, true, 17)}, {"hi", covered_end(r, false, 17)}});
  o.emplace_back("statement", dashed_statement_text());
  json::array chain_boxes;
  for (const curve_box& b : r.chain.boxes) chain_boxes.push_back(exact_box(b));
  o.emplace_back("chain", json::object{{"kind", chain_kind_text(chain_kind::delta_zero)},
                                       {"boxes", chain_boxes},
                                       {"gaps", r.chain.gaps},
                                       {"guarantee", chain_guarantee_text(chain_kind::delta_zero, r.options.region)}});
  json::array leaves;
  for (const auto& x : r.boxes) leaves.push_back(dashed_leaf_json(x));
  o.emplace_back("leaves", leaves);
  json::array splits;
  for (const auto& x : r.splits) splits.push_back(dashed_split_json(x));
  o.emplace_back("splits", splits);
  o.emplace_back("method", dashed_method_text());
  o.emplace_back("timings", json::array{json::object{{"step", "trace the chain"}, {"seconds", r.trace_seconds}},
                                        json::object{{"step", "special points"}, {"seconds", r.special_seconds}},
                                        json::object{{"step", "boxes"}, {"seconds", r.boxes_seconds}}});
  o.emplace_back("software", software_json());
  o.emplace_back("run", run_json());
  o.emplace_back("seconds", r.seconds);
  return o;
}

std::string dashed_text(const dashed_result& r) {
  std::ostringstream s;
  s << "diskcert dashed: the delta = 0 curve of region " << r.options.region << ", a in [" << covered_end(r, true, 6) << ", " << covered_end(r, false, 6) << "]\n";
  s << "  " << r.boxes.size() << " boxes: " << r.stable_boxes << " stable, " << r.empty_boxes << " empty, " << r.special_boxes << " special, "
    << r.undecided_boxes << " undecided\n";
  for (const auto& p : r.special_points) {
    s << "  " << special_kind_text(p.kind) << ": ";
    if (!p.located) {
      s << "not located (" << p.note << ")\n";
      continue;
    }
    s << "a in " << enclosure_display(idouble(p.box.a_lo, p.box.a_hi)) << ", b in " << enclosure_display(idouble(p.box.b_lo, p.box.b_hi)) << ": "
      << p.criterion << " = " << enclosure_display(p.value) << ", order " << p.order << ", " << stability_text(p.verdict) << "\n";
  }
  s << "verdict along the curve: " << stability_text(r.verdict_along_curve) << " (" << r.seconds << " s: chain " << r.trace_seconds
    << " s, special points " << r.special_seconds << " s, boxes " << r.boxes_seconds << " s)\n";
  return s.str();
}

std::string dashed_markdown(const dashed_result& r) {
  std::ostringstream s;
  s << "# The dashed curve delta = 0 of region " << r.options.region << "\n\n";
  s << "**Verdict along the curve: " << stability_text(r.verdict_along_curve) << ".** Every point of delta = 0 inside the chain's "
    << r.chain.boxes.size() << " boxes (a in [" << covered_end(r, true, 6) << ", " << covered_end(r, false, 6) << "]) is stable by the sixth-order twist beta2 != 0 "
    << "(Moser's theorem, non-resonant to order 6), except the special points below, each proved to be the only one of its kind in its box. "
    << "In a 1:6, 1:3 or beta2_zero point's box every point of the curve is stable (the criterion holds over the whole box); in a crossing's "
    << "box only the crossing itself is decided (unstable).\n\n";
  s << "| kind | a | b | criterion | value | order | verdict |\n|---|---|---|---|---|---|---|\n";
  for (const auto& p : r.special_points) {
    if (!p.located) {
      s << "| " << special_kind_text(p.kind) << " | | | not located: " << md_cell(p.note) << " | | | undecided |\n";
      continue;
    }
    s << "| " << special_kind_text(p.kind) << " | " << enclosure_display(idouble(p.box.a_lo, p.box.a_hi)) << " | "
      << enclosure_display(idouble(p.box.b_lo, p.box.b_hi)) << " | " << md_cell(p.criterion) << " | " << enclosure_display(p.value) << " | " << p.order << " | "
      << stability_text(p.verdict) << " |\n";
  }
  s << "\nCriteria:\n\n";
  for (const auto& p : r.special_points)
    if (p.located) s << "- " << special_kind_text(p.kind) << " (psi = " << psi_text(p.kind) << "): " << special_criterion_text(p) << ".\n";
  s << "\nBoxes: " << r.boxes.size() << " (" << r.stable_boxes << " stable, " << r.empty_boxes << " empty, " << r.special_boxes << " inside a special point's box, "
    << r.undecided_boxes << " undecided). Each special point's box X carries its proof: beta1 has opposite signs on X's bottom and top edges "
    << "and d beta1/db != 0 on X (the curve is a graph over X), psi has opposite signs on the left and right edges, and d/da psi along "
    << "the curve is != 0 on X.\n\n";
  s << "Time: " << r.seconds << " s (chain " << r.trace_seconds << " s, special points " << r.special_seconds << " s, boxes " << r.boxes_seconds
    << " s). Criteria and proofs: doc/higher-order.md, section 5.\n\n";
  s << provenance_markdown();
  return s.str();
}

}  // namespace diskcert
