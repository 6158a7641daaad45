// The checker's strict kinds (eval, physical, plane, dashed, diagram): every field of a genuine
// certificate is read, and every conclusion is derived from what is re-proved.  Each tamper test builds
// the edited certificate from a genuine one and requires the refusal at the item named.
#define BOOST_TEST_MODULE check_kinds
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <random>

#include "check/plane_reader.hpp"
#include "check/checker.hpp"
#include "dashed/dashed.hpp"
#include "report/diagram_report.hpp"
#include "interval/decimal.hpp"
#include "plane/merge.hpp"
#include "plane/plane.hpp"
#include "report/dashed_report.hpp"
#include "report/plane_report.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::run;

namespace std {
inline ostream& operator<<(ostream& o, diskcert::check_item i) { return o << diskcert::check_item_text(i); }
}  // namespace std

namespace {

check_item checked(const json::value& v) { return check_document(v).failed; }

json::value& at(json::value& v, const std::string& key) {
  json::value* f = v.edit(key);
  BOOST_REQUIRE_MESSAGE(f, "no field " + key);
  return *f;
}
json::value& first(json::value& array) { return array.edit_array()->front(); }
void erase(json::value& v, const std::string& key) {
  json::object& o = *v.edit_object();
  o.erase(std::remove_if(o.begin(), o.end(), [&](const auto& kv) { return kv.first == key; }), o.end());
}

// A command's JSON output (exit 0 required).
std::string output_of(const std::vector<std::string>& args) {
  const auto r = run(args);
  BOOST_REQUIRE_MESSAGE(r.code == 0, r.err + r.out);
  return r.out;
}

// The genuine certificate passes and leaves no field unread.
void passes_whole(const std::string& text, const std::string& what) {
  const json::value v = json::parse(text);
  const check_result r = check_document(v);
  BOOST_TEST(r.ok(), what << ": " << check_item_text(r.failed) << ": " << r.detail);
  for (const std::string& p : json::unread_paths(v)) BOOST_TEST_MESSAGE(what << " unread: " << p);
  BOOST_TEST(json::unread_paths(v).empty(), what << ": fields left unread");
}

// A plane certificate (with its box list) of region 1 on b in [0.3, 0.31], or one tile of it.
const std::string& plane_tile_text(int tile, int tiles) {
  static std::map<std::pair<int, int>, std::string> texts;
  auto& t = texts[{tile, tiles}];
  if (t.empty()) {
    plane_options o;
    o.region = 1;
    o.b_min = 0.3;
    o.b_max = 0.31;
    o.threads = 2;
    o.tiles = tiles;
    o.tile = tile;
    t = plane_json(plane_certify(o), true).dump();
  }
  return t;
}

// Region 1 on b in [1, 1.003]: a delta = 0 chain of zero_curve boxes and two undecided boxes.
const std::string& plane_chain_text() {
  static const std::string text = [] {
    plane_options o;
    o.region = 1;
    o.b_min = 1.0;
    o.b_max = 1.003;
    o.threads = 2;
    return plane_json(plane_certify(o), true).dump();
  }();
  return text;
}

json::value& first_of_kind(json::value& plane, const std::string& kind) {
  for (json::value& b : *at(plane, "box_list").edit_array())
    if (*b.find("kind")->as_string() == kind) return b;
  BOOST_FAIL("no box of kind " + kind);
  throw 0;
}

const std::string& dashed_text() {
  static const std::string text = [] {
    dashed_options o;  // region 1's delta = 0 curve up to b = 1.5 on a coarse chain: splits, leaves, the 1:6 point
    o.b_max = 1.5;
    o.cells = 4;
    o.threads = 2;
    return dashed_json(follow_dashed(o)).dump();
  }();
  return text;
}

const std::string& diagram_text() {
  static const std::string text = [] {
    diagram_options o;
    o.regions = 1;
    o.b_max = 1.5;
    o.cells = 8;
    o.threads = 2;
    return diagram_json(make_diagram(o)).dump();
  }();
  return text;
}

}  // namespace

