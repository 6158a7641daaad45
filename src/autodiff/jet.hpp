#pragma once
// Truncated multivariate Taylor polynomials ("jets") over a coefficient type T.
//
// A jet_space fixes the variables, their weights and the truncation: monomials
// x_0^e_0 ... x_{n-1}^e_{n-1} of weighted degree sum_v w_v e_v <= D.  Two spaces are used today:
// (x1, x2, r) with weights 1, 1, 2 and D = 4, the grading of the perturbed Hamiltonian (4.4); and
// (q, p) or (w, conj w) with weights 1, 1 and any D, for the impact map and its normal form.
// A jet<T> is a polynomial of one space (or a constant, which combines with any space).
//
// Guarantee.  Truncation at weighted degree D is the quotient of the power-series ring by the
// ideal of series of weight > D, and every operation below is the operation of that quotient ring,
// evaluated in T.  Hence, if each input coefficient encloses the corresponding Taylor coefficient
// of an analytic function at 0 (with the parameters in their boxes), each output coefficient
// encloses the Taylor coefficient of the result.  For f(x) with f analytic at the constant term c
// of x, f(x) = sum_{k<=K} f^(k)(c)/k! (x - c)^k exactly in the quotient ring, K = D / (least
// weight), since x - c has weight >= the least weight and (x - c)^(K+1) = 0; the f^(k)(c)/k! are
// enclosed from T's rigorous elementary functions or by exact recurrences.  Composition
// F(y_0, ..., y_{n-1}) is exact in the quotient ring when every y_v has constant term exactly 0
// (checked) and weight >= w_v.  Functions with a removable singularity at 0 (sin x / x,
// tan(x/2) / x) are offered for arguments without constant term only.
//
// This is the jet arithmetic of CAPD and kv (kv::autodif / psa), generic over T (double or MPFR
// intervals, or complex rectangles over them for the normal form of the map).
#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "interval/sign.hpp"

namespace diskcert {

class jet_space {
public:
  struct product_triple { int a, b, c; };  // monomial a times monomial b is monomial c

  // The space of the given weights (each >= 1) and truncation D >= 0; one object per
  // (weights, D) for the life of the program, so that jets compare spaces by address.
  static const jet_space& get(const std::vector<int>& weights, int max_weight) {
    static std::mutex mu;
    static std::map<std::pair<std::vector<int>, int>, std::unique_ptr<jet_space>> registry;
    const std::lock_guard<std::mutex> lock(mu);
    auto& slot = registry[{weights, max_weight}];
    if (!slot) slot.reset(new jet_space(weights, max_weight));
    return *slot;
  }

  int variables() const { return static_cast<int>(weights_.size()); }
  int max_weight() const { return max_weight_; }
  int weight_of_variable(int v) const { return weights_.at(v); }
  int least_weight() const { return least_weight_; }
  int size() const { return static_cast<int>(weight_.size()); }
  int weight(int m) const { return weight_[m]; }
  int exponent(int m, int v) const { return exponents_[static_cast<std::size_t>(m) * weights_.size() + v]; }
  std::vector<int> exponents(int m) const {
    return {exponents_.begin() + static_cast<std::ptrdiff_t>(m * weights_.size()),
            exponents_.begin() + static_cast<std::ptrdiff_t>((m + 1) * weights_.size())};
  }
  // Index of the monomial with these exponents, or -1 beyond the truncation.
  int index(const std::vector<int>& e) const {
    if (e.size() != weights_.size()) throw std::invalid_argument("jet_space::index: wrong number of exponents");
    int w = 0;
    std::size_t key = 0;
    for (std::size_t v = 0; v < e.size(); ++v) {
      if (e[v] < 0) return -1;
      w += e[v] * weights_[v];
      if (w > max_weight_) return -1;
      key = key * radix_[v] + static_cast<std::size_t>(e[v]);
    }
    return dense_[key];
  }
  int index(std::initializer_list<int> e) const { return index(std::vector<int>(e)); }
  const std::vector<product_triple>& products() const { return products_; }

private:
  jet_space(std::vector<int> weights, int max_weight);

