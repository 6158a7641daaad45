// The interval layer: directed rounding, the MPFR policy and constants, decimal input and
// output, randomised containment of every operation against MPFR at high precision (in the style of
// Arb's t-*.c tests), and the sign predicates on enclosures at their thresholds.
#define BOOST_TEST_MODULE interval
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "interval/ddball.hpp"
#include "interval/decimal.hpp"
#include "interval/selftest.hpp"
#include "interval/sign.hpp"
#include "test_support_core.hpp"

using namespace diskcert;
using testing_support::mp;

BOOST_AUTO_TEST_CASE(rounding_self_test_passes) { BOOST_TEST(rounding_self_test() == ""); }

// Exact sums, differences and products of doubles fit in 2200 bits; quotients and roots are
// computed at 400 bits, far below one ulp of a double.
BOOST_AUTO_TEST_CASE(double_arithmetic_is_outward_and_tightest) {
  std::mt19937_64 rng(testing_support::test_seed());
  std::uniform_real_distribution<double> mant(-1, 1);
  std::uniform_int_distribution<int> ex(-60, 60);
  int strict = 0;
  for (int i = 0; i < 4000; ++i) {
    const double x = std::ldexp(mant(rng), ex(rng)), y = std::ldexp(mant(rng), ex(rng));
    if (y == 0) continue;
    const idouble X(x), Y(y);
    const std::pair<idouble, std::function<void(mpfr_ptr)>> cases[] = {
        {X + Y, [&](mpfr_ptr r) { mpfr_set_d(r, x, MPFR_RNDN); mpfr_add_d(r, r, y, MPFR_RNDN); }},
        {X - Y, [&](mpfr_ptr r) { mpfr_set_d(r, x, MPFR_RNDN); mpfr_sub_d(r, r, y, MPFR_RNDN); }},
        {X * Y, [&](mpfr_ptr r) { mpfr_set_d(r, x, MPFR_RNDN); mpfr_mul_d(r, r, y, MPFR_RNDN); }},
        {X / Y, [&](mpfr_ptr r) { mpfr_set_d(r, x, MPFR_RNDN); mpfr_div_d(r, r, y, MPFR_RNDN); }},
        {sqrt(abs(X)), [&](mpfr_ptr r) { mpfr_set_d(r, std::fabs(x), MPFR_RNDN); mpfr_sqrt(r, r, MPFR_RNDN); }},
    };
    for (const auto& [res, exact] : cases) {
      mp r(2200);
      exact(r.v);
      BOOST_REQUIRE(testing_support::contains(res, r.v));
      // tightest: the ends are equal (exact result) or adjacent doubles
      const bool exact_result = mpfr_cmp_d(r.v, res.lower()) == 0 && res.lower() == res.upper();
      BOOST_TEST((exact_result || std::nextafter(res.lower(), INFINITY) == res.upper()));
      strict += !exact_result;
    }
  }
  BOOST_TEST(strict > 1000);  // most results are inexact: the directed modes really were used
}

// f(X) must contain f(x) for every x in X; checked at random x, against MPFR at 300 bits.
template <class I>
void check_function(const char* name, I (*f)(const I&), int (*ref)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), double lo, double hi) {
  std::mt19937_64 rng(testing_support::test_seed() + std::hash<std::string>{}(name));
  std::uniform_real_distribution<double> u(lo, hi);
  for (int i = 0; i < 600; ++i) {
    double a = u(rng), b = u(rng);
    if (i % 3 == 0) b = a;                       // point intervals
    if (i % 3 == 1) b = a + std::fabs(a) * 1e-9;  // thin intervals
    if (a > b) std::swap(a, b);
    const I X = I(typename interval_traits<I>::endpoint(a), typename interval_traits<I>::endpoint(b));
    const I Y = f(X);
    for (int j = 0; j < 3; ++j) {
      const double x = (j == 0) ? a : (j == 1 ? b : a + (b - a) * 0.37);
      mp in(300), out(300);
      mpfr_set_d(in.v, x, MPFR_RNDN);
      ref(out.v, in.v, MPFR_RNDN);
      BOOST_TEST_REQUIRE(testing_support::contains(Y, out.v), name << " misses f(" << x << ")");
    }
  }
}

