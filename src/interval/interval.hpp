#pragma once
// The generic interface over diskcert's two interval arithmetics (idouble, imp).
//
// Numerical code in diskcert is written once, as templates over an interval type I,
// and uses only: Boost.Interval's operators and elementary functions (whose
// endpoints are rounded by rounding.hpp), the helpers below, and interval_traits<I>.
// interval_traits<I> moves endpoints between I and MPFR without rounding in the
// wrong direction, which is all that decimal input/output and reports need.
#include <boost/numeric/interval.hpp>
#include <mpfr.h>

#include <string>

#include "interval/rounding.hpp"
#include "interval/sign.hpp"

namespace diskcert {

template <class I>
struct interval_traits;

template <>
struct interval_traits<idouble> {
  using endpoint = double;
  static constexpr const char* name = "double intervals (IEEE binary64, outward rounding)";
  static mpfr_prec_t precision() { return 53; }
  // Exact: a double fits in 53 bits.
  static void to_mpfr(mpfr_ptr out, double x) { mpfr_set_prec(out, 53); mpfr_set_d(out, x, MPFR_RNDN); }
  static double from_mpfr(mpfr_srcptr x, mpfr_rnd_t rnd) { return mpfr_get_d(x, rnd); }
};

template <>
struct interval_traits<imp> {
  using endpoint = mp_real;
  static constexpr const char* name = "MPFR intervals (outward rounding)";
  static mpfr_prec_t precision() { return working_precision(); }
  static void to_mpfr(mpfr_ptr out, const mp_real& x) { mpfr_set_prec(out, x.precision()); mpfr_set(out, x.get(), MPFR_RNDN); }
  static mp_real from_mpfr(mpfr_srcptr x, mpfr_rnd_t rnd) {
    auto r = mp_real::with_precision(working_precision());
    mpfr_set(r.get(), x, rnd);
    return r;
  }
};

// An MPFR interval rounded outward to an interval of type I (an enclosure of it).
template <class I>
I outward(const imp& x) {
  return I(interval_traits<I>::from_mpfr(x.lower().get(), MPFR_RNDD), interval_traits<I>::from_mpfr(x.upper().get(), MPFR_RNDU));
}

// Small helpers, each exact or outward.
// pi as an enclosure of type I (specialised for dual numbers in autodiff/dual.hpp).
template <class I>
struct constants {
  static I pi() { return boost::numeric::interval_lib::pi<I>(); }
};
template <class I>
I constant_pi() { return constants<I>::pi(); }

// x^2 for any of diskcert's scalar types (Boost's square for intervals, found by ADL otherwise).
template <class T>
T sq(const T& x) {
  using boost::numeric::square;
  return square(x);
}

// The lower end of an interval, or of the value part of a dual number (autodiff/dual.hpp).
template <class I>
auto lower_of(const I& x) { return x.lower(); }

// An enclosure is usable only if neither end is NaN (an operation such as 0 * inf can leave a NaN
// end without an exception, and std::max / Boost's max silently drop a NaN).  Every reduction
// over enclosures (maxima, sums of node values, bounds) checks this first.
template <class I>
bool is_valid_enclosure(const I& x) {
  return sign_detail::valid(x);  // false when either end is NaN
}

// Both ends exactly 0.
template <class I>
bool exactly_zero(const I& x) { return x.lower() == 0 && x.upper() == 0; }

// Point interval at the (rounded-to-nearest) midpoint: a place to evaluate, not a bound.
template <class I>
I midpoint_interval(const I& x) { return I(boost::numeric::median(x)); }

// Upper bound of the radius (half width), as a double: for reports and heuristics.
template <class I>
double radius_upper(const I& x);

// Upper bound of |x| as a double (rounded up).
template <class I>
double magnitude_upper(const I& x);

// log2 of an upper bound of the radius / of |x| (-inf for 0), for any magnitude: used by
// heuristics (convergence tests, tolerances) where doubles would under- or overflow.
template <class I>
double log2_radius(const I& x);
template <class I>
double log2_magnitude(const I& x);

// The midpoint as a double, rounded to nearest: an estimate, for heuristics only.
template <class I>
double mid_estimate(const I& x);

}  // namespace diskcert
