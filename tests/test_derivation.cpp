// The jet arithmetic and the derivation of (4.4)-(4.7) from (1.6).
//
// The reference here is independent of src/derivation: Boost.Math's forward-mode autodiff
// (multivariate, orders 4, 4, 2 in x1, x2, r) over Boost's 50-digit cpp_bin_float, round to nearest, and a
// different route through Section 3: full Newton on phi(q) = e^(4Q) phi(xi) with
// phi(x) = tan(x/2) e^(-4 cos x), and the partial derivatives of f written through phi,
//   df/dq = e^(-4 zeta) phi'(q) / phi'(xi),   df/dzeta = -4 phi(xi) / phi'(xi),
// instead of the sin xi / sin q forms the engine uses.
#define BOOST_TEST_MODULE derivation
#include <boost/math/differentiation/autodiff.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/test/unit_test.hpp>

#include <random>

#include "derivation/check_derivation.hpp"
#include "derivation/perturbed_hamiltonian.hpp"
#include "interval/decimal.hpp"
#include "model/normal_form.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::contains;
using testing_support::mp;

namespace {

namespace ad = boost::math::differentiation;
using real = boost::multiprecision::cpp_bin_float_50;

// The Taylor coefficient of x1^i x2^j r^k of K, from the autodiff reference.
struct reference_hamiltonian {
  std::vector<std::array<int, 3>> monomials;
  std::vector<real> coefficients;
};

reference_hamiltonian reference_K(const real& a, const real& b, const real& t) {
  using std::exp; using std::log; using std::sin; using std::cos; using std::tan; using std::sqrt; using std::pow;
  const real pi = boost::math::constants::pi<real>();
  auto vars = ad::make_ftuple<real, 4, 4, 2>(real(0), real(0), real(0));
  const auto& x1 = std::get<0>(vars);
  const auto& x2 = std::get<1>(vars);
  const auto& r = std::get<2>(vars);
  const real g = b / 4, h = a * a * b / 8;
  const real I = 2 * sqrt(2 * g) * pow(h, real(1.5)) / (3 * pi);
  const auto J = I + r / 4;
  const auto P = pow(3 * pi * g, real(1) / 3) * pow(J, real(1) / 3) * (1 - t);
  const auto Q = pow(9 * pi * pi / (8 * g), real(1) / 3) * pow(J, real(2) / 3) * (t * (2 - t));
  const auto xi = x1;
  const auto eta = x2 / 4;
  const auto phi = [](const auto& x) { return tan(x / 2) * exp(-4 * cos(x)); };
  const auto dphi = [](const auto& x) { return (1 / (2 * cos(x / 2) * cos(x / 2)) + 4 * sin(x) * tan(x / 2)) * exp(-4 * cos(x)); };
  const auto target = exp(4 * Q) * phi(xi);
  auto q = exp(4 * Q) * xi;
  for (int it = 0; it < 5; ++it) q = q - (phi(q) - target) / dphi(q);
  const auto dfdq = exp(-4 * Q) * dphi(q) / dphi(xi);
  const auto dfdz = -4 * phi(xi) / dphi(xi);
  const auto p = eta * dfdq;
  const auto pz = P + eta * dfdz;
  const auto H = 2 * p * p + 4 * sin(q) * p * pz + (1 + 4 * sin(q) * sin(q)) * pz * pz / 2 + 1 / (8 * cos(q) * cos(q)) + g * (Q + cos(q));
  const auto K = 4 * H;
  reference_hamiltonian out;
  const real fact[] = {1, 1, 2, 6, 24};
  for (int w = 0; w <= 4; ++w)
    for (int k = 0; 2 * k <= w; ++k)
      for (int i = w - 2 * k; i >= 0; --i) {
        const int j = w - 2 * k - i;
        out.monomials.push_back({i, j, k});
        out.coefficients.push_back(K.derivative(i, j, k) / (fact[i] * fact[j] * fact[k]));
      }
  return out;
}

template <class I>
I from_decimal(const std::string& s) { return parse_interval<I>(s); }

void to_mpfr(mp& out, const real& x) { mpfr_set_str(out.v, x.str(55, std::ios_base::scientific).c_str(), 10, MPFR_RNDN); }

}  // namespace

