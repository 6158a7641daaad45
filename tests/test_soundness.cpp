// Guarantees that a one-line change could remove without anything else noticing: each test here
// fails when its guarantee is deleted (tests/mutation/run.sh applies such deletions and checks
// that the suite catches every one).
#define BOOST_TEST_MODULE soundness
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "roots/branch_and_bound.hpp"
#include "certify/certify.hpp"
#include "roots/root_refine.hpp"
#include "interval/ddball.hpp"
#include "interval/decimal.hpp"
#include "interval/integers.hpp"
#include "model/evaluate.hpp"
#include "certify/claim_job.hpp"
#include "proof/claim.hpp"
#include "quadrature/validated_integral.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::mp;
using testing_support::run;
namespace fs = std::filesystem;

// ---- integers from enclosures ---------------------------------------------------------------

BOOST_AUTO_TEST_CASE(integers_are_proved_in_range_or_refused) {
  const auto ints = [](double lo, double hi, long long a, long long b) { return integers_in(idouble(lo, hi), a, b, 4); };
  BOOST_TEST((*ints(2.5, 3.5, 0, 10) == std::vector<long long>{3}));
  BOOST_TEST((*ints(3, 3, 0, 10) == std::vector<long long>{3}));
  BOOST_TEST(ints(3.1, 3.9, 0, 10)->empty());
  BOOST_TEST((*ints(2.9, 4.1, 0, 10) == std::vector<long long>{3, 4}));
  BOOST_TEST(!ints(9.5, 11.5, 0, 10));                 // 11 is out of range: refused, not dropped
  BOOST_TEST(!ints(0x1p53, 0x1p53, 0, 1LL << 60));       // too large to place
  BOOST_TEST(!ints(0, 100, 0, 1000));                   // too many
  BOOST_TEST(*strict_floor_in(idouble(6.2, 6.7), 0, 10) == 6);
  BOOST_TEST(!strict_floor_in(idouble(6, 6.7), 0, 10));    // touches the integer 6
  BOOST_TEST(!strict_floor_in(idouble(6.5, 7.5), 0, 10));  // spans 7
  BOOST_TEST(!strict_floor_in(idouble(12.5, 12.6), 0, 10));
  precision_guard g(128);
  BOOST_TEST(*strict_floor_in(parse_interval<imp>("6366197723.9"), 0, 1LL << 52) == 6366197723LL);
}

BOOST_AUTO_TEST_CASE(a_far_region_is_refused_not_wrapped) {
  // a = 1e10 lies in region 6366197724: beyond the supported regions, refused with exit 2
  BOOST_CHECK_THROW(evaluate_point<idouble>(parse_interval<idouble>("1e10"), parse_interval<idouble>("1e-13"), q_A | q_lambda), std::invalid_argument);
  const auto r = run({"eval", "--a", "1e10", "--b", "1e-13", "--only", "A,lambda"});
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.out.empty());
  BOOST_TEST(r.err.find("6366197724") != std::string::npos, r.err);
  // the largest region still works, and its lambda lies in [(l-1)/2, l/2]
  const int l = max_region;
  precision_guard g(128);
  const imp a_mid = (imp(l) - imp(0.5)) * constant_pi<imp>() / imp(2);  // the middle of strip l
  const auto ev = evaluate_point<imp>(a_mid, parse_interval<imp>("1e-12"), q_A | q_lambda);
  BOOST_TEST(ev.region == l);
  BOOST_TEST_REQUIRE(ev.lambda.has_value());
  BOOST_TEST((ev.lambda->lower() >= (imp(l - 1) / imp(2)).lower() && ev.lambda->upper() <= (imp(l) / imp(2)).upper()));
  BOOST_TEST(run({"eval", "--a", "157078", "--b", "1e-9", "--only", "A,lambda"}).code == 0);  // region 100000
  BOOST_TEST(run({"eval", "--a", "157081", "--b", "1e-9", "--only", "A,lambda"}).code == 2);  // region 100001
}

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

// ---- quadrature: the truncation term is what makes the enclosure valid at few nodes -----------