template <class I> I f_exp(const I& x) { return exp(x); }
template <class I> I f_log(const I& x) { return log(x); }
template <class I> I f_sin(const I& x) { return sin(x); }
template <class I> I f_cos(const I& x) { return cos(x); }
template <class I> I f_acos(const I& x) { return acos(x); }
template <class I> I f_atan(const I& x) { return atan(x); }
template <class I> I f_sqrt(const I& x) { return sqrt(x); }

template <class I>
void check_all_functions() {
  check_function<I>("exp", f_exp<I>, mpfr_exp, -30, 30);
  check_function<I>("log", f_log<I>, mpfr_log, 1e-6, 1e6);
  check_function<I>("sin", f_sin<I>, mpfr_sin, -200, 200);
  check_function<I>("cos", f_cos<I>, mpfr_cos, -200, 200);
  check_function<I>("sin small", f_sin<I>, mpfr_sin, -4, 4);
  check_function<I>("cos small", f_cos<I>, mpfr_cos, -4, 4);
  check_function<I>("acos", f_acos<I>, mpfr_acos, -1, 1);
  check_function<I>("atan", f_atan<I>, mpfr_atan, -50, 50);
  check_function<I>("sqrt", f_sqrt<I>, mpfr_sqrt, 0, 1e6);
}

BOOST_AUTO_TEST_CASE(double_elementary_functions_contain_mpfr_values) { check_all_functions<idouble>(); }

BOOST_AUTO_TEST_CASE(mpfr_elementary_functions_contain_mpfr_values) {
  for (int bits : {64, 113, 256}) {
    precision_guard g(bits);
    check_all_functions<imp>();
  }
}

BOOST_AUTO_TEST_CASE(mpfr_intervals_are_tight) {
  // At p bits a correctly rounded outward enclosure of exp(1) has width <= 2 ulp.
  for (int bits : {64, 256, 1024, 4096}) {
    precision_guard g(bits);
    const imp e = exp(imp(mp_real(1)));
    mp w(bits + 10);
    mpfr_sub(w.v, e.upper().get(), e.lower().get(), MPFR_RNDU);
    BOOST_TEST(mpfr_sgn(w.v) > 0);
    BOOST_TEST(mpfr_cmp_ui_2exp(w.v, 1, 3 - bits) <= 0);
    BOOST_TEST(e.lower().precision() == bits);
  }
}

BOOST_AUTO_TEST_CASE(pi_bounds_are_not_boosts_generic_ones) {
  for (int bits : {64, 200, 1000, 4096}) {
    precision_guard g(bits);
    const imp p = constant_pi<imp>();
    mp ref(2 * bits);
    mpfr_const_pi(ref.v, MPFR_RNDN);
    BOOST_TEST(testing_support::contains(p, ref.v));
    BOOST_TEST(log2_radius(p) < 2.0 - bits);
    const imp half = boost::numeric::interval_lib::pi_half<imp>(), twice = boost::numeric::interval_lib::pi_twice<imp>();
    mpfr_div_2ui(ref.v, ref.v, 1, MPFR_RNDN);
    BOOST_TEST(testing_support::contains(half, ref.v));
    mpfr_mul_2ui(ref.v, ref.v, 2, MPFR_RNDN);
    BOOST_TEST(testing_support::contains(twice, ref.v));
  }
  mp ref(200);
  mpfr_const_pi(ref.v, MPFR_RNDN);
  BOOST_TEST(testing_support::contains(constant_pi<idouble>(), ref.v));
}

