// Extreme and stiff cases: b -> 0, b -> infinity, high regions, the borders of
// the stability regions, thick inputs.  Every case must give a finite enclosure that agrees with
// an evaluation in another arithmetic (or an honest "undecided"), never NaN or a wrong verdict.
#define BOOST_TEST_MODULE extremes
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>

#include "interval/decimal.hpp"
#include "interval/rounding.hpp"
#include "map/map_route.hpp"
#include "model/evaluate.hpp"
#include "model/first_approximation.hpp"
#include "model/point_eval.hpp"
#include <regex>
#include "test_support.hpp"
#include "reference_model.hpp"

using namespace diskcert;
using testing_support::overlap;

namespace {
// lo and hi of the enclosure `key` in eval's JSON
std::pair<std::string, std::string> enclosure(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": \\{\\s*\"lo\": \"([^\"]+)\",\\s*\"hi\": \"([^\"]+)\"");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return {"", ""};
  return {m[1].str(), m[2].str()};
}
template <class I>
bool finite(const I& x) { return std::isfinite(mid_estimate(I(x.lower()))) && std::isfinite(mid_estimate(I(x.upper()))); }
}  // namespace

// The paper: delta (ab)^2 -> -2 as b -> 0.  The enclosures show more: delta (ab)^2 + 2 = c b with
// c in [1, 3] at every sample down to b = 1e-8 (regions 1-3), so the limit is approached linearly.
BOOST_AUTO_TEST_CASE(small_b_asymptotics_down_to_1e_8) {
  for (int l = 1; l <= 3; ++l)
    for (const char* bt : {"1e-2", "1e-4", "1e-6", "1e-8"}) {
      const idouble b = parse_interval<idouble>(bt);
      const auto ev = evaluate_resonant<idouble>(l, b, q_delta | q_rho);
      BOOST_REQUIRE(finite(*ev.delta) && finite(*ev.rho));
      const idouble x = *ev.delta * sq(*ev.a * b);
      const idouble c = (x + idouble(2)) / b;
      BOOST_TEST_MESSAGE("region " << l << " b=" << bt << ": delta (ab)^2 in [" << x.lower() << ", " << x.upper() << "]");
      BOOST_TEST(c.lower() > 1.0);
      BOOST_TEST(c.upper() < 3.0);
      BOOST_TEST((ev.verdict == stability::stable));  // |delta| ~ 2/(ab)^2 dominates rho
    }
}

// b -> infinity: double intervals must not overflow or produce NaN (they may be wide); MPFR
// intervals must be tight; both must agree.
BOOST_AUTO_TEST_CASE(large_b_up_to_1e4) {
  for (int l = 1; l <= 3; ++l)
    for (const char* bt : {"10", "100", "1000", "1e4"}) {
      precision_guard g(160);
      const imp bm = parse_interval<imp>(bt);
      const auto em = evaluate_resonant<imp>(l, bm, q_delta | q_rho);
      BOOST_REQUIRE(finite(*em.delta) && finite(*em.rho));
      BOOST_TEST(log2_radius(*em.delta) - log2_magnitude(*em.delta) < -60.0, "region " << l << " b=" << bt);
      BOOST_TEST((em.verdict == stability::stable));
      // delta / rho -> 3 as b grows (observed; checked loosely as a sanity bound on both)
      BOOST_TEST(mid_estimate(*em.delta / *em.rho) > 2.5);
      const auto ed = evaluate_resonant<idouble>(l, parse_interval<idouble>(bt), q_delta | q_rho);
      BOOST_REQUIRE(!std::isnan(ed.delta->lower()) && !std::isnan(ed.delta->upper()));
      BOOST_TEST(overlap(*ed.delta, *em.delta));
      BOOST_TEST(overlap(*ed.rho, *em.rho));
      BOOST_TEST((ed.verdict == stability::stable || ed.verdict == stability::undecided));
    }
}

// b -> infinity in double intervals: on the curves of regions 1-3 up to b = 1e6, eval's double intervals
// (b given as a decimal) keep delta and rho to a relative radius <= 1e-10, and contain the independent
// 60-digit values of the printed formulas (reference_model.hpp, Gauss-Kronrod).  Two things carry this:
// the integrands with the cancelling (ab)^5 terms removed algebraically (large_b_split in
// model/normal_form.hpp; without it region 3 at 1e6 is ~1e-8) and the node sums summed over panels in
// double-double (flight_integrals.hpp; without it ~1e-3 at 1e6).
BOOST_AUTO_TEST_CASE(large_b_double_intervals_to_1e6) {
  using reference::real;
  for (int l = 1; l <= 3; ++l)
    for (const char* bt : {"100", "1e4", "1e5", "1e6"}) {
      const auto ed = evaluate_resonant_text<idouble>(l, bt, q_delta | q_rho);
      BOOST_REQUIRE(ed.delta && ed.rho);
      const reference::values ref = reference::on_resonance(l, bt);
      const std::pair<const idouble*, const real*> pairs[] = {{&*ed.delta, &ref.delta}, {&*ed.rho, &ref.rho}};
      for (const auto& [x, r] : pairs) {
        const double rel = std::exp2(log2_radius(*x) - log2_magnitude(*x));
        BOOST_TEST(rel <= 1e-10, "region " << l << " b=" << bt << ": relative radius " << rel);
        const real slack = abs(*r) * real("1e-25");  // the reference's own error is far below this
        BOOST_TEST((real(x->lower()) <= *r + slack && *r - slack <= real(x->upper())),
                   "region " << l << " b=" << bt << ": [" << x->lower() << ", " << x->upper() << "] misses " << r->str(20));
      }
      BOOST_TEST((ed.verdict == stability::stable));
    }
}

