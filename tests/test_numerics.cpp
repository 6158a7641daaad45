// The numerical layer's guarantees that a one-line change could remove without anything else noticing:
// integers from enclosures proved in range or refused, the quadrature's truncation term and its NaN
// bound, disjoint Gauss-Legendre node boxes, the ddball exp radius bound, the domains of the automatic
// differentiation (reciprocal, rational power, arcsin; the linear models' division, sqrt, log and
// arcsin; the complex division).  Linked with the foundation layer alone (a mutant of these headers
// rebuilds this program only).  Each test fails when its guarantee is deleted (tests/mutation).
#define BOOST_TEST_MODULE numerics
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "autodiff/dual.hpp"
#include "autodiff/jet.hpp"
#include "autodiff/linear_model.hpp"
#include "interval/complex_interval.hpp"
#include "interval/ddball.hpp"
#include "interval/decimal.hpp"
#include "interval/integers.hpp"
#include "quadrature/validated_integral.hpp"
#include "test_support_core.hpp"

using namespace diskcert;
using testing_support::mp;

// ---- functions at the edge of their domain ---------------------------------------------------
// Every rule of the automatic differentiation and of the complex intervals whose formula holds only
// on part of the line (|x| away from 0, 1/x, x^(p/q) for x > 0, arcsin inside (-1, 1)) throws
// std::domain_error when the enclosure of its argument may leave that part, even by touching its
// edge; inside it, it gives the formula's value.  Each case: the argument touching or straddling
// the edge (refused), then one just inside (computed).

BOOST_AUTO_TEST_CASE(duals_refuse_abs_where_the_sign_is_not_certain) {
  using D = dual<idouble>;
  BOOST_CHECK_THROW(abs(D(idouble(-1, 1), idouble(1))), std::domain_error);
  BOOST_CHECK_THROW(abs(D(idouble(0, 1), idouble(1))), std::domain_error);
  BOOST_CHECK_THROW(abs(D(idouble(-1, 0), idouble(1))), std::domain_error);
  const D n = abs(D(idouble(-2, -1), idouble(3)));
  BOOST_TEST((n.v.lower() == 1 && n.v.upper() == 2 && n.d.lower() == -3 && n.d.upper() == -3));
  const D p = abs(D(idouble(1, 2), idouble(3)));
  BOOST_TEST((p.v.lower() == 1 && p.v.upper() == 2 && p.d.lower() == 3 && p.d.upper() == 3));
}

BOOST_AUTO_TEST_CASE(jets_refuse_arguments_outside_the_domain_of_their_series) {
  using J = jet<idouble>;
  const jet_space& s = jet_space::get({1}, 3);
  const auto at = [&](const idouble& c) { return J::variable(s, 0) + J(s, c); };
  for (const idouble& c : {idouble(-1, 1), idouble(0, 1), idouble(-1, 0)}) BOOST_CHECK_THROW(reciprocal(at(c)), std::domain_error);
  for (const idouble& c : {idouble(-1, 1), idouble(0, 1)}) BOOST_CHECK_THROW(sqrt(at(c)), std::domain_error);
  for (const idouble& c : {idouble(0.5, 1), idouble(-1, 0), idouble(-2, 2)}) BOOST_CHECK_THROW(asin(at(c)), std::domain_error);
  BOOST_TEST(reciprocal(at(idouble(2))).constant().lower() == 0.5);
  BOOST_TEST(boost::numeric::in(2.0, sqrt(at(idouble(4))).constant()));
  BOOST_TEST(certainly_between(asin(at(idouble(0.5))).constant(), idouble(0.5235), idouble(0.5236)));
}

