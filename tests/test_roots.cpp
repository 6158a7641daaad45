// The generic root proofs (roots/decide.hpp, branch_and_bound.hpp, root_refine.hpp) on functions with
// known zeros, in the manner of Arb's arb_calc tests: sin(pi x / 2), a double zero, a cubic; uniqueness
// from the derivative over the whole bracket, boxes decided only on certain evidence.  Linked with the
// foundation layer alone: the engine is generic over the function and knows nothing of the model.
#define BOOST_TEST_MODULE roots
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "roots/branch_and_bound.hpp"
#include "roots/root_refine.hpp"
#include "interval/decimal.hpp"
#include "test_support_core.hpp"

using namespace diskcert;
using testing_support::mp;

// ---- root proofs, generic over the function ---------------------------------------------------

namespace {
// f(x) = (x - 1)(x - 2)(x - 3): three simple zeros; f' = 3x^2 - 12x + 11 vanishes at 2 +- 1/sqrt 3
template <class I>
struct cubic {
  I value(const I& x) const { return (x - I(1)) * (x - I(2)) * (x - I(3)); }
  bool estimate(const I& x, double& g, double& dg) const {
    g = mid_estimate(value(x));
    dg = mid_estimate(derivative(x));
    return true;
  }
  I derivative(const I& X) const { return I(3) * sq(X) - I(12) * X + I(11); }
};

// sin(pi x / 2) and (x - 1)^2 (a double zero) as branch-and-bound functions
template <class I>
struct sine_and_square {
  static constexpr size_t components = 2;
  int forms() const { return 1; }
  box_enclosure<I, 2> over_box(const I& B, int) const {
    const I h = constant_pi<I>() / I(2);
    return {{sin(h * B), sq(B - I(1))}, {h * cos(h * B), I(2) * (B - I(1))}};
  }
  std::array<I, 2> at_point(const I& x) const { return over_box(x, 0).value; }
};

template <class I>
void sine_roots_exactly(double lo, double hi) {
  bnb_counters cnt;
  bnb_options o;
  o.min_log2_width = -20;
  const auto boxes = branch_and_bound(sine_and_square<I>{}, I(lo, hi), o, cnt);
  int zeros = 0;
  bool undecided_near_one = false;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const auto& b = boxes[i];
    if (i > 0) BOOST_TEST((boxes[i - 1].B.upper() == b.B.lower()));  // tiles, in order
    if (!b.decided) {
      BOOST_TEST(boost::numeric::in(I(1).lower(), b.B + I(-1e-3, 1e-3)));  // only near the double zero
      undecided_near_one = true;
      continue;
    }
    BOOST_TEST(!boost::numeric::in(I(1).lower(), b.B), "a box holding the double zero 1 was decided");
    if (b.proof.sign[0] != box_sign::one_simple_zero) continue;
    ++zeros;
    int even = 0;
    for (int k = 0; k <= 8; k += 2)
      if (boost::numeric::in(I(k).lower(), b.B)) ++even;
    BOOST_TEST(even == 1, "a one-zero box holds " << even << " even integers");
  }
  BOOST_TEST(zeros == 3);  // 2, 4, 6 in [0.3, 6.9] (no bisection point falls on them: 1.7/6.6 etc. are not dyadic)
  BOOST_TEST(undecided_near_one);
  BOOST_TEST(cnt.undecided > 0);
}
}  // namespace

BOOST_AUTO_TEST_CASE(uniqueness_needs_the_derivative_over_the_whole_bracket) {
  // [0.5, 3.5]: opposite signs at the ends, three zeros inside; f'(2) = -1 excludes 0, f' over the
  // box does not, so uniqueness must not be claimed
  const cubic<idouble> f;
  idouble der(0);
  BOOST_TEST(!prove_unique_zero(f, idouble(0.5, 3.5), der));
  BOOST_TEST(prove_unique_zero(f, idouble(0.9, 1.1), der));
  const auto r = refine_root(f, idouble(0.5, 3.5), 3.0, true);  // width already reached: no step
  BOOST_TEST((r.status == root_status::derivative_encloses_zero));
  const auto s = refine_root(f, idouble(2.25, 3.5), -40.0, true);
  BOOST_TEST_REQUIRE(s.ok());
  BOOST_TEST(boost::numeric::in(3.0, s.bracket));
  BOOST_TEST(s.bracket.upper() - s.bracket.lower() <= std::ldexp(1.0, -40));
  BOOST_TEST((refine_root(f, idouble(1.5, 2.5), -10.0).status == root_status::ok));
  BOOST_TEST((refine_root(f, idouble(3.5, 4.0), -10.0).status == root_status::no_sign_change));
}

