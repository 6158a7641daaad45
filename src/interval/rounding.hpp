#pragma once
// Rounding policies for Boost.Interval: the only place in diskcert where an endpoint
// is rounded.  Each *_down(x) returns a value <= the exact result, each *_up(x) a
// value >= it, for every finite input in the function's domain.
//
//  * rounded_arith_barrier (double): +,-,*,/,sqrt are IEEE 754 operations under a
//    directed rounding mode.  -frounding-math alone is not enough: GCC 12 at -O2 merged the
//    "x/y rounded down" and "x/y rounded up" of Boost's rounded_arith_std into one
//    division (seen here; the start-up self-test caught it).  So every operand passes
//    through an empty volatile asm after the mode switch and every result through one
//    before the next switch: the operation cannot be merged, hoisted or sunk across a
//    mode change.  The elementary functions are NOT taken from libm
//    (libm gives no error bound in directed modes): each is evaluated by MPFR at 53
//    bits, correctly rounded in the requested direction, then converted to double in
//    the same direction.  Two roundings in one direction stay on the right side.
//
//  * rounded_mp: every operation is the MPFR function with MPFR_RNDD / MPFR_RNDU at
//    the thread's working precision (mp_real.hpp).  MPFR rounds correctly in every
//    mode, so each bound is the nearest representable one on its side.
//
// Constants: Boost.Interval's generic pi bounds for an unknown type are 3 and 4; the
// specialisations at the end give mp_real bounds of pi computed by mpfr_const_pi at
// the working precision, rounded down and up.
#include <boost/numeric/interval.hpp>
#include <mpfr.h>

#include <cfenv>
#include <cmath>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "interval/mp_real.hpp"

