// Certification of the instability sections: the zeros it certifies are checked against the
// independent reference model, the published values are compared correctly, and every
// wrong claim is refused (never "certified").
#define BOOST_TEST_MODULE certify
#include <boost/test/unit_test.hpp>

#include <limits>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "certify/certify.hpp"
#include "map/map_route.hpp"
#include "certify/claim_job.hpp"
#include "proof/claim.hpp"
#include "cli/cli.hpp"
#include "interval/decimal.hpp"
#include "reference_model.hpp"
#include "test_support.hpp"

using namespace diskcert;
namespace fs = std::filesystem;

namespace {
using testing_support::run;
fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("diskcert-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// g-(b) = delta + rho by the independent reference at a decimal b
reference::real reference_g(int l, const std::string& b, bool left) {
  const auto r = reference::on_resonance(l, b);
  return left ? r.delta + r.rho : r.delta - r.rho;
}
}  // namespace

BOOST_AUTO_TEST_CASE(rounding_to_printed_digits) {
  precision_guard g(128);
  const auto mk = [](const char* s) { return parse_interval<imp>(s); };
  const imp x = mk("1.1818744040863");
  BOOST_TEST(*round_decimals(x.lower(), x.upper(), 5) == "1.18187");
  const imp y = mk("0.616195581627");
  BOOST_TEST(*round_decimals(y.lower(), y.upper(), 5) == "0.61620");
  const imp z = mk("[1.234544, 1.234556]");  // rounds to 1.23454 at one end, 1.23456 at the other
  BOOST_TEST(!round_decimals(z.lower(), z.upper(), 5).has_value());
  const imp w = mk("0.000004");
  BOOST_TEST(*round_decimals(w.lower(), w.upper(), 5) == "0.00000");
}

BOOST_AUTO_TEST_CASE(endpoints_of_region_1_against_the_reference) {
  certify_options o;
  o.region = 1;
  o.whole_curve = false;
  o.published = read_published(default_published_path());
  const certify_result r = certify_region(o);
  BOOST_TEST_REQUIRE(r.roots.size() == 2u);
  for (const auto& c : r.roots) {
    BOOST_TEST((c.exists && c.unique));
    testing_support::mp w(400);
    mpfr_sub(w.v, c.hi.get(), c.lo.get(), MPFR_RNDU);
    BOOST_TEST(mpfr_cmp_d(w.v, 1e-30) <= 0);
    // the independent reference sees the same sign change at the bracket ends
    const bool left = c.kind == curve_fn::left;
    const auto glo = reference_g(1, decimal_down(c.lo, 60), left);
    const auto ghi = reference_g(1, decimal_up(c.hi, 60), left);
    BOOST_TEST(glo * ghi < 0, curve_fn_name(c.kind) << " end: reference signs " << glo.str(5) << " " << ghi.str(5));
  }
  // the paper's printed ends lie inside the certified section; only their last digit is off
  BOOST_TEST_REQUIRE(r.published.size() == 2u);
  for (const auto& p : r.published) {
    BOOST_TEST((p.inside_section && *p.inside_section));
    BOOST_TEST(p.correctly_rounded.has_value());
  }
}

BOOST_AUTO_TEST_CASE(whole_curve_on_a_short_range) {
  const certify_result r = testing_support::certify_region_1();
  BOOST_TEST(r.whole_curve_certified);
  BOOST_TEST(r.undecided.empty());
  BOOST_TEST_REQUIRE(r.sections.size() == 1u);
  int dz = 0;
  for (const auto& c : r.roots)
    if (c.kind == curve_fn::delta) {
      ++dz;
      BOOST_TEST((r.roots[*r.sections[0].left].hi < c.lo && c.hi < r.roots[*r.sections[0].right].lo));  // inside
    }
  BOOST_TEST(dz == 1);
  BOOST_TEST(r.boxes > 10);
  // the decided boxes tile the range with no gap, and each carries the enclosures behind its signs
  BOOST_TEST_REQUIRE(static_cast<int>(r.decided.size()) == r.boxes);
  BOOST_TEST((r.decided.front().b_lo <= mp_real(1.0)));
  BOOST_TEST((r.decided.back().b_hi >= mp_real(1.4)));
  for (size_t i = 1; i < r.decided.size(); ++i) BOOST_TEST((r.decided[i].b_lo == r.decided[i - 1].b_hi));
  for (const auto& b : r.decided)
    for (size_t k = 0; k < 3; ++k) {
      const mp_real &lo = b.value[k].first, &hi = b.value[k].second;
      const bool monotone = b.derivative[k].has_value();
      const mp_real zero(0.0);
      if (b.sign[k] > 0) BOOST_TEST((lo > zero || monotone));
      if (b.sign[k] < 0) BOOST_TEST((hi < zero || monotone));
      if (b.sign[k] == 0) BOOST_TEST((lo <= zero && hi >= zero && monotone));
      if (monotone) BOOST_TEST((b.derivative[k]->first > zero || b.derivative[k]->second < zero));
    }
}

// Large b: the boxes above map_boxes_from are the map route's, below it the paper route's; the curve
// is certified on [10, 1e6] in regions 1-3, stable at both ends, with no zero; with the map route
// switched off the same range is the paper route's alone (checked on a short piece).
BOOST_AUTO_TEST_CASE(large_b_boxes_by_the_map_route) {
  // fails fast where the map route cannot enclose a thick box at large b (the branch and bound would
  // only bisect): a box of relative width 1e-2 at b = 1e5 is decided stable
  BOOST_REQUIRE(map_curve_point<idouble>(1, idouble(1e5, 1.01e5)).g[1].lower() > 0);
  for (int l = 1; l <= 3; ++l) {
    certify_options o;
    o.region = l;
    o.range_lo = "10";
    o.range_hi = "1e6";
    o.threads = 2;
    const certify_result r = certify_region(o);
    BOOST_TEST(r.whole_curve_certified, "region " << l);
    BOOST_TEST(r.roots.empty());
    BOOST_TEST((r.at_range_lo == range_end_state::stable && r.at_range_hi == range_end_state::stable));
    int by_map = 0;
    for (const auto& b : r.decided) {
      const bool map = b.route == box_route::map;
      by_map += map;
      BOOST_TEST((map ? b.b_lo >= mp_real(map_boxes_from_default) : b.b_hi <= mp_real(map_boxes_from_default)));
      for (size_t k = 0; k < 3; ++k) BOOST_TEST((b.sign[k] == 1 && (!map || !b.derivative[k])));
    }
    BOOST_TEST(by_map > 100);
    BOOST_TEST(by_map < static_cast<int>(r.decided.size()));
  }
  certify_options o;
  o.range_lo = "20";
  o.range_hi = "21";
  o.map_boxes_from = std::numeric_limits<double>::infinity();
  const certify_result r = certify_region(o);
  BOOST_TEST(r.whole_curve_certified);
  for (const auto& b : r.decided) BOOST_TEST((b.route == box_route::paper));
}

BOOST_AUTO_TEST_CASE(threads_do_not_change_the_certificate) {
  std::string outs[2];
  for (int t : {1, 2}) {
    auto r = run({"certify", "--region", "2", "--range", "0.6,0.65", "--width", "1e-20", "--format", "json", "--threads", std::to_string(t)});
    BOOST_TEST_REQUIRE(r.code == 0);
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);)
      // all but the timings and the time of writing (the run's "utc")
      if (line.find("\"seconds\"") == std::string::npos && line.find("\"step\"") == std::string::npos && line.find("\"utc\"") == std::string::npos)
        outs[t - 1] += line + "\n";
  }
  BOOST_TEST(outs[0] == outs[1]);
}

