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
decided_box decided_of(const bnb_box<I, 3>& b) {
  const int digits = output_digits(interval_traits<I>::precision());
  decided_box d;
  d.b_lo = to_mp<I>(b.B.lower());
  d.b_hi = to_mp<I>(b.B.upper());
  d.lo = exact_hex(d.b_lo);
  d.hi = exact_hex(d.b_hi);
  d.arithmetic = std::to_string(interval_traits<I>::precision()) + " bits";
  for (int k = 0; k < 3; ++k) {
    d.sign[k] = static_cast<int>(b.proof.sign[k]);
    d.value_lo[k] = format_lower(b.proof.value[k], digits);
    d.value_hi[k] = format_upper(b.proof.value[k], digits);
    if (b.proof.monotone[k]) {
      d.derivative_lo[k] = format_lower(b.proof.derivative[k], digits);
      d.derivative_hi[k] = format_upper(b.proof.derivative[k], digits);
    }
  }
  return d;
}

template <class I>
std::string undecided_note(const bnb_box<I, 3>& b) {
  std::string s = box_failure_text(b.failure);
  if (b.component >= 0) s = std::string(curve_fn_name(static_cast<curve_fn>(b.component))) + ": " + s;
  return s;
}

// Sort the boxes of one branch-and-bound run into decided boxes, zeros, undecided boxes (or, with
// `retry`, boxes to try again in a higher precision).
template <class I>
void collect(const std::vector<bnb_box<I, 3>>& boxes, std::vector<root_box>& roots, std::vector<undecided_box>& undecided,
             std::vector<std::pair<mp_real, mp_real>>* retry, std::vector<decided_box>* decided = nullptr) {
  for (const auto& b : boxes) {
    if (!b.decided) {
      if (retry) retry->push_back({to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper())});
      else undecided.push_back({to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper()), format_lower(b.B, 20), format_upper(b.B, 20), undecided_note(b)});
      continue;
    }
    if (decided) decided->push_back(decided_of(b));
    for (int k = 0; k < 3; ++k)
      if (b.proof.sign[k] == box_sign::one_simple_zero) roots.push_back({static_cast<curve_fn>(k), to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper())});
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
  if (decimals < 0 || decimals > 100000) throw std::invalid_argument("round_decimals: between 0 and 100000 decimals");
  // 10^d = 2^d 5^d and 5^d has at most ceil(d log2 5) + 1 bits: at this precision 10^d and the
  // products x 10^d (x of at most P bits) are exact, for any number of decimals
  const mpfr_prec_t p = std::max(lo.precision(), hi.precision()) + static_cast<mpfr_prec_t>(std::ceil(decimals * 2.3219280948873623)) + 8;
  scratch a(p), b(p), s(p);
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
    p.side = cols[1] == "left" ? curve_fn::left : curve_fn::right;
    p.printed = cols[2];
    p.source = cols[3];
    if (p.region < 1) throw bad("region must be >= 1");
    if (cols[1] != "left" && cols[1] != "right") throw bad("side must be left or right");
    if (!is_decimal_literal(p.printed)) throw bad("printed value is not a decimal");
    out.push_back(p);
  }
  return out;
}

