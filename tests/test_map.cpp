// The second route: the exact impact map, its jets and its normal form, against the paper's
// formulas, synthetic maps with known normal forms, and the paper route at random points.
#define BOOST_TEST_MODULE map_route
#include <boost/test/unit_test.hpp>

#include <random>

#include "certify/certify.hpp"
#include "model/curve_functions.hpp"
#include "interval/decimal.hpp"
#include "map/impact_map.hpp"
#include "map/map_normal_form.hpp"
#include "map/map_route.hpp"
#include "verify/map_witness.hpp"
#include "model/first_approximation.hpp"
#include "model/resonance.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::overlap;

namespace {

template <class I>
I dec(const std::string& s) { return parse_interval<I>(s); }

// A random point of region l (0.05 .. 0.95 of its strip, b below the border), as decimal texts.
struct sample_point { std::string a, b; int l; };
sample_point random_point(std::mt19937_64& rng, int l) {
  std::uniform_real_distribution<double> u(0.05, 0.95), v(0.02, 0.97);
  const double pi = 3.14159265358979;
  const double a = (l - 1 + u(rng)) * pi / 2;
  const double border = (l % 2 == 1) ? std::tan(a) / a : -1 / (std::tan(a) * a);
  const double b = v(rng) * std::min(border, 20.0);
  char as[40], bs[40];
  std::snprintf(as, sizeof as, "%.10g", a);
  std::snprintf(bs, sizeof bs, "%.10g", b);
  return {as, bs, l};
}

// The monodromy of the map against (5.2) and (5.3) at v = 2 pi, where f1 = -1, f2 = 0, f3 = 1:
// DP = diag(1, 1/4) X(2 pi) diag(1, 4), since x1 = q, x2 = 4p at v = 0.
template <class I>
void check_monodromy(const I& a, const I& b, const std::string& where) {
  const impact_map_jets<I> P = impact_map(a, b, 3);
  const I m11 = P.q1.coefficient({1, 0}), m12 = P.q1.coefficient({0, 1}), m21 = P.p1.coefficient({1, 0}), m22 = P.p1.coefficient({0, 1});
  const I s = sin(I(2) * a), c = cos(I(2) * a), ab = a * b;
  BOOST_TEST(overlap(m11 + m22, I(2) * monodromy_half_trace(a, b)), where << ": trace is 2A (5.3)");
  BOOST_TEST(boost::numeric::zero_in(m11 * m22 - m12 * m21 - I(1)), where << ": det is 1");
  BOOST_TEST(overlap(m11, c + ab * s), where << ": x11(2 pi)");
  BOOST_TEST(overlap(m12, I(4) * s), where << ": 4 x12(2 pi)");
  BOOST_TEST(overlap(m21, (I(2) * ab * c - (I(1) - ab * ab) * s) / I(4)), where << ": x21(2 pi) / 4");
  BOOST_TEST(overlap(m22, c + ab * s), where << ": x22(2 pi)");
  BOOST_TEST(radius_upper(m21) < 1e-6 * std::max(1.0, magnitude_upper(m21)), where << ": too wide");
}

}  // namespace

BOOST_AUTO_TEST_CASE(monodromy_of_the_map_is_the_papers) {
  std::mt19937_64 rng(testing_support::test_seed() + 31);
  for (int l = 1; l <= 5; ++l)
    for (int k = 0; k < 20; ++k) {
      const sample_point s = random_point(rng, l);
      check_monodromy(dec<idouble>(s.a), dec<idouble>(s.b), "a = " + s.a + " b = " + s.b);
    }
  precision_guard g(128);
  const sample_point s = random_point(rng, 2);
  check_monodromy(dec<imp>(s.a), dec<imp>(s.b), "128 bits, a = " + s.a + " b = " + s.b);
}

// The map is odd: (q, p) -> (-q, -p) is a symmetry of (1.6) and (1.7), so every even-degree
// coefficient of P is 0 and its enclosure must contain 0 (and be narrow).
BOOST_AUTO_TEST_CASE(the_map_is_odd) {
  const impact_map_jets<idouble> P = impact_map(dec<idouble>("1.1"), dec<idouble>("0.7"), 7, static_cast<const idouble*>(nullptr), false);
  const jet_space& S = *P.q1.space();
  int even = 0;
  for (int m = 0; m < S.size(); ++m)
    if (S.weight(m) % 2 == 0) {
      ++even;
      for (const jet<idouble>* f : {&P.q1, &P.p1}) {
        BOOST_TEST(boost::numeric::zero_in((*f)[m]), "monomial " << m << " of weight " << S.weight(m));
        BOOST_TEST(radius_upper((*f)[m]) < 1e-6);
      }
    } else {
      BOOST_TEST(!boost::numeric::zero_in(P.q1[m] * P.q1[m] + P.p1[m] * P.p1[m]), "odd monomial " << m << " vanishes in both components");
    }
  BOOST_TEST(even == 1 + 3 + 5 + 7);
  BOOST_TEST(P.newton_steps == 3);  // 2^3 > 7
}

