// The symplectic (Lie-series) normal form: the map logarithm of a known flow, invariance of the
// normal form under symplectic conjugacy, agreement with the polynomial normal form at degree 3 and with
// the paper's delta and rho, and Delta6 under the free resonant generator.
#define BOOST_TEST_MODULE lie_normal_form
#include <boost/test/unit_test.hpp>

#include <filesystem>

#include "certify/certify.hpp"
#include "interval/decimal.hpp"
#include "map/impact_map.hpp"
#include "map/lie_normal_form.hpp"
#include "map/map_route.hpp"
#include "map/simulate.hpp"
#include "certify/claim_job.hpp"
#include "proof/claim.hpp"
#include "json/json.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::overlap;
using C = cinterval<idouble>;

namespace {

bool c_overlap(const C& x, const C& y) { return overlap(x.re, y.re) && overlap(x.im, y.im); }

// F = R_theta o K, K(x, y) = (x, y - V'(x)) with V = c x^4 + e x^6: K is exactly exp(X_V) (V depends on x
// only), and the map is odd.  Optionally conjugated by the odd symplectic C = L o Sh, Sh(x, y) =
// (x, y + k x^3), L = [[2, 1], [1, 1]].
std::pair<jet<idouble>, jet<idouble>> kicked(const idouble& ct, const idouble& st, int degree, bool conjugated) {
  const idouble c(0.3125), e(-0.21875);
  const jet_space& S = map_space(degree);
  const jet<idouble> x = jet<idouble>::variable(S, 0), y = jet<idouble>::variable(S, 1);
  const auto F = [&](const jet<idouble>& X, const jet<idouble>& Y) {
    const jet<idouble> X2 = X * X, Yk = Y - X2 * X * (idouble(4) * c) - X2 * X2 * X * (idouble(6) * e);
    return std::make_pair(X * ct + Yk * st, -(X * st) + Yk * ct);
  };
  if (!conjugated) return F(x, y);
  const idouble k(0.375);
  const jet<idouble> sx = x, sy = y + x * x * x * k;
  const auto Fc = F(sx * idouble(2) + sy, sx + sy);
  const jet<idouble> lx = Fc.first - Fc.second, ly = -Fc.first + Fc.second * idouble(2);
  return {lx, ly - lx * lx * lx * k};
}

}  // namespace

// The logarithm of mu^-1 F = K in the normal coordinate is V itself, to every degree of the jet.
BOOST_AUTO_TEST_CASE(the_map_logarithm_of_a_kick_is_its_potential) {
  const idouble ct(0.3), st = sqrt(idouble(1) - ct * ct);
  const auto F = kicked(ct, st, 7, false);
  map_normal_form<idouble> linear;
  const detail::cjet<idouble> P = detail::map_in_w(F.first, F.second, linear);
  const jet_space& SH = jet_space::get({1, 1}, 8);
  const detail::cjet<idouble> H = detail::map_log(P * conj(linear.mu), SH);
  // x in terms of w: x = (conj(u2) w - u2 conj(w)) / (2i) with u = (mu - cos, sin) / sin = (i, 1)
  const detail::cjet<idouble> w = detail::cjet<idouble>::variable(SH, 0), wb = detail::cjet<idouble>::variable(SH, 1);
  const detail::cjet<idouble> x = (w - wb) * C(idouble(0), idouble(-0.5));
  const detail::cjet<idouble> x2 = x * x, V = x2 * x2 * C(idouble(0.3125)) + x2 * x2 * x2 * C(idouble(-0.21875));
  for (int m = 0; m < SH.size(); ++m) BOOST_TEST(c_overlap(H[m], V[m]), "monomial " << SH.exponent(m, 0) << "," << SH.exponent(m, 1));
  BOOST_TEST(!c_overlap(H[SH.index({2, 2})], V[SH.index({2, 2})] * C(idouble(1.001))));
}