BOOST_AUTO_TEST_CASE(truncation_term_is_needed_at_a_loose_tolerance) {
  // int_0^2 cos(7 t) dt = sin(14)/7; at a tolerance of 2^-3 a few Gauss nodes leave an error far
  // above rounding, which only the added [-E, E] covers
  const auto f = [](const auto& t) { return std::array<std::decay_t<decltype(t)>, 1>{cos(t * idouble(7))}; };
  quadrature_options opts;
  opts.max_nodes = 8;
  const auto res = integrate<idouble, 1>(f, idouble(0), idouble(2), {-3.0}, opts);
  mp exact(300);
  mpfr_set_ui(exact.v, 14, MPFR_RNDN);
  mpfr_sin(exact.v, exact.v, MPFR_RNDN);
  mpfr_div_ui(exact.v, exact.v, 7, MPFR_RNDN);
  BOOST_TEST(testing_support::contains(res.value[0], exact.v));
  BOOST_TEST(radius_upper(res.value[0]) > 1e-8);  // the regime where truncation dominates rounding
  // the node sum alone (the same rule, no truncation term) misses the exact value
  const gl_rule<idouble>& rule = gauss_legendre<idouble>(4);
  idouble s(0);
  for (int i = 0; i < rule.m; ++i) s += rule.weights[i] * cos((idouble(1) + rule.nodes[i]) * idouble(7));
  BOOST_TEST(!testing_support::contains(s, exact.v));
}

BOOST_AUTO_TEST_CASE(nan_in_a_bound_is_never_dropped) {
  // an integrand whose complex-box bound is NaN on every ellipse has no truncation bound: the
  // quadrature must fail, not integrate with the NaN silently dropped by max()
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto f = [nan](const auto& t) {
    using T = std::decay_t<decltype(t)>;
    if constexpr (std::is_same_v<T, idouble>) return std::array<T, 1>{t};
    else return std::array<T, 1>{T(idouble(nan, nan, true), idouble(0))};
  };
  quadrature_options opts;
  opts.max_depth = 2;
  BOOST_CHECK_THROW((integrate<idouble, 1>(f, idouble(0), idouble(1), {-20.0}, opts)), std::exception);
  BOOST_TEST(!is_valid_enclosure(idouble(nan, 1.0, true)));
  BOOST_TEST(!is_valid_enclosure(idouble(0.0, nan, true)));
  BOOST_TEST(is_valid_enclosure(idouble(0.0, 1.0)));
}

BOOST_AUTO_TEST_CASE(gauss_legendre_node_boxes_must_be_disjoint) {
  gl_rule<idouble> r = gauss_legendre<idouble>(6);
  BOOST_CHECK_NO_THROW(verify_distinct_nodes(r));
  r.nodes[2] = idouble(r.nodes[2].lower(), r.nodes[3].lower());  // touches the next box
  BOOST_CHECK_THROW(verify_distinct_nodes(r), std::runtime_error);
  r = gauss_legendre<idouble>(6);
  r.nodes[5] = idouble(r.nodes[5].lower(), 1.0);  // reaches the end of [-1, 1]
  BOOST_CHECK_THROW(verify_distinct_nodes(r), std::runtime_error);
}

BOOST_AUTO_TEST_CASE(ddball_exp_radius_bound_is_proved) {
  // expm1_upper(r) >= e^r - 1 for r in [0, 1/2), including 0, subnormal and the upper end
  std::mt19937_64 rng(testing_support::test_seed());
  std::vector<double> rs = {0.0, 4.9e-324, 1e-310, 1e-300, 1e-16, 0x1p-53, 0.1, 0.25, 0.4999999999999999};
  std::uniform_real_distribution<double> ex(-60, -1);
  for (int i = 0; i < 2000; ++i) rs.push_back(std::exp2(ex(rng)) * 0.5);
  mp e(200);
  for (double r : rs) {
    mpfr_set_d(e.v, r, MPFR_RNDN);
    mpfr_expm1(e.v, e.v, MPFR_RNDU);
    BOOST_TEST(mpfr_cmp_d(e.v, ddw::expm1_upper(r)) <= 0, "r = " << r);
  }
}

// ---- root proofs, generic over the function ---------------------------------------------------

