// Rigorous Gauss-Legendre rules and the validated integral.
#define BOOST_TEST_MODULE quadrature
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <tuple>
#include <vector>

#include "quadrature/validated_integral.hpp"
#include "test_support_core.hpp"

using namespace diskcert;
using testing_support::mp;

// Gauss rules integrate x^(2k) exactly for 2k <= 2m-1; their nodes are roots of P_m.
template <class I>
void check_rule(int m) {
  const gl_rule<I>& r = gauss_legendre<I>(m);
  BOOST_TEST_REQUIRE(static_cast<int>(r.nodes.size()) == m);
  for (int k = 0; 2 * k <= 2 * m - 1; k += std::max(1, m / 6)) {
    I s(0);
    for (int i = 0; i < m; ++i) s += r.weights[i] * (k == 0 ? I(1) : boost::numeric::pow(r.nodes[i], 2 * k));
    mp exact(300);
    mpfr_set_ui(exact.v, 2, MPFR_RNDN);
    mpfr_div_ui(exact.v, exact.v, 2 * k + 1, MPFR_RNDN);
    BOOST_TEST(testing_support::contains(s, exact.v), "m=" << m << " k=" << k);
    BOOST_TEST(log2_radius(s) < -static_cast<double>(interval_traits<I>::precision()) + 12);
  }
  for (int i = 0; i < m; ++i) {
    BOOST_TEST(boost::numeric::zero_in(detail::legendre_recurrence<I>(m)(r.nodes[i]).first));
    if (i > 0) BOOST_TEST((r.nodes[i - 1].upper() < r.nodes[i].lower()));  // ascending, separated
  }
}

BOOST_AUTO_TEST_CASE(rules_are_exact_on_polynomials_double) {
  for (int m : {2, 3, 8, 17, 48}) check_rule<idouble>(m);
}

BOOST_AUTO_TEST_CASE(rules_are_exact_on_polynomials_mpfr) {
  for (int bits : {64, 256}) {
    precision_guard g(bits);
    for (int m : {2, 5, 32, 96}) check_rule<imp>(m);
  }
}

// int_0^{2 pi} e^v cos(3v) dv = (e^{2 pi} - 1)/10 exactly.
template <class I>
void check_known_integral(double log2_tol) {
  const auto f = [](const auto& v) { return std::array<std::decay_t<decltype(v)>, 1>{exp(v) * cos(v * I(3))}; };
  const I two_pi = I(2) * constant_pi<I>();
  const auto res = integrate<I, 1>(f, I(0), two_pi, {log2_tol});
  mp exact(400);
  mpfr_const_pi(exact.v, MPFR_RNDN);
  mpfr_mul_ui(exact.v, exact.v, 2, MPFR_RNDN);
  mpfr_exp(exact.v, exact.v, MPFR_RNDN);
  mpfr_sub_ui(exact.v, exact.v, 1, MPFR_RNDN);
  mpfr_div_ui(exact.v, exact.v, 10, MPFR_RNDN);
  BOOST_TEST(testing_support::contains(res.value[0], exact.v));
  BOOST_TEST(log2_radius(res.value[0]) < log2_tol + 12);
  // a mutated value (one part in 2^(tol+20) off) lies outside: the enclosure is tight
  mp off(400);
  mpfr_mul_2si(off.v, exact.v, static_cast<long>(log2_tol) + 20, MPFR_RNDN);
  mpfr_add(off.v, exact.v, off.v, MPFR_RNDN);
  BOOST_TEST(!testing_support::contains(res.value[0], off.v));
  BOOST_TEST(res.stats.panels >= 1);
}

BOOST_AUTO_TEST_CASE(known_integral_is_enclosed) {
  check_known_integral<idouble>(-40);
  for (int bits : {128, 256}) {
    precision_guard g(bits);
    check_known_integral<imp>(-static_cast<double>(bits) + 10);
  }
}