BOOST_AUTO_TEST_CASE(genuine_certificates_of_every_strict_kind_pass_with_every_field_read) {
  passes_whole(output_of({"eval", "--region", "1", "--b", "1.18188", "--format", "json"}), "eval on the curve");
  passes_whole(output_of({"eval", "--a", "1.2", "--b", "0.8", "--format", "json"}), "eval at a point");
  passes_whole(output_of({"eval", "--region", "2", "--b", "0.7", "--prec", "256", "--format", "json"}), "eval at 256 bits");
  passes_whole(output_of({"eval", "--region", "1", "--b", "1.18188", "--tol", "1e-30", "--format", "json"}), "eval --tol");
  passes_whole(output_of({"eval", "--region", "1", "--b", "1.18188", "--only", "delta", "--format", "json"}), "eval --only");
  passes_whole(output_of({"eval", "--region", "1", "--b", "1.18188", "--route", "both", "--format", "json"}), "eval --route both");
  passes_whole(output_of({"eval", "--a", "0.8", "--b", "1.0", "--route", "map", "--prec", "128", "--format", "json"}), "eval --route map");
  passes_whole(output_of({"physical", "--radius", "0.05", "--spin", "20", "--axis", "vertical", "--height", "0.01", "--format", "json"}), "physical");
  passes_whole(plane_tile_text(0, 1), "plane");
  passes_whole(plane_tile_text(1, 3), "plane tile");
  passes_whole(dashed_text(), "dashed");
  passes_whole(diagram_text(), "diagram");
}

// ---- eval (issue examples 6 and 9) ----------------------------------------------------------------

namespace {
const std::string& eval_both() {
  static const std::string t = output_of({"eval", "--region", "1", "--b", "1.18188", "--route", "both", "--format", "json"});
  return t;
}
const std::string& eval_paper() {
  static const std::string t = output_of({"eval", "--region", "1", "--b", "1.18188", "--format", "json"});
  return t;
}
}  // namespace

// The blocks are those of the recorded route, which is required: a map block kept with route paper,
// or with no route, is refused; map.delta, map.verdict and routes_agree are recomputed.
BOOST_AUTO_TEST_CASE(eval_blocks_are_those_of_the_recorded_route) {
  json::value v = json::parse(eval_both());
  erase(v, "route");
  BOOST_TEST(checked(v) == check_item::format);
  json::value w = json::parse(eval_both());
  at(w, "route") = std::string("paper");
  erase(w, "routes_agree");
  erase(w, "map_seconds");
  BOOST_TEST(checked(w) == check_item::derived);
  json::value p = json::parse(eval_paper());
  erase(p, "route");
  BOOST_TEST(checked(p) == check_item::format);
  json::value x = json::parse(eval_both());
  at(at(x, "map"), "delta") = json::parse(R"({"lo": "5", "hi": "6"})");
  BOOST_TEST(checked(x) == check_item::enclosure);
  json::value y = json::parse(eval_both());
  at(at(y, "map"), "verdict") = std::string("stable");  // the truth there is unstable
  BOOST_TEST(checked(y) == check_item::verdict);
  json::value z = json::parse(eval_both());
  at(z, "routes_agree") = false;
  BOOST_TEST(checked(z) == check_item::verdict);
}

