#include "verify/small_b_tail.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "interval/sign.hpp"
#include "model/curve_jet.hpp"

namespace diskcert {

const char* tail_status_text(tail_status s) {
  switch (s) {
    case tail_status::certified: return "certified";
    case tail_status::leading_mismatch: return "leading_mismatch";
    case tail_status::margin_not_positive: return "margin_not_positive";
    case tail_status::evaluation_failed: return "evaluation_failed";
  }
  return "";
}

namespace {
// max |x| over the enclosure x, rounded up (exact: it is one of the ends)
idouble magnitude(const idouble& x) { return idouble(std::max(-x.lower(), x.upper())); }
}  // namespace

small_b_tail small_b_tail_on(int l, double b1, double leading_delta) {
  const auto t0 = std::chrono::steady_clock::now();
  small_b_tail t;
  t.region = l;
  t.b1 = b1;
  t.leading_delta = leading_delta;
  const auto done = [&](tail_status s, std::string note) {
    t.status = s;
    t.note = std::move(note);
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return t;
  };
  if (!(b1 > 0) || !std::isfinite(b1)) throw std::invalid_argument("small_b_tail_on: b1 must be a positive number");
  try {
    const curve_jet<idouble> z = resonance_curve_jet<idouble>(l, idouble(0), 1, 0, coefficient_scale::ab_squared);
    t.at_zero_delta = z.delta[0];
    t.at_zero_d = z.d[0];
    t.at_zero_e = z.e[0];
    const curve_jet<idouble> box = resonance_curve_jet<idouble>(l, idouble(0, b1), 1, 0, coefficient_scale::ab_squared);
    t.slope_delta = box.delta[1];
    t.slope_d = box.d[1];
    t.slope_e = box.e[1];
  } catch (const std::exception& e) {
    return done(tail_status::evaluation_failed, e.what());
  }
  decide_small_b_tail(t);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

void decide_small_b_tail(small_b_tail& t) {
  const auto done = [&](tail_status s, std::string note) {
    t.status = s;
    t.note = std::move(note);
  };
  using boost::numeric::in;
  if (!in(t.leading_delta, t.at_zero_delta) || !in(0.0, t.at_zero_d) || !in(0.0, t.at_zero_e))
    return done(tail_status::leading_mismatch, "the enclosures at b = 0 do not contain the exact values used by the form");
  const idouble R = sqrt(sq(magnitude(t.slope_d)) + sq(magnitude(t.slope_e)));
  const idouble growth = idouble(t.slope_delta.upper()) + R;
  const idouble worst = possibly_positive(growth) ? growth : idouble(0);
  // the form starts from -leading_delta = |Dl(0)|
  t.margin = idouble(-t.leading_delta) - idouble(t.b1) * worst;
  if (!certainly_positive(t.margin)) return done(tail_status::margin_not_positive, "2 - b1 (slope + R) is not certainly positive");
  done(tail_status::certified, "");
}

small_b_tail certify_small_b_tail(int l, double b_cap) {
  if (!(b_cap > 0)) throw std::invalid_argument("certify_small_b_tail: the cap must be > 0");
  small_b_tail last;
  bool tried = false;
  // b1 = 2^-1, 2^-2, ..., 2^-40: the slopes grow like l^2 (about 6e2 at l = 20, 2e4 at l = 100), so the
  // b1 that certifies falls like 1/l^2
  for (int k = 1; k <= 40; ++k) {
    const double b1 = std::ldexp(1.0, -k);
    if (b1 > b_cap) continue;
    last = small_b_tail_on(l, b1);
    tried = true;
    if (last.certified()) return last;
  }
  if (!tried) {  // a cap below 2^-40: the largest power of two not above it
    int e = 0;
    std::frexp(b_cap, &e);  // b_cap = f 2^e, f in [1/2, 1)
    last = small_b_tail_on(l, std::ldexp(1.0, e - 1));
  }
  return last;
}

}  // namespace diskcert