namespace {

constexpr int quad_bits_bnb = 24;  // quadrature accuracy of the branch and bound (cost, not validity)

// Step 1, whole curve: the range in 16 chunks (the same boxes for any thread count) in double
// intervals, what they leave undecided again at 128 and 256 bits; decided boxes in res.decided.
void whole_curve_boxes(const certify_options& opts, const idouble& range, certify_result& res, std::vector<root_box>& boxes,
                       const std::function<void(const std::string&)>& say) {
  const int l = opts.region;
  auto t0 = clock_type::now();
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
  const bnb_options bo;
  std::vector<std::vector<bnb_box<idouble, 3>>> chunk_boxes(chunks);
  std::vector<bnb_counters> chunk_cnt(chunks);
  std::atomic<int> chunks_done{0};
  parallel_for(chunks, opts.threads, [&](size_t j) {
    chunk_boxes[j] = branch_and_bound(curve_box_functions<idouble>(l, quad_bits_bnb), parts[j], bo, chunk_cnt[j]);
    say("  chunk " + std::to_string(++chunks_done) + "/" + std::to_string(chunks) + " of the range done");
  });
  std::vector<std::pair<mp_real, mp_real>> retry;
  for (int j = 0; j < chunks; ++j) {
    collect(chunk_boxes[j], boxes, res.undecided, &retry, &res.decided);
    res.boxes += chunk_cnt[j].decided;
    res.boxes_evaluated += chunk_cnt[j].evaluated;
  }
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
      const auto sub = branch_and_bound(curve_box_functions<imp>(l, quad_bits_bnb), imp_box(lo, hi), bm, c2);
      collect(sub, boxes, res.undecided, bits == 256 ? nullptr : &again, &res.decided);
      res.boxes += c2.decided;
      res.boxes_evaluated += c2.evaluated;
      res.boxes_mpfr += c2.evaluated;
    }
    retry.swap(again);
    res.timings.push_back({"branch and bound, undecided boxes again at " + std::to_string(bits) + " bits", since(t0)});
  }
  std::stable_sort(res.decided.begin(), res.decided.end(), [](const decided_box& x, const decided_box& y) { return x.b_lo < y.b_lo; });
  std::stable_sort(res.undecided.begin(), res.undecided.end(), [](const undecided_box& x, const undecided_box& y) { return x.b_lo < y.b_lo; });
}

// The decided and undecided boxes together must tile the range exactly.
cover_check cover_of(const certify_result& res) {
  std::vector<std::pair<mp_real, mp_real>> all;
  for (const auto& d : res.decided) all.push_back({d.b_lo, d.b_hi});
  for (const auto& u : res.undecided) all.push_back({u.b_lo, u.b_hi});
  std::stable_sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return check_cover(all, res.range_lo_exact, res.range_hi_exact);
}

// The motion at the exact point b (double intervals, then MPFR at 128 bits).
range_end_state state_at(int l, double b) {
  const auto judge = [](const auto& v) {
    if (certain_sign(v.g[0]) > 0 && certain_sign(v.g[1]) < 0) return range_end_state::unstable;  // -rho < delta < rho
    if (certain_sign(v.g[0]) < 0 || certain_sign(v.g[1]) > 0) return range_end_state::stable;     // |delta| > rho
    return range_end_state::undecided;
  };
  try {
    const range_end_state s = judge(curve_point(l, idouble(b)));
    if (s != range_end_state::undecided) return s;
  } catch (const std::exception&) {
  }
  try {
    precision_guard g(128);
    return judge(curve_point(l, imp(b)));
  } catch (const std::exception&) {
    return range_end_state::undecided;
  }
}

// Step 1, endpoints only: branch and bound on a bracket around each published value; only the
// zeros of that side's function are kept.
void endpoint_boxes(int l, const std::vector<published_endpoint>& pubs, int bracket_units, certify_result& res, std::vector<root_box>& boxes) {
  const auto t0 = clock_type::now();
  for (const auto& p : pubs) {
    const curve_fn k = p.side;
    const idouble B = parse_interval<idouble>(p.printed + "+-" + std::to_string(bracket_units) + "e-" + std::to_string(decimals_of(p.printed)));
    if (!(B.lower() > 0)) {
      res.undecided.push_back({to_mp<idouble>(B.lower()), to_mp<idouble>(B.upper()), format_lower(B, 20), format_upper(B, 20),
                               "the bracket around " + p.printed + " leaves b > 0: no point of the curve there"});
      continue;
    }
    bnb_counters cnt;
    const auto bb = branch_and_bound(curve_box_functions<idouble>(l, quad_bits_bnb), B, bnb_options{}, cnt);
    std::vector<root_box> found;
    collect(bb, found, res.undecided, nullptr);
    for (auto& f : found)
      if (f.kind == k) boxes.push_back(f);
    res.boxes += cnt.decided;
    res.boxes_evaluated += cnt.evaluated;
  }
  res.timings.push_back({"brackets around the published endpoints", since(t0)});
}

