#pragma once
// First-order Taylor models in N parameters over the unit box: a function x(t), t in [-1, 1]^N, is
// enclosed as
//     x(t) in c + g_1 t_1 + ... + g_N t_N + e      for every t in [-1, 1]^N,
// with c, g_i, e intervals of type I (e the remainder, of second order in the box's radius).
//
// Why.  Evaluating a long chain (the impact map's jets and their Lie normal form) in plain intervals
// over a parameter box loses all dependency between intermediate results: each one's width grows by
// the chain's whole condition number, and beta2 over a box of radius 1e-5 comes out about as wide as
// its value.  In this model the first-order dependence on the parameters is carried exactly
// (symbolically in t) through every operation, and only second-order terms go to e, so the width of
// a result over a box of radius r is ~|grad| r + O(r^2): the centred form of the whole chain,
// operation by operation (affine arithmetic with N symbols; Berz and Makino's Taylor models of
// order one).
//
// Guarantee.  Each operation below maps models of its operands to a model of the exact result, for
// every t: sums and products by expanding (c + L + e)(c' + L' + e') with L = g.t and putting every
// product of two deviations into e; a smooth function f of one argument by Taylor's theorem about
// the centre, f(c* + u) = f(c*) + f'(c*) u + f''(xi) u^2 / 2 with c* in c, u in U = the range of
// L + e and xi in hull(c, c + U), so f(c), f'(c) g_i, f'(c) e + f''(hull)/2 U^2.  A function outside
// its domain on that hull throws std::domain_error (never a silent NaN).  lower() / upper() are the
// ends of the range c + sum |g_i| [-1, 1] + e, so code written for interval types (jets, normal
// forms) runs unchanged and its certainty tests (lower() > 0, ...) test the whole box.
#include <array>
#include <stdexcept>
#include <type_traits>

#include "interval/interval.hpp"

namespace diskcert {

template <class I, int N = 2>
struct linear_model {
  I c;
  std::array<I, N> g;
  I e;
  bool constant = true;  // g and e exactly 0: products with it are scalings

 private:
  struct uninitialised {};
  linear_model(uninitialised, const I& x) : c(x), constant(false) {}  // g, e set by the caller

 public:

  linear_model() : c(0), e(0) { g.fill(I(0)); }
  linear_model(const I& x) : c(x), e(0) { g.fill(I(0)); }  // NOLINT: a constant over the box
  template <class A, class = std::enable_if_t<std::is_arithmetic_v<A>>>
  linear_model(A x) : c(x), e(0) { g.fill(I(0)); }  // NOLINT

  // Exactly 0 (every component): a product with it is 0 and a sum with it the other operand.
  bool zero() const { return constant && c.lower() == 0 && c.upper() == 0; }

  // centre + radius t_k: the parameter k over [centre - radius, centre + radius].
  static linear_model parameter(const I& centre, const I& radius, int k) {
    linear_model x(centre);
    x.g.at(static_cast<std::size_t>(k)) = radius;
    x.constant = false;
    return x;
  }

  // The deviation from the centre: the range of g.t + e.
  I deviation() const {
    I u = e;
    for (const I& gi : g) u += boost::numeric::hull(-gi, gi);  // g_i [-1, 1], exactly
    return u;
  }
  I range() const { return constant ? c : c + deviation(); }
  auto lower() const { return range().lower(); }
  auto upper() const { return range().upper(); }

  linear_model& operator+=(const linear_model& y) { return *this = *this + y; }
  linear_model& operator-=(const linear_model& y) { return *this = *this - y; }
  linear_model& operator*=(const linear_model& y) { return *this = *this * y; }
  linear_model& operator/=(const linear_model& y) { return *this = *this / y; }

