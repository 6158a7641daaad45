#pragma once
// Truncated multivariate Taylor polynomials ("jets") over an interval type T.
//
// A jet<T> is a polynomial in three variables (x1, x2, r) with weights 1, 1 and 2, truncated
// at weighted degree 4: the grading of the perturbed Hamiltonian (4.4), where x1, x2 are of
// order 1 and r of order 2, so H2 + H4 is exactly the truncation.  There are 22 monomials
// x1^i x2^j r^k with i + j + 2k <= 4.
//
// Guarantee.  Truncation at weighted degree 4 is the quotient of the power-series ring by the
// ideal of series of weight >= 5, and every operation below is the operation of that quotient
// ring, evaluated in T.  Hence, if each input coefficient encloses the corresponding Taylor
// coefficient of an analytic function at 0 (with the parameters in their boxes), each output
// coefficient encloses the Taylor coefficient of the result.  For f(x) with f analytic at the
// constant term c of x, f(x) = sum_{k<=4} f^(k)(c)/k! (x - c)^k exactly in the quotient ring,
// since (x - c) has weight >= 1 and (x - c)^5 = 0; the f^(k)(c)/k! are enclosed from T's
// rigorous elementary functions.  Functions with a removable singularity at 0 (sin x / x,
// tan(x/2) / x) are offered for arguments without constant term only, through their Taylor
// coefficients, which are exact rationals.
//
// This is the jet arithmetic of CAPD and kv (kv::autodif / psa), specialised to the one
// grading the derivation of (4.5)-(4.7) needs; generic over T like the rest of diskcert.
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace diskcert {

struct jet_monomial {
  int i, j, k;  // x1^i x2^j r^k
  int weight() const { return i + j + 2 * k; }
};

namespace detail {
struct jet_tables {
  std::vector<jet_monomial> monomials;  // ordered by weight, then by descending power of x1
  int index[5][5][3];                   // -1 if beyond the truncation
  struct triple { int a, b, c; };       // monomial a times monomial b is monomial c
  std::vector<triple> products;
  jet_tables() {
    for (auto& p : index)
      for (auto& q : p)
        for (int& x : q) x = -1;
    for (int w = 0; w <= 4; ++w)
      for (int k = 0; 2 * k <= w; ++k)
        for (int i = w - 2 * k; i >= 0; --i) {
          const int j = w - 2 * k - i;
          index[i][j][k] = static_cast<int>(monomials.size());
          monomials.push_back({i, j, k});
        }
    for (int a = 0; a < static_cast<int>(monomials.size()); ++a)
      for (int b = 0; b < static_cast<int>(monomials.size()); ++b) {
        const auto &A = monomials[a], &B = monomials[b];
        if (A.weight() + B.weight() <= 4) products.push_back({a, b, index[A.i + B.i][A.j + B.j][A.k + B.k]});
      }
    if (monomials.size() != 22) throw std::logic_error("jet_tables: expected 22 monomials of weight <= 4");
  }
};
inline const jet_tables& tables() {
  static const jet_tables t;
  return t;
}
}  // namespace detail

template <class T>
class jet {
public:
  static constexpr int size = 22;  // checked against the table in jet_tables()

  jet() { c_.fill(T(0)); }
  explicit jet(const T& constant) { c_.fill(T(0)); c_[0] = constant; }

  // The variable x1 (which = 0), x2 (1) or r (2), as a jet.
  static jet variable(int which) {
    jet x;
    const int m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    x.c_[index(m[which][0], m[which][1], m[which][2])] = T(1);
    return x;
  }
  static const std::vector<jet_monomial>& monomials() { return detail::tables().monomials; }
  // Index of x1^i x2^j r^k, or -1 if its weight exceeds 4.
  static int index(int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i + j + 2 * k > 4) return -1;
    return detail::tables().index[i][j][k];
  }

  const T& operator[](int m) const { return c_[m]; }
  T& operator[](int m) { return c_[m]; }
  const T& coefficient(int i, int j, int k) const {
    const int m = index(i, j, k);
    if (m < 0) throw std::out_of_range("jet coefficient beyond weight 4");
    return c_[m];
  }
  const T& constant() const { return c_[0]; }
  // The part in x1 alone (x2 = r = 0).
  jet x1_part() const {
    jet h;
    for (int i = 0; i <= 4; ++i) h.c_[index(i, 0, 0)] = c_[index(i, 0, 0)];
    return h;
  }
  // d/dx1 of the x1 part.  Only the coefficients of x1^0 .. x1^3 are known (the x1^4 one would
  // need x1^5); the x1^4 coefficient of the result is 0 and must not be read.
  jet x1_derivative() const {
    jet h;
    for (int i = 1; i <= 4; ++i) h.c_[index(i - 1, 0, 0)] = c_[index(i, 0, 0)] * T(i);
    return h;
  }
  // The jet without its constant term (nilpotent: its fifth power is 0).
  jet nilpotent_part() const { jet h = *this; h.c_[0] = T(0); return h; }

  jet operator-() const { jet r; for (int m = 0; m < size; ++m) r.c_[m] = -c_[m]; return r; }
  jet& operator+=(const jet& y) { for (int m = 0; m < size; ++m) c_[m] = c_[m] + y.c_[m]; return *this; }
  jet& operator-=(const jet& y) { for (int m = 0; m < size; ++m) c_[m] = c_[m] - y.c_[m]; return *this; }
  friend jet operator+(jet x, const jet& y) { return x += y; }
  friend jet operator-(jet x, const jet& y) { return x -= y; }
  friend jet operator+(jet x, const T& s) { x.c_[0] = x.c_[0] + s; return x; }
  friend jet operator+(const T& s, jet x) { x.c_[0] = x.c_[0] + s; return x; }
  friend jet operator-(jet x, const T& s) { x.c_[0] = x.c_[0] - s; return x; }
  friend jet operator-(const T& s, const jet& x) { return (-x) + s; }
  friend jet operator*(jet x, const T& s) { for (auto& v : x.c_) v = v * s; return x; }
  friend jet operator*(const T& s, jet x) { return x * s; }
  friend jet operator/(jet x, const T& s) { for (auto& v : x.c_) v = v / s; return x; }
  friend jet operator*(const jet& x, const jet& y) {
    jet r;
    for (const auto& t : detail::tables().products) r.c_[t.c] = r.c_[t.c] + x.c_[t.a] * y.c_[t.b];
    return r;
  }

  // sum_k f[k] h^k with h = x - constant (Horner); f[k] encloses f^(k)(c)/k!.
  static jet series(const jet& x, const std::array<T, 5>& f) {
    const jet h = x.nilpotent_part();
    jet r(f[4]);
    for (int k = 3; k >= 0; --k) r = r * h + f[k];
    return r;
  }

private:
  std::array<T, size> c_;
};

