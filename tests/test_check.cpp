// The certificate checker: genuine certificates pass, and every kind of tampering is refused at the
// item it breaks (a bracket moved past its root, a box removed, a sign flipped, a published value
// changed, a precision lowered, a decimal end edited without its exact form and the converse, a
// verdict changed).
#define BOOST_TEST_MODULE check
#include <boost/test/unit_test.hpp>

#include <tuple>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "certify/certify.hpp"
#include "model/point_eval.hpp"
#include "dashed/dashed.hpp"
#include "report/diagram_report.hpp"
#include "report/dashed_report.hpp"
#include "records/evaluation_record.hpp"
#include "check/checker.hpp"
#include "interval/decimal.hpp"
#include "report/certificate.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::run;
namespace fs = std::filesystem;

namespace std {
inline ostream& operator<<(ostream& o, diskcert::check_item i) { return o << diskcert::check_item_text(i); }
}  // namespace std

namespace {
// One whole-curve certificate of region 1 on [1.0, 1.4] (a section, a crossing, published ends).
const std::string& genuine_text() {
  static const std::string text = certify_json(testing_support::certify_region_1()).dump();
  return text;
}
json::value fresh() { return json::parse(genuine_text()); }
check_item checked(const json::value& v) { return check_document(v).failed; }

json::value& at(json::value& v, const std::string& key) {
  json::value* f = v.edit(key);
  BOOST_REQUIRE(f);
  return *f;
}
json::value& first(json::value& v, const std::string& key) { return at(v, key).edit_array()->front(); }

mp_real exact(const json::value& v) {
  mpfr_t x;
  mpfr_init2(x, 8192);
  mpfr_strtofr(x, v.as_string()->c_str(), nullptr, 16, MPFR_RNDN);
  mp_real r = mp_real::with_precision(std::max<mpfr_prec_t>(mpfr_min_prec(x), 2));
  mpfr_set(r.get(), x, MPFR_RNDN);
  mpfr_clear(x);
  return r;
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_genuine_certificate_passes) {
  const check_result r = check_document(fresh());
  BOOST_TEST(r.ok(), r.detail);
  BOOST_TEST(r.items > 20);
}

namespace {
// An endpoint's bracket set to [nlo, nhi]: exact ends and decimals rewritten to match, so that only
// the proofs at the new ends can reveal it.
void set_bracket(json::value& z, const mp_real& nlo, const mp_real& nhi) {
  json::value& ex = at(z, "b_exact");
  at(ex, "lo") = exact_hex(nlo);
  at(ex, "hi") = exact_hex(nhi);
  json::value& dec = at(z, "b");
  at(dec, "lo") = decimal_down(nlo, static_cast<int>(at(dec, "lo").as_string()->find('e')) - 1);
  at(dec, "hi") = decimal_up(nhi, static_cast<int>(at(dec, "hi").as_string()->find('e')) - 1);
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_bracket_moved_past_its_root_is_refused) {
  // the left end's bracket moved up by its own width plus one ulp
  json::value v = fresh();
  json::value& z = first(v, "endpoints");
  const mp_real lo = exact(at(at(z, "b_exact"), "lo")), hi = exact(at(at(z, "b_exact"), "hi"));
  const mpfr_prec_t p = std::max(lo.precision(), hi.precision());
  mp_real nlo = mp_real::with_precision(p), nhi = mp_real::with_precision(p);
  mpfr_set(nlo.get(), hi.get(), MPFR_RNDN);
  mpfr_nextabove(nlo.get());
  mpfr_sub(nhi.get(), hi.get(), lo.get(), MPFR_RNDN);
  mpfr_add(nhi.get(), nhi.get(), nlo.get(), MPFR_RNDU);
  set_bracket(z, nlo, nhi);
  BOOST_TEST(checked(v) == check_item::zero_existence);
}

// The left end's bracket widened downward by 1e-20 (far beyond the certificate's width, its signs
// still opposite, paper_sign_change still recorded true): the sign change counts only with the
// width, so the recorded one is refused.
BOOST_AUTO_TEST_CASE(a_bracket_wider_than_the_width_is_refused) {
  json::value v = fresh();
  json::value& z = first(v, "endpoints");
  const mp_real lo = exact(at(at(z, "b_exact"), "lo")), hi = exact(at(at(z, "b_exact"), "hi"));
  mp_real nlo = mp_real::with_precision(lo.precision());
  mpfr_sub_d(nlo.get(), lo.get(), 1e-20, MPFR_RNDD);
  set_bracket(z, nlo, hi);
  BOOST_TEST(checked(v) == check_item::zero_existence);
}

BOOST_AUTO_TEST_CASE(a_box_removed_from_the_cover_is_refused) {
  json::value v = fresh();
  json::array& list = *at(at(v, "boxes"), "list").edit_array();
  BOOST_TEST_REQUIRE(list.size() > 3u);
  list.erase(list.begin() + 2);
  BOOST_TEST(checked(v) == check_item::cover);
}

BOOST_AUTO_TEST_CASE(a_flipped_box_sign_is_refused) {
  json::value v = fresh();
  json::value& f = first(at(v, "boxes"), "list").edit(("functions"))->edit_array()->at(0);
  const auto s = at(f, "sign").as_integer();
  BOOST_TEST_REQUIRE(s.has_value());
  at(f, "sign") = static_cast<int>(-*s);
  BOOST_TEST(checked(v) == check_item::box);
}

BOOST_AUTO_TEST_CASE(a_changed_published_value_is_refused) {
  json::value v = fresh();
  json::value& p = first(v, "published_checks");
  at(p, "printed") = std::string("1.18187");  // the true rounding: the recorded comparison no longer holds
  BOOST_TEST(checked(v) == check_item::published);
  json::value w = fresh();
  at(first(w, "endpoints"), "published") = std::string("1.18189");  // an endpoint's own field edited
  BOOST_TEST(checked(w) == check_item::published);
}

// A certificate at large b, its boxes decided by the map route: it passes; each box is rechecked by the
// route it names, so a map box relabelled "paper" (whose enclosures over a box of relative width 1e-2
// at b ~ 1e5 cannot fix the signs) is refused, and so is a route the checker does not know.
BOOST_AUTO_TEST_CASE(map_route_boxes_are_rechecked_by_their_route) {
  certify_options o;
  o.region = 2;
  o.range_lo = "1e5";
  o.range_hi = "2e5";
  o.published = read_published(default_published_path());  // as `certify` reads them
  const std::string text = certify_json(certify_region(o)).dump();
  const check_result genuine = check_document(json::parse(text));
  BOOST_TEST(genuine.ok(), genuine.detail);
  json::value v = json::parse(text);
  const auto by_map = at(at(v, "boxes"), "decided_by_map_route").as_integer();
  BOOST_TEST((by_map && *by_map == *at(at(v, "boxes"), "decided").as_integer() && *by_map > 10));
  json::value& box = first(at(v, "boxes"), "list");
  BOOST_TEST_REQUIRE(*at(box, "route").as_string() == "map");
  at(box, "route") = std::string("paper");
  BOOST_TEST(checked(v) == check_item::box);
  at(box, "route") = std::string("both");
  BOOST_TEST(checked(v) == check_item::format);
}

BOOST_AUTO_TEST_CASE(a_lowered_precision_is_refused) {
  json::value v = fresh();
  at(at(first(v, "endpoints"), "proof"), "precision_bits") = 53;
  BOOST_TEST(checked(v) == check_item::zero_precision);
}

BOOST_AUTO_TEST_CASE(decimal_and_exact_ends_must_agree) {
  json::value v = fresh();
  json::value& dec = at(first(v, "endpoints"), "b");
  std::string lo = *at(dec, "lo").as_string();
  const size_t e = lo.find('e');
  lo[e - 1] = lo[e - 1] == '0' ? '1' : '0';  // the last printed digit changed
  at(dec, "lo") = lo;
  BOOST_TEST(checked(v) == check_item::zero_decimal);
  json::value w = fresh();
  json::value& ex = at(first(w, "endpoints"), "b_exact");
  mp_real x = exact(at(ex, "lo"));
  mp_real y = mp_real::with_precision(x.precision() + 8);
  mpfr_set(y.get(), x.get(), MPFR_RNDN);
  mpfr_nextbelow(y.get());
  for (int i = 0; i < 300; ++i) mpfr_nextbelow(y.get());  // below, but by less than the decimal's last digit
  at(ex, "lo") = exact_hex(y);
  const check_item got = checked(w);
  BOOST_TEST((got == check_item::zero_decimal || got == check_item::zero_existence), check_item_text(got));
}

BOOST_AUTO_TEST_CASE(the_recorded_state_and_sections_are_rechecked) {
  json::value v = fresh();
  at(v, "state_at_range_lo") = std::string(range_end_state_text(range_end_state::unstable));
  BOOST_TEST(checked(v) == check_item::range_state);
  json::value w = fresh();
  at(w, "whole_curve_certified") = false;
  BOOST_TEST(checked(w) == check_item::structure);
}

BOOST_AUTO_TEST_CASE(claim_reports_and_verdicts_through_the_command_line) {
  const fs::path d = fs::temp_directory_path() / ("diskcert-check-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d / "claims");
  std::ofstream(d / "claims" / "left.claim") << "claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\nwidth: 1e-20\n";
  std::ofstream(d / "claims" / "deriv.claim") << "claim: perturbed_hamiltonian\npoints: 1.2 1.2\nv_samples: 2\nprecision: 53\ntolerance: 1e-8\n";
  const auto p = run({"prove", (d / "claims").string(), "--out", (d / "reports").string(), "--threads", "1"});
  BOOST_TEST_REQUIRE(p.code == 0, p.err);
  BOOST_TEST(p.out.find("checked: 2 certificates") != std::string::npos, p.out);
  BOOST_TEST(run({"check", (d / "reports").string()}).code == 0);
  // the verdict edited in the file: refused with exit 7, the item named
  const fs::path f = d / "reports" / "left.json";
  std::string text;
  {
    std::ifstream in(f);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto pos = text.find("\"verdict\": \"refuted\"");
  BOOST_TEST_REQUIRE(pos != std::string::npos);
  text.replace(pos, std::string("\"verdict\": \"refuted\"").size(), "\"verdict\": \"certified\"");
  std::ofstream(f) << text;
  const auto c = run({"check", f.string()});
  BOOST_TEST(c.code == 7);
  BOOST_TEST(c.out.find("FAILED at verdict") != std::string::npos, c.out);
  BOOST_TEST(run({"check", (d / "nothing.json").string()}).code == 2);
  std::ofstream(d / "bad.json") << "{\"region\": ";
  BOOST_TEST(run({"check", (d / "bad.json").string()}).code == 2);
  fs::remove_all(d);
}

// ---- eval, physical and diagram certificates ------------------------------------------------

namespace {
template <class I>
json::value eval_doc(const point_request& r) {
  const evaluation<I> ev = evaluate_request<I>(r);
  return json::parse(evaluation_json(ev, r.want, r.b_text, r.a_text, 0.0).dump());
}
point_request on_curve(int l, const std::string& b) {
  point_request r;
  r.region = l;
  r.b_text = b;
  return r;
}
}  // namespace

BOOST_AUTO_TEST_CASE(eval_certificates_are_rechecked_and_tampering_refused) {
  point_request off;
  off.a_text = "1.2";
  off.b_text = "0.8";
  json::value mp;
  {
    precision_guard g(256);
    mp = eval_doc<imp>(on_curve(2, "0.7"));
  }
  for (const json::value& v : {eval_doc<idouble>(on_curve(1, "1.18188")), mp, eval_doc<idouble>(off), eval_doc<idouble>(on_curve(1, "[1.18,1.19]"))}) {
    const check_result r = check_document(v);
    BOOST_TEST(r.ok(), r.detail);
    BOOST_TEST(r.items > 5);
  }
  json::value v = eval_doc<idouble>(on_curve(1, "1.18188"));
  at(at(v, "delta"), "hi") = *at(at(v, "delta"), "lo").as_string();  // the enclosure narrowed to its lower end
  BOOST_TEST(checked(v) == check_item::enclosure);
  json::value w = eval_doc<idouble>(on_curve(1, "1.18188"));
  at(w, "verdict") = std::string("stable");
  BOOST_TEST(checked(w) == check_item::verdict);
  json::value x = mp;
  at(x, "precision_bits") = 64;  // recomputed at 64 bits: wider than the recorded 256-bit enclosures
  BOOST_TEST(checked(x) == check_item::enclosure);
  json::value y = eval_doc<idouble>(on_curve(1, "1.18188"));
  at(at(y, "inputs"), "b") = std::string("1.18189");  // another point: the recorded b no longer contains it
  BOOST_TEST(checked(y) == check_item::enclosure);
}

// Map-route certificates: rechecked by the map route; a narrowed map enclosure, a changed routes_agree
// or a changed map verdict is refused.
BOOST_AUTO_TEST_CASE(map_route_certificates_are_rechecked) {
  const auto both = run({"eval", "--region", "1", "--b", "1.18188", "--route", "both", "--format", "json"});
  const auto map = run({"eval", "--a", "0.8", "--b", "1.0", "--route", "map", "--prec", "128", "--format", "json"});
  BOOST_TEST_REQUIRE(both.code == 0);
  BOOST_TEST_REQUIRE(map.code == 0);
  for (const auto* r : {&both, &map}) {
    const check_result c = check_document(json::parse(r->out));
    BOOST_TEST(c.ok(), c.detail);
  }
  json::value v = json::parse(both.out);
  at(v, "routes_agree") = false;
  BOOST_TEST(checked(v) == check_item::verdict);
  json::value w = json::parse(both.out);
  at(at(at(w, "map"), "rho"), "lo") = *at(at(at(w, "map"), "rho"), "hi").as_string();
  BOOST_TEST(checked(w) == check_item::enclosure);
  json::value x = json::parse(both.out);
  at(at(x, "map"), "verdict") = std::string("stable");
  BOOST_TEST(checked(x) == check_item::verdict);
  json::value y = json::parse(map.out);
  at(at(y, "delta"), "hi") = *at(at(y, "delta"), "lo").as_string();
  BOOST_TEST(checked(y) == check_item::enclosure);
}

// certify --witness both: the map route's witness of each zero is rechecked; a narrowed value, a
// sign change claimed where the map route has none, or a missing witness is refused.
BOOST_AUTO_TEST_CASE(map_witnesses_of_zeros_are_rechecked) {
  const auto r = run({"certify", "--region", "2", "--endpoints-only", "--witness", "both", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value genuine = json::parse(r.out);
  const check_result c = check_document(genuine);
  BOOST_TEST(c.ok(), c.detail);
  json::value v = json::parse(r.out);  // (a copy of a value would share its objects)
  json::value& w = at(first(v, "endpoints"), "map_witness");
  at(at(w, "value_at_hi"), "lo") = *at(at(w, "value_at_hi"), "hi").as_string();
  BOOST_TEST(checked(v) == check_item::enclosure);
  json::value x = json::parse(r.out);
  json::object& z = *first(x, "endpoints").edit_object();
  z.erase(std::remove_if(z.begin(), z.end(), [](const auto& kv) { return kv.first == "map_witness"; }), z.end());
  BOOST_TEST(checked(x) == check_item::zero_existence);
}

// certify --higher-order: each end's sixth-order test is computed again; a changed verdict or a
// narrowed Delta6 is refused.
BOOST_AUTO_TEST_CASE(sixth_order_tests_are_rechecked) {
  const auto r = run({"certify", "--region", "1", "--endpoints-only", "--higher-order", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const check_result c = check_document(json::parse(r.out));
  BOOST_TEST(c.ok(), c.detail);
  json::value v = json::parse(r.out);
  at(at(first(v, "endpoints"), "higher_order"), "verdict") = std::string("unstable");  // the left end is stable
  BOOST_TEST(checked(v) == check_item::verdict);
  json::value w = json::parse(r.out);
  json::value& value = at(at(first(w, "endpoints"), "higher_order"), "value");
  at(value, "hi") = *at(value, "lo").as_string();
  BOOST_TEST(checked(w) == check_item::enclosure);
}

BOOST_AUTO_TEST_CASE(physical_certificates_are_rechecked) {
  const auto p = run({"physical", "--radius", "0.05", "--spin", "20", "--axis", "vertical", "--height", "0.01", "--format", "json"});
  BOOST_TEST_REQUIRE(p.code == 0, p.err);
  BOOST_TEST(check_document(json::parse(p.out)).ok());
  json::value v = json::parse(p.out);
  at(at(v, "inputs"), "radius_m") = std::string("0.051");
  BOOST_TEST(checked(v) == check_item::enclosure);
  json::value w = json::parse(p.out);
  at(w, "verdict") = std::string(stability_text(stability::unstable));  // the plain verdict edited, the evaluation kept
  BOOST_TEST(checked(w) == check_item::verdict);
}

BOOST_AUTO_TEST_CASE(diagram_chains_are_rechecked_box_by_box) {
  diagram_options o;
  o.regions = 1;
  o.b_max = 1.5;
  o.cells = 8;
  o.threads = 2;
  const std::string text = diagram_json(make_diagram(o)).dump();
  BOOST_TEST(check_document(json::parse(text)).ok());
  const auto chain = [](json::value& d, size_t k) -> json::value& { return first(d, "regions").edit("chains")->edit_array()->at(k); };
  const auto boxes = [&](json::value& d, size_t k) -> json::array& { return *at(chain(d, k), "boxes").edit_array(); };
  json::value v = json::parse(text);  // a delta = 0 box moved up by its height: delta > 0 on both edges
  json::value& b = boxes(v, 2).at(1);
  at(b, "b_lo") = *at(b, "b_hi").as_string();
  BOOST_TEST(checked(v) == check_item::chain_box);
  json::value w = json::parse(text);  // a border box lowered to its bottom
  json::value& c = boxes(w, 0).at(3);
  at(c, "b_hi") = *at(c, "b_lo").as_string();
  BOOST_TEST(checked(w) == check_item::chain_box);
  json::value x = json::parse(text);  // a resonance box removed from the chain
  BOOST_TEST_REQUIRE(boxes(x, 1).size() > 4u);
  boxes(x, 1).erase(boxes(x, 1).begin() + 2);
  BOOST_TEST(checked(x) == check_item::chain_cover);
  json::value y = json::parse(text);  // a gap claimed that is not there
  at(chain(y, 2), "gaps") = static_cast<int>(*at(chain(y, 2), "gaps").as_integer() + 1);
  BOOST_TEST(checked(y) == check_item::chain_cover);
}

BOOST_AUTO_TEST_CASE(dashed_curves_are_rechecked_node_by_node) {
  dashed_options o;  // region 1's delta = 0 curve up to b = 1.5 on a coarse chain: splits, leaves, the 1:6 point
  o.b_max = 1.5;
  o.cells = 4;
  o.threads = 2;
  const dashed_result r = follow_dashed(o);
  BOOST_TEST_REQUIRE(r.verdict_along_curve == stability::stable);
  BOOST_TEST_REQUIRE(!r.splits.empty());
  BOOST_TEST_REQUIRE(!r.special_points.empty());
  const std::string text = dashed_json(r).dump();
  BOOST_TEST(check_document(json::parse(text)).ok());
  const auto stable_leaf = [](json::value& d) -> json::value& {
    for (json::value& l : *at(d, "leaves").edit_array())
      if (*l.find("outcome")->as_string() == "stable") return l;
    BOOST_FAIL("no stable leaf");
    throw 0;
  };
  json::value v = json::parse(text);  // a stable leaf recorded empty
  at(stable_leaf(v), "outcome") = std::string("empty");
  BOOST_TEST(checked(v) == check_item::dashed_box);
  json::value w = json::parse(text);  // a stable leaf whose tested part is widened to its whole box
  json::value& leaf = stable_leaf(w);
  BOOST_TEST_REQUIRE(at(leaf, "tested").dump() != at(leaf, "box").dump());
  at(leaf, "tested") = json::parse(at(leaf, "box").dump());
  BOOST_TEST(checked(w) == check_item::dashed_box);
  json::value x = json::parse(text);  // a split removed: its halves are no longer reached from the chain
  at(x, "splits").edit_array()->erase(at(x, "splits").edit_array()->begin());
  BOOST_TEST(checked(x) == check_item::dashed_box);
  json::value y = json::parse(text);  // a special point's verdict changed
  at(first(y, "special_points"), "verdict") = std::string("unstable");
  BOOST_TEST(checked(y) == check_item::dashed_special);
  json::value z = json::parse(text);  // a count changed
  at(at(z, "box_counts"), "stable") = static_cast<long>(r.stable_boxes + 1);
  BOOST_TEST(checked(z) == check_item::structure);
  json::value g = json::parse(text);  // a gap in the chain claimed: the recorded chain has none
  at(at(g, "chain"), "gaps") = 1;
  BOOST_TEST(checked(g) == check_item::chain_cover);
  json::value c = json::parse(text);  // the covered range widened past the chain's first box
  at(at(c, "covered"), "lo") = std::string("0.5");
  BOOST_TEST(checked(c) == check_item::chain_cover);
  json::value u = json::parse(text);  // the verdict along the curve changed
  at(u, "verdict_along_curve") = std::string("undecided");
  BOOST_TEST(checked(u) == check_item::verdict);
}

BOOST_AUTO_TEST_CASE(a_dashed_curve_with_no_chain_is_undecided) {
  dashed_options o;  // so coarse a chain that the trace finds no delta = 0 box
  o.b_max = 0.8;
  o.cells = 4;
  const dashed_result r = follow_dashed(o);
  BOOST_TEST_REQUIRE(r.chain.boxes.empty());
  BOOST_TEST(r.verdict_along_curve == stability::undecided);
  json::value v = dashed_json(r);
  BOOST_TEST(check_document(v).ok());
  at(v, "verdict_along_curve") = std::string("stable");
  BOOST_TEST(checked(v) == check_item::verdict);
}

// The exact range must contain the decimal range the certificate states (and be a proper interval):
// an exact lower end moved above the decimal one, or an exact upper end below, is refused at that item.
// The decimal range is the one certify was given, its exact range those decimals rounded outward to doubles:
// a narrower, shifted or inverted decimal range under the same exact range is refused (item range), one that is
// no plain decimal is refused as malformed (format), never with the exit code of bad input.
BOOST_AUTO_TEST_CASE(the_stated_range_must_be_the_exact_one_rounded_outward) {
  const std::tuple<const char*, const char*, check_item> edits[] = {
      {"1.1", "1.4", check_item::range}, {"1.0", "1.3", check_item::range}, {"1.4", "1.0", check_item::format},
      {"[1.0,1.1]", "1.4", check_item::format}, {"1.0", "nan", check_item::format}, {"1.0", "inf", check_item::range}};
  for (const auto& [lo, hi, item] : edits) {
    json::value v = fresh();
    *at(v, "range").edit("lo") = json::value(lo);
    *at(v, "range").edit("hi") = json::value(hi);
    const check_item got = checked(v);
    BOOST_TEST(got == item, lo << ", " << hi << ": " << check_item_text(got));
  }
}

BOOST_AUTO_TEST_CASE(the_exact_range_must_contain_the_stated_range) {
  for (const char* end : {"lo", "hi"}) {
    json::value v = fresh();
    json::value& ex = at(v, "range_exact");
    const mp_real x = exact(at(ex, end));
    mp_real y = mp_real::with_precision(x.precision() + 8);
    mpfr_set(y.get(), x.get(), MPFR_RNDN);
    for (int i = 0; i < 300; ++i) std::string(end) == "lo" ? mpfr_nextabove(y.get()) : mpfr_nextbelow(y.get());
    at(ex, end) = exact_hex(y);
    const check_item got = checked(v);
    BOOST_TEST(got == check_item::range, end << ": " << check_item_text(got));
  }
}
