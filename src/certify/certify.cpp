#include "certify/certify.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "certify/branch_and_bound.hpp"
#include "certify/root_refine.hpp"
#include "util/parallel.hpp"
#include "interval/decimal.hpp"

namespace diskcert {

namespace {

using clock_type = std::chrono::steady_clock;
double since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

struct scratch {
  explicit scratch(mpfr_prec_t p) { mpfr_init2(v, p); }
  ~scratch() { mpfr_clear(v); }
  mpfr_t v;
};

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

template <class I>
mp_real to_mp(const typename interval_traits<I>::endpoint& e) {
  scratch t(interval_traits<I>::precision());
  interval_traits<I>::to_mpfr(t.v, e);
  auto r = mp_real::with_precision(mpfr_get_prec(t.v));
  mpfr_set(r.get(), t.v, MPFR_RNDN);  // exact
  return r;
}

// A root box from branch and bound (exact ends, as mp_real).
struct root_box {
  curve_fn kind;
  mp_real lo, hi;
};

template <class I>
void collect(const std::vector<bnb_box<I>>& boxes, std::vector<root_box>& roots, std::vector<undecided_box>& undecided,
             std::vector<std::pair<mp_real, mp_real>>* retry, std::vector<decided_box>* decided = nullptr) {
  for (const auto& b : boxes) {
    if (b.decided && decided) {
      decided_box d;
      d.lo = exact_hex(to_mp<I>(b.B.lower()));
      d.hi = exact_hex(to_mp<I>(b.B.upper()));
      d.arithmetic = std::to_string(interval_traits<I>::precision()) + " bits";
      d.sign = b.verdict.sign;
      d.value_lo = b.verdict.value_lo;
      d.value_hi = b.verdict.value_hi;
      d.derivative_lo = b.verdict.derivative_lo;
      d.derivative_hi = b.verdict.derivative_hi;
      decided->push_back(d);
    }
    if (!b.decided) {
      if (retry) retry->push_back({to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper())});
      else undecided.push_back({format_lower(b.B, 20), format_upper(b.B, 20), b.note});
      continue;
    }
    for (int k = 0; k < 3; ++k)
      if (b.verdict.sign[k] == 0) roots.push_back({static_cast<curve_fn>(k), to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper())});
  }
}

// Is hi - lo <= W, for the decimal W the user gave (enclosed by the double w within half an ulp)?
// Decided exactly: the width rounded up against the double below w, which is certainly <= W.
bool width_at_most(const mp_real& lo, const mp_real& hi, double w) {
  mpfr_t d;
  mpfr_init2(d, 64);
  mpfr_sub(d, hi.get(), lo.get(), MPFR_RNDU);
  const bool ok = mpfr_cmp_d(d, std::nextafter(w, 0.0)) <= 0;
  mpfr_clear(d);
  return ok;
}

imp imp_box(const mp_real& lo, const mp_real& hi) {
  return imp(interval_traits<imp>::from_mpfr(lo.get(), MPFR_RNDD), interval_traits<imp>::from_mpfr(hi.get(), MPFR_RNDU));
}

}  // namespace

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
  const mpfr_prec_t p = std::max(lo.precision(), hi.precision()) + 64;
  scratch a(p), b(p), s(p);
  mpfr_ui_pow_ui(s.v, 10, static_cast<unsigned long>(decimals), MPFR_RNDN);  // exact
  mpfr_mul(a.v, lo.get(), s.v, MPFR_RNDN);  // exact at p bits
  mpfr_mul(b.v, hi.get(), s.v, MPFR_RNDN);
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
    p.side = cols[1];
    p.printed = cols[2];
    p.source = cols[3];
    if (p.region < 1) throw bad("region must be >= 1");
    if (p.side != "left" && p.side != "right") throw bad("side must be left or right");
    if (!is_decimal_literal(p.printed)) throw bad("printed value is not a decimal");
    out.push_back(p);
  }
  return out;
}