  std::vector<int> weights_;
  int max_weight_, least_weight_;
  std::vector<int> exponents_, weight_;  // per monomial (ordered by weight, then by the last exponent, ...)
  std::vector<std::size_t> radix_;
  std::vector<int> dense_;  // mixed-radix exponent key -> index or -1
  std::vector<product_triple> products_;
};

inline jet_space::jet_space(std::vector<int> weights, int max_weight) : weights_(std::move(weights)), max_weight_(max_weight) {
  if (weights_.empty() || max_weight_ < 0) throw std::invalid_argument("jet_space: needs >= 1 variable and D >= 0");
  least_weight_ = max_weight_ + 1;
  std::size_t cells = 1;
  for (int w : weights_) {
    if (w < 1) throw std::invalid_argument("jet_space: weights must be >= 1");
    least_weight_ = std::min(least_weight_, w);
    radix_.push_back(static_cast<std::size_t>(max_weight_ / w + 1));
    cells *= radix_.back();
    if (cells > (std::size_t{1} << 24)) throw std::invalid_argument("jet_space: too many monomials");
  }
  const std::size_t n = weights_.size();
  // Enumerate exponent vectors in mixed-radix order, keep those within the truncation.
  std::vector<std::vector<int>> by_weight(static_cast<std::size_t>(max_weight_) + 1);
  std::vector<int> e(n, 0);
  for (std::size_t key = 0; key < cells; ++key) {
    std::size_t rest = key;
    int w = 0;
    for (std::size_t v = n; v-- > 0;) {
      e[v] = static_cast<int>(rest % radix_[v]);
      rest /= radix_[v];
      w += e[v] * weights_[v];
    }
    if (w <= max_weight_) by_weight[static_cast<std::size_t>(w)].insert(by_weight[static_cast<std::size_t>(w)].end(), e.begin(), e.end());
  }
  dense_.assign(cells, -1);
  for (int w = 0; w <= max_weight_; ++w) {
    // within one weight: ascending in the last exponent, then the one before, ... (x1^i x2^j r^k:
    // r^0 first, x1 descending), the order the derivation's reports list monomials in
    std::vector<std::vector<int>> group;
    const auto& flat = by_weight[static_cast<std::size_t>(w)];
    for (std::size_t s = 0; s < flat.size(); s += n) group.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(s), flat.begin() + static_cast<std::ptrdiff_t>(s + n));
    std::sort(group.begin(), group.end(), [](const std::vector<int>& x, const std::vector<int>& y) {
      return std::lexicographical_compare(x.rbegin(), x.rend(), y.rbegin(), y.rend());
    });
    for (const auto& g : group) {
      std::size_t key = 0;
      for (std::size_t v = 0; v < n; ++v) key = key * radix_[v] + static_cast<std::size_t>(g[v]);
      dense_[key] = static_cast<int>(weight_.size());
      weight_.push_back(w);
      exponents_.insert(exponents_.end(), g.begin(), g.end());
    }
  }
  for (int a = 0; a < size(); ++a)
    for (int b = 0; b < size(); ++b) {
      if (weight_[a] + weight_[b] > max_weight_) continue;
      std::vector<int> s(n);
      for (std::size_t v = 0; v < n; ++v) s[v] = exponent(a, static_cast<int>(v)) + exponent(b, static_cast<int>(v));
      products_.push_back({a, b, index(s)});
    }
}

template <class T>
class jet {
public:
  jet() : c_{T(0)} {}
  explicit jet(const T& constant) : c_{constant} {}
  explicit jet(const jet_space& s, const T& constant = T(0)) : s_(&s), c_(static_cast<std::size_t>(s.size()), T(0)) { c_[0] = constant; }

