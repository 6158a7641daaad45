#pragma once
// From a physical disk to the paper's parameters, (4.8).
//
// Vertical spin axis (angular velocity omega2 = W):  a = omega2 (2h/g)^(1/2),  b = 4g / (omega2^2 R).
// Horizontal axis (omega1 = W): by the paper's closing note the Hamiltonian is the vertical one with
// omega2 replaced by 2 omega1, so omega2 = 2W in the same formulas.
// physical_parameters<I>(R, W, axis, h, g) returns enclosures of a and b for every (R, W, h, g) in
// the boxes (all > 0), in SI units (m, rad/s, m, m/s^2).
#include <stdexcept>

namespace diskcert {

enum class spin_axis { vertical, horizontal };
inline const char* spin_axis_text(spin_axis a) { return a == spin_axis::vertical ? "vertical" : "horizontal"; }

template <class I>
struct physical_point {
  I omega2, a, b;
};

template <class I>
physical_point<I> physical_parameters(const I& R, const I& W, spin_axis axis, const I& h, const I& g) {
  for (const I* x : {&R, &W, &h, &g})
    if (!(x->lower() > 0)) throw std::invalid_argument("physical parameters: R, W, h and g must be > 0");
  physical_point<I> p;
  p.omega2 = axis == spin_axis::vertical ? W : I(2) * W;
  p.a = p.omega2 * sqrt(I(2) * h / g);
  p.b = I(4) * g / (p.omega2 * p.omega2 * R);
  return p;
}

}  // namespace diskcert
