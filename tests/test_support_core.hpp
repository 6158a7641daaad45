#pragma once
// Helpers shared by the tests that need nothing above the foundation layer (interval/, quadrature/,
// autodiff/, roots/): exact comparisons of enclosures with MPFR numbers, temporary folders, seeds.
// test_support.hpp adds the helpers that call the library above it (certify, evaluate, the command line).
#include <mpfr.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "interval/interval.hpp"

namespace testing_support {

// A fresh empty directory under the system's temporary directory, named after the test and the process.
inline std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("diskcert-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

// The whole text of a file ("" if it cannot be read).
inline std::string file_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct mp {
  explicit mp(mpfr_prec_t p = 256) { mpfr_init2(v, p); }
  ~mp() { mpfr_clear(v); }
  mp(const mp&) = delete;
  mp& operator=(const mp&) = delete;
  mpfr_t v;
};

// Exact: is lo(x) - tol <= r <= hi(x) + tol, with tol = rel * max(1, |r|)?
template <class I>
bool contains(const I& x, mpfr_srcptr r, double rel = 0.0) {
  mp lo(4200), hi(4200), tol(128);
  diskcert::interval_traits<I>::to_mpfr(lo.v, x.lower());
  diskcert::interval_traits<I>::to_mpfr(hi.v, x.upper());
  mpfr_set_prec(tol.v, 128);
  mpfr_abs(tol.v, r, MPFR_RNDU);
  if (mpfr_cmp_ui(tol.v, 1) < 0) mpfr_set_ui(tol.v, 1, MPFR_RNDU);
  mpfr_mul_d(tol.v, tol.v, rel, MPFR_RNDU);
  mp l(4300), h(4300);
  mpfr_sub(l.v, lo.v, tol.v, MPFR_RNDD);
  mpfr_add(h.v, hi.v, tol.v, MPFR_RNDU);
  return mpfr_cmp(l.v, r) <= 0 && mpfr_cmp(r, h.v) <= 0;
}

// Do the two enclosures intersect?
template <class I, class J>
bool overlap(const I& x, const J& y) {
  mp xl(4200), xh(4200), yl(4200), yh(4200);
  diskcert::interval_traits<I>::to_mpfr(xl.v, x.lower());
  diskcert::interval_traits<I>::to_mpfr(xh.v, x.upper());
  diskcert::interval_traits<J>::to_mpfr(yl.v, y.lower());
  diskcert::interval_traits<J>::to_mpfr(yh.v, y.upper());
  return mpfr_cmp(xl.v, yh.v) <= 0 && mpfr_cmp(yl.v, xh.v) <= 0;
}

// A decimal string with `digits` significant digits, uniformly in [lo, hi].
inline std::string random_decimal(std::mt19937_64& rng, double lo, double hi, int digits = 12) {
  std::uniform_real_distribution<double> u(lo, hi);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, u(rng));
  return buf;
}

inline unsigned long long test_seed() {
  if (const char* s = std::getenv("DISKCERT_TEST_SEED")) return std::strtoull(s, nullptr, 10);
  return 20261214ULL;
}

}  // namespace testing_support