  static jet variable(const jet_space& s, int v) {
    jet x(s);
    std::vector<int> e(static_cast<std::size_t>(s.variables()), 0);
    e.at(static_cast<std::size_t>(v)) = 1;
    const int m = s.index(e);
    if (m < 0) throw std::out_of_range("jet::variable: the variable's weight exceeds the truncation");
    x.c_[m] = T(1);
    return x;
  }

  // The space, or nullptr for a constant.
  const jet_space* space() const { return s_; }
  int size() const { return static_cast<int>(c_.size()); }
  const T& operator[](int m) const { return c_[m]; }
  T& operator[](int m) { return c_[m]; }
  const T& constant() const { return c_[0]; }
  const T& coefficient(const std::vector<int>& e) const {
    const int m = s_ ? s_->index(e) : -1;
    if (m < 0) throw std::out_of_range("jet coefficient beyond the truncation");
    return c_[m];
  }
  // The highest order K with (x - c)^K possibly nonzero: D / (least weight), 0 for a constant.
  int series_order() const { return s_ ? s_->max_weight() / s_->least_weight() : 0; }

  // The jet without its constant term (nilpotent: its (K+1)-th power is 0).
  jet nilpotent_part() const { jet h = *this; h.c_[0] = T(0); return h; }
  // The part of weight w alone.
  jet homogeneous_part(int w) const {
    jet h = *this;
    for (int m = 0; m < size(); ++m)
      if (weight_at(m) != w) h.c_[m] = T(0);
    return h;
  }
  // The part in variable v alone (every other exponent 0).
  jet part_in(int v) const {
    jet h = *this;
    for (int m = 0; m < size(); ++m)
      if (s_ && !only_in(m, v)) h.c_[m] = T(0);
    return h;
  }
  // d/dx_v of the part in x_v alone.  The coefficient of x_v^k of the result needs x_v^(k+1),
  // so the top one (weight D - w_v + 1 .. D) is unknown: it is set to 0 and must not be read.
  jet derivative_in(int v) const { return part_in(v).partial(v); }

  // d/dx_v.  Coefficients of weight <= D - w_v are exact; the ones above would need terms beyond the
  // truncation: they are set to 0 and must not be read.
  jet partial(int v) const {
    if (!s_) return jet();
    jet h(*s_);
    for (int m = 0; m < size(); ++m) {
      const int e = s_->exponent(m, v);
      if (e == 0) continue;
      std::vector<int> lower = s_->exponents(m);
      --lower[static_cast<std::size_t>(v)];
      h.c_[s_->index(lower)] = c_[m] * T(e);
    }
    return h;
  }

  jet operator-() const { jet r = *this; for (auto& v : r.c_) v = -v; return r; }
  jet& operator+=(const jet& y) { return add(y, false); }
  jet& operator-=(const jet& y) { return add(y, true); }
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
    if (!x.s_) return y * x.c_[0];
    if (!y.s_) return x * y.c_[0];
    same_space(x, y);
    jet r(*x.s_);
    for (const auto& t : x.s_->products()) r.c_[t.c] = r.c_[t.c] + x.c_[t.a] * y.c_[t.b];
    return r;
  }

  // sum_k f[k] h^k with h = x - constant (Horner); f[k] encloses f^(k)(c)/k!, k = 0..series_order().
  static jet series(const jet& x, const std::vector<T>& f) {
    const int K = x.series_order();
    if (static_cast<int>(f.size()) < K + 1) throw std::logic_error("jet::series: too few Taylor coefficients");
    const jet h = x.nilpotent_part();
    jet r = x.s_ ? jet(*x.s_, f[K]) : jet(f[K]);
    for (int k = K - 1; k >= 0; --k) r = r * h + f[k];
    return r;
  }

