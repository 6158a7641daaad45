#pragma once
// Numerical evidence, not a proof: the exact impact map (map/impact_map.hpp, impact_map_point) iterated
// in IEEE double precision, round to nearest, from small initial tilts.
//
// simulate_map(o): from `directions` initial points (x1, x2) = amplitude (cos phi, sin phi) in the
// paper's variables at v = 0 (q = x1, p = x2 / 4), phi = 2 pi k / directions, iterates the map `iterates`
// times (or until |(x1, x2)| > 1), and records for each orbit the largest |(x1, x2)| reached.  The growth
// factor is the largest of these divided by the amplitude.  Nothing here is an enclosure; the numbers
// illustrate what the certificates prove (doc/higher-order.md).
#include <optional>
#include <string>
#include <vector>

namespace diskcert {

struct simulation_options {
  int region = 1;
  double b = 1;
  std::optional<double> a;  // default: the point of the resonance curve of the region at b
  double amplitude = 0.01;
  long iterates = 10000;
  int directions = 24;
  int samples = 200;  // points kept per orbit for the plot (every iterates/samples steps)
};

struct simulation_orbit {
  double phi = 0;
  double max_amplitude = 0;
  long escaped_at = -1;  // first iterate with |(x1, x2)| > 1, or -1
  std::vector<std::pair<long, double>> samples;  // (iterate, running maximum of |(x1, x2)|)
};

struct simulation_result {
  simulation_options options;
  double a = 0, b = 0;
  std::vector<simulation_orbit> orbits;
  double growth_factor = 0;
  double seconds = 0;
};

simulation_result simulate_map(const simulation_options& o);

// A sweep in b: simulate_map at `points` values of b evenly spaced on [b_lo, b_hi] (both ends included;
// points >= 2, 0 < b_lo < b_hi), each on the resonance curve of o.region (o.a must be empty) with o's
// other options, in order of b, over `threads` threads (the result does not depend on them).
std::vector<simulation_result> simulate_sweep(const simulation_options& o, double b_lo, double b_hi, int points, int threads);

}  // namespace diskcert
