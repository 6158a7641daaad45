// The command line: every error path gives one line on stderr, nothing on stdout and exit
// code 2; the JSON contract of `diskcert eval` (its keys are a contract); --only computes
// only what it must.
#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "json/json.hpp"
#include "test_support.hpp"

using namespace diskcert;
namespace fs = std::filesystem;

namespace {
using testing_support::run;
// The JSON a command printed, read back (the contract is its keys and values, not its layout).
json::value out_json(const testing_support::run_result& r) { return json::parse(r.out); }
bool has_key(const json::value& v, const std::string& key) { return v.find(key) != nullptr; }
std::string text_of(const json::value& v, const std::string& key) {
  const json::value* f = v.find(key);
  return f && f->as_string() ? *f->as_string() : "";
}
std::optional<long long> integer_of(const json::value& v, const std::string& key) {
  const json::value* f = v.find(key);
  return f ? f->as_integer() : std::nullopt;
}
std::string enclosure_end(const json::value& v, const std::string& key, const char* end) {
  const json::value* f = v.find(key);
  return f ? text_of(*f, end) : "";
}
}  // namespace

BOOST_AUTO_TEST_CASE(bad_input_is_rejected_with_exit_code_2) {
  const std::vector<std::vector<std::string>> bad = {
      {"eval", "--region", "1", "--b", "0"},       {"eval", "--region", "1", "--b", "-1"},
      {"eval", "--region", "1", "--b", "nan"},     {"eval", "--region", "1", "--b", "NaN"},
      {"eval", "--region", "1", "--b", "inf"},     {"eval", "--region", "1", "--b", "1.2.3"},
      {"eval", "--region", "0", "--b", "1"},       {"eval", "--region", "-3", "--b", "1"},
      {"eval", "--region", "x", "--b", "1"},       {"eval", "--region", "1.5", "--b", "1"},
      {"eval", "--a", "0", "--b", "1"},            {"eval", "--a", "-1", "--b", "1"},
      {"eval", "--a", "nan", "--b", "1"},          {"eval", "--a", "1.0", "--b", "0"},
      {"eval", "--region", "1"},                   {"eval", "--b", "1"},
      {"eval", "--region", "1", "--a", "1", "--b", "1"},
      {"eval", "--region", "1", "--b", "1", "--prec", "32"},
      {"eval", "--region", "1", "--b", "1", "--prec", "5000"},
      {"eval", "--region", "1", "--b", "1", "--prec", "abc"},
      {"eval", "--region", "1", "--b", "1", "--route", "maps"},
      {"eval", "--region", "1", "--b", "1", "--route", "map", "--only", "c11"},
      {"eval", "--region", "1", "--b", "1", "--route", "both", "--tol", "1e-20"},
      {"eval", "--region", "1", "--b", "1", "--format", "xml"},
      {"eval", "--region", "1", "--b", "1", "--only", "delta,foo"},
      {"eval", "--region", "1", "--b", "1", "--only", ""},
      {"eval", "--region", "1", "--b", "1", "--bogus", "1"},
      {"eval", "--region", "1", "--b", "1", "--b", "2"},
      {"eval", "--region", "1", "--b"},
      {"eval", "stray"},
      {"frobnicate"},
      {},
      {"eval", "--a", "3.14159265358979323846264338327950288", "--b", "1"},  // a on a line k pi/2 to double precision
      {"eval", "--region", "1", "--b", "1", "--tol", "0"},
      {"eval", "--region", "1", "--b", "1", "--tol", "abc"},
      {"eval", "--region", "1", "--b", "1", "--digits", "0"},
      {"certify", "--region", "1", "--digits", "x"},
      {"certify", "--region", "1", "--range", "inf,inf"},  {"certify", "--region", "1", "--range", "-0,1"},
      {"table", "--region", "1", "--range", "0,inf"},
      {"certify", "--region", "1", "--range", "-1,1"},
      {"derive", "--points", "1 x"},               {"derive", "--points", "0 1"},
      {"derive", "--points", ""},                  {"derive", "--prec", "20"},
      {"derive", "--tol", "nan"},                  {"derive", "--tol", "1e-9x"},
      {"derive", "--samples", "0"},                {"derive", "--format", "pdf"},
  };
  for (const auto& args : bad) {
    const auto r = run(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    BOOST_TEST(r.code == 2, "exit code " << r.code << " for: " << joined);
    BOOST_TEST(r.out.empty(), "stdout not empty for: " << joined);
    BOOST_TEST(!r.err.empty(), "no message for: " << joined);
    // one line, or the usage text when no command is given
    BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') <= (args.empty() ? 150 : 12), "message too long for: " << joined);
  }
}

BOOST_AUTO_TEST_CASE(eval_json_contract_on_the_resonance_curve) {
  const auto r = run({"eval", "--region", "1", "--b", "1.22", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value j = out_json(r);
  for (const char* k : {"a", "A", "abs_A", "lambda", "kappa", "c20", "c11", "c02", "delta", "d", "e", "rho", "region", "n",
                        "precision_bits", "verdict", "seconds"})
    BOOST_TEST(has_key(j, k), "missing key " << k);
  BOOST_TEST(text_of(j, "verdict") == stability_text(stability::unstable));
  BOOST_TEST(integer_of(j, "n").value_or(-1) == 1);
  BOOST_TEST(integer_of(j, "precision_bits").value_or(-1) == 53);
  // the printed decimal ends are themselves an enclosure of the engine's interval
  const auto ev = evaluate_resonant_text<idouble>(1, "1.22", q_delta);  // what eval computes in double
  const std::string lo = enclosure_end(j, "delta", "lo"), hi = enclosure_end(j, "delta", "hi");
  BOOST_TEST_REQUIRE(!lo.empty());
  testing_support::mp x(200), y(200);
  mpfr_set_str(x.v, lo.c_str(), 10, MPFR_RNDN);
  mpfr_set_str(y.v, hi.c_str(), 10, MPFR_RNDN);
  BOOST_TEST(mpfr_cmp_d(x.v, ev.delta->lower()) <= 0);
  BOOST_TEST(mpfr_cmp_d(y.v, ev.delta->upper()) >= 0);
  BOOST_TEST(lo.size() >= 17u);
}

// --route both: the paper route's keys, the map route under "map", routes_agree; --route map: the map's own.
BOOST_AUTO_TEST_CASE(eval_routes_json_contract) {
  const auto r = run({"eval", "--region", "2", "--b", "0.62", "--route", "both", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value j = out_json(r);
  for (const char* k : {"delta", "rho", "c11", "route", "map", "map_seconds", "routes_agree"}) BOOST_TEST(has_key(j, k), "missing key " << k);
  BOOST_TEST(j.find("routes_agree")->as_bool().value_or(false));
  BOOST_TEST(text_of(j, "route") == "both");
  const json::value& m = *j.find("map");
  for (const char* k : {"method", "degree", "newton_steps", "A", "lambda", "lambda_mod_1", "delta", "rho", "resonance", "normal_form", "verdict"})
    BOOST_TEST(has_key(m, k), "missing map key " << k);
  BOOST_TEST(text_of(m, "verdict") == text_of(j, "verdict"));
  const auto rm = run({"eval", "--a", "0.8", "--b", "1.0", "--route", "map", "--prec", "128", "--format", "json"});
  BOOST_TEST_REQUIRE(rm.code == 0);
  const json::value jm = out_json(rm);
  BOOST_TEST(text_of(jm, "route") == "map");
  BOOST_TEST(has_key(jm, "delta"));
  BOOST_TEST(!has_key(jm, "c11"));
  BOOST_TEST(!has_key(jm, "rho"));  // off resonance: no resonant term
  BOOST_TEST(text_of(jm, "verdict") == stability_text(stability::stable));
}

BOOST_AUTO_TEST_CASE(eval_json_at_high_precision_prints_more_digits) {
  const auto r = run({"eval", "--region", "2", "--b", "0.62", "--prec", "256", "--format", "json", "--only", "delta,rho"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value j = out_json(r);
  BOOST_TEST(integer_of(j, "precision_bits").value_or(-1) == 256);
  BOOST_TEST(enclosure_end(j, "delta", "lo").size() >= 78u);
  BOOST_TEST(!has_key(j, "c11"));  // not asked for: absent
  BOOST_TEST(has_key(j, "rho"));
}

BOOST_AUTO_TEST_CASE(only_computes_what_it_needs) {
  const idouble a = parse_interval<idouble>("1.0"), b = parse_interval<idouble>("0.5");
  const auto ev = evaluate_point<idouble>(a, b, q_A | q_lambda);
  BOOST_TEST(!ev.integrals_done);  // no integral evaluated
  BOOST_TEST(ev.lambda.has_value());
  BOOST_TEST(!ev.delta.has_value());
  BOOST_TEST(!ev.c11.has_value());
  const auto r = run({"eval", "--a", "1.0", "--b", "0.5", "--only", "A,lambda", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value j = out_json(r);
  BOOST_TEST((has_key(j, "A") && has_key(j, "lambda")));
  BOOST_TEST((!has_key(j, "delta") && !has_key(j, "c02") && !has_key(j, "rho") && !has_key(j, "kappa")));
  BOOST_TEST(!has_key(*j.find("proof"), "quadrature"));
  BOOST_TEST(j.find("verdict")->is_null());
  const auto c11_only = evaluate_resonant<idouble>(1, b, q_c11);
  BOOST_TEST((c11_only.c11.has_value() && !c11_only.c02.has_value() && !c11_only.d.has_value()));
}

BOOST_AUTO_TEST_CASE(first_approximation_instability_gets_nothing_else) {
  const auto ev = evaluate_point<idouble>(parse_interval<idouble>("2.0"), parse_interval<idouble>("0.3"), q_all);
  BOOST_TEST(ev.verdict == stability::unstable_first_approximation);
  BOOST_TEST((ev.A.has_value() && !ev.lambda && !ev.kappa && !ev.c11 && !ev.delta && !ev.rho));
  const auto r = run({"eval", "--a", "2.0", "--b", "0.3", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value j = out_json(r);
  BOOST_TEST(text_of(j, "verdict") == stability_text(stability::unstable_first_approximation));
  BOOST_TEST(has_key(j, "A"));
  for (const char* k : {"lambda", "kappa", "c11", "c02", "delta", "d", "e", "rho"}) BOOST_TEST(!has_key(j, k), k);
}

BOOST_AUTO_TEST_CASE(non_resonant_point_has_no_d_e_rho) {
  const auto ev = evaluate_point<idouble>(parse_interval<idouble>("1.0"), parse_interval<idouble>("0.5"), q_all);
  BOOST_TEST(!ev.n.has_value());
  BOOST_TEST((ev.delta.has_value() && !ev.rho && !ev.d));
  BOOST_TEST(ev.verdict == stability::stable);
  const json::value j = out_json(run({"eval", "--a", "1.0", "--b", "0.5", "--format", "json"}));
  BOOST_TEST(j.find("n")->is_null());
  BOOST_TEST((has_key(j, "delta") && !has_key(j, "rho") && !has_key(j, "d")));
  BOOST_TEST(text_of(j, "verdict") == stability_text(stability::stable));
}

BOOST_AUTO_TEST_CASE(tolerance_escalates_the_precision) {
  // region 2 in double intervals reaches about 1e-15; --tol 1e-20 must climb to MPFR and meet it
  const auto r = run({"eval", "--region", "2", "--b", "0.62", "--only", "delta,rho", "--tol", "1e-20", "--format", "json"});
  BOOST_TEST_REQUIRE(r.code == 0);
  const json::value j = out_json(r);
  BOOST_TEST(j.find("tolerance")->find("met")->as_bool().value_or(false));
  BOOST_TEST(text_of(j, "arithmetic") == interval_traits<imp>::name);  // the answer is not the double one
  testing_support::mp lo(300), hi(300), w(300);
  mpfr_set_str(lo.v, enclosure_end(j, "delta", "lo").c_str(), 10, MPFR_RNDN);
  mpfr_set_str(hi.v, enclosure_end(j, "delta", "hi").c_str(), 10, MPFR_RNDN);
  mpfr_sub(w.v, hi.v, lo.v, MPFR_RNDU);
  BOOST_TEST(mpfr_cmp_d(w.v, 2e-20) <= 0);
  // and 1e-12 is met in double intervals already
  const json::value d = out_json(run({"eval", "--region", "2", "--b", "0.62", "--only", "delta,rho", "--tol", "1e-12", "--format", "json"}));
  BOOST_TEST(d.find("tolerance")->find("met")->as_bool().value_or(false));
  BOOST_TEST(integer_of(d, "precision_bits").value_or(-1) == 53);
}

BOOST_AUTO_TEST_CASE(text_output_and_version) {
  const auto r = run({"eval", "--region", "3", "--b", "0.42"});
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out.find("verdict: unstable") != std::string::npos);
  BOOST_TEST(run({"version"}).out.find("diskcert") == 0u);
  BOOST_TEST(run({"--help"}).code == 0);
}

BOOST_AUTO_TEST_CASE(derive_reports_the_derivation_checks) {
  const auto r = run({"derive", "--points", "1.2 1.2; 2.9 0.62", "--samples", "3", "--prec", "53", "--format", "json"});
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.find("\"disagrees\": 2") != std::string::npos, r.out);  // the two wrong coefficients of (3.4)
  BOOST_TEST(r.out.find("\"undecided\": 0") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("\"quantity\": \"x1^4\"") != std::string::npos);
  // a tolerance double intervals cannot meet: undecided, exit 5, never "agrees" for all
  const auto u = run({"derive", "--points", "1.2 1.2", "--samples", "2", "--prec", "53", "--tol", "1e-30"});
  BOOST_TEST(u.code == 5);
}

BOOST_AUTO_TEST_CASE(help_version_and_exit_codes) {
  for (const char* cmd : {"eval", "certify", "prove", "check", "table", "derive", "diagram", "physical", "bench"})
    for (const char* h : {"--help", "-h"}) {
      const auto r = run({cmd, h});
      BOOST_TEST(r.code == 0, cmd << " " << h);
      BOOST_TEST(r.out.find(std::string("diskcert ") + cmd) != std::string::npos, r.out);
    }
  BOOST_TEST(run({"eval", "--help"}).out.find("--tol") != std::string::npos);
  BOOST_TEST(run({"certify", "-h"}).out.find("--threads") != std::string::npos);
  for (const char* v : {"--version", "-V", "version"}) {
    const auto r = run({v});
    BOOST_TEST(r.code == 0);
    BOOST_TEST(r.out.find("MPFR") != std::string::npos);
    BOOST_TEST(r.out.find("commit") != std::string::npos);
  }
  const auto needs = run({"eval", "--region", "--b", "1"});
  BOOST_TEST(needs.code == 2);
  BOOST_TEST(needs.err.find("--region needs a value") != std::string::npos, needs.err);
  BOOST_TEST(run({"evl"}).err.find("did you mean 'eval'") != std::string::npos);
  BOOST_TEST(run({"eval", "--regoin", "1", "--b", "1"}).err.find("did you mean '--region'") != std::string::npos);
  const auto miss = run({"physical", "--spin", "3"});
  BOOST_TEST(miss.code == 2);
  BOOST_TEST((miss.err.find("--radius") != std::string::npos && miss.err.find("--axis") != std::string::npos && miss.err.find("--height") != std::string::npos));
  const auto io = run({"table", "--region", "1", "--points", "2", "--out", "/nonexistent-dir/x.csv"});
  BOOST_TEST(io.code == 6, io.err);
  BOOST_TEST(run({"certify", "--region", "4", "--endpoints-only"}).err.find("nothing to certify") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(help_opens_with_one_line_per_command_and_each_sub_command_has_its_own) {
  const auto h = run({"--help"});
  BOOST_TEST(h.code == 0);
  const long lines = std::count(h.out.begin(), h.out.end(), '\n');
  BOOST_TEST(lines <= 25, h.out);
  for (const char* c : {"eval", "certify", "prove", "check", "simulate", "plane", "table", "derive", "diagram", "dashed", "physical", "bench", "version"})
    BOOST_TEST(std::regex_search(h.out, std::regex(std::string("\n  ") + c + " +[A-Za-z]")), c);
  BOOST_TEST(h.out.find("diskcert COMMAND --help") != std::string::npos);
  BOOST_TEST(h.out.find("--threads") == std::string::npos);  // no options: they are in each command's help
  const auto merge = run({"plane", "merge", "--help"});
  BOOST_TEST(merge.code == 0);
  BOOST_TEST(merge.out.rfind("diskcert plane merge DIR", 0) == 0, merge.out);
  BOOST_TEST(merge.out.find("--eta") == std::string::npos);
  BOOST_TEST(run({"plane", "--help"}).out.find("--eta") != std::string::npos);
  const auto error = run({"bench", "error", "--help"});
  BOOST_TEST(error.out.rfind("diskcert bench error", 0) == 0, error.out);
  BOOST_TEST(error.out.find("--arith") == std::string::npos);
  BOOST_TEST(run({"bench", "extremes", "-h"}).out.rfind("diskcert bench extremes", 0) == 0);
  BOOST_TEST(run({"bench", "certify", "--help"}).out.rfind("diskcert bench certify", 0) == 0);
  BOOST_TEST(run({"help", "plane", "merge"}).out == merge.out);
  BOOST_TEST(run({"help", "eval"}).out == run({"eval", "--help"}).out);
}

// What the documentation says, item by item: each either works or is refused saying what lies outside
// this release (and with the documented exit code).
BOOST_AUTO_TEST_CASE(documented_limits_are_refused_saying_what_is_outside_this_release) {
  const auto under = run({"eval", "--region", "1", "--b", "1e-400"});
  BOOST_TEST(under.code == 2);
  BOOST_TEST(under.err.find("underflows") != std::string::npos, under.err);
  BOOST_TEST(run({"eval", "--region", "1", "--b", "0"}).err.find("must be > 0") != std::string::npos);
  const auto sim = run({"simulate", "--region", "3", "--a", "0.8", "--b", "1", "--iterates", "10"});
  BOOST_TEST(sim.code == 2);
  BOOST_TEST(sim.err.find("lies in region 1, not in region 3") != std::string::npos, sim.err);
  BOOST_TEST(run({"simulate", "--region", "1", "--a", "0.8", "--b", "1", "--iterates", "10", "--directions", "2"}).code == 0);
  const auto plane = run({"plane", "--region", "1001"});
  BOOST_TEST(plane.code == 2);
  BOOST_TEST(plane.err.find("regions 1 to 1000") != std::string::npos, plane.err);
  const auto dashed = run({"dashed", "--region", "13"});
  BOOST_TEST(dashed.code == 2);
  BOOST_TEST(dashed.err.find("regions 1 to 12") != std::string::npos, dashed.err);
  // certify: "NOT certified" is exit 5 (undecided), a certified curve exit 0
  const auto cut = run({"certify", "--region", "1", "--range", "1.1818744040863,1.1818744040864"});  // a range around a section end
  BOOST_TEST(cut.out.find("NOT certified") != std::string::npos, cut.out);
  BOOST_TEST(cut.code == 5);
  const auto whole = run({"certify", "--region", "1", "--range", "1.19,1.2"});
  BOOST_TEST(whole.out.find("NOT certified") == std::string::npos);
  BOOST_TEST(whole.code == 0);
  // the quadrature's work limit (the last region at b = 1, about 30 s): undecided, exit 5, nothing verified
  // or refuted, and said to lie outside this release (doc/reference.md, regions in this release)
  const auto far = run({"eval", "--region", "100000", "--b", "1", "--format", "json"});
  BOOST_TEST(far.code == 5);
  BOOST_TEST(far.err.find("undecided, outside this release: quadrature: work limit reached") != std::string::npos, far.err);
  BOOST_TEST(far.out.find("\"verdict\"") == std::string::npos, far.out);
}

// An option with a few names is parsed once into its enumeration (cli.hpp choice_option): a name that is
// none of them is refused with exit 2 and a message listing the allowed names, in order, as each
// enumeration's text function writes them.
BOOST_AUTO_TEST_CASE(choice_options_list_their_names_and_refuse_others) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"eval", "--region", "1", "--b", "1.2", "--format", "xml"}, "--format must be json or text, got 'xml'"},
      {{"eval", "--region", "1", "--b", "1.2", "--route", "paperx"}, "--route must be paper, map, both or scaled, got 'paperx'"},
      {{"certify", "--region", "1", "--format", "JSON"}, "--format must be json, md or text, got 'JSON'"},
      {{"certify", "--region", "1", "--large-b-route", "both"}, "--large-b-route must be map or paper, got 'both'"},
      {{"physical", "--radius", "0.1", "--spin", "10", "--axis", "up", "--height", "1"}, "--axis must be vertical or horizontal, got 'up'"},
      {{"derive", "--format", "text"}, "--format must be md or json, got 'text'"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run(args);
    BOOST_TEST(r.code == 2, args[0] << ": exit " << r.code);
    BOOST_TEST(r.err.find(message) != std::string::npos, args[0] << ": " << r.err);
  }
  // and an accepted name is the default it names (the same first line; later lines carry timings)
  const auto first_line = [](const std::string& t) { return t.substr(0, t.find('\n')); };
  const auto d = run({"eval", "--region", "1", "--b", "1.2", "--only", "delta"});
  const auto t = run({"eval", "--region", "1", "--b", "1.2", "--only", "delta", "--format", "text"});
  BOOST_TEST((d.code == 0 && t.code == 0));
  BOOST_TEST(first_line(d.out) == first_line(t.out));
}

// ---- oversized decimals are bad input ----

BOOST_AUTO_TEST_CASE(oversized_decimals_are_bad_input) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"certify", "--region", "1", "--width", "1e-400"},
                                                               {"certify", "--region", "1", "--tol", "1e-400"},
                                                               {"certify", "--region", "1", "--range", "1e400,1e401"},
                                                               {"certify", "--region", "1", "--range", "0.1,1e400"},
                                                               {"eval", "--region", "1", "--b", "1.2", "--tol", "1e-400"},
                                                               {"table", "--region", "1", "--range", "1e-400,1"},
                                                               {"derive", "--tol", "1e-400"}}) {
    const auto r = run(args);
    BOOST_TEST(r.code == 2, args[0] << " " << args.back() << ": " << r.err);
    BOOST_TEST(r.err.find("stod") == std::string::npos);
  }
  const fs::path d = fs::temp_directory_path() / ("diskcert-oversized-" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "x.claim") << "claim: section\nregion: 1\npublished: 1.18188 1.26758\nrange: 0.05 1e400\n";
  const auto r = run({"prove", d.string(), "--out", (d / "reports").string()});
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("x.claim:4:") != std::string::npos, r.err);
  fs::remove_all(d);
}
