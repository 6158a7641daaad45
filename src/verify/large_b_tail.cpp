#include "verify/large_b_tail.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "interval/sign.hpp"
#include "map/map_normal_form.hpp"
#include "map/scaled_map.hpp"
#include "model/resonance.hpp"

namespace diskcert {

const char* large_tail_status_text(large_tail_status s) {
  switch (s) {
    case large_tail_status::certified: return "certified";
    case large_tail_status::limit_mismatch: return "limit_mismatch";
    case large_tail_status::margin_not_positive: return "margin_not_positive";
    case large_tail_status::pieces_do_not_tile: return "pieces_do_not_tile";
    case large_tail_status::evaluation_failed: return "evaluation_failed";
  }
  return "";
}

namespace {

// eps_max >= 1/(a(b_from) b_from), with the a_lo it used.
void bound_eps(large_b_tail& t) {
  const idouble b(t.b_from);
  idouble a_lo = idouble(2 * t.region - 1) * constant_pi<idouble>() / idouble(4);  // the branch's left end
  try {
    const resonance_root<idouble> r = resonance_abscissa<idouble>(t.region, b);
    if (r.a.lower() > a_lo.lower()) a_lo = idouble(r.a.lower());
  } catch (const std::exception&) {
  }
  t.a_lo = a_lo.lower();
  t.eps_max = (idouble(1) / (idouble(t.a_lo) * b)).upper();
}

// The piece [lo, hi]: its enclosures and margin; true when the margin is certainly positive.
bool decide_piece(int l, int degree, large_tail_piece& p) {
  const scaled_invariants<idouble> v = scaled_curve_invariants<idouble>(l, idouble(p.eps_lo, p.eps_hi), degree);
  p.delta_scaled = v.delta_scaled;
  p.rho_scaled = v.rho_scaled;
  p.margin = idouble(v.delta_scaled.lower()) - idouble(v.rho_scaled.upper());
  return certainly_positive(p.margin);
}

// Bisects [lo, hi] until each piece is decided or the depth is reached (the search; the pieces are then
// decided again by decide_large_tail).
void bisect(int l, int degree, double lo, double hi, int depth, int max_depth, std::vector<large_tail_piece>& out) {
  large_tail_piece p;
  p.eps_lo = lo;
  p.eps_hi = hi;
  const double mid = lo + (hi - lo) / 2;  // any double strictly inside: the pieces still tile [lo, hi]
  if (depth == max_depth || !(lo < mid && mid < hi) || decide_piece(l, degree, p)) {
    out.push_back(p);
    return;
  }
  bisect(l, degree, lo, mid, depth + 1, max_depth, out);
  bisect(l, degree, mid, hi, depth + 1, max_depth, out);
}

// Whether the pieces tile [0, eps_max] on exact ends.
bool tiles(const std::vector<large_tail_piece>& v, double eps_max) {
  if (v.empty() || v.front().eps_lo != 0 || v.back().eps_hi != eps_max) return false;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!(v[i].eps_lo < v[i].eps_hi)) return false;
    if (i + 1 < v.size() && v[i].eps_hi != v[i + 1].eps_lo) return false;
  }
  return true;
}

}  // namespace

void decide_large_tail(large_b_tail& t) {
  const auto done = [&](large_tail_status s, std::string note) {
    t.status = s;
    t.note = std::move(note);
  };
  bound_eps(t);
  if (!(t.eps_max <= 0.5)) return done(large_tail_status::evaluation_failed, "eps(b_from) is above 1/2, where the scaled form is not set up");
  if (!tiles(t.pieces, t.eps_max)) return done(large_tail_status::pieces_do_not_tile, "the pieces do not tile [0, eps_max] exactly");
  bool ok = true;
  try {
    const scaled_invariants<idouble> z = scaled_curve_invariants<idouble>(t.region, idouble(0), t.degree);
    t.at_zero_delta = z.delta_scaled;
    t.at_zero_rho = z.rho_scaled;
    for (auto& p : t.pieces) ok = decide_piece(t.region, t.degree, p) && ok;
  } catch (const std::exception& e) {
    return done(large_tail_status::evaluation_failed, e.what());
  }
  using boost::numeric::in;
  if (!in(t.limit_delta, t.at_zero_delta) || !in(t.limit_rho, t.at_zero_rho))
    return done(large_tail_status::limit_mismatch, "the enclosures at eps = 0 do not contain the exact limits delta/(ab)^2 = 3/4, rho/(ab)^2 = 1/4");
  t.delta_scaled = t.pieces.front().delta_scaled;
  t.rho_scaled = t.pieces.front().rho_scaled;
  t.margin = t.pieces.front().margin;
  for (const auto& p : t.pieces) {
    t.delta_scaled = hull(t.delta_scaled, p.delta_scaled);
    t.rho_scaled = hull(t.rho_scaled, p.rho_scaled);
    t.margin = idouble(std::min(t.margin.lower(), p.margin.lower()), std::min(t.margin.upper(), p.margin.upper()));
  }
  if (!ok) return done(large_tail_status::margin_not_positive, "delta/(ab)^2 - rho/(ab)^2 is not certainly positive on every piece of [0, eps_max]");
  done(large_tail_status::certified, "");
}

large_b_tail large_b_tail_from(int l, double b_from, double limit_delta, double limit_rho, int depth) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(b_from > 0) || !std::isfinite(b_from)) throw std::invalid_argument("large_b_tail_from: b_from must be a positive number");
  large_b_tail t;
  t.region = l;
  t.b_from = b_from;
  t.limit_delta = limit_delta;
  t.limit_rho = limit_rho;
  bound_eps(t);
  if (t.eps_max <= 0.5) {
    try {
      bisect(l, t.degree, 0, t.eps_max, 0, depth, t.pieces);
    } catch (const std::exception&) {  // decide_large_tail meets it again and says why
      t.pieces.clear();
      t.pieces.push_back({0, t.eps_max});
    }
  }
  decide_large_tail(t);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

}  // namespace diskcert
