// The dashed curves delta = 0 decided beyond fourth order: linear models (enclosures at exact points
// against 200-bit values, derivatives, refusals), the twist coefficients over boxes against point
// values, the criteria of the special points on synthetic maps with known normal forms (each outcome,
// a mutated sixth-order term, invariance under symplectic changes), the special points of region 1
// against the paper route, and the command line.
#define BOOST_TEST_MODULE dashed
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <functional>

#include "autodiff/dual.hpp"
#include "autodiff/linear_model.hpp"
#include "dashed/dashed.hpp"
#include "map/twist.hpp"
#include "model/delta_slope.hpp"
#include "model/first_approximation.hpp"
#include "json/json.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::overlap;
using LM = linear_model<idouble, 2>;
using C = cinterval<idouble>;

namespace diskcert {
inline std::ostream& operator<<(std::ostream& o, box_outcome x) { return o << box_outcome_text(x); }
inline std::ostream& operator<<(std::ostream& o, special_kind x) { return o << special_kind_text(x); }
}  // namespace diskcert

namespace {

// f(a, b) = sqrt(a b) sin(a / b) / (1 + exp(a - b)) + asin(a b / 4) + log(a) cos(b)^2, written once for any
// number type (the model, MPFR intervals).
template <class T>
T composite(const T& a, const T& b) {
  return sqrt(a * b) * sin(a / b) / (T(1) + exp(a - b)) + asin(a * b / T(4)) + log(a) * square(cos(b));
}

// The model at the exact point t (t_i multiples of 1/4, the radius a power of 2: the point is exact).
idouble at(const LM& v, double ta, double tb) { return v.c + v.g[0] * idouble(ta) + v.g[1] * idouble(tb) + v.e; }

}  // namespace

// Every model encloses the function at every point of its box: checked at 25 exact points against
// 200-bit values, for boxes of radius 2^-4 .. 2^-14; the range shrinks linearly with the radius.
BOOST_AUTO_TEST_CASE(linear_models_enclose_a_composite_function) {
  const double am = 1.25, bm = 0.875;
  double previous_width = 0;
  for (int k = 4; k <= 14; k += 2) {
    const double r = std::ldexp(1.0, -k);
    const LM a = LM::parameter(idouble(am), idouble(r), 0), b = LM::parameter(idouble(bm), idouble(r), 1);
    const LM f = composite(a, b);
    for (double ta : {-1.0, -0.5, 0.0, 0.75, 1.0})
      for (double tb : {-1.0, -0.25, 0.0, 0.5, 1.0}) {
        precision_guard g(200);
        const imp exact = composite(imp(am + ta * r), imp(bm + tb * r));
        BOOST_TEST(overlap(at(f, ta, tb), exact), "r = 2^-" << k << " at t = (" << ta << ", " << tb << ")");
        BOOST_TEST(overlap(f.range(), exact));
      }
    const double width = f.range().upper() - f.range().lower();
    if (previous_width > 0) BOOST_TEST(width < 0.3 * previous_width, "the width falls like the radius: " << width << " after " << previous_width);
    previous_width = width;
  }
}

// A dual number over models: the derivative's range over the box holds the exact derivative at every point.
BOOST_AUTO_TEST_CASE(dual_models_enclose_the_derivative_over_the_box) {
  const double am = 1.25, bm = 0.875, r = 1.0 / 64;
  const LM a = LM::parameter(idouble(am), idouble(r), 0), b = LM::parameter(idouble(bm), idouble(r), 1);
  // f = sin(a b) / sqrt(a): f_a = b cos(ab) / sqrt(a) - sin(ab) / (2 a^(3/2))
  const dual<LM> f = sin(dual<LM>(a, LM(1)) * dual<LM>(b, LM(0))) / sqrt(dual<LM>(a, LM(1)));
  for (double ta : {-1.0, 0.0, 1.0})
    for (double tb : {-1.0, 0.5, 1.0}) {
      precision_guard g(200);
      const imp x(am + ta * r), y(bm + tb * r);
      const imp fa = y * cos(x * y) / sqrt(x) - sin(x * y) / (imp(2) * x * sqrt(x));
      BOOST_TEST(overlap(f.d.range(), fa));
      BOOST_TEST(overlap(at(f.v, ta, tb), sin(x * y) / sqrt(x)));
    }
}

