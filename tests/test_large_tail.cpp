// The large-b tail of the resonance curves, in eps = 1/(ab) (src/map/scaled_map.hpp,
// src/verify/large_b_tail.hpp): the scaled map at eps = 0 is the limit map of doc/tails.md with the exact
// limits delta/(ab)^2 = 3/4, rho/(ab)^2 = 1/4; at b = 20 ... 1e12 the scaled form contains the direct map
// route's values (unscaled formulas, MPFR at up to 480 bits) divided by (ab)^2, with a relative width
// <= 1e-10 in double intervals; an enclosure over a box of eps contains the point values inside it; a
// limit changed by 1e-6 is refused; regions 1-10 are certified from b = 20; the tail and the boxes tile
// (0, inf); and the checker recomputes the tail and refuses a tampered one.
#define BOOST_TEST_MODULE large_tail
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "certify/certify.hpp"
#include "check/checker.hpp"
#include "interval/decimal.hpp"
#include "map/map_route.hpp"
#include "map/scaled_map.hpp"
#include "model/resonance.hpp"
#include "report/certificate.hpp"
#include "verify/large_b_tail.hpp"
#include "model/point_eval.hpp"
#include "records/map_record.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::overlap;

namespace std {
inline ostream& operator<<(ostream& o, diskcert::check_item i) { return o << diskcert::check_item_text(i); }
inline ostream& operator<<(ostream& o, diskcert::large_tail_status s) { return o << diskcert::large_tail_status_text(s); }
}  // namespace std