BOOST_AUTO_TEST_CASE(certify_json_contract) {
  const auto res = run({"certify", "--region", "1", "--endpoints-only", "--width", "1e-20", "--format", "json"});
  BOOST_TEST_REQUIRE(res.code == 0);
  for (const char* k : {"region", "n", "endpoints", "side", "b", "exists", "unique", "published", "published_inside_section",
                        "published_correctly_rounded", "correctly_rounded", "delta_zero", "range", "whole_curve_certified",
                        "undecided_boxes", "seconds"})
    BOOST_TEST(res.out.find(std::string("\"") + k + "\":") != std::string::npos, "missing key " << k);
  BOOST_TEST(res.out.find("\"published_correctly_rounded\": false") != std::string::npos);  // 1.18188 is not 1.18187
}

BOOST_AUTO_TEST_CASE(claims_that_must_be_refused) {
  const fs::path d = temp_dir("refuse");
  // published values: the true ones, one with a digit changed, one shifted, one of another region, one off the branch
  write(d / "pub.csv",
        "region,side,printed,source\n"
        "1,left,1.18188,paper\n1,right,1.26758,paper\n"
        "1,left,1.18198,one digit changed\n"
        "1,right,1.26958,shifted by 2e-3\n"
        "2,left,1.18188,region 1 value claimed for region 2\n"
        "3,right,0.00001,too close to b = 0\n");
  const std::vector<published_endpoint> pub = read_published((d / "pub.csv").string());
  const auto outcome = [&](const std::string& text) {
    const claim c = parse_claim_text(text, "test.claim");
    if (c.is_derivation()) return judge_derivation(c, check_derivation(c.derivation)).outcome;
    return judge(c, certify_region(certify_job(c, pub))).outcome;
  };
  BOOST_TEST(outcome("claim: endpoint\nregion: 1\nside: left\npublished: 1.18198\nwidth: 1e-20\n") == claim_outcome::refuted);
  BOOST_TEST(outcome("claim: endpoint\nregion: 1\nside: right\npublished: 1.26958\nwidth: 1e-20\n") != claim_outcome::certified);
  BOOST_TEST(outcome("claim: endpoint\nregion: 2\nside: left\npublished: 1.18188\nwidth: 1e-20\n") == claim_outcome::undecided);
  BOOST_TEST(outcome("claim: endpoint\nregion: 3\nside: right\npublished: 0.00001\nwidth: 1e-20\n") == claim_outcome::undecided);
  BOOST_TEST(outcome("claim: section\nregion: 1\npublished: 1.18198 1.26758\nrange: 1.0 1.4\nwidth: 1e-20\n") == claim_outcome::refuted);
  // (3.4) as printed has two wrong coefficients; a tolerance below what 64 bits resolve cannot certify
  BOOST_TEST(outcome("claim: series_3_4\npoints: 1.2 1.2\nv_samples: 4\nprecision: 64\ntolerance: 1e-12\n") == claim_outcome::refuted);
  const std::string tight = "claim: perturbed_hamiltonian\npoints: 1.2 1.2\nv_samples: 4\nprecision: 64\ntolerance: 1e-30\n";
  BOOST_TEST(outcome(tight) == claim_outcome::undecided);
  // through the command line: an undecided claim fails the run with exit 5, its report is still written
  fs::create_directories(d / "proofs");
  write(d / "proofs" / "tight.claim", tight);
  const auto r = run({"prove", (d / "proofs").string(), "--out", (d / "reports").string(), "--threads", "1"});
  BOOST_TEST(r.code == 5, r.out + r.err);
  BOOST_TEST(fs::exists(d / "reports" / "index.md"));
  BOOST_TEST(fs::exists(d / "reports" / "tight.json"));
  fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(malformed_claim_files_name_file_and_line) {
  const fs::path d = temp_dir("malformed");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"claim: endpoint\nregion: 1\nside: up\npublished: 1.18188\n", ":3:"},
      {"claim: endpoint\nregion: one\n", ":2:"},
      {"claim: theorem\n", ":1:"},
      {"claim: endpoint\nregion: 1\nside: left\npublished: 1.18x\n", ":4:"},
      {"claim: endpoint\nregion: 1\nregion: 2\n", ":3:"},
      {"claim: section\nregion: 1\npublished: 1.18188 1.26758\nrange: 2 1\n", ":4:"},
      {"this is not a claim\n", ":1:"},
      {"claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\ncolour: blue\n", ":5:"},
      {"claim: perturbed_hamiltonian\npoints: 1.2 x\n", ":2:"},
      {"claim: perturbed_hamiltonian\npoints: 1.2 1.2; -1 2\n", ":2:"},
      {"claim: perturbed_hamiltonian\npoints: 1.2 1.2\nprecision: 20\n", ":3:"},
      {"claim: series_3_4\npoints: 1.2 1.2\ntolerance: 2\n", ":3:"},
      {"claim: perturbed_hamiltonian\n", ":"},
      {"claim: series_3_4\npoints: 1 1\nregion: 1\n", ":"},
      {"claim: endpoint\nregion: 1\nside: left\npublished: 1.18188\nv_samples: 4\n", ":"},
  };
  int i = 0;
  for (const auto& [text, where] : bad) {
    const fs::path p = d / ("case" + std::to_string(i++));
    fs::create_directories(p);
    write(p / "x.claim", text);
    const auto r = run({"prove", p.string(), "--out", (p / "reports").string()});
    BOOST_TEST(r.code == 2, text);
    BOOST_TEST(r.err.find("x.claim" + where) != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(p / "reports"), "nothing may be written for a malformed claim");
  }
  BOOST_TEST(run({"prove", (d / "nonexistent").string()}).code == 2);
  fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(certify_bad_input) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"certify"},
                                                               {"certify", "--region", "0"},
                                                               {"certify", "--region", "1", "--width", "0"},
                                                               {"certify", "--region", "1", "--width", "abc"},
                                                               {"certify", "--region", "1", "--range", "2,1"},
                                                               {"certify", "--region", "1", "--range", "-1,1"},
                                                               {"certify", "--region", "1", "--format", "pdf"},
                                                               {"certify", "--region", "1", "--published", "/nonexistent.csv"}}) {
    const auto r = run(args);
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.out.empty());
  }
}

