#include "interval/mp_real.hpp"

#include <vector>

namespace diskcert {

namespace {
thread_local mpfr_prec_t g_working_precision = 128;
}

mpfr_prec_t working_precision() { return g_working_precision; }
void set_working_precision(mpfr_prec_t bits) { g_working_precision = bits; }

std::string mp_real::debug_string(int digits) const {
  std::vector<char> buf(static_cast<size_t>(digits) + 32);
  mpfr_snprintf(buf.data(), buf.size(), "%.*Rg", digits, v_);
  return buf.data();
}

}  // namespace diskcert
