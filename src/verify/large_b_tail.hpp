#pragma once
// The large-b tail of a resonance curve: |delta| > rho (orbital stability by (6.9)) for every b in
// [b_from, infinity), proved in the variable eps = 1/(ab) by the scaled impact map (map/scaled_map.hpp).
//
// Along the curve of region l, eps = 1/(a(b) b) decreases strictly from eps(b_from) to 0 as b grows to
// infinity (a(b) increases on the branch: da/db = a / (2/sin^2 2a - b) > 0, and 2/sin^2 2a - b =
// 2 + 2 (ab)^2 - b > 0 for a > 1/4), so {b >= b_from} is {0 < eps <= eps(b_from)} and
//     eps(b_from) <= eps_max := 1/(a_lo b_from)   (rounded up),
// a_lo a lower bound of a(b_from): the lower end of its interval-Newton enclosure (model/resonance.hpp),
// or (2l-1) pi/4, the branch's left end, when that enclosure fails.
//
// The form.  The scaled map's jets are analytic in eps on [0, 1/2] (no division by eps), so its normal
// form, evaluated in intervals over an eps box E, encloses
//     delta_s(eps) = delta / (ab)^2 = Im c21' / (8a),   rho_s(eps) = rho / (ab)^2 = |c03'| / (8a)
// for every eps in E: a Taylor form in eps of every order at once, its remainder the enclosure's width.
// At eps = 0 the exact values are delta_s = 3/4, rho_s = 1/4 (doc/tails.md derives them); the enclosures
// computed at eps = 0 must contain them, else the tail is refused (limit_mismatch).  On each piece E of
// a cover of [0, eps_max] the margin delta_s.lo - rho_s.hi (rounded down) must be > 0: then delta > 0 and
// |delta| > rho for every b >= b_from.  The cover starts as [0, eps_max] and a piece whose margin is not
// certainly positive is bisected, to depth large_tail_depth (8): that is the search (large_b_tail_from).  The
// decision (decide_large_tail) takes the pieces' ends as given, checks that they tile [0, eps_max] exactly and
// decides each piece again: the checker runs it on the pieces a certificate lists, and runs no bisection.
#include <string>
#include <vector>

#include "interval/interval.hpp"
#include "map/scaled_map.hpp"

namespace diskcert {

enum class large_tail_status { certified, limit_mismatch, margin_not_positive, pieces_do_not_tile, evaluation_failed };
const char* large_tail_status_text(large_tail_status s);

struct large_tail_piece {
  double eps_lo = 0, eps_hi = 0;          // the piece [eps_lo, eps_hi] of [0, eps_max], exact doubles
  idouble delta_scaled{0}, rho_scaled{0};  // delta/(ab)^2 and rho/(ab)^2 over the piece
  idouble margin{0};                       // delta_scaled.lo - rho_scaled.hi, enclosed
};

struct large_b_tail {
  int region = 0;
  double b_from = 0;                      // the tail is [b_from, infinity); b_from a double > 0
  double a_lo = 0;                        // the lower bound of a(b_from) used
  double eps_max = 0;                     // >= 1/(a(b_from) b_from), a double
  double limit_delta = 0.75, limit_rho = 0.25;  // the exact limits at eps = 0 the form is checked against
  idouble at_zero_delta{0}, at_zero_rho{0};     // computed at eps = 0
  std::vector<large_tail_piece> pieces;   // a cover of [0, eps_max], in order
  idouble delta_scaled{0}, rho_scaled{0}, margin{0};  // hulls over the pieces (margin: the least)
  int degree = 3;                         // of the jets
  large_tail_status status = large_tail_status::evaluation_failed;
  std::string note;
  double seconds = 0;
  bool certified() const { return status == large_tail_status::certified; }
};

inline constexpr int large_tail_depth = 8;

// The tail [b_from, infinity) of region l's curve (b_from > 0 a double), in double intervals.  limit_delta
// and limit_rho are the exact values the computation at eps = 0 is checked against (3/4, 1/4: the
// mathematics), depth the bisection's (large_tail_depth); the tests pass others to see them refused.
large_b_tail large_b_tail_from(int l, double b_from, double limit_delta = 0.75, double limit_rho = 0.25, int depth = large_tail_depth);

// The decision on given pieces: from t.region, t.b_from, t.limit_delta, t.limit_rho and the ends of t.pieces
// (eps_lo, eps_hi), it computes a_lo, eps_max, the enclosures at eps = 0, every piece's enclosures and margin,
// the hulls, and sets t.status and t.note (pieces_do_not_tile unless the pieces tile [0, eps_max] exactly,
// limit_mismatch, margin_not_positive unless every piece's margin is certainly positive).  t.seconds is
// not touched.
void decide_large_tail(large_b_tail& t);

}  // namespace diskcert