// A section end cut by the range's end is consistent with its printed value unless every number
// that rounds to the printed digits lies on the wrong side of the range's end: known answers on
// both sides of the threshold (the numbers rounding to 1.18188 are [1.181875, 1.181885]).
BOOST_AUTO_TEST_CASE(printed_end_cut_by_the_range) {
  // a left end below the range's start `bound`
  BOOST_TEST(printed_end_possible("1.18188", mp_real(1.5), true));
  BOOST_TEST(printed_end_possible("1.18188", mp_real(1.18188), true));
  BOOST_TEST(printed_end_possible("1.18188", mp_real(1.1818751), true));
  BOOST_TEST(!printed_end_possible("1.18188", mp_real(1.1818749), true));
  BOOST_TEST(!printed_end_possible("1.18188", mp_real(1.0), true));
  // a right end above the range's end `bound`
  BOOST_TEST(printed_end_possible("1.26758", mp_real(1.0), false));
  BOOST_TEST(printed_end_possible("1.26758", mp_real(1.2675849), false));
  BOOST_TEST(!printed_end_possible("1.26758", mp_real(1.2675851), false));
  BOOST_TEST(!printed_end_possible("1.26758", mp_real(1.3), false));
}

// The motion at a range end from enclosures of delta + rho and delta - rho: certain signs decide,
// an enclosure touching or containing 0 decides nothing (known answers on both sides of 0).
BOOST_AUTO_TEST_CASE(motion_at_a_range_end_from_certain_signs) {
  const auto check = [](auto tag) {
    using I = decltype(tag);
    BOOST_TEST((end_state_of(I(1, 2), I(-2, -1)) == range_end_state::unstable));
    BOOST_TEST((end_state_of(I(-2, -1), I(-3, -2)) == range_end_state::stable));  // delta < -rho
    BOOST_TEST((end_state_of(I(2, 3), I(1, 2)) == range_end_state::stable));      // delta > rho
    for (const auto& [left, right] : std::vector<std::pair<I, I>>{{I(0, 1), I(-2, -1)}, {I(-1, 0), I(-2, -1)}, {I(1, 2), I(-1, 0)},
                                                                   {I(1, 2), I(0, 1)}, {I(-1, 1), I(-2, -1)}, {I(-1, 1), I(-1, 1)},
                                                                   {I(0, 0), I(0, 0)}})
      BOOST_TEST((end_state_of(left, right) == range_end_state::undecided));
  };
  check(idouble());
  precision_guard g(128);
  check(imp());
}

