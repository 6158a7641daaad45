// One evaluation request (see point_eval.hpp).
#include "model/point_eval.hpp"

#include "model/curve_functions.hpp"
#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "util/input.hpp"

#include <limits>

namespace diskcert {

namespace {

template <class I>
I parse_input(const std::string& text, const std::string& what) {
  I x;
  try {
    x = parse_interval<I>(text);
  } catch (const std::invalid_argument& e) {
    throw input_error(what + ": " + e.what());
  }
  // a positive decimal below the smallest positive double encloses as [0, tiny]: say so, not "must be > 0"
  if (!(x.lower() > 0) && x.upper() > 0 && x.upper() < std::numeric_limits<double>::min())
    throw input_error(what + " = '" + text + "' underflows: in double intervals it is below the smallest positive double (about 4.9e-324), "
                      "which this release does not evaluate");
  if (!(x.lower() > 0)) throw input_error(what + " must be > 0, got '" + text + "'");
  return x;
}

// A thick b (an interval, not a decimal's enclosure): the naive interval evaluation of delta and
// rho over the box suffers from dependency.  The second-order form in b of the certification
// (value and derivative at the midpoint, second derivative over the box) is valid for the whole
// box too; both are intersected, and the verdict is re-read from them.
template <class I>
void tighten_on_box(evaluation<I>& ev, int l, const I& b) {
  if (!ev.delta || !ev.rho) return;
  const curve_box_sample<I> s = curve_sample(l, b, 0, 2);
  ev.delta = boost::numeric::intersect(*ev.delta, s.value.delta);
  ev.rho = boost::numeric::intersect(*ev.rho, s.value.rho);
  // |delta| - rho from g- = delta + rho and g+ = delta - rho where the sign of delta is certain
  I margin = abs(*ev.delta) - *ev.rho;
  if (certainly_negative(*ev.delta)) margin = boost::numeric::intersect(margin, -(s.value.g[0]));
  if (certainly_positive(*ev.delta)) margin = boost::numeric::intersect(margin, s.value.g[1]);
  set_resonant_verdict(ev, margin, "on the whole b-box (second-order form in b)");
}

}  // namespace

template <class I>
evaluation<I> evaluate_request(const point_request& r) {
  const I b = parse_input<I>(r.b_text, "--b");
  if (r.region) {
    if (*r.region < 1 || *r.region > max_region)
      throw input_error("--region must be an integer in [1, " + std::to_string(max_region) + "], got " + std::to_string(*r.region));
    evaluation<I> ev = evaluate_resonant_text<I>(*r.region, r.b_text, r.want);
    if ((r.want & (q_delta | q_rho)) && log2_radius(b) > log2_magnitude(b) - 40) tighten_on_box(ev, *r.region, b);
    return ev;
  }
  if (!r.a_text) throw input_error("give exactly one of --region L (a point of the resonance curve) or --a A");
  const I a = parse_input<I>(*r.a_text, "--a");
  try {
    return evaluate_point<I>(a, b, r.want);
  } catch (const std::invalid_argument& e) {
    throw input_error(e.what());
  }
}

template evaluation<idouble> evaluate_request<idouble>(const point_request&);
template evaluation<imp> evaluate_request<imp>(const point_request&);

}  // namespace diskcert
