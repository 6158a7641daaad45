// Invariants of the mathematics: the linear theory (5.1)-(5.5), the normalising transformation
// (6.3)-(6.4), the rotation identity behind the invariant integrands, the resonance curve, and
// the paper's small-b asymptotics.  Every check is an enclosure containing an exact value
// (or two enclosures overlapping), at random points.
#define BOOST_TEST_MODULE model
#include <boost/test/unit_test.hpp>

#include <random>

#include "autodiff/dual.hpp"
#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "model/first_approximation.hpp"
#include "model/normal_form.hpp"
#include "model/resonance.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::overlap;

namespace {

// A random point of region l: on the resonance curve or anywhere below the border.
template <class I>
model_params<I> random_params(std::mt19937_64& rng, int l, bool resonant) {
  model_params<I> p;
  p.region = l;
  if (resonant) {
    p.b = parse_interval<I>(testing_support::random_decimal(rng, 0.1, 2.5));
    p.a = resonance_abscissa<I>(l, p.b).a;
    p.lambda = I(2 * l - 1) / I(4);
    p.n = 2 * l - 1;
    p.kappa = sqrt(I(1) / abs(sin(I(2) * p.a)));
  } else {
    const double lo = (l - 1) * M_PI / 2, w = M_PI / 2;
    const double a = lo + w * std::uniform_real_distribution<double>(0.1, 0.9)(rng);
    const double bmax = (l % 2 == 1) ? std::tan(a) / a : -1.0 / (std::tan(a) * a);
    const double b = bmax * std::uniform_real_distribution<double>(0.05, 0.95)(rng);
    char as[40], bs[40];
    std::snprintf(as, sizeof as, "%.12g", a);
    std::snprintf(bs, sizeof bs, "%.12g", b);
    p.a = parse_interval<I>(as);
    p.b = parse_interval<I>(bs);
    const I A = monodromy_half_trace(p.a, p.b);
    BOOST_REQUIRE(A.lower() > -1 && A.upper() < 1);
    p.lambda = characteristic_exponent(A, l);
    p.kappa = kappa_of(sin_two_pi_lambda(A, l), p.a);
    p.n = static_cast<int>(std::lround(4 * mid_estimate(p.lambda)));
    p.detuned = true;
  }
  p.finish();
  return p;
}

template <class I>
void check_linear_theory(int points) {
  std::mt19937_64 rng(testing_support::test_seed());
  std::uniform_real_distribution<double> uv(0, 2 * M_PI);
  using D = dual<I>;
  for (int i = 0; i < points; ++i) {
    const int l = 1 + i % 5;
    const auto p = random_params<I>(rng, l, i % 2 == 0);
    // det X = 1, X(0) = E, tr X(2 pi) = 2A
    const I v(uv(rng));
    const auto X = fundamental_matrix(p, flight(p, v));
    BOOST_TEST(boost::numeric::in(typename interval_traits<I>::endpoint(1), X.determinant()));
    const I two_pi = I(2) * constant_pi<I>();
    const auto X0 = fundamental_matrix(p, flight(p, I(0)));
    BOOST_TEST((boost::numeric::in(typename interval_traits<I>::endpoint(1), X0(0, 0)) && boost::numeric::zero_in(X0(0, 1)) &&
                boost::numeric::zero_in(X0(1, 0)) && boost::numeric::in(typename interval_traits<I>::endpoint(1), X0(1, 1))));
    const auto XT = fundamental_matrix(p, flight(p, two_pi));
    BOOST_TEST(overlap(XT.trace(), I(2) * monodromy_half_trace(p.a, p.b)));
    // N(2 pi) = N(0): the normalising transformation is 2 pi-periodic
    const auto N0 = normalising_matrix(p, X0, I(0));
    const auto NT = normalising_matrix(p, XT, two_pi);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) BOOST_TEST(overlap(N0(r, c), NT(r, c)), "N(2pi) != N(0) at l=" << l);
    // X' = J S X with h2 = P x1^2 + Q x2^2 (5.1): x1' = 2Q x2, x2' = -2P x1
    const D vd(v, I(1));
    const auto ffd = flight(p, vd);
    const auto Xd = fundamental_matrix(p, ffd);
    const D P = ffd.f3 * ffd.f4 * p.a_over_2pi, Q = ffd.inv_f3 * p.a_over_2pi;
    for (int c = 0; c < 2; ++c) {
      BOOST_TEST(overlap(Xd(0, c).d, I(2) * Q.v * Xd(1, c).v));
      BOOST_TEST(overlap(Xd(1, c).d, -(I(2) * P.v * Xd(0, c).v)));
    }
    // (6.3)-(6.4): with x = N y, K = N^T S2 N + N^T J N' must be lambda E (S2 = diag(2P, 2Q)),
    // and dS1/dv of (6.4) is (1/2) y^T sym(N^T J N') y.
    const auto Nd = normalising_matrix(p, Xd, vd);
    mat2<I> N, Np, S2, J, K;
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) { N(r, c) = Nd(r, c).v; Np(r, c) = Nd(r, c).d; }
    S2 << I(2) * P.v, I(0), I(0), I(2) * Q.v;
    J << I(0), I(1), I(-1), I(0);
    // lazyProduct: Boost.Interval's converting constructor makes Eigen's operator* ambiguous
    K = N.transpose().lazyProduct(S2).eval().lazyProduct(N) + N.transpose().lazyProduct(J).eval().lazyProduct(Np);
    BOOST_TEST(overlap(K(0, 0), p.lambda));
    BOOST_TEST(overlap(K(1, 1), p.lambda));
    BOOST_TEST(boost::numeric::zero_in(K(0, 1)));
    BOOST_TEST(boost::numeric::zero_in(K(1, 0)));
    BOOST_TEST(boost::numeric::in(typename interval_traits<I>::endpoint(1), N.determinant()));
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(linear_theory_identities_double) { check_linear_theory<idouble>(60); }

BOOST_AUTO_TEST_CASE(linear_theory_identities_mpfr) {
  precision_guard g(160);
  check_linear_theory<imp>(30);
}

// The invariant integrands equal the printed ones pointwise on the resonance curves, and both
// routes give overlapping integrals off them; in both forms of the closed form (direct and large_ab,
// whichever finish() would pick).
BOOST_AUTO_TEST_CASE(invariant_integrands_equal_printed_ones) {
  std::mt19937_64 rng(testing_support::test_seed() + 1);
  std::uniform_real_distribution<double> uv(0, 2 * M_PI);
  for (int i = 0; i < 200; ++i) {
    const int l = 1 + i % 6;
    const bool resonant = (i / 2) % 2 == 0;
    auto p = random_params<idouble>(rng, l, resonant);
    p.form = i % 2 == 0 ? integrand_form::direct : integrand_form::large_ab;
    const idouble v(uv(rng));
    const auto inv = normal_form_integrands(p, v, want_c11 | want_c02 | want_de);
    const auto rot = rotated_form_integrands(p, v, want_c11 | want_c02 | want_de);
    const auto pr = printed_integrands(p, v, want_c11 | want_c02 | want_de);
    for (int k = 0; k < 4; ++k) BOOST_TEST(overlap(inv[k], rot[k]), "closed vs rotated form, component " << k << ", region " << l);
    BOOST_TEST(overlap(inv[0], pr[0]));
    BOOST_TEST(overlap(inv[1], pr[1]));
    if (resonant) {
      BOOST_TEST(overlap(inv[2], pr[2]), "d integrand, region " << l);
      BOOST_TEST(overlap(inv[3], pr[3]), "e integrand, region " << l);
    }
  }
}

BOOST_AUTO_TEST_CASE(resonance_root_is_certified_and_on_the_branch) {
  std::mt19937_64 rng(testing_support::test_seed() + 2);
  for (int i = 0; i < 60; ++i) {
    const int l = 1 + i % 10;
    const std::string bs = testing_support::random_decimal(rng, 0.01, 50.0);
    const idouble b = parse_interval<idouble>(bs);
    const auto r = resonance_abscissa<idouble>(l, b);
    BOOST_TEST(r.existence_and_uniqueness);
    BOOST_TEST(boost::numeric::subset(r.a, r.X0));
    BOOST_TEST(boost::numeric::zero_in(monodromy_half_trace(r.a, b)));
    const idouble pi = constant_pi<idouble>();
    BOOST_TEST((r.a.lower() > (idouble(2 * l - 1) * pi / idouble(4)).upper()));
    BOOST_TEST((r.a.upper() < (idouble(l) * pi / idouble(2)).lower()));
    BOOST_TEST(log2_radius(r.a) < -45);
    // independent root: bisection in MPFR at 200 bits
    testing_support::mp lo(200), hi(200), m(200), t(200), bb(200), c(200);
    mpfr_set_str(bb.v, bs.c_str(), 10, MPFR_RNDN);
    mpfr_const_pi(lo.v, MPFR_RNDN);
    mpfr_mul_ui(hi.v, lo.v, l, MPFR_RNDN);
    mpfr_div_ui(hi.v, hi.v, 2, MPFR_RNDN);
    mpfr_mul_ui(lo.v, lo.v, 2 * l - 1, MPFR_RNDN);
    mpfr_div_ui(lo.v, lo.v, 4, MPFR_RNDN);
    for (int it = 0; it < 190; ++it) {
      mpfr_add(m.v, lo.v, hi.v, MPFR_RNDN);
      mpfr_div_ui(m.v, m.v, 2, MPFR_RNDN);
      mpfr_mul_ui(t.v, m.v, 2, MPFR_RNDN);
      mpfr_cot(c.v, t.v, MPFR_RNDN);
      mpfr_fma(t.v, m.v, bb.v, c.v, MPFR_RNDN);
      mpfr_set(mpfr_sgn(t.v) > 0 ? lo.v : hi.v, m.v, MPFR_RNDN);
    }
    BOOST_TEST(testing_support::contains(r.a, m.v, 1e-40));
  }
  BOOST_CHECK_THROW(resonance_abscissa<idouble>(0, idouble(1.0)), std::invalid_argument);
  BOOST_CHECK_THROW(resonance_abscissa<idouble>(1, idouble(-1.0)), std::invalid_argument);
}

// The paper: delta = -2 (ab)^(-2) + O(1/b) as b -> 0, so delta (ab)^2 + 2 = O(b).
BOOST_AUTO_TEST_CASE(small_b_asymptotics) {
  for (int l = 1; l <= 3; ++l) {
    double previous = 0;
    for (const char* bs : {"1e-2", "1e-4"}) {
      const idouble b = parse_interval<idouble>(bs);
      const auto ev = evaluate_resonant<idouble>(l, b, q_delta);
      const idouble ab = *ev.a * b;
      const idouble scaled = *ev.delta * square(ab) + idouble(2);
      const double err = magnitude_upper(scaled);
      BOOST_TEST_MESSAGE("l=" << l << " b=" << bs << " |delta (ab)^2 + 2| <= " << err);
      BOOST_TEST(err < 60 * mid_estimate(b), "l=" << l << " b=" << bs);
      BOOST_TEST(log2_radius(scaled) < -20);
      if (previous > 0) BOOST_TEST(err < previous / 20);  // O(b): two decades of b, > one decade of error
      previous = err;
    }
  }
}
