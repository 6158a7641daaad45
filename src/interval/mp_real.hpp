#pragma once
// mp_real: an owning wrapper of one MPFR number, the endpoint type of diskcert's
// multiple-precision intervals.
//
// Guarantee: every operation defined here is EXACT.  Copies and assignments keep the
// precision of their source, negation is exact, comparisons are exact.  There are
// deliberately no binary arithmetic operators: every rounded operation must go
// through the interval rounding policy (rounding.hpp), which names its direction.
// Any code, ours or Boost.Interval's, that tries to compute with plain `+` or `*`
// on mp_real fails to compile instead of silently rounding to nearest.
#include <mpfr.h>

#include <algorithm>
#include <limits>
#include <string>

namespace diskcert {

// Working precision (bits) given to newly created mp_real values, per thread.
mpfr_prec_t working_precision();
void set_working_precision(mpfr_prec_t bits);

// Sets the working precision for the lifetime of the guard, restores it afterwards.
// A raw MPFR temporary of a given precision, cleared on scope exit (for code that calls MPFR
// directly: exact comparisons, decimal rounding).
struct mpfr_scratch {
  explicit mpfr_scratch(mpfr_prec_t p) { mpfr_init2(v, p); }
  ~mpfr_scratch() { mpfr_clear(v); }
  mpfr_scratch(const mpfr_scratch&) = delete;
  mpfr_scratch& operator=(const mpfr_scratch&) = delete;
  mpfr_t v;
};

class precision_guard {
public:
  explicit precision_guard(mpfr_prec_t bits) : saved_(working_precision()) { set_working_precision(bits); }
  ~precision_guard() { set_working_precision(saved_); }
  precision_guard(const precision_guard&) = delete;
  precision_guard& operator=(const precision_guard&) = delete;
private:
  mpfr_prec_t saved_;
};

class mp_real {
public:
  mp_real() { init(working_precision()); mpfr_set_zero(v_, 1); }
  // int and double conversions are exact: the precision is raised to hold them.
  mp_real(int i) { init(std::max<mpfr_prec_t>(working_precision(), 64)); mpfr_set_si(v_, i, MPFR_RNDN); }
  mp_real(long i) { init(std::max<mpfr_prec_t>(working_precision(), 64)); mpfr_set_si(v_, i, MPFR_RNDN); }
  mp_real(double d) { init(std::max<mpfr_prec_t>(working_precision(), 53)); mpfr_set_d(v_, d, MPFR_RNDN); }
  mp_real(const mp_real& o) { init(o.precision()); mpfr_set(v_, o.v_, MPFR_RNDN); }
  mp_real(mp_real&& o) noexcept { take(std::move(o)); }
  ~mp_real() { release(); }
  mp_real& operator=(const mp_real& o) {
    if (this != &o) { reshape(o.precision()); mpfr_set(v_, o.v_, MPFR_RNDN); }
    return *this;
  }
  mp_real& operator=(mp_real&& o) noexcept {
    if (this != &o) { release(); take(std::move(o)); }
    return *this;
  }

  // A fresh value (zero) at `bits` precision.
  static mp_real with_precision(mpfr_prec_t bits) { mp_real r(no_init{}); r.init(bits); mpfr_set_zero(r.v_, 1); return r; }

  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  mpfr_prec_t precision() const { return mpfr_get_prec(v_); }

  mp_real operator-() const { mp_real r(*this); mpfr_neg(r.v_, r.v_, MPFR_RNDN); return r; }
  bool is_nan() const { return mpfr_nan_p(v_) != 0; }

  friend bool operator<(const mp_real& x, const mp_real& y) { return mpfr_less_p(x.v_, y.v_); }
  friend bool operator<=(const mp_real& x, const mp_real& y) { return mpfr_lessequal_p(x.v_, y.v_); }
  friend bool operator>(const mp_real& x, const mp_real& y) { return mpfr_greater_p(x.v_, y.v_); }
  friend bool operator>=(const mp_real& x, const mp_real& y) { return mpfr_greaterequal_p(x.v_, y.v_); }
  friend bool operator==(const mp_real& x, const mp_real& y) { return mpfr_equal_p(x.v_, y.v_); }
  friend bool operator!=(const mp_real& x, const mp_real& y) { return !mpfr_equal_p(x.v_, y.v_); }

  // Round-to-nearest decimal string for debugging: NOT a bound.
  std::string debug_string(int digits = 20) const;

private:
  // Values up to inline_bits keep their significand inside the object (MPFR's custom
  // interface): no malloc per arithmetic result, which dominated the run time.
  static constexpr int inline_limbs = 8;
  static constexpr mpfr_prec_t inline_bits = inline_limbs * GMP_NUMB_BITS;
  struct no_init {};
  explicit mp_real(no_init) {}
  void reinit_inline(mpfr_prec_t bits) { mpfr_custom_init(limbs_, bits); mpfr_custom_init_set(v_, MPFR_ZERO_KIND, 0, bits, limbs_); }
  void init(mpfr_prec_t bits) {
    if (bits <= inline_bits) { heap_ = false; reinit_inline(bits); }
    else { heap_ = true; mpfr_init2(v_, bits); }
  }
  void release() { if (heap_) { mpfr_clear(v_); heap_ = false; } }
  // Move from o into this (uninitialised or released): a heap significand is stolen, an
  // inline one copied (it lives inside o).
  void take(mp_real&& o) {
    if (o.heap_) {
      v_[0] = o.v_[0];
      heap_ = true;
      o.heap_ = false;
      o.reinit_inline(MPFR_PREC_MIN);
    } else {
      init(o.precision());
      mpfr_set(v_, o.v_, MPFR_RNDN);
    }
  }
  // Make the value hold `bits` of precision (content undefined afterwards).
  void reshape(mpfr_prec_t bits) {
    if (bits <= inline_bits) { release(); reinit_inline(bits); }
    else if (heap_) mpfr_set_prec(v_, bits);
    else init(bits);
  }
  mpfr_t v_;
  mp_limb_t limbs_[inline_limbs];
  bool heap_ = false;
};

}  // namespace diskcert

namespace std {
template <>
class numeric_limits<diskcert::mp_real> {
public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = false;
  static constexpr bool has_infinity = true;
  static constexpr bool has_quiet_NaN = true;
  static constexpr bool has_signaling_NaN = false;
  static diskcert::mp_real infinity() { auto r = diskcert::mp_real(); mpfr_set_inf(r.get(), 1); return r; }
  static diskcert::mp_real quiet_NaN() { auto r = diskcert::mp_real(); mpfr_set_nan(r.get()); return r; }
};
}  // namespace std
