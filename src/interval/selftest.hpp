#pragma once
// Start-up check that directed rounding really happens on this machine and build.
//
// rounding_self_test() returns an empty string when every check passes, otherwise a
// description of the first failure.  It checks, with values the compiler cannot fold:
//   * fesetround(FE_DOWNWARD) / FE_UPWARD give 1/3 rounded down < rounded up, and
//     their difference is exactly one ulp (so the modes are really honoured);
//   * idouble(1)/idouble(3) is a non-degenerate interval containing 1/3 (checked by MPFR);
//   * idouble pi bounds and imp pi bounds (at 256 bits) enclose MPFR's pi, and the imp
//     bounds are not Boost's generic 3 and 4;
//   * imp(1)/imp(3) at 256 bits has width 2^-257 .. 2^-254 (outward, and tight);
//   * exp(1) in idouble encloses e computed by MPFR at 200 bits.
// diskcert refuses to certify (exit code 3) when this fails.
#include <string>

namespace diskcert {
std::string rounding_self_test();
}
