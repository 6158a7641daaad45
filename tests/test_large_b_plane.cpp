// The plane beyond b = 20 in the chart of the large-b limit (src/verify/large_b_plane.hpp): sin x / x and
// its slope against 200-bit values; the chart holds every point of S with b >= 20 (random points of the
// region, A by (5.3)) and its A is (5.3)'s; the chart's delta/(ab)^2 over random boxes contains the direct
// map route's value at a point inside (an independent chain of formulas); regions 1-3 are certified from
// b = 20 with excluded boxes at most 2^-16 wide in tau; the checker refuses tampered charts; the command.
#define BOOST_TEST_MODULE large_b_plane
#include <boost/test/unit_test.hpp>

#include <mpfr.h>

#include <cmath>
#include <fstream>
#include <random>

#include "check/checker.hpp"
#include "json/json.hpp"
#include "map/map_route.hpp"
#include "map/scaled_map.hpp"
#include "model/first_approximation.hpp"
#include "plane/plane.hpp"
#include "records/plane_record.hpp"
#include "verify/large_b_plane.hpp"
#include "verify/plane_cover.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::overlap;

namespace std {
inline ostream& operator<<(ostream& o, diskcert::check_item i) { return o << diskcert::check_item_text(i); }
}  // namespace std

namespace {
// sin x / x (slope: false) or its derivative (x cos x - sin x)/x^2 at 200 bits, as the doubles on each side.
idouble sinc_reference(double x, bool slope) {
  mpfr_t v, s, c, t;
  mpfr_inits2(200, v, s, c, t, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_d(v, x, MPFR_RNDN);
  mpfr_sin_cos(s, c, v, MPFR_RNDN);
  if (!slope) {
    mpfr_div(t, s, v, MPFR_RNDN);
  } else {
    mpfr_mul(t, v, c, MPFR_RNDN);
    mpfr_sub(t, t, s, MPFR_RNDN);
    mpfr_div(t, t, v, MPFR_RNDN);
    mpfr_div(t, t, v, MPFR_RNDN);
  }
  const double lo = mpfr_get_d(t, MPFR_RNDD), hi = mpfr_get_d(t, MPFR_RNDU);
  mpfr_clears(v, s, c, t, static_cast<mpfr_ptr>(nullptr));
  return idouble(lo, hi);
}

double pi_half(int l) { return boost::numeric::median(idouble(l) * constant_pi<idouble>() / idouble(2)); }
}  // namespace

// The bracket of sinc is [T - x^6/5040, T], T = 1 - x^2/6 + x^4/120, and the slope's -x/3 + x^3/30 +- |x|^5/840:
// both contain the 200-bit values at points and at the ends of intervals, and are no wider than the remainders.
BOOST_AUTO_TEST_CASE(sinc_and_its_slope_are_enclosed) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 300; ++k) {
    const double x = u(g), y = x + std::fabs(u(g)) / 8;
    if (x == 0) continue;
    BOOST_TEST(overlap(sinc_enclosure(idouble(x)), sinc_reference(x, false)), "x = " << x);
    BOOST_TEST(overlap(sinc_slope_enclosure(idouble(x)), sinc_reference(x, true)), "x = " << x);
    BOOST_TEST(width(sinc_enclosure(idouble(x))) <= std::pow(x, 6) / 5040 * 1.01 + 1e-15);
    const idouble box(x, y);
    for (double p : {x, y, (x + y) / 2}) {
      BOOST_TEST(overlap(sinc_enclosure(box), sinc_reference(p, false)));
      BOOST_TEST(overlap(sinc_slope_enclosure(box), sinc_reference(p, true)));
    }
  }
}

