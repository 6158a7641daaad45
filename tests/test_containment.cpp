// Randomised containment, in the style of Arb's t-*.c tests: at 200+ random points of
// regions 1-5, on and off the resonance curves, the double-interval enclosure, the MPFR
// enclosure (64 to 320 bits) and an independent non-interval evaluation (reference_model.hpp:
// different code, different quadrature rule, 60 digits) must agree: each enclosure contains
// the reference value up to the reference's own error, and the two enclosures overlap.
#define BOOST_TEST_MODULE containment
#include <boost/test/unit_test.hpp>

#include <random>

#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"

using namespace diskcert;

namespace {

constexpr double kRefTol = 1e-30;  // relative; the reference is good to ~1e-40

template <class I>
void expect_contains(const std::optional<I>& x, const reference::real& r, const char* what, const std::string& where) {
  BOOST_TEST_REQUIRE(x.has_value(), what << " not computed at " << where);
  BOOST_TEST(testing_support::contains(*x, r.backend().data(), kRefTol), what << " misses the reference at " << where
                                                                               << ": ref " << r.str(25) << " enclosure ["
                                                                               << format_lower(*x, 20) << ", " << format_upper(*x, 20) << "]");
}

template <class I>
void expect_all(const evaluation<I>& ev, const reference::values& ref, bool resonant, const std::string& where) {
  expect_contains(ev.a, ref.a, "a", where);
  expect_contains(ev.lambda, ref.lambda, "lambda", where);
  expect_contains(ev.kappa, ref.kappa, "kappa", where);
  expect_contains(ev.c20, ref.c20, "c20", where);
  expect_contains(ev.c11, ref.c11, "c11", where);
  expect_contains(ev.c02, ref.c02, "c02", where);
  expect_contains(ev.delta, ref.delta, "delta", where);
  if (resonant) {
    expect_contains(ev.d, ref.d, "d", where);
    expect_contains(ev.e, ref.e, "e", where);
    expect_contains(ev.rho, ref.rho, "rho", where);
  } else {
    expect_contains(ev.A, ref.A, "A", where);
  }
}

template <class I, class J>
void expect_overlap(const evaluation<I>& x, const evaluation<J>& y, const std::string& where) {
  BOOST_TEST(testing_support::overlap(*x.delta, *y.delta), "delta enclosures disjoint at " << where);
  if (x.rho && y.rho) BOOST_TEST(testing_support::overlap(*x.rho, *y.rho), "rho enclosures disjoint at " << where);
}

int random_bits(std::mt19937_64& rng) {
  static const int choices[] = {64, 96, 128, 192, 256, 320};
  return choices[std::uniform_int_distribution<int>(0, 5)(rng)];
}

}  // namespace

BOOST_AUTO_TEST_CASE(on_the_resonance_curves) {
  std::mt19937_64 rng(testing_support::test_seed());
  int n = 0;
  for (int i = 0; i < 110; ++i) {
    const int l = 1 + i % 5;
    const std::string b = testing_support::random_decimal(rng, 0.05, l <= 2 ? 3.0 : 1.5, 10);
    const std::string where = "region " + std::to_string(l) + ", b = " + b;
    const reference::values ref = reference::on_resonance(l, b);
    const auto ed = evaluate_resonant<idouble>(l, parse_interval<idouble>(b), q_all);
    expect_all(ed, ref, true, where + " (double)");
    const int bits = random_bits(rng);
    precision_guard g(bits);
    const auto em = evaluate_resonant<imp>(l, parse_interval<imp>(b), q_all);
    expect_all(em, ref, true, where + " (" + std::to_string(bits) + " bits)");
    expect_overlap(ed, em, where);
    BOOST_TEST(log2_radius(*em.delta) < log2_radius(*ed.delta));  // more bits, tighter
    // the double-interval path with double-double node sums (what `eval` uses in double)
    const auto ea = evaluate_resonant_accurate(l, b, q_all);
    expect_all(ea, ref, true, where + " (double, double-double nodes)");
    expect_overlap(ea, em, where);
    BOOST_TEST(ea.node_arithmetic.find("double-double") != std::string::npos);
    BOOST_TEST(radius_upper(*ea.delta) <= radius_upper(*ed.delta));
    BOOST_TEST(radius_upper(*ea.delta) <= 1e-13 * std::max(1.0, magnitude_upper(*ea.delta)), where << ": radius " << radius_upper(*ea.delta));
    BOOST_TEST(radius_upper(*ea.rho) <= 1e-13 * std::max(1.0, magnitude_upper(*ea.rho)), where);
    ++n;
  }
  BOOST_TEST(n >= 100);
}

BOOST_AUTO_TEST_CASE(off_the_resonance_curves) {
  std::mt19937_64 rng(testing_support::test_seed() + 7);
  int n = 0;
  for (int i = 0; i < 110; ++i) {
    const int l = 1 + i % 5;
    const double lo = (l - 1) * M_PI / 2;
    const double a = lo + (M_PI / 2) * std::uniform_real_distribution<double>(0.08, 0.92)(rng);
    const double bmax = (l % 2 == 1) ? std::tan(a) / a : -1.0 / (std::tan(a) * a);
    const double b = std::min(bmax, 3.0) * std::uniform_real_distribution<double>(0.05, 0.95)(rng);
    char as[40], bs[40];
    std::snprintf(as, sizeof as, "%.11g", a);
    std::snprintf(bs, sizeof bs, "%.11g", b);
    const std::string where = std::string("a = ") + as + ", b = " + bs;
    const auto ed = evaluate_point<idouble>(parse_interval<idouble>(as), parse_interval<idouble>(bs), q_all);
    BOOST_TEST_REQUIRE(ed.region == l);
    const reference::values ref = reference::at_point(as, bs, l);
    expect_all(ed, ref, false, where + " (double)");
    const int bits = random_bits(rng);
    precision_guard g(bits);
    const auto em = evaluate_point<imp>(parse_interval<imp>(as), parse_interval<imp>(bs), q_all);
    expect_all(em, ref, false, where + " (" + std::to_string(bits) + " bits)");
    expect_overlap(ed, em, where);
    ++n;
  }
  BOOST_TEST(n >= 100);
}

// A mutated input must NOT be contained: the enclosures are tight enough to tell b from b + 1e-9.
BOOST_AUTO_TEST_CASE(mutated_inputs_are_told_apart) {
  const reference::values ref = reference::on_resonance(1, "1.2");
  const auto shifted = evaluate_resonant<idouble>(1, parse_interval<idouble>("1.200000001"), q_delta | q_rho);
  BOOST_TEST(!testing_support::contains(*shifted.delta, ref.delta.backend().data(), kRefTol));
  BOOST_TEST(!testing_support::contains(*shifted.rho, ref.rho.backend().data(), kRefTol));
  // with double-double node sums b and b + 1e-14 are told apart
  const auto close = evaluate_resonant_accurate(1, "1.20000000000001", q_delta | q_rho);
  BOOST_TEST(!testing_support::contains(*close.delta, ref.delta.backend().data(), kRefTol));
  const auto same = evaluate_resonant_accurate(1, "1.2", q_delta | q_rho);
  BOOST_TEST(testing_support::contains(*same.delta, ref.delta.backend().data(), kRefTol));
}