// Thick b-boxes at large b by the map route: the flight written relative to the periodic bounce
// (map/impact_map.hpp) keeps the enclosures of delta and rho over a box of relative width 1e-3 within
// a relative radius of 0.05 at every b up to 1e6 (the direct z(T) = c0 + zd0 T - g T^2/2 cancels two
// terms of size a^2 b; its enclosures fail outright beyond b ~ 1e3), the 60-digit values of the printed
// formulas at both ends of the box lie inside, and delta - rho > 0 is certified up to b = 1e8.
BOOST_AUTO_TEST_CASE(map_route_boxes_at_large_b) {
  using reference::real;
  const std::pair<const char*, const char*> boxes[] = {{"100", "100.125"}, {"10000", "10010"}, {"1000000", "1001000"}, {"100000000", "100100000"}};
  for (int l = 1; l <= 3; ++l)
    for (const auto& [lo, hi] : boxes) {
      const idouble B(parse_interval<idouble>(lo).lower(), parse_interval<idouble>(hi).upper());
      const curve_values<idouble> v = map_curve_point<idouble>(l, B);
      BOOST_TEST(v.g[1].lower() > 0, "region " << l << " [" << lo << ", " << hi << "]: delta - rho > 0 not certified");
      // at b = 1e8 a's own rounding (relative b ulps in sin 2a) adds to the width; the reference model is
      // used up to b = 1e6
      if (std::string(lo) == "100000000") continue;
      for (const idouble* x : {&v.delta, &v.rho}) {
        const double rel = std::exp2(log2_radius(*x) - log2_magnitude(v.delta));
        BOOST_TEST(rel <= 0.05, "region " << l << " [" << lo << ", " << hi << "]: relative radius " << rel);
      }
      for (const char* bt : {lo, hi}) {
        const reference::values ref = reference::on_resonance(l, bt);
        BOOST_TEST((real(v.delta.lower()) <= ref.delta && ref.delta <= real(v.delta.upper())), "region " << l << " b=" << bt << ": delta");
        BOOST_TEST((real(v.rho.lower()) <= ref.rho && ref.rho <= real(v.rho.upper())), "region " << l << " b=" << bt << ": rho");
      }
    }
}

// High regions: l = 10, 20, 50 (strongly oscillating flights, a near l pi/2 for large b).
BOOST_AUTO_TEST_CASE(high_regions) {
  for (int l : {10, 20, 50})
    for (const char* bt : {"0.1", "1"}) {
      const auto ed = evaluate_resonant<idouble>(l, parse_interval<idouble>(bt), q_delta | q_rho);
      precision_guard g(128);
      const auto em = evaluate_resonant<imp>(l, parse_interval<imp>(bt), q_delta | q_rho);
      BOOST_REQUIRE(finite(*ed.delta) && finite(*em.delta));
      BOOST_TEST(overlap(*ed.delta, *em.delta));
      BOOST_TEST(overlap(*ed.rho, *em.rho));
      BOOST_TEST(log2_radius(*ed.delta) - log2_magnitude(*ed.delta) < -10.0, "region " << l << " b=" << bt);
      BOOST_TEST(log2_radius(*em.delta) - log2_magnitude(*em.delta) < -80.0);
      BOOST_TEST((ed.verdict == em.verdict));
    }
}

