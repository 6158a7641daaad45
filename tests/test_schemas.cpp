// The published JSON Schemas (doc/schemas) hold for the product's own output: fresh certificates of
// every kind from the command line, and every JSON file of the README's main job's reports folder
// (DISKCERT_REPORTS_DIR, written by the prove_published_claims test).  The validator itself is
// tested first on a schema with known answers.
#define BOOST_TEST_MODULE schemas
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "schema_check.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::run;
using testing_support::schema_violation;

namespace {

const std::filesystem::path schemas_dir = std::filesystem::path(DISKCERT_TEST_DATA) / ".." / ".." / "doc" / "schemas";

json::value read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  BOOST_REQUIRE_MESSAGE(in, "cannot read " << p);
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}

const json::value& schema(const std::string& kind) {
  static std::map<std::string, json::value> cache;
  auto it = cache.find(kind);
  if (it == cache.end()) it = cache.emplace(kind, read_json(schemas_dir / (kind + ".schema.json"))).first;
  return it->second;
}

void conforms(const std::string& text, const std::string& kind, const std::string& what) {
  const std::string why = schema_violation(json::parse(text), schema(kind));
  BOOST_TEST(why.empty(), what << " (" << kind << "): " << why);
}

std::string output_of(const std::vector<std::string>& args) {
  const auto r = run(args);
  BOOST_REQUIRE_MESSAGE(r.code == 0, r.err + r.out);
  return r.out;
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_validator_refuses_what_the_schema_does_not_allow) {
  const json::value s = json::parse(R"({"type": "object", "required": ["a"], "additionalProperties": false,
    "properties": {"a": {"type": "integer"}, "b": {"type": ["null", "string"]},
                   "c": {"type": "array", "items": {"type": "object", "required": ["x"], "additionalProperties": false,
                                                    "properties": {"x": {"type": "number"}}}}}})");
  BOOST_TEST(schema_violation(json::parse(R"({"a": 1})"), s) == "");
  BOOST_TEST(schema_violation(json::parse(R"({"a": 1, "b": null, "c": [{"x": 1}, {"x": 2.5}]})"), s) == "");
  BOOST_TEST(schema_violation(json::parse(R"({"b": "x"})"), s) == "$: required key 'a' missing");
  BOOST_TEST(schema_violation(json::parse(R"({"a": 1, "d": 2})"), s) == "$: key 'd' is not in the schema");
  BOOST_TEST(schema_violation(json::parse(R"({"a": 1.5})"), s) == "$.a: not of type integer");
  BOOST_TEST(schema_violation(json::parse(R"({"a": 1, "b": 3})"), s) == "$.b: not of type null|string");
  BOOST_TEST(schema_violation(json::parse(R"({"a": 1, "c": [{"x": 1}, {"y": 1}]})"), s) == "$.c[1]: required key 'x' missing");
  BOOST_TEST(schema_violation(json::parse(R"({"a": 1, "c": [{"x": "1"}]})"), s) == "$.c[0].x: not of type number");
  BOOST_TEST(schema_violation(json::parse(R"([1])"), s) == "$: not of type object");
}

BOOST_AUTO_TEST_CASE(a_schema_is_published_for_every_kind) {
  for (const char* kind : {"certify", "claim-report", "dashed", "derivation", "diagram", "evaluation", "index", "physical", "plane", "regions"}) {
    const json::value& s = schema(kind);
    BOOST_TEST(s.peek("$schema") != nullptr, kind);
    BOOST_TEST(*s.peek("type")->as_string() == "object", kind);
  }
}

BOOST_AUTO_TEST_CASE(fresh_certificates_of_every_kind_conform) {
  conforms(output_of({"eval", "--region", "1", "--b", "1.18188", "--format", "json"}), "evaluation", "eval on the curve");
  conforms(output_of({"eval", "--a", "1.2", "--b", "0.8", "--format", "json"}), "evaluation", "eval at a point");
  conforms(output_of({"eval", "--a", "0.5", "--b", "3", "--format", "json"}), "evaluation", "eval where |A| > 1");
  conforms(output_of({"eval", "--region", "2", "--b", "0.7", "--prec", "256", "--format", "json"}), "evaluation", "eval at 256 bits");
  conforms(output_of({"eval", "--region", "1", "--b", "1.18188", "--route", "both", "--format", "json"}), "evaluation", "eval --route both");
  conforms(output_of({"eval", "--a", "0.8", "--b", "1.0", "--route", "map", "--prec", "128", "--format", "json"}), "evaluation", "eval --route map");
  conforms(output_of({"physical", "--radius", "0.05", "--spin", "20", "--axis", "vertical", "--height", "0.01", "--format", "json"}), "physical", "physical");
  conforms(output_of({"certify", "--region", "1", "--range", "0,20", "--format", "json"}), "certify", "certify, whole curve");
  conforms(output_of({"certify", "--region", "2", "--endpoints-only", "--format", "json"}), "certify", "certify, brackets only");
  conforms(output_of({"certify", "--region", "1", "--range", "0,20", "--map-boxes-from", "2", "--format", "json"}), "certify", "certify --map-boxes-from");
  conforms(output_of({"regions", "--from", "1", "--to", "2", "--format", "json"}), "regions", "regions");
  conforms(output_of({"derive", "--format", "json"}), "derivation", "derive");
  conforms(output_of({"dashed", "--region", "1", "--b-max", "1.5", "--cells", "4", "--format", "json"}), "dashed", "dashed");
  const std::string dir = testing_support::temp_dir("schemas_plane");
  conforms(output_of({"plane", "--region", "1", "--b-min", "0.3", "--b-max", "0.31", "--out", dir, "--format", "json"}), "plane", "plane (summary)");
  conforms(file_text(std::filesystem::path(dir) / "plane_region1.json"), "plane", "plane (with its box list)");
  const std::string dg = testing_support::temp_dir("schemas_diagram");
  output_of({"diagram", "--regions", "1", "--b-max", "1.5", "--cells", "8", "--out", dg});
  conforms(file_text(std::filesystem::path(dg) / "diagram.json"), "diagram", "diagram");
}

// Every JSON file the main job's proofs write (claim reports, plane box lists, the index).
BOOST_AUTO_TEST_CASE(the_reports_of_the_published_claims_conform) {
  const char* dir = std::getenv("DISKCERT_REPORTS_DIR");
  BOOST_REQUIRE_MESSAGE(dir, "DISKCERT_REPORTS_DIR is not set (ctest sets it to the folder prove_published_claims writes)");
  BOOST_REQUIRE_MESSAGE(std::filesystem::is_directory(dir), std::string(dir) + " does not exist: run the prove_published_claims test first");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".json") continue;
    const std::string kind = name == "index.json" ? "index" : name == "diagram.json" ? "diagram" : name.ends_with(".boxes.json") ? "plane" : "claim-report";
    conforms(file_text(e.path()), kind, name);
    ++files;
  }
  BOOST_TEST(files >= 20);
}