namespace {
// f(x) = (x - 1)(x - 2)(x - 3): three simple zeros; f' = 3x^2 - 12x + 11 vanishes at 2 +- 1/sqrt 3
template <class I>
struct cubic {
  I value(const I& x) const { return (x - I(1)) * (x - I(2)) * (x - I(3)); }
  bool estimate(const I& x, double& g, double& dg) const {
    g = mid_estimate(value(x));
    dg = mid_estimate(derivative(x));
    return true;
  }
  I derivative(const I& X) const { return I(3) * sq(X) - I(12) * X + I(11); }
};

// sin(pi x / 2) and (x - 1)^2 (a double zero) as branch-and-bound functions
template <class I>
struct sine_and_square {
  static constexpr size_t components = 2;
  int forms() const { return 1; }
  box_enclosure<I, 2> over_box(const I& B, int) const {
    const I h = constant_pi<I>() / I(2);
    return {{sin(h * B), sq(B - I(1))}, {h * cos(h * B), I(2) * (B - I(1))}};
  }
  std::array<I, 2> at_point(const I& x) const { return over_box(x, 0).value; }
};

template <class I>
void sine_roots_exactly(double lo, double hi) {
  bnb_counters cnt;
  bnb_options o;
  o.min_log2_width = -20;
  const auto boxes = branch_and_bound(sine_and_square<I>{}, I(lo, hi), o, cnt);
  int zeros = 0;
  bool undecided_near_one = false;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const auto& b = boxes[i];
    if (i > 0) BOOST_TEST((boxes[i - 1].B.upper() == b.B.lower()));  // tiles, in order
    if (!b.decided) {
      BOOST_TEST(boost::numeric::in(I(1).lower(), b.B + I(-1e-3, 1e-3)));  // only near the double zero
      undecided_near_one = true;
      continue;
    }
    BOOST_TEST(!boost::numeric::in(I(1).lower(), b.B), "a box holding the double zero 1 was decided");
    if (b.proof.sign[0] != box_sign::one_simple_zero) continue;
    ++zeros;
    int even = 0;
    for (int k = 0; k <= 8; k += 2)
      if (boost::numeric::in(I(k).lower(), b.B)) ++even;
    BOOST_TEST(even == 1, "a one-zero box holds " << even << " even integers");
  }
  BOOST_TEST(zeros == 3);  // 2, 4, 6 in [0.3, 6.9] (no bisection point falls on them: 1.7/6.6 etc. are not dyadic)
  BOOST_TEST(undecided_near_one);
  BOOST_TEST(cnt.undecided > 0);
}
}  // namespace

BOOST_AUTO_TEST_CASE(uniqueness_needs_the_derivative_over_the_whole_bracket) {
  // [0.5, 3.5]: opposite signs at the ends, three zeros inside; f'(2) = -1 excludes 0, f' over the
  // box does not, so uniqueness must not be claimed
  const cubic<idouble> f;
  idouble der(0);
  BOOST_TEST(!prove_unique_zero(f, idouble(0.5, 3.5), der));
  BOOST_TEST(prove_unique_zero(f, idouble(0.9, 1.1), der));
  const auto r = refine_root(f, idouble(0.5, 3.5), 3.0, true);  // width already reached: no step
  BOOST_TEST((r.status == root_status::derivative_encloses_zero));
  const auto s = refine_root(f, idouble(2.25, 3.5), -40.0, true);
  BOOST_TEST_REQUIRE(s.ok());
  BOOST_TEST(boost::numeric::in(3.0, s.bracket));
  BOOST_TEST(s.bracket.upper() - s.bracket.lower() <= std::ldexp(1.0, -40));
  BOOST_TEST((refine_root(f, idouble(1.5, 2.5), -10.0).status == root_status::ok));
  BOOST_TEST((refine_root(f, idouble(3.5, 4.0), -10.0).status == root_status::no_sign_change));
}

BOOST_AUTO_TEST_CASE(branch_and_bound_on_known_functions) {
  sine_roots_exactly<idouble>(0.3, 6.9);
  std::mt19937_64 rng(testing_support::test_seed());
  for (int t = 0; t < 3; ++t) {
    precision_guard g(64 + static_cast<int>(rng() % 200));
    sine_roots_exactly<imp>(0.3, 6.9);
  }
}

BOOST_AUTO_TEST_CASE(a_box_is_decided_only_on_certain_evidence) {
  box_failure why = box_failure::none;
  const idouble z(-1, 1), pos(1, 2), neg(-2, -1);
  BOOST_TEST((*decide_component<idouble>(pos, z, {}, {}, why) == box_sign::positive));
  BOOST_TEST((*decide_component<idouble>(neg, z, {}, {}, why) == box_sign::negative));
  BOOST_TEST(!decide_component<idouble>(z, z, pos, neg, why));  // derivative may vanish
  BOOST_TEST((why == box_failure::derivative_encloses_zero));
  BOOST_TEST((*decide_component<idouble>(z, pos, neg, pos, why) == box_sign::one_simple_zero));
  BOOST_TEST((*decide_component<idouble>(z, pos, pos, pos, why) == box_sign::positive));
  BOOST_TEST(!decide_component<idouble>(z, pos, z, pos, why));  // an end's sign undecided
  BOOST_TEST((why == box_failure::end_sign_undecided));
  BOOST_TEST(!decide_component<idouble>(z, pos, std::optional<idouble>{}, pos, why));
}

// ---- the branch and bound must tile the range -------------------------------------------------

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

// ---- decimal rounding for any number of digits ------------------------------------------------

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

// ---- oversized decimals are bad input ---------------------------------------------------------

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