BOOST_AUTO_TEST_CASE(mp_real_copies_and_moves_keep_exact_values) {
  for (int bits : {64, 512, 513, 4096}) {
    precision_guard g(bits);
    const imp third = imp(mp_real(1)) / imp(mp_real(3));
    mp_real a = third.lower();
    mp_real b(a), c(std::move(a));
    mp_real d = mp_real(7);
    d = b;
    mp_real e = mp_real(5);
    e = std::move(c);
    BOOST_TEST((b == third.lower() && d == third.lower() && e == third.lower()));
    BOOST_TEST(d.precision() == bits);
  }
}

BOOST_AUTO_TEST_CASE(decimal_inputs_are_enclosed_not_rounded) {
  // 0.1 is not a double: the enclosure must be two adjacent doubles around it.
  const idouble t = parse_interval<idouble>("0.1");
  BOOST_TEST(t.lower() < t.upper());
  BOOST_TEST(std::nextafter(t.lower(), 1.0) == t.upper());
  mp ten_lo(200), ten_hi(200);
  mpfr_set_d(ten_lo.v, t.lower(), MPFR_RNDN);
  mpfr_mul_ui(ten_lo.v, ten_lo.v, 10, MPFR_RNDN);  // exact at 200 bits
  mpfr_set_d(ten_hi.v, t.upper(), MPFR_RNDN);
  mpfr_mul_ui(ten_hi.v, ten_hi.v, 10, MPFR_RNDN);
  BOOST_TEST(mpfr_cmp_ui(ten_lo.v, 1) < 0);
  BOOST_TEST(mpfr_cmp_ui(ten_hi.v, 1) > 0);
  // an exactly representable decimal gives a point interval
  const idouble h = parse_interval<idouble>("0.375");
  BOOST_TEST((h.lower() == 0.375 && h.upper() == 0.375));
  // published values, at MPFR precision
  {
    precision_guard g(256);
    const imp b = parse_interval<imp>("1.18188");
    mp x(600);
    mpfr_set_str(x.v, "1.18188", 10, MPFR_RNDN);  // 600 bits: still not exact, but inside b's ulp
    BOOST_TEST(testing_support::contains(b, x.v));
    BOOST_TEST(log2_radius(b) < -250);
  }
  const idouble box = parse_interval<idouble>("1.2+-1e-3");
  BOOST_TEST((box.lower() < 1.199 && box.upper() > 1.201 && box.upper() < 1.2011));
  const idouble ends = parse_interval<idouble>("[1.1, 1.3]");
  BOOST_TEST((ends.lower() <= 1.1 && ends.upper() >= 1.3 && ends.upper() < 1.3000001));
}

BOOST_AUTO_TEST_CASE(malformed_decimals_are_rejected) {
  for (const char* bad : {"", " ", "abc", "1e", "1e+", "nan", "NaN", "inf", "-inf", "0x1p3", "1..2", "1.2.3", "--1", "[2,1]",
                          "[1,2", "1+-", "1+--1", "1+-(-1)", "1e99999999999", "1,5", ".", "+", "1 2"}) {
    BOOST_CHECK_THROW(parse_interval<idouble>(bad), std::invalid_argument);
  }
  BOOST_CHECK_THROW(parse_interval<idouble>("1e400"), std::invalid_argument);  // beyond double range
  precision_guard g(128);
  BOOST_CHECK_NO_THROW(parse_interval<imp>("1e400"));  // fine for MPFR
}

BOOST_AUTO_TEST_CASE(decimal_output_is_outward) {
  std::mt19937_64 rng(testing_support::test_seed());
  for (int i = 0; i < 300; ++i) {
    const std::string s = testing_support::random_decimal(rng, -1e3, 1e3, 15);
    const idouble x = parse_interval<idouble>(s) * idouble(3.0) / idouble(7.0);
    for (int digits : {3, 17, 25}) {
      mp lo(300), hi(300);
      mpfr_set_str(lo.v, format_lower(x, digits).c_str(), 10, MPFR_RNDN);
      mpfr_set_str(hi.v, format_upper(x, digits).c_str(), 10, MPFR_RNDN);
      BOOST_TEST(mpfr_cmp_d(lo.v, x.lower()) <= 0);
      BOOST_TEST(mpfr_cmp_d(hi.v, x.upper()) >= 0);
    }
  }
  BOOST_TEST(format_lower(idouble(1.0), 5) == "1.0000e0");
  BOOST_TEST(output_digits(53) >= 17);
  BOOST_TEST(output_digits(256) >= 78);
}

