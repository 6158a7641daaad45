// The two-dimensional branch and bound (plane/plane_bnb.hpp) on synthetic functions with known answers:
// a zero curve that is a graph over a (one chain, certified), a closed zero curve (never certified as a
// graph: its vertical tangents stay undecided), the boundary of S (excluded boxes only where it passes,
// outside boxes only where |A| > 1 - eta), a resonance line; and the cover is an exact tiling.
#define BOOST_TEST_MODULE plane
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <functional>

#include "plane/plane.hpp"
#include "report/json.hpp"
#include "test_support.hpp"

using namespace diskcert;

namespace {
using I = idouble;
// delta = phi(a, b) with its partial derivatives given as interval functions; A = alpha(a, b).
struct synthetic {
  std::function<I(const I&, const I&)> phi, phi_a, phi_b, alpha;
  I first_approximation(const I& a, const I& b) const { return alpha(a, b); }
  plane_enclosure<I> delta(const I& a, const I& b) const {
    const I ma(boost::numeric::median(a)), mb(boost::numeric::median(b));
    const I da = phi_a(a, b), db = phi_b(a, b);
    return {boost::numeric::intersect(phi(a, b), phi(ma, mb) + da * (a - ma) + db * (b - mb)), da, db};
  }
  I delta_edge(const I& a, const I& b) const {
    const I ma(boost::numeric::median(a));
    return boost::numeric::intersect(phi(a, b), phi(ma, b) + phi_a(a, b) * (a - ma));
  }
};

std::vector<plane_box<I>> cover(const synthetic& f, plane_bnb_options o = {}) {
  long n = 0;
  o.min_a_width = 1e-4;
  o.min_b_rel_width = 1e-4;
  return plane_branch_and_bound(f, I(0, 1), I(0.25, 1), o, n);
}

long count(const std::vector<plane_box<I>>& v, plane_kind k) {
  return std::count_if(v.begin(), v.end(), [&](const auto& x) { return x.kind == k; });
}

// the boxes tile [0, 1] x [0.25, 1]: total area exactly 0.75 (dyadic ends, exact sums) and no two overlap
void expect_tiling(const std::vector<plane_box<I>>& v) {
  double area = 0;
  for (const auto& x : v) area += (x.a.upper() - x.a.lower()) * (x.b.upper() - x.b.lower());
  BOOST_TEST(area == 0.75);
  for (size_t i = 0; i < v.size(); i += 97)
    for (size_t j = 0; j < v.size(); ++j)
      if (i != j) {
        const bool inner = v[i].a.lower() < v[j].a.upper() && v[j].a.lower() < v[i].a.upper() && v[i].b.lower() < v[j].b.upper() && v[j].b.lower() < v[i].b.upper();
        BOOST_TEST(!inner);
      }
}

const auto half = [](const I&, const I&) { return I(0.5); };
}  // namespace

BOOST_AUTO_TEST_CASE(a_zero_curve_that_is_a_graph_is_one_certified_chain) {
  synthetic f;
  f.phi = [](const I& a, const I& b) { return b - (I(0.5) + I(0.2) * sin(I(3) * a)); };
  f.phi_a = [](const I& a, const I&) { return -(I(0.6) * cos(I(3) * a)); };
  f.phi_b = [](const I&, const I&) { return I(1); };
  f.alpha = half;
  const auto v = cover(f);
  expect_tiling(v);
  BOOST_TEST(count(v, plane_kind::undecided) == 0);
  BOOST_TEST(count(v, plane_kind::zero_curve) > 0);
  const auto chains = zero_curve_chains(v);
  BOOST_TEST_REQUIRE(chains.size() == 1u);
  BOOST_TEST(chains[0].graph);
  BOOST_TEST(chains[0].a_lo == 0.0);
  BOOST_TEST(chains[0].a_hi == 1.0);
  // every zero_curve box holds the true curve; every stable box misses it
  for (const auto& x : v) {
    const double m = boost::numeric::median(x.a), g = 0.5 + 0.2 * std::sin(3 * m);
    if (x.kind == plane_kind::zero_curve) BOOST_TEST((x.b.lower() < g && g < x.b.upper()));
    if (x.kind == plane_kind::stable) BOOST_TEST(!(x.b.lower() <= g && g <= x.b.upper()));
  }
}

BOOST_AUTO_TEST_CASE(a_closed_zero_curve_is_never_certified_as_a_graph) {
  synthetic f;
  f.phi = [](const I& a, const I& b) { return sq(a - I(0.5)) + sq(b - I(0.6)) - I(0.04); };
  f.phi_a = [](const I& a, const I&) { return I(2) * (a - I(0.5)); };
  f.phi_b = [](const I&, const I& b) { return I(2) * (b - I(0.6)); };
  f.alpha = half;
  const auto v = cover(f);
  expect_tiling(v);
  // the boxes holding the vertical tangents (0.3, 0.6) and (0.7, 0.6) can be neither stable nor zero_curve
  int tangents = 0;
  for (const auto& x : v)
    for (double ta : {0.3, 0.7})
      if (x.a.lower() <= ta && ta <= x.a.upper() && x.b.lower() <= 0.6 && 0.6 <= x.b.upper()) {
        ++tangents;
        BOOST_TEST((x.kind == plane_kind::undecided));
      }
  BOOST_TEST(tangents >= 2);
  // every zero_curve box holds exactly one point of the circle on its middle vertical line
  for (const auto& x : v)
    if (x.kind == plane_kind::zero_curve) {
      const double m = boost::numeric::median(x.a), r2 = 0.04 - (m - 0.5) * (m - 0.5);
      int roots = 0;
      if (r2 > 0)
        for (double b : {0.6 - std::sqrt(r2), 0.6 + std::sqrt(r2)}) roots += x.b.lower() < b && b < x.b.upper();
      BOOST_TEST(roots == 1);
    }
  for (const auto& c : zero_curve_chains(v)) BOOST_TEST((c.a_lo > 0.29 && c.a_hi < 0.71));
}