namespace diskcert {

namespace detail {
// MPFR evaluation of a one-argument function on a double, rounded in direction rnd.
using mpfr_fn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
double mpfr_eval_double(mpfr_fn f, double x, mpfr_rnd_t rnd);
}  // namespace detail

// An optimisation barrier: the compiler must assume the value changed here.
inline double opaque(double x) {
#if defined(__SSE2__)
  asm volatile("" : "+x"(x));
#else
  asm volatile("" : "+m"(x));
#endif
  return x;
}

// Rounding control for Boost.Interval.  On x86-64 the double arithmetic is SSE2, whose
// rounding mode is the MXCSR register; reading and writing it directly (_mm_getcsr /
// _mm_setcsr) costs a few cycles, where glibc's fesetround also reprograms the x87 unit.
// Elsewhere fesetround is used.
#if defined(__SSE2__)
struct fenv_rounding_control {
  using rounding_mode = unsigned;
  static constexpr unsigned mask = 0x6000u;  // MXCSR rounding-control bits
  static void get_rounding_mode(rounding_mode& m) { m = _mm_getcsr(); }
  static void set_rounding_mode(rounding_mode m) { _mm_setcsr(m); }
  static void set_bits(unsigned bits) { _mm_setcsr((_mm_getcsr() & ~mask) | bits); }
  static void downward() { set_bits(0x2000u); }
  static void upward() { set_bits(0x4000u); }
  static void to_nearest() { set_bits(0x0000u); }
};
#else
struct fenv_rounding_control {
  using rounding_mode = int;
  static void get_rounding_mode(rounding_mode& m) { m = std::fegetround(); }
  static void set_rounding_mode(rounding_mode m) { std::fesetround(m); }
  static void downward() { std::fesetround(FE_DOWNWARD); }
  static void upward() { std::fesetround(FE_UPWARD); }
  static void to_nearest() { std::fesetround(FE_TONEAREST); }
};
#endif

// Outward-rounded double arithmetic in the style of Boost's rounded_arith_opp: the mode is
// set to upward once per interval operation (save_state calls init()), and a downward
// result is obtained as the negation of an upward one, e.g. down(x + y) = -up((-x) - y).
// Negation is exact, so both ends are correctly rounded in their direction.  The opaque()
// barriers stop the compiler from evaluating an operation before the mode is set or
// merging the "down" and "up" variants.
struct rounded_arith_barrier : fenv_rounding_control {
  void init() { upward(); }
  static double to_int(double x) { return opaque(std::nearbyint(opaque(x))); }
  static double force_rounding(double x) { return opaque(x); }
  template <class U> double conv_down(const U& v) { return -opaque(static_cast<double>(-v)); }
  template <class U> double conv_up(const U& v) { return opaque(static_cast<double>(v)); }
  double add_down(double x, double y) { return -opaque(opaque(-x) - opaque(y)); }
  double add_up(double x, double y) { return opaque(opaque(x) + opaque(y)); }
  double sub_down(double x, double y) { return -opaque(opaque(y) - opaque(x)); }
  double sub_up(double x, double y) { return opaque(opaque(x) - opaque(y)); }
  double mul_down(double x, double y) { return -opaque(opaque(x) * opaque(-y)); }
  double mul_up(double x, double y) { return opaque(opaque(x) * opaque(y)); }
  double div_down(double x, double y) { return -opaque(opaque(x) / opaque(-y)); }
  double div_up(double x, double y) { return opaque(opaque(x) / opaque(y)); }
  double median(double x, double y) { to_nearest(); const double r = opaque((opaque(x) + opaque(y)) / 2); upward(); return r; }
  double sqrt_down(double x) { downward(); const double r = opaque(std::sqrt(opaque(x))); upward(); return r; }
  double sqrt_up(double x) { return opaque(std::sqrt(opaque(x))); }
  double int_down(double x) { return std::floor(x); }  // exact
  double int_up(double x) { return std::ceil(x); }     // exact
};

template <class Base>
struct rounded_transc_mpfr_double : Base {
#define DISKCERT_TRANSC(name)                                                                 \
  double name##_down(double x) { return detail::mpfr_eval_double(&mpfr_##name, x, MPFR_RNDD); } \
  double name##_up(double x) { return detail::mpfr_eval_double(&mpfr_##name, x, MPFR_RNDU); }
  DISKCERT_TRANSC(exp)
  DISKCERT_TRANSC(log)
  DISKCERT_TRANSC(sin)
  DISKCERT_TRANSC(cos)
  DISKCERT_TRANSC(tan)
  DISKCERT_TRANSC(asin)
  DISKCERT_TRANSC(acos)
  DISKCERT_TRANSC(atan)
  DISKCERT_TRANSC(sinh)
  DISKCERT_TRANSC(cosh)
  DISKCERT_TRANSC(tanh)
  DISKCERT_TRANSC(asinh)
  DISKCERT_TRANSC(acosh)
  DISKCERT_TRANSC(atanh)
#undef DISKCERT_TRANSC
};

struct rounded_mp {
  void init() {}
  static mp_real fresh() { return mp_real::with_precision(working_precision()); }