BOOST_AUTO_TEST_CASE(decimal_rounding_exact_beyond_27_digits) {
  // a 70-digit decimal D, enclosed at 400 bits: its rounding to k digits is D cut at k digits
  // (the digit after the cut is below 5) or incremented (above 5), for every k up to 60
  const std::string D = "1.182374401234567890123456789012345678901234567890123456789012345678901";
  precision_guard g(400);
  const imp x = parse_interval<imp>(D);
  for (int k = 1; k <= 60; ++k) {
    const int next = D[2 + k] - '0';
    if (next == 4 || next == 5) continue;  // too close to a tie to predict by one digit
    std::string expect = D.substr(0, 2 + k);
    if (next > 5) {  // increment the last digit (no carry in this D at the k tested)
      if (expect.back() == '9') continue;
      expect.back() = static_cast<char>(expect.back() + 1);
    }
    const auto got = round_decimals(x.lower(), x.upper(), k);
    BOOST_TEST_REQUIRE(got.has_value());
    BOOST_TEST(*got == expect, "k = " << k);
  }
}

// The cover check of the branch and bound's boxes (verify/structure.cpp): refuses gaps, shifts and overlaps.
BOOST_AUTO_TEST_CASE(cover_check_refuses_gaps_shifts_and_overlaps) {
  precision_guard g(64);
  const auto m = [](double x) { return mp_real(x); };
  std::vector<std::pair<mp_real, mp_real>> boxes = {{m(1), m(1.5)}, {m(1.5), m(1.75)}, {m(1.75), m(2)}};
  BOOST_TEST(check_cover(boxes, m(1), m(2)).ok());
  auto gap = boxes;
  gap.erase(gap.begin() + 1);
  BOOST_TEST((check_cover(gap, m(1), m(2)).status == cover_status::gap_or_overlap));
  auto shifted = boxes;
  shifted[1].first = m(std::nextafter(1.5, 2.0));  // one ulp
  BOOST_TEST(!check_cover(shifted, m(1), m(2)).ok());
  auto overlap = boxes;
  overlap[0].second = m(1.6);
  BOOST_TEST(!check_cover(overlap, m(1), m(2)).ok());
  BOOST_TEST((check_cover(boxes, m(0.5), m(2)).status == cover_status::starts_off));
  BOOST_TEST((check_cover(boxes, m(1), m(3)).status == cover_status::ends_off));
  BOOST_TEST((check_cover({}, m(1), m(2)).status == cover_status::empty));
  BOOST_TEST((check_cover({{m(1), m(1)}, {m(1), m(2)}}, m(1), m(2)).status == cover_status::empty_box));
}
