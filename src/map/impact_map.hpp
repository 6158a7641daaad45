#pragma once
// The exact impact-to-impact map of the physical model, (1.6)-(1.7) alone, as Taylor jets.
//
// Units m = R = omega2 = 1 (alpha = 1, beta = 0): g = b/4, h = a^2 b/8 (4.8).  Free flight, in the
// height z of the centre and the tilt q (theta = pi/2 + q), velocities from (1.4)-(1.5):
//   z(t) = z0 + zd0 t - g t^2/2                       (the centre is ballistic)
//   s(t) = sin q(t) = s0 cos(W t) + (sd0 / W) sin(W t),   W^2 = qd^2 + 1/cos^2 q  (constant)
// (with beta = 0 the disk's angular velocity is perpendicular to its axis, so the axis turns
// uniformly about the fixed angular momentum at rate W; equivalently, d^2/dt^2 sin q = -W^2 sin q
// with W^2 = 8 x (the energy of the tilt) constant: doc/map-route.md derives it line by line).
// The section is "just after an impact": zeta = z - cos q = 0 and zeta' > 0.  Its coordinates are
// (q, p), p = qd/4 - sin q zd the momentum (1.4); P is the map (q0, p0) -> (q1, p1) to the next impact
// on the energy level of the periodic bounce, E = g h + 1/8 + g.  Given (q0, p0):
//   zd0 : the root with zeta' = (1 + 4 s0^2) zd0 + 4 s0 p0 > 0 of
//         (1/2 + 2 s0^2) zd0^2 + 4 p0 s0 zd0 + 2 p0^2 + (1/(8 c0^2) - 1/8) + g (c0 - 1) - g h = 0
//   qd0 = 4 (p0 + s0 zd0),  sd0 = c0 qd0,  W = (qd0^2 + 1/c0^2)^(1/2)
//   T   : the next impact, z(T)^2 + s(T)^2 - 1 = 0 near the unperturbed flight time tau = 2a,
//         solved by Newton's method in jets from T = tau (below);
//   q1 = arcsin s(T),  qd1 = s'(T) / cos q1,  zd1 = zd0 - g T,  p1 = qd1/4 - s1 zd1.
// The impact (1.7) changes p_zeta only and keeps q, p: it is the other root of the energy in
// p_zeta, so the post-impact point of the next step is (q1, p1) itself.
//
// Area.  P preserves dq ^ dp: it is the return map of a Hamiltonian flow to the section zeta = 0 on an
// energy level (the restriction of dq ^ dp + dzeta ^ dp_zeta to zeta = 0 is dq ^ dp), and the impact is
// the identity on (q, p).  At v = 0 the paper's variables are x1 = q, x2 = 4 p (Section 3 with zeta = 0
// and (4.3)): area in (x1, x2) is 4 times area in (q, p), the valency 4/(m R^2 omega2).
//
// Newton in jets.  With F(T) = z(T)^2 + s(T)^2 - 1 and T_{k+1} = T_k - F(T_k)/F'(T_k) evaluated in the
// truncated ring, the error e_k = T_k - T satisfies e_{k+1} = O(e_k^2) (F' has constant term
// -2 zd* = -ab/2 != 0).  e_0 = tau - T has no constant term (T = tau at (q0, p0) = 0), so e_k has
// order >= 2^k and after ceil(log2(D + 1)) steps e_k = 0 in the ring of degree D: the iteration is
// exact after finitely many steps, and each step, evaluated in intervals on an enclosure of the exact
// iterate, encloses the next exact iterate.  The iteration runs on dT = T - tau, whose constant term
// is exactly 0 (F(tau) = 0 at the fixed point), so it is reset to 0 after each step.
//
// Symmetry.  (q, p, zeta, p_zeta) -> (-q, -p, zeta, p_zeta) maps solutions of (1.6) to solutions (sin q p,
// sin^2 q, cos q are invariant) and keeps the impact law (1.7) and the section: P(-q, -p) = -P(q, p), so
// every coefficient of even degree is exactly 0.  With odd = true (the default) they are set to 0
// exactly; with odd = false they are computed (tests check that their enclosures contain 0).
//
// Guarantee: impact_map<I>(a, b, D) returns jets (q1, p1) in (q0, p0), weights 1, 1, degree D, whose
// coefficients enclose the exact Taylor coefficients of P at the fixed point (0, 0) for every (a, b)
// in the boxes (a > 0, b > 0); the constant terms are exactly 0 (the periodic bounce is a fixed point).
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "autodiff/jet.hpp"
#include "interval/interval.hpp"

