#pragma once
// Forward-mode automatic differentiation: dual<T> carries a value and one derivative,
// both of type T (an interval type, or a complex interval).  With T an interval type,
// (x.v, x.d) encloses (f(t), f'(t)) for every t in the input box when the input is
// dual(t_box, 1): every rule below is the exact derivative rule evaluated in T.
// Used for the identities of the linear theory (X' = J S X, the normal form (6.4)) and,
// later, for derivatives in the parameters.
#include <Eigen/Core>

#include "interval/eigen_support.hpp"

namespace diskcert {

template <class T>
struct dual {
  T v, d;
  dual() : v(0), d(0) {}
  dual(const T& value) : v(value), d(0) {}  // NOLINT: constants have derivative 0
  dual(const T& value, const T& deriv) : v(value), d(deriv) {}
};

template <class T> dual<T> operator+(const dual<T>& x, const dual<T>& y) { return {x.v + y.v, x.d + y.d}; }
template <class T> dual<T> operator-(const dual<T>& x, const dual<T>& y) { return {x.v - y.v, x.d - y.d}; }
template <class T> dual<T> operator-(const dual<T>& x) { return {-x.v, -x.d}; }
template <class T> dual<T> operator*(const dual<T>& x, const dual<T>& y) { return {x.v * y.v, x.d * y.v + x.v * y.d}; }
template <class T> dual<T> operator/(const dual<T>& x, const dual<T>& y) {
  const T q = x.v / y.v;
  return {q, (x.d - q * y.d) / y.v};
}
template <class T> dual<T>& operator+=(dual<T>& x, const dual<T>& y) { return x = x + y; }
// Mixed operations with a constant of type T.
template <class T> dual<T> operator+(const dual<T>& x, const T& c) { return {x.v + c, x.d}; }
template <class T> dual<T> operator+(const T& c, const dual<T>& x) { return {c + x.v, x.d}; }
template <class T> dual<T> operator-(const dual<T>& x, const T& c) { return {x.v - c, x.d}; }
template <class T> dual<T> operator-(const T& c, const dual<T>& x) { return {c - x.v, -x.d}; }
template <class T> dual<T> operator*(const dual<T>& x, const T& c) { return {x.v * c, x.d * c}; }
template <class T> dual<T> operator*(const T& c, const dual<T>& x) { return {c * x.v, c * x.d}; }

template <class T> dual<T> exp(const dual<T>& x) { const T e = exp(x.v); return {e, e * x.d}; }
template <class T> dual<T> sin(const dual<T>& x) { return {sin(x.v), cos(x.v) * x.d}; }
template <class T> dual<T> cos(const dual<T>& x) { return {cos(x.v), -(sin(x.v) * x.d)}; }
template <class T> dual<T> sqrt(const dual<T>& x) { const T r = sqrt(x.v); return {r, x.d / (T(2) * r)}; }
template <class T> dual<T> square(const dual<T>& x) { return x * x; }

}  // namespace diskcert

namespace Eigen {
template <class T>
struct NumTraits<diskcert::dual<T>> : diskcert::detail::interval_num_traits<diskcert::dual<T>> {};
}  // namespace Eigen