BOOST_AUTO_TEST_CASE(branch_and_bound_on_known_functions) {
  sine_roots_exactly<idouble>(0.3, 6.9);
  std::mt19937_64 rng(testing_support::test_seed());
  for (int t = 0; t < 3; ++t) {
    precision_guard g(64 + static_cast<int>(rng() % 200));
    sine_roots_exactly<imp>(0.3, 6.9);
  }
}

BOOST_AUTO_TEST_CASE(a_box_is_decided_only_on_certain_evidence) {
  box_failure why = box_failure::none;
  const idouble z(-1, 1), pos(1, 2), neg(-2, -1);
  BOOST_TEST((*decide_component<idouble>(pos, z, {}, {}, why) == box_sign::positive));
  BOOST_TEST((*decide_component<idouble>(neg, z, {}, {}, why) == box_sign::negative));
  BOOST_TEST(!decide_component<idouble>(z, z, pos, neg, why));  // derivative may vanish
  BOOST_TEST((why == box_failure::derivative_encloses_zero));
  BOOST_TEST((*decide_component<idouble>(z, pos, neg, pos, why) == box_sign::one_simple_zero));
  BOOST_TEST((*decide_component<idouble>(z, pos, pos, pos, why) == box_sign::positive));
  BOOST_TEST(!decide_component<idouble>(z, pos, z, pos, why));  // an end's sign undecided
  BOOST_TEST((why == box_failure::end_sign_undecided));
  BOOST_TEST(!decide_component<idouble>(z, pos, std::optional<idouble>{}, pos, why));
  // enclosures touching 0 give no sign: the box, an end
  const idouble touch_pos(0, 1), touch_neg(-1, 0);
  BOOST_TEST(!decide_component<idouble>(touch_pos, z, {}, {}, why));
  BOOST_TEST(!decide_component<idouble>(touch_neg, z, {}, {}, why));
  BOOST_TEST(!decide_component<idouble>(z, pos, touch_neg, pos, why));
  BOOST_TEST(!decide_component<idouble>(z, pos, neg, touch_pos, why));
  BOOST_TEST((why == box_failure::end_sign_undecided));
}

namespace {
// f(x) = x - 0.3 + c with c known only to lie in [-1e-3, 1e-3]: every zero of the family lies in
// [0.299, 0.301], where f's enclosure contains 0; the estimate is biased towards 0.2996.
template <class I>
struct fuzzy_line {
  I value(const I& x) const { return x - I(3) / I(10) + I(-1e-3, 1e-3); }
  bool estimate(const I& x, double& g, double& dg) const {
    g = mid_estimate(x) - 0.2996;
    dg = 1;
    return true;
  }
  I derivative(const I&) const { return I(1); }
};
}  // namespace

// A refinement that meets points where f's sign is not certain stops there: every bracket it returns
// has certain opposite signs at its ends, so it holds every zero of the family, [0.299, 0.301].
BOOST_AUTO_TEST_CASE(refinement_keeps_every_zero_where_signs_are_uncertain) {
  const fuzzy_line<idouble> f;
  const auto r = refine_root(f, idouble(0, 1), -30.0, true);
  BOOST_TEST(!r.ok());
  BOOST_TEST(r.bracket.lower() <= 0.299);
  BOOST_TEST(r.bracket.upper() >= 0.301);
  BOOST_TEST(f.value(idouble(r.bracket.lower())).upper() < 0);
  BOOST_TEST(f.value(idouble(r.bracket.upper())).lower() > 0);
}