namespace diskcert {

// The (q0, p0) jet space of degree D.
inline const jet_space& map_space(int degree) { return jet_space::get({1, 1}, degree); }

template <class I>
struct impact_map_jets {
  jet<I> q1, p1;     // P(q0, p0)
  jet<I> T;          // the flight time to the next impact
  int newton_steps;  // ceil(log2(D + 1))
};

namespace detail {
// The formulas of the flight, once, for J = jet<I> (coefficients enclosed) and J = double (a point of
// the map, numerical: map/simulate.hpp), with S the scalar type (I or double).
inline double reciprocal(double x) { return 1 / x; }
using std::asin;
using std::cos;
using std::sin;
using std::sqrt;

// The flight from (q0, p0): everything T-independent.  The periodic bounce leaves the plane with
// zd* = (2 g h)^(1/2) = g tau / 2 (= ab/4 in the model's units) and lands after tau, so that
//   zd* tau - g tau^2 / 2 = 0  and  zd* - g tau = -zd*  exactly.
// The flight is written relative to it: zd0 = zd* + dzd, T = tau + dT, and
//   z(T) = c0 + dzd T - zd* dT - (g/2) dT^2,   z'(T) = -zd* + dzd - g dT,
// where the direct z = c0 + zd0 T - g T^2/2 subtracts two terms of size a^2 b: over a thick b-box
// their enclosures (width ~ a^2 |B|) do not cancel, and at |B| ~ 1 the impact time's Newton step
// divided by an enclosure of 0.  dzd is the small root of A2 x^2 + M x + K = 0 (the energy equation
// for zd* + x; A2 zd*^2 + C = zd*^2/2 - g h = 0 exactly, so K has no constant term), in the form
// -2K / (M + (M^2 - 4 A2 K)^(1/2)) that does not cancel either.
template <class J, class S>
struct flight_start {
  J s0, c0, dzd, zd0, sd0, W;
  S g, tau, zds;  // gravity, the unperturbed flight time, zd*
};

template <class J, class S>
flight_start<J, S> start_of_flight(const S& g, const S& tau, const J& q0, const J& p0) {
  flight_start<J, S> f;
  f.g = g;
  f.tau = tau;
  f.zds = g * tau / S(2);
  f.s0 = sin(q0);
  f.c0 = cos(q0);
  const J A2 = S(1) / S(2) + f.s0 * f.s0 * S(2);
  const J M = (S(1) + f.s0 * f.s0 * S(4)) * f.zds + p0 * f.s0 * S(4);
  const J K = f.s0 * f.s0 * (f.zds * f.zds * S(2)) + p0 * f.s0 * (f.zds * S(4)) + p0 * p0 * S(2) +
              (reciprocal(f.c0 * f.c0 * S(8)) - S(1) / S(8)) + (f.c0 - S(1)) * f.g;
  f.dzd = -(K * S(2)) / (M + sqrt(M * M - A2 * K * S(4)));
  f.zd0 = f.dzd + f.zds;
  const J qd0 = (p0 + f.s0 * f.zd0) * S(4);
  f.sd0 = f.c0 * qd0;
  f.W = sqrt(qd0 * qd0 + reciprocal(f.c0 * f.c0));
  return f;
}

// z(T), s(T) and their T-derivatives at T = tau + dT.
template <class J>
struct flight_at {
  J z, zd, s, sd;
};
template <class J, class S>
flight_at<J> flight_state(const flight_start<J, S>& f, const J& dT) {
  const J T = dT + f.tau;
  const J WT = f.W * T, cw = cos(WT), sw = sin(WT);
  flight_at<J> r;
  r.z = f.c0 + f.dzd * T - dT * f.zds - dT * dT * (f.g / S(2));
  r.zd = f.dzd - dT * f.g - f.zds;
  r.s = f.s0 * cw + f.sd0 * sw / f.W;
  r.sd = f.sd0 * cw - f.s0 * f.W * sw;
  return r;
}

// One Newton step for the impact time T = tau + dT, F(T) = z^2 + s^2 - 1; returns the next dT.
template <class J, class S>
J newton_step(const flight_start<J, S>& f, const J& dT) {
  const flight_at<J> x = flight_state(f, dT);
  return dT - (x.z * x.z + x.s * x.s - S(1)) / ((x.z * x.zd + x.s * x.sd) * S(2));
}

// (q1, p1) at the impact: q1 = arcsin s, p1 = s'/(4 cos q1) - s z'.
template <class J, class S>
std::pair<J, J> end_of_flight(const flight_at<J>& x) {
  return {asin(x.s), x.sd / sqrt(S(1) - x.s * x.s) / S(4) - x.s * x.zd};
}
}  // namespace detail

// `gravity` replaces g = b/4 (with h = a^2 b/8 kept): a deliberately wrong model, for tests only.
template <class I>
impact_map_jets<I> impact_map(const I& a, const I& b, int degree, const I* gravity = nullptr, bool odd = true) {
  if (!(a.lower() > 0 && b.lower() > 0)) throw std::invalid_argument("impact_map: a and b must be > 0");
  const jet_space& S = map_space(degree);
  const jet<I> q0 = jet<I>::variable(S, 0), p0 = jet<I>::variable(S, 1);
  const I g = gravity ? *gravity : b / I(4), h = a * a * b / I(8);
  // tau = 2 (2h/g)^(1/2) = 2a exactly in the model's units
  const I tau = gravity ? I(2) * sqrt(I(2) * h / g) : I(2) * a;
  const detail::flight_start<jet<I>, I> f = detail::start_of_flight(g, tau, q0, p0);
  impact_map_jets<I> m;
  m.newton_steps = 0;
  while ((1 << m.newton_steps) < degree + 1) ++m.newton_steps;
  jet<I> dT(S, I(0));
  for (int k = 0; k < m.newton_steps; ++k) {
    dT = detail::newton_step(f, dT);
    dT[0] = I(0);
  }
  m.T = dT + tau;
  std::tie(m.q1, m.p1) = detail::end_of_flight<jet<I>, I>(detail::flight_state(f, dT));
  m.q1[0] = I(0);  // the fixed point: exactly 0
  m.p1[0] = I(0);
  if (odd)
    for (int k = 0; k < S.size(); ++k)
      if (S.weight(k) % 2 == 0) m.q1[k] = m.p1[k] = I(0);
  return m;
}

// One point of the map in double precision, round to nearest: numerical, not an enclosure (for
// simulations labelled as evidence).  The impact time by Newton's method from 2a until the step is
// below 1e-15 T (at most 60 steps; std::runtime_error if it does not settle, or if the disk cannot leave
// the plane from (q0, p0) on this energy level).
inline std::pair<double, double> impact_map_point(double a, double b, double q0, double p0) {
  const double tau = 2 * a;
  const detail::flight_start<double, double> f = detail::start_of_flight(b / 4, tau, q0, p0);
  if (!std::isfinite(f.zd0)) throw std::runtime_error("impact_map_point: no post-impact velocity on this energy level");
  double dT = 0;
  for (int k = 0;; ++k) {
    const double next = detail::newton_step(f, dT);
    if (!std::isfinite(next) || k > 60) throw std::runtime_error("impact_map_point: the impact time does not settle");
    const bool done = std::fabs(next - dT) <= 1e-15 * tau;
    dT = next;
    if (done) break;
  }
  return detail::end_of_flight<double, double>(detail::flight_state(f, dT));
}

}  // namespace diskcert