// Fields shown and now derived: region, n, verdict_reason, the map block's degree, lambda_mod_1,
// normal form terms, resonance and verdict_reason; a field the certificate does not have is refused.
BOOST_AUTO_TEST_CASE(eval_fields_shown_are_derived) {
  const auto refused = [](const std::function<void(json::value&)>& edit) {
    json::value v = json::parse(eval_both());
    edit(v);
    return checked(v);
  };
  BOOST_TEST(refused([](json::value& v) { at(v, "region") = 2; }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(v, "n") = 3; }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(v, "verdict_reason") = std::string("because"); }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(at(v, "map"), "degree") = 5; }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(at(at(v, "map"), "lambda_mod_1"), "lo") = *at(at(at(v, "map"), "lambda_mod_1"), "hi").as_string(); }) ==
             check_item::enclosure);
  BOOST_TEST(refused([](json::value& v) { at(at(at(v, "map"), "normal_form"), "terms").edit_array()->pop_back(); }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(at(v, "map"), "resonance") = std::string("1:3"); }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(at(v, "map"), "verdict_reason") = std::string("x"); }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { v.edit_object()->emplace_back("note", "trusted"); }) == check_item::derived);
  json::value t = json::parse(output_of({"eval", "--region", "1", "--b", "1.18188", "--tol", "1e-30", "--format", "json"}));
  at(at(t, "tolerance"), "met") = false;
  BOOST_TEST(checked(t) == check_item::derived);
  json::value p = json::parse(output_of({"physical", "--radius", "0.05", "--spin", "20", "--axis", "vertical", "--height", "0.01", "--format", "json"}));
  at(p, "plain") = std::string("ORBITALLY STABLE");
  BOOST_TEST(checked(p) == check_item::derived);
}

// ---- plane (issue examples 3, 4 and 9) ------------------------------------------------------------

// A tile's a-range is derived from its index and count: a tile block claiming tile 0 of 1 over a sliver
// with part of the boxes, and a real tile relabelled, are refused.
BOOST_AUTO_TEST_CASE(a_tiles_a_range_is_derived_from_its_index_and_count) {
  json::value v = json::parse(plane_tile_text(0, 1));  // tile 0 of 1 over the a-range of the first column's boxes
  json::array& boxes = *at(v, "box_list").edit_array();
  const json::value first_a = json::parse(boxes.front().find("a")->dump());
  boxes.erase(std::remove_if(boxes.begin(), boxes.end(), [&](const json::value& b) { return b.find("a")->dump() != first_a.dump(); }), boxes.end());
  v.edit_object()->emplace_back("tile", json::object{{"index", 0}, {"of", 1}, {"a", first_a}});
  BOOST_TEST(checked(v) == check_item::derived);
  json::value w = json::parse(plane_tile_text(1, 3));  // tile 1 of 3 relabelled tile 0 of 1
  at(at(w, "tile"), "index") = 0;
  at(at(w, "tile"), "of") = 1;
  BOOST_TEST(checked(w) == check_item::derived);
  json::value x = json::parse(plane_tile_text(1, 3));  // relabelled tile 0 of 3
  at(at(x, "tile"), "index") = 0;
  BOOST_TEST(checked(x) == check_item::derived);
}

// plane merge re-proves every box of every tile: one tile replaced by a single invented stable box
// covering it is refused (exit 7, never "certified").
BOOST_AUTO_TEST_CASE(plane_merge_proves_every_box_again) {
  std::vector<plane_result> tiles;
  for (int t = 0; t < 3; ++t) tiles.push_back(read_plane_certificate(json::parse(plane_tile_text(t, 3))));
  BOOST_TEST_REQUIRE(plane_merge(tiles, 2).ok());
  plane_box<idouble> one{tiles[1].tile_a, tiles[1].b_range};
  one.kind = plane_kind::stable;
  tiles[1].boxes = {one};
  const plane_merge_result m = plane_merge(tiles, 2);
  BOOST_TEST((m.status == plane_merge_status::unproved_box), plane_merge_status_text(m.status));
  const std::string dir = testing_support::temp_dir("check_kinds_merge");
  for (int t = 0; t < 3; ++t) {
    json::value v = json::parse(plane_tile_text(t, 3));
    if (t == 1) *at(v, "box_list").edit_array() = json::array{json::object{{"a", json::parse(at(at(v, "tile"), "a").dump())}, {"b", json::parse(at(at(v, "rectangle"), "b").dump())}, {"kind", "stable"}}};
    std::ofstream(dir + "/plane_region1_tile" + std::to_string(t) + "of3.json") << v.dump();
  }
  const auto r = run({"plane", "merge", dir, "--threads", "2"});
  BOOST_TEST(r.code == 7);
  BOOST_TEST(r.out.find("certified") == std::string::npos, r.out);
  std::filesystem::remove_all(dir);
}

