// The records of a dashed-curve certificate that the checker derives again (dashed_record.hpp).
#include "records/dashed_record.hpp"

#include <sstream>

#include "records/enclosure.hpp"
#include "verify/curve_certificate.hpp"

namespace diskcert {

json::value exact_box_json(const curve_box& x) {
  return json::object{{"a_lo", exact_hex(mp_real(x.a_lo))}, {"a_hi", exact_hex(mp_real(x.a_hi))},
                      {"b_lo", exact_hex(mp_real(x.b_lo))}, {"b_hi", exact_hex(mp_real(x.b_hi))}};
}

json::value special_point_json(const special_point& p) {
  json::object o{{"kind", special_kind_text(p.kind)},
                 {"located", p.located},
                 {"a", enclosure_json(idouble(p.box.a_lo, p.box.a_hi))},
                 {"b", enclosure_json(idouble(p.box.b_lo, p.box.b_hi))},
                 {"box_exact", exact_box_json(p.box)}};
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

const char* psi_text(special_kind k) {
  switch (k) {
    case special_kind::crossing: return "A";
    case special_kind::resonance_1_6: return "A - 1/2";
    case special_kind::resonance_1_3: return "A + 1/2";
    case special_kind::beta2_zero: return "beta2";
  }
  return "";
}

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
  json::object l{{"outcome", box_outcome_text(x.outcome)}, {"box", exact_box_json(x.box)}};
  if (x.outcome == box_outcome::stable || x.outcome == box_outcome::empty) l.emplace_back("tested", exact_box_json(x.tested));
  if (x.outcome == box_outcome::stable) {
    l.emplace_back("A", enclosure_json(x.A));
    l.emplace_back("beta2", enclosure_json(x.beta2));
  }
  return l;
}

json::value dashed_split_json(const dashed_box& x) {
  return json::object{{"box", exact_box_json(x.box)}, {"tested", exact_box_json(x.tested)}, {"direction", x.split == 0 ? "a" : (x.split == 1 ? "b" : "longer")}};
}

}  // namespace diskcert
