#include "report/certificate.hpp"

#include <cmath>
#include <sstream>

#include "interval/decimal.hpp"
#include "records/assumptions.hpp"
#include "records/certify_words.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"

namespace diskcert {

namespace {

// A decimal end re-rounded outward to fewer digits (down for a lower end, up for an upper one):
// shortened for a table, still an enclosure.
std::string shorter(const std::string& dec, int digits, bool down) {
  if (dec.empty()) return dec;
  mpfr_scratch x(400);
  mpfr_set_str(x.v, dec.c_str(), 10, down ? MPFR_RNDD : MPFR_RNDU);
  return format_mpfr(x.v, digits, down ? MPFR_RNDD : MPFR_RNDU);
}
std::string pair_text(const std::string& lo, const std::string& hi, int digits) {
  return "[" + shorter(lo, digits, true) + ", " + shorter(hi, digits, false) + "]";
}

int root_digits(const certified_root& c) { return output_digits(std::max(c.lo.precision(), c.hi.precision())); }

json::value opt_bool(const std::optional<bool>& b) { return b ? json::value(*b) : json::value(nullptr); }
json::value opt_str(const std::optional<std::string>& s) { return s ? json::value(*s) : json::value(nullptr); }

json::value root_json(const certify_result& r, size_t i, bool with_published) {
  const auto& c = r.roots[i];
  const int dg = root_digits(c);
  json::object o;
  if (c.kind != curve_fn::delta) o.emplace_back("side", curve_fn_name(c.kind));
  o.emplace_back("function", curve_fn_formula(c.kind));
  o.emplace_back("b", json::object{{"lo", decimal_down(c.lo, dg)}, {"hi", decimal_up(c.hi, dg)}});
  o.emplace_back("b_exact", json::object{{"lo", exact_hex(c.lo)}, {"hi", exact_hex(c.hi)}});
  o.emplace_back("exists", c.exists);
  o.emplace_back("unique", c.unique);
  if (with_published) {
    const published_check* pc = nullptr;
    for (const auto& p : r.published)
      if (p.root && *p.root == i) pc = &p;
    o.emplace_back("published", pc ? json::value(pc->pub.printed) : json::value(nullptr));
    o.emplace_back("published_source", pc ? json::value(pc->pub.source) : json::value(nullptr));
    o.emplace_back("published_inside_section", pc ? opt_bool(pc->inside_section) : json::value(nullptr));
    o.emplace_back("published_correctly_rounded", pc ? opt_bool(pc->published_correctly_rounded) : json::value(nullptr));
    o.emplace_back("correctly_rounded", pc ? opt_str(pc->correctly_rounded) : json::value(nullptr));
    if (pc) o.emplace_back("published_minus_certified", json::object{{"lo", pc->distance_lo}, {"hi", pc->distance_hi}});
  }
  json::object proof{{"value_at_lo", json::object{{"lo", c.g_at_lo_lo}, {"hi", c.g_at_lo_hi}}},
                     {"value_at_hi", json::object{{"lo", c.g_at_hi_lo}, {"hi", c.g_at_hi_hi}}},
                     {"derivative", json::object{{"lo", c.derivative_lo}, {"hi", c.derivative_hi}}},
                     {"precision_bits", c.precision_bits},
                     {"stopped_because", c.stopped_because},
                     {"refinement_steps", c.steps},
                     {"seconds", c.seconds}};
  if (!c.note.empty()) proof.emplace_back("note", c.note);
  proof.emplace_back("paper_sign_change", c.paper_sign_change);
  o.emplace_back("proof", proof);
  if (c.higher_order)
    o.emplace_back("higher_order", json::object{{"criterion", c.higher_order->criterion},
                                                {"value", c.higher_order->value_lo.empty() ? json::value(nullptr)
                                                                                           : json::value(json::object{{"lo", c.higher_order->value_lo}, {"hi", c.higher_order->value_hi}})},
                                                {"order", c.higher_order->order},
                                                {"beta1_sign", beta1_sign_text(*c.higher_order)},
                                                {"verdict", stability_text(c.higher_order->verdict)},
                                                {"note", c.higher_order->note}});
  if (c.map)
    o.emplace_back("map_witness", json::object{{"sign_change", c.map->sign_change},
                                               {"value_at_lo", json::object{{"lo", c.map->g_at_lo_lo}, {"hi", c.map->g_at_lo_hi}}},
                                               {"value_at_hi", json::object{{"lo", c.map->g_at_hi_lo}, {"hi", c.map->g_at_hi_hi}}},
                                               {"precision_bits", c.map->precision_bits},
                                               {"note", c.map->note}});
  return o;
}

// How many decided boxes the map route decided, and the b where the first of them starts.
std::pair<int, std::string> map_route_boxes(const certify_result& r) {
  int n = 0;
  std::string from;
  for (const auto& d : r.decided)
    if (d.route == box_route::map && n++ == 0) from = decimal_for_people(mpfr_get_d(d.b_lo.get(), MPFR_RNDD), MPFR_RNDD);  // for people: <= the first box's end
  return {n, from};
}

// Every decided box, with the enclosures that decide it.
json::value boxes_json(const certify_result& r) {
  json::array list;
  for (const auto& d : r.decided) {
    json::array fns;
    for (int k = 0; k < 3; ++k)
      fns.push_back(json::object{{"function", curve_fn_formula(static_cast<curve_fn>(k))},
                                 {"sign", d.sign[k] == 0 ? json::value("one simple zero") : json::value(d.sign[k])}});
    list.push_back(json::object{{"b", json::object{{"lo", exact_hex(d.b_lo)}, {"hi", exact_hex(d.b_hi)}}}, {"arithmetic", std::to_string(d.precision_bits) + " bits"}, {"route", box_route_text(d.route)}, {"functions", fns}});
  }
  const int by_map = map_route_boxes(r).first;
  return json::object{{"decided", static_cast<long long>(r.decided.size())}, {"decided_by_map_route", by_map}, {"evaluated", r.boxes_evaluated}, {"evaluated_in_mpfr", r.boxes_mpfr},
                      {"list", list}};
}

// Every published comparison, also of several printed values with the same certified end.
json::value published_checks_json(const certify_result& r) {
  json::array pubs;
  for (const auto& p : r.published) {
    json::value end = nullptr;
    if (p.root) end = json::object{{"lo", exact_hex(r.roots[*p.root].lo)}, {"hi", exact_hex(r.roots[*p.root].hi)}};
    pubs.push_back(json::object{{"printed", p.pub.printed},
                                {"side", curve_fn_name(p.pub.side)},
                                {"source", p.pub.source},
                                {"endpoint_b_exact", end},
                                {"correctly_rounded", opt_str(p.correctly_rounded)},
                                {"published_correctly_rounded", opt_bool(p.published_correctly_rounded)},
                                {"published_inside_section", opt_bool(p.inside_section)}});
  }
  return pubs;
}

// A zero's bracket for people: outward ends at display_digits() (or its own digits, at most `cap`),
// common digits once.
std::string bracket_display(const certified_root& c, int cap) {
  const int dg = display_digits() ? display_digits() : std::min(root_digits(c), cap);
  return common_digits(decimal_down(c.lo, dg), decimal_up(c.hi, dg));
}

json::array sections_json(const certify_result& r) {
  json::array sections;
  for (const auto& sec : r.sections) {
    const auto end = [&](const std::optional<size_t>& i) -> json::value {
      if (!i) return nullptr;
      const int dg = root_digits(r.roots[*i]);
      return json::object{{"lo", decimal_down(r.roots[*i].lo, dg)}, {"hi", decimal_up(r.roots[*i].hi, dg)}};
    };
    sections.push_back(json::object{{"left", end(sec.left)},
                                    {"right", end(sec.right)},
                                    {"cut_by_range_start", !sec.left},
                                    {"cut_by_range_end", !sec.right}});
  }
  return sections;
}

json::value tolerance_json(const certify_result& r) {
  bool met = true;
  for (const auto& c : r.roots) met = met && c.exists && c.unique;
  return json::object{{"requested", r.tolerance.empty() ? json::value(nullptr) : json::value(r.tolerance)},
                      {"width", r.width},
                      {"start_bits", r.start_bits},
                      {"cap_bits", r.cap_bits},
                      {"met", met}};
}

json::value tail_json(const small_b_tail& t) {
  json::object o{{"range", json::object{{"lo", "0"}, {"hi", decimal_up(mp_real(t.b1), 17)}}}, {"b1_exact", exact_hex(mp_real(t.b1))}};
  for (auto& w : tail_words()) o.push_back(std::move(w));
  for (auto& kv : json::object{
           {"leading", json::object{{"delta_scaled", t.leading_delta}, {"d_scaled", 0}, {"e_scaled", 0}}},
           {"at_zero", json::object{{"delta_scaled", enclosure_json(t.at_zero_delta)}, {"d_scaled", enclosure_json(t.at_zero_d)}, {"e_scaled", enclosure_json(t.at_zero_e)}}},
           {"slope_over_box", json::object{{"delta_scaled", enclosure_json(t.slope_delta)}, {"d_scaled", enclosure_json(t.slope_d)}, {"e_scaled", enclosure_json(t.slope_e)}}},
           {"margin", enclosure_json(t.margin)},
           {"status", tail_status_text(t.status)},
           {"verdict", t.certified() ? "stable" : "undecided"},
           {"note", t.note},
           {"seconds", t.seconds}})
    o.push_back(std::move(kv));
  return o;
}

json::value large_tail_json(const large_b_tail& t) {
  json::object o{{"range", json::object{{"lo", decimal_down(mp_real(t.b_from), 17)}, {"hi", "inf"}}},
                 {"b_from", decimal_down(mp_real(t.b_from), 17)},
                 {"b_from_exact", exact_hex(mp_real(t.b_from))}};
  for (auto& w : large_tail_words()) o.push_back(std::move(w));
  for (auto& kv : large_tail_computed_json(t)) o.push_back(std::move(kv));
  o.emplace_back("seconds", t.seconds);
  return o;
}

// The decimal bracket of each root, as the certificate prints it.
std::vector<json::value> root_brackets(const certify_result& r) {
  std::vector<json::value> v;
  for (const auto& c : r.roots) {
    const int dg = root_digits(c);
    v.push_back(json::object{{"lo", decimal_down(c.lo, dg)}, {"hi", decimal_up(c.hi, dg)}});
  }
  return v;
}

}  // namespace

json::value certify_json(const certify_result& r) {
  json::object o;
  o.emplace_back("region", r.region);
  o.emplace_back("witness", witness_text(r.witnesses));
  o.emplace_back("n", r.n);
  json::array endpoints, dzero;
  for (size_t i = 0; i < r.roots.size(); ++i) {
    if (r.roots[i].kind == curve_fn::delta) dzero.push_back(root_json(r, i, false));
    else endpoints.push_back(root_json(r, i, true));
  }
  o.emplace_back("endpoints", endpoints);
  o.emplace_back("published_checks", published_checks_json(r));
  o.emplace_back("delta_zero", dzero);
  o.emplace_back("sections", sections_json(r));
  auto [flagged, decided_points] = point_decisions_json(r.roots, root_brackets(r));
  o.emplace_back("flagged_points", std::move(flagged));
  o.emplace_back("decided_points", std::move(decided_points));
  o.emplace_back("whole_curve_checked", r.whole_curve);
  // a certificate of brackets only checks no range: null
  o.emplace_back("range", r.whole_curve ? json::value(json::object{{"lo", r.range_lo}, {"hi", r.range_hi}}) : json::value(nullptr));
  if (r.whole_curve) {
    o.emplace_back("range_exact", json::object{{"lo", exact_hex(r.range_lo_exact)}, {"hi", exact_hex(r.range_hi_exact)}});
    // where the boxes change route, when not at the default b = 20 (absent: 20)
    if (r.map_boxes_from != map_boxes_from_default)
      o.emplace_back("map_boxes_from_exact", std::isinf(r.map_boxes_from) ? std::string("inf") : exact_hex(mp_real(r.map_boxes_from)));
    o.emplace_back("state_at_range_lo", range_end_state_text(r.at_range_lo));
    o.emplace_back("state_at_range_hi", range_end_state_text(r.at_range_hi));
    o.emplace_back("boxes_tile_range", r.cover.ok());
    if (r.tail) o.emplace_back("small_b_tail", tail_json(*r.tail));
    if (r.large_tail) o.emplace_back("large_b_tail", large_tail_json(*r.large_tail));
  }
  o.emplace_back("whole_curve_certified", r.whole_curve_certified);
  o.emplace_back("undecided_boxes", static_cast<int>(r.undecided.size()));
  json::array und;
  for (const auto& u : r.undecided)
    und.push_back(json::object{{"lo", u.lo}, {"hi", u.hi}, {"b_exact", json::object{{"lo", exact_hex(u.b_lo)}, {"hi", exact_hex(u.b_hi)}}}, {"why", u.note}});
  o.emplace_back("undecided", und);
  o.emplace_back("boxes", boxes_json(r));
  if (r.structure != structure_status::fits) o.emplace_back("structure_note", structure_note(r));
  o.emplace_back("width", r.width);
  o.emplace_back("width_exact", exact_hex(mp_real(r.width)));  // the double the widths are checked against
  o.emplace_back("tolerance", tolerance_json(r));
  json::array timings;
  for (const auto& [step, s] : r.timings) timings.push_back(json::object{{"step", step}, {"seconds", s}});
  o.emplace_back("timings", timings);
  o.emplace_back("method", certify_method_json());
  o.emplace_back("software", software_json());
  o.emplace_back("run", run_json());
  o.emplace_back("seconds", r.seconds);
  json::array unchecked;
  for (const auto& p : certify_provenance_paths()) unchecked.push_back(p);
  o.emplace_back("unchecked_provenance", unchecked);
  return o;
}

std::string certify_text(const certify_result& r) {
  std::ostringstream s;
  s << "diskcert certify: resonance curve of region " << r.region << " (n = " << r.n << ")\n";
  if (r.whole_curve)
    s << "whole curve on b in " << b_range_text(r.range_lo, r.range_hi) << ": " << (r.whole_curve_certified ? "certified" : "NOT certified") << " ("
      << r.boxes << " boxes, " << r.undecided.size() << " undecided)\n";
  if (r.tail)
    s << "  small-b tail (0, " << decimal_up(mp_real(r.tail->b1), 17) << "]: " << (r.tail->certified() ? "stable" : "not certified") << " (Taylor form at b = 0, (ab)^2 delta in " << r.tail->leading_delta << " + b "
      << enclosure_text(r.tail->slope_delta) << ", margin " << enclosure_text(r.tail->margin) << ")\n";
  if (r.large_tail)
    s << "  large-b tail [" << decimal_down(mp_real(r.large_tail->b_from), 17) << ", inf): " << (r.large_tail->certified() ? "stable" : "not certified")
      << " (scaled map in eps = 1/(ab) over [0, " << decimal_up(mp_real(r.large_tail->eps_max), 6) << "], " << r.large_tail->pieces.size() << " piece(s): delta/(ab)^2 in "
      << enclosure_text(r.large_tail->delta_scaled) << ", rho/(ab)^2 in " << enclosure_text(r.large_tail->rho_scaled) << ", margin " << enclosure_text(r.large_tail->margin) << ")\n";
  if (!r.whole_curve)
    s << "endpoints only (brackets around the published values); the rest of the curve is not checked\n";
  for (size_t i = 0; i < r.roots.size(); ++i) {
    const auto& c = r.roots[i];
    s << "  " << (c.kind == curve_fn::delta ? "delta = 0  " : (c.kind == curve_fn::left ? "left end   " : "right end  ")) << "b in " << bracket_display(c, 40)
      << "  exists: " << (c.exists ? "yes" : "NO") << ", unique: " << (c.unique ? "yes" : "NO") << "\n";
  }
  for (const auto& p : r.published) {
    s << "  published " << curve_fn_name(p.pub.side) << " end " << p.pub.printed << ": ";
    if (!p.root) { s << "no certified endpoint to compare with\n"; continue; }
    s << "certified value rounds to " << (p.correctly_rounded ? *p.correctly_rounded : std::string("(undecided)"))
      << (p.published_correctly_rounded ? (*p.published_correctly_rounded ? " = printed (correctly rounded)" : " != printed (the printed digit is refuted)") : "")
      << "; inside the certified section: " << (p.inside_section ? (*p.inside_section ? "yes" : "no") : "undecided") << "; printed - certified in ["
      << p.distance_lo << ", " << p.distance_hi << "]\n";
  }
  for (const auto& sec : r.sections)
    if (sec.cut()) s << "  a section is cut by the range's " << (!sec.left && !sec.right ? "start and end" : (!sec.left ? "start" : "end"))
                    << ": the range " << (!sec.left ? "starts" : "ends") << " inside it\n";
  for (const auto& u : r.undecided) s << "  UNDECIDED box [" << u.lo << ", " << u.hi << "]: " << u.note << "\n";
  if (r.structure != structure_status::fits) s << "  structure: " << structure_note(r) << "\n";
  if (!r.roots.empty()) {
    s << "precision: zeros refined in MPFR from " << r.start_bits << " bits (cap " << r.cap_bits << ") to width <= " << r.width;
    if (!r.tolerance.empty()) s << " (--tol " << r.tolerance << ")";
    s << "\n";
    for (const auto& c : r.roots) s << "  " << curve_fn_name(c.kind) << " near " << decimal_down(c.lo, 10) << ": " << c.stopped_because << "\n";
    for (const auto& c : r.roots)
      if (c.higher_order)
        s << "sixth-order test at the " << curve_fn_name(c.kind) << " end near " << decimal_down(c.lo, 10) << ": " << stability_text(c.higher_order->verdict)
          << " (Delta6 in [" << c.higher_order->value_lo << ", " << c.higher_order->value_hi << "], sgn beta1 " << beta1_sign_text(*c.higher_order) << ")\n";
  }
  s << "time: " << r.seconds << " s\n";
  return s.str();
}

std::string tail_markdown(const small_b_tail& t) {
  std::ostringstream s;
  const std::string b1 = decimal_for_people(t.b1, MPFR_RNDU);  // for people: >= b1 (b1 a power of two: exact)
  s << "**Small-b tail, b in (0, " << b1 << "]: " << (t.certified() ? "stable (certified)" : "not certified") << "**. b = 0 is not a point of the "
    << "model, so the tail is proved in scaled form: Dl = (ab)^2 delta, Dd = (ab)^2 d, De = (ab)^2 e along the curve are analytic at b = 0, "
    << "with the exact values Dl(0) = " << t.leading_delta << ", Dd(0) = De(0) = 0 (the computed enclosures at b = 0, " << enclosure_text(t.at_zero_delta)
    << ", " << enclosure_text(t.at_zero_d) << ", " << enclosure_text(t.at_zero_e) << ", contain them). Over the whole box [0, " << b1
    << "]: Dl' in " << enclosure_text(t.slope_delta) << ", Dd' in " << enclosure_text(t.slope_d) << ", De' in " << enclosure_text(t.slope_e)
    << "; by the mean value theorem -Dl - (Dd^2 + De^2)^(1/2) >= 2 - b1 max(0, Dl'.hi + R) in " << enclosure_text(t.margin)
    << (t.certified() ? " > 0, so delta < 0 and |delta| > rho for every b in the tail" : "") << "."
    << (t.note.empty() ? "" : " (" + t.note + ")") << " The rest of the range is certified box by box.\n\n";
  return s.str();
}

std::string large_tail_markdown(const large_b_tail& t) {
  std::ostringstream s;
  const std::string from = decimal_for_people(t.b_from, MPFR_RNDD);
  s << "**Large-b tail, b in [" << from << ", inf): " << (t.certified() ? "stable (certified)" : "not certified") << "**. b = infinity is not a point of the "
    << "model, so the tail is proved in the variable eps = 1/(ab), 0 < eps <= " << decimal_for_people(t.eps_max, MPFR_RNDU)
    << ": the impact map in the scaled coordinates q = eps^(3/2) X, p + (ab/4) sin q = eps^(1/2) Y is analytic at eps = 0, and so are "
    << "delta/(ab)^2 and rho/(ab)^2, with the exact limits 3/4 and 1/4 (computed at eps = 0: " << enclosure_text(t.at_zero_delta) << ", "
    << enclosure_text(t.at_zero_rho) << "). Over " << t.pieces.size() << (t.pieces.size() == 1 ? " box" : " boxes") << " of eps covering [0, eps_max]: delta/(ab)^2 in "
    << enclosure_text(t.delta_scaled) << ", rho/(ab)^2 in " << enclosure_text(t.rho_scaled) << ", least margin delta/(ab)^2 - rho/(ab)^2 >= "
    << enclosure_text(t.margin) << (t.certified() ? " > 0, so delta > 0 and |delta| > rho for every b in the tail" : "") << "."
    << (t.note.empty() ? "" : " (" + t.note + ")") << "\n\n";
  return s.str();
}

std::string certify_markdown(const certify_result& r) {
  std::ostringstream s;
  s << "# Certificate: instability sections of the resonance curve of region " << r.region << "\n\n";
  s << "Curve: `a b + cot 2a = 0`, branch `(" << 2 * r.region - 1 << ") pi/4 < a < " << r.region << " pi/2`; on it A = 0, lambda = "
    << 2 * r.region - 1 << "/4, n = " << r.n << ". Unstable exactly where |delta| < rho (6.9).\n\n";
  if (r.whole_curve) {
    s << "**Whole curve, b in " << b_range_text(r.range_lo, r.range_hi) << ": " << (r.whole_curve_certified ? "certified" : "not certified")
      << "**: " << r.boxes << " boxes on each of which delta + rho, delta - rho and delta have a certified sign or one simple zero; "
      << r.undecided.size() << " undecided. " << (r.large_tail && r.tail ? "This is the whole curve. " : "Outside this range nothing is claimed. ");
    if (const auto [n, from] = map_route_boxes(r); n > 0)
      s << n << " of the boxes, from b = " << from << " on, are decided by the map route (the exact impact map's normal form enclosed over the box: signs only; doc/tails.md). ";
    s << "Every decided box, with the enclosures that decide it, "
      << "is listed in the JSON certificate (`certificate.boxes.list`); together with the undecided ones they "
      << (r.cover.ok() ? "tile the range exactly (checked on the exact ends)" : "do **not** tile the range") << ". " << (r.tail ? "On the small-b tail" : "At b = " + r.range_lo) << ": "
      << range_end_state_text(r.at_range_lo) << "; " << (r.large_tail ? std::string("on the large-b tail") : "at b = " + r.range_hi) << ": " << range_end_state_text(r.at_range_hi) << ".\n\n";
    if (r.tail) s << tail_markdown(*r.tail);
    if (r.large_tail) s << large_tail_markdown(*r.large_tail);
    for (const auto& sec : r.sections)
      if (sec.cut()) s << "An instability section is **cut by the range**: the range " << (!sec.left ? "starts" : "ends")
                       << " inside it, so its " << (!sec.left ? "left" : "right") << " end lies outside the range and is not certified here.\n\n";
  } else {
    s << "**Endpoints only**: brackets around the published values; the rest of the curve is not checked by this run.\n\n";
  }
  s << "## Zeros (enclosures; existence by certified sign change at exact ends, uniqueness by a derivative enclosure)\n\n";
  s << "| what | b (common digits, then [lower, upper]) | exists | unique | value at lower end | value at upper end | derivative over bracket | bits |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.roots) {
    s << "| " << (c.kind == curve_fn::delta ? "delta = 0" : std::string(curve_fn_name(c.kind)) + " end: " + curve_fn_formula(c.kind) + " = 0") << " | "
      << bracket_display(c, 40) << " | " << (c.exists ? "yes" : "**no**") << " | " << (c.unique ? "yes" : "**no**") << " | "
      << pair_text(c.g_at_lo_lo, c.g_at_lo_hi, 6) << " | " << pair_text(c.g_at_hi_lo, c.g_at_hi_hi, 6) << " | "
      << pair_text(c.derivative_lo, c.derivative_hi, 6) << " | " << c.precision_bits << " |\n";
  }
  if (needs_map(r.witnesses)) {
    s << "\nThe same brackets by the map route (witness `" << witness_text(r.witnesses) << "`: the exact impact map of (1.6)-(1.7), its jets "
      << "and normal form, delta = Im c21/(8a), rho = |c03|/(8a); no quadrature):\n\n| what | value at lower end | value at upper end | sign change | bits |\n|---|---|---|---|---|\n";
    for (const auto& c : r.roots)
      if (c.map)
        s << "| " << curve_fn_name(c.kind) << " near " << decimal_down(c.lo, 10) << " | " << pair_text(c.map->g_at_lo_lo, c.map->g_at_lo_hi, 6) << " | "
          << pair_text(c.map->g_at_hi_lo, c.map->g_at_hi_hi, 6) << " | " << (c.map->sign_change ? "yes" : "**no**") << " | " << c.map->precision_bits << " |\n";
  }
  s << "\nExact bracket ends (hexadecimal, for rechecking): \n\n";
  for (const auto& c : r.roots) s << "- " << curve_fn_name(c.kind) << ": `" << exact_hex(c.lo) << "` .. `" << exact_hex(c.hi) << "`\n";
  s << "\n## Published values\n\n| printed | side | where | certified, rounded to the printed digits | correctly rounded? | inside the certified section? | printed - certified |\n|---|---|---|---|---|---|---|\n";
  for (const auto& p : r.published) {
    s << "| " << p.pub.printed << " | " << curve_fn_name(p.pub.side) << " | " << p.pub.source << " | " << (p.correctly_rounded ? *p.correctly_rounded : "undecided") << " | "
      << (p.published_correctly_rounded ? (*p.published_correctly_rounded ? "yes" : "**no**") : "undecided") << " | "
      << (p.inside_section ? (*p.inside_section ? "yes" : "no") : "undecided") << " | " << pair_text(p.distance_lo, p.distance_hi, 8) << " |\n";
  }
  if (r.higher_order) {
    s << "\n## Section ends decided at sixth order (map route, doc/higher-order.md)\n\n";
    for (const auto& c : r.roots)
      if (c.kind != curve_fn::delta && c.higher_order && c.higher_order->verdict != stability::undecided)
        s << "- " << curve_fn_name(c.kind) << " end, b in " << bracket_display(c, 25) << ": **" << stability_text(c.higher_order->verdict) << "**, so the section is "
          << (c.higher_order->verdict == stability::stable ? "open" : "closed") << " at this end. " << end_criterion_text(*c.higher_order) << ".\n";
  }
  s << "\n## Flagged points: the fourth-order test cannot decide, higher-order terms (sixth order next) are needed\n\n";
  bool any_flagged = false;
  for (const auto& c : r.roots) {
    if (c.kind == curve_fn::delta || (c.higher_order && c.higher_order->verdict != stability::undecided)) continue;
    any_flagged = true;
    s << "- b in " << bracket_display(c, 25) << ": |delta| = rho (end of an instability section)" << (c.higher_order ? "; Delta6 does not decide (order 8 next)" : "") << "\n";
  }
  if (!any_flagged && r.higher_order) s << "None: every end is decided at sixth order.\n";
  s << "\nThe crossings of delta = 0 with the curve are decided at fourth order: on the resonance curve (6.9) applies, and there "
       "|delta| = 0 < rho (certified on the boxes around them, inside an instability section), so the motion is unstable.\n";
  if (!r.undecided.empty()) {
    s << "\n## Undecided boxes\n\n";
    for (const auto& u : r.undecided) s << "- [" << u.lo << ", " << u.hi << "]: " << u.note << "\n";
  }
  s << "\n## What this rests on\n\n- " << model_basis() << ";\n- " << integrand_basis() << ".\n";
  s << "\n## Timings\n\n";
  for (const auto& [step, t] : r.timings) s << "- " << step << ": " << t << " s\n";
  s << "- total: " << r.seconds << " s\n";
  return s.str();
}

}  // namespace diskcert