// Fields shown and now derived: the set's decimals (the stated set), the areas, undecided_boxes, the
// chains, a zero_curve box's meets_resonance.
BOOST_AUTO_TEST_CASE(plane_fields_shown_are_derived) {
  json::value v = json::parse(plane_tile_text(0, 1));
  at(at(v, "set"), "eta") = std::string("1e-9");
  BOOST_TEST(checked(v) == check_item::derived);
  json::value w = json::parse(plane_tile_text(0, 1));
  at(at(w, "area"), "stable") = std::string("1");
  BOOST_TEST(checked(w) == check_item::derived);
  json::value c = json::parse(plane_chain_text());
  BOOST_TEST_REQUIRE(at(c, "undecided_boxes").as_integer().value_or(0) > 0);
  at(c, "undecided_boxes") = 0;
  BOOST_TEST(checked(c) == check_item::derived);
  json::value g = json::parse(plane_chain_text());
  at(first(at(g, "chains")), "a").edit("lo")->operator=(std::string("0"));  // the chain's a-range widened
  BOOST_TEST(checked(g) == check_item::derived);
  json::value z = json::parse(plane_chain_text());
  json::value& m = at(first_of_kind(z, "zero_curve"), "meets_resonance");
  m = !*m.as_bool();
  BOOST_TEST(checked(z) == check_item::plane_box);
}

// ---- dashed and diagram (issue examples 5 and 9) --------------------------------------------------

// The chain's kind is derived (a dashed certificate's chain is of kind delta = 0): the chain replaced by
// the resonance curve's boxes, each an empty leaf, is refused.
BOOST_AUTO_TEST_CASE(a_dashed_chains_kind_is_derived) {
  const json::value diagram = json::parse(diagram_text());
  const json::value& resonance = diagram.peek("regions")->as_array()->front().peek("chains")->as_array()->at(1);
  json::value v = json::parse(dashed_text());
  at(v, "chain") = json::parse(resonance.dump());
  json::array leaves;
  for (const json::value& b : *resonance.peek("boxes")->as_array()) leaves.push_back(json::object{{"outcome", "empty"}, {"box", b}, {"tested", b}});
  at(v, "leaves") = leaves;
  at(v, "splits") = json::array{};
  BOOST_TEST(checked(v) == check_item::derived);
  json::value w = json::parse(v.dump());  // the same with the delta = 0 guarantee: refused for its kind
  at(at(w, "chain"), "guarantee") = chain_guarantee_text(chain_kind::delta_zero, 1);
  BOOST_TEST(checked(w) == check_item::derived);
}

BOOST_AUTO_TEST_CASE(dashed_fields_shown_are_derived) {
  const auto refused = [](const std::function<void(json::value&)>& edit) {
    json::value v = json::parse(dashed_text());
    edit(v);
    return checked(v);
  };
  BOOST_TEST(refused([](json::value& v) { at(v, "boxes") = static_cast<long>(*at(v, "boxes").as_integer() + 1); }) == check_item::structure);
  BOOST_TEST(refused([](json::value& v) { at(v, "undecided_boxes") = 3; }) == check_item::structure);
  BOOST_TEST(refused([](json::value& v) { at(first(at(v, "special_points")), "a") = json::parse(R"({"lo": "0.1", "hi": "0.2"})"); }) == check_item::enclosure);
  BOOST_TEST(refused([](json::value& v) { at(first(at(v, "special_points")), "b") = json::parse(R"({"lo": "1", "hi": "1.0001"})"); }) == check_item::enclosure);
  BOOST_TEST(refused([](json::value& v) { at(first(at(v, "special_points")), "criterion") = std::string("beta3"); }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) {  // a special point's value narrowed to its lower end (inside the recomputed one)
    json::value& value = at(first(at(v, "special_points")), "value");
    at(value, "hi") = *at(value, "lo").as_string();
  }) == check_item::dashed_special);
  BOOST_TEST(refused([](json::value& v) { at(first(at(v, "special_points")), "order") = 8; }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(v, "statement") = std::string("every point is stable"); }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) { at(at(v, "chain"), "guarantee") = std::string("trust me"); }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) {  // a split's direction changed
    json::value& d = at(first(at(v, "splits")), "direction");
    d = std::string(*d.as_string() == "a" ? "b" : "a");
  }) == check_item::derived);
  BOOST_TEST(refused([](json::value& v) {  // a stable leaf's beta2 narrowed to its lower end
    for (json::value& l : *at(v, "leaves").edit_array())
      if (*l.find("outcome")->as_string() == "stable") {
        at(at(l, "beta2"), "hi") = *at(at(l, "beta2"), "lo").as_string();
        return;
      }
  }) == check_item::enclosure);
}

