#include "verify/large_b_plane.hpp"

#include <cmath>
#include <stdexcept>

#include "autodiff/dual.hpp"
#include "interval/sign.hpp"
#include "map/map_normal_form.hpp"
#include "map/scaled_map.hpp"
#include "util/parallel.hpp"

namespace diskcert {

large_b_chart large_b_chart_of(int region, double b_from) {
  if (region < 1 || region > 1000) throw std::invalid_argument("the large-b chart: region must be in 1..1000");
  if (!(std::isfinite(b_from) && b_from >= large_b_plane_from)) throw std::invalid_argument("the large-b chart starts at b >= 20");
  large_b_chart c;
  c.region = region;
  c.b_from = b_from;
  c.beta = idouble(0, (idouble(1) / idouble(b_from)).upper());
  return c;
}

namespace {
// (eps, tau) over the box (beta, t): tau = t - 1 (exact at double ends in [1, 2], checked), a the larger
// root of a^2 - (l pi/2) a + beta tau = 0, eps = beta / a.  T: idouble, or dual<idouble> in tau's direction.
template <class T>
struct chart_point {
  T eps, tau;
};
template <class T>
chart_point<T> chart_variables(int region, const idouble& beta, const T& t) {
  const idouble& tv = value_part(t);
  if (!(tv.lower() >= 1 && tv.upper() <= 2 && beta.lower() >= 0)) throw std::domain_error("the large-b chart: t = 1 + tau must lie in [1, 2], 1/b >= 0");
  const T tau = t - idouble(1);
  const idouble h = idouble(region) * constant_pi<idouble>() / idouble(2);
  const T a = (sqrt(sq(h) - idouble(4) * beta * tau) + h) / T(2);
  return {T(beta) / a, tau};
}

// delta/(ab)^2 over the box.  1:4 kept: c21 is the same for every conjugacy that normalises degree 2
// (map_normal_form.hpp), and the boxes next to A = 0 need no divisor near 0.
template <class T>
T scaled_delta(int region, const idouble& beta, const T& t) {
  const chart_point<T> p = chart_variables(region, beta, t);
  const scaled_map_jets<T> m = scaled_band_map<T>(region, p.eps, p.tau, 3);
  const map_normal_form<T> nf = normalise_map(m.X1, m.Y1, 4);
  return nf.c(2, 1).im / (T(8) * m.a);
}
}  // namespace

idouble large_b_chart_functions::first_approximation(const idouble& beta, const idouble& t) const {
  const chart_point<idouble> p = chart_variables(region, beta, t);
  const idouble x = idouble(2) * p.eps * p.tau;
  const idouble sigma((region % 2 == 0) ? 1 : -1);
  return sigma * (cos(x) - idouble(2) * p.tau * sinc_enclosure(x));
}

// The value over the box; where it has no sign, d/dtau over the box (dual numbers through the band map:
// what lets the zero curve's boxes be decided) and the widths over the box's two middle segments, which
// estimate which variable to cut (plane_bnb.hpp: for the cuts only).  d/d(1/b) is not claimed (whole).
plane_enclosure<idouble> large_b_chart_functions::delta(const idouble& beta, const idouble& t) const {
  const idouble v = scaled_delta(region, beta, t);
  plane_enclosure<idouble> e{v, idouble::whole(), idouble::whole(), v};
  if (certain_sign(v) != 0) return e;
  try {
    e.db = delta_tau_slope(beta, t);
    e.at_mid = scaled_delta(region, idouble(boost::numeric::median(beta)), idouble(boost::numeric::median(t)));
    e.share_a = width(scaled_delta(region, beta, idouble(boost::numeric::median(t))));
    e.share_b = width(scaled_delta(region, idouble(boost::numeric::median(beta)), t));
  } catch (const std::exception&) {
  }
  return e;
}

idouble large_b_chart_functions::delta_tau_slope(const idouble& beta, const idouble& t) const {
  return scaled_delta(region, beta, dual<idouble>(t, idouble(1))).d;
}

idouble large_b_chart_functions::delta_edge(const idouble& beta, const idouble& t) const { return scaled_delta(region, beta, t); }

plane_bnb_options large_b_chart_options(double eta, long max_boxes) {
  plane_bnb_options o;
  o.eta = eta;
  o.min_a_width = 1e-9;
  o.min_b_rel_width = 1e-9;
  o.boundary_a_width = 0x1p-9;
  o.boundary_b_rel_width = chart_border_tau / 2;  // relative to t <= 2
  o.max_boxes = max_boxes;
  return o;
}

void large_b_tally(plane_large_b& r) {
  order_and_count(r.boxes, r.count, r.area);
  r.chains = zero_curve_chains(r.boxes);
  r.certified = plane_verdict(r.count, r.chains);
}

std::optional<size_t> first_unproved_chart_box(const plane_large_b& r, double eta, int threads) {
  const large_b_chart_functions f{r.chart.region};
  std::vector<char> ok(r.boxes.size(), 0);
  const plane_bnb_options o = large_b_chart_options(eta, 0);
  parallel_for(r.boxes.size(), threads, [&](size_t k) { ok[k] = detail::verify_plane_box(f, r.boxes[k], o); });
  for (size_t k = 0; k < ok.size(); ++k)
    if (!ok[k]) return k;
  return std::nullopt;
}

}  // namespace diskcert