// An integrand with a nearby singularity (1/(1 + 25 x^2), poles at +-i/5) forces the
// subdivision; the result still encloses the exact value (2/5) atan(5).
BOOST_AUTO_TEST_CASE(runge_integrand_forces_subdivision) {
  const auto f = [](const auto& v) {
    using V = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<V, idouble>) {
      return std::array<V, 1>{idouble(1) / (idouble(1) + idouble(25) * square(v))};
    } else {
      // on the complex boxes: bound |1/(1 + 25 z^2)| crudely by 1/dist; here simply evaluate
      // the real and imaginary parts of 1/(1+25 z^2) = conj(w)/|w|^2, w = 1 + 25 z^2
      const auto w = V(idouble(1)) + idouble(25) * (v * v);
      const idouble n = square(w.re) + square(w.im);
      return std::array<V, 1>{V(w.re / n, -(w.im / n))};
    }
  };
  const auto res = integrate<idouble, 1>(f, idouble(-1), idouble(1), {-40.0});
  mp exact(200);
  mpfr_set_ui(exact.v, 5, MPFR_RNDN);
  mpfr_atan(exact.v, exact.v, MPFR_RNDN);
  mpfr_mul_ui(exact.v, exact.v, 2, MPFR_RNDN);
  mpfr_div_ui(exact.v, exact.v, 5, MPFR_RNDN);
  BOOST_TEST(testing_support::contains(res.value[0], exact.v));
  BOOST_TEST(res.stats.panels > 2);
  BOOST_TEST(log2_radius(res.value[0]) < -30);
}

// The bound |P_m''| <= P_m''(1) on [-1, 1] (Szego, Theorem 7.33.1) that the mean-value form of P_m'
// rests on: attained at x = 1, never exceeded at 2001 points of [-1, 1], for every order the
// quadrature uses; and P''(1) = (m-1) m (m+1) (m+2) / 8 by the second-derivative recurrence.
BOOST_AUTO_TEST_CASE(legendre_second_derivative_bound) {
  for (int m : {2, 3, 8, 24, 48, 80, 128, 256}) {
    precision_guard g(200 + 2 * m);  // the interval recurrence widens like 2.4^m: guard bits as the rules use
    const detail::legendre_recurrence<imp> P(m);
    const imp at_one = P.second_derivative(imp(1));
    BOOST_TEST(boost::numeric::subset(at_one, P.second_bound + imp(-1e-30, 1e-30)), "m=" << m);
    for (int i = 0; i <= 2000; ++i) {
      const imp x = imp(-1) + imp(i) / imp(1000);
      const bool within = boost::numeric::abs(P.second_derivative(x)).lower() <= P.second_bound.upper();
      BOOST_TEST_REQUIRE(within, "m=" << m << " i=" << i);
    }
  }
}

// The interval Newton proof of a node from a poor start: newton_verified_root returns a box only when
// N(X) lies inside the interior of X, and such a box holds exactly one root of P_m (P changes sign
// across it, P' excludes 0 on it) and is narrow.  From starts far from every root (outside [-1, 1],
// between two roots, next to an extremum) the first boxes fail the inclusion; a box returned without
// it would hold several roots or none.  (A start of 12 bits gives a box of about 24: narrow enough.)
BOOST_AUTO_TEST_CASE(node_proof_from_a_poor_start_returns_one_root_or_nothing) {
  precision_guard g(160);
  int returned = 0, refused = 0;
  for (int m : {5, 8, 12}) {
    const detail::legendre_recurrence<imp> P(m);
    std::vector<double> starts{10.0, 3.0, 1.5, 1.05, 0.999, 0.66, 0.5, 0.3, 0.05};
    for (int k = 1; k <= m / 2; ++k) {  // each positive root to 12 bits: a start a few Newton steps away
      mp r(160);
      detail::approximate_root(m, k, 12, r.v);
      starts.push_back(mpfr_get_d(r.v, MPFR_RNDN));
    }
    for (double t : starts) {
      const auto v = detail::newton_verified_root(P, imp(t), 160);
      if (!v) { ++refused; continue; }
      ++returned;
      const imp& N = v->node;
      const imp lo = P(imp(N.lower())).first, hi = P(imp(N.upper())).first;
      const bool sign_change = (lo.upper() < 0 && hi.lower() > 0) || (lo.lower() > 0 && hi.upper() < 0);
      BOOST_TEST(sign_change, "m=" << m << " t=" << t << ": P has no certain sign change across the returned box");
      BOOST_TEST(!boost::numeric::zero_in(P.derivative_near(P(imp(t)).second, imp(t), N)), "m=" << m << " t=" << t);
      BOOST_TEST(log2_radius(N) < -10, "m=" << m << " t=" << t << ": the returned box is wide");
    }
  }
  BOOST_TEST(returned > 0);  // the good starts among them are proved
  BOOST_TEST(refused > 0);   // and the poor ones refused
}