// Random points (a, b) of region l with b in [20, 2e5] near a = l pi/2: where (5.3) puts them certainly in S, their
// chart coordinates 1/b and tau = (l pi/2 - a) ab lie in the chart (tau in (0, 1)), and the chart's A at them is
// (5.3)'s.  Points with tau >= 1 are never in S.
BOOST_AUTO_TEST_CASE(the_chart_holds_the_set) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int l = 1; l <= 3; ++l) {
    const large_b_chart c = large_b_chart_of(l, 20);
    const large_b_chart_functions f{l};
    int inside = 0;
    for (int k = 0; k < 600; ++k) {
      const double b = 20 * std::pow(10.0, 4 * u(g)), a = pi_half(l) - 1.3 * u(g) / (pi_half(l) * b);
      const idouble A = monodromy_half_trace(idouble(a), idouble(b));
      const idouble tau = (idouble(l) * constant_pi<idouble>() / idouble(2) - idouble(a)) * idouble(a) * idouble(b), beta = idouble(1) / idouble(b);
      if (tau.lower() >= 1) BOOST_TEST(!certainly_between(A, -1, 1), "a = " << a << ", b = " << b);
      if (!certainly_between(A, -(1 - 1e-3), 1 - 1e-3)) continue;
      ++inside;
      BOOST_TEST((tau.lower() > 0 && tau.upper() < 1), "a = " << a << ", b = " << b);
      BOOST_TEST(beta.upper() <= c.beta.upper());
      BOOST_TEST(overlap(f.first_approximation(beta, idouble(1) + tau), A), "a = " << a << ", b = " << b);
    }
    BOOST_TEST(inside > 300);
  }
}

// Boxes of the chart around random points (a, b), b in [20, 300]: the chart's delta/(ab)^2 over the box contains
// the direct map route's delta / (ab)^2 at (a, b) (map/impact_map.hpp, unscaled, no eps anywhere).
BOOST_AUTO_TEST_CASE(the_chart_delta_contains_the_direct_map_route) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int l = 1; l <= 3; ++l) {
    const large_b_chart_functions f{l};
    int compared = 0;
    for (int k = 0; k < 40; ++k) {
      const double b = 20 * std::pow(15.0, u(g)), tau0 = 0.02 + 0.96 * u(g), a = pi_half(l) - tau0 / (pi_half(l) * b);
      const idouble ia(a), ib(b);
      const idouble tau = (idouble(l) * constant_pi<idouble>() / idouble(2) - ia) * ia * ib, beta = idouble(1) / ib;
      const double wb = 1e-4 * u(g) * beta.upper(), wt = 1e-3 * u(g);
      const idouble box_beta(beta.lower() - wb, beta.upper() + wb), box_t((idouble(1) + tau).lower() - wt, (idouble(1) + tau).upper() + wt);
      try {
        const map_evaluation<idouble> m = evaluate_map<idouble>(ia, ib, l, false);
        const idouble direct = *m.ev.delta / sq(ia * ib);
        const idouble chart = f.delta(box_beta, box_t).value;
        BOOST_TEST(overlap(chart, direct), "l = " << l << ", a = " << a << ", b = " << b << ": chart [" << chart.lower() << ", " << chart.upper() << "], map ["
                                                  << direct.lower() << ", " << direct.upper() << "]");
        ++compared;
      } catch (const std::exception&) {  // the direct route near |A| = 1 or A = 0 in double: not compared there
      }
    }
    BOOST_TEST(compared > 25);
  }
}

// The tau-slope over a box contains every difference quotient of two points of it (the mean value theorem),
// at random boxes of the chart, next to the border and next to A = 0 among them.
BOOST_AUTO_TEST_CASE(the_tau_slope_contains_the_difference_quotients) {
  std::mt19937_64 g(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int l = 1; l <= 3; ++l) {
    const large_b_chart_functions f{l};
    for (int k = 0; k < 30; ++k) {
      const double beta = 0.05 * u(g), t0 = 1.002 + 0.996 * u(g), w = 1e-3 * u(g) * (k % 3 == 0 ? 1e-3 : 1);
      const idouble box_beta(beta), box_t(t0, t0 + w);
      const idouble slope = f.delta_tau_slope(box_beta, box_t);
      const idouble q = (f.delta_edge(box_beta, idouble(t0 + w)) - f.delta_edge(box_beta, idouble(t0))) / (idouble(t0 + w) - idouble(t0));
      BOOST_TEST(overlap(slope, q), "l = " << l << ", 1/b = " << beta << ", t = " << t0 << ": slope [" << slope.lower() << ", " << slope.upper() << "], quotient ["
                                            << q.lower() << ", " << q.upper() << "]");
    }
  }
}