// Area preservation of the whole jet: det DP(q0, p0) = 1 as a polynomial up to degree D - 2 (its
// coefficients of degree <= D - 2 are exact), at degree 9 in both arithmetics.
template <class I>
void check_area_preserving(const I& a, const I& b, double tol) {
  const impact_map_jets<I> P = impact_map(a, b, 9, static_cast<const I*>(nullptr), false);
  const jet<I> det = P.q1.partial(0) * P.p1.partial(1) - P.q1.partial(1) * P.p1.partial(0) - I(1);
  const jet_space& S = *det.space();
  // the scale of each coefficient: the same products of the coefficients' magnitudes
  const auto mag = [&](const jet<I>& f) { jet<I> r = f; for (int m = 0; m < S.size(); ++m) r[m] = I(magnitude_upper(f[m])); return r; };
  const jet<I> scale = mag(P.q1.partial(0)) * mag(P.p1.partial(1)) + mag(P.q1.partial(1)) * mag(P.p1.partial(0));
  int checked = 0;
  for (int m = 0; m < S.size(); ++m)
    if (S.weight(m) <= 7) {
      BOOST_TEST(boost::numeric::zero_in(det[m]), "det DP - 1, monomial " << m << " of degree " << S.weight(m));
      // even degrees carry the cancellation (odd ones are products with the even-degree coefficients, 0 up to rounding)
      if (S.weight(m) % 2 == 0) BOOST_TEST(radius_upper(det[m]) < tol * (1 + magnitude_upper(scale[m])));
      ++checked;
    }
  BOOST_TEST(checked == 36);
  // and a mutated coefficient of degree 5 breaks it
  jet<I> q = P.q1;
  q[S.index({5, 0})] = q[S.index({5, 0})] + I(1e-3);
  const jet<I> bad = q.partial(0) * P.p1.partial(1) - q.partial(1) * P.p1.partial(0) - I(1);
  BOOST_TEST((!boost::numeric::zero_in(bad[S.index({4, 0})]) || !boost::numeric::zero_in(bad[S.index({3, 1})])));
}

BOOST_AUTO_TEST_CASE(the_degree_9_map_preserves_area) {
  check_area_preserving(dec<idouble>("1.278"), dec<idouble>("1.18"), 1e-9);
  precision_guard g(160);
  check_area_preserving(dec<imp>("2.3"), dec<imp>("0.6"), 1e-30);
}

// Synthetic maps with known normal forms: F = R_theta o K, K(x, y) = (x, y - 4 c x^3) the exact
// time-one map of V = c x^4.  In the normal coordinate, e^(-i theta) F(w) = w + X_V(w), so
// c21 = 3 i c / 2 and |c03| = |c| / 2 with nothing to normalise.  Conjugated by a shear
// (x, y) -> (x, y + k x^2) (symplectic, creating degree-2 terms) and a linear map of determinant 1,
// the invariants must not change.
namespace {
template <class I>
std::pair<jet<I>, jet<I>> kicked_rotation(const I& cos_t, const I& sin_t, const I& c, int degree, bool conjugated) {
  const jet_space& S = map_space(degree);
  jet<I> x = jet<I>::variable(S, 0), y = jet<I>::variable(S, 1);
  const auto F = [&](const jet<I>& X, const jet<I>& Y) {
    const jet<I> Yk = Y - X * X * X * (I(4) * c);
    return std::make_pair(X * cos_t + Yk * sin_t, -(X * sin_t) + Yk * cos_t);
  };
  if (!conjugated) return F(x, y);
  // C = L o Sh: Sh(x, y) = (x, y + k x^2), L = [[2, 1], [1, 1]]; F' = C^-1 o F o C.
  const I k(0.75);
  const jet<I> sx = x, sy = y + x * x * k;
  const jet<I> cx = sx * I(2) + sy, cy = sx + sy;
  const auto Fc = F(cx, cy);
  const jet<I> lx = Fc.first - Fc.second, ly = -Fc.first + Fc.second * I(2);  // L^-1 = [[1, -1], [-1, 2]]
  return {lx, ly - lx * lx * k};
}
template <class I>
void check_known_normal_form(const I& cos_t, const I& sin_t, int resonance, bool conjugated) {
  const I c(0.3125);
  const auto F = kicked_rotation(cos_t, sin_t, c, 5, conjugated);
  const map_normal_form<I> nf = normalise_map(F.first, F.second, resonance);
  const cinterval<I>& c21 = nf.c(2, 1);
  BOOST_TEST(boost::numeric::zero_in(c21.re));
  BOOST_TEST(overlap(c21.im, I(3) * c / I(2)), "Im c21 = 3c/2, conjugated = " << conjugated);
  BOOST_TEST(!overlap(c21.im, I(3) * c / I(2) * I(1.001)));
  BOOST_TEST(radius_upper(c21.im) < 1e-9);
  if (resonance == 4) {
    const cinterval<I>& c03 = nf.c(0, 3);
    BOOST_TEST(overlap(sqrt(square(c03.re) + square(c03.im)), c / I(2)), "|c03| = |c|/2, conjugated = " << conjugated);
  } else {
    BOOST_CHECK_THROW(nf.c(0, 3), std::out_of_range);
  }
  BOOST_TEST(overlap(nf.A, cos_t));
}
}  // namespace