template <class T> jet<T> operator/(const jet<T>& x, const jet<T>& y) { return x * reciprocal(y); }

// 1/x, for x whose constant term excludes 0.
template <class T>
jet<T> reciprocal(const jet<T>& x) {
  const T c = x.constant();
  if (!(c.lower() > 0 || c.upper() < 0)) throw std::domain_error("jet reciprocal: the constant term may be 0");
  const T ic = T(1) / c;
  std::array<T, 5> f;
  f[0] = ic;
  for (int k = 1; k < 5; ++k) f[k] = -(f[k - 1] * ic);
  return jet<T>::series(x, f);
}

template <class T>
jet<T> exp(const jet<T>& x) {
  const T e = exp(x.constant());
  std::array<T, 5> f;
  f[0] = e;
  for (int k = 1; k < 5; ++k) f[k] = f[k - 1] / T(k);
  return jet<T>::series(x, f);
}

template <class T>
jet<T> sin(const jet<T>& x) {
  const T s = sin(x.constant()), c = cos(x.constant());
  return jet<T>::series(x, {s, c, -s / T(2), -c / T(6), s / T(24)});
}

template <class T>
jet<T> cos(const jet<T>& x) {
  const T s = sin(x.constant()), c = cos(x.constant());
  return jet<T>::series(x, {c, -s, -c / T(2), s / T(6), c / T(24)});
}

// x^(p/q) for x whose constant term is positive: c^(p/q) times the binomial series in h/c.
template <class T>
jet<T> rational_power(const jet<T>& x, int p, int q) {
  const T c = x.constant();
  if (!(c.lower() > 0)) throw std::domain_error("jet rational_power: the constant term is not certainly positive");
  const T alpha = T(p) / T(q);
  std::array<T, 5> f;
  f[0] = exp(alpha * log(c));
  for (int k = 1; k < 5; ++k) f[k] = f[k - 1] * (T(p - (k - 1) * q) / T(q * k)) / c;  // binom(alpha, k) c^(alpha - k)
  return jet<T>::series(x, f);
}

// sin(x)/x for x without constant term: 1 - x^2/6 + x^4/120 (exact rationals).
template <class T>
jet<T> sinc_nilpotent(const jet<T>& x) {
  if (!(x.constant().lower() == 0 && x.constant().upper() == 0)) throw std::domain_error("sinc_nilpotent: the argument has a constant term");
  const jet<T> x2 = x * x;
  return jet<T>(T(1)) + x2 * (-(T(1) / T(6))) + x2 * x2 * (T(1) / T(120));
}

// tan(x/2)/x for x without constant term: 1/2 + x^2/24 + x^4/240 (tan y = y + y^3/3 + 2y^5/15).
template <class T>
jet<T> half_tan_over_x_nilpotent(const jet<T>& x) {
  if (!(x.constant().lower() == 0 && x.constant().upper() == 0)) throw std::domain_error("half_tan_over_x_nilpotent: the argument has a constant term");
  const jet<T> x2 = x * x;
  return jet<T>(T(1) / T(2)) + x2 * (T(1) / T(24)) + x2 * x2 * (T(1) / T(240));
}

}  // namespace diskcert