// Products of jets with integer coefficients against a brute-force truncated product in integers.
BOOST_AUTO_TEST_CASE(jet_product_matches_integer_polynomial_product) {
  std::mt19937_64 rng(testing_support::test_seed());
  std::uniform_int_distribution<int> coef(-50, 50);
  using J = jet<idouble>;
  for (int trial = 0; trial < 50; ++trial) {
    J x(hamiltonian_space()), y(hamiltonian_space());
    std::vector<long long> xs(hamiltonian_space().size()), ys(hamiltonian_space().size());
    for (int m = 0; m < hamiltonian_space().size(); ++m) {
      xs[m] = coef(rng);
      ys[m] = coef(rng);
      x[m] = idouble(static_cast<double>(xs[m]));
      y[m] = idouble(static_cast<double>(ys[m]));
    }
    const J z = x * y;
    std::vector<long long> expect(hamiltonian_space().size(), 0);
    const jet_space& S = hamiltonian_space();
    for (int p = 0; p < hamiltonian_space().size(); ++p)
      for (int q = 0; q < hamiltonian_space().size(); ++q) {
        const int m = S.index({S.exponent(p, 0) + S.exponent(q, 0), S.exponent(p, 1) + S.exponent(q, 1), S.exponent(p, 2) + S.exponent(q, 2)});
        if (m >= 0) expect[m] += xs[p] * ys[q];
      }
    for (int m = 0; m < hamiltonian_space().size(); ++m) {
      BOOST_TEST(z[m].lower() == static_cast<double>(expect[m]));
      BOOST_TEST(z[m].upper() == static_cast<double>(expect[m]));
    }
  }
}

// Identities of the elementary functions, coefficient by coefficient, on random jets, both arithmetics.
template <class I>
void check_identities(std::mt19937_64& rng, double tol) {
  using J = jet<I>;
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 30; ++trial) {
    J x(hamiltonian_space());
    x[0] = from_decimal<I>(testing_support::random_decimal(rng, 0.3, 2.0));
    for (int m = 1; m < hamiltonian_space().size(); ++m) x[m] = from_decimal<I>(testing_support::random_decimal(rng, -1, 1));
    const J h = x.nilpotent_part();
    const J one(I(1));
    const auto all_zero = [&](const J& d, const char* what) {
      for (int m = 0; m < hamiltonian_space().size(); ++m) {
        mp zero(64);
        mpfr_set_zero(zero.v, 1);
        BOOST_TEST(contains(d[m], zero.v, tol), what << ": coefficient " << m);
        BOOST_TEST(radius_upper(d[m]) < tol * 1e6, what << ": too wide");
      }
    };
    all_zero(exp(x) * exp(-x) - one, "exp(x) exp(-x) = 1");
    all_zero(sin(x) * sin(x) + cos(x) * cos(x) - one, "sin^2 + cos^2 = 1");
    all_zero(sin(x * I(2)) - sin(x) * cos(x) * I(2), "sin 2x = 2 sin x cos x");
    all_zero(reciprocal(x) * x - one, "x (1/x) = 1");
    const J c = rational_power(x, 1, 3);
    all_zero(c * c * c - x, "(x^(1/3))^3 = x");
    all_zero(rational_power(x, 2, 3) - c * c, "x^(2/3) = (x^(1/3))^2");
    all_zero(sinc_nilpotent(h) * h - sin(h), "sinc(h) h = sin h");
    all_zero(half_tan_over_x_nilpotent(h) * h * cos(h / I(2)) - sin(h / I(2)), "tan(h/2) = (tan(h/2)/h) h");
    // a mutated identity must fail: x^(1/3) cubed is not x + 1e-6 x1^2
    J wrong = x;
    wrong[hamiltonian_space().index({2, 0, 0})] = wrong[hamiltonian_space().index({2, 0, 0})] + I(1e-6);
    const J d = c * c * c - wrong;
    mp zero(64);
    mpfr_set_zero(zero.v, 1);
    BOOST_TEST(!contains(d[hamiltonian_space().index({2, 0, 0})], zero.v, tol));
  }
}

BOOST_AUTO_TEST_CASE(jet_elementary_function_identities) {
  std::mt19937_64 rng(testing_support::test_seed() + 1);
  check_identities<idouble>(rng, 1e-12);
  precision_guard g(160);
  check_identities<imp>(rng, 1e-40);
}

BOOST_AUTO_TEST_CASE(jet_rejects_singular_arguments) {
  using J = jet<idouble>;
  BOOST_CHECK_THROW(reciprocal(J::variable(hamiltonian_space(), 0)), std::domain_error);
  BOOST_CHECK_THROW(rational_power(J(idouble(-1)) + J::variable(hamiltonian_space(), 0), 1, 3), std::domain_error);
  BOOST_CHECK_THROW(sinc_nilpotent(J(idouble(1))), std::domain_error);
  BOOST_CHECK_THROW(J(idouble(1)).coefficient({5, 0, 0}), std::out_of_range);
}

