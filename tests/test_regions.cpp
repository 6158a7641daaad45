// Many regions at once (src/regions/regions.hpp, diskcert regions): two large regions' rows against the
// independent 60-digit reference (tests/reference_model.hpp) and against the law of l -> infinity that
// doc/regions.md derives; the regions certificate rechecked and its mutations refused (a row's bracket,
// verdict or count, the totals, a row dropped or swapped, the tile, the route change, a dashed
// certificate where none can be); the tiles share out the regions exactly; the limit at eps = 1/2 of the
// scaled map; the small-b tail of regions 100 and 300; a special point outside the elliptic part not
// located; the command, its tiles and their merge; a claim's certificate that changes route elsewhere than
// at b = 20 refused; a row's tails stated inward.
#define BOOST_TEST_MODULE regions
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "check/checker.hpp"
#include "interval/decimal.hpp"
#include "json/json.hpp"
#include "map/scaled_map.hpp"
#include "records/regions_record.hpp"
#include "regions/regions.hpp"
#include "verify/small_b_tail.hpp"
#include "report/certificate.hpp"
#include "report/regions_report.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"
#include "util/input.hpp"

using namespace diskcert;
namespace fs = std::filesystem;

namespace std {
inline ostream& operator<<(ostream& o, diskcert::check_item i) { return o << diskcert::check_item_text(i); }
}  // namespace std