private:
  int weight_at(int m) const { return s_ ? s_->weight(m) : 0; }
  bool only_in(int m, int v) const {
    for (int u = 0; u < s_->variables(); ++u)
      if (u != v && s_->exponent(m, u) != 0) return false;
    return true;
  }
  static void same_space(const jet& x, const jet& y) {
    if (x.s_ != y.s_) throw std::logic_error("jet: operands of different spaces");
  }
  jet& add(const jet& y, bool subtract) {
    if (!y.s_) { c_[0] = subtract ? c_[0] - y.c_[0] : c_[0] + y.c_[0]; return *this; }
    if (!s_) { const T c = c_[0]; *this = subtract ? -y : y; c_[0] = c_[0] + c; return *this; }
    same_space(*this, y);
    for (std::size_t m = 0; m < c_.size(); ++m) c_[m] = subtract ? c_[m] - y.c_[m] : c_[m] + y.c_[m];
    return *this;
  }

  const jet_space* s_ = nullptr;
  std::vector<T> c_;
};

template <class T> jet<T> operator/(const jet<T>& x, const jet<T>& y) { return x * reciprocal(y); }

// The Taylor coefficients f[0..K] of f at c from f[0] and the ratio recurrence f[k] = f[k-1] * r(k).
template <class T, class Ratio>
std::vector<T> recurrence_coefficients(const T& f0, int K, Ratio r) {
  std::vector<T> f{f0};
  for (int k = 1; k <= K; ++k) f.push_back(f.back() * r(k));
  return f;
}

// 1/x, for x whose constant term excludes 0.
template <class T>
jet<T> reciprocal(const jet<T>& x) {
  const T c = x.constant();
  if (!certainly_nonzero(c)) throw std::domain_error("jet reciprocal: the constant term may be 0");
  const T ic = T(1) / c;
  return jet<T>::series(x, recurrence_coefficients(ic, x.series_order(), [&](int) { return -ic; }));
}

template <class T>
jet<T> exp(const jet<T>& x) {
  return jet<T>::series(x, recurrence_coefficients(exp(x.constant()), x.series_order(), [](int k) { return T(1) / T(k); }));
}

// sin and cos at c: derivatives cycle through s, c, -s, -c.
template <class T>
std::vector<T> sin_cos_coefficients(const T& c, int K, int shift) {
  const T s = sin(c), co = cos(c);
  const T cycle[4] = {s, co, -s, -co};
  std::vector<T> f;
  T factorial(1);
  for (int k = 0; k <= K; ++k) {
    if (k > 0) factorial = factorial * T(k);
    f.push_back(cycle[(k + shift) % 4] / factorial);
  }
  return f;
}
template <class T>
jet<T> sin(const jet<T>& x) { return jet<T>::series(x, sin_cos_coefficients(x.constant(), x.series_order(), 0)); }
template <class T>
jet<T> cos(const jet<T>& x) { return jet<T>::series(x, sin_cos_coefficients(x.constant(), x.series_order(), 1)); }

// x^(p/q) for x whose constant term is positive: c^(p/q) times the binomial series in h/c.
template <class T>
jet<T> rational_power(const jet<T>& x, int p, int q) {
  const T c = x.constant();
  if (!certainly_positive(c)) throw std::domain_error("jet rational_power: the constant term is not certainly positive");
  const T f0 = exp(T(p) / T(q) * log(c));
  // binom(alpha, k) c^(alpha - k) = binom(alpha, k-1) c^(alpha-k+1) * (p - (k-1) q) / (q k) / c
  return jet<T>::series(x, recurrence_coefficients(f0, x.series_order(), [&](int k) { return T(p - (k - 1) * q) / T(q * k) / c; }));
}
template <class T>
jet<T> sqrt(const jet<T>& x) { return rational_power(x, 1, 2); }