// Non-resonant Birkhoff normal forms are unique under symplectic conjugacy: h22 and h33 (and h44)
// unchanged by the shear and the linear map.  (A polynomial, non-symplectic normalisation would change h33.)
BOOST_AUTO_TEST_CASE(the_non_resonant_normal_form_is_invariant) {
  const idouble ct(0.3), st = sqrt(idouble(1) - ct * ct);
  const auto F = kicked(ct, st, 7, false), G = kicked(ct, st, 7, true);
  const lie_normal_form<idouble> a = lie_normalise_map(F.first, F.second, 0), b = lie_normalise_map(G.first, G.second, 0);
  for (int k = 2; k <= 4; ++k) {
    BOOST_TEST(c_overlap(a.h(k, k), b.h(k, k)), "h" << k << k);
    BOOST_TEST(radius_upper(b.h(k, k).re) < 1e-6 * (1 + magnitude_upper(b.h(k, k).re)));
    BOOST_TEST(boost::numeric::zero_in(a.h(k, k).im));
  }
  BOOST_TEST(overlap(a.h(2, 2).re, idouble(3) * idouble(0.3125) / idouble(8)));  // the average of c x^4: 3c/8
  BOOST_TEST(!overlap(a.h(3, 3).re, b.h(3, 3).re * idouble(1.0001)));
  // the non-resonant terms are gone
  BOOST_TEST(boost::numeric::zero_in(b.h(4, 0).re));
  BOOST_TEST(boost::numeric::zero_in(b.h(5, 1).im));
}

// At 1:4 the fourth-order part H4 = I^2 f(phi), f = beta1 + 2|g40| cos(4 phi + arg g40).  A resonant
// generator chi4 = I^2 k(phi) changes H6 by {chi4, H4} = 2 I^3 (k' f - k f'), which vanishes where f = f' = 0:
// at the end of a section (|beta1| = 2|g40|), and only there, Delta6 = I^-3 H6 at those directions is
// invariant.  Built here: P = R o exp(X_H), mu = i, H = 0.5 I^2 + 0.25 (w^4 + conj) + 0.3 I^3 +
// ((0.1 + 0.05i) w^5 conj(w) + conj), so Delta6 = 0.3 - 2 x 0.1 = 0.1.
namespace {
detail::cjet<idouble> resonant_map(const jet_space& S, const jet_space& SH, double beta1) {
  detail::cjet<idouble> H(SH);
  H[SH.index({2, 2})] = C(idouble(beta1));
  H[SH.index({4, 0})] = H[SH.index({0, 4})] = C(idouble(0.25));
  H[SH.index({3, 3})] = C(idouble(0.3));
  H[SH.index({5, 1})] = C(idouble(0.1), idouble(0.05));
  H[SH.index({1, 5})] = conj(H[SH.index({5, 1})]);
  return detail::lie_exp(H, S) * C(idouble(0), idouble(1));
}
detail::cjet<idouble> resonant_generator(const jet_space& SH) {
  detail::cjet<idouble> chi(SH);
  chi[SH.index({2, 2})] = C(idouble(0.7));
  chi[SH.index({4, 0})] = C(idouble(0.2), idouble(-0.1));
  chi[SH.index({0, 4})] = conj(chi[SH.index({4, 0})]);
  return chi;
}
}  // namespace