// ddball (double-double midpoint, double radius): every operation contains the exact result at
// the midpoints and at the corners of its argument balls (MPFR at 400 bits), on random balls.
namespace {
struct exact {
  mpfr_t v;
  exact() { mpfr_init2(v, 400); }
  ~exact() { mpfr_clear(v); }
};
// is the 400-bit number inside the ball?
bool in_ball(const ddball& b, mpfr_srcptr x) {
  exact m, d;
  ddball_mid_to_mpfr(m.v, b);
  mpfr_prec_round(m.v, 400, MPFR_RNDN);  // exact: the midpoint has fewer bits
  mpfr_sub(d.v, x, m.v, MPFR_RNDN);
  mpfr_abs(d.v, d.v, MPFR_RNDU);
  return mpfr_cmp_d(d.v, b.rad()) <= 0;
}
ddball random_ball(std::mt19937_64& rng, double lo, double hi, bool thick) {
  const double h = std::uniform_real_distribution<double>(lo, hi)(rng);
  const double l = h * std::uniform_real_distribution<double>(-1, 1)(rng) * 0x1p-54;
  const double r = thick ? std::fabs(h) * std::uniform_real_distribution<double>(0, 1)(rng) * 0x1p-70 : 0.0;
  return ddball(h, l, r);
}
void corner(mpfr_ptr out, const ddball& b, int side) {  // midpoint, or midpoint -+ radius
  ddball_mid_to_mpfr(out, b);
  mpfr_prec_round(out, 400, MPFR_RNDN);
  if (side < 0) mpfr_sub_d(out, out, b.rad(), MPFR_RNDN);
  if (side > 0) mpfr_add_d(out, out, b.rad(), MPFR_RNDN);
}
}  // namespace

BOOST_AUTO_TEST_CASE(ddball_operations_contain_exact_results) {
  BOOST_TEST_REQUIRE(ddw::rounding_is_nearest());
  {  // the check sees the mode the double arithmetic uses
    fenv_rounding_control::rounding_mode saved;
    fenv_rounding_control::get_rounding_mode(saved);
    fenv_rounding_control::upward();
    const bool seen = ddw::rounding_is_nearest();
    fenv_rounding_control::set_rounding_mode(saved);
    BOOST_TEST(!seen);
  }
  std::mt19937_64 rng(testing_support::test_seed() + 21);
  int checked = 0;
  for (int n = 0; n < 3000; ++n) {
    const bool thick = n % 2;
    const ddball x = random_ball(rng, -8, 8, thick), y = random_ball(rng, -8, 8, thick);
    const ddball sum = x + y, diff = x - y, prod = x * y, e = exp(x), s = sin(x), c = cos(x);
    for (int sx : {-1, 0, 1})
      for (int sy : {-1, 0, 1}) {
        exact X, Y, r;
        corner(X.v, x, sx);
        corner(Y.v, y, sy);
        mpfr_add(r.v, X.v, Y.v, MPFR_RNDN);
        BOOST_TEST(in_ball(sum, r.v));
        mpfr_sub(r.v, X.v, Y.v, MPFR_RNDN);
        BOOST_TEST(in_ball(diff, r.v));
        mpfr_mul(r.v, X.v, Y.v, MPFR_RNDN);
        BOOST_TEST(in_ball(prod, r.v));
        if (sy == 0) {
          mpfr_exp(r.v, X.v, MPFR_RNDN);
          BOOST_TEST(in_ball(e, r.v));
          mpfr_sin(r.v, X.v, MPFR_RNDN);
          BOOST_TEST(in_ball(s, r.v));
          mpfr_cos(r.v, X.v, MPFR_RNDN);
          BOOST_TEST(in_ball(c, r.v));
        }
        ++checked;
      }
    // the balls are tight: a point ball's product is within 2^-100 of the exact product
    if (!thick) BOOST_TEST(prod.rad() <= std::fabs(prod.hi()) * 0x1p-100 + 0x1p-1000);
  }
  // a ball that is too small is caught: the product with its radius removed misses some corner
  int missed = 0;
  for (int n = 0; n < 200; ++n) {
    const ddball x = random_ball(rng, 1, 8, true), y = random_ball(rng, 1, 8, true);
    const ddball p = x * y, shrunk(p.hi(), p.lo(), 0.0);
    exact X, Y, r;
    corner(X.v, x, 1);
    corner(Y.v, y, 1);
    mpfr_mul(r.v, X.v, Y.v, MPFR_RNDN);
    if (!in_ball(shrunk, r.v)) ++missed;
  }
  BOOST_TEST(missed > 150);
  BOOST_TEST(checked == 27000);
}