namespace {
double relative_width(const idouble& x) { return width(x) / std::fabs(median(x)); }

// The direct map route (map/impact_map.hpp: q, p unscaled, g = b/4) at the point b of the curve, in MPFR at
// `bits`, and eps = 1/(ab) from its a: delta/(ab)^2, rho/(ab)^2 and eps.
struct direct_values {
  imp delta_scaled, rho_scaled, eps;
};
direct_values direct(int l, const std::string& b_text, int bits) {
  precision_guard g(bits);
  const imp b = parse_interval<imp>(b_text);
  const imp a = resonance_abscissa<imp>(l, b).a;
  const map_evaluation<imp> m = evaluate_map<imp>(a, b, l, true, 3);
  const imp ab2 = square(a * b);
  return {*m.ev.delta / ab2, *m.ev.rho / ab2, imp(1) / (a * b)};
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_map_at_eps_zero_is_the_limit_map) {
  // sigma (X - 4Y + 64 a Y^3, X/2 - Y + 32 a Y^3), a = l pi/2, sigma = (-1)^l: every coefficient
  for (int l = 1; l <= 4; ++l) {
    const scaled_map_jets<idouble> m = scaled_curve_map<idouble>(l, idouble(0), 3);
    const idouble s((l % 2 == 0) ? 1 : -1), a = idouble(l) * constant_pi<idouble>() / idouble(2);
    BOOST_TEST(overlap(m.a, a));
    const std::pair<std::vector<int>, std::pair<idouble, idouble>> expected[] = {
        {{1, 0}, {s, s / idouble(2)}}, {{0, 1}, {-idouble(4) * s, -s}}, {{0, 3}, {idouble(64) * a * s, idouble(32) * a * s}},
        {{3, 0}, {idouble(0), idouble(0)}}, {{2, 1}, {idouble(0), idouble(0)}}, {{1, 2}, {idouble(0), idouble(0)}}};
    for (const auto& [e, xy] : expected) {
      BOOST_TEST(overlap(m.X1.coefficient(e), xy.first), "l = " << l << ", X1 at " << e[0] << "," << e[1]);
      BOOST_TEST(overlap(m.Y1.coefficient(e), xy.second), "l = " << l << ", Y1 at " << e[0] << "," << e[1]);
      BOOST_TEST(width(m.X1.coefficient(e)) < 1e-12);
    }
  }
}

// Off the curve, in the band a = l pi/2 - eps tau: on the curve (tau = atan(eps)/(2 eps)) the band map is the
// curve map; at eps = 0, A = (-1)^l (1 - 2 tau) and delta/(ab)^2 = 3/(4 (1 - A^2)) across the band
// (doc/tails.md, section 3), the non-resonant normal form away from A = 0.
BOOST_AUTO_TEST_CASE(the_band_map_and_its_limit_off_the_curve) {
  for (int l = 1; l <= 2; ++l) {
    const idouble eps(0.02);
    const idouble tau = atan(eps) / (idouble(2) * eps);
    const scaled_map_jets<idouble> c = scaled_curve_map<idouble>(l, eps, 3), b = scaled_band_map<idouble>(l, eps, tau, 3);
    for (int k = 0; k < c.X1.size(); ++k) {
      BOOST_TEST(overlap(c.X1[k], b.X1[k]), "l = " << l << ", X1 term " << k);
      BOOST_TEST(overlap(c.Y1[k], b.Y1[k]), "l = " << l << ", Y1 term " << k);
    }
    for (double t : {0.05, 0.2, 0.35, 0.65, 0.8, 0.95}) {
      const scaled_map_jets<idouble> m = scaled_band_map<idouble>(l, idouble(0), idouble(t), 3);
      const idouble A = (m.X1.coefficient({1, 0}) + m.Y1.coefficient({0, 1})) / idouble(2);
      BOOST_TEST(overlap(A, idouble((l % 2 == 0) ? 1 : -1) * (idouble(1) - idouble(2) * idouble(t))));
      const map_normal_form<idouble> nf = normalise_map(m.X1, m.Y1, 0);
      const idouble d = nf.c(2, 1).im / (idouble(8) * m.a);
      BOOST_TEST(overlap(d, idouble(3) / (idouble(4) * (idouble(1) - sq(A)))), "l = " << l << ", tau = " << t);
      BOOST_TEST(width(d) < 1e-10);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_limits_are_three_quarters_and_one_quarter) {
  for (int l = 1; l <= 10; ++l) {
    const scaled_invariants<idouble> z = scaled_curve_invariants<idouble>(l, idouble(0));
    BOOST_TEST(boost::numeric::in(0.75, z.delta_scaled), "l = " << l);
    BOOST_TEST(boost::numeric::in(0.25, z.rho_scaled), "l = " << l);
    BOOST_TEST(width(z.delta_scaled) < 1e-12);
    BOOST_TEST(width(z.rho_scaled) < 1e-12);
  }
}

// The first correction: delta/(ab)^2 = (3/4)(1 + eps/(2a)) + O(eps^2), rho/(ab)^2 = (1/4)(1 + eps/(2a)) + O(eps^2)
// (doc/tails.md): the quotients (value - limit)/eps at eps = 1e-6 lie within 1e-4 of 3/(8a) and 1/(8a).
BOOST_AUTO_TEST_CASE(the_first_correction_in_eps) {
  for (int l = 1; l <= 3; ++l) {
    const idouble eps(1e-6);
    const scaled_invariants<idouble> v = scaled_curve_invariants<idouble>(l, eps);
    const idouble dq = (v.delta_scaled - idouble(0.75)) / eps, rq = (v.rho_scaled - idouble(0.25)) / eps;
    BOOST_TEST(std::fabs(median(dq - idouble(3) / (idouble(8) * v.a))) < 1e-4, "l = " << l);
    BOOST_TEST(std::fabs(median(rq - idouble(1) / (idouble(8) * v.a))) < 1e-4, "l = " << l);
  }
}

// The scaled form against the direct map route, whose formulas are unscaled (q, p, g = b/4, zd* = ab/4), at
// precisions that absorb its cancellations ((ab)^2 in delta, plus a's rounding): the two enclose the same numbers.
BOOST_AUTO_TEST_CASE(the_scaled_form_contains_the_direct_route_from_b_20_to_1e12) {
  for (int l = 1; l <= 3; ++l)
    for (const char* bt : {"20", "100", "1e3", "1e4", "1e6", "1e8", "1e10", "1e12"}) {
      const direct_values d = direct(l, bt, 480);
      const idouble eps = outward<idouble>(d.eps);
      const scaled_invariants<idouble> v = scaled_curve_invariants<idouble>(l, eps);
      BOOST_TEST(overlap(outward<idouble>(d.delta_scaled), v.delta_scaled), "l = " << l << ", b = " << bt);
      BOOST_TEST(overlap(outward<idouble>(d.rho_scaled), v.rho_scaled), "l = " << l << ", b = " << bt);
      BOOST_TEST(relative_width(v.delta_scaled) <= 1e-10, "l = " << l << ", b = " << bt << ": " << relative_width(v.delta_scaled));
      BOOST_TEST(relative_width(v.rho_scaled) <= 1e-10, "l = " << l << ", b = " << bt << ": " << relative_width(v.rho_scaled));
    }
}

// Against the paper's printed formulas (tests/reference_model.hpp: 60 digits, Gauss-Kronrod; no map, no
// scaling): delta/(ab)^2 and rho/(ab)^2 at b = 100 and 1e4 lie in the scaled form's enclosures at eps = 1/(ab).
BOOST_AUTO_TEST_CASE(the_scaled_form_contains_the_printed_formulas_values) {
  for (int l = 1; l <= 3; ++l)
    for (const char* bt : {"100", "1e4"}) {
      const reference::values ref = reference::on_resonance(l, bt);
      const reference::real ab2 = (ref.a * ref.b) * (ref.a * ref.b);
      const double dref = static_cast<double>(ref.delta / ab2), rref = static_cast<double>(ref.rho / ab2);
      const double eps_ref = static_cast<double>(1 / (ref.a * ref.b));
      const idouble eps = idouble(std::nextafter(eps_ref, 0.0), std::nextafter(eps_ref, 1.0));
      const scaled_invariants<idouble> v = scaled_curve_invariants<idouble>(l, eps);
      // the reference carries ~1e-40; its conversion to double one rounding: widen by 4 ulps
      const auto holds = [](double x, const idouble& X) { return X.lower() <= x * (1 + 4e-16) && x * (1 - 4e-16) <= X.upper(); };
      BOOST_TEST(holds(dref, v.delta_scaled), "l = " << l << ", b = " << bt << ": " << dref);
      BOOST_TEST(holds(rref, v.rho_scaled), "l = " << l << ", b = " << bt << ": " << rref);
    }
}

// Over a box of eps the enclosures hold for every point inside it (the form's remainder is its width).
BOOST_AUTO_TEST_CASE(an_enclosure_over_a_box_of_eps_contains_its_points) {
  std::mt19937 gen(20261222);
  for (int l = 1; l <= 3; ++l) {
    const large_b_tail t = large_b_tail_from(l, 20);
    for (const auto& p : t.pieces) {
      std::uniform_real_distribution<double> U(p.eps_lo, p.eps_hi);
      for (double e : {p.eps_lo, p.eps_hi, U(gen), U(gen), U(gen)}) {
        const scaled_invariants<idouble> v = scaled_curve_invariants<idouble>(l, idouble(e));
        BOOST_TEST(subset(v.delta_scaled, p.delta_scaled), "l = " << l << ", eps = " << e);
        BOOST_TEST(subset(v.rho_scaled, p.rho_scaled), "l = " << l << ", eps = " << e);
      }
    }
  }
}

// eps_max bounds eps(b_from) = 1/(a(b_from) b_from) (a at 256 bits), and the pieces tile [0, eps_max].
BOOST_AUTO_TEST_CASE(regions_1_to_10_are_certified_from_b_20) {
  for (int l = 1; l <= 10; ++l) {
    const large_b_tail t = large_b_tail_from(l, 20);
    BOOST_TEST(t.status == large_tail_status::certified, "l = " << l << ": " << t.note);
    BOOST_TEST(t.margin.lower() > 0.4);
    {
      precision_guard g(256);
      const imp a = resonance_abscissa<imp>(l, imp(20)).a;
      BOOST_TEST(bool((imp(1) / (a * imp(20))).upper() <= mp_real(t.eps_max)), "l = " << l);
    }
    BOOST_TEST_REQUIRE(!t.pieces.empty());
    BOOST_TEST(t.pieces.front().eps_lo == 0);
    BOOST_TEST(t.pieces.back().eps_hi == t.eps_max);
    for (size_t i = 0; i + 1 < t.pieces.size(); ++i) BOOST_TEST(t.pieces[i].eps_hi == t.pieces[i + 1].eps_lo);
  }
}

BOOST_AUTO_TEST_CASE(a_limit_changed_by_1e_6_is_refused) {
  BOOST_TEST(large_b_tail_from(1, 20, 0.75 + 1e-6, 0.25).status == large_tail_status::limit_mismatch);
  BOOST_TEST(large_b_tail_from(1, 20, 0.75 - 1e-6, 0.25).status == large_tail_status::limit_mismatch);
  BOOST_TEST(large_b_tail_from(1, 20, 0.75, 0.25 + 1e-6).status == large_tail_status::limit_mismatch);
  BOOST_TEST(large_b_tail_from(1, 20, 0.75, 0.25).status == large_tail_status::certified);
}

// A b_from too small for one piece: the cover bisects, and the pieces still tile [0, eps_max].
BOOST_AUTO_TEST_CASE(a_low_start_is_covered_by_bisection) {
  const large_b_tail t = large_b_tail_from(1, 2);
  BOOST_TEST(t.pieces.size() > 1u);
  BOOST_TEST(t.pieces.front().eps_lo == 0);
  BOOST_TEST(t.pieces.back().eps_hi == t.eps_max);
  for (size_t i = 0; i + 1 < t.pieces.size(); ++i) BOOST_TEST(t.pieces[i].eps_hi == t.pieces[i + 1].eps_lo);
  if (t.certified())
    for (const auto& p : t.pieces) BOOST_TEST(p.margin.lower() > 0);
}

// One piece over [0, eps(1.5)] (depth 0) does not decide region 1 (the enclosure is too wide there, near
// the section at b ~ 1.2); the bisection to depth 8 does, each piece with a positive margin.
BOOST_AUTO_TEST_CASE(a_cover_too_coarse_is_not_certified) {
  const large_b_tail coarse = large_b_tail_from(1, 1.5, 0.75, 0.25, 0);
  BOOST_TEST(coarse.status == large_tail_status::margin_not_positive);
  BOOST_TEST(coarse.pieces.size() == 1u);
  BOOST_TEST(!(coarse.margin.lower() > 0));
  const large_b_tail fine = large_b_tail_from(1, 1.5);
  BOOST_TEST(fine.status == large_tail_status::certified);
  for (const auto& p : fine.pieces) BOOST_TEST(p.margin.lower() > 0);
}

// The decision takes the pieces as given: a gap, an overlap, a piece beyond eps_max or no piece is refused
// (pieces_do_not_tile), and so is a certificate whose piece list lost a piece.
BOOST_AUTO_TEST_CASE(pieces_that_do_not_tile_are_refused) {
  const large_b_tail t = large_b_tail_from(1, 1.5);
  BOOST_TEST_REQUIRE(t.pieces.size() > 3u);
  BOOST_TEST_REQUIRE(t.certified());
  const auto decided = [&](auto edit) {
    large_b_tail u = t;
    edit(u.pieces);
    decide_large_tail(u);
    return u.status;
  };
  BOOST_TEST(decided([](auto&) {}) == large_tail_status::certified);
  BOOST_TEST(decided([](auto& v) { v.erase(v.begin() + 1); }) == large_tail_status::pieces_do_not_tile);
  BOOST_TEST(decided([](auto& v) { v[1].eps_hi = std::nextafter(v[1].eps_hi, 1.0); }) == large_tail_status::pieces_do_not_tile);
  BOOST_TEST(decided([](auto& v) { v.back().eps_hi = std::nextafter(v.back().eps_hi, 0.0); }) == large_tail_status::pieces_do_not_tile);
  BOOST_TEST(decided([](auto& v) { v.front().eps_lo = 1e-300; }) == large_tail_status::pieces_do_not_tile);
  BOOST_TEST(decided([](auto& v) { v.clear(); }) == large_tail_status::pieces_do_not_tile);

  // a certificate of [20, inf) whose tail lists two pieces (any exact tiling is a proof; the checker decides
  // each piece again and runs no bisection)
  certify_options o;
  o.region = 1;
  o.range_lo = "20";
  o.range_hi = "inf";
  o.published = read_published(default_published_path());
  certify_result r = certify_region(o);
  BOOST_TEST_REQUIRE(r.large_tail.has_value());
  large_b_tail& u = *r.large_tail;
  const double m = u.eps_max / 4, e = u.eps_max;
  u.pieces.assign(3, large_tail_piece{});
  u.pieces[0].eps_hi = u.pieces[1].eps_lo = m;
  u.pieces[1].eps_hi = u.pieces[2].eps_lo = 2 * m;
  u.pieces[2].eps_hi = e;
  decide_large_tail(u);
  BOOST_TEST_REQUIRE(u.certified());
  const std::string text = certify_json(r).dump();
  BOOST_TEST(check_document(json::parse(text)).ok());
  json::value v = json::parse(text);
  json::array* pieces = v.edit("large_b_tail")->edit("pieces")->edit_array();
  BOOST_TEST_REQUIRE(pieces->size() == 3u);
  pieces->erase(pieces->begin() + 1);
  BOOST_TEST(check_document(v).failed == check_item::large_tail);
}

BOOST_AUTO_TEST_CASE(the_tail_ends_the_cover_and_the_checker_recomputes_it) {
  certify_options o;
  o.region = 2;
  o.range_lo = "20";
  o.range_hi = "inf";
  o.published = read_published(default_published_path());
  const certify_result r = certify_region(o);
  BOOST_TEST_REQUIRE(r.large_tail.has_value());
  BOOST_TEST(r.large_tail->certified());
  BOOST_TEST(r.cover.ok());
  BOOST_TEST(r.whole_curve_certified);
  BOOST_TEST(r.sections.empty());
  certify_result cut = r;
  cut.large_tail.reset();
  BOOST_TEST(!cover_of(cut).ok());

  const std::string text = certify_json(r).dump();
  BOOST_TEST(check_document(json::parse(text)).ok());
  const auto refused = [&](auto edit) {
    json::value v = json::parse(text);
    edit(v);
    return check_document(v).failed;
  };
  BOOST_TEST(refused([](json::value& v) { *v.edit("large_b_tail")->edit("status") = json::value("margin_not_positive"); }) == check_item::large_tail);
  BOOST_TEST(refused([](json::value& v) { *v.edit("large_b_tail")->edit("verdict") = json::value("undecided"); }) == check_item::large_tail);
  BOOST_TEST(refused([](json::value& v) { *v.edit("large_b_tail")->edit("enclosure")->edit("margin")->edit("lo") = json::value("0.9"); }) == check_item::large_tail);
  BOOST_TEST(refused([](json::value& v) { *v.edit("large_b_tail")->edit("eps_max_exact") = json::value(exact_hex(mp_real(1e-3))); }) == check_item::large_tail);
  BOOST_TEST(refused([](json::value& v) { *v.edit("large_b_tail")->edit("limit")->edit("delta_scaled") = json::value(0.75 + 1e-6); }) == check_item::large_tail);
  BOOST_TEST(refused([](json::value& v) { *v.edit("large_b_tail")->edit("b_from_exact") = json::value(exact_hex(mp_real(40.0))); }) == check_item::large_tail);
  BOOST_TEST(refused([](json::value& v) {
    json::object* o = v.edit_object();
    o->erase(std::remove_if(o->begin(), o->end(), [](const auto& kv) { return kv.first == "large_b_tail"; }), o->end());
  }) == check_item::large_tail);
}

// eval's scaled route: eps by interval Newton from b (it contains 1/(ab) with a from resonance.hpp), delta and
// rho as (ab)^2 times the scaled values, the direct map route beside it while that evaluates the point, and
// the checker rederives the whole certificate (a tampered delta or routes_agree is refused).
BOOST_AUTO_TEST_CASE(eval_scaled_route_and_its_check) {
  for (const auto& [l, bt] : {std::pair{1, "3"}, {1, "20"}, {2, "1e3"}, {2, "1e6"}, {2, "1e10"}, {2, "1e15"}, {2, "1e40"}}) {
    point_request req;
    req.region = l;
    req.b_text = bt;
    req.want = map_route_quantities;
    const scaled_evaluation<idouble> s = evaluate_scaled_request<idouble>(req);
    BOOST_TEST(s.ev.verdict == stability::stable, bt);
    BOOST_TEST(relative_width(*s.ev.delta) <= 1e-10, bt);
    BOOST_TEST(overlap(*s.ev.delta * sq(s.eps), s.delta_scaled), bt);
    if (parse_interval<idouble>(bt).upper() <= 1e3) {  // the direct routes in double intervals still hold there
      const idouble b = parse_interval<idouble>(bt), a = resonance_abscissa<idouble>(l, b).a;
      BOOST_TEST(overlap(s.eps, idouble(1) / (a * b)), bt);
      BOOST_TEST(overlap(*s.ev.a, a), bt);
      const map_evaluation<idouble> m = evaluate_map_request<idouble>(req);
      BOOST_TEST(routes_agree(s.ev, m.ev), bt);
    }
  }
  // below b ~ 2.5 / (2l - 1) the form is not set up (eps may exceed 1/2): refused, not extrapolated
  point_request low;
  low.region = 1;
  low.b_text = "2";
  BOOST_CHECK_THROW(evaluate_scaled_request<idouble>(low), std::domain_error);
  // beyond b ~ 1e154, (ab)^2 leaves the doubles: refused there, never printed as infinite; MPFR goes on
  point_request huge;
  huge.region = 1;
  huge.b_text = "1e200";
  BOOST_CHECK_THROW(evaluate_scaled_request<idouble>(huge), std::overflow_error);
  {
    precision_guard g(64);
    huge.b_text = "1e400";
    const scaled_evaluation<imp> s = evaluate_scaled_request<imp>(huge);
    BOOST_TEST(s.ev.verdict == stability::stable);
    BOOST_TEST(boost::numeric::in(mp_real(0.75), s.delta_scaled));
  }
  for (const char* bt : {"1e3", "1e12"}) {
    const auto r = testing_support::run({"eval", "--region", "2", "--b", bt, "--route", "scaled", "--format", "json"});
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    BOOST_TEST(check_document(json::parse(r.out)).ok(), bt);
    json::value v = json::parse(r.out);
    *v.edit("delta")->edit("lo") = json::value("1e30");
    BOOST_TEST(!check_document(v).ok(), bt);
    v = json::parse(r.out);
    *v.edit("scaled")->edit("rho_scaled")->edit("hi") = json::value("0.2");
    BOOST_TEST(!check_document(v).ok(), bt);
    if (std::string(bt) == "1e3") {
      v = json::parse(r.out);
      *v.edit("routes_agree") = json::value(false);
      BOOST_TEST(!check_document(v).ok());
    }
  }
  // without --route, a point of a curve beyond b = 1e6 goes to the scaled form
  const auto r = testing_support::run({"eval", "--region", "1", "--b", "1e10", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(*json::parse(r.out).find("route")->as_string() == "scaled");
}