  template <class U>
  mp_real conv_down(const U& v) { return conv(v, MPFR_RNDD); }
  template <class U>
  mp_real conv_up(const U& v) { return conv(v, MPFR_RNDU); }

#define DISKCERT_BIN(name, fn)                                                                     \
  mp_real name##_down(const mp_real& x, const mp_real& y) { auto r = fresh(); fn(r.get(), x.get(), y.get(), MPFR_RNDD); return r; } \
  mp_real name##_up(const mp_real& x, const mp_real& y) { auto r = fresh(); fn(r.get(), x.get(), y.get(), MPFR_RNDU); return r; }
  DISKCERT_BIN(add, mpfr_add)
  DISKCERT_BIN(sub, mpfr_sub)
  DISKCERT_BIN(mul, mpfr_mul)
  DISKCERT_BIN(div, mpfr_div)
#undef DISKCERT_BIN
  // Midpoint: any value between x and y will do (it is never a bound).
  mp_real median(const mp_real& x, const mp_real& y) {
    auto r = fresh(); mpfr_add(r.get(), x.get(), y.get(), MPFR_RNDN); mpfr_div_2ui(r.get(), r.get(), 1, MPFR_RNDN); return r;
  }
  // floor/ceil are exact at the argument's own precision.
  mp_real int_down(const mp_real& x) { auto r = mp_real::with_precision(x.precision()); mpfr_floor(r.get(), x.get()); return r; }
  mp_real int_up(const mp_real& x) { auto r = mp_real::with_precision(x.precision()); mpfr_ceil(r.get(), x.get()); return r; }

#define DISKCERT_UN(name)                                                                      \
  mp_real name##_down(const mp_real& x) { auto r = fresh(); mpfr_##name(r.get(), x.get(), MPFR_RNDD); return r; } \
  mp_real name##_up(const mp_real& x) { auto r = fresh(); mpfr_##name(r.get(), x.get(), MPFR_RNDU); return r; }
  DISKCERT_UN(sqrt)
  DISKCERT_UN(exp)
  DISKCERT_UN(log)
  DISKCERT_UN(sin)
  DISKCERT_UN(cos)
  DISKCERT_UN(tan)
  DISKCERT_UN(asin)
  DISKCERT_UN(acos)
  DISKCERT_UN(atan)
  DISKCERT_UN(sinh)
  DISKCERT_UN(cosh)
  DISKCERT_UN(tanh)
  DISKCERT_UN(asinh)
  DISKCERT_UN(acosh)
  DISKCERT_UN(atanh)
#undef DISKCERT_UN

private:
  static mp_real conv(const mp_real& v, mpfr_rnd_t rnd) { auto r = fresh(); mpfr_set(r.get(), v.get(), rnd); return r; }
  static mp_real conv(double v, mpfr_rnd_t rnd) { auto r = fresh(); mpfr_set_d(r.get(), v, rnd); return r; }
  static mp_real conv(int v, mpfr_rnd_t rnd) { auto r = fresh(); mpfr_set_si(r.get(), v, rnd); return r; }
  static mp_real conv(long v, mpfr_rnd_t rnd) { auto r = fresh(); mpfr_set_si(r.get(), v, rnd); return r; }
};

namespace bi = boost::numeric::interval_lib;

// The fast arithmetic: IEEE double endpoints.
using idouble = boost::numeric::interval<
    double, bi::policies<bi::save_state<rounded_transc_mpfr_double<rounded_arith_barrier>>,
                         bi::checking_strict<double>>>;
// The precise arithmetic: MPFR endpoints at the thread's working precision.
using imp = boost::numeric::interval<mp_real, bi::policies<bi::save_state_nothing<rounded_mp>,
                                                           bi::checking_strict<mp_real>>>;

mp_real mp_pi_down();
mp_real mp_pi_up();

}  // namespace diskcert

namespace boost::numeric::interval_lib::constants {
template <> inline diskcert::mp_real pi_lower<diskcert::mp_real>() { return diskcert::mp_pi_down(); }
template <> inline diskcert::mp_real pi_upper<diskcert::mp_real>() { return diskcert::mp_pi_up(); }
// Scaling by a power of two is exact in MPFR.
template <> inline diskcert::mp_real pi_half_lower<diskcert::mp_real>() { auto r = diskcert::mp_pi_down(); mpfr_div_2ui(r.get(), r.get(), 1, MPFR_RNDD); return r; }
template <> inline diskcert::mp_real pi_half_upper<diskcert::mp_real>() { auto r = diskcert::mp_pi_up(); mpfr_div_2ui(r.get(), r.get(), 1, MPFR_RNDU); return r; }
template <> inline diskcert::mp_real pi_twice_lower<diskcert::mp_real>() { auto r = diskcert::mp_pi_down(); mpfr_mul_2ui(r.get(), r.get(), 1, MPFR_RNDD); return r; }
template <> inline diskcert::mp_real pi_twice_upper<diskcert::mp_real>() { auto r = diskcert::mp_pi_up(); mpfr_mul_2ui(r.get(), r.get(), 1, MPFR_RNDU); return r; }
}  // namespace boost::numeric::interval_lib::constants
