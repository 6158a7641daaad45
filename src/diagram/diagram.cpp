// Fig. 3 from certified box chains (see diagram.hpp).
#include "diagram/diagram.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "interval/decimal.hpp"
#include "model/resonance.hpp"
#include "util/parallel.hpp"

namespace diskcert {

namespace {

diagram_point point_of(const imp& a, const mp_real& b_lo, const mp_real& b_hi) {
  diagram_point p;
  p.a_lo = format_lower(a, 20);
  p.a_hi = format_upper(a, 20);
  p.b_lo = decimal_down(b_lo, 20);
  p.b_hi = decimal_up(b_hi, 20);
  p.a = mid_estimate(a);
  p.b = mid_estimate(imp(b_lo, b_hi));
  return p;
}

region_diagram one_region(int l, const diagram_options& o) {
  region_diagram r;
  r.region = l;
  r.border = trace_border(l, o.b_max);
  r.resonance = trace_resonance(l, o.b_max);
  r.delta_zero = trace_delta_zero(l, o.b_max, o.progress, o.cells);
  if (o.progress) o.progress("region " + std::to_string(l) + ": instability sections on the resonance curve");
  certify_options co;
  co.region = l;
  co.range_lo = "0.05";
  std::ostringstream hi;
  hi.precision(17);
  hi << o.b_max;
  co.range_hi = hi.str();
  co.width = 1e-12;
  co.threads = 1;
  r.resonance_certificate = certify_region(co);
  const certify_result& c = r.resonance_certificate;
  r.whole_curve_certified = c.whole_curve_certified;
  r.undecided_boxes = static_cast<int>(c.undecided.size());
  r.certify_seconds = c.seconds;
  precision_guard guard(128);
  const auto at = [&](const certified_root& root) { return point_of(resonance_abscissa<imp>(l, imp(root.lo, root.hi)).a, root.lo, root.hi); };
  for (const auto& root : c.roots)
    if (root.kind == curve_fn::delta && root.exists) r.crossings.push_back(at(root));
  // a section cut by the drawn range ends at the range's end (a point of the curve, not an end)
  const auto end_at = [&](const std::optional<size_t>& i, const mp_real& range_end) {
    return i ? at(c.roots[*i]) : point_of(resonance_abscissa<imp>(l, imp(range_end)).a, range_end, range_end);
  };
  for (const auto& sec : c.sections) {
    const mp_real& b0_exact = sec.left ? c.roots[*sec.left].hi : c.range_lo_exact;
    const mp_real& b1_exact = sec.right ? c.roots[*sec.right].lo : c.range_hi_exact;
    r.sections.emplace_back(end_at(sec.left, c.range_lo_exact), end_at(sec.right, c.range_hi_exact));
    std::vector<diagram_point> pts;
    const double b0 = mid_estimate(imp(b0_exact)), b1 = mid_estimate(imp(b1_exact));
    for (int k = 0; k <= 16; ++k) {
      const double b = b0 + (b1 - b0) * k / 16;
      const imp bb(b);
      pts.push_back(point_of(resonance_abscissa<imp>(l, bb).a, bb.lower(), bb.upper()));
    }
    r.section_points.push_back(pts);
  }
  return r;
}

}  // namespace

diagram_result make_diagram(const diagram_options& o) {
  if (o.regions < 1 || o.regions > 12) throw std::invalid_argument("diagram: regions must be 1..12");
  if (!(o.b_max > 0.1 && o.b_max <= 20)) throw std::invalid_argument("diagram: b_max must be in (0.1, 20]");
  if (o.cells < 4 || o.cells > 4096) throw std::invalid_argument("diagram: cells must be in 4..4096");
  const auto t0 = std::chrono::steady_clock::now();
  diagram_result d;
  d.options = o;
  d.regions.resize(o.regions);
  parallel_for(o.regions, o.threads, [&](size_t i) { d.regions[i] = one_region(static_cast<int>(i) + 1, o); });
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

plane_shading shading_of(const plane_result& read, const std::string& source) {
  plane_result r = read;
  plane_tally(r);  // counts, areas, verdict and the order of the boxes, from the boxes (a certificate read back has only those)
  plane_shading p;
  p.region = r.options.region;
  p.source = source;
  p.eta = r.options.eta;
  p.b_min = r.options.b_min;
  p.b_max = r.options.b_max;
  p.certified = r.certified;
  for (plane_kind k : {plane_kind::stable, plane_kind::resonance}) {
    p.boxes += r.count[static_cast<size_t>(k)];
    p.area = (idouble(p.area) + idouble(r.area[static_cast<size_t>(k)])).upper();
  }
  p.rects = plane_columns(r.boxes, plane_kind_bit(plane_kind::stable) | plane_kind_bit(plane_kind::resonance));
  return p;
}

}  // namespace diskcert
