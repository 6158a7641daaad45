#pragma once
// Enclosures and build identity as JSON, the common parts of every diskcert report.
#include <string>

#include "diskcert_version.hpp"
#include "interval/decimal.hpp"
#include "report/json.hpp"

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
