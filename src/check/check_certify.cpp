// The checker's part for certify certificates (check/checker.hpp): every zero re-proved whatever
// the file says of it, every conclusion derived from what is re-proved and compared with the file.
#include <mpfr.h>

#include <algorithm>
#include <limits>

#include "roots/decide.hpp"
#include "verify/curve_certificate.hpp"
#include "model/curve_functions.hpp"
#include "model/first_approximation.hpp"
#include "check/parts.hpp"
#include "check/reading.hpp"
#include "interval/decimal.hpp"
#include "map/map_route.hpp"
#include "verify/map_witness.hpp"
#include "records/certify_words.hpp"
#include "util/input.hpp"
#include "util/parallel.hpp"

namespace diskcert {

namespace {

using namespace check_detail;

// Significant digits of a decimal written by format_lower/format_upper ("1.2345e+00": 5).
int significant_digits(const std::string& dec) {
  int n = 0;
  for (char c : dec) {
    if (c == 'e' || c == 'E') break;
    if (c >= '0' && c <= '9') ++n;
  }
  return n;
}

curve_fn function_of(const std::string& formula) {
  for (curve_fn k : {curve_fn::left, curve_fn::right, curve_fn::delta})
    if (formula == curve_fn_formula(k)) return k;
  fail(check_item::format, "unknown curve function '" + formula + "'");
}

// A recorded enclosure {lo, hi} that must contain x (x set) or be the empty pair "" (x unset: nothing
// was computed, so nothing may be stated).
template <class I>
void require_enclosure(const json::value& rec, const std::optional<I>& x, check_item item, const std::string& what) {
  if (x) {
    if (!recorded_contains(rec, *x)) fail(item, what + ": the recorded enclosure does not contain the recomputed one");
  } else if (!need_string(rec, "lo").empty() || !need_string(rec, "hi").empty()) {
    fail(item, what + ": an enclosure is recorded where nothing was proved");
  }
}

// A precision in bits, in 2 .. 2^16 (read as a whole number first: no conversion that could wrap).
int need_precision(const json::value& v, const std::string& key) {
  const long long p = need_integer(v, key);
  if (p < 2 || p > (1 << 16)) fail(check_item::zero_precision, key + " " + std::to_string(p) + " is outside 2 .. 65536 bits");
  return static_cast<int>(p);
}

void require_equal(bool stated, bool derived, check_item item, const std::string& what) {
  if (stated != derived) fail(item, what + " is " + (stated ? "true" : "false") + " in the file, " + (derived ? "true" : "false") + " when derived");
}
void require_equal(const std::string& stated, const std::string& derived, check_item item, const std::string& what) {
  if (stated != derived) fail(item, what + " is '" + stated + "' in the file, '" + derived + "' when derived");
}
void require_same(const json::value& stated, const json::value& derived, check_item item, const std::string& what) {
  if (stated.dump(-1) != derived.dump(-1)) fail(item, what + " differs from the one derived from the rechecked certificate");
  stated.mark_read();
}

// ---- one zero --------------------------------------------------------------------------------

// What the checker derives of one bracket, whatever the file says: the paper route's sign change
// (at the recorded precision, with the width), uniqueness, the map route's witness and the
// sixth-order test where they belong; exists and unique are then derived, never read.
struct zero_check {
  int l;
  witness wit;
  double width;
  bool higher_order;  // the certificate is one with the sixth-order test at its ends
};

std::optional<route_witness> check_map_witness(const zero_check& zc, const certified_root& cr, const json::value* m, bool expected, const std::string& name,
                                               int& items) {
  if (!expected) {
    if (m) fail(check_item::zero_existence, name + ": a map witness is recorded where none was computed");
    return std::nullopt;
  }
  if (!m) fail(check_item::zero_existence, name + ": the witness '" + witness_text(zc.wit) + "' needs the map route's sign change, which is not recorded");
  route_witness w;
  w.precision_bits = need_precision(*m, "precision_bits");
  if (w.precision_bits < 2 || w.precision_bits > 1 << 16 || mpfr_min_prec(cr.lo.get()) > w.precision_bits || mpfr_min_prec(cr.hi.get()) > w.precision_bits)
    fail(check_item::zero_precision, name + ": the map witness's precision cannot hold the exact ends");
  const route_witness again = map_witness(zc.l, cr.kind, cr.lo, cr.hi, w.precision_bits, w.precision_bits);
  require_equal(need_bool(*m, "sign_change"), again.sign_change, check_item::zero_existence, name + ": the map route's sign change");
  if (!again.at_lo || !again.at_hi || !recorded_contains(need(*m, "value_at_lo"), *again.at_lo) || !recorded_contains(need(*m, "value_at_hi"), *again.at_hi))
    fail(check_item::enclosure, name + ": a recorded map-route value does not contain the recomputed one");
  require_equal(need_string(*m, "note"), again.note, check_item::zero_existence, name + ": the map witness's note");
  ++items;
  return again;
}

std::optional<higher_order_result> check_higher_order(const certified_root& cr, const zero_check& zc, const json::value* h, bool expected,
                                                      const std::string& name, int& items) {
  if (!expected) {
    if (h) fail(check_item::verdict, name + ": a sixth-order test is recorded where none belongs");
    return std::nullopt;
  }
  if (!h) fail(check_item::verdict, name + ": the sixth-order test is missing");
  const higher_order_result again = higher_order_at_end(zc.l, cr.lo, cr.hi, cr.precision_bits);
  require_equal(need_string(*h, "verdict"), stability_text(again.verdict), check_item::verdict, name + ": the sixth-order verdict");
  require_equal(need_string(*h, "criterion"), again.criterion, check_item::verdict, name + ": the sixth-order criterion");
  if (need_integer(*h, "order") != again.order) fail(check_item::verdict, name + ": the sixth-order test's order differs");
  require_equal(need_string(*h, "beta1_sign"), std::string(beta1_sign_text(again)), check_item::verdict, name + ": sgn(beta1)");
  require_equal(need_string(*h, "note"), again.note, check_item::verdict, name + ": the sixth-order note");
  const json::value& v = need(*h, "value");
  if (v.is_null() != !again.value || (again.value && !recorded_contains(v, *again.value)))
    fail(check_item::enclosure, name + ": the recorded Delta6 does not contain the recomputed one");
  ++items;
  return again;
}

// The paper route at the recorded precision: the sign change at the exact ends (with the width, as
// the refinement requires), the values there, and uniqueness with the derivative over the bracket.
void check_paper_route(const zero_check& zc, certified_root& cr, const json::value& proof, const std::string& name, int& items) {
  std::optional<imp> g_lo, g_hi;
  bool sign_change = false;
  {
    precision_guard g(cr.precision_bits);
    const curve_root_function<imp> f{zc.l, cr.kind};
    const imp a = f.value(imp(cr.lo)), b = f.value(imp(cr.hi));
    sign_change = certainly_opposite(a, b) && width_at_most(cr.lo, cr.hi, zc.width);
    if (sign_change) g_lo = a, g_hi = b;
  }
  cr.paper_sign_change = sign_change;
  require_equal(need_bool(proof, "paper_sign_change"), sign_change, check_item::zero_existence, name + ": the paper route's sign change (width included)");
  require_enclosure(need(proof, "value_at_lo"), g_lo, check_item::enclosure, name + ": value_at_lo");
  require_enclosure(need(proof, "value_at_hi"), g_hi, check_item::enclosure, name + ": value_at_hi");
  ++items;
  std::optional<idouble> der;
  cr.unique = false;
  if (sign_change) {
    const idouble box(mpfr_get_d(cr.lo.get(), MPFR_RNDD), mpfr_get_d(cr.hi.get(), MPFR_RNDU));
    idouble d(0);
    cr.unique = prove_unique_zero(curve_root_function<idouble>{zc.l, cr.kind}, box, d);
    der = d;
  }
  require_enclosure(need(proof, "derivative"), der, check_item::zero_uniqueness, name + ": the derivative over the bracket");
  ++items;
}

}  // namespace

certified_root check_detail::check_zero(const zero_check_args& a, const json::value& z, json::value& bracket, int& items) {
  const zero_check zc{a.l, a.wit, a.width, a.higher_order};
  certified_root cr;
  cr.kind = function_of(need_string(z, "function"));
  const std::string name = std::string(curve_fn_name(cr.kind)) + " zero";
  if (cr.kind != curve_fn::delta) require_equal(need_string(z, "side"), curve_fn_name(cr.kind), check_item::format, name + ": side");
  const json::value& ex = need(z, "b_exact");
  cr.lo = exact_of(need_string(ex, "lo"), name + " b_exact.lo");
  cr.hi = exact_of(need_string(ex, "hi"), name + " b_exact.hi");
  if (!(cr.lo < cr.hi)) fail(check_item::zero_decimal, name + ": b_exact.lo is not below b_exact.hi");
  const json::value& dec = need(z, "b");
  const std::string dlo = need_string(dec, "lo"), dhi = need_string(dec, "hi");
  if (dlo != decimal_down(cr.lo, significant_digits(dlo)) || dhi != decimal_up(cr.hi, significant_digits(dhi)))
    fail(check_item::zero_decimal, name + " near " + dlo + ": the decimal ends are not the exact ends rounded outward");
  bracket = dec;
  ++items;
  const json::value& proof = need(z, "proof");
  cr.precision_bits = need_precision(proof, "precision_bits");
  if (cr.precision_bits < 2 || cr.precision_bits > 1 << 16 || mpfr_min_prec(cr.lo.get()) > cr.precision_bits || mpfr_min_prec(cr.hi.get()) > cr.precision_bits)
    fail(check_item::zero_precision, name + " near " + dlo + ": the exact ends are not representable at the recorded " + std::to_string(cr.precision_bits) + " bits");
  check_paper_route(zc, cr, proof, name, items);
  // the map route and the sixth-order test are computed by the search exactly where the paper route's refinement succeeded
  cr.map = check_map_witness(zc, cr, z.find("map_witness"), needs_map(zc.wit) && cr.paper_sign_change, name, items);
  cr.higher_order = check_higher_order(cr, zc, z.find("higher_order"), zc.higher_order && cr.paper_sign_change && cr.kind != curve_fn::delta, name, items);
  cr.exists = cr.paper_sign_change && (!cr.map || cr.map->sign_change);
  require_equal(need_bool(z, "exists"), cr.exists, check_item::zero_existence, name + " near " + dlo + ": exists");
  require_equal(need_bool(z, "unique"), cr.unique, check_item::zero_uniqueness, name + " near " + dlo + ": unique");
  return cr;
}

namespace {

// ---- boxes of a whole curve ------------------------------------------------------------------

struct box_record {
  mp_real lo, hi;
  int bits = 53;
  box_route route = box_route::paper;
  std::array<box_sign, 3> sign{};
};

box_record read_box(const json::value& b) {
  box_record r;
  const json::value& e = need(b, "b");
  r.lo = exact_of(need_string(e, "lo"), "box end");
  r.hi = exact_of(need_string(e, "hi"), "box end");
  const std::string arith = need_string(b, "arithmetic");
  if (arith == "53 bits") r.bits = 53;
  else if (arith == "128 bits") r.bits = 128;
  else if (arith == "256 bits") r.bits = 256;
  else fail(check_item::format, "box arithmetic '" + arith + "'");
  const std::string route = need_string(b, "route");
  if (route == box_route_text(box_route::paper)) r.route = box_route::paper;
  else if (route == box_route_text(box_route::map)) r.route = box_route::map;
  else fail(check_item::format, "box route '" + route + "' (paper or map)");
  const json::array& fns = need_array(b, "functions");
  if (fns.size() != 3) fail(check_item::format, "a box needs three functions");
  for (size_t k = 0; k < 3; ++k) {
    if (need_string(fns[k], "function") != curve_fn_formula(static_cast<curve_fn>(k))) fail(check_item::format, "box functions out of order");
    const json::value& s = need(fns[k], "sign");
    if (const auto i = s.as_integer(); i && (*i == 1 || *i == -1)) r.sign[k] = static_cast<box_sign>(*i);
    else if (s.as_string() && *s.as_string() == "one simple zero") r.sign[k] = box_sign::one_simple_zero;
    else fail(check_item::format, "box sign must be 1, -1 or \"one simple zero\"");
  }
  return r;
}

template <class I, class F>
bool box_gives(const F& f, const box_record& r) {
  const I B(interval_traits<I>::from_mpfr(r.lo.get(), MPFR_RNDN), interval_traits<I>::from_mpfr(r.hi.get(), MPFR_RNDN));
  for (int form = 0; form < f.forms(); ++form) {
    box_failure why = box_failure::none;
    int comp = -1;
    const auto p = decide_box(f, B, form, why, comp);
    if (p && p->sign == r.sign) return true;
  }
  return false;
}

// The box evaluated again by the route that decided it.
template <class I>
bool box_gives(int l, const box_record& r) {
  if (r.route == box_route::map) return box_gives<I>(map_curve_box_functions<I>{l}, r);
  return box_gives<I>(curve_box_functions<I>(l, 24), r);
}

// Where the boxes change route: map_boxes_from_exact, a double > 0 or "inf" (absent: the default, b = 20).
double read_map_boxes_from(const json::value& c) {
  const json::value* m = c.find("map_boxes_from_exact");
  if (!m) return map_boxes_from_default;
  const std::string t = need_string(c, "map_boxes_from_exact");
  if (t == "inf") return std::numeric_limits<double>::infinity();
  const mp_real x = exact_of(t, "map_boxes_from_exact");
  const double d = mpfr_get_d(x.get(), MPFR_RNDN);
  if (mpfr_cmp_d(x.get(), d) != 0 || !(d > 0) || d == map_boxes_from_default)
    fail(check_item::format, "map_boxes_from_exact must be a double > 0 other than the default 20 (which is written by leaving it out)");
  return d;
}

void check_box_signs(int l, const std::vector<box_record>& boxes, double map_from, const check_options& opts) {
  for (const auto& b : boxes) {  // the box evaluated must be exactly the recorded one
    if (mpfr_min_prec(b.lo.get()) > b.bits || mpfr_min_prec(b.hi.get()) > b.bits || !(b.lo < b.hi))
      fail(check_item::box, "a box end is not representable in the box's recorded arithmetic (" + std::to_string(b.bits) + " bits)");
    // the certificate says where the route changes (the claims' limits: at b = 20): no map-route box below
    // it, no paper-route box above it
    if (b.route == box_route::map && b.lo < mp_real(map_from))
      fail(check_item::box, "a box below b = " + decimal_down(mp_real(map_from), 3) + " decided by the map route, which the search uses above it only");
    if (b.route == box_route::paper && b.hi > mp_real(map_from))
      fail(check_item::box, "a box above b = " + decimal_down(mp_real(map_from), 3) + " decided by the paper route, which the search uses below it only");
  }
  std::vector<char> good(boxes.size(), 0);
  parallel_for(boxes.size(), opts.threads, [&](size_t i) {
    const box_record& b = boxes[i];
    try {
      if (b.bits == 53) good[i] = box_gives<idouble>(l, b);
      else { precision_guard g(b.bits); good[i] = box_gives<imp>(l, b); }
    } catch (const std::exception&) {
      good[i] = 0;
    }
  });
  for (size_t i = 0; i < boxes.size(); ++i)
    if (!good[i])
      fail(check_item::box, "the box [" + decimal_down(boxes[i].lo, 17) + ", " + decimal_up(boxes[i].hi, 17) + "] does not give its recorded signs in " +
                                std::to_string(boxes[i].bits) + " bits");
}

// The zeros are the boxes' simple zeros, one to one: each box that holds one simple zero of a
// function holds exactly one listed bracket of that function, and each listed bracket lies in exactly
// one such box.  So no zero can be left out of the list, nor one added to it.
void match_zeros_to_boxes(const std::vector<box_record>& boxes, const std::vector<certified_root>& roots) {
  std::vector<int> homes(roots.size(), 0);
  for (const auto& b : boxes)
    for (size_t k = 0; k < 3; ++k) {
      if (b.sign[k] != box_sign::one_simple_zero) continue;
      int inside = 0;
      for (size_t i = 0; i < roots.size(); ++i)
        if (static_cast<size_t>(roots[i].kind) == k && b.lo <= roots[i].lo && roots[i].hi <= b.hi) ++inside, ++homes[i];
      if (inside != 1)
        fail(check_item::structure, "the box [" + decimal_down(b.lo, 17) + ", " + decimal_up(b.hi, 17) + "] holds one simple zero of " +
                                        curve_fn_formula(static_cast<curve_fn>(k)) + ", and " + std::to_string(inside) + " listed brackets");
    }
  for (size_t i = 0; i < roots.size(); ++i)
    if (homes[i] != 1) fail(check_item::structure, "the bracket near " + decimal_down(roots[i].lo, 12) + " lies in no box holding one simple zero of its function");
}

// The counts of the decided boxes, from the list; the search's own work is provenance.
void check_box_counts(const json::value& bx, const std::vector<box_record>& boxes) {
  const long long by_map = std::count_if(boxes.begin(), boxes.end(), [](const box_record& b) { return b.route == box_route::map; });
  if (need_integer(bx, "decided") != static_cast<long long>(boxes.size()) || need_integer(bx, "decided_by_map_route") != by_map)
    fail(check_item::structure, "the counts of decided boxes differ from the list");
}

// Every decided box again, in its arithmetic; they and the undecided ones must tile the exact range;
// the counts are derived.
void check_boxes(int l, const json::value& c, certify_result& r, const check_options& opts, int& items) {
  const json::value& bx = need(c, "boxes");
  std::vector<box_record> boxes;
  for (const auto& b : need_array(bx, "list")) boxes.push_back(read_box(b));
  r.map_boxes_from = r.whole_curve ? read_map_boxes_from(c) : map_boxes_from_default;
  check_box_signs(l, boxes, r.map_boxes_from, opts);
  items += static_cast<int>(boxes.size());
  for (const auto& b : boxes) {
    decided_box d;
    d.b_lo = b.lo;
    d.b_hi = b.hi;
    r.decided.push_back(d);
  }
  for (const auto& u : need_array(c, "undecided")) {
    const json::value& e = need(u, "b_exact");
    undecided_box ub{exact_of(need_string(e, "lo"), "undecided box end"), exact_of(need_string(e, "hi"), "undecided box end"), "", "", ""};
    if (!decimal_bounds(need_string(u, "lo"), imp_box(ub.b_lo, ub.b_lo), true) || !decimal_bounds(need_string(u, "hi"), imp_box(ub.b_hi, ub.b_hi), false))
      fail(check_item::cover, "an undecided box's decimal ends do not enclose its exact ends");
    r.undecided.push_back(ub);
  }
  if (need_integer(c, "undecided_boxes") != static_cast<long long>(r.undecided.size())) fail(check_item::structure, "undecided_boxes differs from the list");
  r.boxes = static_cast<int>(boxes.size());
  if (!r.whole_curve) {
    if (!boxes.empty()) fail(check_item::structure, "boxes of a whole curve in a certificate of brackets only");
    check_box_counts(bx, boxes);
    return;
  }
  r.cover = cover_of(r);
  if (!r.cover.ok()) fail(check_item::cover, std::string("the boxes do not tile the range: ") + cover_status_text(r.cover.status) + " (box " + std::to_string(r.cover.index) + ")");
  require_equal(need_bool(c, "boxes_tile_range"), r.cover.ok(), check_item::cover, "boxes_tile_range");
  match_zeros_to_boxes(boxes, r.roots);
  check_box_counts(bx, boxes);
  ++items;
}

// The small-b tail: its Taylor form on (0, b1] computed again (from the exact value -2, whatever the
// file says); every stated part must be the recomputed one.
small_b_tail check_tail(int l, const json::value& t, const certify_result& r, int& items) {
  const mp_real b1 = exact_of(need_string(t, "b1_exact"), "small_b_tail.b1_exact");
  const double b1d = mpfr_get_d(b1.get(), MPFR_RNDN);
  if (!(r.range_lo_exact == mp_real(0.0)) || mpfr_cmp_d(b1.get(), b1d) != 0 || !(b1d > 0) || !(b1 <= r.range_hi_exact))
    fail(check_item::tail, "the tail (0, b1] does not start the range, or b1 is not a double inside it");
  const small_b_tail again = small_b_tail_on(l, b1d);
  require_equal(need_string(t, "status"), tail_status_text(again.status), check_item::tail, "the small-b tail's status");
  require_equal(need_string(t, "verdict"), again.certified() ? "stable" : "undecided", check_item::tail, "the small-b tail's verdict");
  require_equal(need_string(t, "note"), again.note, check_item::tail, "the small-b tail's note");
  require_same(need(t, "range"), json::object{{"lo", "0"}, {"hi", decimal_up(b1, 17)}}, check_item::tail, "the small-b tail's range");
  require_same(need(t, "leading"), json::object{{"delta_scaled", again.leading_delta}, {"d_scaled", 0}, {"e_scaled", 0}}, check_item::tail, "the tail's leading values");
  for (const auto& [key, words] : tail_words()) require_same(need(t, key), words, check_item::tail, "the tail's " + key);
  const std::pair<const char*, const idouble*> parts[] = {{"delta_scaled", &again.at_zero_delta}, {"d_scaled", &again.at_zero_d}, {"e_scaled", &again.at_zero_e}};
  const std::pair<const char*, const idouble*> slopes[] = {{"delta_scaled", &again.slope_delta}, {"d_scaled", &again.slope_d}, {"e_scaled", &again.slope_e}};
  for (const auto& [k, x] : parts)
    if (!recorded_contains(need(need(t, "at_zero"), k), *x)) fail(check_item::tail, std::string("the tail's at_zero.") + k + " does not contain the recomputed one");
  for (const auto& [k, x] : slopes)
    if (!recorded_contains(need(need(t, "slope_over_box"), k), *x)) fail(check_item::tail, std::string("the tail's slope_over_box.") + k + " does not contain the recomputed one");
  if (!recorded_contains(need(t, "margin"), again.margin)) fail(check_item::tail, "the tail's margin does not contain the recomputed one");
  ++items;
  return again;
}

// The large-b tail: decided again from (l, b_from) and the pieces the file lists (their ends exact doubles that
// must tile [0, eps_max]; the bisection that found them is not rerun); every computed part must be the recomputed one.
large_b_tail check_large_tail(int l, const json::value& t, const certify_result& r, int& items) {
  const mp_real from = exact_of(need_string(t, "b_from_exact"), "large_b_tail.b_from_exact");
  const double fd = mpfr_get_d(from.get(), MPFR_RNDN);
  if (mpfr_cmp_d(from.get(), fd) != 0 || !(fd > 0) || !(r.range_lo_exact <= from))
    fail(check_item::large_tail, "the large-b tail [b_from, inf) does not lie in the range, or b_from is not a double");
  // the pieces' ends as the file lists them (the search's bisection is not rerun); each piece decided again
  large_b_tail again;
  again.region = l;
  again.b_from = fd;
  for (const auto& p : need_array(t, "pieces")) {
    const json::value& e = need(p, "eps_exact");
    const auto end = [&](const char* k) {
      const mp_real x = exact_of(need_string(e, k), std::string("large_b_tail.pieces[].eps_exact.") + k);
      const double d = mpfr_get_d(x.get(), MPFR_RNDN);
      if (mpfr_cmp_d(x.get(), d) != 0) fail(check_item::large_tail, "a piece's end is not a double");
      return d;
    };
    large_tail_piece piece;
    piece.eps_lo = end("lo");
    piece.eps_hi = end("hi");
    again.pieces.push_back(piece);
  }
  decide_large_tail(again);
  const std::string from_text = decimal_down(from, 17);
  require_same(need(t, "range"), json::object{{"lo", from_text}, {"hi", "inf"}}, check_item::large_tail, "the large-b tail's range");
  require_same(need(t, "b_from"), json::value(from_text), check_item::large_tail, "the large-b tail's b_from");
  for (const auto& [key, words] : large_tail_words()) require_same(need(t, key), words, check_item::large_tail, "the large-b tail's " + key);
  for (const auto& [key, value] : large_tail_computed_json(again)) require_same(need(t, key), value, check_item::large_tail, "the large-b tail's " + key);
  ++items;
  return again;
}

void check_range(int l, const json::value& c, certify_result& r, int& items) {
  const json::value& range = need(c, "range");
  if (!r.whole_curve) {  // a certificate of brackets only checks no range
    if (!range.is_null()) fail(check_item::range, "a range in a certificate of brackets only");
    return;
  }
  r.range_lo = need_string(range, "lo");
  r.range_hi = need_string(range, "hi");
  const bool to_infinity = r.range_hi == "inf";
  const json::value& ex = need(c, "range_exact");
  r.range_lo_exact = exact_of(need_string(ex, "lo"), "range_exact.lo");
  if (to_infinity) {
    require_equal(need_string(ex, "hi"), std::string("inf"), check_item::range, "range_exact.hi of a range to infinity");
    r.range_hi_exact = mp_real(std::numeric_limits<double>::infinity());
  } else {
    r.range_hi_exact = exact_of(need_string(ex, "hi"), "range_exact.hi");
  }
  // the decimal range as certify takes it (plain decimals, LO = 0 or > 0, LO < HI or HI = inf), and the exact
  // range the one certify encloses it by: its ends rounded outward to doubles
  try {
    parse_b_range(r.range_lo, r.range_hi, "range", 1e300, true, true);
  } catch (const std::exception& e) {
    fail(check_item::format, e.what());
  }
  const idouble lo = parse_interval<idouble>(r.range_lo);
  const bool exact_lo = r.range_lo_exact == mp_real(lo.lower());
  const bool exact_hi = to_infinity || r.range_hi_exact == mp_real(parse_interval<idouble>(r.range_hi).upper());
  if (!(exact_lo && exact_hi && r.range_lo_exact < r.range_hi_exact))
    fail(check_item::range, "the exact range is not the decimal range [" + r.range_lo + ", " + r.range_hi + "] rounded outward to doubles");
  ++items;
  const bool tail_expected = r.range_lo_exact == mp_real(0.0);
  const json::value* t = c.find("small_b_tail");
  if (tail_expected != (t != nullptr)) fail(check_item::tail, "a range from 0 needs the small-b tail, and only such a range has one");
  if (t) r.tail = check_tail(l, *t, r, items);
  const json::value* u = c.find("large_b_tail");
  if (to_infinity != (u != nullptr)) fail(check_item::large_tail, "a range to infinity needs the large-b tail, and only such a range has one");
  if (u) r.large_tail = check_large_tail(l, *u, r, items);
  r.at_range_lo = motion_at_range_lo(r);
  r.at_range_hi = motion_at_range_hi(r);
  require_equal(need_string(c, "state_at_range_lo"), range_end_state_text(r.at_range_lo), check_item::range_state, "the motion at the range's start");
  require_equal(need_string(c, "state_at_range_hi"), range_end_state_text(r.at_range_hi), check_item::range_state, "the motion at the range's end");
  ++items;
}

// The recorded sections against those read off the zeros again, their ends the zeros' brackets.
void check_sections(const json::value& c, const certify_result& r, const std::vector<json::value>& brackets, int& items) {
  const json::array& rec = need_array(c, "sections");
  if (rec.size() != r.sections.size()) fail(check_item::structure, "the zeros give " + std::to_string(r.sections.size()) + " sections, the certificate " + std::to_string(rec.size()));
  for (size_t i = 0; i < rec.size(); ++i) {
    const auto end = [&](const std::optional<size_t>& k) { return k ? brackets[*k] : json::value(nullptr); };
    require_same(need(rec[i], "left"), end(r.sections[i].left), check_item::structure, "section " + std::to_string(i) + "'s left end");
    require_same(need(rec[i], "right"), end(r.sections[i].right), check_item::structure, "section " + std::to_string(i) + "'s right end");
    require_equal(need_bool(rec[i], "cut_by_range_start"), !r.sections[i].left, check_item::structure, "section " + std::to_string(i) + "'s cut_by_range_start");
    require_equal(need_bool(rec[i], "cut_by_range_end"), !r.sections[i].right, check_item::structure, "section " + std::to_string(i) + "'s cut_by_range_end");
  }
  require_equal(need_bool(c, "whole_curve_certified"), r.whole_curve_certified, check_item::structure, "whole_curve_certified");
  const json::value* note = c.find("structure_note");
  const std::string derived_note = structure_note(r);
  if ((note != nullptr) != !derived_note.empty() || (note && need_string(c, "structure_note") != derived_note))
    fail(check_item::structure, "structure_note differs from the pairing of the zeros");
  auto [flagged, decided] = point_decisions_json(r.roots, brackets);
  require_same(need(c, "flagged_points"), flagged, check_item::structure, "flagged_points");
  require_same(need(c, "decided_points"), decided, check_item::verdict, "decided_points");
  ++items;
}

json::value opt_json(const std::optional<bool>& b) { return b ? json::value(*b) : json::value(nullptr); }
json::value opt_json(const std::optional<std::string>& s) { return s ? json::value(*s) : json::value(nullptr); }

// The published comparisons: the list is derived from the published values (never from the
// certificate), each comparison recomputed from the exact brackets, and each endpoint's own fields.
void check_published(const json::value& c, const std::vector<published_endpoint>& published, certify_result& r, int& items) {
  for (const auto& p : published)
    if (p.region == r.region) r.published.push_back(compare_published(p, r));
  const json::array& rec = need_array(c, "published_checks");
  if (rec.size() != r.published.size())
    fail(check_item::published, std::to_string(r.published.size()) + " published values of region " + std::to_string(r.region) + ", the certificate compares " +
                                    std::to_string(rec.size()));
  for (size_t i = 0; i < rec.size(); ++i) {
    const published_check& pc = r.published[i];
    json::value end = nullptr;
    if (pc.root) end = json::object{{"lo", exact_hex(r.roots[*pc.root].lo)}, {"hi", exact_hex(r.roots[*pc.root].hi)}};
    require_same(rec[i], json::object{{"printed", pc.pub.printed}, {"side", curve_fn_name(pc.pub.side)}, {"source", pc.pub.source}, {"endpoint_b_exact", end},
                                      {"correctly_rounded", opt_json(pc.correctly_rounded)}, {"published_correctly_rounded", opt_json(pc.published_correctly_rounded)},
                                      {"published_inside_section", opt_json(pc.inside_section)}},
                 check_item::published, "the comparison with the published " + pc.pub.printed);
    ++items;
  }
}

// Each endpoint's own published fields: those of the last comparison whose end it is (as written).
void check_endpoint_published(const json::value& z, const certify_result& r, size_t i) {
  const published_check* pc = nullptr;
  for (const auto& p : r.published)
    if (p.root && *p.root == i) pc = &p;
  const auto same = [&](const char* key, const json::value& v) { require_same(need(z, key), v, check_item::published, std::string("an endpoint's ") + key); };
  same("published", pc ? json::value(pc->pub.printed) : json::value(nullptr));
  same("published_source", pc ? json::value(pc->pub.source) : json::value(nullptr));
  same("published_inside_section", pc ? opt_json(pc->inside_section) : json::value(nullptr));
  same("published_correctly_rounded", pc ? opt_json(pc->published_correctly_rounded) : json::value(nullptr));
  same("correctly_rounded", pc ? opt_json(pc->correctly_rounded) : json::value(nullptr));
  const json::value* d = z.find("published_minus_certified");
  if ((d != nullptr) != (pc != nullptr)) fail(check_item::published, "published_minus_certified where no comparison belongs, or missing");
  if (d) require_same(*d, json::object{{"lo", pc->distance_lo}, {"hi", pc->distance_hi}}, check_item::published, "published_minus_certified");
}

// width, tolerance.met and the method, derived; the ladder's parameters are the search's.
void check_settings(const json::value& c, certify_result& r) {
  r.width = mpfr_get_d(exact_of(need_string(c, "width_exact"), "width_exact").get(), MPFR_RNDN);
  const auto w = need(c, "width").as_number();
  if (!w || *w != r.width) fail(check_item::format, "width differs from width_exact");
  require_same(need(need(c, "tolerance"), "width"), json::value(r.width), check_item::format, "tolerance.width");
  require_same(need(c, "method"), certify_method_json(), check_item::format, "the method");
}

// What is carried unchecked: the certificate's list must be the canonical one, and only it is taken.
void take_provenance(const json::value& c) {
  json::array canonical;
  for (const auto& p : certify_provenance_paths()) canonical.push_back(p);
  require_same(need(c, "unchecked_provenance"), canonical, check_item::format, "unchecked_provenance");
  for (const auto& p : certify_provenance_paths()) provenance_path(c, p);
}

}  // namespace

certify_result check_detail::check_certify(const json::value& c, const certify_expectation& e, const check_options& opts, int& items) {
  certify_result r;
  const long long l = need_integer(c, "region");
  if (l < 1 || l > max_region || need_integer(c, "n") != 2 * l - 1) fail(check_item::region, "region " + std::to_string(l) + " with n " + std::to_string(need_integer(c, "n")));
  r.region = static_cast<int>(l);
  r.n = static_cast<int>(2 * l - 1);
  ++items;
  r.whole_curve = need_bool(c, "whole_curve_checked");
  const auto w = witness_of(need_string(c, "witness"));
  if (!w) fail(check_item::format, "unknown witness '" + need_string(c, "witness") + "'");
  r.witnesses = *w;
  take_provenance(c);
  check_settings(c, r);
  // with the sixth-order test at the ends: as the claim asks, or (a certificate on its own) as recorded on any end
  bool higher = e.higher_order.value_or(false);
  if (!e.higher_order)
    for (const auto& z : need_array(c, "endpoints")) higher = higher || z.has("higher_order");
  const zero_check_args za{r.region, r.witnesses, r.width, higher};
  struct listed { certified_root root; json::value bracket; const json::value* z; };
  std::vector<listed> zeros;
  for (const char* key : {"endpoints", "delta_zero"})
    for (const auto& z : need_array(c, key)) {
      listed x{{}, {}, &z};
      x.root = check_zero(za, z, x.bracket, items);
      if ((x.root.kind == curve_fn::delta) != (std::string(key) == "delta_zero")) fail(check_item::format, std::string("a zero of the wrong function in ") + key);
      zeros.push_back(std::move(x));
    }
  if (!r.whole_curve && !need_array(c, "delta_zero").empty())
    fail(check_item::structure, "zeros of delta in a certificate of brackets only (only a whole curve's boxes locate a crossing)");
  std::stable_sort(zeros.begin(), zeros.end(), [](const listed& x, const listed& y) { return x.root.lo < y.root.lo; });
  std::vector<json::value> brackets;
  for (auto& x : zeros) r.roots.push_back(x.root), brackets.push_back(x.bracket);
  check_range(r.region, c, r, items);
  check_boxes(r.region, c, r, opts, items);
  settle_structure(r, r.whole_curve);
  check_sections(c, r, brackets, items);
  check_published(c, e.published, r, items);
  const bool met = std::all_of(r.roots.begin(), r.roots.end(), [](const certified_root& x) { return x.exists && x.unique; });
  require_equal(need_bool(need(c, "tolerance"), "met"), met, check_item::structure, "tolerance.met");
  for (size_t i = 0; i < zeros.size(); ++i)
    if (zeros[i].root.kind != curve_fn::delta) check_endpoint_published(*zeros[i].z, r, i);
  return r;
}

}  // namespace diskcert