BOOST_AUTO_TEST_CASE(linear_models_refuse_arguments_that_may_leave_the_domain_on_the_box) {
  using LM = linear_model<idouble, 2>;
  // x(t) = c + 0.5 t_1 over t in [-1, 1]^2: the range is [c - 0.5, c + 0.5]
  const auto over = [](double c) { return LM::parameter(idouble(c), idouble(0.5), 0); };
  BOOST_CHECK_THROW(reciprocal(over(0.5)), std::domain_error);   // [0, 1]
  BOOST_CHECK_THROW(reciprocal(over(0.25)), std::domain_error);  // [-0.25, 0.75]
  BOOST_CHECK_THROW(sqrt(over(0.5)), std::domain_error);
  BOOST_CHECK_THROW(log(over(0.5)), std::domain_error);          // [0, 1] touches 0
  BOOST_CHECK_THROW(log(over(0.25)), std::domain_error);         // [-0.25, 0.75]
  BOOST_CHECK_THROW(asin(over(0.5)), std::domain_error);         // [0, 1] reaches 1
  BOOST_CHECK_THROW(LM(idouble(1)) / LM(idouble(-1, 1)), std::domain_error);
  BOOST_CHECK_THROW(LM(idouble(1)) / LM(idouble(0, 1)), std::domain_error);
  // inside: the range contains the function over [c - 0.5, c + 0.5] and stays bounded
  const idouble r = reciprocal(over(2)).range();                 // 1/x on [1.5, 2.5]: [0.4, 0.667]
  BOOST_TEST((r.lower() <= 0.4 && r.upper() >= 0.6667 && r.lower() > 0.3 && r.upper() < 0.8));
  BOOST_TEST(certainly_positive(sqrt(over(2)).range()));
  const idouble g = log(over(2)).range();                         // log on [1.5, 2.5]: [0.4054, 0.9163]
  BOOST_TEST((g.lower() <= 0.4054 && g.upper() >= 0.9163 && g.lower() > 0.3 && g.upper() < 1.1));
  const idouble s = asin(over(0.25)).range();                    // arcsin on [-0.25, 0.75]: [-0.2527, 0.8481]
  BOOST_TEST((s.lower() <= -0.2527 && s.upper() >= 0.8481 && s.lower() > -1 && s.upper() < 2.5));
  BOOST_TEST((LM(idouble(1)) / LM(idouble(2))).range().lower() == 0.5);
}

BOOST_AUTO_TEST_CASE(complex_division_refuses_a_divisor_that_may_be_zero) {
  using C = cinterval<idouble>;
  const C one{idouble(1), idouble(0)};
  BOOST_CHECK_THROW(one / C(idouble(-1, 1), idouble(0)), std::domain_error);
  BOOST_CHECK_THROW(one / C(idouble(0, 1), idouble(0, 1)), std::domain_error);
  const C q = one / C(idouble(0), idouble(2));  // 1 / 2i = -i/2
  BOOST_TEST((q.re.lower() <= 0 && q.re.upper() >= 0 && q.im.lower() == -0.5 && q.im.upper() == -0.5));
}

// ---- integers from enclosures ---------------------------------------------------------------

BOOST_AUTO_TEST_CASE(integers_are_proved_in_range_or_refused) {
  const auto ints = [](double lo, double hi, long long a, long long b) { return integers_in(idouble(lo, hi), a, b, 4); };
  BOOST_TEST((*ints(2.5, 3.5, 0, 10) == std::vector<long long>{3}));
  BOOST_TEST((*ints(3, 3, 0, 10) == std::vector<long long>{3}));
  BOOST_TEST(ints(3.1, 3.9, 0, 10)->empty());
  BOOST_TEST((*ints(2.9, 4.1, 0, 10) == std::vector<long long>{3, 4}));
  BOOST_TEST(!ints(9.5, 11.5, 0, 10));                 // 11 is out of range: refused, not dropped
  BOOST_TEST(!ints(0x1p53, 0x1p53, 0, 1LL << 60));       // too large to place
  BOOST_TEST(!ints(0, 100, 0, 1000));                   // too many
  BOOST_TEST(*strict_floor_in(idouble(6.2, 6.7), 0, 10) == 6);
  BOOST_TEST(!strict_floor_in(idouble(6, 6.7), 0, 10));    // touches the integer 6
  BOOST_TEST(!strict_floor_in(idouble(6.5, 7.5), 0, 10));  // spans 7
  BOOST_TEST(!strict_floor_in(idouble(12.5, 12.6), 0, 10));
  precision_guard g(128);
  BOOST_TEST(*strict_floor_in(parse_interval<imp>("6366197723.9"), 0, 1LL << 52) == 6366197723LL);
}


// ---- quadrature: the truncation term is what makes the enclosure valid at few nodes -----------

