#pragma once
// The checker's reading of certificate fields (check/checker.hpp): every missing or malformed
// field is a failed `format` item, never a default.  Shared by the checker's files; not an API.
#include <mpfr.h>

#include <algorithm>
#include <string>

#include "check/checker.hpp"
#include "interval/interval.hpp"
#include "json/json.hpp"

namespace diskcert::check_detail {

// A failed item: thrown inside the checker, turned into the result at the top.
struct failure {
  check_item item;
  std::string detail;
};
[[noreturn]] inline void fail(check_item i, const std::string& d) { throw failure{i, d}; }

// ---- reading fields ---------------------------------------------------------------------------

// Every field of a certificate must be read by the checker (json::value::find marks it): a field it
// rechecks, derives or uses as evidence.  Provenance (software, run, timings) is the one part carried
// unchecked: it is taken whole by `provenance` and never used.  refuse_unread fails at the first field
// left unread (`where` prefixes its path: the file it is in).
void refuse_unread(const json::value& doc, const std::string& where);
inline void provenance(const json::value& v, const std::string& key) {
  if (const json::value* p = v.find(key)) p->mark_read();
}
// Provenance by path ("a.b": the member b of the member a; "a[].b": b of every element of the array a),
// each part that is present taken whole.
inline void provenance_path(const json::value& v, const std::string& path) {
  const size_t dot = path.find('.');
  const std::string head = path.substr(0, dot);
  if (dot == std::string::npos) return provenance(v, head);
  const std::string rest = path.substr(dot + 1);
  if (head.size() > 2 && head.ends_with("[]")) {
    if (const json::value* a = v.find(head.substr(0, head.size() - 2)); a && a->as_array())
      for (const auto& e : *a->as_array()) provenance_path(e, rest);
    return;
  }
  if (const json::value* m = v.find(head)) provenance_path(*m, rest);
}

// The typed fields of json/json.hpp, a missing or malformed one a failed format item.
[[noreturn]] inline void format_failure(const std::string& d) { fail(check_item::format, d); }
inline const json::value& need(const json::value& v, const std::string& key) { return json::need(v, key, format_failure); }
inline std::string need_string(const json::value& v, const std::string& key) { return json::need_string(v, key, format_failure); }
inline long long need_integer(const json::value& v, const std::string& key) { return json::need_integer(v, key, format_failure); }
inline bool need_bool(const json::value& v, const std::string& key) { return json::need_bool(v, key, format_failure); }
inline const json::array& need_array(const json::value& v, const std::string& key) { return json::need_array(v, key, format_failure); }

// An exact number written by exact_hex ("0x1.8p+0"), at the precision it needs.
inline mp_real exact_of(const std::string& hex, const std::string& what) {
  mpfr_scratch xs(8192);
  mpfr_ptr x = xs.v;
  char* end = nullptr;
  const int t = mpfr_strtofr(x, hex.c_str(), &end, 16, MPFR_RNDN);
  const bool ok = end == hex.c_str() + hex.size() && !hex.empty() && t == 0 && mpfr_number_p(x);
  const mpfr_prec_t need_bits = ok ? std::max<mpfr_prec_t>(mpfr_min_prec(x), 2) : 2;
  mp_real r = mp_real::with_precision(need_bits);
  if (ok) mpfr_set(r.get(), x, MPFR_RNDN);  // exact: need_bits bits suffice
  if (!ok) fail(check_item::format, what + ": '" + hex + "' is not an exact hexadecimal number");
  return r;
}

// Whether the decimal string `dec` is <= x (below = true) or >= x (below = false), decided
// exactly: dec is rounded up (down) at 8192 bits, so a true answer is a proof; a false one may,
// within 2^-8192 relative of a tie, refuse a true inequality, never accept a false one.
template <class I>
bool decimal_bounds(const std::string& dec, const I& x, bool below) {
  mpfr_scratch d(8192), e(53);
  char* end = nullptr;
  mpfr_strtofr(d.v, dec.c_str(), &end, 10, below ? MPFR_RNDU : MPFR_RNDD);
  if (dec.empty() || end != dec.c_str() + dec.size() || !mpfr_number_p(d.v)) fail(check_item::format, "'" + dec + "' is not a decimal number");
  interval_traits<I>::to_mpfr(e.v, below ? x.lower() : x.upper());
  return below ? mpfr_lessequal_p(d.v, e.v) : mpfr_greaterequal_p(d.v, e.v);
}

// Whether the recorded decimal enclosure {"lo", "hi"} contains x (exactly; see decimal_bounds).
template <class I>
bool recorded_contains(const json::value& rec, const I& x) {
  return decimal_bounds(need_string(rec, "lo"), x, true) && decimal_bounds(need_string(rec, "hi"), x, false);
}

}  // namespace diskcert::check_detail