// arcsin x for x whose constant term c has |c| < 1: arcsin(c + t) = arcsin c + int_0^t (1 - (c+s)^2)^(-1/2) ds,
// the integrand's Taylor coefficients taken from a one-variable jet of order K - 1.
template <class T>
jet<T> asin(const jet<T>& x) {
  const T c = x.constant();
  if (!certainly_between(c, -1, 1)) throw std::domain_error("jet asin: the constant term is not certainly inside (-1, 1)");
  const int K = x.series_order();
  std::vector<T> f{asin(c)};
  if (K > 0) {
    const jet_space& line = jet_space::get({1}, K - 1);
    const jet<T> u = jet<T>::variable(line, 0) + c;
    const jet<T> d = rational_power(jet<T>(line, T(1)) - u * u, -1, 2);
    for (int k = 1; k <= K; ++k) f.push_back(d[k - 1] / T(k));
  }
  return jet<T>::series(x, f);
}

// Series with exact rational coefficients for an argument without constant term.
template <class T>
void require_nilpotent(const jet<T>& x, const char* what) {
  if (!exactly_zero(x.constant())) throw std::domain_error(std::string(what) + ": the argument has a constant term");
}
// sum_k (-1)^k x^(2k) s^(2k) / (2k + first)!  (first = 1: sin(s x)/(s x); first = 0: cos(s x))
template <class T>
std::vector<T> even_trig_coefficients(int K, int first, const T& s) {
  std::vector<T> f(static_cast<std::size_t>(K) + 1, T(0));
  T term(1);
  for (int k = 1; k <= first; ++k) term = term / T(k);
  for (int k = 0; 2 * k <= K; ++k) {
    f[static_cast<std::size_t>(2 * k)] = term;
    term = -(term * s * s) / T((2 * k + 1 + first) * (2 * k + 2 + first));
  }
  return f;
}
// sin(x)/x for x without constant term.
template <class T>
jet<T> sinc_nilpotent(const jet<T>& x) {
  require_nilpotent(x, "sinc_nilpotent");
  return jet<T>::series(x, even_trig_coefficients(x.series_order(), 1, T(1)));
}
// tan(x/2)/x = (1/2) (sin(x/2)/(x/2)) / cos(x/2) for x without constant term.
template <class T>
jet<T> half_tan_over_x_nilpotent(const jet<T>& x) {
  require_nilpotent(x, "half_tan_over_x_nilpotent");
  const T half = T(1) / T(2);
  const jet<T> s = jet<T>::series(x, even_trig_coefficients(x.series_order(), 1, half));
  const jet<T> c = jet<T>::series(x, even_trig_coefficients(x.series_order(), 0, half));
  return s * reciprocal(c) * half;
}

// F(y_0, ..., y_{n-1}) for jets y_v of one target space, each with constant term exactly 0
// (the expansion point of F).  Coefficients of F are converted to the target's type U.
template <class U, class T>
jet<U> compose(const jet<T>& F, const std::vector<jet<U>>& y) {
  const jet_space* s = F.space();
  if (!s) return jet<U>(U(F.constant()));
  if (static_cast<int>(y.size()) != s->variables()) throw std::invalid_argument("jet compose: one argument per variable");
  for (const auto& v : y)
    if (!exactly_zero(v.constant())) throw std::domain_error("jet compose: an argument's constant term is not exactly 0");
  const jet_space* target = y.front().space();
  // powers[v][e] = y_v^e, up to the highest exponent of v in F's space
  std::vector<std::vector<jet<U>>> powers(y.size());
  for (std::size_t v = 0; v < y.size(); ++v) {
    powers[v].push_back(target ? jet<U>(*target, U(1)) : jet<U>(U(1)));
    const int top = s->max_weight() / s->weight_of_variable(static_cast<int>(v));
    for (int e = 1; e <= top; ++e) powers[v].push_back(powers[v].back() * y[v]);
  }
  jet<U> r = target ? jet<U>(*target) : jet<U>();
  for (int m = 0; m < s->size(); ++m) {
    jet<U> term = powers[0][static_cast<std::size_t>(s->exponent(m, 0))];
    for (int v = 1; v < s->variables(); ++v) term = term * powers[static_cast<std::size_t>(v)][static_cast<std::size_t>(s->exponent(m, v))];
    r += term * U(F[m]);
  }
  return r;
}

}  // namespace diskcert
