// The structure of a certificate of one resonance curve, shared by the search (certify.cpp) and the
// checker (check/checker.cpp): rounding to printed digits, the published values file, the cover of
// the range, the motion at a point, the sections read off the zeros, the published comparisons.
#include <algorithm>
#include <limits>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "verify/curve_certificate.hpp"
#include "interval/decimal.hpp"

namespace diskcert {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) { out.push_back(cur); cur.clear(); }
    else cur += c;
  }
  out.push_back(cur);
  return out;
}

// Exact comparison of a decimal string with an MPFR number: sign of (decimal - x).
int compare_decimal(const std::string& dec, const mp_real& x) {
  precision_guard g(std::max<mpfr_prec_t>(x.precision(), 64) + 64);
  const imp d = parse_interval<imp>(dec);  // an enclosure of the decimal
  if (mpfr_cmp(d.lower().get(), x.get()) > 0) return 1;
  if (mpfr_cmp(d.upper().get(), x.get()) < 0) return -1;
  return 0;  // undecided at this precision (the decimal equals x to ~precision bits)
}

}  // namespace

// Is hi - lo <= W, for the decimal W the user gave (enclosed by the double w within half an ulp)?
// Decided exactly: the width rounded up against the double below w, which is certainly <= W.
bool width_at_most(const mp_real& lo, const mp_real& hi, double w) {
  mpfr_scratch d(64);
  mpfr_sub(d.v, hi.get(), lo.get(), MPFR_RNDU);
  return mpfr_cmp_d(d.v, std::nextafter(w, 0.0)) <= 0;
}


imp imp_box(const mp_real& lo, const mp_real& hi) {
  return imp(interval_traits<imp>::from_mpfr(lo.get(), MPFR_RNDD), interval_traits<imp>::from_mpfr(hi.get(), MPFR_RNDU));
}

bool is_printed_value(const std::string& t) {
  size_t i = 0;
  while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
  if (i == 0 || (i > 1 && t[0] == '0')) return false;  // digits before the point, no leading zero
  if (i == t.size()) return true;
  if (t[i] != '.' || i + 1 == t.size()) return false;
  for (size_t k = i + 1; k < t.size(); ++k)
    if (t[k] < '0' || t[k] > '9') return false;
  return true;
}

int decimals_of(const std::string& printed) {
  const auto dot = printed.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
}

std::string decimal_down(const mp_real& x, int digits) { return format_mpfr(x.get(), digits, MPFR_RNDD); }
std::string decimal_up(const mp_real& x, int digits) { return format_mpfr(x.get(), digits, MPFR_RNDU); }

std::string exact_hex(const mp_real& x) {
  std::vector<char> buf(static_cast<size_t>(x.precision()) / 4 + 64);
  mpfr_snprintf(buf.data(), buf.size(), "%Ra", x.get());
  return buf.data();
}

std::optional<std::string> round_decimals(const mp_real& lo, const mp_real& hi, int decimals) {
  if (decimals < 0 || decimals > 100000) throw std::invalid_argument("round_decimals: between 0 and 100000 decimals");
  // 10^d = 2^d 5^d and 5^d has at most ceil(d log2 5) + 1 bits: at this precision 10^d and the
  // products x 10^d (x of at most P bits) are exact, for any number of decimals
  const mpfr_prec_t p = std::max(lo.precision(), hi.precision()) + static_cast<mpfr_prec_t>(std::ceil(decimals * 2.3219280948873623)) + 8;
  mpfr_scratch a(p), b(p), s(p);
  if (mpfr_ui_pow_ui(s.v, 10, static_cast<unsigned long>(decimals), MPFR_RNDN) != 0 || mpfr_mul(a.v, lo.get(), s.v, MPFR_RNDN) != 0 ||
      mpfr_mul(b.v, hi.get(), s.v, MPFR_RNDN) != 0)
    throw std::logic_error("round_decimals: a product was not exact");  // the ternary value says exact = 0
  mpfr_rint(a.v, a.v, MPFR_RNDN);
  mpfr_rint(b.v, b.v, MPFR_RNDN);
  if (!mpfr_equal_p(a.v, b.v)) return std::nullopt;
  // print the integer a / 10^decimals in fixed notation
  char* str = nullptr;
  mpfr_asprintf(&str, "%.0Rf", a.v);
  std::string digits(str);
  mpfr_free_str(str);
  std::string sign;
  if (!digits.empty() && digits[0] == '-') { sign = "-"; digits.erase(0, 1); }
  if (decimals == 0) return sign + digits;
  while (static_cast<int>(digits.size()) <= decimals) digits.insert(0, "0");
  return sign + digits.substr(0, digits.size() - decimals) + "." + digits.substr(digits.size() - decimals);
}

std::string default_published_path() { return std::string(DISKCERT_SOURCE_DIR) + "/data/published_sections.csv"; }

