#include "interval/decimal.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace diskcert {

namespace {

using scratch = mpfr_scratch;  // interval/mp_real.hpp

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

[[noreturn]] void bad(std::string_view whole, const std::string& why) {
  throw std::invalid_argument("'" + std::string(whole) + "' is not a number: " + why);
}

// Decimal literal to an MPFR value at precision p, rounded in direction rnd.
void decimal_to_mpfr(mpfr_ptr out, const std::string& lit, mpfr_rnd_t rnd, std::string_view whole) {
  if (!is_decimal_literal(lit)) bad(whole, "expected a decimal such as 1.18188 or 2.5e-3");
  char* end = nullptr;
  mpfr_strtofr(out, lit.c_str(), &end, 10, rnd);
  if (end == nullptr || *end != '\0') bad(whole, "trailing characters");
  if (!mpfr_number_p(out)) bad(whole, "not finite");
}

template <class I>
typename interval_traits<I>::endpoint endpoint_of(mpfr_srcptr x, mpfr_rnd_t rnd, std::string_view whole) {
  auto e = interval_traits<I>::from_mpfr(x, rnd);
  scratch back(interval_traits<I>::precision() + 64);
  interval_traits<I>::to_mpfr(back.v, e);
  if (!mpfr_number_p(back.v)) bad(whole, "outside the range of the arithmetic");
  return e;
}

}  // namespace

bool is_decimal_literal(std::string_view t) {
  size_t i = 0, n = t.size();
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  size_t digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(t[i]))) { ++i; ++digits; }
  if (i < n && t[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(t[i]))) { ++i; ++digits; }
  }
  if (digits == 0) return false;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    size_t ed = 0;
    while (i < n && std::isdigit(static_cast<unsigned char>(t[i]))) { ++i; ++ed; }
    if (ed == 0 || ed > 9) return false;
  }
  return i == n;
}

template <class I>
I parse_interval(std::string_view text) {
  const std::string s = trim(text);
  if (s.empty()) bad(text, "empty");
  const mpfr_prec_t p = interval_traits<I>::precision();
  scratch lo(p), hi(p);
  if (s.front() == '[') {
    if (s.back() != ']') bad(text, "missing ']'");
    const std::string inner = s.substr(1, s.size() - 2);
    const auto comma = inner.find(',');
    if (comma == std::string::npos) bad(text, "expected [lo,hi]");
    decimal_to_mpfr(lo.v, trim(inner.substr(0, comma)), MPFR_RNDD, text);
    decimal_to_mpfr(hi.v, trim(inner.substr(comma + 1)), MPFR_RNDU, text);
    if (mpfr_greater_p(lo.v, hi.v)) bad(text, "lower end above upper end");
  } else if (const auto pm = s.find("+-"); pm != std::string::npos) {
    const std::string c = trim(s.substr(0, pm)), r = trim(s.substr(pm + 2));
    scratch rlo(p), rhi(p);
    decimal_to_mpfr(rhi.v, r, MPFR_RNDU, text);
    if (mpfr_sgn(rhi.v) < 0) bad(text, "negative radius");
    decimal_to_mpfr(lo.v, c, MPFR_RNDD, text);
    decimal_to_mpfr(hi.v, c, MPFR_RNDU, text);
    mpfr_sub(lo.v, lo.v, rhi.v, MPFR_RNDD);
    mpfr_add(hi.v, hi.v, rhi.v, MPFR_RNDU);
  } else {
    decimal_to_mpfr(lo.v, s, MPFR_RNDD, text);
    decimal_to_mpfr(hi.v, s, MPFR_RNDU, text);
  }
  return I(endpoint_of<I>(lo.v, MPFR_RNDD, text), endpoint_of<I>(hi.v, MPFR_RNDU, text));
}

int output_digits(mpfr_prec_t bits) {
  const int d = static_cast<int>(std::ceil(static_cast<double>(bits) * 0.30102999566398120)) + 2;
  return std::max(17, d);
}

std::string format_mpfr(mpfr_srcptr x, int digits, mpfr_rnd_t rnd) {
  if (mpfr_nan_p(x)) return "nan";
  if (mpfr_inf_p(x)) return mpfr_sgn(x) > 0 ? "inf" : "-inf";
  if (mpfr_zero_p(x)) return "0";
  mpfr_exp_t e = 0;
  char* raw = mpfr_get_str(nullptr, &e, 10, static_cast<size_t>(digits), x, rnd);
  std::string m(raw);
  mpfr_free_str(raw);
  std::string sign;
  if (!m.empty() && m[0] == '-') { sign = "-"; m.erase(0, 1); }
  // mpfr_get_str gives 0.d1d2... * 10^e; print d1.d2... e(e-1).
  std::string out = sign + m.substr(0, 1);
  if (m.size() > 1) out += "." + m.substr(1);
  out += "e" + std::to_string(static_cast<long>(e) - 1);
  return out;
}

namespace {
// "d.ddde[+-]N" (format_mpfr) in plain notation when -5 <= N <= 6, trailing zeros of a fraction dropped.
std::string plain_notation(const std::string& sci) {
  const size_t e = sci.find('e');
  if (e == std::string::npos) return sci;
  const long exp10 = std::stol(sci.substr(e + 1));
  std::string mant = sci.substr(0, e), sign;
  if (!mant.empty() && mant[0] == '-') { sign = "-"; mant.erase(0, 1); }
  std::string digits;
  for (char c : mant)
    if (c != '.') digits += c;
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  if (exp10 < -5 || exp10 > 6) return sign + digits.substr(0, 1) + (digits.size() > 1 ? "." + digits.substr(1) : "") + "e" + std::to_string(exp10);
  if (exp10 < 0) return sign + "0." + std::string(static_cast<size_t>(-exp10 - 1), '0') + digits;
  const size_t whole = static_cast<size_t>(exp10) + 1;
  if (digits.size() <= whole) return sign + digits + std::string(whole - digits.size(), '0');
  return sign + digits.substr(0, whole) + "." + digits.substr(whole);
}
}  // namespace

