// The two-dimensional branch and bound (plane/plane_bnb.hpp) on synthetic functions with known answers:
// a zero curve that is a graph over a (one chain, certified), a closed zero curve (never certified as a
// graph: its vertical tangents stay undecided), the boundary of S (excluded boxes only where it passes,
// outside boxes only where |A| > 1 - eta), a resonance line; and the cover is an exact tiling.
#define BOOST_TEST_MODULE plane
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <regex>
#include <tuple>

#include "check/plane_reader.hpp"
#include "check/checker.hpp"
#include "verify/plane_cover.hpp"
#include "plane/merge.hpp"
#include "report/plane_report.hpp"
#include "plane/plane.hpp"
#include "json/json.hpp"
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
    return {boost::numeric::intersect(phi(a, b), phi(ma, mb) + da * (a - ma) + db * (b - mb)), da, db, phi(ma, mb)};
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

std::vector<cover_box> as_cover(const std::vector<plane_box<I>>& v) {
  std::vector<cover_box> c;
  for (const auto& x : v) c.push_back({x.a.lower(), x.a.upper(), x.b.lower(), x.b.upper()});
  return c;
}

// the boxes tile [0, 1] x [0.25, 1] exactly
void expect_tiling(const std::vector<plane_box<I>>& v) {
  const plane_cover_result r = check_plane_cover(as_cover(v), {0, 1, 0.25, 1});
  BOOST_TEST((r.status == plane_cover_status::tiles), plane_cover_text(r.status) << " at a = " << r.a << ", b = " << r.b);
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

// Several columns on several threads sharing one stack: the same boxes (as a set) and the same counts
// of evaluated boxes as each column alone, whatever the thread count; an exception in one box stops
// every thread and is rethrown (one not derived from std::exception: those are failed evaluations, caught
// per box).
BOOST_AUTO_TEST_CASE(columns_on_several_threads_give_the_boxes_of_each_column_alone) {
  synthetic f;
  f.phi = [](const I& a, const I& b) { return b - (I(0.5) + I(0.2) * sin(I(3) * a)); };
  f.phi_a = [](const I& a, const I&) { return -(I(0.6) * cos(I(3) * a)); };
  f.phi_b = [](const I&, const I&) { return I(1); };
  f.alpha = half;
  plane_bnb_options o;
  o.min_a_width = 1e-4;
  o.min_b_rel_width = 1e-4;
  const std::vector<I> cols = {I(0, 0.25), I(0.25, 0.5), I(0.5, 0.75), I(0.75, 1)};
  const auto key = [](const plane_box<I>& x) { return std::make_tuple(x.a.lower(), x.b.lower(), x.a.upper(), x.b.upper(), static_cast<int>(x.kind)); };
  std::vector<std::tuple<double, double, double, double, int>> alone;
  std::vector<long> alone_evaluated;
  for (const auto& c : cols) {
    long n = 0;
    for (const auto& x : plane_branch_and_bound(f, c, I(0.25, 1), o, n)) alone.push_back(key(x));
    alone_evaluated.push_back(n);
  }
  std::sort(alone.begin(), alone.end());
  for (int threads : {1, 3}) {
    std::vector<long> evaluated;
    const auto out = plane_branch_and_bound_columns(f, cols, I(0.25, 1), o, threads, evaluated);
    BOOST_TEST_REQUIRE(out.size() == cols.size());
    std::vector<std::tuple<double, double, double, double, int>> together;
    for (size_t k = 0; k < out.size(); ++k)
      for (const auto& x : out[k]) {
        together.push_back(key(x));
        BOOST_TEST((cols[k].lower() <= x.a.lower() && x.a.upper() <= cols[k].upper()));
      }
    std::sort(together.begin(), together.end());
    BOOST_TEST((together == alone), threads << " threads");
    BOOST_TEST((evaluated == alone_evaluated), threads << " threads");
  }
  synthetic g = f;
  g.phi = [](const I& a, const I& b) {
    if (a.lower() <= 0.605 && 0.605 <= a.upper()) throw 42;  // not a failed evaluation (those are std::exception, caught per box)
    return b - (I(0.5) + I(0.2) * sin(I(3) * a));
  };
  std::vector<long> evaluated;
  BOOST_CHECK_THROW(plane_branch_and_bound_columns(g, cols, I(0.25, 1), o, 3, evaluated), int);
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

// A box whose delta enclosure contains 0 (a loose, valid enclosure, as wide boxes give) while d delta/db
// excludes it: delta is monotone on every vertical line, so equal certified signs on the bottom and top
// edges prove it stable, with the hull of the edges as its enclosure; an edge that meets 0 leaves it
// undecided; opposite signs make it a zero_curve box.
struct loose_box_function {
  I bottom, top;
  I first_approximation(const I&, const I&) const { return I(0.5); }
  plane_enclosure<I> delta(const I&, const I&) const { return {I(-1, 1), I(-1, 1), I(-0.54, -0.46), I(0.025)}; }
  I delta_edge(const I&, const I& b) const { return b.lower() < 0.35 ? bottom : top; }
};

BOOST_AUTO_TEST_CASE(a_box_monotone_in_b_is_decided_by_its_edges) {
  const auto at = [](I bottom, I top) { return detail::classify(loose_box_function{bottom, top}, I(0.45, 0.55), I(0.33, 0.37), plane_bnb_options{}); };
  const plane_box<I> same = at(I(0.03, 0.04), I(0.01, 0.02));
  BOOST_TEST((same.kind == plane_kind::stable));
  BOOST_TEST(same.by_edges);
  BOOST_TEST((same.value.lower() == 0.01 && same.value.upper() == 0.04));
  const plane_box<I> meets = at(I(0.03, 0.04), I(-0.01, 0.02));
  BOOST_TEST((meets.kind == plane_kind::undecided));
  BOOST_TEST(meets.monotone);
  const plane_box<I> opposite = at(I(0.03, 0.04), I(-0.02, -0.01));
  BOOST_TEST((opposite.kind == plane_kind::zero_curve));
  BOOST_TEST(opposite.bottom_sign == 1);
  // the estimate of where the curve passes: 0.35 + 0.025 / 0.5, within (1 / 0.46) 0.05 of it
  BOOST_TEST(meets.curve_b == 0.35 + 0.025 / 0.5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(meets.curve_span == 0.05 / 0.46, boost::test_tools::tolerance(1e-12));
}

// The command: its JSON keys (a contract), exit 0 on a certified set, 2 on bad input; and on the disk's
// own functions a small set is certified with no undecided box.
BOOST_AUTO_TEST_CASE(the_plane_command) {
  const auto r = testing_support::run({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const json::value j = json::parse(r.out);
  for (const char* k : {"region", "set", "boxes", "undecided_boxes", "chains", "area", "verdict", "seconds"}) BOOST_TEST(j.find(k) != nullptr, k);
  BOOST_TEST(*j.find("verdict")->as_string() == "certified");
  for (const char* k : {"certified_stable", "stable", "zero_curve", "resonance", "excluded", "outside", "undecided"}) BOOST_TEST(j.find("area")->find(k) != nullptr, k);
  // the decimal inputs are enclosed from their strings so that S only grows: b_min = 0.1 (whose nearest
  // double lies above 0.1) starts the rectangle at or below 0.1
  const auto r2 = testing_support::run({"plane", "--region", "1", "--b-min", "0.1", "--b-max", "0.101", "--format", "json"});
  BOOST_TEST_REQUIRE(r2.code == 0, r2.err);
  const std::string lo = *json::parse(r2.out).find("rectangle")->find("b")->find("lo")->as_string();
  BOOST_TEST(std::strtod(lo.c_str(), nullptr) < 0.1);
  // the text's S lies inside the set certified (set_exact): its eta and b_min at or above, its b_max at or
  // below (decimals whose 6-digit nearest roundings would fall on the wrong side)
  const std::vector<std::string> set3 = {"plane", "--region", "1", "--b-min", "0.1000004", "--b-max", "0.1010006"};
  auto json3 = set3;
  json3.insert(json3.end(), {"--format", "json"});
  const auto r3j = testing_support::run(json3);
  BOOST_TEST_REQUIRE(r3j.code == 0, r3j.err);
  const json::value doc3 = json::parse(r3j.out);
  const json::value& exact = *doc3.find("set_exact");
  const auto exact_of = [&](const char* k) { return std::strtod(exact.find(k)->as_string()->c_str(), nullptr); };
  const auto r3 = testing_support::run(set3);
  BOOST_TEST_REQUIRE(r3.code == 0, r3.err);
  std::smatch m;
  BOOST_TEST_REQUIRE(std::regex_search(r3.out, m, std::regex(R"(S = \{\|A\| <= 1 - ([0-9.e+-]+), ([0-9.e+-]+) <= b <= ([0-9.e+-]+)\})")), r3.out);
  BOOST_TEST(std::strtod(m[1].str().c_str(), nullptr) >= exact_of("eta"));
  BOOST_TEST(std::strtod(m[2].str().c_str(), nullptr) >= exact_of("b_min"));
  BOOST_TEST(std::strtod(m[3].str().c_str(), nullptr) <= exact_of("b_max"));
  for (const auto& bad : std::vector<std::vector<std::string>>{{"plane"}, {"plane", "--region", "0"}, {"plane", "--region", "1", "--eta", "2"},
                                                                {"plane", "--region", "1", "--b-min", "5", "--b-max", "1"},
                                                                {"plane", "--region", "1", "--format", "xml"}})
    BOOST_TEST(testing_support::run(bad).code == 2, bad.back());
}

// The exact cover check: a tiling passes; one box missing, one end shifted by one ulp (a gap or an
// overlap), a box leaving the rectangle, a duplicated box, an empty box: each refused with its reason.
BOOST_AUTO_TEST_CASE(the_cover_check_refuses_a_missing_or_shifted_box) {
  const cover_box R{0, 1, 0.25, 1};
  std::vector<cover_box> t;
  // an irregular tiling: 7 columns, each cut at ends that are not dyadic
  const std::vector<double> ae = {0, 0.1, 0.3, 1.0 / 3, 0.5, 0.7, 0.9, 1};
  for (size_t i = 0; i + 1 < ae.size(); ++i) {
    std::vector<double> be = {0.25};
    for (int k = 1; k < static_cast<int>(i) + 2; ++k) be.push_back(0.25 + 0.75 * k / (i + 2.5));
    be.push_back(1);
    for (size_t k = 0; k + 1 < be.size(); ++k) t.push_back({ae[i], ae[i + 1], be[k], be[k + 1]});
  }
  BOOST_TEST((check_plane_cover(t, R).status == plane_cover_status::tiles));
  const auto with = [&](auto change) { auto u = t; change(u); return check_plane_cover(u, R).status; };
  BOOST_TEST((with([](auto& u) { u.erase(u.begin() + 5); }) == plane_cover_status::gap));
  BOOST_TEST((with([](auto& u) { u.pop_back(); }) == plane_cover_status::gap));
  BOOST_TEST((with([](auto& u) { u[6].b_hi = std::nextafter(u[6].b_hi, 0.0); }) == plane_cover_status::gap));
  BOOST_TEST((with([](auto& u) { u[6].b_hi = std::nextafter(u[6].b_hi, 2.0); }) == plane_cover_status::overlap));
  BOOST_TEST((with([](auto& u) { u[6].a_hi = std::nextafter(u[6].a_hi, 0.0); }) == plane_cover_status::gap));
  BOOST_TEST((with([](auto& u) { u[6].a_hi = std::nextafter(u[6].a_hi, 2.0); }) == plane_cover_status::overlap));
  BOOST_TEST((with([](auto& u) { u.push_back(u[3]); }) == plane_cover_status::overlap));
  BOOST_TEST((with([](auto& u) { u.back().a_hi = 1.5; }) == plane_cover_status::outside));
  BOOST_TEST((with([](auto& u) { u.push_back({0.2, 0.2, 0.3, 0.4}); }) == plane_cover_status::empty_box));
  // whole boxes shifted by one ulp in b: the chain breaks at both ends of the shifted box
  BOOST_TEST((with([](auto& u) { u[4].b_lo = std::nextafter(u[4].b_lo, 2.0); u[4].b_hi = std::nextafter(u[4].b_hi, 2.0); }) != plane_cover_status::tiles));
}

// Tiles: the tiles of a set, merged, give the same boxes as the untiled run; the certificates read back
// give the same merge; a missing tile, a repeated tile, a tile of another set, and one box end moved by
// one ulp are each refused.
BOOST_AUTO_TEST_CASE(tiles_merge_to_the_untiled_cover_and_a_broken_tile_set_is_refused) {
  plane_options o;
  o.region = 1;
  o.b_min = 0.3;
  o.b_max = 0.31;
  o.threads = 2;
  const plane_result whole = plane_certify(o);
  std::vector<plane_result> tiles;
  o.tiles = 3;
  for (o.tile = 0; o.tile < 3; ++o.tile) tiles.push_back(read_plane_certificate(json::parse(plane_json(plane_certify(o), true).dump())));
  const plane_merge_result m = plane_merge(tiles, 2);
  BOOST_TEST_REQUIRE(m.ok(), plane_merge_status_text(m.status));
  BOOST_TEST(m.merged.certified == whole.certified);
  BOOST_TEST(m.merged.count == whole.count);
  BOOST_TEST_REQUIRE(m.merged.boxes.size() == whole.boxes.size());
  for (size_t i = 0; i < whole.boxes.size(); ++i) {
    const auto &x = m.merged.boxes[i], &y = whole.boxes[i];
    BOOST_TEST((x.a.lower() == y.a.lower() && x.a.upper() == y.a.upper() && x.b.lower() == y.b.lower() && x.b.upper() == y.b.upper() && x.kind == y.kind));
    BOOST_TEST((x.kind != plane_kind::zero_curve || (x.bottom_sign == y.bottom_sign && x.meets_resonance == y.meets_resonance)));
  }
  const auto status = [&](auto change) { auto t = tiles; change(t); return plane_merge(t).status; };
  BOOST_TEST((status([](auto& t) { t.erase(t.begin() + 1); }) == plane_merge_status::missing_tile));
  BOOST_TEST((status([](auto& t) { t.pop_back(); }) == plane_merge_status::missing_tile));
  BOOST_TEST((status([](auto& t) { t.push_back(t[1]); }) == plane_merge_status::duplicate_tile));
  BOOST_TEST((status([](auto& t) { t[2].options.b_max = 0.32; }) == plane_merge_status::mixed_sets));
  BOOST_TEST((status([](auto& t) { t[0].tile_a = t[1].tile_a; }) == plane_merge_status::wrong_tile_range));
  BOOST_TEST((status([](auto& t) { auto& x = t[1].boxes[3]; x.b = I(x.b.lower(), std::nextafter(x.b.upper(), 1.0)); }) == plane_merge_status::cover_fails));
  BOOST_TEST((status([](auto& t) { auto& x = t[1].boxes[3]; x.a = I(std::nextafter(x.a.lower(), 0.0), x.a.upper()); }) == plane_merge_status::cover_fails));
  BOOST_TEST((status([](auto& t) { t[2].boxes.pop_back(); }) == plane_merge_status::cover_fails));
}

// The command: tiles written and merged through the command line; a missing tile exits 7.
BOOST_AUTO_TEST_CASE(the_plane_merge_command) {
  const std::string dir = testing_support::temp_dir("plane_tiles");
  for (const char* t : {"0", "1"})
    BOOST_TEST_REQUIRE(testing_support::run({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--tiles", "2", "--tile", t, "--out", dir}).code == 0);
  const auto r = testing_support::run({"plane", "merge", dir, "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err + r.out);
  BOOST_TEST(json::parse(r.out).find("merged_from_tiles")->as_integer().value_or(0) == 2);
  BOOST_TEST(std::filesystem::exists(dir + "/plane_region1.json"));
  std::filesystem::remove(dir + "/plane_region1_tile1of2.json");
  BOOST_TEST(testing_support::run({"plane", "merge", dir}).code == 7);
  BOOST_TEST(testing_support::run({"plane", "--region", "1", "--tiles", "2", "--tile", "2", "--out", dir}).code == 2);
  BOOST_TEST(testing_support::run({"plane", "--region", "1", "--tiles", "2", "--tile", "0"}).code == 2);
  BOOST_TEST(testing_support::run({"plane", "merge", dir + "/nothing"}).code == 2);
}

// A mutated function never gives a false certificate: on phi = (b - g(a)) (1.2 - b) + c, g = 0.5 +
// 0.2 sin 3a, for several c, the zero_curve boxes hold the zero of phi + c on their middle vertical and
// the stable boxes miss it.
BOOST_AUTO_TEST_CASE(a_shifted_function_is_covered_truly) {
  for (double c : {0.0, 0.05, -0.05, 0.1}) {
    synthetic f;
    const auto g = [](const I& a) { return I(0.5) + I(0.2) * sin(I(3) * a); };
    f.phi = [c, g](const I& a, const I& b) { return (b - g(a)) * (I(1.2) - b) + I(c); };
    f.phi_a = [](const I& a, const I& b) { return -(I(0.6) * cos(I(3) * a)) * (I(1.2) - b); };
    f.phi_b = [g](const I& a, const I& b) { return I(1.2) + g(a) - I(2) * b; };
    f.alpha = half;
    const auto w = cover(f);
    expect_tiling(w);
    BOOST_TEST(count(w, plane_kind::zero_curve) > 0);
    for (const auto& x : w) {
      const double m = boost::numeric::median(x.a), gm = 0.5 + 0.2 * std::sin(3 * m);
      const double r = ((1.2 + gm) - std::sqrt((1.2 - gm) * (1.2 - gm) + 4 * c)) / 2;  // the zero below b = 0.85
      if (x.kind == plane_kind::zero_curve) BOOST_TEST((x.b.lower() < r && r < x.b.upper()), "c = " << c);
      if (x.kind == plane_kind::stable) BOOST_TEST(!(x.b.lower() <= r && r <= x.b.upper()), "c = " << c);
    }
  }
}

// The disk's delta with a constant added (a mutation of the model): the cover of a piece of region 1's
// dashed curve, rechecked box by box against delta + c (the checker's side), fails for every c tried and
// holds for c = 0; the cover computed for delta + c has other boxes.
struct shifted_disk {
  disk_plane_functions f;
  double c = 0;
  I first_approximation(const I& a, const I& b) const { return f.first_approximation(a, b); }
  plane_enclosure<I> delta(const I& a, const I& b) const {
    plane_enclosure<I> e = f.delta(a, b);
    e.value += I(c);
    e.at_mid += I(c);
    return e;
  }
  I delta_edge(const I& a, const I& b) const { return f.delta_edge(a, b) + I(c); }
};

BOOST_AUTO_TEST_CASE(a_mutated_delta_is_caught_box_by_box) {
  long n = 0;
  const I a(0.39, 0.44), b(0.85, 1.0);
  const auto v = plane_branch_and_bound(shifted_disk{}, a, b, plane_bnb_options{}, n);
  BOOST_TEST(count(v, plane_kind::undecided) == 0);
  BOOST_TEST(count(v, plane_kind::zero_curve) > 0);
  const auto all_hold = [&](double c) {
    return std::all_of(v.begin(), v.end(), [&](const auto& x) { return detail::verify_plane_box(shifted_disk{{}, c}, x, 1e-3); });
  };
  BOOST_TEST(all_hold(0));
  for (double c : {1.0, -1.0, 3.0}) {
    BOOST_TEST(!all_hold(c), "c = " << c);
    long m = 0;
    const auto w = plane_branch_and_bound(shifted_disk{{}, c}, a, b, plane_bnb_options{}, m);
    BOOST_TEST(!(w.size() == v.size() && std::equal(w.begin(), w.end(), v.begin(), [](const auto& x, const auto& y) {
                   return x.b.lower() == y.b.lower() && x.b.upper() == y.b.upper() && x.kind == y.kind;
                 })), "c = " << c);
  }
}

// A plane claim through prove and check: certified on a small set; the checker refuses a box list
// with a box's kind changed, a box removed, or a verdict changed.
BOOST_AUTO_TEST_CASE(a_plane_claim_is_proved_and_rechecked) {
  const std::string dir = testing_support::temp_dir("plane_claim");
  {
    std::ofstream f(dir + "/region1-plane-test.claim");
    f << "claim: plane\nregion: 1\nb_min: 0.3\nb_max: 0.31\nsource: test\n";
  }
  const auto r = testing_support::run({"prove", dir + "/region1-plane-test.claim", "--out", dir + "/rep", "--threads", "2"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err + r.out);
  const std::string report = dir + "/rep/region1-plane-test.json", boxes = dir + "/rep/region1-plane-test.boxes.json";
  BOOST_TEST(check_file(report).ok());
  const std::string original = testing_support::file_text(boxes);
  const auto tampered = [&](auto change) {
    json::value j = json::parse(original);
    change(j);
    std::ofstream(boxes) << j.dump();
    const check_result c = check_file(report);
    BOOST_TEST_MESSAGE(check_item_text(c.failed) << ": " << c.detail);
    return c.failed;
  };
  const auto list = [](json::value& j) -> json::array& { return *j.edit_object()->back().second.edit_array(); };
  BOOST_TEST((tampered([&](json::value& j) {
               for (auto& b : list(j))
                 if (*b.find("kind")->as_string() == "outside") { b.edit_object()->at(2).second = "excluded"; break; }
             }) == check_item::plane_box));
  BOOST_TEST((tampered([&](json::value& j) { list(j).erase(list(j).begin() + 7); }) == check_item::plane_cover));
  BOOST_TEST((tampered([&](json::value& j) {
               for (auto& [k, v] : *j.edit_object())
                 if (k == "verdict") v = "undecided";
             }) == check_item::verdict));
  std::ofstream(boxes) << original;
  BOOST_TEST(check_file(report).ok(), check_file(report).detail);
  // the claim file's own checks
  for (const char* bad : {"claim: plane\nregion: 1\nb_min: 2\nb_max: 1\n", "claim: plane\nregion: 1\npublished: 1.2\n", "claim: section\nregion: 1\neta: 1e-3\n"})
    BOOST_CHECK_THROW(parse_claim_text(bad, "x.claim"), input_error);
}

// Two wavy zero curves one above the other, delta = (b - g1(a)) (b - g2(a)): two chains, each a graph over the
// whole a-range; zero_curve boxes of different curves in neighbouring columns do not join (their b-ranges
// do not overlap and their bottom signs differ).
BOOST_AUTO_TEST_CASE(two_stacked_zero_curves_are_two_chains) {
  synthetic f;
  // g2 - g1 = 0.2 + 0.15 (sin(6a + 1) - sin 6a) >= 0.2 - 0.3 sin(1/2) > 0.05: the curves never meet
  const auto g1 = [](const I& a) { return I(0.5) + I(0.15) * sin(I(6) * a); };
  const auto g2 = [](const I& a) { return I(0.7) + I(0.15) * sin(I(6) * a + I(1)); };
  f.phi = [=](const I& a, const I& b) { return (b - g1(a)) * (b - g2(a)); };
  f.phi_a = [=](const I& a, const I& b) { return -(I(0.9) * cos(I(6) * a)) * (b - g2(a)) - (b - g1(a)) * (I(0.9) * cos(I(6) * a + I(1))); };
  f.phi_b = [=](const I& a, const I& b) { return I(2) * b - g1(a) - g2(a); };
  f.alpha = half;
  const auto v = cover(f);
  expect_tiling(v);
  BOOST_TEST(count(v, plane_kind::undecided) == 0);
  const auto chains = zero_curve_chains(v);
  BOOST_TEST_REQUIRE(chains.size() == 2u);
  for (const auto& c : chains) BOOST_TEST((c.graph && c.a_lo == 0.0 && c.a_hi == 1.0));
}

// The set's eta decides the boxes: a plane with eta = 1e-4 (not the default 1e-3) is searched with it, so every
// box is proved again with it (an outside box with 1 - 1e-3 < |A| <= 1 - 1e-4 would not be).
BOOST_AUTO_TEST_CASE(the_sets_eta_decides_the_boxes) {
  plane_options o;
  o.region = 2;
  set_plane_set(o, "1e-4", "0.05", "0.06");
  o.threads = 2;
  const plane_result r = plane_certify(o);
  BOOST_TEST(r.count[static_cast<size_t>(plane_kind::outside)] > 0);
  BOOST_TEST(!first_unproved_box(r, 2).has_value());
}