BOOST_AUTO_TEST_CASE(ddball_conversions_are_outward) {
  std::mt19937_64 rng(testing_support::test_seed() + 22);
  precision_guard g(200);
  for (int n = 0; n < 500; ++n) {
    const std::string text = testing_support::random_decimal(rng, -100, 100, 30);
    const imp x = parse_interval<imp>(text);
    const ddball b = ddball_from(x);
    BOOST_TEST(in_ball(b, x.lower().get()));
    BOOST_TEST(in_ball(b, x.upper().get()));
    BOOST_TEST(b.rad() <= std::fabs(b.hi()) * 0x1p-100);
    const idouble d = to_idouble(b);
    BOOST_TEST(testing_support::contains(d, x.lower().get()));
    BOOST_TEST(testing_support::contains(d, x.upper().get()));
    BOOST_TEST(std::nextafter(d.lower(), INFINITY) >= std::nextafter(d.upper(), -INFINITY));  // at most 2 ulps wide
  }
}

// ---- the sign predicates (interval/sign.hpp): enclosures that touch or straddle their thresholds --

namespace {
// Any pair of ends, NaN included (the predicates are generic over lower() / upper()).
struct raw_ends {
  double lo, hi;
  double lower() const { return lo; }
  double upper() const { return hi; }
};
const double tiny = std::numeric_limits<double>::denorm_min();
const double nan_value = std::numeric_limits<double>::quiet_NaN();
}  // namespace