// Step 2: one zero, from its branch-and-bound box to a bracket of width <= opts.width with
// certified existence and uniqueness.
certified_root refine_zero(int l, const root_box& rb, const certify_options& opts, int base_bits, int cap_bits,
                           const std::function<void(const std::string&)>& say) {
  const auto t0 = clock_type::now();
  const double log2_w = std::log2(opts.width) - 0x1p-20;  // aim a little below: width_at_most decides
  certified_root cr;
  cr.kind = rb.kind;
  mp_real lo = rb.lo, hi = rb.hi;
  {  // cheap first stage in double intervals, as far as they can decide the signs
    const auto r = refine_root(curve_root_function<idouble>{l, rb.kind}, idouble(mpfr_get_d(lo.get(), MPFR_RNDD), mpfr_get_d(hi.get(), MPFR_RNDU)), -28.0);
    cr.steps += r.steps;
    if (r.status != root_status::no_sign_change && r.steps > 0) {  // the bracket keeps certified opposite signs
      lo = mp_real(r.bracket.lower());
      hi = mp_real(r.bracket.upper());
    }
  }
  for (int bits = base_bits; bits <= cap_bits; bits *= 2) {
    precision_guard g(bits);
    say("region " + std::to_string(l) + ": refining the zero of " + curve_fn_formula(cr.kind) + " near " + decimal_down(lo, 8) + " at " + std::to_string(bits) + " bits");
    auto r = refine_root(curve_root_function<imp>{l, rb.kind}, imp_box(lo, hi), log2_w, false);
    std::string why = root_status_text(r.status);
    if (r.ok() && !width_at_most(r.bracket.lower(), r.bracket.upper(), opts.width)) {
      r.status = root_status::width_not_reached;
      why = "width not reached (exact check)";
    }
    cr.precision_bits = bits;
    cr.steps += r.steps;
    cr.note = r.ok() ? "" : why;
    if (r.status != root_status::no_sign_change) { lo = r.bracket.lower(); hi = r.bracket.upper(); }
    cr.stopped_because = r.ok() ? "width reached at " + std::to_string(bits) + " bits (checked exactly)"
                                : (bits * 2 > cap_bits ? "precision cap of " + std::to_string(cap_bits) + " bits reached: " + why : why);
    if (!r.ok()) continue;
    const int digits = output_digits(bits);
    cr.exists = true;
    cr.g_at_lo_lo = format_lower(r.g_lo, digits);
    cr.g_at_lo_hi = format_upper(r.g_lo, digits);
    cr.g_at_hi_lo = format_lower(r.g_hi, digits);
    cr.g_at_hi_hi = format_upper(r.g_hi, digits);
    // uniqueness on the final bracket, in double intervals over its outward rounding
    const idouble box(mpfr_get_d(r.bracket.lower().get(), MPFR_RNDD), mpfr_get_d(r.bracket.upper().get(), MPFR_RNDU));
    idouble der(0);
    cr.unique = prove_unique_zero(curve_root_function<idouble>{l, rb.kind}, box, der);
    if (!cr.unique) cr.note = root_status_text(root_status::derivative_encloses_zero);
    cr.derivative_lo = format_lower(der, 17);
    cr.derivative_hi = format_upper(der, 17);
    break;
  }
  cr.lo = lo;
  cr.hi = hi;
  cr.seconds = since(t0);
  return cr;
}

// Step 3: the sections, read off the zeros in order from the state at the range's lower end
// (delta zeros do not open or close one).  Returns a note if the zeros and the states at the
// range's ends do not fit together (empty when they do).
std::string pair_sections(certify_result& res, bool whole_curve) {
  std::string note;
  bool inside = whole_curve && res.at_range_lo == range_end_state::unstable;
  std::optional<size_t> open;
  for (size_t i = 0; i < res.roots.size(); ++i) {
    const auto& r = res.roots[i];
    if (r.kind == curve_fn::left) {
      if (inside && whole_curve) note = "two left ends without a right end between them";
      inside = true;
      open = i;
    } else if (r.kind == curve_fn::right) {
      if (inside) res.sections.push_back({open, i});
      else if (whole_curve) note = "a right end without a left end before it";
      inside = false;
      open.reset();
    }
  }
  if (whole_curve) {
    if (inside) res.sections.push_back({open, std::nullopt});
    if (res.at_range_lo == range_end_state::undecided || res.at_range_hi == range_end_state::undecided)
      note = "the state at an end of the range is not decided (an end of the range at or too near a zero)";
    else if (inside != (res.at_range_hi == range_end_state::unstable))
      note = "the zeros do not lead from the state at the range's lower end to the state at its upper end";
  } else if (open) {  // endpoints-only mode with a single left end: pair as printed
    for (size_t i = 0; i < res.roots.size(); ++i)
      if (res.roots[i].kind == curve_fn::right && res.roots[i].lo > res.roots[*open].hi) { res.sections.push_back({open, i}); break; }
  }
  return note;
}