// A diagram's chains are the border, the resonance curve and delta = 0, in that order; a field the
// checker does not read (a tracer's note put back) is refused.
BOOST_AUTO_TEST_CASE(diagram_chains_kinds_are_derived_and_nothing_unread_is_accepted) {
  const auto chains = [](json::value& d) -> json::array& { return *at(first(at(d, "regions")), "chains").edit_array(); };
  json::value v = json::parse(diagram_text());
  std::swap(chains(v)[0], chains(v)[1]);
  BOOST_TEST(checked(v) == check_item::derived);
  json::value w = json::parse(diagram_text());
  chains(w)[2].edit_object()->emplace_back("start", "from a = 0.8");
  BOOST_TEST(checked(w) == check_item::unchecked_field);
}

// A plane claim report's box list, read from its own file, is read as strictly as a plane certificate:
// a field put into it is refused when the claim report is checked.
BOOST_AUTO_TEST_CASE(a_plane_claims_box_list_is_read_strictly) {
  const std::string dir = testing_support::temp_dir("check_kinds_claim");
  std::ofstream(dir + "/small-plane.claim") << "claim: plane\nregion: 1\neta: 1e-3\nb_min: 0.3\nb_max: 0.31\nsource: a small set for the checker's tests\n";
  const auto r = run({"prove", dir + "/small-plane.claim", "--out", dir + "/out", "--threads", "2"});
  BOOST_TEST_REQUIRE(r.code == 0, r.err + r.out);
  const std::string report = dir + "/out/small-plane.json", list = dir + "/out/small-plane.boxes.json";
  BOOST_TEST(check_file(report).ok());
  json::value v = json::parse(testing_support::file_text(list));
  first(at(v, "box_list")).edit_object()->emplace_back("A", json::parse(R"({"lo": "-1", "hi": "1"})"));
  std::ofstream(list) << v.dump();
  BOOST_TEST(check_file(report).failed == check_item::derived);
  std::filesystem::remove_all(dir);
}

// ---- random edits ---------------------------------------------------------------------------------

namespace {

// One place of a certificate an edit can reach: the value, its path, and whether it is an enclosure
// end (lo or hi of an object of exactly lo and hi) or inside provenance.
struct site {
  json::value* v;
  std::string path;
  int end = 0;  // -1 an enclosure's lo, +1 its hi, 0 neither
};

bool is_enclosure_object(const json::value& v) {
  const json::object* o = v.as_object();
  return o && o->size() == 2 && v.peek("lo") && v.peek("hi");
}

void sites_below(json::value& v, const std::string& path, std::vector<site>& out, std::vector<std::pair<json::value*, std::string>>& members) {
  if (json::object* o = v.edit_object()) {
    const bool enc = is_enclosure_object(v);
    for (auto& [key, m] : *o) {
      if (key == "software" || key == "run" || key == "timings" || key == "seconds" || key == "map_seconds" || key == "ladder" || key == "evaluated" ||
          key == "max_boxes" || key == "merged_from_tiles" || key == "resonance_certificate")
        continue;  // provenance: carried, never used (a diagram's certify certificate: as certify certificates are read)
      members.push_back({&v, key});
      out.push_back({&m, path + "." + key, enc ? (key == "lo" ? -1 : 1) : 0});
      sites_below(m, path + "." + key, out, members);
    }
  } else if (json::array* a = v.edit_array()) {
    for (size_t i = 0; i < a->size(); ++i) sites_below((*a)[i], path + "[" + std::to_string(i) + "]", out, members);
  }
}

// The decimal x compared with y (4096 bits, enough to tell the writers' decimals apart).
int decimal_compare(const std::string& x, const std::string& y) {
  testing_support::mp a(4096), b(4096);
  mpfr_set_str(a.v, x.c_str(), 10, MPFR_RNDN);
  mpfr_set_str(b.v, y.c_str(), 10, MPFR_RNDN);
  return mpfr_cmp(a.v, b.v);
}

// A digit of s changed (or, without digits, a letter appended).
std::string changed(const std::string& s, std::mt19937_64& rng) {
  std::vector<size_t> digits;
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] >= '0' && s[i] <= '9') digits.push_back(i);
  if (digits.empty()) return s + "x";
  std::string t = s;
  const size_t i = digits[rng() % digits.size()];
  t[i] = static_cast<char>('0' + (t[i] - '0' + 1 + static_cast<int>(rng() % 9)) % 10);
  return t;
}