namespace {
// Functions with known answers for the node proof, in its interface: (f(x), f'(x)) at a point and an
// enclosure of f' over a box.  exp(x) + 1 has no real root; exp(x) - 1 has the one root 0.  Both are
// strictly increasing, so the derivative over any box excludes 0 and only the inclusion test can refuse.
struct exp_plus {
  double shift;  // f(x) = exp(x) + shift
  std::pair<imp, imp> operator()(const imp& x) const {
    const imp e = exp(x);
    return {e + imp(shift), e};
  }
  imp derivative_near(const imp&, const imp&, const imp& X) const { return exp(X); }
};
}  // namespace

// The node proof on known answers: no root, no box (from any start); a root, a box that holds it.
BOOST_AUTO_TEST_CASE(node_proof_on_functions_with_known_roots) {
  precision_guard g(160);
  for (double t : {-3.0, 0.0, 0.5, 3.0, 20.0})
    BOOST_TEST(!detail::newton_verified_root(exp_plus{1.0}, imp(t), 160).has_value(), "exp(x) + 1 from t = " << t);
  for (double t : {-0.5, 0.1, 1.0, 20.0}) {
    const auto v = detail::newton_verified_root(exp_plus{-1.0}, imp(t), 160);
    if (!v) continue;  // refusing is allowed; a box must hold the root, inside the box X it was proved on
    BOOST_TEST(boost::numeric::in(imp(0).lower(), v->node), "exp(x) - 1 from t = " << t);
    BOOST_TEST(log2_radius(v->node) < std::log2(2 * std::fabs(t)), "exp(x) - 1 from t = " << t);
  }
  BOOST_TEST(detail::newton_verified_root(exp_plus{-1.0}, imp(0.1), 160).has_value());
}

// P_m' over a box by derivative_near: the bound |P''| <= P''(1) is used only inside [-1, 1]; outside,
// P'' by its recurrence.  The enclosure contains P' at points of boxes inside and outside [-1, 1].
BOOST_AUTO_TEST_CASE(legendre_derivative_over_a_box_inside_and_outside_the_interval) {
  precision_guard g(200);
  for (int m : {5, 8, 12}) {
    const detail::legendre_recurrence<imp> P(m);
    for (const auto& [c, lo, hi] : std::vector<std::tuple<double, double, double>>{{0.3, 0.2, 0.4}, {0.9, 0.8, 1.0}, {1.5, 1.2, 2.0}, {-1.2, -1.6, -1.0}, {3.0, 2.5, 3.5}}) {
      const imp X(lo, hi);
      const imp dX = P.derivative_near(P(imp(c)).second, imp(c), X);
      for (int k = 0; k <= 10; ++k) {
        const imp x = imp(lo) + (imp(hi) - imp(lo)) * imp(k) / imp(10);
        BOOST_TEST(boost::numeric::overlap(P(x).second, dX), "m=" << m << " X=[" << lo << ", " << hi << "] k=" << k);
      }
    }
  }
}

// A rule whose node boxes leave (-1, 1), or are not disjoint, is refused.
BOOST_AUTO_TEST_CASE(a_rule_with_a_node_box_leaving_the_interval_is_refused) {
  gl_rule<idouble> r = gauss_legendre<idouble>(4);
  BOOST_CHECK_NO_THROW(verify_distinct_nodes(r));
  gl_rule<idouble> out = r;
  out.nodes.back() = idouble(out.nodes.back().lower(), 1.0);
  BOOST_CHECK_THROW(verify_distinct_nodes(out), std::runtime_error);
  out = r;
  out.nodes.front() = idouble(-1.0, out.nodes.front().upper());
  BOOST_CHECK_THROW(verify_distinct_nodes(out), std::runtime_error);
  out = r;
  out.nodes[1] = idouble(out.nodes[0].upper(), out.nodes[1].upper());
  BOOST_CHECK_THROW(verify_distinct_nodes(out), std::runtime_error);
}