BOOST_AUTO_TEST_CASE(delta6_at_a_section_end_is_invariant) {
  const jet_space& S = jet_space::get({1, 1}, 7);
  const jet_space& SH = jet_space::get({1, 1}, 8);
  const C mu(idouble(0), idouble(1));
  const detail::cjet<idouble> P = resonant_map(S, SH, 0.5);
  const lie_normal_form<idouble> a = lie_normalise_w(P, mu, 4);
  BOOST_TEST(overlap(a.h(3, 3).re, idouble(0.3)));  // already in normal form: recovered
  BOOST_TEST(overlap(delta6(a), idouble(0.1)));
  // the other kind of end, beta1 = -2|g40| < 0: the directions are where cos(4 phi + arg g40) = 1, and
  // Delta6 = 0.3 + 2 x 0.1 = 0.5
  BOOST_TEST(overlap(delta6(lie_normalise_w(resonant_map(S, SH, -0.5), mu, 4)), idouble(0.5)));
  // a non-resonant symplectic change (chi = w^3 conj(w) + conj, degree 4; and a degree-6 one) is undone
  detail::cjet<idouble> nonres(SH);
  nonres[SH.index({3, 1})] = C(idouble(0.4), idouble(0.3));
  nonres[SH.index({1, 3})] = conj(nonres[SH.index({3, 1})]);
  nonres[SH.index({6, 0})] = C(idouble(-0.2));
  nonres[SH.index({0, 6})] = C(idouble(-0.2));
  const lie_normal_form<idouble> b = lie_normalise_w(conjugate_by_flow(P, nonres), mu, 4);
  BOOST_TEST(overlap(delta6(b), idouble(0.1)));
  BOOST_TEST(c_overlap(b.h(2, 2), a.h(2, 2)));
  // the free resonant generator: h33 moves, Delta6 does not
  const lie_normal_form<idouble> c = lie_normalise_w(conjugate_by_flow(P, resonant_generator(SH)), mu, 4);
  BOOST_TEST(overlap(delta6(c), idouble(0.1)), "Delta6 " << mid_estimate(delta6(c)));
  BOOST_TEST(!overlap(c.h(3, 3).re, idouble(0.3)), "h33 alone depends on the generator");
  BOOST_TEST(radius_upper(delta6(c)) < 1e-9);
  // away from an end (beta1 = 0.7 > 2|g40|) the same generator does move it: the invariance is the end's
  const detail::cjet<idouble> Q = resonant_map(S, SH, 0.7);
  const idouble d_q = delta6(lie_normalise_w(Q, mu, 4)), d_qc = delta6(lie_normalise_w(conjugate_by_flow(Q, resonant_generator(SH)), mu, 4));
  BOOST_TEST(!overlap(d_q, d_qc));
  // symplectic conjugacy of the real map keeps it too (the kicked rotation, shear and linear map)
  const auto F = kicked(idouble(0), idouble(1), 7, false), G = kicked(idouble(0), idouble(1), 7, true);
  const lie_normal_form<idouble> f = lie_normalise_map(F.first, F.second, 4), g = lie_normalise_map(G.first, G.second, 4);
  BOOST_TEST(c_overlap(f.h(2, 2), g.h(2, 2)));
  BOOST_TEST(overlap(delta6(f), delta6(g)));
}

// On the disk map: the Lie normal form's h22 and |h40| are the polynomial normal form's Im c21 / 4 and
// |c03| / 8, i.e. 2a delta and a rho of the paper route.
BOOST_AUTO_TEST_CASE(the_disk_maps_lie_normal_form_gives_delta_and_rho) {
  const evaluation<idouble> paper = testing_support::paper_on_curve(1, "1.2");
  const idouble a = *paper.a, b = parse_interval<idouble>("1.2");
  const impact_map_jets<idouble> P = impact_map(a, b, 5);
  const lie_normal_form<idouble> nf = lie_normalise_map(P.q1, P.p1, 4);
  BOOST_TEST(overlap(nf.h(2, 2).re, idouble(2) * a * *paper.delta));
  BOOST_TEST(overlap(sqrt(square(nf.h(4, 0).re) + square(nf.h(4, 0).im)), a * *paper.rho));
  BOOST_TEST(boost::numeric::zero_in(nf.h(2, 2).im));
}