// Regions 1-3 from b = 20: certified, no delta = 0 in the chart, the boxes tile it exactly, every box proved again,
// and the excluded boxes at most 2^-16 wide in tau.
BOOST_AUTO_TEST_CASE(regions_1_to_3_are_certified_beyond_b_20) {
  for (int l = 1; l <= 3; ++l) {
    const plane_large_b r = plane_large_b_certify(l, 1e-3, 20, 30000, 2);
    BOOST_TEST(r.certified, "region " << l);
    BOOST_TEST(r.chains.empty());
    BOOST_TEST(r.count[static_cast<size_t>(plane_kind::stable)] > 100);
    BOOST_TEST(r.count[static_cast<size_t>(plane_kind::resonance)] > 0);
    std::vector<cover_box> cover;
    for (const auto& x : r.boxes) {
      cover.push_back({x.a.lower(), x.a.upper(), x.b.lower(), x.b.upper()});
      if (x.kind == plane_kind::excluded) BOOST_TEST(x.b.upper() - x.b.lower() <= chart_border_tau);
    }
    BOOST_TEST((check_plane_cover(cover, {0, r.chart.beta.upper(), 1, 2}).status == plane_cover_status::tiles));
    BOOST_TEST(!first_unproved_chart_box(r, 1e-3, 2).has_value());
  }
  // the chart reaches b = 20 itself; a search stopped by its work limit is undecided, and so is the plane it ends
  BOOST_TEST(large_b_chart_of(1, 20).beta.upper() >= (idouble(1) / idouble(20)).upper());
  const plane_large_b cut = plane_large_b_certify(1, 1e-3, 20, 40, 1);
  BOOST_TEST(cut.count[static_cast<size_t>(plane_kind::undecided)] > 0);
  BOOST_TEST(!cut.certified);
  plane_options o;
  o.region = 1;
  set_plane_set(o, "1e-3", "20", "inf");
  o.bnb.max_boxes = 40;
  BOOST_TEST(!plane_certify(o).certified);
}

// The checker on a chart-only certificate of region 2 from b = 1000, edited: each edit is refused at its item.
BOOST_AUTO_TEST_CASE(the_checker_refuses_a_tampered_chart) {
  plane_options o;
  o.region = 2;
  set_plane_set(o, "1e-3", "1000", "inf");
  o.threads = 2;
  const plane_result r = plane_certify(o);
  BOOST_TEST_REQUIRE(r.certified);
  BOOST_TEST_REQUIRE(r.large_b.has_value());
  const json::value original = plane_json(r, true);
  BOOST_TEST(check_document(original).ok(), check_document(original).detail);
  const auto tampered = [&](auto change) {
    json::value j = json::parse(original.dump());
    change(*j.edit_object());
    const check_result c = check_document(j);
    BOOST_TEST_MESSAGE(check_item_text(c.failed) << ": " << c.detail);
    return c.failed;
  };
  const auto chart = [](json::object& o) -> json::object& {
    for (auto& [k, v] : o)
      if (k == "large_b") return *v.edit_object();
    throw std::logic_error("no large_b");
  };
  const auto boxes = [&](json::object& o) -> json::array& {
    for (auto& [k, v] : chart(o))
      if (k == "box_list") return *v.edit_array();
    throw std::logic_error("no box_list");
  };
  const auto set_key = [](json::object& o, const std::string& key, json::value v) {
    for (auto& [k, x] : o)
      if (k == key) x = v;
  };
  BOOST_TEST((tampered([&](json::object& o) {
               for (auto& b : boxes(o))
                 if (*b.find("kind")->as_string() == "outside") { set_key(*b.edit_object(), "kind", "stable"); break; }
             }) == check_item::plane_box));
  BOOST_TEST((tampered([&](json::object& o) {
               for (auto& b : boxes(o))
                 if (*b.find("kind")->as_string() == "excluded") { set_key(*b.edit_object(), "kind", "stable"); break; }
             }) == check_item::plane_box));
  BOOST_TEST((tampered([&](json::object& o) { boxes(o).erase(boxes(o).begin() + 3); }) == check_item::plane_cover));
  BOOST_TEST((tampered([&](json::object& o) { set_key(chart(o), "b_from_exact", exact_hex(mp_real(999.0))); }) == check_item::format));
  BOOST_TEST((tampered([&](json::object& o) { set_key(chart(o), "verdict", "undecided"); }) == check_item::verdict));
  BOOST_TEST((tampered([&](json::object& o) {
               for (auto& b : boxes(o)) {
                 set_key(*b.edit_object(), "tau", json::object{{"lo", exact_hex(mp_real(0x1p-80))}, {"hi", *b.find("tau")->find("hi")->as_string()}});
                 break;
               }
             }) == check_item::format));
  BOOST_TEST((tampered([&](json::object& o) {
               for (auto it = o.begin(); it != o.end(); ++it)
                 if (it->first == "large_b") { o.erase(it); break; }
             }) == check_item::format));
  BOOST_TEST((tampered([&](json::object& o) {
               for (auto& [k, v] : o)
                 if (k == "set_exact") set_key(*v.edit_object(), "b_max", exact_hex(mp_real(2000.0)));
             }) != check_item::none));
  // the whole chart as two excluded boxes (each has a corner in S and one outside): wider than the border
  // resolution, so not proved again, whatever counts and areas are written beside them
  BOOST_TEST((tampered([&](json::object& o) {
               json::array& list = boxes(o);
               const std::string hi = exact_hex(mp_real(r.large_b->chart.beta.upper()));
               list = json::array{json::object{{"inv_b", json::object{{"lo", "0x0p+0"}, {"hi", hi}}}, {"tau", json::object{{"lo", "0x0p+0"}, {"hi", "0x8p-4"}}}, {"kind", "excluded"}},
                                  json::object{{"inv_b", json::object{{"lo", "0x0p+0"}, {"hi", hi}}}, {"tau", json::object{{"lo", "0x8p-4"}, {"hi", "0x1p+0"}}}, {"kind", "excluded"}}};
             }) == check_item::plane_box));
  // sets diskcert plane does not make: eta <= 0, or b_min = b_max (no boxes, yet a segment of S)
  BOOST_TEST((tampered([&](json::object& o) {
               for (auto& [k, v] : o)
                 if (k == "set_exact") set_key(*v.edit_object(), "eta", exact_hex(mp_real(-1.0)));
             }) == check_item::format));
  BOOST_TEST((tampered([&](json::object& o) {
               for (auto& [k, v] : o)
                 if (k == "set_exact") {
                   set_key(*v.edit_object(), "b_min", exact_hex(mp_real(5.0)));
                   set_key(*v.edit_object(), "b_max", exact_hex(mp_real(5.0)));
                 }
             }) == check_item::format));
}

