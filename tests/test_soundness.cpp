// Guarantees of the certification and its verdicts that a one-line change could remove without anything
// else noticing: a section cut by the range, verdicts from certain comparisons only, points too near an
// end for double intervals.  Each test fails when its guarantee is deleted (tests/mutation/run.sh applies
// such deletions and checks that the suite catches every one).  The numerical layer's are in
// test_numerics.cpp, the generic root proofs' in test_roots.cpp.
#define BOOST_TEST_MODULE soundness
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "certify/certify.hpp"
#include "interval/decimal.hpp"
#include "model/evaluate.hpp"
#include "certify/claim_job.hpp"
#include "proof/claim.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::mp;
using testing_support::run;
namespace fs = std::filesystem;

// ---- a range that starts or ends inside a section ---------------------------------------------

BOOST_AUTO_TEST_CASE(a_section_cut_by_the_range_is_a_section) {
  const certify_result in = testing_support::certify_region_1("1.19", "1.26");  // wholly inside 1.18187.. < b < 1.26758..
  BOOST_TEST(in.whole_curve_certified);
  BOOST_TEST(in.cover.ok());
  BOOST_TEST((in.at_range_lo == range_end_state::unstable && in.at_range_hi == range_end_state::unstable));
  BOOST_TEST_REQUIRE(in.sections.size() == 1u);
  BOOST_TEST((!in.sections[0].left && !in.sections[0].right));
  const certify_result half = testing_support::certify_region_1("1.0", "1.25");  // starts stable, ends inside
  BOOST_TEST(half.whole_curve_certified);
  BOOST_TEST((half.at_range_lo == range_end_state::stable && half.at_range_hi == range_end_state::unstable));
  BOOST_TEST_REQUIRE(half.sections.size() == 1u);
  BOOST_TEST((half.sections[0].left.has_value() && !half.sections[0].right));

  // claims on such ranges are judged on what is certified: never a false "refuted"
  std::vector<published_endpoint> pub = read_published(default_published_path());
  pub.push_back({1, curve_fn::left, "1.18187", "test"});
  pub.push_back({1, curve_fn::right, "1.24000", "test"});
  const auto judged = [&](const std::string& text) {
    const claim c = parse_claim_text(text, "test.claim");
    return judge(c, certify_region(certify_job(c, pub))).outcome;
  };
  BOOST_TEST((judged("claim: section\nregion: 1\npublished: 1.18188 1.26758\nrange: 1.19 1.26\nwidth: 1e-20\n") == claim_outcome::undecided));
  BOOST_TEST((judged("claim: delta_zero_inside_section\nregion: 1\nrange: 1.19 1.26\nwidth: 1e-20\n") == claim_outcome::certified));
  // the left end 1.18188 is wrong in its last digit
  BOOST_TEST((judged("claim: section\nregion: 1\npublished: 1.18188 1.26758\nrange: 1.0 1.25\nwidth: 1e-20\n") == claim_outcome::refuted));
  // 1.24 < 1.25, but b = 1.25 is unstable
  BOOST_TEST((judged("claim: section\nregion: 1\npublished: 1.18187 1.24000\nrange: 1.0 1.25\nwidth: 1e-20\n") == claim_outcome::refuted));
  BOOST_TEST((judged("claim: section\nregion: 1\npublished: 1.18187 1.26759\nrange: 1.0 1.25\nwidth: 1e-20\n") == claim_outcome::undecided));
}

// ---- verdicts from certain comparisons only ---------------------------------------------------

BOOST_AUTO_TEST_CASE(resonant_verdicts_need_certain_signs) {
  evaluation<idouble> ev;
  set_resonant_verdict(ev, idouble(-1e-20, 1e-20), "here");
  BOOST_TEST((ev.verdict == stability::undecided));
  set_resonant_verdict(ev, idouble(1e-20, 1), "here");
  BOOST_TEST((ev.verdict == stability::stable));
  set_resonant_verdict(ev, idouble(-1, -1e-20), "here");
  BOOST_TEST((ev.verdict == stability::unstable));
  set_resonant_verdict(ev, idouble(0, 1), "here");
  BOOST_TEST((ev.verdict == stability::undecided));
}

BOOST_AUTO_TEST_CASE(points_within_1e_17_of_an_end_are_undecided_in_double) {
  // the certified left end of region 1 is 1.18187440408633227774952...; 1.1818744040863323 lies
  // 2.2e-17 above it (unstable, barely): double intervals cannot tell, 256 bits can
  for (const char* b : {"1.1818744040863323", "1.1818744040863322"}) {
    const auto ev = evaluate_resonant_text<idouble>(1, b, q_delta | q_rho);
    BOOST_TEST(ev.verdict == stability::undecided, b << ": " << ev.verdict);
  }
  precision_guard g(256);
  BOOST_TEST((evaluate_resonant_text<imp>(1, "1.1818744040863323", q_delta | q_rho).verdict == stability::unstable));
  BOOST_TEST((evaluate_resonant_text<imp>(1, "1.1818744040863322", q_delta | q_rho).verdict == stability::stable));
  // the right end 1.26758845531385553317...: just below it unstable, just above stable
  BOOST_TEST((evaluate_resonant_text<imp>(1, "1.2675884553138555", q_delta | q_rho).verdict == stability::unstable));
  BOOST_TEST((evaluate_resonant_text<imp>(1, "1.2675884553138556", q_delta | q_rho).verdict == stability::stable));
}
