// Iterating the exact map in double precision (see simulate.hpp).
#include "map/simulate.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "interval/interval.hpp"
#include "map/impact_map.hpp"
#include "model/evaluate.hpp"
#include "model/first_approximation.hpp"
#include "util/parallel.hpp"

namespace diskcert {

namespace {
simulation_orbit run_orbit(double a, double b, double phi, const simulation_options& o) {
  simulation_orbit r;
  r.phi = phi;
  double q = o.amplitude * std::cos(phi), p = o.amplitude * std::sin(phi) / 4;
  const long every = std::max<long>(1, o.iterates / std::max(1, o.samples));
  for (long n = 1; n <= o.iterates; ++n) {
    std::tie(q, p) = impact_map_point(a, b, q, p);
    const double r_now = std::hypot(q, 4 * p);
    r.max_amplitude = std::max(r.max_amplitude, r_now);
    if (n % every == 0 || r_now > 1) r.samples.push_back({n, r.max_amplitude});
    if (r_now > 1) {
      r.escaped_at = n;
      break;
    }
  }
  return r;
}
}  // namespace

simulation_result simulate_map(const simulation_options& o) {
  if (!(o.b > 0) || !(o.amplitude > 0) || o.iterates < 1 || o.directions < 1) throw std::invalid_argument("simulate: b, amplitude, iterates and directions must be > 0");
  const auto t0 = std::chrono::steady_clock::now();
  simulation_result res;
  res.options = o;
  res.b = o.b;
  if (o.a) {
    res.a = *o.a;
  } else {
    const evaluation<idouble> ev = evaluate_resonant<idouble>(o.region, idouble(o.b), q_a);
    res.a = mid_estimate(*ev.a);
  }
  for (int k = 0; k < o.directions; ++k) {
    res.orbits.push_back(run_orbit(res.a, res.b, 2 * M_PI * k / o.directions, o));
    res.growth_factor = std::max(res.growth_factor, res.orbits.back().max_amplitude / o.amplitude);
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

std::vector<simulation_result> simulate_sweep(const simulation_options& o, double b_lo, double b_hi, int points, int threads) {
  if (!(b_lo > 0 && b_lo < b_hi) || points < 2 || o.a) throw std::invalid_argument("simulate: a sweep needs 0 < b_lo < b_hi, >= 2 points and no fixed a");
  std::vector<simulation_result> rs(static_cast<size_t>(points));
  parallel_for(rs.size(), threads, [&](size_t k) {
    simulation_options ok = o;
    ok.b = k + 1 == rs.size() ? b_hi : b_lo + (b_hi - b_lo) * static_cast<double>(k) / (points - 1);
    rs[k] = simulate_map(ok);
  });
  return rs;
}

}  // namespace diskcert