BOOST_AUTO_TEST_CASE(the_boundary_of_s_and_a_resonance_line) {
  synthetic f;
  f.phi = [](const I&, const I&) { return I(1); };
  f.phi_a = [](const I&, const I&) { return I(0); };
  f.phi_b = [](const I&, const I&) { return I(0); };
  f.alpha = [](const I& a, const I& b) { return I(2) * a + b - I(1.1); };  // A = 0 on b = 1.1 - 2a; |A| = 1 - eta on two lines
  plane_bnb_options o;
  o.eta = 0.125;
  const auto v = cover(f, o);
  expect_tiling(v);
  BOOST_TEST(count(v, plane_kind::undecided) == 0);
  for (const auto& x : v) {
    const double lo = (I(2) * x.a + x.b - I(1.1)).lower(), hi = (I(2) * x.a + x.b - I(1.1)).upper();
    if (x.kind == plane_kind::outside) BOOST_TEST((lo > 0.875 || hi < -0.875));
    if (x.kind == plane_kind::excluded) BOOST_TEST(((lo <= 0.875 && 0.875 <= hi) || (lo <= -0.875 && -0.875 <= hi)));
    if (x.kind == plane_kind::resonance) BOOST_TEST((lo <= 0 && 0 <= hi));
    if (x.kind == plane_kind::stable) BOOST_TEST((lo > 0 || hi < 0));
  }
  BOOST_TEST(count(v, plane_kind::resonance) > 0);
  BOOST_TEST(count(v, plane_kind::excluded) > 0);
  BOOST_TEST(count(v, plane_kind::outside) > 0);
}

// A box the zero set does not cross from bottom to top: its delta enclosure contains 0 and d delta/db
// excludes it, but both edges are positive (a loose, valid enclosure, as wide boxes give).  It is no
// zero_curve box; it is left to be split, along a.
struct loose_box_function {
  I first_approximation(const I&, const I&) const { return I(0.5); }
  plane_enclosure<I> delta(const I&, const I&) const { return {I(-1, 1), I(-1, 1), I(-0.54, -0.46)}; }
  I delta_edge(const I&, const I& b) const { return b.lower() < 0.35 ? I(0.03, 0.04) : I(0.01, 0.02); }
};

BOOST_AUTO_TEST_CASE(a_box_with_equal_edge_signs_is_not_a_zero_curve_box) {
  const plane_box<I> x = detail::classify(loose_box_function{}, I(0.45, 0.55), I(0.33, 0.37), plane_bnb_options{}, false);
  BOOST_TEST((x.kind == plane_kind::undecided));
  BOOST_TEST(x.narrow);
}

// The command: its JSON keys (a contract), exit 0 on a certified set, 2 on bad input; and on the disk's
// own functions a small set is certified with no undecided box.
BOOST_AUTO_TEST_CASE(the_plane_command) {
  const auto r = testing_support::run({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const json::value j = json::parse(r.out);
  for (const char* k : {"region", "set", "boxes", "undecided_boxes", "chains", "area", "verdict", "seconds"}) BOOST_TEST(j.find(k) != nullptr, k);
  BOOST_TEST(*j.find("verdict")->as_string() == "certified");
  for (const char* k : {"stable", "zero_curve", "resonance", "excluded", "outside", "undecided"}) BOOST_TEST(j.find("area")->find(k) != nullptr, k);
  // the decimal inputs are enclosed from their strings so that S only grows: b_min = 0.1 (whose nearest
  // double lies above 0.1) starts the rectangle at or below 0.1
  const auto r2 = testing_support::run({"plane", "--region", "1", "--b-min", "0.1", "--b-max", "0.101", "--format", "json"});
  BOOST_TEST_REQUIRE(r2.code == 0, r2.err);
  const std::string lo = *json::parse(r2.out).find("rectangle")->find("b")->find("lo")->as_string();
  BOOST_TEST(std::strtod(lo.c_str(), nullptr) < 0.1);
  for (const auto& bad : std::vector<std::vector<std::string>>{{"plane"}, {"plane", "--region", "0"}, {"plane", "--region", "1", "--eta", "2"},
                                                                {"plane", "--region", "1", "--b-min", "5", "--b-max", "1"},
                                                                {"plane", "--region", "1", "--format", "xml"}})
    BOOST_TEST(testing_support::run(bad).code == 2, bad.back());
}