// certify --higher-order: every end of regions 1-3 decided at sixth order over its whole bracket (the
// enclosure of sgn(beta1) Delta6 excludes 0), the verdict read from the enclosure; and a mutated
// sixth-order coefficient (h33 shifted past -sgn(beta1) Delta6) flips it.
BOOST_AUTO_TEST_CASE(the_six_ends_are_decided_at_sixth_order) {
  int decided = 0;
  for (int l = 1; l <= 3; ++l) {
    certify_options o;
    o.region = l;
    o.whole_curve = false;
    o.higher_order = true;
    o.published = read_published(default_published_path());
    const certify_result r = certify_region(o);
    for (const auto& c : r.roots) {
      BOOST_TEST_REQUIRE(c.higher_order.has_value());
      const higher_order_result& h = *c.higher_order;
      BOOST_TEST_REQUIRE(h.value.has_value(), h.note);
      BOOST_REQUIRE(h.beta1_positive);
      const imp s = *h.beta1_positive ? *h.value : -*h.value;
      const stability expect = s.lower() > 0 ? stability::stable : (s.upper() < 0 ? stability::unstable : stability::undecided);
      BOOST_TEST((h.verdict == expect));
      BOOST_TEST((h.verdict != stability::undecided), "region " << l << " " << curve_fn_name(c.kind));
      // beta1 = h22 = 2 a delta: negative at a left end (delta = -rho), positive at a right end (delta = rho)
      BOOST_TEST(*h.beta1_positive == (c.kind != curve_fn::left));
      ++decided;
    }
  }
  BOOST_TEST(decided == 6);
  // the mutation: the same normal form with h33 moved by 2 |Delta6| in the direction that flips the sign
  const std::string end = "1.18187440408633227774952492695";
  const evaluation<idouble> at = testing_support::paper_on_curve(1, end);
  const impact_map_jets<idouble> P = impact_map(*at.a, parse_interval<idouble>(end), 5);
  lie_normal_form<idouble> nf = lie_normalise_map(P.q1, P.p1, 4);
  const idouble d = delta6(nf);
  BOOST_TEST(d.upper() < 0);
  nf.H[nf.H.space()->index({3, 3})] = nf.H[nf.H.space()->index({3, 3})] + C(idouble(-2) * d);
  BOOST_TEST(delta6(nf).lower() > 0);
}

// The simulation (numerical evidence) agrees with the sixth-order verdicts at the ends of region 1:
// from amplitude 0.01, orbits at the right end (unstable) reach amplitudes of order 0.5, at the left end
// (stable) they stay within a few times the start.  And the command's contract.
BOOST_AUTO_TEST_CASE(simulation_agrees_with_the_end_verdicts) {
  simulation_options o;
  o.region = 1;
  o.amplitude = 0.01;
  o.iterates = 15000;
  o.b = 1.267588455313856;
  const simulation_result right = simulate_map(o);
  o.b = 1.181874404086332;
  const simulation_result left = simulate_map(o);
  BOOST_TEST(right.growth_factor > 20);
  BOOST_TEST(left.growth_factor < 10);
  // the certified sixth-order verdicts at the same ends agree with what the orbits do
  certify_options c;
  c.region = 1;
  c.whole_curve = false;
  c.higher_order = true;
  c.published = read_published(default_published_path());
  for (const auto& root : certify_region(c).roots) {
    const bool escapes = (root.kind == curve_fn::right ? right : left).growth_factor > 20;
    BOOST_TEST((root.higher_order->verdict == (escapes ? stability::unstable : stability::stable)), curve_fn_name(root.kind) << " end");
  }
  const auto r = testing_support::run({"simulate", "--region", "1", "--b", "1.2", "--iterates", "200", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value j = json::parse(r.out);
  for (const char* k : {"evidence", "a", "b", "amplitude", "iterates", "growth_factor", "orbits", "seconds"}) BOOST_TEST(j.find(k) != nullptr, k);
  BOOST_TEST(testing_support::run({"simulate", "--region", "1", "--b", "-1"}).code == 2);
  BOOST_TEST(testing_support::run({"simulate", "--region", "1", "--b", "1.2", "--amplitude", "2"}).code == 2);
}

// A sweep across region 1's section (numerical evidence): inside the section (b = 1.22) the orbits from
// amplitude 0.05 grow more than twice as far as outside it on either side (b = 1.10, 1.34); the points are
// in order with the ends exact, and the threads do not change the numbers.  And the command's contract.
BOOST_AUTO_TEST_CASE(a_sweep_across_the_section) {
  simulation_options o;
  o.region = 1;
  o.amplitude = 0.05;
  o.iterates = 20000;
  o.directions = 12;
  const std::vector<simulation_result> rs = simulate_sweep(o, 1.10, 1.34, 3, 2);
  BOOST_TEST_REQUIRE(rs.size() == 3u);
  BOOST_TEST((rs[0].b == 1.10 && rs[2].b == 1.34 && std::abs(rs[1].b - 1.22) < 1e-15));
  BOOST_TEST(rs[1].growth_factor > 2 * rs[0].growth_factor);
  BOOST_TEST(rs[1].growth_factor > 2 * rs[2].growth_factor);
  BOOST_TEST(simulate_sweep(o, 1.10, 1.34, 3, 1)[1].growth_factor == rs[1].growth_factor);
  BOOST_CHECK_THROW(simulate_sweep(o, 1.34, 1.10, 3, 1), std::invalid_argument);
  const std::string dir = testing_support::temp_dir("sweep");
  const auto r = testing_support::run({"simulate", "--region", "1", "--sweep", "1.1,1.3,3", "--iterates", "100", "--out", dir});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(r.out.find("published left end: 1.18188") != std::string::npos);
  for (const char* f : {"/sweep.csv", "/sweep.svg"}) BOOST_TEST(std::filesystem::exists(dir + f), f);
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"simulate", "--region", "1", "--sweep", "1.3,1.1"}, {"simulate", "--region", "1", "--sweep", "1.1,1.3,1"},
           {"simulate", "--region", "1", "--sweep", "1.1"}, {"simulate", "--region", "1", "--sweep", "1.1,1.3", "--b", "1.2"},
           {"simulate", "--region", "1", "--sweep", "1.1,1.3", "--a", "1.2"}})
    BOOST_TEST(testing_support::run(bad).code == 2);
}

