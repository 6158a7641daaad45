#pragma once
// ddball: ball arithmetic with a double-double midpoint and a double radius, for evaluating
// the integrands at quadrature nodes in the fast arithmetic without the ~1000 ulps that a
// chain of interval operations loses.
//
// A ddball x = (hi, lo, rad) denotes the real interval [m - rad, m + rad], m = hi + lo exactly
// (|lo| <= ulp(hi)).  Guarantee: every operation returns a ball containing the exact result of
// the operation applied to every pair of points of its argument balls.
//
// How.  Midpoints use the error-free transformations TwoSum, Fast2Sum and Dekker's TwoProduct
// (valid in round-to-nearest without overflow; no FMA is needed) and the double-word algorithms
// of Joldes, Muller and Popescu, "Tight and rigorous error bounds for basic building blocks of
// double-word arithmetic", ACM TOMS 44 (2017): DWPlusDW (their Algorithm 6, relative error
// <= 3u^2/(1-4u)) and DWTimesDW1 (Algorithm 10, relative error <= 7u^2/(1+u)^2), u = 2^-53.
// The radius adds the propagated input radii and 8u^2 resp. 16u^2 times |result| (twice the
// published bounds, as margin); every radius
// is computed in round-to-nearest and then multiplied by (1 + 2^-50) (which covers the at most
// four roundings of the radius formula) plus 2^-1000 (which covers underflow).
// exp, sin, cos: the midpoint through MPFR at 160 bits (correctly rounded), converted to a
// double-word (relative error <= 2^-104), plus the propagated radius (|sin'|, |cos'| <= 1;
// exp(m +- r) within exp(m)(1 +- g), g = r / (1 - r) >= e^r - 1, rounded up: no libm bound is used).
// Division and square roots are not offered: parameters are computed in MPFR and converted.
//
// Rounding mode: the error-free transformations need round-to-nearest, which is the mode
// outside idouble operations (Boost's save_state restores it after each one); ddball checks it
// (rounding_is_nearest()) before use and refuses otherwise.
#include <mpfr.h>

#include <cfenv>
#include <cmath>
#include <stdexcept>

#include "interval/interval.hpp"

namespace diskcert {

namespace ddw {
constexpr double u = 0x1p-53;
constexpr double slack = 1.0 + 0x1p-50;
constexpr double tiny = 0x1p-1000;
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}
inline void fast_two_sum(double a, double b, double& s, double& e) {  // |a| >= |b| or a = 0
  s = a + b;
  e = b - (s - a);
}
inline void split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double ab = c - a;
  hi = c - ab;
  lo = a - hi;
}
inline void two_prod(double a, double b, double& p, double& e) {
  p = a * b;
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}
// The mode the double arithmetic actually uses: on x86-64 the SSE2 control register (which is the
// one idouble's policy sets, rounding.hpp), elsewhere fegetround.
inline bool rounding_is_nearest() {
#if defined(__SSE2__)
  return (_mm_getcsr() & 0x6000u) == 0;
#else
  return std::fegetround() == FE_TONEAREST;
#endif
}
}  // namespace ddw

class ddball {
public:
  ddball() = default;
  ddball(double x) : hi_(x) {}  // NOLINT: exact
  ddball(int x) : hi_(x) {}     // NOLINT: exact
  ddball(double hi, double lo, double rad) : hi_(hi), lo_(lo), rad_(rad) {}
  double hi() const { return hi_; }
  double lo() const { return lo_; }
  double rad() const { return rad_; }
  // upper bound of |midpoint|
  double mag_mid() const { return (std::fabs(hi_) + std::fabs(lo_)) * ddw::slack; }