std::string decimal_for_people(double x, mpfr_rnd_t rnd) {
  scratch xv(64), d(256);
  mpfr_set_d(xv.v, x, MPFR_RNDN);  // exact: 64 >= 53 bits
  if (!std::isfinite(x) || x == 0) return format_mpfr(xv.v, 17, rnd);
  const bool up = rnd == MPFR_RNDU;
  const double bound = std::nextafter(x, up ? HUGE_VAL : -HUGE_VAL);  // d must not pass the neighbouring double
  for (int n = 1; n <= 17; ++n) {
    const std::string s = format_mpfr(xv.v, n, up ? MPFR_RNDU : MPFR_RNDD);  // d >= x (resp. <= x): the bound holds
    mpfr_set_str(d.v, s.c_str(), 10, up ? MPFR_RNDU : MPFR_RNDD);           // d read outward: a conservative test
    if (up ? mpfr_cmp_d(d.v, bound) <= 0 : mpfr_cmp_d(d.v, bound) >= 0) return plain_notation(s);
  }
  return plain_notation(format_mpfr(xv.v, 17, up ? MPFR_RNDU : MPFR_RNDD));
}

// Both ends of x as MPFR numbers (exact).
template <class I>
struct ends {
  explicit ends(const I& x) : lo(interval_traits<I>::precision()), hi(interval_traits<I>::precision()) {
    interval_traits<I>::to_mpfr(lo.v, x.lower());
    interval_traits<I>::to_mpfr(hi.v, x.upper());
  }
  scratch lo, hi;
};

template <class I>
std::string format_lower(const I& x, int digits) {
  scratch t(interval_traits<I>::precision());
  interval_traits<I>::to_mpfr(t.v, x.lower());
  return format_mpfr(t.v, digits, MPFR_RNDD);
}

template <class I>
std::string format_upper(const I& x, int digits) {
  scratch t(interval_traits<I>::precision());
  interval_traits<I>::to_mpfr(t.v, x.upper());
  return format_mpfr(t.v, digits, MPFR_RNDU);
}

template <class I>
double radius_upper(const I& x) {
  ends<I> e(x);
  scratch w(std::max(mpfr_get_prec(e.lo.v), mpfr_get_prec(e.hi.v)) + 2);
  mpfr_sub(w.v, e.hi.v, e.lo.v, MPFR_RNDU);
  mpfr_div_2ui(w.v, w.v, 1, MPFR_RNDU);
  return mpfr_get_d(w.v, MPFR_RNDU);
}

template <class I>
double magnitude_upper(const I& x) {
  ends<I> e(x);
  mpfr_abs(e.lo.v, e.lo.v, MPFR_RNDN);
  mpfr_abs(e.hi.v, e.hi.v, MPFR_RNDN);
  return std::max(mpfr_get_d(e.lo.v, MPFR_RNDU), mpfr_get_d(e.hi.v, MPFR_RNDU));
}

namespace {
double log2_of(mpfr_srcptr x) {
  if (mpfr_zero_p(x)) return -std::numeric_limits<double>::infinity();
  if (!mpfr_number_p(x)) return std::numeric_limits<double>::infinity();
  long e = 0;
  const double m = mpfr_get_d_2exp(&e, x, MPFR_RNDU);
  return std::log2(std::fabs(m)) + static_cast<double>(e);
}
}  // namespace

template <class I>
double log2_radius(const I& x) {
  ends<I> e(x);
  scratch w(std::max(mpfr_get_prec(e.lo.v), mpfr_get_prec(e.hi.v)) + 2);
  mpfr_sub(w.v, e.hi.v, e.lo.v, MPFR_RNDU);
  return log2_of(w.v) - 1.0;
}

template <class I>
double log2_magnitude(const I& x) {
  ends<I> e(x);
  mpfr_abs(e.lo.v, e.lo.v, MPFR_RNDN);
  mpfr_abs(e.hi.v, e.hi.v, MPFR_RNDN);
  return log2_of(mpfr_cmp(e.lo.v, e.hi.v) > 0 ? e.lo.v : e.hi.v);
}

template <class I>
double mid_estimate(const I& x) {
  ends<I> e(x);
  return 0.5 * (mpfr_get_d(e.lo.v, MPFR_RNDN) + mpfr_get_d(e.hi.v, MPFR_RNDN));
}

#define DISKCERT_INSTANTIATE(I)                                  \
  template I parse_interval<I>(std::string_view);                \
  template std::string format_lower<I>(const I&, int);           \
  template std::string format_upper<I>(const I&, int);           \
  template double radius_upper<I>(const I&);                     \
  template double magnitude_upper<I>(const I&);                  \
  template double mid_estimate<I>(const I&);                     \
  template double log2_radius<I>(const I&);                      \
  template double log2_magnitude<I>(const I&);
DISKCERT_INSTANTIATE(idouble)
DISKCERT_INSTANTIATE(imp)
#undef DISKCERT_INSTANTIATE

}  // namespace diskcert
