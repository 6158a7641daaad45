#include "certify/certify.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "roots/branch_and_bound.hpp"
#include "roots/root_refine.hpp"
#include "map/map_route.hpp"
#include "verify/map_witness.hpp"
#include "util/parallel.hpp"
#include "interval/decimal.hpp"

namespace diskcert {

namespace {

using clock_type = std::chrono::steady_clock;
double since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

template <class I>
mp_real to_mp(const typename interval_traits<I>::endpoint& e) {
  mpfr_scratch t(interval_traits<I>::precision());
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
std::pair<mp_real, mp_real> exact_ends(const I& x) {
  return {to_mp<I>(x.lower()), to_mp<I>(x.upper())};
}

template <class I>
decided_box decided_of(const bnb_box<I, 3>& b, box_route route) {
  decided_box d;
  d.route = route;
  d.b_lo = to_mp<I>(b.B.lower());
  d.b_hi = to_mp<I>(b.B.upper());
  d.precision_bits = static_cast<int>(interval_traits<I>::precision());
  for (size_t k = 0; k < 3; ++k) {
    d.sign[k] = static_cast<int>(b.proof.sign[k]);
    d.value[k] = exact_ends(b.proof.value[k]);
    if (b.proof.monotone[k]) d.derivative[k] = exact_ends(b.proof.derivative[k]);
  }
  return d;
}

template <class I>
std::string undecided_note(const bnb_box<I, 3>& b) {
  std::string s = box_failure_text(b.failure);
  if (b.component >= 0) s = std::string(curve_fn_name(static_cast<curve_fn>(b.component))) + ": " + s;
  return s;
}

// Sort the boxes of one branch-and-bound run (of `route`) into decided boxes, zeros, undecided boxes
// (or, with `retry`, boxes to try again in a higher precision).
template <class I>
void collect(const std::vector<bnb_box<I, 3>>& boxes, box_route route, std::vector<root_box>& roots, std::vector<undecided_box>& undecided,
             std::vector<std::pair<mp_real, mp_real>>* retry, std::vector<decided_box>* decided = nullptr) {
  for (const auto& b : boxes) {
    if (!b.decided) {
      if (retry) retry->push_back({to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper())});
      else undecided.push_back({to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper()), format_lower(b.B, 20), format_upper(b.B, 20), undecided_note(b)});
      continue;
    }
    if (decided) decided->push_back(decided_of(b, route));
    for (int k = 0; k < 3; ++k)
      if (b.proof.sign[k] == box_sign::one_simple_zero) roots.push_back({static_cast<curve_fn>(k), to_mp<I>(b.B.lower()), to_mp<I>(b.B.upper())});
  }
}

}  // namespace

