#include "interval/selftest.hpp"

#include <cfenv>

#include "interval/interval.hpp"

namespace diskcert {

namespace {
using mp = mpfr_scratch;
bool encloses(double lo, double hi, mpfr_srcptr x) { return mpfr_cmp_d(x, lo) >= 0 && mpfr_cmp_d(x, hi) <= 0; }
}  // namespace

std::string rounding_self_test() {
  volatile double one = 1.0, three = 3.0;
  const int saved = std::fegetround();
  std::fesetround(FE_DOWNWARD);
  volatile double down = one / three;
  std::fesetround(FE_UPWARD);
  volatile double up = one / three;
  std::fesetround(saved);
  if (!(down < up)) return "fesetround has no effect: 1/3 rounded down is not below 1/3 rounded up";
  if (std::nextafter(static_cast<double>(down), 1.0) != up) return "1/3 rounded down and up are not adjacent doubles";

  const idouble third = idouble(1.0) / idouble(3.0);
  mp exact(200);
  mpfr_set_ui(exact.v, 1, MPFR_RNDN);
  mpfr_div_ui(exact.v, exact.v, 3, MPFR_RNDN);
  if (!(third.lower() < third.upper()) || !encloses(third.lower(), third.upper(), exact.v))
    return "idouble 1/3 does not enclose 1/3 with distinct ends";

  mp pi(300);
  mpfr_const_pi(pi.v, MPFR_RNDN);
  const idouble pid = constant_pi<idouble>();
  if (!encloses(pid.lower(), pid.upper(), pi.v)) return "idouble pi bounds do not enclose pi";
  {
    precision_guard g(256);
    const imp pim = constant_pi<imp>();
    if (mpfr_cmp(pim.lower().get(), pi.v) > 0 || mpfr_cmp(pim.upper().get(), pi.v) < 0) return "imp pi bounds do not enclose pi";
    if (mpfr_cmp_ui(pim.lower().get(), 3) == 0 || mpfr_cmp_ui(pim.upper().get(), 4) == 0)
      return "imp pi bounds are Boost's generic 3 and 4";
    const imp t = imp(mp_real(1)) / imp(mp_real(3));
    mp w(300);
    mpfr_sub(w.v, t.upper().get(), t.lower().get(), MPFR_RNDN);
    if (mpfr_sgn(w.v) <= 0 || mpfr_cmp_ui_2exp(w.v, 1, -254) > 0) return "imp 1/3 at 256 bits is not outward and tight";
    mp three_t(400);  // 3 * endpoint is exact at 400 bits
    mpfr_mul_ui(three_t.v, t.lower().get(), 3, MPFR_RNDN);
    if (mpfr_cmp_ui(three_t.v, 1) > 0) return "imp 1/3 lower end is above 1/3";
    mpfr_mul_ui(three_t.v, t.upper().get(), 3, MPFR_RNDN);
    if (mpfr_cmp_ui(three_t.v, 1) < 0) return "imp 1/3 upper end is below 1/3";
  }
  mp e(200);
  mpfr_set_ui(e.v, 1, MPFR_RNDN);
  mpfr_exp(e.v, e.v, MPFR_RNDN);
  const idouble ed = exp(idouble(1.0));
  if (!encloses(ed.lower(), ed.upper(), e.v)) return "idouble exp(1) does not enclose e";
  return {};
}

}  // namespace diskcert