certify_result certify_region(const certify_options& opts) {
  const auto t_all = clock_type::now();
  certify_result res;
  res.region = opts.region;
  res.n = 2 * opts.region - 1;
  res.range_lo = opts.range_lo;
  res.range_hi = opts.range_hi;
  res.whole_curve = opts.whole_curve;
  res.width = opts.width;
  const int l = opts.region;
  const auto say = [&](const std::string& s) { if (opts.progress) opts.progress(s); };
  std::vector<published_endpoint> pubs;
  for (const auto& p : opts.published)
    if (p.region == l) pubs.push_back(p);

  std::vector<root_box> boxes;
  if (opts.whole_curve) {
    auto t0 = clock_type::now();
    const idouble range = parse_interval<idouble>("[" + opts.range_lo + "," + opts.range_hi + "]");
    if (!(range.lower() > 0)) throw std::invalid_argument("the range of b must be > 0");
    bnb_options bo;
    bnb_counters cnt;
    say("region " + std::to_string(l) + ": branch and bound on [" + opts.range_lo + ", " + opts.range_hi + "] in double intervals");
    constexpr int chunks = 16;
    std::vector<idouble> parts;
    for (int j = 0; j < chunks; ++j) {
      const idouble w = idouble(range.upper()) - idouble(range.lower());
      // chunk ends: exactly representable, the first and last equal to the range's ends
      const double a = j == 0 ? range.lower() : boost::numeric::median(idouble(range.lower()) + w * idouble(j) / idouble(chunks));
      const double b = j == chunks - 1 ? range.upper() : boost::numeric::median(idouble(range.lower()) + w * idouble(j + 1) / idouble(chunks));
      parts.push_back(idouble(a, b));
    }
    for (int j = 1; j < chunks; ++j) parts[j] = idouble(parts[j - 1].upper(), parts[j].upper());
    std::vector<std::vector<bnb_box<idouble>>> chunk_boxes(chunks);
    std::vector<bnb_counters> chunk_cnt(chunks);
    std::atomic<int> chunks_done{0};
    parallel_for(chunks, opts.threads, [&](size_t j) {
      chunk_boxes[j] = branch_and_bound<idouble>(l, parts[j], bo, chunk_cnt[j]);
      say("  chunk " + std::to_string(++chunks_done) + "/" + std::to_string(chunks) + " of the range done");
    });
    std::vector<std::pair<mp_real, mp_real>> retry;
    for (int j = 0; j < chunks; ++j) {
      collect(chunk_boxes[j], boxes, res.undecided, &retry, &res.decided);
      cnt.decided += chunk_cnt[j].decided;
      cnt.evaluated += chunk_cnt[j].evaluated;
    }
    res.boxes = cnt.decided;
    res.boxes_evaluated = cnt.evaluated;
    res.timings.push_back({"branch and bound (double intervals)", since(t0)});
    for (int bits : {128, 256}) {
      if (retry.empty()) break;
      t0 = clock_type::now();
      precision_guard g(bits);
      std::vector<std::pair<mp_real, mp_real>> again;
      bnb_options bm;
      bm.min_log2_width = bo.min_log2_width - 10;
      for (const auto& [lo, hi] : retry) {
        bnb_counters c2;
        const auto sub = branch_and_bound<imp>(l, imp_box(lo, hi), bm, c2);
        collect(sub, boxes, res.undecided, bits == 256 ? nullptr : &again, &res.decided);
        res.boxes += c2.decided;
        res.boxes_evaluated += c2.evaluated;
        res.boxes_mpfr += c2.evaluated;
      }
      retry.swap(again);
      res.timings.push_back({"branch and bound, undecided boxes again at " + std::to_string(bits) + " bits", since(t0)});
    }
    std::stable_sort(res.decided.begin(), res.decided.end(), [](const decided_box& x, const decided_box& y) {
      return std::strtod(x.lo.c_str(), nullptr) < std::strtod(y.lo.c_str(), nullptr);
    });
    res.whole_curve_certified = res.undecided.empty();
  } else {
    // endpoints only: branch and bound on a bracket around each published value; only the
    // zeros of that side's function are kept
    auto t0 = clock_type::now();
    for (const auto& p : pubs) {
      const curve_fn k = p.side == "left" ? curve_fn::left : curve_fn::right;
      const idouble B = parse_interval<idouble>(p.printed + "+-" + std::to_string(opts.bracket_units) + "e-" + std::to_string(decimals_of(p.printed)));
      if (!(B.lower() > 0)) {
        res.undecided.push_back({format_lower(B, 20), format_upper(B, 20), "the bracket around " + p.printed + " leaves b > 0: no point of the curve there"});
        continue;
      }
      bnb_options bo;
      bnb_counters cnt;
      const auto bb = branch_and_bound<idouble>(l, B, bo, cnt);
      std::vector<root_box> found;
      collect(bb, found, res.undecided, nullptr);
      for (auto& f : found)
        if (f.kind == k) boxes.push_back(f);
      res.boxes += cnt.decided;
      res.boxes_evaluated += cnt.evaluated;
    }
    res.timings.push_back({"brackets around the published endpoints", since(t0)});
  }

  // refine every zero (aiming a little below the width: the floating-point log2 steers, the
  // exact comparison width_at_most decides)
  const double log2_w = std::log2(opts.width) - 0x1p-20;
  const int base_bits = std::max(128, static_cast<int>(std::ceil(-log2_w)) + 28);
  res.roots.resize(boxes.size());
  res.start_bits = base_bits;
  res.cap_bits = 4 * base_bits;
  res.tolerance = opts.tolerance;
  parallel_for(boxes.size(), opts.threads, [&](size_t bi) {
    const root_box& rb = boxes[bi];
    const auto t0 = clock_type::now();
    certified_root cr;
    cr.side = curve_fn_name(rb.kind);
    cr.function = curve_fn_formula(rb.kind);
    mp_real lo = rb.lo, hi = rb.hi;
    {  // cheap first stage in double intervals, as far as they can decide the signs
      const auto r = refine_root<idouble>(l, rb.kind, idouble(mpfr_get_d(lo.get(), MPFR_RNDD), mpfr_get_d(hi.get(), MPFR_RNDU)), -28.0);
      cr.steps += r.steps;
      if (r.bracket.lower() <= r.bracket.upper() && r.steps > 0 && r.note.find("initial") == std::string::npos) {
        lo = mp_real(r.bracket.lower());
        hi = mp_real(r.bracket.upper());
      }
    }
    for (int bits = base_bits; bits <= res.cap_bits; bits *= 2) {
      precision_guard g(bits);
      say("region " + std::to_string(l) + ": refining the zero of " + cr.function + " near " + decimal_down(lo, 8) + " at " + std::to_string(bits) + " bits");
      auto r = refine_root<imp>(l, rb.kind, imp_box(lo, hi), log2_w, false);
      if (r.ok && !width_at_most(r.bracket.lower(), r.bracket.upper(), opts.width)) {
        r.ok = false;
        r.note = "width not reached (exact check)";
      }
      cr.precision_bits = bits;
      cr.steps += r.steps;
      cr.note = r.note;
      if (r.bracket.lower() <= r.bracket.upper()) { lo = r.bracket.lower(); hi = r.bracket.upper(); }
      cr.stopped_because = r.ok ? "width reached at " + std::to_string(bits) + " bits (checked exactly)"
                                : (bits * 2 > res.cap_bits ? "precision cap of " + std::to_string(res.cap_bits) + " bits reached: " + r.note
                                                           : r.note);
      if (r.ok) {
        const int digits = output_digits(bits);
        cr.exists = true;
        cr.unique = true;
        cr.g_at_lo_lo = format_lower(r.g_lo, digits);
        cr.g_at_lo_hi = format_upper(r.g_lo, digits);
        cr.g_at_hi_lo = format_lower(r.g_hi, digits);
        cr.g_at_hi_hi = format_upper(r.g_hi, digits);
        // uniqueness on the final bracket, in double intervals over its outward rounding
        const idouble box(mpfr_get_d(r.bracket.lower().get(), MPFR_RNDD), mpfr_get_d(r.bracket.upper().get(), MPFR_RNDU));
        const idouble der = curve_sample(l, box, 0, 1).derivative[static_cast<int>(rb.kind)];
        cr.unique = !boost::numeric::zero_in(der);
        if (!cr.unique) cr.note = "derivative over the final bracket encloses 0";
        cr.derivative_lo = format_lower(der, 17);
        cr.derivative_hi = format_upper(der, 17);
        break;
      }
    }
    cr.lo = lo;
    cr.hi = hi;
    cr.seconds = since(t0);
    res.roots[bi] = cr;
  });
  std::sort(res.roots.begin(), res.roots.end(), [](const certified_root& x, const certified_root& y) { return x.lo < y.lo; });
  double t_refine = 0;
  for (const auto& r : res.roots) t_refine += r.seconds;
  res.timings.push_back({"refinement of the zeros to width " + format_mpfr(mp_real(opts.width).get(), 3, MPFR_RNDN), t_refine});

  // sections: left end, then right end, in order (delta zeros do not open or close one)
  std::optional<size_t> open;
  for (size_t i = 0; i < res.roots.size(); ++i) {
    const auto& r = res.roots[i];
    if (r.side == "left") {
      if (open) res.structure_note = "two left ends without a right end between them";
      open = i;
    } else if (r.side == "right") {
      if (open) { res.sections.push_back({*open, i}); open.reset(); }
      else if (opts.whole_curve) res.structure_note = "a right end without a left end before it";
    }
  }
  if (open && opts.whole_curve) res.structure_note = "a left end without a right end after it";
  if (!opts.whole_curve && open) {  // endpoints-only mode with a single left end: pair as printed
    for (size_t i = 0; i < res.roots.size(); ++i)
      if (res.roots[i].side == "right" && res.roots[i].lo > res.roots[*open].hi) { res.sections.push_back({*open, i}); break; }
  }
  if (!res.structure_note.empty()) res.whole_curve_certified = false;

  // published values
  for (const auto& p : pubs) {
    published_check pc;
    pc.pub = p;
    // the certified root of the same side nearest to the printed value
    double best = 1e300;
    const double pv = std::stod(p.printed);
    for (size_t i = 0; i < res.roots.size(); ++i) {
      if (res.roots[i].side != p.side || !res.roots[i].exists) continue;
      const double dist = std::fabs(mpfr_get_d(res.roots[i].lo.get(), MPFR_RNDN) - pv);
      if (dist < best) { best = dist; pc.root = i; }
    }
    if (pc.root) {
      const auto& r = res.roots[*pc.root];
      pc.correctly_rounded = round_decimals(r.lo, r.hi, decimals_of(p.printed));
      if (pc.correctly_rounded) pc.published_correctly_rounded = (*pc.correctly_rounded == p.printed);
      // distance printed - root, outward
      precision_guard g(std::max(r.lo.precision(), r.hi.precision()) + 32);
      const imp d = parse_interval<imp>(p.printed) - imp_box(r.lo, r.hi);
      pc.distance_lo = format_lower(d, 20);
      pc.distance_hi = format_upper(d, 20);
      for (const auto& [li, ri] : res.sections) {
        if (li != *pc.root && ri != *pc.root) continue;
        const int above_left = compare_decimal(p.printed, res.roots[li].hi);
        const int below_right = -compare_decimal(p.printed, res.roots[ri].lo);
        if (above_left == 0 || below_right == 0) break;  // undecided
        pc.inside_section = (above_left > 0 && below_right > 0);
      }
    }
    res.published.push_back(pc);
  }
  res.seconds = since(t_all);
  return res;
}

}  // namespace diskcert
