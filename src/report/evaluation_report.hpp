#pragma once
// The text renderings of one evaluation and of its map block, for `eval` and `physical` (their JSON is
// records/evaluation_record.hpp, records/map_record.hpp).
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

}  // namespace diskcert
