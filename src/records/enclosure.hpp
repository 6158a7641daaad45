#pragma once
// Enclosures and build identity as JSON, the common parts of every diskcert report.
#include <string>

#include "diskcert_version.hpp"
#include "interval/decimal.hpp"
#include "json/json.hpp"

namespace diskcert {

// {"lo": "...", "hi": "..."}: decimal strings rounded outward (lo down, hi up), with
// output_digits(precision) significant digits, so the printed pair is itself an enclosure.
template <class I>
json::value enclosure_json(const I& x) {
  const int digits = output_digits(interval_traits<I>::precision());
  return json::object{{"lo", format_lower(x, digits)}, {"hi", format_upper(x, digits)}};
}

template <class I>
std::string enclosure_text(const I& x) {
  const int digits = output_digits(interval_traits<I>::precision());
  return "[" + format_lower(x, digits) + ", " + format_upper(x, digits) + "]";
}

// ---- numbers a person reads (text and Markdown; JSON keeps the full ends) ----------------------

// The significant digits of enclosures in text and Markdown output, per thread: 0 (the default) for
// every digit the precision carries, else the user's --digits N.  Ends are rounded outward to that
// many digits, so what is printed is still an enclosure.
inline int& display_digits() {
  static thread_local int digits = 0;
  return digits;
}

// An enclosure given by outward decimal ends "d.ddde[+-]N" printed with its common digits once:
// "1.1818744040863322777495249269[52239, 53555]" for [1.181874404086332277749524926952239,
// 1.181874404086332277749524926953555] (the bracket lists the continuations of the lower and upper
// end, digit for digit; an exponent other than 0 follows the bracket: "-2.5737[0062, 0063]e-1").
// Ends that differ in sign or exponent, or share no digit, are printed as "[lo, hi]"; equal ends once.
inline std::string common_digits(const std::string& lo, const std::string& hi) {
  if (lo == hi) return lo;
  const auto split = [](const std::string& d, std::string& sign, std::string& mant, std::string& exp) {
    const size_t e = d.find_first_of("eE");
    if (e == std::string::npos) return false;
    exp = d.substr(e + 1);
    size_t i = 0;
    if (d[0] == '-' || d[0] == '+') sign = d[0] == '-' ? "-" : "", i = 1;
    for (; i < e; ++i)
      if (d[i] != '.') mant += d[i];
    return mant.size() >= 2 && d.find('.') == (sign.empty() && d[0] != '+' ? 1u : 2u);
  };
  std::string s1, m1, e1, s2, m2, e2;
  if (!split(lo, s1, m1, e1) || !split(hi, s2, m2, e2) || s1 != s2 || e1 != e2 || m1.size() != m2.size()) return "[" + lo + ", " + hi + "]";
  size_t k = 0;
  while (k < m1.size() && m1[k] == m2[k]) ++k;
  if (k == 0) return "[" + lo + ", " + hi + "]";
  const auto digits = [](const std::string& m, size_t from, size_t to) {
    std::string r;
    for (size_t i = from; i < to; ++i) r += (i == 1 ? "." : "") + std::string(1, m[i]);
    return r;
  };
  std::string out = s1 + digits(m1, 0, k) + (k == 1 ? "." : "") + "[" + m1.substr(k) + ", " + m2.substr(k) + "]";
  if (!(e1 == "0" || e1 == "+0" || e1 == "+00" || e1 == "00")) out += "e" + e1;
  return out;
}

// An enclosure for people: outward ends at display_digits() (or every digit the precision carries),
// common digits once.
template <class I>
std::string enclosure_display(const I& x) {
  const int digits = display_digits() ? display_digits() : output_digits(interval_traits<I>::precision());
  return common_digits(format_lower(x, digits), format_upper(x, digits));
}

inline json::value software_json() {
  return json::object{{"name", "diskcert"},
                      {"version", DISKCERT_VERSION},
                      {"commit", DISKCERT_GIT_COMMIT},
                      {"tree", DISKCERT_GIT_TREE},
                      {"compiler", std::string("g++ ") + __VERSION__},
                      {"build_type", DISKCERT_BUILD_TYPE},
                      {"flags", DISKCERT_CXX_FLAGS},
                      {"mpfr", mpfr_get_version()}};
}

}  // namespace diskcert
