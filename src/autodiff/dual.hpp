#pragma once
// Forward-mode automatic differentiation: dual<T> carries a value and one derivative,
// both of type T (an interval type, or a complex interval).  With T an interval type,
// (x.v, x.d) encloses (f(t), f'(t)) for every t in the input box when the input is
// dual(t_box, 1): every rule below is the exact derivative rule evaluated in T, so the
// enclosure property of T carries over to both components.
//
// Mixed operations dual<T> (op) dual<U> and with plain T or U are defined whenever T (op) U
// is; this lets a flight variable of type dual<cinterval<I>> meet parameters of type
// dual<I>, as the quadrature error bounds of b-derivatives need.
#include <Eigen/Core>
#include <stdexcept>
#include <type_traits>

#include "interval/eigen_support.hpp"
#include "interval/interval.hpp"
#include "interval/sign.hpp"

namespace diskcert {

template <class T>
struct dual {
  using value_type = T;
  T v, d;
  dual() : v(0), d(0) {}
  dual(const T& value) : v(value), d(0) {}  // NOLINT: constants have derivative 0
  template <class A, class = std::enable_if_t<std::is_arithmetic_v<A>>>
  dual(A value) : v(value), d(0) {}  // NOLINT
  dual(const T& value, const T& deriv) : v(value), d(deriv) {}
  // The ends of the value part: what certainty tests (x.lower() > 0, as jets and normal forms make
  // them) ask about.  exactly_zero (below) asks about both parts.
  auto lower() const { return v.lower(); }
  auto upper() const { return v.upper(); }
  template <class U, class = std::enable_if_t<!std::is_same_v<U, T> && std::is_constructible_v<T, const U&>>>
  dual(const dual<U>& o) : v(o.v), d(o.d) {}  // NOLINT: widening, e.g. real to complex
};

template <class T> struct is_dual : std::false_type {};
template <class T> struct is_dual<dual<T>> : std::true_type {};

// The value part under any nesting of duals (the number itself, all derivatives dropped).
template <class T>
const auto& value_part(const T& x) {
  if constexpr (is_dual<T>::value) return value_part(x.v);
  else return x;
}

template <class T, class U> auto operator+(const dual<T>& x, const dual<U>& y) { return dual<decltype(x.v + y.v)>{x.v + y.v, x.d + y.d}; }
template <class T, class U> auto operator-(const dual<T>& x, const dual<U>& y) { return dual<decltype(x.v - y.v)>{x.v - y.v, x.d - y.d}; }
template <class T, class U> auto operator*(const dual<T>& x, const dual<U>& y) {
  return dual<decltype(x.v * y.v)>{x.v * y.v, x.d * y.v + x.v * y.d};
}
template <class T> dual<T> operator-(const dual<T>& x) { return {-x.v, -x.d}; }
template <class T> dual<T> operator/(const dual<T>& x, const dual<T>& y) {
  const T q = x.v / y.v;
  return {q, (x.d - q * y.d) / y.v};
}
template <class T, class U> dual<T>& operator+=(dual<T>& x, const dual<U>& y) { return x = x + y; }

// With constants (derivative 0) of a non-dual type C.
template <class T, class C, class = std::enable_if_t<!is_dual<C>::value>>
auto operator+(const dual<T>& x, const C& c) -> dual<decltype(x.v + c)> { return {x.v + c, decltype(x.v + c)(x.d)}; }
template <class T, class C, class = std::enable_if_t<!is_dual<C>::value>>
auto operator+(const C& c, const dual<T>& x) -> dual<decltype(c + x.v)> { return {c + x.v, decltype(c + x.v)(x.d)}; }
template <class T, class C, class = std::enable_if_t<!is_dual<C>::value>>
auto operator-(const dual<T>& x, const C& c) -> dual<decltype(x.v - c)> { return {x.v - c, decltype(x.v - c)(x.d)}; }
template <class T, class C, class = std::enable_if_t<!is_dual<C>::value>>
auto operator-(const C& c, const dual<T>& x) -> dual<decltype(c - x.v)> { return {c - x.v, decltype(c - x.v)(-x.d)}; }
template <class T, class C, class = std::enable_if_t<!is_dual<C>::value>>
auto operator*(const dual<T>& x, const C& c) -> dual<decltype(x.v * c)> { return {x.v * c, x.d * c}; }
template <class T, class C, class = std::enable_if_t<!is_dual<C>::value>>
auto operator*(const C& c, const dual<T>& x) -> dual<decltype(c * x.v)> { return {c * x.v, c * x.d}; }

template <class T> dual<T> exp(const dual<T>& x) { const T e = exp(x.v); return {e, e * x.d}; }
template <class T> dual<T> sin(const dual<T>& x) { return {sin(x.v), cos(x.v) * x.d}; }
template <class T> dual<T> cos(const dual<T>& x) { return {cos(x.v), -(sin(x.v) * x.d)}; }
template <class T> dual<T> sqrt(const dual<T>& x) { const T r = sqrt(x.v); return {r, x.d / (T(2) * r)}; }
// acos, for |x| < 1 (the derivative -1/sqrt(1 - x^2) is then finite).
template <class T> dual<T> acos(const dual<T>& x) { return {acos(x.v), -(x.d / sqrt((T(1) - x.v) * (T(1) + x.v)))}; }
// arcsin for |x| < 1; log for x > 0 (the value parts' enclosures must say so, else the rules throw).
template <class T> dual<T> asin(const dual<T>& x) { return {asin(x.v), x.d / sqrt((T(1) - x.v) * (T(1) + x.v))}; }
template <class T> dual<T> log(const dual<T>& x) { return {log(x.v), x.d / x.v}; }
template <class T> dual<T> square(const dual<T>& x) { return {square(x.v), T(2) * x.v * x.d}; }
// |x| where the sign of x is certain (throws otherwise: |x| is not differentiable at 0).
template <class T> dual<T> abs(const dual<T>& x) {
  if (certainly_positive(x.v)) return x;
  if (certainly_negative(x.v)) return -x;
  throw std::domain_error("abs of a dual number whose value may be 0");
}

template <class T>
auto lower_of(const dual<T>& x) { return lower_of(x.v); }

// Value and derivative both exactly 0 (a jet may skip a coefficient only then).
template <class T>
bool exactly_zero(const dual<T>& x) { return exactly_zero(x.v) && exactly_zero(x.d); }

template <class T>
struct constants<dual<T>> {
  static dual<T> pi() { return dual<T>(constant_pi<T>()); }
};

}  // namespace diskcert

namespace Eigen {
template <class T>
struct NumTraits<diskcert::dual<T>> : diskcert::detail::interval_num_traits<diskcert::dual<T>> {};
}  // namespace Eigen
