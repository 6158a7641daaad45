// Every verdict from a certain sign: each function that turns an enclosure into a verdict or an
// acceptance fed the case where the honest answer is "cannot tell" (it must say undecided or refuse).
// The sign predicates themselves (interval/sign.hpp) are tested with the interval layer (test_interval).
#define BOOST_TEST_MODULE sign
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "model/curve_functions.hpp"
#include "verify/small_b_tail.hpp"
#include "check/reading.hpp"
#include "diagram/trace.hpp"
#include "interval/decimal.hpp"
#include "interval/sign.hpp"
#include "map/map_route.hpp"
#include "verify/dashed_box.hpp"
#include "verify/map_witness.hpp"
#include "map/twist.hpp"
#include "model/delta_slope.hpp"
#include "model/first_approximation.hpp"
#include "model/resonance.hpp"
#include "plane/plane_bnb.hpp"
#include "json/json.hpp"
#include "test_support.hpp"

using namespace diskcert;

namespace diskcert {
inline std::ostream& operator<<(std::ostream& o, tail_status s) { return o << tail_status_text(s); }
inline std::ostream& operator<<(std::ostream& o, plane_kind k) { return o << plane_kind_text(k); }
}  // namespace diskcert

namespace {
const double tiny = std::numeric_limits<double>::denorm_min();
}  // namespace

