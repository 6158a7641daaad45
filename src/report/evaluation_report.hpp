#pragma once
// The text renderings of one evaluation, of its map block, of both routes side by side and of the --tol
// ladder, for `eval` and `physical` (their JSON is records/evaluation_record.hpp, records/map_record.hpp).
#include <cmath>
#include <sstream>
#include <string>

#include "records/evaluation_record.hpp"
#include "records/map_record.hpp"

namespace diskcert {

template <class I>
inline std::string evaluation_text(const evaluation<I>& ev, unsigned want, double seconds) {
  std::ostringstream s;
  s << "diskcert eval: " << (ev.on_resonance_curve ? "resonance curve of region " : "point in region ") << ev.region;
  if (ev.n) s << ", n = " << *ev.n;
  s << "\narithmetic: " << interval_traits<I>::name << ", " << interval_traits<I>::precision() << " bits\n";
  s << "all values are rigorous enclosures: common digits, then [lower, upper] continuations\n";
  s << "  b       " << enclosure_display(*ev.b) << "\n";
  for (const auto& [name, q] : quantity_names()) {
    const auto* f = field(ev, q);
    if (f && f->has_value() && ((want & q) || q == q_a || (q == q_A && !ev.lambda))) {
      std::string pad = name;
      pad.resize(8, ' ');
      s << "  " << pad << enclosure_display(**f) << "\n";
    }
  }
  if (ev.stability_margin && (want & (q_delta | q_rho))) s << "  |delta|-rho " << enclosure_display(*ev.stability_margin) << "\n";
  const bool decided = ev.verdict != stability::not_asked;
  s << "verdict: " << (decided ? stability_text(ev.verdict) : "not determined by the quantities asked for");
  if (decided) s << " (" << ev.verdict_reason << ")";
  s << "\n";
  if (ev.integrals_done) {
    s << "quadrature: " << ev.quad.panels << " panels, " << ev.quad.evaluations << " node evaluations";
    if (!ev.node_arithmetic.empty()) s << ", node sums in " << ev.node_arithmetic;
    s << "\n";
  }
  s << "time: " << seconds << " s\n";
  return s.str();
}

template <class I>
std::string map_text(const map_evaluation<I>& m) {
  std::ostringstream s;
  s << "map route: impact map jets of degree " << m.degree << " (" << m.newton_steps << " Newton steps for the impact time), "
    << "Birkhoff normal form" << (m.nf && m.nf->resonance ? " at 1:" + std::to_string(m.nf->resonance) : std::string()) << "\n";
  if (m.nf)
    for (const auto& t : m.nf->terms)
      s << "  c" << t.j << t.k << "     re " << enclosure_display(t.c.re) << "\n           im " << enclosure_display(t.c.im) << "\n";
  s << "  delta = Im c21 / (8a)" << (m.ev.rho ? ", rho = |c03| / (8a)" : "") << "\n";
  return s.str();
}

// The --tol ladder for people: one line per precision tried, then whether T was met.
inline std::string tolerance_text(const json::value& t) {
  if (!t.find("ladder")) return "";
  std::ostringstream s;
  s << "tolerance " << *t.find("requested")->as_string() << ": " << *t.find("stopped_because")->as_string() << "\n";
  for (const json::value& rung : *t.find("ladder")->as_array()) {
    s << "  " << *rung.find("precision_bits")->as_integer() << " bits: ";
    if (const json::value* f = rung.find("failed")) s << "could not finish (" << *f->as_string() << ")\n";
    else {
      const double w = *rung.find("log2_worst_radius_estimate")->as_number();
      s << "largest radius ~ " << (std::isfinite(w) ? "2^" + std::to_string(std::lround(w)) : std::string("0")) << " (estimate), "
        << *rung.find("seconds")->as_number() << " s\n";
    }
  }
  return s.str();
}

// --route both for people: the paper route's evaluation, the map route's enclosures of the same invariants
// beside it (a disjoint pair is marked: a defect in one route), its verdict and normal form, and whether
// the routes agree.
template <class I>
std::string routes_text(const evaluation<I>& paper, const map_evaluation<I>& m, unsigned want, double seconds, double map_seconds) {
  std::ostringstream s;
  s << evaluation_text(paper, want, seconds) << "the same invariants by the map route:\n";
  for (const auto& [name, x, y] : route_pairs(paper, m.ev)) {
    std::string pad = name;
    pad.resize(8, ' ');
    s << "  " << pad << enclosure_display(y) << (boost::numeric::overlap(x, y) ? "" : "   DISJOINT from the paper route") << "\n";
  }
  s << "  verdict " << stability_text(m.ev.verdict) << "\n" << map_text(m) << "routes agree: " << (routes_agree(paper, m.ev) ? "yes" : "NO") << " (" << map_seconds << " s)\n";
  return s.str();
}

// --route scaled for people (after the quantities): eps, delta/(ab)^2, rho/(ab)^2, and the direct map route
// beside them where it evaluates the point too.
template <class I>
std::string scaled_text(const scaled_evaluation<I>& sc, const map_evaluation<I>* m) {
  std::ostringstream s;
  s << "scaled form in eps = 1/(ab) (the impact map in scaled coordinates, jets of degree " << sc.degree << ", normal form at 1:4):\n"
    << "  eps     " << enclosure_display(sc.eps) << "\n  delta/(ab)^2  " << enclosure_display(sc.delta_scaled) << "\n  rho/(ab)^2    "
    << enclosure_display(sc.rho_scaled) << "\n";
  if (!m) return s.str() + "the direct map route cannot evaluate this point in this arithmetic (its cancellations grow like (ab)^2; try --prec)\n";
  s << "the same invariants by the direct map route:\n";
  for (const auto& [name, x, y] : route_pairs(sc.ev, m->ev)) {
    std::string pad = name;
    pad.resize(8, ' ');
    s << "  " << pad << enclosure_display(y) << (boost::numeric::overlap(x, y) ? "" : "   DISJOINT from the scaled form") << "\n";
  }
  s << "routes agree: " << (routes_agree(sc.ev, m->ev) ? "yes" : "NO") << "\n";
  return s.str();
}

}  // namespace diskcert
