// The small-b tail of the resonance curves: the scaled quantities are (ab)^2 times the unscaled ones,
// their values at b = 0 are the exact -2, 0, 0, the Taylor form on (0, b1] contains the independent
// reference values (60 digits, tests/reference_model.hpp) at b = 1e-6, 1e-4, 1e-2, a wrong leading
// coefficient is refused, the tail and the computed boxes tile (0, hi] with no gap, and the checker
// recomputes the tail and refuses a tampered one.
#define BOOST_TEST_MODULE tails
#include <boost/test/unit_test.hpp>

#include <random>

#include "model/resonance.hpp"
#include "certify/certify.hpp"
#include "verify/small_b_tail.hpp"
#include "check/checker.hpp"
#include "interval/decimal.hpp"
#include "model/curve_jet.hpp"
#include "reference_model.hpp"
#include "report/certificate.hpp"
#include "test_support.hpp"

using namespace diskcert;
using testing_support::overlap;

namespace std {
inline ostream& operator<<(ostream& o, diskcert::check_item i) { return o << diskcert::check_item_text(i); }
inline ostream& operator<<(ostream& o, diskcert::tail_status s) { return o << diskcert::tail_status_text(s); }
inline ostream& operator<<(ostream& o, diskcert::range_end_state s) { return o << diskcert::range_end_state_text(s); }
}  // namespace std

namespace {
curve_jet<idouble> scaled_jet(int l, const idouble& b) { return resonance_curve_jet<idouble>(l, b, 1, 0, coefficient_scale::ab_squared); }
idouble magnitude(const idouble& x) { return idouble(std::max(-x.lower(), x.upper())); }
}  // namespace

BOOST_AUTO_TEST_CASE(scaled_quantities_are_ab_squared_times_the_unscaled_ones) {
  std::mt19937 gen(20261216);
  std::uniform_real_distribution<double> U(0.01, 3.0);
  for (int l = 1; l <= 3; ++l)
    for (int i = 0; i < 20; ++i) {
      const idouble b(U(gen));
      const curve_jet<idouble> s = scaled_jet(l, b), u = resonance_curve_jet<idouble>(l, b, 1);
      const idouble w = sq(u.a * b);
      // values and b-derivatives: (w q)' = w' q + w q', w' = 2 ab (a' b + a), a' = -a / phi_a
      const idouble a1 = -(u.a / resonance_phi_derivative(u.a, b));
      const idouble w1 = idouble(2) * u.a * b * (a1 * b + u.a);
      for (auto [sq_, uq] : {std::pair{s.delta, u.delta}, {s.d, u.d}, {s.e, u.e}}) {
        BOOST_TEST(overlap(sq_[0], w * uq[0]), "l = " << l << ", b = " << b.lower());
        BOOST_TEST(overlap(sq_[1], w1 * uq[0] + w * uq[1]), "l = " << l << ", b = " << b.lower());
      }
    }
}

BOOST_AUTO_TEST_CASE(values_at_b_zero_are_the_exact_leading_coefficients) {
  for (int l = 1; l <= 10; ++l) {
    const curve_jet<idouble> z = scaled_jet(l, idouble(0));
    BOOST_TEST(boost::numeric::in(-2.0, z.delta[0]), "l = " << l);
    BOOST_TEST(boost::numeric::in(0.0, z.d[0]));
    BOOST_TEST(boost::numeric::in(0.0, z.e[0]));
    BOOST_TEST(width(z.delta[0]) < 1e-12);
    BOOST_TEST(overlap(z.a, idouble(2 * l - 1) * constant_pi<idouble>() / idouble(4)));
  }
}