std::vector<published_endpoint> read_published(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("cannot read published values file " + path);
  std::vector<published_endpoint> out;
  std::string line;
  int no = 0;
  bool header = true;
  while (std::getline(f, line)) {
    ++no;
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    const auto cols = split_csv(line);
    const auto bad = [&](const std::string& why) { return std::invalid_argument(path + ":" + std::to_string(no) + ": " + why); };
    if (cols.size() != 4) throw bad("expected region,side,printed,source");
    published_endpoint p;
    try { p.region = std::stoi(cols[0]); } catch (...) { throw bad("region is not an integer"); }
    p.printed = cols[2];
    p.source = cols[3];
    if (p.region < 1) throw bad("region must be >= 1");
    const std::optional<curve_fn> side = curve_side_of(cols[1]);
    if (!side) throw bad("side must be left or right");
    p.side = *side;
    if (!is_printed_value(p.printed)) throw bad("printed value is not a plain decimal as printed (digits, one point, digits: no sign, exponent or leading zero)");
    out.push_back(p);
  }
  return out;
}

cover_check cover_of(const certify_result& res) {
  std::vector<std::pair<mp_real, mp_real>> all;
  for (const auto& d : res.decided) all.push_back({d.b_lo, d.b_hi});
  for (const auto& u : res.undecided) all.push_back({u.b_lo, u.b_hi});
  if (res.tail) all.push_back({mp_real(0.0), mp_real(res.tail->b1)});
  if (res.large_tail) all.push_back({mp_real(res.large_tail->b_from), mp_real(std::numeric_limits<double>::infinity())});
  std::stable_sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return check_cover(all, res.range_lo_exact, res.range_hi_exact);
}

template <class I>
range_end_state end_state_of(const I& left, const I& right) {
  if (certain_sign(left) > 0 && certain_sign(right) < 0) return range_end_state::unstable;  // -rho < delta < rho
  if (certain_sign(left) < 0 || certain_sign(right) > 0) return range_end_state::stable;     // |delta| > rho
  return range_end_state::undecided;
}
template range_end_state end_state_of<idouble>(const idouble&, const idouble&);
template range_end_state end_state_of<imp>(const imp&, const imp&);

range_end_state motion_at(int l, const mp_real& b) {
  const auto judge = [](const auto& v) { return end_state_of(v.g[0], v.g[1]); };
  try {
    const double bd = mpfr_get_d(b.get(), MPFR_RNDN);
    if (mpfr_cmp_d(b.get(), bd) == 0) {  // b is a double: try double intervals first
      const range_end_state s = judge(curve_point(l, idouble(bd)));
      if (s != range_end_state::undecided) return s;
    }
  } catch (const std::exception&) {
  }
  try {
    precision_guard g(std::max<mpfr_prec_t>(128, b.precision()));
    return judge(curve_point(l, imp(b)));
  } catch (const std::exception&) {
    return range_end_state::undecided;
  }
}

range_end_state motion_at_range_lo(const certify_result& res) {
  if (res.tail) return res.tail->certified() ? range_end_state::stable : range_end_state::undecided;
  return motion_at(res.region, res.range_lo_exact);
}

range_end_state motion_at_range_hi(const certify_result& res) {
  if (res.large_tail) return res.large_tail->certified() ? range_end_state::stable : range_end_state::undecided;
  return motion_at(res.region, res.range_hi_exact);
}

structure_status pair_sections(certify_result& res, bool whole_curve) {
  structure_status note = structure_status::fits;
  bool inside = whole_curve && res.at_range_lo == range_end_state::unstable;
  std::optional<size_t> open;
  for (size_t i = 0; i < res.roots.size(); ++i) {
    const auto& r = res.roots[i];
    if (!(r.exists && r.unique)) {  // not a proved zero: it ends nothing, and a whole curve is then not decided
      if (whole_curve) note = structure_status::unproved_zero;
      continue;
    }
    if (r.kind == curve_fn::left) {
      if (inside && whole_curve) note = structure_status::two_left_ends;
      inside = true;
      open = i;
    } else if (r.kind == curve_fn::right) {
      if (inside) res.sections.push_back({open, i});
      else if (whole_curve) note = structure_status::right_without_left;
      inside = false;
      open.reset();
    }
  }
  if (whole_curve) {
    if (inside) res.sections.push_back({open, std::nullopt});
    if (note != structure_status::fits) return note;
    if (res.at_range_lo == range_end_state::undecided || res.at_range_hi == range_end_state::undecided)
      note = structure_status::range_end_undecided;
    else if (inside != (res.at_range_hi == range_end_state::unstable))
      note = structure_status::zeros_do_not_lead;
  } else if (open) {  // endpoints-only mode with a single left end: pair as printed
    for (size_t i = 0; i < res.roots.size(); ++i)
      if (res.roots[i].kind == curve_fn::right && res.roots[i].exists && res.roots[i].unique && res.roots[i].lo > res.roots[*open].hi) {
        res.sections.push_back({open, i});
        break;
      }
  }
  return note;
}