BOOST_AUTO_TEST_CASE(linear_models_refuse_outside_their_domain) {
  const LM a = LM::parameter(idouble(0.01), idouble(0.02), 0);  // [-0.01, 0.03]
  BOOST_CHECK_THROW(sqrt(a), std::domain_error);
  BOOST_CHECK_THROW(log(a), std::domain_error);
  BOOST_CHECK_THROW(LM(1) / a, std::domain_error);
  BOOST_CHECK_THROW(asin(a + LM(0.98)), std::domain_error);
  BOOST_CHECK_NO_THROW(sqrt(a + LM(0.02)));
}

// On the disk map: the models of A, beta1, beta2 over a box of the dashed curve of region 1 hold the
// point values at its corners and centre, and are far narrower than plain intervals over the same box.
BOOST_AUTO_TEST_CASE(twist_coefficients_over_a_box) {
  const double am = 0.8, bm = 1.005655, r = 1.0 / 4096;
  const LM a = LM::parameter(idouble(am), idouble(r), 0), b = LM::parameter(idouble(bm), idouble(r), 1);
  const twist_values<LM> v = twist_at(a, b, twist_level::beta2, 0);
  for (double ta : {-1.0, 0.0, 1.0})
    for (double tb : {-1.0, 0.0, 1.0}) {
      const twist_values<idouble> p = twist_at(idouble(am + ta * r), idouble(bm + tb * r), twist_level::beta2, 0);
      BOOST_TEST(overlap(at(v.A, ta, tb), p.A));
      BOOST_TEST(overlap(at(v.beta1, ta, tb), p.beta1));
      BOOST_TEST(overlap(at(*v.beta2, ta, tb), *p.beta2));
      // the paper's A (5.3), an independent formula
      BOOST_TEST(overlap(at(v.A, ta, tb), monodromy_half_trace(idouble(am + ta * r), idouble(bm + tb * r))));
    }
  const idouble plain = *twist_at(idouble(am - r, am + r), idouble(bm - r, bm + r), twist_level::beta2, 0).beta2;
  const double model_width = v.beta2->upper() - v.beta2->lower();
  BOOST_TEST(model_width < 0.05 * std::fabs(median(v.beta2->range())));
  BOOST_TEST(model_width * 10 < plain.upper() - plain.lower(), "model " << model_width << ", plain " << plain.upper() - plain.lower());
}

namespace {

// P = R o exp(X_H) in the coordinate w, R the rotation by mu, H = sum of the given (a, b, h_ab)
// (with their conjugates), degree 7 (H to degree 8).
detail::cjet<idouble> synthetic_map(const C& mu, const std::vector<std::tuple<int, int, C>>& terms) {
  const jet_space& S = jet_space::get({1, 1}, 7);
  const jet_space& SH = jet_space::get({1, 1}, 8);
  detail::cjet<idouble> H(SH);
  for (const auto& [p, q, h] : terms) {
    H[SH.index({p, q})] = h;
    H[SH.index({q, p})] = conj(h);
  }
  return detail::lie_exp(H, S) * mu;
}

// The 1:6 (or 1:3) test of a synthetic map with beta1 = 0, beta2 and g60 given.
stability six_verdict(const C& mu, int order, double beta2, double g60, idouble* value = nullptr, bool conjugated = false) {
  detail::cjet<idouble> P = synthetic_map(mu, {{3, 3, C(idouble(beta2))}, {6, 0, C(idouble(g60), idouble(0.5 * g60))}});
  if (conjugated) {  // a symplectic change of coordinates: non-resonant generators of degrees 4 and 6
    const jet_space& SH = jet_space::get({1, 1}, 8);
    detail::cjet<idouble> chi(SH);
    chi[SH.index({3, 1})] = C(idouble(0.4), idouble(0.3));
    chi[SH.index({1, 3})] = conj(chi[SH.index({3, 1})]);
    chi[SH.index({4, 2})] = C(idouble(-0.2), idouble(0.1));
    chi[SH.index({2, 4})] = conj(chi[SH.index({4, 2})]);
    P = conjugate_by_flow(P, chi);
  }
  const lie_normal_form<idouble> nf = lie_normalise_w(P, mu, order, 5);
  const twist_values<idouble> v = twist_of(nf, idouble(0), twist_level::beta2, order);
  const idouble x = resonance_six_value(*v.beta2, modulus(v.g60));
  if (value) *value = x;
  return verdict_of_sign(x);
}

}  // namespace