// Off the curves, near the borders: |A| -> 1 (kappa -> 0) and a -> l pi/2 (sin 2a -> 0, kappa -> oo).
// The verdicts of the two arithmetics must agree unless one is undecided.
BOOST_AUTO_TEST_CASE(near_the_borders) {
  struct pt { const char* a; const char* b; };
  // a = 1: A = cos 2 + b sin 2 = 1 at b = 1.5574077246549...; a = 2: A = -1 at b = 0.22837...
  // a = pi/2 - 1e-6 (region 1) and a = pi - 1e-6 (region 2).
  const pt pts[] = {{"1", "1.5574"}, {"1", "1.557407"}, {"1", "1.5574077"}, {"2", "0.2283"}, {"2", "0.22837"},
                    {"1.5707953", "1"}, {"1.5707953", "0.01"}, {"3.1415916", "0.5"}, {"1", "1.56"}, {"2", "0.22"}};
  for (const auto& p : pts) {
    evaluation<idouble> ed;
    evaluation<imp> em;
    ed = evaluate_point<idouble>(parse_interval<idouble>(p.a), parse_interval<idouble>(p.b), q_all);
    {
      precision_guard g(256);
      em = evaluate_point<imp>(parse_interval<imp>(p.a), parse_interval<imp>(p.b), q_all);
    }
    BOOST_TEST_MESSAGE("a=" << p.a << " b=" << p.b << ": double " << stability_text(ed.verdict) << ", mpfr-256 " << stability_text(em.verdict));
    BOOST_TEST((ed.verdict != stability::not_asked));
    BOOST_TEST((em.verdict != stability::not_asked));
    if (ed.verdict != stability::undecided && em.verdict != stability::undecided) BOOST_TEST((ed.verdict == em.verdict), "a=" << p.a << " b=" << p.b);
    BOOST_TEST(overlap(*ed.A, *em.A));
    if (ed.delta && em.delta) BOOST_TEST(overlap(*ed.delta, *em.delta));
    if (em.kappa) BOOST_TEST(finite(*em.kappa));
  }
}

// Thick b: the enclosure printed by eval is valid for every b in the box (checked at random points
// in MPFR) and tight (second-order form in b): its width is within a small factor of the spread
// of the point values.
BOOST_AUTO_TEST_CASE(thick_b_box) {
  std::mt19937_64 rng(testing_support::test_seed());
  const auto r = testing_support::run({"eval", "--region", "1", "--b", "1.2+-1e-3", "--format", "json"});
  BOOST_REQUIRE_EQUAL(r.code, 0);
  const auto [lo_text, hi_text] = enclosure(r.out, "delta");
  BOOST_REQUIRE(!lo_text.empty());
  precision_guard g(128);
  const imp dlo = parse_interval<imp>(lo_text), dhi = parse_interval<imp>(hi_text);
  const imp box(dlo.lower(), dhi.upper());
  double spread_lo = 1e300, spread_hi = -1e300;
  for (int k = 0; k < 12; ++k) {
    const std::string bt = k == 0 ? "1.199" : (k == 1 ? "1.201" : testing_support::random_decimal(rng, 1.199, 1.201));
    const auto em = evaluate_resonant<imp>(1, parse_interval<imp>(bt), q_delta);
    BOOST_TEST(boost::numeric::subset(*em.delta, box), "b = " << bt);
    spread_lo = std::min(spread_lo, mid_estimate(*em.delta));
    spread_hi = std::max(spread_hi, mid_estimate(*em.delta));
  }
  BOOST_TEST(mid_estimate(imp(box.upper()) - imp(box.lower())) < 4 * (spread_hi - spread_lo));
}

// Thick b across the crossing of delta = 0 (region 1, b = 1.23672626...): eval's |delta| - rho over the
// box (the second-order form's g+- taken only where the sign of delta is certain) contains |delta| - rho
// at the box's ends and at random points, computed in MPFR at each point.  Two boxes, one reaching
// further on each side of the crossing, so that neither g+ nor g- may stand for |delta| - rho.
BOOST_AUTO_TEST_CASE(thick_b_box_across_the_delta_zero_crossing) {
  std::mt19937_64 rng(testing_support::test_seed());
  for (const auto& [lo, hi] : {std::pair{1.2364, 1.2384}, std::pair{1.2350, 1.2370}}) {
    point_request r;
    r.region = 1;
    r.b_text = "[" + std::to_string(lo) + "," + std::to_string(hi) + "]";
    r.want = q_all;
    const evaluation<idouble> ev = evaluate_request<idouble>(r);
    BOOST_REQUIRE(ev.delta && ev.stability_margin);
    BOOST_REQUIRE(possibly_positive(*ev.delta) && possibly_negative(*ev.delta));
    precision_guard g(128);
    for (int k = 0; k < 10; ++k) {
      const std::string bt = k == 0 ? std::to_string(lo) : (k == 1 ? std::to_string(hi) : testing_support::random_decimal(rng, lo, hi));
      const auto em = evaluate_resonant<imp>(1, parse_interval<imp>(bt), q_delta | q_rho);
      const imp margin = abs(*em.delta) - *em.rho;
      const imp box(ev.stability_margin->lower(), ev.stability_margin->upper());  // exact: doubles
      BOOST_TEST(boost::numeric::subset(margin, box), "b = " << bt << ": |delta| - rho = " << mid_estimate(margin) << " outside ["
                                                           << ev.stability_margin->lower() << ", " << ev.stability_margin->upper() << "]");
    }
  }
}

BOOST_AUTO_TEST_CASE(a_far_region_is_refused_not_wrapped) {
  using testing_support::run;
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
