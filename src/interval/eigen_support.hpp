#pragma once
// Eigen's NumTraits for diskcert's interval scalars, so that Eigen matrices (the 2x2
// fundamental matrix X(v), the normalising matrix N(v), monodromy products) carry
// enclosures.  Eigen then only forms sums and products with the scalar's own
// operators, which are outward rounded; nothing here rounds.
#include <Eigen/Core>
#include <Eigen/LU>  // determinant() of the 2x2 matrices
#include <boost/numeric/interval.hpp>

#include "interval/complex_interval.hpp"

namespace diskcert::detail {
template <class S>
struct interval_num_traits : Eigen::GenericNumTraits<S> {
  using Real = S;
  using NonInteger = S;
  using Nested = S;
  using Literal = S;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 4, MulCost = 8 };
};
}  // namespace diskcert::detail

namespace Eigen {
template <class T, class P>
struct NumTraits<boost::numeric::interval<T, P>> : diskcert::detail::interval_num_traits<boost::numeric::interval<T, P>> {};
template <class I>
struct NumTraits<diskcert::cinterval<I>> : diskcert::detail::interval_num_traits<diskcert::cinterval<I>> {};
}  // namespace Eigen