namespace {

// Regions 30 and 50: tile 0 of 20 of 30..50 (computed once for the cases that read it).
const regions_result& large_regions() {
  static const regions_result r = [] {
    regions_options o;
    o.from = 30;
    o.to = 50;
    o.tiles = 20;
    o.tile = 0;
    o.threads = 2;
    o.published = read_published(default_published_path());
    return certify_regions(o);
  }();
  return r;
}
const json::value& large_document() {
  static const json::value d = regions_json(large_regions());
  return d;
}
// Regions 3 and 5 (tile 0 of 2 of 3..5): a certificate that is quick to recheck, for its edits.
const json::value& small_document() {
  static const json::value d = [] {
    regions_options o;
    o.from = 3;
    o.to = 5;
    o.tiles = 2;
    o.threads = 2;
    o.published = read_published(default_published_path());  // region 3's published ends are compared
    return regions_json(certify_regions(o));
  }();
  return d;
}

check_options two_threads() {
  check_options o;
  o.threads = 2;
  return o;
}
check_item check_of(const json::value& doc) { return check_document(json::parse(doc.dump(-1)), two_threads()).failed; }

// A deep copy to edit (json values share their objects).
json::value copy(const json::value& v) { return json::parse(v.dump(-1)); }

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("diskcert-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const certified_root& zero(const certify_result& r, curve_fn f) {
  for (const auto& z : r.roots)
    if (z.kind == f) return z;
  throw std::logic_error("no zero of that function");
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_tiles_share_out_the_regions_exactly) {
  std::mt19937 gen(7);
  for (int k = 0; k < 200; ++k) {
    const int from = 1 + static_cast<int>(gen() % 100), to = from + static_cast<int>(gen() % 60), tiles = 1 + static_cast<int>(gen() % 12);
    std::multiset<int> all;
    for (int t = 0; t < tiles; ++t)
      for (int l : regions_of_tile(from, to, t, tiles)) all.insert(l);
    BOOST_TEST_REQUIRE(all.size() == static_cast<size_t>(to - from + 1));
    int l = from;
    for (int x : all) BOOST_TEST(x == l++);
  }
  BOOST_CHECK_THROW(regions_of_tile(3, 2, 0, 1), std::invalid_argument);
  BOOST_CHECK_THROW(regions_of_tile(1, 2, 2, 2), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(two_large_regions_against_the_reference) {
  const regions_result& r = large_regions();
  BOOST_TEST_REQUIRE(r.rows.size() == 2u);
  for (const auto& row : r.rows) {
    const int l = row.region;
    BOOST_TEST_MESSAGE("region " << l << ": " << row.seconds << " s");
    BOOST_TEST(row.curve.whole_curve_certified);
    BOOST_TEST(row.curve.sections.size() == 1u);
    BOOST_TEST(row.curve.map_boxes_from == regions_map_boxes_from(l));
    for (const curve_fn f : {curve_fn::left, curve_fn::right, curve_fn::delta}) {
      const certified_root& c = zero(row.curve, f);
      BOOST_TEST((c.exists && c.unique));
      // the independent reference sees the same sign change across the bracket, widened by 1e-35
      const auto g = [&](const std::string& b) {
        const auto v = reference::on_resonance(l, b);
        return f == curve_fn::left ? v.delta + v.rho : (f == curve_fn::right ? v.delta - v.rho : v.delta);
      };
      const reference::real lo = reference::real(decimal_down(c.lo, 60)) - reference::real("1e-35");
      const reference::real hi = reference::real(decimal_up(c.hi, 60)) + reference::real("1e-35");
      const auto glo = g(lo.str(60)), ghi = g(hi.str(60));
      BOOST_TEST(glo * ghi < 0, "region " << l << " " << curve_fn_name(f) << ": reference signs " << glo.str(5) << " " << ghi.str(5));
    }
    // the law of l -> infinity (doc/regions.md): l b = 4/pi + c/l + O(1/l^2), c = (8 theta + 4 x)/pi^2,
    // theta = atan(1/2)/2, x = -16/25 at the left end and -41/90 at the right
    const double theta = std::atan(0.5) / 2, pi = M_PI;
    for (const auto& [f, x] : {std::pair{curve_fn::left, -16.0 / 25}, std::pair{curve_fn::right, -41.0 / 90}}) {
      const double b = mpfr_get_d(zero(row.curve, f).lo.get(), MPFR_RNDN);
      const double law = 4 / pi + (8 * theta + 4 * x) / (pi * pi) / l;
      BOOST_TEST(std::abs(l * b - law) < 0.2 / (static_cast<double>(l) * l), "region " << l << ": l b = " << l * b << ", law " << law);
    }
    // the sixth-order verdicts of the ends
    BOOST_TEST(stability_text(zero(row.curve, curve_fn::left).higher_order->verdict) == std::string("stable"));
    BOOST_TEST(stability_text(zero(row.curve, curve_fn::right).higher_order->verdict) == std::string("unstable"));
  }
}

// The tails' reach in a row is rounded inward: b1 and b_from that are not short decimals.
BOOST_AUTO_TEST_CASE(a_rows_tails_are_stated_inward) {
  certify_result r;
  r.tail = small_b_tail{};
  r.tail->b1 = std::ldexp(1.0, -40);
  r.large_tail = large_b_tail{};
  r.large_tail->b_from = std::nextafter(20.0, 21.0);
  const json::value row = region_row_json(r, nullptr);
  testing_support::mp x(200);
  mpfr_set_str(x.v, row.peek("small_b_tail_to")->as_string()->c_str(), 10, MPFR_RNDN);
  BOOST_TEST(mpfr_cmp_d(x.v, r.tail->b1) <= 0);
  mpfr_set_str(x.v, row.peek("large_b_tail_from")->as_string()->c_str(), 10, MPFR_RNDN);
  BOOST_TEST(mpfr_cmp_d(x.v, r.large_tail->b_from) >= 0);
}

BOOST_AUTO_TEST_CASE(the_regions_certificate_is_rechecked) {
  const json::value& doc = large_document();
  const check_result c = check_document(json::parse(doc.dump(-1)), two_threads());
  BOOST_TEST(c.ok(), check_item_text(c.failed) << ": " << c.detail);
  const json::value& totals = *doc.peek("totals");
  BOOST_TEST(totals.peek("rows")->as_integer().value() == 2);
  BOOST_TEST(totals.peek("left_end_stable_right_end_unstable")->as_integer().value() == 2);
}

BOOST_AUTO_TEST_CASE(edited_regions_certificates_are_refused) {
  const json::value& doc = small_document();
  BOOST_TEST_REQUIRE(check_of(doc) == check_item::none);
  const auto row0 = [](json::value& d) -> json::value& { return (*d.edit("rows")->edit_array())[0]; };
  {  // a digit of a bracket of the row
    json::value d = copy(doc);
    json::value& z = (*row0(d).edit("row")->edit("zeros")->edit_array())[0];
    std::string lo = *z.peek("b")->peek("lo")->as_string();
    lo[4] = lo[4] == '9' ? '8' : static_cast<char>(lo[4] + 1);
    *z.edit("b")->edit("lo") = lo;
    BOOST_TEST(check_of(d) == check_item::derived);
  }
  {  // the left end's sixth-order verdict
    json::value d = copy(doc);
    for (auto& z : *row0(d).edit("row")->edit("zeros")->edit_array())
      if (*z.peek("function")->as_string() == "left") *z.edit("sixth_order") = "unstable";
    BOOST_TEST(check_of(d) == check_item::derived);
  }
  {  // the number of sections
    json::value d = copy(doc);
    *row0(d).edit("row")->edit("sections") = 2;
    BOOST_TEST(check_of(d) == check_item::derived);
  }
  {  // the totals
    json::value d = copy(doc);
    *d.edit("totals")->edit("exactly_one_section") = 3;
    BOOST_TEST(check_of(d) == check_item::derived);
  }
  {  // a row dropped
    json::value d = copy(doc);
    d.edit("rows")->edit_array()->pop_back();
    BOOST_TEST(check_of(d) == check_item::structure);
  }
  {  // the rows swapped: each is then another region's
    json::value d = copy(doc);
    auto& rows = *d.edit("rows")->edit_array();
    std::swap(rows[0], rows[1]);
    BOOST_TEST(check_of(d) == check_item::region);
  }
  {  // the tile: tile 1 of 2 of 3..5 is region 4 alone
    json::value d = copy(doc);
    *d.edit("tile")->edit("index") = 1;
    BOOST_TEST(check_of(d) == check_item::structure);
  }
  {  // the route change moved above the map route's first box
    json::value d = copy(doc);
    *row0(d).edit("certificate")->edit("map_boxes_from_exact") = "0x1p+3";
    BOOST_TEST(check_of(d) == check_item::box);
  }
  {  // the route change moved below the paper route's last box, the row made to match
    json::value d = copy(doc);
    *row0(d).edit("certificate")->edit("map_boxes_from_exact") = "0x1p+0";
    *row0(d).edit("row")->edit("map_boxes_from") = "1";
    BOOST_TEST(check_of(d) == check_item::box);
  }
  {  // provenance of the wrong type
    json::value d = copy(doc);
    *row0(d).edit("seconds") = "two sections";
    BOOST_TEST(check_of(d) == check_item::format);
  }
  {  // a dashed certificate for a region this release does not follow (region 30)
    json::value large_copy = copy(large_document());
    *(*large_copy.edit("rows")->edit_array())[0].edit("dashed") = json::object{{"certificate", "dashed"}, {"region", 30}};
    BOOST_TEST(check_of(large_copy) == check_item::region);
  }
  {  // a row whose certificate is region 3's curve on (0, 20] only, its row and totals made to match it
    certify_options c;
    c.region = 3;
    c.range_lo = "0";
    c.range_hi = "20";
    c.higher_order = true;
    c.threads = 2;
    c.map_boxes_from = regions_map_boxes_from(3);
    c.published = read_published(default_published_path());
    const certify_result short_curve = certify_region(c);
    json::value d = copy(doc);
    *row0(d).edit("certificate") = certify_json(short_curve);
    *row0(d).edit("row") = region_row_json(short_curve, nullptr);
    std::vector<json::value> rows;
    for (const auto& e : *d.peek("rows")->as_array()) rows.push_back(*e.peek("row"));
    *d.edit("totals") = regions_totals_json(rows);
    BOOST_TEST(check_of(d) == check_item::range);
  }
  {  // a field nobody derives
    json::value d = copy(doc);
    row0(d).edit("row")->edit_object()->emplace_back("all_regions_proved", true);
    BOOST_TEST(check_of(d) == check_item::derived);
    json::value e = copy(doc);
    e.edit_object()->emplace_back("every_l", true);
    BOOST_TEST(check_of(e) == check_item::unchecked_field);
  }
}

// The derivation of doc/regions.md: the part of the flight's phase that grows like a carries the factor
// 1 - 4 eps^2, so at eps = 1/2 the scaled invariants fall like 1/a (a delta/(ab)^2 -> 73/160, a rho/(ab)^2
// -> 9/160), and elsewhere tend to (1 - 4 eps^2)(3/4 + eps^2/2) and |1 - 4 eps^2|/4.
BOOST_AUTO_TEST_CASE(the_scaled_invariants_as_l_grows) {
  for (const int l : {1000, 100000}) {
    const auto v = scaled_curve_invariants<idouble>(l, idouble(0.5), 3);
    const double tol = 30.0 / l;
    BOOST_TEST(std::abs(median(v.delta_scaled * v.a) - 73.0 / 160) < tol);
    BOOST_TEST(std::abs(median(v.rho_scaled * v.a) - 9.0 / 160) < tol);
    for (const double e : {0.1, 0.3, 0.45}) {
      const auto w = scaled_curve_invariants<idouble>(l, idouble(e), 3);
      const double u = 1 - 4 * e * e;
      BOOST_TEST(std::abs(median(w.delta_scaled) - u * (0.75 + e * e / 2)) < tol, "eps " << e << " l " << l);
      BOOST_TEST(std::abs(median(w.rho_scaled) - u / 4) < tol, "eps " << e << " l " << l);
    }
  }
}

// The small-b tail of large regions: its slopes grow like l^2, so its b1 falls like 1/l^2 (to 2^-40).
BOOST_AUTO_TEST_CASE(the_small_b_tail_of_large_regions) {
  for (const int l : {100, 300}) {
    const small_b_tail t = certify_small_b_tail(l, 1);
    BOOST_TEST(t.certified(), "region " << l << ": " << t.note);
    BOOST_TEST(t.b1 * l * l < 20.0);
    BOOST_TEST(t.b1 * l * l > 0.1);
  }
}

// A special point whose Newton iterates leave the elliptic part of the plane, or a, b > 0, is not located
// (an undecided dashed curve), never an error that stops the run.
BOOST_AUTO_TEST_CASE(a_special_point_outside_the_elliptic_part_is_not_located) {
  for (const auto& [a, b] : std::vector<std::pair<double, double>>{{0.3, 5}, {5.5, 0.3}, {0.05, 0.01}})
    for (const special_kind k : {special_kind::crossing, special_kind::beta2_zero}) {
      special_point p;
      BOOST_CHECK_NO_THROW(p = locate_special_point(k, a, b));
      BOOST_TEST(!p.located);
      BOOST_TEST(p.note.rfind("not located: ", 0) == 0u, p.note);
    }
}

BOOST_AUTO_TEST_CASE(the_command_its_tiles_and_their_merge) {
  const fs::path dir = temp_dir("regions");
  const auto r = testing_support::run({"regions", "--from", "2", "--to", "4", "--out", dir.string(), "--threads", "2", "--format", "csv"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(r.out.rfind("region,n,", 0) == 0u);
  for (const char* ext : {".json", ".md", ".csv", ".svg"}) BOOST_TEST(fs::exists(dir / ("regions_2-4" + std::string(ext))));
  BOOST_TEST(testing_support::run({"check", (dir / "regions_2-4.json").string()}).code == 0);
  // tiles 0 and 1 of 2, merged: the same rows as the run in one piece
  const fs::path tiles = temp_dir("regions-tiles");
  for (const char* t : {"0", "1"})
    BOOST_TEST_REQUIRE(testing_support::run({"regions", "--from", "2", "--to", "4", "--tiles", "2", "--tile", t, "--out", tiles.string(), "--threads", "2"}).code == 0);
  const auto m = testing_support::run({"regions", "merge", tiles.string(), "--format", "json"});
  BOOST_TEST_REQUIRE(m.code == 0, m.out << m.err);
  const json::value whole = json::parse(read_text_file((dir / "regions_2-4.json").string()));
  const json::value merged = json::parse(m.out);
  BOOST_TEST(merged.peek("tile")->is_null());
  const auto rows = [](const json::value& d) {
    std::string s;
    for (const auto& e : *d.peek("rows")->as_array()) s += e.peek("row")->dump(-1) + e.peek("certificate")->peek("boxes")->dump(-1);
    return s;
  };
  BOOST_TEST(rows(merged) == rows(whole));
  BOOST_TEST(testing_support::run({"check", (tiles / "regions_2-4.json").string()}).code == 0);
  // a tile missing: refused
  fs::remove(tiles / "regions_2-4_tile1of2.json");
  BOOST_TEST(testing_support::run({"regions", "merge", tiles.string()}).code == 7);
  // bad input
  BOOST_TEST(testing_support::run({"regions", "--from", "0", "--to", "3"}).code == 2);
  BOOST_TEST(testing_support::run({"regions", "--from", "3", "--to", "2"}).code == 2);
  BOOST_TEST(testing_support::run({"regions", "--from", "1", "--to", "2", "--tile", "0"}).code == 2);
  BOOST_TEST(testing_support::run({"regions", "--from", "1", "--to", "2", "--tiles", "2", "--tile", "0"}).code == 2);  // no --out
  BOOST_TEST(testing_support::run({"regions", "--to", "2"}).code == 2);
  fs::remove_all(dir);
  fs::remove_all(tiles);
}

// A claim's certificate must change route where the claim's limits say, at b = 20: a report whose
// certificate states another route change is refused even where its boxes hold.
BOOST_AUTO_TEST_CASE(a_claims_certificate_changes_route_at_20) {
  const fs::path dir = temp_dir("regions-claim");
  fs::create_directories(dir / "claims");
  fs::copy_file(fs::path(DISKCERT_SOURCE_DIR) / "proofs" / "region1-section.claim", dir / "claims" / "region1-section.claim");
  BOOST_TEST_REQUIRE(testing_support::run({"prove", (dir / "claims").string(), "--out", (dir / "reports").string(), "--threads", "2"}).code == 0);
  const json::value report = json::parse(read_text_file((dir / "reports" / "region1-section.json").string()));
  BOOST_TEST(check_of(report) == check_item::none);
  json::value d = copy(report);
  d.edit("certificate")->edit_object()->emplace_back("map_boxes_from_exact", "0x1p+2");  // b = 4: no map box below it
  BOOST_TEST(check_of(d) == check_item::box);
  fs::remove_all(dir);
}
