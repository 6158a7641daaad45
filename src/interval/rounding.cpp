#include "interval/rounding.hpp"

namespace diskcert {

namespace detail {

namespace {
// One scratch number per thread: MPFR calls allocate nothing on the hot path.
struct scratch53 {
  scratch53() { mpfr_init2(v, 53); }
  ~scratch53() { mpfr_clear(v); }
  mpfr_t v;
};
thread_local scratch53 g_s;
}  // namespace

double mpfr_eval_double(mpfr_fn f, double x, mpfr_rnd_t rnd) {
  mpfr_set_d(g_s.v, x, MPFR_RNDN);  // exact
  f(g_s.v, g_s.v, rnd);             // correctly rounded to 53 bits in direction rnd
  return mpfr_get_d(g_s.v, rnd);    // exact unless subnormal/overflow, then rounded the same way
}

}  // namespace detail

mp_real mp_pi_down() { auto r = mp_real::with_precision(working_precision()); mpfr_const_pi(r.get(), MPFR_RNDD); return r; }
mp_real mp_pi_up() { auto r = mp_real::with_precision(working_precision()); mpfr_const_pi(r.get(), MPFR_RNDU); return r; }

}  // namespace diskcert