// Edits n random places of the genuine text: a scalar changed (a digit, a boolean flipped, an integer
// moved by one) or a member removed.  Each must be refused, but for an enclosure widened or a quantity's
// enclosure removed (a weaker statement, still true), and for a change of evidence the checker proves
// again as it stands (`reproved`, parts of the path: the precision an evaluation is recomputed at, a
// diagram chain box's exact ends, which may hold their guarantee after the edit too).
void random_edits_are_refused(const std::string& text, const std::string& what, int n, std::mt19937_64& rng, const std::vector<std::string>& reproved = {"precision_bits"}) {
  for (int k = 0; k < n; ++k) {
    json::value v = json::parse(text);
    std::vector<site> sites;
    std::vector<std::pair<json::value*, std::string>> members;
    sites_below(v, "", sites, members);
    BOOST_TEST_REQUIRE(!sites.empty());
    std::string edit;
    bool weaker = false;
    if (rng() % 4 == 0) {  // a member removed
      const auto [parent, key] = members[rng() % members.size()];
      weaker = is_enclosure_object(*parent->peek(key)) && what.rfind("eval", 0) == 0 && parent == &v;
      erase(*parent, key);
      edit = "removed " + key;
    } else {
      site s = sites[rng() % sites.size()];
      if (s.v->as_object() || s.v->as_array() || s.v->is_null()) continue;
      if (const auto b = s.v->as_bool()) *s.v = !*b;
      else if (const auto i = s.v->as_integer()) *s.v = *i + 1;
      else if (const std::string* t = s.v->as_string()) {
        const std::string before = *t, after = changed(before, rng);
        *s.v = after;
        weaker = s.end != 0 && is_decimal_literal(after) && decimal_compare(after, before) * s.end >= 0;
      } else continue;
      edit = "changed " + s.path;
      for (const std::string& part : reproved) weaker = weaker || s.path.find(part) != std::string::npos;
    }
    const check_result r = check_document(v);
    if (!weaker) BOOST_TEST(!r.ok(), what << ": " << edit << " accepted");
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_edits_of_every_strict_kind_are_refused) {
  std::mt19937_64 rng(testing_support::test_seed());
  random_edits_are_refused(eval_both(), "eval --route both", 30, rng);
  random_edits_are_refused(eval_paper(), "eval", 30, rng);
  random_edits_are_refused(output_of({"physical", "--radius", "0.05", "--spin", "20", "--axis", "vertical", "--height", "0.01", "--format", "json"}), "physical", 20, rng);
  random_edits_are_refused(plane_chain_text(), "plane", 20, rng);
  random_edits_are_refused(plane_tile_text(1, 3), "plane tile", 10, rng);
  random_edits_are_refused(dashed_text(), "dashed", 15, rng);
  random_edits_are_refused(diagram_text(), "diagram", 15, rng, {"].boxes["});
}
