#include "check/derived.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cstring>

#include "check/reading.hpp"

namespace diskcert::check_detail {

namespace {

bool is_carried(const std::string& key, carried_keys carried) {
  return std::any_of(carried.begin(), carried.end(), [&](const char* k) { return key == k; });
}

// x <= y for two decimal strings: the same string, or x rounded up <= y rounded down at 8192 bits (a
// true answer is a proof; distinct spellings within 2^-8192 relative of each other are refused).
bool decimal_at_most(const std::string& x, const std::string& y) {
  if (x == y && !x.empty()) return true;
  mpfr_scratch a(8192), b(8192);
  char *ea = nullptr, *eb = nullptr;
  mpfr_strtofr(a.v, x.c_str(), &ea, 10, MPFR_RNDU);
  mpfr_strtofr(b.v, y.c_str(), &eb, 10, MPFR_RNDD);
  if (x.empty() || y.empty() || !ea || *ea != '\0' || !eb || *eb != '\0' || !mpfr_number_p(a.v) || !mpfr_number_p(b.v))
    fail(check_item::format, "'" + x + "' or '" + y + "' is not a decimal number");
  return mpfr_lessequal_p(a.v, b.v);
}

// An enclosure as the writers write it: an object of exactly the strings lo and hi.
bool is_enclosure(const json::value& v) {
  const json::object* o = v.as_object();
  return o && o->size() == 2 && v.peek("lo") && v.peek("hi") && v.peek("lo")->as_string() && v.peek("hi")->as_string();
}

[[noreturn]] void differs(const std::string& path, const std::string& what) {
  fail(check_item::derived, "'" + path + "' " + what + " (the checker derives it from what it re-proves)");
}

struct rules {
  carried_keys carried;
  enclosure_match enclosures;
};
void compare(const json::value& rec, const json::value& der, const std::string& path, const rules& how);

void compare_objects(const json::value& rec, const json::value& der, const std::string& path, const rules& how) {
  if (!rec.as_object()) differs(path, "is not an object");
  for (const auto& [key, d] : *der.as_object()) {
    const std::string p = path.empty() ? key : path + "." + key;
    if (is_carried(key, how.carried)) {
      if (const json::value* r = rec.find(key)) r->mark_read();
      continue;
    }
    const json::value* r = rec.find(key);
    if (!r) differs(p, "is missing");
    compare(*r, d, p, how);
  }
  for (const auto& [key, r] : *rec.as_object())
    if (!der.peek(key) && !is_carried(key, how.carried)) differs(path.empty() ? key : path + "." + key, "is not part of the certificate derived");
}

void compare(const json::value& rec, const json::value& der, const std::string& path, const rules& how) {
  if (how.enclosures == enclosure_match::containing && is_enclosure(der)) {
    if (!is_enclosure(rec)) differs(path, "is not an enclosure {lo, hi}");
    rec.mark_read();  // both of its ends compared below
    if (!decimal_at_most(*rec.peek("lo")->as_string(), *der.peek("lo")->as_string()) || !decimal_at_most(*der.peek("hi")->as_string(), *rec.peek("hi")->as_string()))
      fail(check_item::enclosure, "the recorded enclosure '" + path + "' does not contain the recomputed one");
    return;
  }
  if (der.as_object()) return compare_objects(rec, der, path, how);
  if (const json::array* da = der.as_array()) {
    const json::array* ra = rec.as_array();
    if (!ra || ra->size() != da->size()) differs(path, "has not the derived number of elements (" + std::to_string(da->size()) + ")");
    for (size_t i = 0; i < da->size(); ++i) compare((*ra)[i], (*da)[i], path + "[" + std::to_string(i) + "]", how);
    return;
  }
  rec.mark_read();
  if (rec.dump(-1) != der.dump(-1)) differs(path, "is " + rec.dump(-1) + ", derived " + der.dump(-1));
}

}  // namespace

void require_derived(const json::value& recorded, const json::value& derived, const std::string& where, carried_keys carried, enclosure_match m) {
  const json::value d = json::parse(derived.dump(-1));  // numbers as a certificate's reader sees them
  compare(recorded, d, where, rules{carried, m});
}

}  // namespace diskcert::check_detail
