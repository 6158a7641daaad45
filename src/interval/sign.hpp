#pragma once
// The one place where an enclosure becomes a yes or a no.
//
// The verdicts, acceptances and refusals of diskcert that rest on the sign of an enclosed quantity
// (a box kind, a root's sign change, a tail's margin, an end's sixth-order verdict, a checker's sign
// change) are written with the predicates below, so that "certainly" means one thing everywhere
// (tests/mutation/candidates.sh lists every such line, and the few bare comparisons left):
//
//   certainly_P(x) is true only when every point of the enclosure x has property P.
//
// An enclosure with a NaN end (or a threshold that is NaN) makes every certainly_ predicate false:
// each first checks that the ends are ordered, which no NaN end is, so a broken enclosure decides
// nothing.
// possibly_P is the negation of certainly_(not P): true whenever the enclosure cannot rule P out.
// A threshold c may be a number (compared exactly with the ends) or an enclosure (then the whole of
// it must lie on the stated side).  The predicates are templates over any type with lower() and
// upper() (idouble, imp, the value part of a jet's constant term).
#include <type_traits>

namespace diskcert {

namespace sign_detail {
template <class T>
concept has_ends = requires(const T& t) {
  t.lower();
  t.upper();
};
// An enclosure with ordered ends (false when either end is NaN); a number that is not NaN.
template <class T>
bool valid(const T& c) {
  if constexpr (has_ends<T>) return c.lower() <= c.upper(); else return c == c;
}
template <class T>
auto low(const T& c) {
  if constexpr (has_ends<T>) return c.lower(); else return c;
}
template <class T>
auto high(const T& c) {
  if constexpr (has_ends<T>) return c.upper(); else return c;
}
}  // namespace sign_detail

// x > c on the whole enclosure.
template <class I, class T>
bool certainly_above(const I& x, const T& c) {
  return sign_detail::valid(x) && sign_detail::valid(c) && x.lower() > sign_detail::high(c);
}
// x < c on the whole enclosure.
template <class I, class T>
bool certainly_below(const I& x, const T& c) {
  return sign_detail::valid(x) && sign_detail::valid(c) && x.upper() < sign_detail::low(c);
}
// x >= c / x <= c on the whole enclosure (for bounds where equality is acceptable).
template <class I, class T>
bool certainly_at_least(const I& x, const T& c) {
  return sign_detail::valid(x) && sign_detail::valid(c) && x.lower() >= sign_detail::high(c);
}
template <class I, class T>
bool certainly_at_most(const I& x, const T& c) {
  return sign_detail::valid(x) && sign_detail::valid(c) && x.upper() <= sign_detail::low(c);
}
// x != c on the whole enclosure (all of it on one side).
template <class I, class T>
bool certainly_apart(const I& x, const T& c) { return certainly_above(x, c) || certainly_below(x, c); }
// lo < x < hi on the whole enclosure (open interval).
template <class I, class L, class H>
bool certainly_between(const I& x, const L& lo, const H& hi) { return certainly_above(x, lo) && certainly_below(x, hi); }

// Every point of x lies in the interior of the interval X (an interval Newton step's inclusion).
template <class I>
bool inside_interior(const I& x, const I& X) { return certainly_between(x, X.lower(), X.upper()); }

template <class I>
bool certainly_positive(const I& x) { return certainly_above(x, 0); }
template <class I>
bool certainly_negative(const I& x) { return certainly_below(x, 0); }
template <class I>
bool certainly_nonzero(const I& x) { return certainly_positive(x) || certainly_negative(x); }
// x >= 0 / x <= 0 on the whole enclosure (for quantities where 0 itself is acceptable).
template <class I>
bool certainly_nonnegative(const I& x) { return certainly_at_least(x, 0); }
template <class I>
bool certainly_nonpositive(const I& x) { return certainly_at_most(x, 0); }

// The negations: the enclosure cannot rule the property out.
template <class I>
bool possibly_zero(const I& x) { return !certainly_nonzero(x); }
template <class I>
bool possibly_positive(const I& x) { return !certainly_nonpositive(x); }
template <class I>
bool possibly_negative(const I& x) { return !certainly_nonnegative(x); }

// +1 / -1 if the enclosure is certainly positive / negative, 0 if its sign is not certain.
template <class I>
int certain_sign(const I& x) { return certainly_positive(x) ? 1 : (certainly_negative(x) ? -1 : 0); }
// Both sides certain and opposite.
template <class I, class J>
bool certainly_opposite(const I& x, const J& y) { return certain_sign(x) * certain_sign(y) < 0; }

}  // namespace diskcert