// The derived K against the independent autodiff reference at random (a, b, t), both arithmetics.
template <class I>
void compare_with_reference(std::mt19937_64& rng, int points, double rel) {
  for (int n = 0; n < points; ++n) {
    const std::string as = testing_support::random_decimal(rng, 0.3, 4.6), bs = testing_support::random_decimal(rng, 0.05, 1.5),
                      ts = testing_support::random_decimal(rng, 0.0, 1.99);
    const jet<I> K = derived_hamiltonian(from_decimal<I>(as), from_decimal<I>(bs), from_decimal<I>(ts));
    const reference_hamiltonian ref = reference_K(real(as), real(bs), real(ts));
    for (size_t m = 0; m < ref.monomials.size(); ++m) {
      const auto& e = ref.monomials[m];
      mp r(256);
      to_mpfr(r, ref.coefficients[m]);
      BOOST_TEST(contains(K.coefficient({e[0], e[1], e[2]}), r.v, rel),
                 "a = " << as << " b = " << bs << " t = " << ts << " x1^" << e[0] << " x2^" << e[1] << " r^" << e[2]);
    }
  }
}

BOOST_AUTO_TEST_CASE(derived_hamiltonian_matches_independent_autodiff_reference) {
  std::mt19937_64 rng(testing_support::test_seed() + 2);
  compare_with_reference<idouble>(rng, 12, 1e-9);
  precision_guard g(200);
  compare_with_reference<imp>(rng, 12, 1e-35);
}

// The printed (4.5)-(4.7) lie in the derived enclosures; a mutated h40 (51 -> 50) does not.
BOOST_AUTO_TEST_CASE(printed_coefficients_inside_derived_and_mutation_detected) {
  precision_guard g(128);
  using I = imp;
  std::mt19937_64 rng(testing_support::test_seed() + 3);
  for (int n = 0; n < 10; ++n) {
    const I a = from_decimal<I>(testing_support::random_decimal(rng, 0.3, 4.6)), b = from_decimal<I>(testing_support::random_decimal(rng, 0.05, 1.5)),
            t = from_decimal<I>(testing_support::random_decimal(rng, 0.05, 1.95));
    const jet<I> K = derived_hamiltonian(a, b, t);
    model_params<I> p;
    p.a = a; p.b = b; p.lambda = I(0); p.kappa = I(1);
    p.finish();
    const flight_functions<I> ff = flight(p, t * constant_pi<I>());
    const hamiltonian_coefficients<I> h = hamiltonian(p, ff);
    const auto agree = [](const I& x, const I& y) { return !(x.upper() < y.lower() || y.upper() < x.lower()); };
    BOOST_TEST(agree(K.coefficient({4, 0, 0}), h.h40));
    BOOST_TEST(agree(K.coefficient({2, 2, 0}), h.h22));
    BOOST_TEST(agree(K.coefficient({2, 0, 1}), h.h20));
    BOOST_TEST(agree(K.coefficient({0, 2, 1}), h.h02));
    BOOST_TEST(agree(K.coefficient({0, 0, 2}), p.c20));
    const I f1sq = ff.f1 * ff.f1;
    const I mutated = ff.f3 * ((I(50) - ff.f3 * I(42)) + f1sq * p.a2b2 * (I(50) - ff.f3 * I(54)) - (I(50) - ff.f3 * I(50)) * p.b) / I(24);
    BOOST_TEST(!agree(K.coefficient({4, 0, 0}), mutated));
  }
}

BOOST_AUTO_TEST_CASE(check_derivation_verdicts) {
  derivation_options o;
  o.points = {{"1.2", "1.2"}, {"2.9", "0.62"}, {"4.5", "0.42"}, {"1.5", "10"}};  // the last is outside every stability region
  o.v_samples = 6;
  o.precision_bits = 96;
  o.tolerance = 1e-20;
  const derivation_result r = check_derivation(o);
  int series_disagree = 0;
  for (const auto& c : r.checks) {
    BOOST_TEST(c.samples > 0, c.name);
    if (c.group == derivation_group::series_3_4) {
      if (c.verdict == check_outcome::disagrees) ++series_disagree;
    } else {
      BOOST_TEST((c.verdict == check_outcome::agrees), c.name << ": " << check_outcome_text(c.verdict) << " " << c.max_discrepancy);
    }
  }
  BOOST_TEST(series_disagree == 2);  // (3.4) line 1 (exp(8 zeta)) and line 2 (a series in q, not xi)
  BOOST_TEST(r.skipped.size() == 1u);
  // a tolerance below what 96 bits resolve leaves checks undecided, never agreeing
  o.tolerance = 1e-40;
  BOOST_TEST(check_derivation(o).undecided > 0);
  // in double intervals the same checks agree to 1e-9
  o.precision_bits = 53;
  o.tolerance = 1e-9;
  const derivation_result d = check_derivation(o);
  BOOST_TEST(d.disagrees == 2);
  BOOST_TEST(d.undecided == 0);
  o.points = {{"0", "1"}};
  BOOST_CHECK_THROW(check_derivation(o), std::invalid_argument);
  o.points = {{"x", "1"}};
  BOOST_CHECK_THROW(check_derivation(o), std::invalid_argument);
}