// The Taylor form's enclosure at b is -2 + b slope for (ab)^2 delta and b R for (ab)^2 rho; the reference
// values (another arithmetic, another quadrature, the printed formulas) must lie inside, and satisfy the
// proved inequality with the margin.
BOOST_AUTO_TEST_CASE(the_tail_contains_independent_high_precision_values) {
  for (int l = 1; l <= 3; ++l) {
    const small_b_tail t = certify_small_b_tail(l, 1.0);
    BOOST_TEST_REQUIRE(t.certified(), "region " << l << ": " << t.note);
    BOOST_TEST(t.b1 >= 1.0 / 64);
    const idouble R = sqrt(sq(magnitude(t.slope_d)) + sq(magnitude(t.slope_e)));
    for (const char* bt : {"1e-6", "1e-4", "1e-2"}) {
      const idouble b = parse_interval<idouble>(bt);
      BOOST_TEST_REQUIRE(b.upper() <= t.b1);
      const reference::values ref = reference::on_resonance(l, bt);
      const reference::real w = (ref.a * ref.b) * (ref.a * ref.b);
      const double dl = static_cast<double>(w * ref.delta), rh = static_cast<double>(w * ref.rho);
      const idouble form = idouble(-2) + b * t.slope_delta;
      BOOST_TEST((form.lower() - 1e-12 <= dl && dl <= form.upper() + 1e-12), "region " << l << ", b = " << bt << ": " << dl);
      BOOST_TEST(rh <= (b * R).upper() + 1e-12, "region " << l << ", b = " << bt);
      BOOST_TEST(-dl - rh >= t.margin.lower() - 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_mutated_leading_coefficient_makes_the_tail_fail) {
  const small_b_tail good = small_b_tail_on(1, 1.0 / 16);
  BOOST_TEST(good.certified());
  for (double wrong : {-1.9, -2.1, -2.0 + 1e-9}) {
    const small_b_tail t = small_b_tail_on(1, 1.0 / 16, wrong);
    BOOST_TEST(!t.certified());
    BOOST_TEST(t.status == tail_status::leading_mismatch);
  }
  // a box too wide for one Taylor form is refused, never certified
  BOOST_TEST(small_b_tail_on(3, 0.25).status == tail_status::margin_not_positive);
}

BOOST_AUTO_TEST_CASE(the_tail_and_the_computed_boxes_tile_the_range) {
  certify_options o;
  o.region = 1;
  o.range_lo = "0";
  o.range_hi = "0.5";
  o.published = read_published(default_published_path());  // as `certify` reads them
  const certify_result r = certify_region(o);
  BOOST_TEST_REQUIRE(r.tail.has_value());
  BOOST_TEST(r.tail->certified());
  BOOST_TEST(r.cover.ok());
  BOOST_TEST(r.whole_curve_certified);
  BOOST_TEST(r.at_range_lo == range_end_state::stable);
  BOOST_TEST_REQUIRE(!r.decided.empty());
  BOOST_TEST((r.decided.front().b_lo == mp_real(r.tail->b1)));  // the first box starts where the tail ends
  BOOST_TEST(r.sections.empty());
  // without the tail the boxes leave (0, b1) uncovered
  certify_result cut = r;
  cut.tail.reset();
  BOOST_TEST(!cover_of(cut).ok());
  // a tail that would end below the first box leaves a gap
  cut = r;
  cut.tail->b1 /= 2;
  BOOST_TEST(!cover_of(cut).ok());

  // the checker recomputes the tail; a tampered status or a shrunk b1 is refused
  const std::string text = certify_json(r).dump();
  BOOST_TEST(check_document(json::parse(text)).ok());
  json::value v = json::parse(text);
  *v.edit("small_b_tail")->edit("status") = json::value("margin_not_positive");
  BOOST_TEST(check_document(v).failed == check_item::tail);
  v = json::parse(text);
  *v.edit("small_b_tail")->edit("b1_exact") = json::value(exact_hex(mp_real(r.tail->b1 / 2)));
  // refused at the tail: its form recomputed on the shorter (0, b1] is not the recorded one (the gap it
  // would leave before the first box is the cover's, tested above)
  BOOST_TEST(check_document(v).failed == check_item::tail);
}