BOOST_AUTO_TEST_CASE(synthetic_maps_give_their_known_normal_forms) {
  for (bool conjugated : {false, true}) {
    const idouble ct(0.3), st = sqrt(idouble(1) - idouble(0.3) * idouble(0.3));
    check_known_normal_form(ct, st, 0, conjugated);
    check_known_normal_form(ct, -st, 0, conjugated);          // the other orientation
    check_known_normal_form(idouble(0), idouble(1), 4, conjugated);  // 1:4, theta = pi/2
    check_known_normal_form(idouble(0), idouble(-1), 4, conjugated);
  }
  precision_guard g(200);
  check_known_normal_form(imp(0), imp(1), 4, true);
  // a small divisor is refused, never divided through: theta = pi/2 without asking for 1:4
  const auto F = kicked_rotation(idouble(0), idouble(1), idouble(0.3125), 4, true);
  BOOST_CHECK_THROW(normalise_map(F.first, F.second, 0), small_divisor);
}

// The two routes at random points of regions 1-5, off and on the resonance curves.
namespace {
template <class I>
void compare_routes(const point_request& r, const std::string& where, int& compared) {
  evaluation<I> paper;
  try {
    paper = evaluate_request<I>(r);
  } catch (const std::exception&) {
    return;  // e.g. too close to a border to place
  }
  if (!paper.delta) return;
  const map_evaluation<I> m = evaluate_map_request<I>(r);
  BOOST_TEST_REQUIRE(m.ev.delta.has_value(), where << ": the map route gave no delta (" << m.ev.verdict_reason << ")");
  BOOST_TEST(overlap(*paper.A, *m.ev.A), where << ": A");
  BOOST_TEST(overlap(*paper.lambda, *m.ev.lambda), where << ": lambda");
  BOOST_TEST(overlap(*paper.delta, *m.ev.delta), where << ": delta " << mid_estimate(*paper.delta) << " vs " << mid_estimate(*m.ev.delta));
  if (paper.rho && m.ev.rho) BOOST_TEST(overlap(*paper.rho, *m.ev.rho), where << ": rho");
  if (r.region) BOOST_TEST(m.ev.rho.has_value());
  if (paper.verdict == stability::stable || paper.verdict == stability::unstable)
    if (m.ev.verdict == stability::stable || m.ev.verdict == stability::unstable) BOOST_TEST((paper.verdict == m.ev.verdict), where << ": verdicts");
  ++compared;
}
template <class I>
int compare_at_random_points(std::mt19937_64& rng, int per_region) {
  int compared = 0;
  for (int l = 1; l <= 5; ++l)
    for (int k = 0; k < per_region; ++k) {
      const sample_point s = random_point(rng, l);
      point_request off;
      off.a_text = s.a;
      off.b_text = s.b;
      compare_routes<I>(off, "a = " + s.a + " b = " + s.b, compared);
      point_request on;
      on.region = l;
      on.b_text = s.b;
      compare_routes<I>(on, "curve of region " + std::to_string(l) + " at b = " + s.b, compared);
    }
  return compared;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_routes_agree_in_double_intervals) {
  std::mt19937_64 rng(testing_support::test_seed() + 32);
  BOOST_TEST(compare_at_random_points<idouble>(rng, 110) >= 1000);
}

BOOST_AUTO_TEST_CASE(the_routes_agree_at_128_bits) {
  std::mt19937_64 rng(testing_support::test_seed() + 33);
  precision_guard g(128);
  BOOST_TEST(compare_at_random_points<imp>(rng, 21) >= 200);
}

// A deliberately wrong potential: with g 1% too large in the flight, the routes must disagree.
BOOST_AUTO_TEST_CASE(a_wrong_gravity_makes_the_routes_disagree) {
  const evaluation<idouble> paper = testing_support::paper_on_curve(1, "1.2");
  const idouble a = *paper.a, b = parse_interval<idouble>("1.2");
  const idouble wrong_g = b / idouble(4) * dec<idouble>("1.01");
  const impact_map_jets<idouble> P = impact_map(a, b, 3, &wrong_g);
  const map_normal_form<idouble> nf = normalise_map(P.q1, P.p1, 4);
  BOOST_TEST(!overlap(nf.c(2, 1).im / (idouble(8) * a), *paper.delta));
}

// certify --witness both: every zero's sign change proved by the map route too, at the same exact ends,
// its values overlapping the paper route's; a whole curve's delta = 0 crossing included.
BOOST_AUTO_TEST_CASE(certify_with_both_witnesses) {
  certify_options o;
  o.region = 1;
  o.range_lo = "1.1";
  o.range_hi = "1.3";
  o.width = 1e-20;
  o.witnesses = witness::both;
  o.published = read_published(default_published_path());
  const certify_result r = certify_region(o);
  BOOST_TEST_REQUIRE(r.roots.size() == 3u);  // left end, delta = 0, right end
  for (const auto& c : r.roots) {
    BOOST_TEST_REQUIRE(c.map.has_value());
    BOOST_TEST((c.exists && c.paper_sign_change && c.map->sign_change), curve_fn_name(c.kind) << ": " << c.map->note);
    precision_guard g(c.map->precision_bits);
    const imp paper_lo = curve_point(1, imp(c.lo)).g[static_cast<size_t>(c.kind)];
    BOOST_TEST(overlap(paper_lo, parse_interval<imp>("[" + c.map->g_at_lo_lo + "," + c.map->g_at_lo_hi + "]")));
  }
  // the map's witness fails where there is no zero: both ends on the same side of the left end
  const mp_real lo(1.15), hi(1.16);  // doubles: exact at 128 bits
  const route_witness w = map_witness(1, curve_fn::left, lo, hi, 128, 128);
  BOOST_TEST(!w.sign_change);
  BOOST_TEST(w.note == "no sign change");
  // nor where a sign is not certain: the end hi within 1e-29 of the left end, at a cap of 64 bits where
  // the enclosure of delta + rho there contains 0 (the other end's sign is certain)
  mp_real near_end(0.0);
  {
    precision_guard g(128);
    near_end = parse_interval<imp>("1.18187440408633227774952492695").lower();
  }
  const route_witness u = map_witness(1, curve_fn::left, lo, near_end, 64, 64);
  BOOST_TEST(!u.sign_change);
  BOOST_TEST(u.note == "a sign is not decided");
}

// The map's normal form starts only from a linear part that is certainly elliptic (|tr DF / 2| < 1)
// with a DF_12 of certain sign (the sense of the rotation): a trace that may reach 1, or a DF_12 that
// may be 0, is refused (domain_error naming what is not certified); a rotation by 60 degrees is taken.
BOOST_AUTO_TEST_CASE(map_normal_form_refuses_a_linear_part_not_certainly_elliptic) {
  using J = jet<idouble>;
  const jet_space& S = jet_space::get({1, 1}, 3);
  const auto refused = [&](const idouble& m11, const idouble& m12, const idouble& m21, const idouble& m22, const std::string& what) {
    const J X1 = J::variable(S, 0) * J(S, m11) + J::variable(S, 1) * J(S, m12);
    const J X2 = J::variable(S, 0) * J(S, m21) + J::variable(S, 1) * J(S, m22);
    map_normal_form<idouble> nf;
    try {
      detail::map_in_w(X1, X2, nf);
    } catch (const std::domain_error& e) {
      return std::string(e.what()).find(what) != std::string::npos;
    }
    return false;
  };
  // det = 1 in each case (so that the area test passes and the next one is reached)
  BOOST_TEST(refused(idouble(2), idouble(1), idouble(1), idouble(1), "not elliptic"));                      // A = 1.5
  BOOST_TEST(refused(idouble(1), idouble(1), idouble(0), idouble(1), "not elliptic"));                      // A = 1
  BOOST_TEST(refused(idouble(0.9, 1.1), idouble(1), idouble(-0.01, 0.01), idouble(1), "not elliptic"));  // A in [0.95, 1.05]
  BOOST_TEST(refused(idouble(0.5), idouble(-1.1, 1.1), idouble(1), idouble(0.5), "sign of DF_12"));
  const idouble c(0.5), s = sqrt(idouble(3)) / idouble(2);
  BOOST_TEST(!refused(c, -s, s, c, "not"));
  BOOST_TEST(!refused(c, -s, s, c, "sign"));
}

// Area: a linear part with det excluding 1 is refused, and so is a map whose Re c21 excludes 0 (a
// rotation by 60 degrees followed by the radial push w -> w (1 + k |w|^2), area-changing at third
// order only); an enclosure that contains the threshold (det or k in a box around 1 or 0) is taken.
BOOST_AUTO_TEST_CASE(map_normal_form_refuses_a_map_that_does_not_preserve_area) {
  using J = jet<idouble>;
  const jet_space& S = map_space(5);
  const J x = J::variable(S, 0), y = J::variable(S, 1);
  const idouble c(0.5), s = sqrt(idouble(3)) / idouble(2);
  const auto area_refused = [&](const idouble& stretch, const idouble& k) {
    const J r2 = x * x + y * y, X = x * (J(S, idouble(1)) + r2 * J(S, k)), Y = y * (J(S, idouble(1)) + r2 * J(S, k)) * J(S, stretch);
    try {
      normalise_map(X * c - Y * s, X * s + Y * c, 0);
    } catch (const std::domain_error& e) {
      return std::string(e.what()).find("does not preserve area") != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(area_refused(idouble(1.01), idouble(0)));              // det DF = 1.01
  BOOST_TEST(!area_refused(idouble(0.99, 1.01), idouble(0)));       // det DF may be 1
  BOOST_TEST(area_refused(idouble(1), idouble(0.25)));              // Re c21 = k != 0
  BOOST_TEST(area_refused(idouble(1), idouble(-0.25)));
  BOOST_TEST(!area_refused(idouble(1), idouble(-1e-3, 1e-3)));      // Re c21 may be 0
  BOOST_TEST(!area_refused(idouble(1), idouble(0)));
}

// Off the curve, the map route keeps the resonance n = 2l - 1 as a candidate wherever A may be 0, so
// that (6.9) is formed beside (6.8): at a thin box around a point of the resonance curve outside the
// instability section (A contains 0), the verdict is stable by both tests, with rho computed and
// n = 2l - 1; a normal form without the resonant term would divide by mu^4 - 1, which contains 0.
BOOST_AUTO_TEST_CASE(map_route_off_the_curve_keeps_the_resonance_where_A_may_vanish) {
  for (int l = 1; l <= 3; ++l) {
    const idouble b(0.3);
    const idouble a = resonance_abscissa<idouble>(l, b).a;
    const map_evaluation<idouble> m = evaluate_map<idouble>(a, b, l, false, 3);
    BOOST_TEST_REQUIRE(m.ev.A.has_value());
    BOOST_TEST_REQUIRE(boost::numeric::zero_in(*m.ev.A), "region " << l << ": A does not contain 0 on the box");
    BOOST_TEST(m.ev.rho.has_value(), "region " << l << ": (6.9) not formed (" << m.ev.verdict_reason << ")");
    BOOST_TEST((m.ev.n == 2 * l - 1), "region " << l);
    BOOST_TEST((m.ev.verdict == stability::stable), "region " << l << ": " << m.ev.verdict_reason);
  }
}

// The rotation sense of the map decides lambda's branch in its region (5.5): a point of region 2 (or
// 1) evaluated as a point of region 1 (or 2, 3) is refused, its rotation disagreeing with the region.
BOOST_AUTO_TEST_CASE(map_route_refuses_a_region_its_rotation_disagrees_with) {
  const idouble a1(1.0), b1(0.2), a2(2.0), b2(0.1);  // |A| < 1, off the resonance curves
  BOOST_TEST_REQUIRE((evaluate_map<idouble>(a1, b1, 1, false, 3).ev.lambda.has_value()));
  BOOST_TEST_REQUIRE((evaluate_map<idouble>(a2, b2, 2, false, 3).ev.lambda.has_value()));
  BOOST_CHECK_THROW(evaluate_map<idouble>(a2, b2, 1, false, 3), std::logic_error);
  BOOST_CHECK_THROW(evaluate_map<idouble>(a2, b2, 3, false, 3), std::logic_error);
  BOOST_CHECK_THROW(evaluate_map<idouble>(a1, b1, 2, false, 3), std::logic_error);
}
