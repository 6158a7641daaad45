// The dashed-curve certificate as JSON, Markdown and text (dashed_report.hpp).
#include "report/dashed_report.hpp"

#include "records/dashed_record.hpp"

#include <sstream>

#include "verify/curve_certificate.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"
#include "report/report_index.hpp"

namespace diskcert {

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
  for (const curve_box& b : r.chain.boxes) chain_boxes.push_back(exact_box_json(b));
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