  friend linear_model operator+(const linear_model& x, const linear_model& y) {
    if (y.zero()) return x;
    if (x.zero()) return y;
    if (x.constant && y.constant) return linear_model(x.c + y.c);
    linear_model r(uninitialised{}, x.c + y.c);
    for (int i = 0; i < N; ++i) r.g[i] = x.g[i] + y.g[i];
    r.e = x.e + y.e;
    r.constant = x.constant && y.constant;
    return r;
  }
  friend linear_model operator-(const linear_model& x) {
    if (x.constant) return linear_model(-x.c);
    linear_model r(uninitialised{}, -x.c);
    for (int i = 0; i < N; ++i) r.g[i] = -x.g[i];
    r.e = -x.e;
    r.constant = x.constant;
    return r;
  }
  friend linear_model operator-(const linear_model& x, const linear_model& y) { return x + (-y); }
  // k x for an interval k.
  friend linear_model scaled(const linear_model& x, const I& k) {
    if (x.constant) return linear_model(x.c * k);
    linear_model r(uninitialised{}, x.c * k);
    for (int i = 0; i < N; ++i) r.g[i] = x.g[i] * k;
    r.e = x.e * k;
    r.constant = false;
    return r;
  }
  friend linear_model operator*(const linear_model& x, const linear_model& y) {
    if (x.zero() || y.zero()) return linear_model(I(0));
    if (y.constant) return scaled(x, y.c);
    if (x.constant) return scaled(y, x.c);
    linear_model r(uninitialised{}, x.c * y.c);
    for (int i = 0; i < N; ++i) r.g[i] = x.c * y.g[i] + y.c * x.g[i];
    r.e = x.c * y.e + y.c * x.e + x.deviation() * y.deviation();
    r.constant = false;
    return r;
  }
  friend linear_model operator/(const linear_model& x, const linear_model& y) {
    if (y.constant) {
      if (!certainly_nonzero(y.c)) throw std::domain_error("linear model: division by an interval that may be 0");
      return scaled(x, I(1) / y.c);
    }
    return x * reciprocal(y);
  }
};

namespace detail {
// f(x) from f(c), f'(c) and an enclosure of f''/2 over hull(c, c + U) (the Taylor remainder).
template <class I, int N, class HalfSecond>
linear_model<I, N> through(const linear_model<I, N>& x, const I& f_c, const I& df_c, HalfSecond half_second) {
  if (x.constant) return linear_model<I, N>(f_c);
  const I u = x.deviation();
  const I hull = boost::numeric::hull(x.c, x.c + u);
  linear_model<I, N> r = scaled(x, df_c);  // f'(c) (g.t + e), not constant
  r.c = f_c;
  r.e += half_second(hull) * boost::numeric::square(u);
  return r;
}
template <class I>
void require(bool ok, const char* what) {
  if (!ok) throw std::domain_error(what);
}
}  // namespace detail

template <class I, int N>
linear_model<I, N> reciprocal(const linear_model<I, N>& x) {
  const I& c = x.c;
  const I hull = x.constant ? c : boost::numeric::hull(c, x.range());
  detail::require<I>(certainly_nonzero(hull), "linear model reciprocal: the argument may be 0 on the box");
  const I ic = I(1) / c;
  return detail::through(x, ic, -(ic * ic), [](const I& h) { return I(1) / (h * h * h); });
}
template <class I, int N>
linear_model<I, N> square(const linear_model<I, N>& x) {
  if (x.constant) return linear_model<I, N>(boost::numeric::square(x.c));
  return detail::through(x, boost::numeric::square(x.c), I(2) * x.c, [](const I&) { return I(1); });
}
template <class I, int N>
linear_model<I, N> sqrt(const linear_model<I, N>& x) {
  const I hull = x.constant ? x.c : boost::numeric::hull(x.c, x.range());
  detail::require<I>(certainly_positive(hull), "linear model sqrt: the argument is not certainly positive on the box");
  const I s = sqrt(x.c);
  return detail::through(x, s, I(1) / (I(2) * s), [](const I& h) { return -(I(1) / (I(8) * h * sqrt(h))); });
}
template <class I, int N>
linear_model<I, N> exp(const linear_model<I, N>& x) {
  const I v = exp(x.c);
  return detail::through(x, v, v, [](const I& h) { return exp(h) / I(2); });
}
template <class I, int N>
linear_model<I, N> log(const linear_model<I, N>& x) {
  const I hull = x.constant ? x.c : boost::numeric::hull(x.c, x.range());
  detail::require<I>(certainly_positive(hull), "linear model log: the argument is not certainly positive on the box");
  return detail::through(x, log(x.c), I(1) / x.c, [](const I& h) { return -(I(1) / (I(2) * h * h)); });
}
template <class I, int N>
linear_model<I, N> sin(const linear_model<I, N>& x) {
  return detail::through(x, sin(x.c), cos(x.c), [](const I& h) { return -sin(h) / I(2); });
}
template <class I, int N>
linear_model<I, N> cos(const linear_model<I, N>& x) {
  return detail::through(x, cos(x.c), -sin(x.c), [](const I& h) { return -cos(h) / I(2); });
}
// arcsin and arccos for arguments certainly inside (-1, 1) on the box: (arcsin)'' = x (1 - x^2)^(-3/2).
template <class I, int N>
linear_model<I, N> asin(const linear_model<I, N>& x) {
  const I hull = x.constant ? x.c : boost::numeric::hull(x.c, x.range());
  detail::require<I>(certainly_between(hull, -1, 1), "linear model asin: the argument is not certainly inside (-1, 1) on the box");
  const I w = sqrt((I(1) - x.c) * (I(1) + x.c));
  return detail::through(x, asin(x.c), I(1) / w, [](const I& h) {
    const I s = (I(1) - h) * (I(1) + h);
    return h / (I(2) * s * sqrt(s));
  });
}
template <class I, int N>
linear_model<I, N> acos(const linear_model<I, N>& x) {
  const linear_model<I, N> s = asin(x);
  return linear_model<I, N>(constant_pi<I>() / I(2)) - s;
}

template <class I, int N>
struct constants<linear_model<I, N>> {
  static linear_model<I, N> pi() { return linear_model<I, N>(constant_pi<I>()); }
};

}  // namespace diskcert