// The special points' criteria decide synthetic maps whose normal forms are built to give each outcome.
BOOST_AUTO_TEST_CASE(the_criteria_on_synthetic_maps) {
  const C sixth(idouble(0.5), sqrt(idouble(3)) / idouble(2));    // e^(i pi/3): 1:6
  const C third(idouble(-0.5), sqrt(idouble(3)) / idouble(2));   // e^(2 i pi/3): 1:3
  // |g60| = sqrt(1.25) 0.1 = 0.1118: |beta2| = 0.3 > 0.2236 stable, 0.2 < 0.2236 unstable
  BOOST_TEST(six_verdict(sixth, 6, 0.3, 0.1) == stability::stable);
  BOOST_TEST(six_verdict(sixth, 6, -0.3, 0.1) == stability::stable);
  BOOST_TEST(six_verdict(sixth, 6, 0.2, 0.1) == stability::unstable);
  BOOST_TEST(six_verdict(third, 3, 0.3, 0.1) == stability::stable);
  BOOST_TEST(six_verdict(third, 3, -0.2, 0.1) == stability::unstable);
  // a mutated sixth-order term flips the verdict; at the degenerate balance it is undecided
  BOOST_TEST(six_verdict(sixth, 6, 0.3, 0.16) == stability::unstable);
  BOOST_TEST(six_verdict(sixth, 6, 0.3, 0.3 / (2 * std::sqrt(1.25))) == stability::undecided);
  // the value is an invariant: unchanged by a symplectic change of coordinates
  idouble plain, changed;
  six_verdict(sixth, 6, 0.3, 0.1, &plain);
  BOOST_TEST(six_verdict(sixth, 6, 0.3, 0.1, &changed, true) == stability::stable);
  BOOST_TEST(overlap(plain, changed));
  BOOST_TEST(overlap(plain, idouble(0.3) - idouble(0.2) * sqrt(idouble(1.25))));
  // beta3 where beta1 = beta2 = 0, non-resonant (mu = e^(0.9 i))
  const C mu(cos(idouble(0.9)), sin(idouble(0.9)));
  for (double b3 : {0.2, -0.2, 0.0}) {
    const lie_normal_form<idouble> nf = lie_normalise_w(synthetic_map(mu, {{4, 4, C(idouble(b3))}, {5, 3, C(idouble(0.1))}}), mu, 0, 7);
    const twist_values<idouble> v = twist_of(nf, idouble(0), twist_level::beta3, 0);
    BOOST_TEST(overlap(*v.beta3, idouble(b3)));
    BOOST_TEST((beta3_verdict(*v.beta3) == stability::stable) == (b3 != 0));
  }
  // at a crossing: |beta1| - 2|g40| < 0 unstable
  BOOST_TEST(crossing_verdict(crossing_value(idouble(0), idouble(0.25))) == stability::unstable);
  BOOST_TEST(crossing_verdict(crossing_value(idouble(-1e-3, 1e-3), idouble(0.25))) == stability::unstable);
  BOOST_TEST(crossing_verdict(crossing_value(idouble(0.6), idouble(0.25))) == stability::undecided);
}

namespace {
curve_box around(double a, double b, double s) { return {a - s, a + s, b - s, b + s}; }

// The paper route over the box: A (5.3) and delta (6.8) with their mean value forms.
std::pair<idouble, idouble> paper_over(const curve_box& X) {
  const idouble a(X.a_lo, X.a_hi), b(X.b_lo, X.b_hi);
  return {monodromy_half_trace(a, b), delta_on_box(a, b).value};
}
}  // namespace