BOOST_AUTO_TEST_CASE(sign_verdicts_are_undecided_where_the_sign_is_not_certain) {
  // sgn(beta1) Delta6 at a section end, |beta2| - 2 |g60| at 1:6 / 1:3, |delta| - rho (6.9)
  BOOST_TEST(verdict_of_sign(idouble(tiny, 1)) == stability::stable);
  BOOST_TEST(verdict_of_sign(idouble(-1, -tiny)) == stability::unstable);
  BOOST_TEST(verdict_of_sign(idouble(0, 1)) == stability::undecided);
  BOOST_TEST(verdict_of_sign(idouble(-1, 0)) == stability::undecided);
  BOOST_TEST(verdict_of_sign(idouble(-1e-300, 1)) == stability::undecided);
  BOOST_TEST(verdict_of_sign(idouble(-1, 1e-300)) == stability::undecided);
  // the crossing (6.9): unstable only when |beta1| - 2 |g40| < 0 is certain
  BOOST_TEST(crossing_verdict(idouble(-1, -tiny)) == stability::unstable);
  BOOST_TEST(crossing_verdict(idouble(-1, 0)) == stability::undecided);
  BOOST_TEST(crossing_verdict(idouble(tiny, 1)) == stability::undecided);
  BOOST_TEST(beta3_verdict(idouble(0, 1)) == stability::undecided);
  BOOST_TEST(beta3_verdict(idouble(-1, -tiny)) == stability::stable);
  // set_resonant_verdict: the verdict of an evaluation on the curve
  evaluation<idouble> ev;
  set_resonant_verdict(ev, idouble(-1e-300, 2), "here");
  BOOST_TEST(ev.verdict == stability::undecided);
  set_resonant_verdict(ev, idouble(1e-300, 2), "here");
  BOOST_TEST(ev.verdict == stability::stable);
  // a point whose b-box straddles the border |A| = 1 of region 1 (b = tan a / a, 1.5574... at a = 1):
  // neither unstable in the first approximation nor evaluated further
  const evaluation<idouble> border = evaluate_point(idouble(1), idouble(1.55, 1.57), q_all);
  BOOST_TEST(border.verdict == stability::undecided);
  BOOST_TEST(!border.delta.has_value());
  BOOST_TEST(evaluate_point(idouble(1), idouble(1.6, 1.7), q_all).verdict == stability::unstable_first_approximation);
  // the same box by the map route: refused (its normal form needs |A| < 1) or undecided, never a verdict
  // of the first approximation
  const auto map_verdict = [](const idouble& b) -> std::optional<stability> {
    try {
      return evaluate_map(idouble(1), b, 1, false).ev.verdict;
    } catch (const std::domain_error&) {
      return std::nullopt;
    }
  };
  const std::optional<stability> border_map = map_verdict(idouble(1.55, 1.57));
  BOOST_TEST((!border_map || (*border_map != stability::unstable_first_approximation && *border_map != stability::stable)));
  BOOST_TEST((map_verdict(idouble(1.6, 1.7)) == stability::unstable_first_approximation));
  // delta over a box is formed only where |A| < 1 is certain on it, and refused saying so
  const auto refused = [](const idouble& a, const idouble& b) {
    try {
      delta_on_a_box(a, b);
    } catch (const std::domain_error& e) {
      return std::string(e.what()).find("|A| < 1 is not certain") != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(refused(idouble(1), idouble(1.55, 1.57)));
  BOOST_TEST(refused(idouble(0.99, 1.01), idouble(1.5574)));
  BOOST_TEST(certainly_nonzero(delta_on_a_box(idouble(1), idouble(0.5, 0.51))));
}

// (6.8) and (6.9) off the resonance curve (set_point_verdict): stable by (6.8) only where delta != 0 is
// certain, next to a possible resonance only where |delta| > rho is certain as well.
BOOST_AUTO_TEST_CASE(point_verdicts_need_certain_signs) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const auto verdict = [](const idouble& delta, std::optional<idouble> rho, const std::vector<int>& candidates) {
    evaluation<idouble> ev;
    ev.delta = delta;
    ev.rho = rho;
    set_point_verdict(ev, candidates);
    return ev.verdict;
  };
  BOOST_TEST(verdict(idouble(tiny, 1), std::nullopt, {}) == stability::stable);
  BOOST_TEST(verdict(idouble(-1, -tiny), std::nullopt, {}) == stability::stable);
  BOOST_TEST(verdict(idouble(0, 1), std::nullopt, {}) == stability::undecided);
  BOOST_TEST(verdict(idouble(-1, 1), std::nullopt, {}) == stability::undecided);
  // one integer 4 lambda may equal: |delta| - rho decides
  BOOST_TEST(verdict(idouble(2, 3), idouble(1, 1.5), {5}) == stability::stable);
  BOOST_TEST(verdict(idouble(2, 3), idouble(1, 2), {5}) == stability::undecided);  // |delta| - rho in [0, 2]
  BOOST_TEST(verdict(idouble(-3, -2), idouble(1, 2.5), {5}) == stability::undecided);
  BOOST_TEST(verdict(idouble(-1, 3), idouble(0), {5}) == stability::undecided);
}

BOOST_AUTO_TEST_CASE(special_points_keep_off_their_resonances_on_the_whole_box) {
  const idouble decisive(1, 2);  // a value that decides, so that only A can make the verdict undecided
  // 1:6 (A = 1/2): A must be positive and below 1 on the box
  BOOST_TEST(resonance_box_verdict(idouble(0.4, 0.6), decisive, true) == stability::stable);
  BOOST_TEST(resonance_box_verdict(idouble(0, 0.6), decisive, true) == stability::undecided);
  BOOST_TEST(resonance_box_verdict(idouble(-1e-300, 0.6), decisive, true) == stability::undecided);
  BOOST_TEST(resonance_box_verdict(idouble(0.4, 1), decisive, true) == stability::undecided);
  BOOST_TEST(resonance_box_verdict(idouble(-0.6, -0.4), decisive, true) == stability::undecided);
  // 1:3 (A = -1/2): A negative and above -1
  BOOST_TEST(resonance_box_verdict(idouble(-0.6, -0.4), -decisive, false) == stability::unstable);
  BOOST_TEST(resonance_box_verdict(idouble(-0.6, 0), decisive, false) == stability::undecided);
  BOOST_TEST(resonance_box_verdict(idouble(-1, -0.4), decisive, false) == stability::undecided);
  // an undecided value stays undecided however far A keeps off
  BOOST_TEST(resonance_box_verdict(idouble(0.4, 0.6), idouble(-1, 1), true) == stability::undecided);
  // beta3 (order 8): A keeps off 0, +-1/2, +-sqrt(2)/2 and +-1
  const double r = std::sqrt(0.5);
  BOOST_TEST(beta3_box_verdict(idouble(0.55, 0.65), decisive) == stability::stable);
  BOOST_TEST(beta3_box_verdict(idouble(r - 1e-9, r + 1e-9), decisive) == stability::undecided);
  BOOST_TEST(beta3_box_verdict(idouble(-r - 1e-9, -r + 1e-9), decisive) == stability::undecided);
  BOOST_TEST(beta3_box_verdict(idouble(0.45, 0.55), decisive) == stability::undecided);
  BOOST_TEST(beta3_box_verdict(idouble(-0.55, -0.45), decisive) == stability::undecided);
  BOOST_TEST(beta3_box_verdict(idouble(-0.1, 0.1), decisive) == stability::undecided);
  BOOST_TEST(beta3_box_verdict(idouble(0.75, 1), decisive) == stability::undecided);
  BOOST_TEST(beta3_box_verdict(idouble(-1, -0.75), decisive) == stability::undecided);
  BOOST_TEST(beta3_box_verdict(idouble(0.75, 0.9), decisive) == stability::stable);
  BOOST_TEST(non_resonant_to_six(idouble(0.75, 0.9)));
  BOOST_TEST(!non_resonant_to_eight(idouble(0.7, 0.71)));
}

BOOST_AUTO_TEST_CASE(the_small_b_tail_needs_a_certainly_positive_margin) {
  // synthetic enclosures: R = |(3, 4)| = 5 exactly, growth = -1 + 5 = 4, margin = 2 - b1 * 4
  small_b_tail t;
  t.leading_delta = -2;
  t.at_zero_delta = idouble(-2.5, -1.5);
  t.at_zero_d = t.at_zero_e = idouble(-1e-9, 1e-9);
  t.slope_delta = idouble(-100, -1);
  t.slope_d = idouble(-3, 3);
  t.slope_e = idouble(4);
  t.b1 = 0.5;  // margin exactly [0, 0]: touching is not positive
  decide_small_b_tail(t);
  BOOST_TEST(!certainly_positive(t.margin));
  BOOST_TEST(t.status == tail_status::margin_not_positive);
  t.b1 = std::nextafter(0.5, 0.0);  // margin a few ulps above 0
  decide_small_b_tail(t);
  BOOST_TEST(t.status == tail_status::certified);
  // a margin that straddles 0: b1 = 1, R = |(1, 1)| = sqrt(2) enclosed in [r0, r1] (one ulp wide), and
  // the slope's upper end one step below 2 - r0, so that 2 - (slope + R) contains 0 inside
  t.b1 = 1;
  t.slope_d = t.slope_e = idouble(1);
  const idouble R = sqrt(sq(idouble(1)) + sq(idouble(1)));
  t.slope_delta = idouble(-100, std::nextafter(2 - R.lower(), 0.0));  // 2 - r0 is exact (Sterbenz)
  decide_small_b_tail(t);
  BOOST_REQUIRE(possibly_positive(t.margin) && possibly_negative(t.margin));
  BOOST_TEST(t.status == tail_status::margin_not_positive);
  t.slope_d = idouble(-3, 3);
  t.slope_e = idouble(4);
  // an enclosure at b = 0 that misses the exact value the form starts from is refused
  t.slope_delta = idouble(-100, -1);
  t.b1 = 0.25;
  t.at_zero_d = idouble(tiny, 1e-9);
  decide_small_b_tail(t);
  BOOST_TEST(t.status == tail_status::leading_mismatch);
  t.at_zero_d = idouble(-1e-9, 1e-9);
  t.at_zero_delta = idouble(-1.9, -1.5);
  decide_small_b_tail(t);
  BOOST_TEST(t.status == tail_status::leading_mismatch);
}

namespace {

// A plane function whose enclosures are set by the test: every box sees the same A and delta, the
// bottom edge (b below 1.5) `bottom`, the top edge `top`.
struct fixed_plane {
  idouble A, value, da, db, bottom, top;
  idouble first_approximation(const idouble&, const idouble&) const { return A; }
  plane_enclosure<idouble> delta(const idouble&, const idouble&) const { return {value, da, db, value}; }
  idouble delta_edge(const idouble&, const idouble& b) const { return b.lower() < 1.5 ? bottom : top; }
};

bool holds(const fixed_plane& f, plane_kind k, bool meets_resonance = false, int bottom_sign = 0) {
  plane_box<idouble> x{idouble(1, 1.1), idouble(1, 2)};
  x.kind = k;
  x.meets_resonance = meets_resonance;
  x.bottom_sign = bottom_sign;
  return detail::verify_plane_box(f, x, 1e-3);
}

}  // namespace

BOOST_AUTO_TEST_CASE(plane_boxes_are_accepted_only_on_certain_signs) {
  const double in = 1 - 1e-3;
  fixed_plane f{idouble(0.1, 0.5), idouble(1, 2), idouble(-1, 1), idouble(-1, 1), idouble(1, 2), idouble(1, 2)};
  BOOST_TEST(holds(f, plane_kind::stable));
  // A reaching 1 - eta: not certainly in S
  f.A = idouble(0.1, in);
  BOOST_TEST(!holds(f, plane_kind::stable));
  BOOST_TEST(!holds(f, plane_kind::outside));
  f.A = idouble(std::nextafter(in, 1.0), 1);
  BOOST_TEST(holds(f, plane_kind::outside));
  f.A = idouble(in, 1);
  BOOST_TEST(!holds(f, plane_kind::outside));
  f.A = idouble(-1, -in);
  BOOST_TEST(!holds(f, plane_kind::outside));
  // A that may be 0: a resonance box, not a stable one
  f.A = idouble(-1e-300, 0.5);
  BOOST_TEST(!holds(f, plane_kind::stable));
  BOOST_TEST(holds(f, plane_kind::resonance));
  // delta that may be 0 and not monotone in b: nothing but undecided
  f.A = idouble(0.1, 0.5);
  f.value = idouble(-1e-300, 2);
  f.bottom = f.top = idouble(-1e-300, 2);
  BOOST_TEST(!holds(f, plane_kind::stable));
  BOOST_TEST(!holds(f, plane_kind::zero_curve, false, -1));
  BOOST_TEST(holds(f, plane_kind::undecided));
  // monotone in b with edges of one certain sign: stable; an edge that may be 0: not
  f.db = idouble(tiny, 1);
  f.bottom = idouble(tiny, 1);
  f.top = idouble(1, 2);
  BOOST_TEST(holds(f, plane_kind::stable));
  f.bottom = idouble(0, 1);
  BOOST_TEST(!holds(f, plane_kind::stable));
  // a zero curve: certain opposite signs on the edges, d delta/db != 0, the bottom sign as recorded
  f.bottom = idouble(-1, -tiny);
  BOOST_TEST(holds(f, plane_kind::zero_curve, false, -1));
  BOOST_TEST(!holds(f, plane_kind::zero_curve, false, 1));
  BOOST_TEST(!holds(f, plane_kind::zero_curve, true, -1));  // meets_resonance must match A
  f.db = idouble(0, 1);
  BOOST_TEST(!holds(f, plane_kind::zero_curve, false, -1));
  f.db = idouble(tiny, 1);
  f.top = idouble(0, 2);
  BOOST_TEST(!holds(f, plane_kind::zero_curve, false, -1));
  // the search's own classification agrees on the uncertain case
  f.value = idouble(-1e-300, 2);
  f.db = idouble(-1, 1);
  plane_bnb_options o;
  const plane_box<idouble> c = detail::classify(f, detail::plane_pending<idouble>{idouble(1, 1.1), idouble(1, 2)}, o);
  BOOST_TEST(c.kind == plane_kind::undecided);
}

BOOST_AUTO_TEST_CASE(a_recorded_enclosure_one_ulp_short_is_refused) {
  const auto exact = [](double x) {
    char buf[1100];
    std::snprintf(buf, sizeof buf, "%.1074g", x);  // every double's decimal expansion is finite: exact
    return std::string(buf);
  };
  const auto record = [&](double lo, double hi) { return json::parse("{\"lo\": \"" + exact(lo) + "\", \"hi\": \"" + exact(hi) + "\"}"); };
  const idouble x(0.1, 0.7);
  BOOST_TEST(check_detail::recorded_contains(record(0.1, 0.7), x));
  BOOST_TEST(!check_detail::recorded_contains(record(std::nextafter(0.1, 1.0), 0.7), x));
  BOOST_TEST(!check_detail::recorded_contains(record(0.1, std::nextafter(0.7, 0.0)), x));
  BOOST_TEST(check_detail::recorded_contains(record(std::nextafter(0.1, 0.0), std::nextafter(0.7, 1.0)), x));
}

BOOST_AUTO_TEST_CASE(the_resonance_abscissa_over_a_thick_b_box_contains_every_point_root) {
  // The Newton inclusion must be proved before a box is used.  Over a wide b-box the first radius
  // tried is too small (it comes from the slope at the midpoint); the box returned must hold a(b) for
  // every b in the b-box, or the evaluation must refuse.
  // Where phi' = b - 2 / sin^2 2a may vanish on the box (b > 2 somewhere in it) the inclusion cannot
  // be proved at all and the evaluation refuses; for b <= 1 it must succeed.
  int verified = 0;
  for (const auto& [lo, hi] : {std::pair{0.5, 0.6}, std::pair{0.01, 1.0}, std::pair{1e-6, 1.0}, std::pair{0.01, 10.0},
                               std::pair{1.0, 100.0}, std::pair{1e-6, 1e6}}) {
    resonance_root<idouble> box;
    try {
      box = resonance_abscissa<idouble>(1, idouble(lo, hi));
    } catch (const std::runtime_error& e) {
      BOOST_TEST_MESSAGE("[" << lo << ", " << hi << "]: refused (" << e.what() << ")");
      continue;
    }
    BOOST_TEST_MESSAGE("[" << lo << ", " << hi << "]: verified");
    BOOST_TEST(box.existence_and_uniqueness);
    ++verified;
    for (const double b : {lo, std::sqrt(lo * hi), (lo + hi) / 2, hi}) {
      precision_guard g(128);
      const imp a = resonance_abscissa<imp>(1, imp(b)).a;
      BOOST_TEST(boost::numeric::subset(outward<idouble>(a), box.a), "[" << lo << ", " << hi << "] at b = " << b);
    }
  }
  BOOST_TEST(verified >= 3);  // the three boxes with b <= 1
}

// At large b the root a(b) lies within ~1/(2ab) of the pole a = l pi/2 of phi = ab + cot 2a, closer than
// the first radius tried: the box of the Newton proof must stay inside the open strip (where phi is
// analytic and the mean value theorem holds), and the enclosure must be a(b): it meets the bracket found
// independently by bisection on certain signs of phi at 512 bits (phi decreases through its root on the
// branch).  Where the double start m0 = a(b) rounded cannot be separated from the pole, refusing is right.
BOOST_AUTO_TEST_CASE(the_resonance_newton_box_stays_below_the_pole_at_large_b) {
  int verified = 0;
  for (int l = 1; l <= 3; ++l)
    for (const char* bt : {"1e9", "1e12", "1e15"}) {
      precision_guard g(512);
      const imp b = parse_interval<imp>(bt), pole = imp(l) * constant_pi<imp>() / imp(2);
      imp lo = imp(2 * l - 1) * constant_pi<imp>() / imp(4), hi = pole;
      for (int it = 0; it < 500; ++it) {
        const imp m = midpoint_interval(imp(lo.upper(), hi.lower()));
        const imp phi = resonance_phi(m, b);
        if (certainly_positive(phi)) lo = m;
        else if (certainly_negative(phi)) hi = m;
        else break;
      }
      const imp bracket(lo.lower(), hi.upper());
      precision_guard coarse(256);
      resonance_root<imp> r;
      try {
        r = resonance_abscissa<imp>(l, parse_interval<imp>(bt));
      } catch (const std::runtime_error& e) {
        BOOST_TEST_MESSAGE("region " << l << " b = " << bt << ": refused (" << e.what() << ")");
        continue;
      }
      ++verified;
      BOOST_TEST(certainly_at_most(r.X0, pole.lower()), "region " << l << " b = " << bt << ": the Newton box reaches the pole");
      BOOST_TEST(boost::numeric::overlap(r.a, bracket), "region " << l << " b = " << bt);
    }
  BOOST_TEST(verified >= 6);  // b = 1e9 and 1e12 in each region
}

BOOST_AUTO_TEST_CASE(a_curve_function_derivative_over_a_wide_box_holds_at_its_points) {
  // the derivative over a bracket (the uniqueness proof's) must hold at every point of it
  const idouble X(1.1, 1.4);
  for (const curve_fn k : {curve_fn::left, curve_fn::right, curve_fn::delta}) {
    const curve_root_function<idouble> f{1, k};
    const idouble D = f.derivative(X);
    for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double x = X.lower() + t * (X.upper() - X.lower());
      BOOST_TEST(boost::numeric::overlap(D, f.derivative(idouble(x))), curve_fn_name(k) << " at b = " << x);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_section_end_is_decided_only_by_a_certain_sign_of_delta6) {
  // over a box that holds both signs of |delta| - rho: no verdict for the box
  const higher_order_result h = higher_order_at_end(1, mp_real(1.0), mp_real(1.4), 53);
  BOOST_TEST(h.verdict == stability::undecided, "note: " << h.note);
  // the decision on enclosures of Delta6 that straddle or touch 0, with either sign of beta1
  precision_guard g(128);
  BOOST_TEST(higher_order_decision(imp(-1, 1), true, 128).verdict == stability::undecided);
  BOOST_TEST(higher_order_decision(imp(-1, 1), false, 128).verdict == stability::undecided);
  BOOST_TEST(higher_order_decision(imp(0, 1), true, 128).verdict == stability::undecided);
  BOOST_TEST(higher_order_decision(imp(-1, 0), false, 128).verdict == stability::undecided);
  BOOST_TEST(higher_order_decision(imp(1, 2), true, 128).verdict == stability::stable);
  BOOST_TEST(higher_order_decision(imp(1, 2), false, 128).verdict == stability::unstable);
  BOOST_TEST(higher_order_decision(imp(-2, -1), false, 128).verdict == stability::stable);
  BOOST_TEST(higher_order_decision(imp(-1, 1), true, 128).note.find("order 8") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(border_and_resonance_boxes_must_hold_their_curve) {
  // the border b = tan a / a of region 1 over [1, 1.01]: a box exactly around its end values holds, one
  // whose bottom lies one step above the lower enclosure of the curve at a_lo does not
  const double a0 = 1, a1 = 1.01;
  const idouble f0 = region_border_b(1, idouble(a0)), f1 = region_border_b(1, idouble(a1));
  BOOST_TEST(chain_box_holds(chain_kind::border, 1, curve_box{a0, a1, f0.lower(), f1.upper()}));
  BOOST_TEST(!chain_box_holds(chain_kind::border, 1, curve_box{a0, a1, std::nextafter(f0.lower(), 10.0), f1.upper()}));
  BOOST_TEST(!chain_box_holds(chain_kind::border, 1, curve_box{a0, a1, f0.lower(), std::nextafter(f1.upper(), 0.0)}));
  // the resonance b = -cot 2a / a of region 1 over [0.9, 0.91]
  const double r0 = 0.9, r1 = 0.91;
  const idouble g0 = resonance_curve_b(idouble(r0)), g1 = resonance_curve_b(idouble(r1));
  BOOST_TEST(chain_box_holds(chain_kind::resonance, 1, curve_box{r0, r1, g0.lower(), g1.upper()}));
  BOOST_TEST(!chain_box_holds(chain_kind::resonance, 1, curve_box{r0, r1, std::nextafter(g0.lower(), 10.0), g1.upper()}));
  BOOST_TEST(!chain_box_holds(chain_kind::resonance, 1, curve_box{r0, r1, g0.lower(), std::nextafter(g1.upper(), 0.0)}));
}

// The dashed curves' rules on enclosures at their thresholds (verify/dashed_box.hpp).
BOOST_AUTO_TEST_CASE(dashed_box_rules_need_certain_signs) {
  using I = idouble;
  const I t(-1, 1);
  const auto same = [](const std::optional<I>& x, const I& y) { return x && x->lower() == y.lower() && x->upper() == y.upper(); };
  // the contraction: g t = num on t in [-1, 1]
  BOOST_TEST(same(narrow_by(I(0.5), I(1), t), I(0.5)));
  BOOST_TEST(same(narrow_by(I(-4, 0.5), I(2), t), I(-1, 0.25)));
  BOOST_TEST(same(narrow_by(I(2), I(2), t), I(1)));                       // touches t's end: kept
  BOOST_TEST(!narrow_by(I(3, 4), I(2), t).has_value());                    // certainly apart: no point of beta1 = 0
  BOOST_TEST(!narrow_by(I(-4, -2.5), I(2), t).has_value());
  BOOST_TEST(same(narrow_by(I(1, 2), I(-1, 1), t), t));                    // g may be 0: no information
  BOOST_TEST(same(narrow_by(I(1, 2), I(0, 1), t), t));
  BOOST_TEST(same(narrow_by(I(0), I(0), t), t));
  // the verdict by beta2
  BOOST_TEST((beta2_outcome(I(1e-300, 1)) == box_outcome::stable));
  BOOST_TEST((beta2_outcome(I(-1, -1e-300)) == box_outcome::stable));
  for (const I& x : {I(0, 1), I(-1, 0), I(-1, 1), I(0)}) BOOST_TEST((beta2_outcome(x) == box_outcome::undecided));
  // the special point's conditions: a located one, then each enclosure moved onto its threshold
  special_point p;
  p.beta1_bottom = I(-2, -1); p.beta1_top = I(1, 2); p.beta1_b = I(3, 4); p.psi_left = I(1, 2); p.psi_right = I(-2, -1);
  BOOST_TEST_REQUIRE((edge_conditions(p) == location_check::located));
  const auto with = [&](I special_point::*field, const I& x) { special_point q = p; q.*field = x; return edge_conditions(q); };
  for (const I& x : {I(-1, 0), I(-1, 1), I(0)}) {
    BOOST_TEST((with(&special_point::beta1_bottom, x) == location_check::beta1_edges_not_opposite));
    BOOST_TEST((with(&special_point::beta1_top, -x) == location_check::beta1_edges_not_opposite));
    BOOST_TEST((with(&special_point::beta1_b, x) == location_check::beta1_b_may_vanish));
    BOOST_TEST((with(&special_point::psi_left, -x) == location_check::psi_edges_not_opposite));
    BOOST_TEST((with(&special_point::psi_right, x) == location_check::psi_edges_not_opposite));
    BOOST_TEST((along_condition(x) == location_check::psi_along_may_vanish));
    BOOST_TEST((along_condition(-x) == location_check::psi_along_may_vanish));
  }
  BOOST_TEST((with(&special_point::beta1_top, I(-2, -1)) == location_check::beta1_edges_not_opposite));  // the same sign on both edges
  BOOST_TEST((with(&special_point::psi_right, I(1, 2)) == location_check::psi_edges_not_opposite));
  BOOST_TEST((with(&special_point::beta1_b, I(-4, -3)) == location_check::located));
  BOOST_TEST((along_condition(I(-3, -1e-300)) == location_check::located));
  BOOST_TEST(std::string(location_check_text(location_check::beta1_b_may_vanish)) == "d beta1 / db may be 0 on the box");
}

namespace {
// fixed_plane whose A differs at the corners a = 1 (A_left) and a = 1.1 (A_right) of the box
// [1, 1.1] x [1, 2]: the whole box sees A.
struct corner_plane : fixed_plane {
  idouble A_left, A_right;
  idouble first_approximation(const idouble& a, const idouble&) const {
    if (a.upper() <= 1.0) return A_left;
    if (a.lower() > 1.0) return A_right;
    return A;
  }
};
}  // namespace

// The plane's search (classify, its cuts) and its checker at the thresholds: |A| = 1 - eta, A = 0, an
// edge of delta touching 0, corners that do not prove the boundary.
BOOST_AUTO_TEST_CASE(plane_search_and_checker_decide_only_on_certain_signs) {
  const double in = 1 - 1e-3;
  const plane_bnb_options o;
  const detail::plane_pending<idouble> p{idouble(1, 1.1), idouble(1, 2)};
  const auto kind = [&](const fixed_plane& f) { return detail::classify(f, p, o).kind; };
  fixed_plane f{idouble(0.1, 0.5), idouble(1, 2), idouble(-1, 1), idouble(-1, 1), idouble(1, 2), idouble(1, 2)};
  BOOST_TEST_REQUIRE(kind(f) == plane_kind::stable);
  // A reaching 1 - eta or -(1 - eta): neither outside nor in S
  for (const idouble& A : {idouble(0.5, in), idouble(0.5, 1), idouble(-1, -0.5), idouble(in, 1.5)}) {
    f.A = A;
    BOOST_TEST(kind(f) != plane_kind::outside);
    BOOST_TEST(kind(f) != plane_kind::stable);
  }
  f.A = idouble(std::nextafter(in, 1.0), 1.5);
  BOOST_TEST(kind(f) == plane_kind::outside);
  // A that may be 0: resonance, not stable
  f.A = idouble(-0.1, 0.5);
  BOOST_TEST(kind(f) == plane_kind::resonance);
  f.A = idouble(0, 0.5);
  BOOST_TEST(kind(f) == plane_kind::resonance);
  // delta may be 0, monotone in b: the edges (none inherited) computed, and decide only with certain signs
  f.A = idouble(0.1, 0.5);
  f.value = idouble(-1, 2);
  f.db = idouble(tiny, 1);
  BOOST_TEST(kind(f) == plane_kind::stable);  // bottom, top in [1, 2]
  f.bottom = idouble(-1, 0);
  f.top = idouble(-2, -1);
  BOOST_TEST(kind(f) == plane_kind::undecided);
  BOOST_TEST(!holds(f, plane_kind::stable));
  f.bottom = idouble(-1, -tiny);
  BOOST_TEST(kind(f) == plane_kind::stable);
  BOOST_TEST(holds(f, plane_kind::stable));
  f.top = idouble(0, 1);
  BOOST_TEST(kind(f) == plane_kind::undecided);
  BOOST_TEST(!holds(f, plane_kind::zero_curve, false, -1));
  // a cut's edge: kept with its enclosure only where delta has a certain sign there
  f.bottom = idouble(-1, 0);
  BOOST_TEST(!detail::signed_edge(f, p.a, 1.0).has_value());
  BOOST_TEST(!detail::signed_edge(f, p.a, 1.75).has_value());  // top [0, 1]
  f.top = idouble(tiny, 1);
  BOOST_TEST(detail::signed_edge(f, p.a, 1.75).has_value());
  // a cut that the zero curve may cross in S: refused; safe where |A| > 1 - eta certainly
  f.A = idouble(0.5, 1);
  BOOST_TEST(!detail::safe_cut_edge(f, p.a, 1.0, 1e-3).has_value());
  f.A = idouble(1, 1.5);
  BOOST_TEST(detail::safe_cut_edge(f, p.a, 1.0, 1e-3).has_value());
  // excluded: one corner certainly in S, one certainly outside; a corner at the threshold proves nothing
  corner_plane c;
  static_cast<fixed_plane&>(c) = fixed_plane{idouble(0.5, 1.5), idouble(1, 2), idouble(-1, 1), idouble(-1, 1), idouble(1, 2), idouble(1, 2)};
  plane_box<idouble> x{idouble(1, 1 + 0x1p-10), idouble(1, 1.01)};  // at the border resolution (1/512 in a, 1/64 relative in b)
  x.kind = plane_kind::excluded;
  c.A_left = idouble(0.5, 0.6);
  c.A_right = idouble(1.1, 1.2);
  BOOST_TEST(detail::verify_plane_box(c, x, 1e-3));
  for (const plane_box<idouble>& wide : {plane_box<idouble>{idouble(1, 1.1), idouble(1, 1.01)}, plane_box<idouble>{idouble(1, 1 + 0x1p-10), idouble(1, 2)}}) {
    plane_box<idouble> w = wide;  // an excluded box wider than the resolution could hide any part of S
    w.kind = plane_kind::excluded;
    BOOST_TEST(!detail::verify_plane_box(c, w, 1e-3));
  }
  c.A_right = idouble(in, 1.2);  // may be in S
  BOOST_TEST(!detail::verify_plane_box(c, x, 1e-3));
  c.A_right = idouble(1.1, 1.2);
  c.A_left = idouble(0.5, in);  // may be on the border
  BOOST_TEST(!detail::verify_plane_box(c, x, 1e-3));
}
