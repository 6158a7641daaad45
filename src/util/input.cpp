#include "util/input.hpp"

#include "interval/mp_real.hpp"

#include <mpfr.h>

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "interval/decimal.hpp"

namespace diskcert {

long parse_integer(const std::string& text, long lo, long hi, const std::string& what) {
  if (text.empty() || text.find_first_not_of("+-0123456789") != std::string::npos)
    throw input_error(what + " must be an integer, got '" + text + "'");
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0') throw input_error(what + " must be an integer, got '" + text + "'");
  if (v < lo || v > hi) throw input_error(what + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + text);
  return v;
}

double parse_decimal(const std::string& text, double lo, double hi, const std::string& what) {
  std::ostringstream range;
  range << "(" << lo << ", " << hi << ")";
  const auto bad = [&] { return input_error(what + " must be a decimal in " + range.str() + ", got '" + text + "'"); };
  if (!is_decimal_literal(text)) throw bad();
  mpfr_scratch x(53);
  mpfr_strtofr(x.v, text.c_str(), nullptr, 10, MPFR_RNDN);
  const bool zero = mpfr_zero_p(x.v) != 0;
  const double v = mpfr_get_d(x.v, MPFR_RNDN);
  if (!std::isfinite(v) || (!zero && std::fabs(v) < DBL_MIN) || !(v > lo && v < hi)) throw bad();
  return v;
}

bool decimal_is_zero(const std::string& text) {
  return is_decimal_literal(text) && text.substr(0, text.find_first_of("eE")).find_first_not_of("+0.") == std::string::npos;
}

std::pair<std::string, std::string> parse_b_range(const std::string& lo, const std::string& hi, const std::string& what, double max_b,
                                                  bool zero_start, bool infinite_end) {
  const bool to_infinity = is_infinite_end(hi);
  if (to_infinity && !infinite_end) throw input_error(what + " upper end 'inf' is taken by certify and by claims of a whole curve only; give a finite end");
  const bool zero = zero_start && decimal_is_zero(lo);
  if (!zero && !zero_start) parse_decimal(lo, 0, max_b, what + " lower end");
  if (!zero && zero_start) {
    try {
      parse_decimal(lo, 0, max_b, what + " lower end");
    } catch (const input_error&) {
      std::ostringstream m;
      m << what << " lower end must be 0 or a decimal in (0, " << max_b << "), got '" << lo << "'";
      throw input_error(m.str());
    }
  }
  if (to_infinity) return {lo, "inf"};
  parse_decimal(hi, 0, max_b, what + " upper end");
  const idouble l = parse_interval<idouble>(lo), h = parse_interval<idouble>(hi);
  if (!(h.lower() > l.upper())) throw input_error(what + " needs LO < HI, got " + lo + ", " + hi);
  return {lo, hi};
}

std::optional<std::string> try_read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();  // an empty file sets text's failbit and leaves it empty: still its whole text
  if (in.bad()) return std::nullopt;
  return text.str();
}

std::string read_text_file(const std::string& path) {
  std::optional<std::string> text = try_read_text_file(path);
  if (!text) throw io_error("cannot read " + path);
  return std::move(*text);
}

}  // namespace diskcert