// The special points of region 1, each located by the map route from a rough start, lie where the paper
// route (an independent chain of formulas) puts them: A = 0, 1/2, -1/2 and delta = 0 over the box; the
// crossing also inside certify's bracket on the resonance curve.  A box beside the point is refused.
BOOST_AUTO_TEST_CASE(the_special_points_of_region_1) {
  const struct {
    special_kind kind;
    double a, b, A;
    stability verdict;
  } cases[] = {{special_kind::resonance_1_6, 1.06, 1.131, 0.5, stability::stable},
               {special_kind::crossing, 1.291, 1.2367, 0.0, stability::unstable},
               {special_kind::resonance_1_3, 1.442, 1.2733, -0.5, stability::stable}};
  for (const auto& c : cases) {
    const special_point p = locate_special_point(c.kind, c.a, c.b);
    BOOST_TEST_REQUIRE(p.located, special_kind_text(c.kind) << ": " << p.note);
    BOOST_TEST(p.verdict == c.verdict, special_kind_text(c.kind));
    const auto [A, delta] = paper_over(p.box);
    BOOST_TEST(overlap(A, idouble(c.A)), special_kind_text(c.kind));
    BOOST_TEST(overlap(delta, idouble(0)), special_kind_text(c.kind));
    // existence is not claimed for a box beside it
    const double w = p.box.a_hi - p.box.a_lo;
    const special_point q = prove_special_point(c.kind, {p.box.a_lo + 3 * w, p.box.a_hi + 3 * w, p.box.b_lo, p.box.b_hi});
    BOOST_TEST(!q.located, special_kind_text(c.kind));
    // a box of the curve that holds the point is not decided as an ordinary box (A may be 0 or +-1/2 on it)
    const dashed_box t = test_dashed_box(p.box);
    BOOST_TEST(t.outcome == box_outcome::undecided, special_kind_text(c.kind));
    BOOST_TEST((t.reason == undecided_reason::resonance), special_kind_text(c.kind));
  }
  const certify_result cert = testing_support::certify_region_1();
  const special_point crossing = locate_special_point(special_kind::crossing, 1.291, 1.2367);
  bool inside = false;
  for (const auto& root : cert.roots)
    if (root.kind == curve_fn::delta)
      inside = overlap(idouble(crossing.box.b_lo, crossing.box.b_hi), idouble(mpfr_get_d(root.lo.get(), MPFR_RNDD), mpfr_get_d(root.hi.get(), MPFR_RNDU)));
  BOOST_TEST(inside);
  // the zero of beta2 near the crossing: beta3 decides it, and beta2 changes sign across it
  const special_point z = locate_special_point(special_kind::beta2_zero, 1.288, 1.2357);
  BOOST_TEST_REQUIRE(z.located, z.note);
  BOOST_TEST(z.verdict == stability::stable);
  BOOST_TEST(z.order == 8);
  BOOST_TEST(((z.psi_left.lower() > 0 && z.psi_right.upper() < 0) || (z.psi_left.upper() < 0 && z.psi_right.lower() > 0)));
  BOOST_TEST(overlap(paper_over(z.box).second, idouble(0)));
}

// A box of the curve: its tested part holds the curve's points (found by bisection on point values of
// beta1 along verticals of the box), and it is decided stable there.
BOOST_AUTO_TEST_CASE(a_box_of_the_curve_is_narrowed_and_decided) {
  const curve_box x{0.795, 0.7975, 0.995, 1.015};
  const dashed_box t = test_dashed_box(x);
  BOOST_TEST(t.outcome == box_outcome::stable, t.note);
  BOOST_TEST(t.tested.b_hi - t.tested.b_lo < 0.5 * (x.b_hi - x.b_lo));
  for (double a : {0.795, 0.796, 0.797, 0.7975}) {
    double lo = x.b_lo, hi = x.b_hi;
    const auto beta1 = [&](double b) { return median(twist_at(idouble(a), idouble(b), twist_level::beta1, 4).beta1); };
    const double s = beta1(lo);
    BOOST_TEST_REQUIRE(s * beta1(hi) < 0);
    for (int k = 0; k < 50; ++k) {
      const double m = (lo + hi) / 2;
      (beta1(m) * s > 0 ? lo : hi) = m;
    }
    BOOST_TEST(t.tested.b_lo <= lo);
    BOOST_TEST(hi <= t.tested.b_hi);
  }
  // a box away from the curve is empty
  BOOST_TEST(test_dashed_box({0.795, 0.7975, 0.90, 0.91}).outcome == box_outcome::empty);
}

BOOST_AUTO_TEST_CASE(the_command_refuses_bad_input) {
  BOOST_TEST(testing_support::run({"dashed"}).code == 2);
  BOOST_TEST(testing_support::run({"dashed", "--region", "0"}).code == 2);
  BOOST_TEST(testing_support::run({"dashed", "--region", "1", "--format", "csv"}).code == 2);
  BOOST_TEST(testing_support::run({"dashed", "--region", "1", "--max-depth", "99"}).code == 2);
  BOOST_TEST(testing_support::run({"dashed", "--region", "1", "--cells", "2"}).code == 2);
}

BOOST_AUTO_TEST_CASE(the_verdict_along_the_curve_needs_every_part) {
  BOOST_TEST(along_curve_verdict(10, 0, 0, true) == stability::stable);
  BOOST_TEST(along_curve_verdict(0, 0, 0, true) == stability::undecided);   // no chain: nothing covered
  BOOST_TEST(along_curve_verdict(10, 1, 0, true) == stability::undecided);  // a gap in the chain
  BOOST_TEST(along_curve_verdict(10, 0, 1, true) == stability::undecided);  // an undecided leaf
  BOOST_TEST(along_curve_verdict(10, 0, 0, false) == stability::undecided); // a special point not located
}