void settle_structure(certify_result& res, bool whole_curve) {
  res.structure = pair_sections(res, whole_curve);
  if (!whole_curve) return;
  if (!res.cover.ok()) res.structure = structure_status::boxes_do_not_tile;
  res.whole_curve_certified = res.undecided.empty() && res.cover.ok() && res.structure == structure_status::fits;
}

std::string structure_note(const certify_result& res) {
  switch (res.structure) {
    case structure_status::fits: return "";
    case structure_status::unproved_zero: return "a zero whose existence or uniqueness is not proved";
    case structure_status::two_left_ends: return "two left ends without a right end between them";
    case structure_status::right_without_left: return "a right end without a left end before it";
    case structure_status::range_end_undecided: return "the state at an end of the range is not decided (an end of the range at or too near a zero)";
    case structure_status::zeros_do_not_lead: return "the zeros do not lead from the state at the range's lower end to the state at its upper end";
    case structure_status::boxes_do_not_tile:
      return std::string("the boxes do not tile the range: ") + cover_status_text(res.cover.status) + " at box " + std::to_string(res.cover.index);
  }
  return "";
}

published_check compare_published(const published_endpoint& p, const certify_result& res) {
  published_check pc;
  pc.pub = p;
  // the certified root of the same side nearest to the printed value (exactly: |root - printed|)
  precision_guard g0(256);
  const imp pv = parse_interval<imp>(p.printed);
  std::optional<imp> best;
  for (size_t i = 0; i < res.roots.size(); ++i) {
    if (res.roots[i].kind != p.side || !res.roots[i].exists || !res.roots[i].unique) continue;
    const imp dist = abs(imp(res.roots[i].lo) - pv);
    if (!best || dist.upper() < best->lower()) { best = dist; pc.root = i; }
  }
  if (!pc.root) return pc;
  const auto& r = res.roots[*pc.root];
  pc.correctly_rounded = round_decimals(r.lo, r.hi, decimals_of(p.printed));
  if (pc.correctly_rounded) pc.published_correctly_rounded = (*pc.correctly_rounded == p.printed);
  // distance printed - root, outward
  // at a precision fixed by the exact ends alone, so that the checker's recomputation is the same
  precision_guard g(std::max<mpfr_prec_t>({mpfr_min_prec(r.lo.get()), mpfr_min_prec(r.hi.get()), 64}) + 64);
  const imp d = parse_interval<imp>(p.printed) - imp_box(r.lo, r.hi);
  pc.distance_lo = format_lower(d, 20);
  pc.distance_hi = format_upper(d, 20);
  for (const auto& sec : res.sections) {
    if (sec.cut() || (*sec.left != *pc.root && *sec.right != *pc.root)) continue;
    const int above_left = compare_decimal(p.printed, res.roots[*sec.left].hi);
    const int below_right = -compare_decimal(p.printed, res.roots[*sec.right].lo);
    if (above_left == 0 || below_right == 0) break;  // undecided
    pc.inside_section = (above_left > 0 && below_right > 0);
  }
  return pc;
}

cover_check check_cover(const std::vector<std::pair<mp_real, mp_real>>& boxes, const mp_real& lo, const mp_real& hi) {
  if (boxes.empty()) return {cover_status::empty, 0};
  if (boxes.front().first != lo) return {cover_status::starts_off, 0};
  for (size_t i = 0; i < boxes.size(); ++i) {
    if (!(boxes[i].first < boxes[i].second)) return {cover_status::empty_box, i};
    if (i + 1 < boxes.size() && boxes[i].second != boxes[i + 1].first) return {cover_status::gap_or_overlap, i};
  }
  if (boxes.back().second != hi) return {cover_status::ends_off, boxes.size() - 1};
  return {cover_status::tiles, 0};
}

const char* cover_status_text(cover_status s) {
  switch (s) {
    case cover_status::tiles: return "the boxes tile the range";
    case cover_status::empty: return "no boxes";
    case cover_status::starts_off: return "the first box does not start at the range's lower end";
    case cover_status::gap_or_overlap: return "a gap or an overlap between consecutive boxes";
    case cover_status::empty_box: return "a box whose lower end is not below its upper end";
    case cover_status::ends_off: return "the last box does not end at the range's upper end";
  }
  return "";
}

const char* range_end_state_text(range_end_state s) {
  switch (s) {
    case range_end_state::stable: return "stable (|delta| > rho certified)";
    case range_end_state::unstable: return "unstable (|delta| < rho certified)";
    case range_end_state::undecided: return "undecided";
  }
  return "";
}

}  // namespace diskcert