// A plane claim to b = infinity through prove and check: its report's large_b block must be its box list's.
BOOST_AUTO_TEST_CASE(a_plane_claim_to_infinity_is_proved_and_rechecked) {
  const std::string dir = testing_support::temp_dir("plane_claim_inf");
  std::ofstream(dir + "/region3-plane-far.claim") << "claim: plane\nregion: 3\nb_min: 1000\nb_max: inf\nsource: test\n";
  const auto r = testing_support::run({"prove", dir + "/region3-plane-far.claim", "--out", dir + "/rep", "--threads", "2"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err + r.out);
  const std::string report = dir + "/rep/region3-plane-far.json";
  BOOST_TEST(check_file(report).ok(), check_file(report).detail);
  const std::string original = testing_support::file_text(report);
  json::value j = json::parse(original);
  for (auto& [k, v] : *j.edit_object())
    if (k == "certificate")
      for (auto& [k2, v2] : *v.edit_object())
        if (k2 == "large_b")
          for (auto& [k3, v3] : *v2.edit_object())
            if (k3 == "evaluated") v3 = 1;
  std::ofstream(report) << j.dump();
  BOOST_TEST((check_file(report).failed == check_item::verdict), check_file(report).detail);
  std::ofstream(report) << original;
}

BOOST_AUTO_TEST_CASE(the_plane_command_to_infinity) {
  const auto r = testing_support::run({"plane", "--region", "3", "--b-min", "20", "--b-max", "inf", "--format", "json", "--threads", "2"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const json::value j = json::parse(r.out);
  BOOST_TEST(*j.find("verdict")->as_string() == "certified");
  BOOST_TEST(*j.find("large_b")->find("verdict")->as_string() == "certified");
  BOOST_TEST(j.find("rectangle")->is_null());
  BOOST_TEST(*j.find("set")->find("b_max")->as_string() == "inf");
  const std::string dir = testing_support::temp_dir("plane_inf");
  BOOST_TEST(testing_support::run({"plane", "--region", "1", "--b-max", "inf", "--tiles", "2", "--tile", "0", "--out", dir}).code == 2);
  BOOST_TEST(testing_support::run({"plane", "--region", "1", "--b-min", "30", "--b-max", "20"}).code == 2);
}