// What the normal form and the jets refuse: a map that does not preserve area (Re c21 would be
// != 0), composition at a point that is not the expansion point, jets of different spaces, a bad
// witness in a claim file or on the command line.
BOOST_AUTO_TEST_CASE(refused_inputs) {
  const auto F = kicked(idouble(0.3), sqrt(idouble(1) - idouble(0.09)), 5, false);
  const idouble shrink(0.999);  // det DF = 0.998: not area-preserving
  BOOST_CHECK_THROW(normalise_map(F.first * shrink, F.second * shrink, 0), std::domain_error);
  BOOST_CHECK_NO_THROW(normalise_map(F.first, F.second, 0));
  // area lost at third order only: x -> x + 0.05 x^3 before the map (det = 1 + 0.15 x^2): Re c21 != 0
  const jet_space& S5 = map_space(5);
  const jet<idouble> x5 = jet<idouble>::variable(S5, 0), y5 = jet<idouble>::variable(S5, 1);
  const std::vector<jet<idouble>> stretched{x5 + x5 * x5 * x5 * idouble(0.05), y5};
  BOOST_CHECK_THROW(normalise_map(compose(F.first, stretched), compose(F.second, stretched), 0), std::domain_error);
  const jet_space& S = map_space(3);
  const jet<idouble> x = jet<idouble>::variable(S, 0), y = jet<idouble>::variable(S, 1);
  BOOST_CHECK_THROW(compose(x * x, std::vector<jet<idouble>>{x + idouble(0.5), y}), std::domain_error);
  BOOST_CHECK_THROW(x * jet<idouble>::variable(map_space(4), 0), std::logic_error);
  BOOST_CHECK_THROW(parse_claim_text("claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\nwitness: maybe\n", "t.claim"), input_error);
  BOOST_CHECK_THROW(parse_claim_text("claim: series_3_4\npoints: 1.2 1.2\nwitness: both\n", "t.claim"), input_error);
  BOOST_TEST((parse_claim_text("claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\nwitness: both\n", "t.claim").witnesses == witness::both));
  BOOST_TEST(testing_support::run({"certify", "--region", "1", "--endpoints-only", "--witness", "maps"}).code == 2);
}