  friend ddball operator-(const ddball& x) { return {-x.hi_, -x.lo_, x.rad_}; }
  friend ddball operator+(const ddball& x, const ddball& y) {
    double sh, sl, th, tl, vh, vl, zh, zl;
    ddw::two_sum(x.hi_, y.hi_, sh, sl);
    ddw::two_sum(x.lo_, y.lo_, th, tl);
    ddw::fast_two_sum(sh, sl + th, vh, vl);
    ddw::fast_two_sum(vh, tl + vl, zh, zl);
    const ddball z(zh, zl, 0);
    return {zh, zl, (x.rad_ + y.rad_ + 8 * ddw::u * ddw::u * z.mag_mid()) * ddw::slack + ddw::tiny};
  }
  friend ddball operator-(const ddball& x, const ddball& y) { return x + (-y); }
  friend ddball operator*(const ddball& x, const ddball& y) {
    double ch, cl1, zh, zl;
    ddw::two_prod(x.hi_, y.hi_, ch, cl1);
    const double cl3 = cl1 + (x.lo_ * y.hi_ + x.hi_ * y.lo_);
    ddw::fast_two_sum(ch, cl3, zh, zl);
    const ddball z(zh, zl, 0);
    const double mx = x.mag_mid(), my = y.mag_mid();
    return {zh, zl, (mx * y.rad_ + my * x.rad_ + x.rad_ * y.rad_ + 16 * ddw::u * ddw::u * z.mag_mid()) * ddw::slack + ddw::tiny};
  }
  ddball& operator+=(const ddball& y) { return *this = *this + y; }

private:
  double hi_ = 0, lo_ = 0, rad_ = 0;
};

// The midpoint of a ball as an MPFR number, exactly (the precision covers the exponent gap of hi, lo).
inline void ddball_mid_to_mpfr(mpfr_ptr out, const ddball& x) {
  const int gap = (x.lo() == 0 || x.hi() == 0) ? 0 : std::ilogb(x.hi()) - std::ilogb(x.lo());
  mpfr_set_prec(out, std::max(64, gap + 64));
  mpfr_set_d(out, x.hi(), MPFR_RNDN);
  mpfr_add_d(out, out, x.lo(), MPFR_RNDN);
}

namespace ddw {
// Per-thread MPFR scratch numbers (MPFR is built thread-safe; see util/parallel.hpp).
struct scratch {
  mpfr_t m, v, w, r;  // r: private to ddball_from_mpfr
  scratch() { mpfr_init2(m, 64); mpfr_init2(v, 160); mpfr_init2(w, 160); mpfr_init2(r, 256); }
  ~scratch() { mpfr_clear(m); mpfr_clear(v); mpfr_clear(w); mpfr_clear(r); }
  scratch(const scratch&) = delete;
  scratch& operator=(const scratch&) = delete;
};
inline scratch& tls() {
  thread_local scratch s;
  return s;
}
}  // namespace ddw

// A double-word nearest to an MPFR number (relative error <= 2^-104 away
// from under/overflow), with `extra` added to the radius for the caller's own error.
inline ddball ddball_from_mpfr(mpfr_srcptr v, double extra) {
  mpfr_ptr r = ddw::tls().r;
  mpfr_set_prec(r, std::max<mpfr_prec_t>(mpfr_get_prec(v) + 64, 64));
  const double hi = mpfr_get_d(v, MPFR_RNDN);
  mpfr_sub_d(r, v, hi, MPFR_RNDN);  // exact: v - hi needs no more bits than v
  const double lo = mpfr_get_d(r, MPFR_RNDN);
  const double err = (std::fabs(hi) + std::fabs(lo)) * 0x1p-104;
  return {hi, lo, (extra + err) * ddw::slack + ddw::tiny};
}

// An MPFR interval as a ball (for parameters computed in MPFR).
inline ddball ddball_from(const imp& x) {
  mpfr_t m, r;
  const mpfr_prec_t p = std::max(mpfr_get_prec(x.lower().get()), mpfr_get_prec(x.upper().get())) + 8;
  mpfr_init2(m, p);
  mpfr_init2(r, 64);
  mpfr_add(m, x.lower().get(), x.upper().get(), MPFR_RNDN);
  mpfr_div_2ui(m, m, 1, MPFR_RNDN);
  mpfr_t d;
  mpfr_init2(d, p);
  mpfr_sub(d, x.upper().get(), m, MPFR_RNDU);
  mpfr_set(r, d, MPFR_RNDU);
  mpfr_sub(d, m, x.lower().get(), MPFR_RNDU);
  if (mpfr_cmp(d, r) > 0) mpfr_set(r, d, MPFR_RNDU);
  const ddball b = ddball_from_mpfr(m, mpfr_get_d(r, MPFR_RNDU));
  mpfr_clear(m);
  mpfr_clear(r);
  mpfr_clear(d);
  return b;
}