// Step 4: each published value against its certified counterpart.
published_check compare_published(const published_endpoint& p, const certify_result& res) {
  published_check pc;
  pc.pub = p;
  // the certified root of the same side nearest to the printed value (exactly: |root - printed|)
  precision_guard g0(256);
  const imp pv = parse_interval<imp>(p.printed);
  std::optional<imp> best;
  for (size_t i = 0; i < res.roots.size(); ++i) {
    if (res.roots[i].kind != p.side || !res.roots[i].exists) continue;
    const imp dist = abs(imp(res.roots[i].lo) - pv);
    if (!best || dist.upper() < best->lower()) { best = dist; pc.root = i; }
  }
  if (!pc.root) return pc;
  const auto& r = res.roots[*pc.root];
  pc.correctly_rounded = round_decimals(r.lo, r.hi, decimals_of(p.printed));
  if (pc.correctly_rounded) pc.published_correctly_rounded = (*pc.correctly_rounded == p.printed);
  // distance printed - root, outward
  precision_guard g(std::max(r.lo.precision(), r.hi.precision()) + 32);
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

}  // namespace

certify_result certify_region(const certify_options& opts) {
  const auto t_all = clock_type::now();
  certify_result res;
  res.region = opts.region;
  res.n = 2 * opts.region - 1;
  res.range_lo = opts.range_lo;
  res.range_hi = opts.range_hi;
  res.whole_curve = opts.whole_curve;
  res.width = opts.width;
  res.tolerance = opts.tolerance;
  const int l = opts.region;
  const std::function<void(const std::string&)> say = [&](const std::string& s) { if (opts.progress) opts.progress(s); };
  std::vector<published_endpoint> pubs;
  for (const auto& p : opts.published)
    if (p.region == l) pubs.push_back(p);

  std::vector<root_box> boxes;
  if (opts.whole_curve) {
    const idouble range = parse_interval<idouble>("[" + opts.range_lo + "," + opts.range_hi + "]");
    if (!(range.lower() > 0)) throw std::invalid_argument("the range of b must be > 0");
    res.range_lo_exact = to_mp<idouble>(range.lower());
    res.range_hi_exact = to_mp<idouble>(range.upper());
    whole_curve_boxes(opts, range, res, boxes, say);
    res.cover = cover_of(res);
    res.at_range_lo = state_at(l, range.lower());
    res.at_range_hi = state_at(l, range.upper());
  } else {
    endpoint_boxes(l, pubs, opts.bracket_units, res, boxes);
  }

  const double log2_w = std::log2(opts.width) - 0x1p-20;
  res.start_bits = std::max(128, static_cast<int>(std::ceil(-log2_w)) + 28);
  res.cap_bits = 4 * res.start_bits;
  res.roots.resize(boxes.size());
  parallel_for(boxes.size(), opts.threads, [&](size_t bi) { res.roots[bi] = refine_zero(l, boxes[bi], opts, res.start_bits, res.cap_bits, say); });
  std::sort(res.roots.begin(), res.roots.end(), [](const certified_root& x, const certified_root& y) { return x.lo < y.lo; });
  double t_refine = 0;
  for (const auto& r : res.roots) t_refine += r.seconds;
  res.timings.push_back({"refinement of the zeros to width " + format_mpfr(mp_real(opts.width).get(), 3, MPFR_RNDN), t_refine});

  res.structure_note = pair_sections(res, opts.whole_curve);
  if (opts.whole_curve) {
    if (!res.cover.ok())
      res.structure_note = std::string("the boxes do not tile the range: ") + cover_status_text(res.cover.status) + " at box " + std::to_string(res.cover.index);
    res.whole_curve_certified = res.undecided.empty() && res.cover.ok() && res.structure_note.empty();
  }
  for (const auto& p : pubs) res.published.push_back(compare_published(p, res));
  res.seconds = since(t_all);
  return res;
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