namespace {

constexpr int quad_bits_bnb = 24;  // quadrature accuracy of the branch and bound (cost, not validity)

// The chunks the branch and bound starts from (the same boxes for any thread count): for the paper
// route 16 equal ones, for the map route a geometric grid of ratio ~2^(1/64) (its boxes are decided
// at a relative width, not an absolute one).  Ends exactly representable, the first and last equal
// to the range's ends, consecutive chunks sharing their ends exactly.
std::vector<idouble> chunks_of(const idouble& range, box_route route) {
  std::vector<double> ends{range.lower()};
  if (route == box_route::paper) {
    constexpr int chunks = 16;
    const idouble w = idouble(range.upper()) - idouble(range.lower());
    for (int j = 1; j < chunks; ++j) ends.push_back(boost::numeric::median(idouble(range.lower()) + w * idouble(j) / idouble(chunks)));
  } else {
    constexpr double ratio = 1.0109;  // ~2^(1/64)
    for (double x = range.lower() * ratio; x < range.upper() / ratio; x *= ratio) ends.push_back(x);
  }
  ends.push_back(range.upper());
  std::vector<idouble> parts;
  for (size_t j = 1; j < ends.size(); ++j)
    if (ends[j - 1] < ends[j]) parts.push_back(idouble(ends[j - 1], ends[j]));
  return parts;
}

// Branch and bound on the chunks of one route in double intervals, what they leave undecided again at
// 128 and 256 bits; decided boxes in res.decided.  fns<I>() gives the route's box functions.
template <class Fns>
void route_boxes(const std::vector<idouble>& parts, box_route route, const Fns& fns, const certify_options& opts, certify_result& res,
                 std::vector<root_box>& boxes, const std::function<void(const std::string&)>& say) {
  auto t0 = clock_type::now();
  // the paper route bisects down to an absolute width; the map route, whose boxes are decided at a
  // relative width (~1e-2), at most 12 times below its chunk (relative ~2e-6)
  const auto options_for = [route](const idouble& part) {
    bnb_options o;
    if (route == box_route::map) o.min_log2_width = std::floor(std::log2(part.upper() - part.lower())) - 12;
    return o;
  };
  std::vector<std::vector<bnb_box<idouble, 3>>> chunk_boxes(parts.size());
  std::vector<bnb_counters> chunk_cnt(parts.size());
  std::atomic<size_t> chunks_done{0};
  const size_t report_every = std::max<size_t>(1, parts.size() / 16);
  parallel_for(parts.size(), opts.threads, [&](size_t j) {
    chunk_boxes[j] = branch_and_bound(fns(idouble{}), parts[j], options_for(parts[j]), chunk_cnt[j]);
    const size_t done = ++chunks_done;
    if (done % report_every == 0 || done == parts.size())
      say("  chunk " + std::to_string(done) + "/" + std::to_string(parts.size()) + " done (" + box_route_text(route) + " route)");
  });
  std::vector<std::pair<mp_real, mp_real>> retry;
  for (size_t j = 0; j < parts.size(); ++j) {
    collect(chunk_boxes[j], route, boxes, res.undecided, &retry, &res.decided);
    res.boxes += chunk_cnt[j].decided;
    res.boxes_evaluated += chunk_cnt[j].evaluated;
  }
  const std::string which = std::string(" (") + box_route_text(route) + " route)";
  res.timings.push_back({"branch and bound in double intervals" + which, since(t0)});
  for (int bits : {128, 256}) {
    if (retry.empty()) break;
    t0 = clock_type::now();
    precision_guard g(bits);
    std::vector<std::pair<mp_real, mp_real>> again;
    for (const auto& [lo, hi] : retry) {
      bnb_counters c2;
      bnb_options bm = options_for(idouble(mpfr_get_d(lo.get(), MPFR_RNDD), mpfr_get_d(hi.get(), MPFR_RNDU)));
      bm.min_log2_width -= route == box_route::map ? 2 : 10;
      const auto sub = branch_and_bound(fns(imp{}), imp_box(lo, hi), bm, c2);
      collect(sub, route, boxes, res.undecided, bits == 256 ? nullptr : &again, &res.decided);
      res.boxes += c2.decided;
      res.boxes_evaluated += c2.evaluated;
      res.boxes_mpfr += c2.evaluated;
    }
    retry.swap(again);
    res.timings.push_back({"branch and bound, undecided boxes again at " + std::to_string(bits) + " bits" + which, since(t0)});
  }
}

// Step 1, whole curve: the paper route's boxes below opts.map_boxes_from, the map route's above.
void whole_curve_boxes(const certify_options& opts, const idouble& range, certify_result& res, std::vector<root_box>& boxes,
                       const std::function<void(const std::string&)>& say) {
  const int l = opts.region;
  if (!(opts.map_boxes_from > 0)) throw std::invalid_argument("map_boxes_from must be > 0 (the map route's boxes need b > 0)");
  const double split = std::clamp(opts.map_boxes_from, range.lower(), range.upper());
  const auto paper = [l](auto zero) { return curve_box_functions<decltype(zero)>(l, quad_bits_bnb); };
  const auto map = [l](auto zero) { return map_curve_box_functions<decltype(zero)>{l}; };
  if (range.lower() < split) {
    say("region " + std::to_string(l) + ": branch and bound on [" + format_lower(idouble(range.lower()), 17) + ", " + format_upper(idouble(split), 17) +
        "] in double intervals, paper route");
    route_boxes(chunks_of(idouble(range.lower(), split), box_route::paper), box_route::paper, paper, opts, res, boxes, say);
  }
  if (split < range.upper()) {
    say("region " + std::to_string(l) + ": branch and bound on [" + format_lower(idouble(split), 17) + ", " + format_upper(idouble(range.upper()), 17) +
        "] in double intervals, map route");
    route_boxes(chunks_of(idouble(split, range.upper()), box_route::map), box_route::map, map, opts, res, boxes, say);
  }
  std::stable_sort(res.decided.begin(), res.decided.end(), [](const decided_box& x, const decided_box& y) { return x.b_lo < y.b_lo; });
  std::stable_sort(res.undecided.begin(), res.undecided.end(), [](const undecided_box& x, const undecided_box& y) { return x.b_lo < y.b_lo; });
}

// Step 1, endpoints only: branch and bound on a bracket around each published value; only the
// zeros of that side's function are kept.
void endpoint_boxes(int l, const std::vector<published_endpoint>& pubs, int bracket_units, certify_result& res, std::vector<root_box>& boxes) {
  const auto t0 = clock_type::now();
  for (const auto& p : pubs) {
    const curve_fn k = p.side;
    const idouble B = parse_interval<idouble>(p.printed + "+-" + std::to_string(bracket_units) + "e-" + std::to_string(decimals_of(p.printed)));
    if (!certainly_positive(B)) {
      res.undecided.push_back({to_mp<idouble>(B.lower()), to_mp<idouble>(B.upper()), format_lower(B, 20), format_upper(B, 20),
                               "the bracket around " + p.printed + " leaves b > 0: no point of the curve there"});
      continue;
    }
    bnb_counters cnt;
    const auto bb = branch_and_bound(curve_box_functions<idouble>(l, quad_bits_bnb), B, bnb_options{}, cnt);
    std::vector<root_box> found;
    collect(bb, box_route::paper, found, res.undecided, nullptr);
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

}  // namespace

certify_result certify_region(const certify_options& opts) {
  const auto t_all = clock_type::now();
  certify_result res;
  res.region = opts.region;
  res.n = 2 * opts.region - 1;
  res.range_lo = opts.range_lo;
  res.range_hi = is_infinite_end(opts.range_hi) ? "inf" : opts.range_hi;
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
    const bool to_infinity = is_infinite_end(opts.range_hi);
    if (is_infinite_end(opts.range_lo)) throw std::invalid_argument("the range's lower end must be finite");
    // to infinity: the boxes end where the large-b tail starts, b_from = max(20, lo) (a double)
    const idouble lo_box = parse_interval<idouble>(opts.range_lo);
    const idouble range = to_infinity ? idouble(lo_box.lower(), std::max(large_b_tail_from_default, lo_box.upper()))
                                      : parse_interval<idouble>("[" + opts.range_lo + "," + opts.range_hi + "]");
    if (!(range.lower() >= 0)) throw std::invalid_argument("the range of b must be >= 0");
    res.range_lo_exact = to_mp<idouble>(range.lower());
    res.range_hi_exact = to_infinity ? mp_real(std::numeric_limits<double>::infinity()) : to_mp<idouble>(range.upper());
    idouble computed = range;
    if (range.lower() == 0) {  // b = 0 is not a point of the model: the tail (0, b1] by its Taylor form
      say("region " + std::to_string(l) + ": the small-b tail by the Taylor form at b = 0");
      res.tail = certify_small_b_tail(l, range.upper());
      res.timings.push_back({"small-b tail (Taylor form at b = 0)", res.tail->seconds});
      computed = idouble(res.tail->b1, range.upper());
    }
    if (to_infinity) {  // b = infinity is not a point either: the tail [b_from, inf) in eps = 1/(ab)
      say("region " + std::to_string(l) + ": the large-b tail by the scaled map in eps = 1/(ab)");
      res.large_tail = large_b_tail_from(l, range.upper());
      res.timings.push_back({"large-b tail (scaled map in eps = 1/(ab))", res.large_tail->seconds});
    }
    if (computed.lower() < computed.upper()) whole_curve_boxes(opts, computed, res, boxes, say);
    res.cover = cover_of(res);
    res.at_range_lo = motion_at_range_lo(res);
    res.at_range_hi = motion_at_range_hi(res);
  } else {
    endpoint_boxes(l, pubs, opts.bracket_units, res, boxes);
  }

  const double log2_w = std::log2(opts.width) - 0x1p-20;
  res.start_bits = std::max(128, static_cast<int>(std::ceil(-log2_w)) + 28);
  res.cap_bits = 4 * res.start_bits;
  res.roots.resize(boxes.size());
  res.witnesses = opts.witnesses;
  res.higher_order = opts.higher_order;
  res.map_boxes_from = opts.map_boxes_from;
  parallel_for(boxes.size(), opts.threads, [&](size_t bi) {
    certified_root& cr = res.roots[bi];
    cr = refine_zero(l, boxes[bi], opts, res.start_bits, res.cap_bits, say);
    cr.paper_sign_change = cr.exists;
    if (opts.higher_order && cr.exists && cr.kind != curve_fn::delta) {
      say("region " + std::to_string(l) + ": the sixth-order test at the end near " + decimal_down(cr.lo, 8));
      const auto t0 = clock_type::now();
      cr.higher_order = higher_order_at_end(l, cr.lo, cr.hi, cr.precision_bits);
      cr.seconds += since(t0);
    }
    if (!needs_map(opts.witnesses) || !cr.exists) return;
    say("region " + std::to_string(l) + ": the map route's sign change of " + curve_fn_formula(cr.kind) + " near " + decimal_down(cr.lo, 8));
    const auto t0 = clock_type::now();
    cr.map = map_witness(l, cr.kind, cr.lo, cr.hi, cr.precision_bits, res.cap_bits);
    cr.seconds += since(t0);
    cr.exists = (!needs_paper(opts.witnesses) || cr.paper_sign_change) && cr.map->sign_change;
    if (!cr.map->sign_change) cr.note = "the map route does not certify the sign change: " + cr.map->note;
  });
  std::sort(res.roots.begin(), res.roots.end(), [](const certified_root& x, const certified_root& y) { return x.lo < y.lo; });
  double t_refine = 0;
  for (const auto& r : res.roots) t_refine += r.seconds;
  res.timings.push_back({"refinement of the zeros to width " + format_mpfr(mp_real(opts.width).get(), 3, MPFR_RNDN), t_refine});

  settle_structure(res, opts.whole_curve);
  for (const auto& p : pubs) res.published.push_back(compare_published(p, res));
  res.seconds = since(t_all);
  return res;
}

}  // namespace diskcert