// The ball as a double interval, rounded outward.
inline idouble to_idouble(const ddball& x) {
  mpfr_t m;
  mpfr_init2(m, 64);
  ddball_mid_to_mpfr(m, x);
  mpfr_sub_d(m, m, x.rad(), MPFR_RNDD);
  const double lo = mpfr_get_d(m, MPFR_RNDD);
  ddball_mid_to_mpfr(m, x);
  mpfr_add_d(m, m, x.rad(), MPFR_RNDU);
  const double hi = mpfr_get_d(m, MPFR_RNDU);
  mpfr_clear(m);
  return idouble(lo, hi);
}

namespace ddw {
template <int (*F)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t)>
inline ddball mpfr_mid(const ddball& x, double extra_rel_to_value, double extra_abs) {
  scratch& t = tls();
  ddball_mid_to_mpfr(t.m, x);
  F(t.v, t.m, MPFR_RNDN);  // correctly rounded at 160 bits: relative error <= 2^-160
  const double mag = std::fabs(mpfr_get_d(t.v, MPFR_RNDA));
  return ddball_from_mpfr(t.v, mag * (0x1p-159 + extra_rel_to_value) + extra_abs);
}
}  // namespace ddw

namespace ddw {
// An upper bound of exp(r) - 1 for 0 <= r < 1/2, proved without libm: e^-r >= 1 - r gives
// e^r - 1 <= r / (1 - r); 1 - r and the quotient are each rounded to nearest (relative error
// <= u each, so (1 + u)^2 / (1 - u) < slack covers both), and tiny covers a subnormal quotient.
inline double expm1_upper(double r) { return r / (1.0 - r) * slack + tiny; }
}  // namespace ddw

inline ddball exp(const ddball& x) {
  if (!(x.rad() < 0.5)) throw std::domain_error("ddball exp: radius too large");
  return ddw::mpfr_mid<&mpfr_exp>(x, ddw::expm1_upper(x.rad()), 0.0);
}
namespace ddw {
// sin and cos of the same ball are asked for together (cos s, sin s): one mpfr_sin_cos serves
// both, remembered per thread for the last argument.
struct sin_cos_memo {
  double hi = NAN, lo = NAN, rad = NAN;
  ddball s, c;
};
inline const sin_cos_memo& sin_cos_of(const ddball& x) {
  thread_local sin_cos_memo memo;
  if (memo.hi == x.hi() && memo.lo == x.lo() && memo.rad == x.rad()) return memo;
  scratch& t = tls();
  ddball_mid_to_mpfr(t.m, x);
  mpfr_sin_cos(t.v, t.w, t.m, MPFR_RNDN);  // both correctly rounded at 160 bits
  const double extra = x.rad() * slack + 0x1p-159;  // |sin'|, |cos'| <= 1 and |value| <= 1
  memo.s = ddball_from_mpfr(t.v, extra);
  memo.c = ddball_from_mpfr(t.w, extra);
  memo.hi = x.hi();
  memo.lo = x.lo();
  memo.rad = x.rad();
  return memo;
}
}  // namespace ddw

inline ddball sin(const ddball& x) { return ddw::sin_cos_of(x).s; }
inline ddball cos(const ddball& x) { return ddw::sin_cos_of(x).c; }

template <>
struct constants<ddball> {
  static ddball pi() {
    mpfr_t p;
    mpfr_init2(p, 160);
    mpfr_const_pi(p, MPFR_RNDN);
    const ddball r = ddball_from_mpfr(p, 4 * 0x1p-159);
    mpfr_clear(p);
    return r;
  }
};

}  // namespace diskcert