BOOST_AUTO_TEST_CASE(truncation_term_is_needed_at_a_loose_tolerance) {
  // int_0^2 cos(7 t) dt = sin(14)/7; at a tolerance of 2^-3 a few Gauss nodes leave an error far
  // above rounding, which only the added [-E, E] covers
  const auto f = [](const auto& t) { return std::array<std::decay_t<decltype(t)>, 1>{cos(t * idouble(7))}; };
  quadrature_options opts;
  opts.max_nodes = 8;
  const auto res = integrate<idouble, 1>(f, idouble(0), idouble(2), {-3.0}, opts);
  mp exact(300);
  mpfr_set_ui(exact.v, 14, MPFR_RNDN);
  mpfr_sin(exact.v, exact.v, MPFR_RNDN);
  mpfr_div_ui(exact.v, exact.v, 7, MPFR_RNDN);
  BOOST_TEST(testing_support::contains(res.value[0], exact.v));
  BOOST_TEST(radius_upper(res.value[0]) > 1e-8);  // the regime where truncation dominates rounding
  // the node sum alone (the same rule, no truncation term) misses the exact value
  const gl_rule<idouble>& rule = gauss_legendre<idouble>(4);
  idouble s(0);
  for (int i = 0; i < rule.m; ++i) s += rule.weights[i] * cos((idouble(1) + rule.nodes[i]) * idouble(7));
  BOOST_TEST(!testing_support::contains(s, exact.v));
}

BOOST_AUTO_TEST_CASE(nan_in_a_bound_is_never_dropped) {
  // an integrand whose complex-box bound is NaN on every ellipse has no truncation bound: the
  // quadrature must fail, not integrate with the NaN silently dropped by max()
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto f = [nan](const auto& t) {
    using T = std::decay_t<decltype(t)>;
    if constexpr (std::is_same_v<T, idouble>) return std::array<T, 1>{t};
    else return std::array<T, 1>{T(idouble(nan, nan, true), idouble(0))};
  };
  quadrature_options opts;
  opts.max_depth = 2;
  BOOST_CHECK_THROW((integrate<idouble, 1>(f, idouble(0), idouble(1), {-20.0}, opts)), std::exception);
  BOOST_TEST(!is_valid_enclosure(idouble(nan, 1.0, true)));
  BOOST_TEST(!is_valid_enclosure(idouble(0.0, nan, true)));
  BOOST_TEST(is_valid_enclosure(idouble(0.0, 1.0)));
}

BOOST_AUTO_TEST_CASE(gauss_legendre_node_boxes_must_be_disjoint) {
  gl_rule<idouble> r = gauss_legendre<idouble>(6);
  BOOST_CHECK_NO_THROW(verify_distinct_nodes(r));
  r.nodes[2] = idouble(r.nodes[2].lower(), r.nodes[3].lower());  // touches the next box
  BOOST_CHECK_THROW(verify_distinct_nodes(r), std::runtime_error);
  r = gauss_legendre<idouble>(6);
  r.nodes[5] = idouble(r.nodes[5].lower(), 1.0);  // reaches the end of [-1, 1]
  BOOST_CHECK_THROW(verify_distinct_nodes(r), std::runtime_error);
}

BOOST_AUTO_TEST_CASE(ddball_exp_radius_bound_is_proved) {
  // expm1_upper(r) >= e^r - 1 for r in [0, 1/2), including 0, subnormal and the upper end
  std::mt19937_64 rng(testing_support::test_seed());
  std::vector<double> rs = {0.0, 4.9e-324, 1e-310, 1e-300, 1e-16, 0x1p-53, 0.1, 0.25, 0.4999999999999999};
  std::uniform_real_distribution<double> ex(-60, -1);
  for (int i = 0; i < 2000; ++i) rs.push_back(std::exp2(ex(rng)) * 0.5);
  mp e(200);
  for (double r : rs) {
    mpfr_set_d(e.v, r, MPFR_RNDN);
    mpfr_expm1(e.v, e.v, MPFR_RNDU);
    BOOST_TEST(mpfr_cmp_d(e.v, ddw::expm1_upper(r)) <= 0, "r = " << r);
  }
}

// ---- decimal rounding for any number of digits ------------------------------------------------