// end_stability claims: the stated verdict at an end against the certified sixth-order verdict (certified
// when they agree, refuted when the test gives the other one), and what the claim parser refuses.
BOOST_AUTO_TEST_CASE(end_stability_claims_are_judged_by_the_sixth_order_test) {
  const std::string head = "claim: end_stability\nregion: 1\nside: right\npublished: 1.26758\n";
  const claim right_unstable = parse_claim_text(head + "verdict: unstable\n", "t.claim");
  const claim right_stable = parse_claim_text(head + "verdict: stable\n", "t.claim");
  BOOST_TEST(certify_job_key(right_unstable) == certify_job_key(right_stable));
  const certify_options o = certify_job(right_unstable, read_published(default_published_path()));
  BOOST_TEST(o.higher_order);
  BOOST_TEST(!o.whole_curve);
  const certify_result r = certify_region(o);
  BOOST_TEST((judge(right_unstable, r).outcome == claim_outcome::certified));
  BOOST_TEST((judge(right_stable, r).outcome == claim_outcome::refuted));
  // without the sixth-order test the same certificate decides nothing about the end's stability
  certify_result bare = r;
  for (auto& root : bare.roots) root.higher_order.reset();
  BOOST_TEST((judge(right_unstable, bare).outcome == claim_outcome::undecided));
  BOOST_CHECK_THROW(parse_claim_text(head, "t.claim"), input_error);                            // no verdict
  BOOST_CHECK_THROW(parse_claim_text(head + "verdict: maybe\n", "t.claim"), input_error);       // not a verdict
  BOOST_CHECK_THROW(parse_claim_text(head + "verdict: stable\nrange: 0 20\n", "t.claim"), input_error);
  BOOST_CHECK_THROW(parse_claim_text("claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\nverdict: stable\n", "t.claim"), input_error);
}

// Delta6 is formed only where the sign of beta1 = h22 is certain and |g40| > 0 is certain: an h22 that
// straddles or touches 0, or a g40 that may vanish, is refused (domain_error naming what is not
// certified); the same normal form with both certain gives 0.3 - 2 Re(g51 conj g40) / |g40| = 0.1
// (beta1 > 0; 0.5 for beta1 < 0).
BOOST_AUTO_TEST_CASE(delta6_refuses_an_uncertain_sign_of_beta1_or_a_vanishing_g40) {
  const jet_space& SH = jet_space::get({1, 1}, 8);
  const auto with = [&](const idouble& beta1, const idouble& g40) {
    lie_normal_form<idouble> nf;
    nf.mu = C(idouble(0), idouble(1));
    nf.resonance = 4;
    nf.H = detail::cjet<idouble>(SH);
    nf.H[SH.index({2, 2})] = C(beta1);
    nf.H[SH.index({4, 0})] = nf.H[SH.index({0, 4})] = C(g40);
    nf.H[SH.index({3, 3})] = C(idouble(0.3));
    nf.H[SH.index({5, 1})] = C(idouble(0.1), idouble(0.05));
    nf.H[SH.index({1, 5})] = conj(nf.H[SH.index({5, 1})]);
    return nf;
  };
  const auto refused = [](const lie_normal_form<idouble>& nf, const std::string& what) {
    try {
      delta6(nf);
    } catch (const std::domain_error& e) {
      return std::string(e.what()).find(what) != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(refused(with(idouble(-0.1, 0.1), idouble(0.25)), "sign of beta1"));
  BOOST_TEST(refused(with(idouble(0, 0.5), idouble(0.25)), "sign of beta1"));
  BOOST_TEST(refused(with(idouble(0.5), idouble(0)), "|g40| > 0"));
  BOOST_TEST(refused(with(idouble(0.5), idouble(-0.25, 0.25)), "|g40| > 0"));
  // the exact value for the doubles 0.3 and 0.1 used: h33 -+ 2 Re(g51 conj g40) / |g40| = 0.3 -+ 2 x 0.1
  BOOST_TEST(overlap(delta6(with(idouble(0.5), idouble(0.25))), idouble(0.3) - idouble(2) * idouble(0.1)));
  BOOST_TEST(overlap(delta6(with(idouble(-0.5), idouble(0.25))), idouble(0.3) + idouble(2) * idouble(0.1)));
}
