#include "verify/map_witness.hpp"

#include <stdexcept>

#include "interval/decimal.hpp"
#include "map/impact_map.hpp"
#include "map/lie_normal_form.hpp"
#include "model/first_approximation.hpp"

namespace diskcert {

route_witness map_witness(int l, curve_fn kind, const mp_real& lo, const mp_real& hi, int bits, int cap_bits) {
  route_witness w;
  const auto k = static_cast<size_t>(kind);
  for (int p = bits; p <= cap_bits; p *= 2) {
    precision_guard g(p);
    w.precision_bits = p;
    try {
      const imp at_lo = map_curve_point(l, imp(lo)).g[k], at_hi = map_curve_point(l, imp(hi)).g[k];
      w.at_lo = at_lo;
      w.at_hi = at_hi;
      const int digits = output_digits(p);
      w.g_at_lo_lo = format_lower(at_lo, digits);
      w.g_at_lo_hi = format_upper(at_lo, digits);
      w.g_at_hi_lo = format_lower(at_hi, digits);
      w.g_at_hi_hi = format_upper(at_hi, digits);
      const int s_lo = certain_sign(at_lo), s_hi = certain_sign(at_hi);
      const bool decided = s_lo != 0 && s_hi != 0;
      w.sign_change = decided && s_lo != s_hi;
      w.note = w.sign_change ? "" : (decided ? "no sign change" : "a sign is not decided");
      if (decided) break;  // more precision cannot change certain signs
    } catch (const std::exception& e) {
      w.note = e.what();
    }
  }
  return w;
}

higher_order_result higher_order_at_end(int l, const mp_real& lo, const mp_real& hi, int bits) {
  higher_order_result h;
  precision_guard g(bits);
  try {
    const imp b = imp_box(lo, hi);
    const evaluation<imp> where = evaluate_resonant<imp>(l, b, q_a);
    const impact_map_jets<imp> P = impact_map(*where.a, b, 5);
    const lie_normal_form<imp> nf = lie_normalise_map(P.q1, P.p1, 4);
    const imp d6 = delta6(nf);  // refuses (throws) unless the sign of beta1 = h22 is certain
    h = higher_order_decision(d6, certainly_positive(nf.h(2, 2).re), bits);
  } catch (const std::exception& e) {
    h.note = e.what();
  }
  return h;
}

higher_order_result higher_order_decision(const imp& d6, bool beta1_positive, int bits) {
  higher_order_result h;
  const int digits = output_digits(bits);
  h.value = d6;
  h.value_lo = format_lower(d6, digits);
  h.value_hi = format_upper(d6, digits);
  h.beta1_positive = beta1_positive;
  const imp s = beta1_positive ? d6 : -d6;
  h.verdict = verdict_of_sign(s);
  if (h.verdict == stability::undecided) h.note = "the enclosure of Delta6 contains 0: order 8 is needed";
  return h;
}

}  // namespace diskcert