BOOST_AUTO_TEST_CASE(the_predicates_hold_only_for_every_point) {
  // touching the threshold is not being past it
  BOOST_TEST(!certainly_positive(idouble(0, 1)));
  BOOST_TEST(!certainly_negative(idouble(-1, 0)));
  BOOST_TEST(certainly_positive(idouble(tiny, 1)));
  BOOST_TEST(certainly_negative(idouble(-1, -tiny)));
  BOOST_TEST(!certainly_nonzero(idouble(-tiny, tiny)));
  BOOST_TEST(possibly_zero(idouble(0)));
  BOOST_TEST(certainly_nonnegative(idouble(0, 1)));
  BOOST_TEST(!certainly_nonnegative(idouble(-tiny, 1)));
  BOOST_TEST(certainly_nonpositive(idouble(-1, 0)));
  BOOST_TEST(!certainly_nonpositive(idouble(-1, tiny)));
  BOOST_TEST(possibly_positive(idouble(-1, tiny)));
  BOOST_TEST(!possibly_positive(idouble(-1, 0)));
  BOOST_TEST(possibly_negative(idouble(-tiny, 1)));
  BOOST_TEST(!possibly_negative(idouble(0, 1)));
  // thresholds that are numbers and thresholds that are enclosures
  BOOST_TEST(!certainly_above(idouble(0.5, 2), 0.5));
  BOOST_TEST(certainly_above(idouble(std::nextafter(0.5, 1.0), 2), 0.5));
  BOOST_TEST(!certainly_below(idouble(0, 0.5), 0.5));
  BOOST_TEST(!certainly_above(idouble(1.5, 2), idouble(1, 1.5)));
  BOOST_TEST(certainly_above(idouble(std::nextafter(1.5, 2.0), 2), idouble(1, 1.5)));
  BOOST_TEST(!certainly_below(idouble(0, 1), idouble(1, 2)));
  BOOST_TEST(certainly_at_least(idouble(1, 2), 1.0));
  BOOST_TEST(!certainly_at_least(idouble(std::nextafter(1.0, 0.0), 2), 1.0));
  BOOST_TEST(certainly_at_least(idouble(1.5, 2), idouble(0, 1.5)));   // the whole threshold, its upper end included
  BOOST_TEST(!certainly_at_least(idouble(1, 2), idouble(0, 1.5)));
  BOOST_TEST(certainly_at_most(idouble(0, 1), idouble(1, 3)));
  BOOST_TEST(!certainly_at_most(idouble(0, 1), idouble(std::nextafter(1.0, 0.0), 3)));
  BOOST_TEST(!certainly_apart(idouble(-1, 1), 0.0));
  BOOST_TEST(certainly_apart(idouble(-2, -1), idouble(-1 + 1e-16, 5)));
  BOOST_TEST(!certainly_between(idouble(-1, 0.5), -1.0, 1.0));
  BOOST_TEST(!certainly_between(idouble(-0.5, 1), -1.0, 1.0));
  BOOST_TEST(certainly_between(idouble(-0.5, 0.5), -1.0, 1.0));
  BOOST_TEST(inside_interior(idouble(1.25, 1.75), idouble(1, 2)));
  BOOST_TEST(!inside_interior(idouble(1, 1.75), idouble(1, 2)));
  BOOST_TEST(!inside_interior(idouble(1.25, 2), idouble(1, 2)));
  BOOST_TEST(certain_sign(idouble(0, 1)) == 0);
  BOOST_TEST(certain_sign(idouble(-2, -1)) == -1);
  BOOST_TEST(certainly_opposite(idouble(-2, -1), idouble(1, 2)));
  BOOST_TEST(!certainly_opposite(idouble(-2, 0), idouble(1, 2)));
  BOOST_TEST(!certainly_opposite(idouble(1, 3), idouble(1, 2)));
  // the same in MPFR intervals, one bit past the threshold
  precision_guard g(200);
  const imp third = imp(1) / imp(3);
  BOOST_TEST(!certainly_above(third, third));
  BOOST_TEST(!certainly_below(third, third));
  BOOST_TEST(possibly_zero(third - third));
  BOOST_TEST(certainly_positive(imp(1) / imp(3) - imp(0.3333)));
}

BOOST_AUTO_TEST_CASE(a_nan_end_decides_nothing) {
  // each end NaN on each side of 0 (the other end alone would decide)
  for (const raw_ends x : {raw_ends{nan_value, 1}, raw_ends{nan_value, -1}, raw_ends{1, nan_value}, raw_ends{-1, nan_value}, raw_ends{nan_value, nan_value}}) {
    BOOST_TEST(!certainly_positive(x));
    BOOST_TEST(!certainly_negative(x));
    BOOST_TEST(!certainly_nonzero(x));
    BOOST_TEST(possibly_zero(x));
    BOOST_TEST(!certainly_between(x, -10.0, 10.0));
    BOOST_TEST(certain_sign(x) == 0);
    BOOST_TEST(!certainly_at_least(x, -10.0));
    BOOST_TEST(!certainly_at_most(x, 10.0));
  }
}
