#pragma once
// Rectangular complex intervals over a real interval type I: the set {x + iy : x in re,
// y in im}.  Every operation returns a rectangle containing the exact image of the
// input rectangle(s) (each formula below is an interval evaluation of the real and
// imaginary parts, hence an enclosure).  Used to bound integrands on a Bernstein
// ellipse for the quadrature error (quadrature/validated_integral.hpp), not to
// compute values, so tightness matters little and simplicity much.
#include <boost/numeric/interval.hpp>

#include <stdexcept>

#include "interval/interval.hpp"

namespace diskcert {

template <class I>
struct cinterval {
  I re, im;
  cinterval() : re(0), im(0) {}
  cinterval(const I& r) : re(r), im(0) {}  // NOLINT: a real interval is a complex one
  cinterval(const I& r, const I& i) : re(r), im(i) {}
};

template <class I> cinterval<I> operator+(const cinterval<I>& x, const cinterval<I>& y) { return {x.re + y.re, x.im + y.im}; }
template <class I> cinterval<I> operator-(const cinterval<I>& x, const cinterval<I>& y) { return {x.re - y.re, x.im - y.im}; }
template <class I> cinterval<I> operator-(const cinterval<I>& x) { return {-x.re, -x.im}; }
template <class I> cinterval<I> operator*(const cinterval<I>& x, const cinterval<I>& y) {
  return {x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re};
}
template <class I> cinterval<I> operator+(const cinterval<I>& x, const I& y) { return {x.re + y, x.im}; }
template <class I> cinterval<I> operator+(const I& y, const cinterval<I>& x) { return {y + x.re, x.im}; }
template <class I> cinterval<I> operator-(const cinterval<I>& x, const I& y) { return {x.re - y, x.im}; }
template <class I> cinterval<I> operator-(const I& y, const cinterval<I>& x) { return {y - x.re, -x.im}; }
template <class I> cinterval<I> operator*(const cinterval<I>& x, const I& y) { return {x.re * y, x.im * y}; }
template <class I> cinterval<I> operator*(const I& y, const cinterval<I>& x) { return {y * x.re, y * x.im}; }
template <class I> cinterval<I> operator/(const cinterval<I>& x, const I& y) { return {x.re / y, x.im / y}; }
template <class I> cinterval<I> conj(const cinterval<I>& z) { return {z.re, -z.im}; }
// x / y = x conj(y) / |y|^2, for y whose rectangle excludes 0 (|y|^2 > 0 certified, else domain_error).
template <class I> cinterval<I> operator/(const cinterval<I>& x, const cinterval<I>& y) {
  const I n = square(y.re) + square(y.im);
  if (!certainly_positive(n)) throw std::domain_error("complex interval division: the divisor may be 0");
  return (x * conj(y)) / n;
}
// Exactly 0 (both ends of both parts): a fact of the construction, not of an enclosure.
template <class I> bool exactly_zero(const cinterval<I>& z) { return exactly_zero(z.re) && exactly_zero(z.im); }

// exp(x + iy) = e^x (cos y + i sin y)
template <class I> cinterval<I> exp(const cinterval<I>& z) {
  const I m = exp(z.re);
  return {m * cos(z.im), m * sin(z.im)};
}
// sin(x + iy) = sin x cosh y + i cos x sinh y
template <class I> cinterval<I> sin(const cinterval<I>& z) { return {sin(z.re) * cosh(z.im), cos(z.re) * sinh(z.im)}; }
// cos(x + iy) = cos x cosh y - i sin x sinh y
template <class I> cinterval<I> cos(const cinterval<I>& z) { return {cos(z.re) * cosh(z.im), -(sin(z.re) * sinh(z.im))}; }
template <class I> cinterval<I> square(const cinterval<I>& z) { return z * z; }

// An interval whose upper end bounds |z| over the rectangle.
template <class I> I abs_bound(const cinterval<I>& z) { return sqrt(square(z.re) + square(z.im)); }

}  // namespace diskcert
