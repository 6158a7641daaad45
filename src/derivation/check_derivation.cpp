// check_derivation: see check_derivation.hpp.  One generic routine, run in double or MPFR intervals.
#include "derivation/check_derivation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "autodiff/dual.hpp"
#include "derivation/perturbed_hamiltonian.hpp"
#include "interval/decimal.hpp"
#include "model/first_approximation.hpp"
#include "model/normal_form.hpp"
#include "records/enclosure.hpp"
#include "records/provenance.hpp"

namespace diskcert {

namespace {

std::string monomial_name(const std::vector<int>& e) {
  std::string s;
  const auto put = [&](const char* v, int e) {
    if (e == 0) return;
    if (!s.empty()) s += " ";
    s += v;
    if (e > 1) s += "^" + std::to_string(e);
  };
  put("x1", e[0]);
  put("x2", e[1]);
  put("r", e[2]);
  return s;
}

// One check: enclosures of scaled discrepancies, folded into a verdict.
template <class I>
struct accumulator {
  derivation_check c;
  double tolerance;
  bool excludes_zero = false, too_wide = false;
  accumulator(derivation_group group, std::string name, std::string printed, std::string scale, double tol, std::string note = "") : tolerance(tol) {
    c.group = group;
    c.note = std::move(note);
    c.name = std::move(name);
    c.printed = std::move(printed);
    c.scale = std::move(scale);
  }
  // derived and printed enclosures of one quantity, and the scale S >= 1 (a double).
  void add(const I& derived, const I& printed, double S, const std::string& where) {
    const I D = (derived - printed) / I(S);
    const double m = magnitude_upper(D);
    ++c.samples;
    const bool excl = certainly_nonzero(D);
    if (excl) excludes_zero = true;
    if (!(m <= tolerance)) too_wide = true;
    if (c.samples == 1 || m > c.max_discrepancy || (excl && c.worst_point.empty())) {
      c.max_discrepancy = m;
      c.worst_point = where;
      c.derived_at_worst = enclosure_text(derived);
      c.printed_at_worst = enclosure_text(printed);
    }
  }
  derivation_check finish() {
    c.verdict = excludes_zero ? check_outcome::disagrees : too_wide ? check_outcome::undecided : check_outcome::agrees;
    return c;
  }
};

template <class I>
double scale_of(const I& x) { return std::max(1.0, magnitude_upper(x)); }

// The printed coefficients of (4.5)-(4.7), as a map from jet index to enclosure (absent: 0).
template <class I>
std::map<int, I> printed_hamiltonian(const I& a, const I& b, const I& t) {
  model_params<I> p;
  p.a = a;
  p.b = b;
  p.lambda = I(0);  // not used by flight / hamiltonian
  p.kappa = I(1);
  p.finish();
  const I pi = constant_pi<I>();
  const flight_functions<I> ff = flight(p, t * pi);
  const hamiltonian_coefficients<I> h = hamiltonian(p, ff);
  using J = jet<I>;
  return {{hamiltonian_space().index({0, 0, 1}), pi / a},
          {hamiltonian_space().index({2, 0, 0}), ff.f3 * ff.f4 / I(2)},
          {hamiltonian_space().index({0, 2, 0}), I(1) / (I(2) * ff.f3)},
          {hamiltonian_space().index({0, 0, 2}), p.c20},
          {hamiltonian_space().index({2, 0, 1}), h.h20},
          {hamiltonian_space().index({0, 2, 1}), h.h02},
          {hamiltonian_space().index({2, 2, 0}), h.h22},
          {hamiltonian_space().index({4, 0, 0}), h.h40}};
}

const std::map<std::string, std::string>& printed_formula_names() {
  static const std::map<std::string, std::string> m = {
      {"r", "pi/a (4.5)"},           {"x1^2", "f3 f4 / 2 (4.5)"},   {"x2^2", "1/(2 f3) (4.5)"},
      {"r^2", "c20 = -2 pi^2/(a^4 b^2) (4.7)"}, {"x1^2 r", "h20 = 4 pi f3 (b f1^2 + f2 f4)/(a b) (4.7)"},
      {"x2^2 r", "h02 = -4 pi f2/(a b f3) (4.7)"}, {"x1^2 x2^2", "h22 = (17 - 25/f3)/4 (4.7)"},
      {"x1^4", "h40 = f3 [2(25 - 21 f3) + 2 a^2b^2 f1^2 (25 - 27 f3) - b(50 - 51 f3)]/24 (4.7)"}};
  return m;
}

template <class I>
using mat = Eigen::Matrix<I, 2, 2>;

// 2x2 product written out: Eigen's operator* and Boost.Interval's templates are ambiguous here.
template <class I>
mat<I> mul(const mat<I>& A, const mat<I>& B) {
  mat<I> C;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) C(i, j) = A(i, 0) * B(0, j) + A(i, 1) * B(1, j);
  return C;
}

// The checks of one run, declared once; each step adds the samples of one group.
template <class I>
struct derivation_run {
  using J = jet<I>;
  using D = dual<I>;
  double tol;
  std::vector<accumulator<I>> ham, s3, lin;
  accumulator<I> canon, energy;
  size_t f_q1, f_q3, f_q3_printed, p_eta, p_xi2eta, p_xi2eta_q, pz_xieta, pz_xi3eta, df_dzeta, df_dq, pde, impact, x_res, x_init, x_det, x_tr, n_res, n_det, n_per = 0;
  J x1 = J::variable(hamiltonian_space(), 0), x2 = J::variable(hamiltonian_space(), 1), one{I(1)};
  I pi = constant_pi<I>();

  explicit derivation_run(double tolerance)
      : tol(tolerance),
        canon(derivation_group::canonical, "{Q, P} of (4.1) in (v, J)", "1 (canonical)", "1", tolerance),
        energy(derivation_group::canonical, "P^2/2 + g Q along the flight", "Gamma(J) = (9 pi^2 g^2 / 8)^(1/3) J^(2/3) (2.9)", "max(1, Gamma)", tolerance) {
    // Hamiltonian checks, one accumulator per monomial of weight 1..4.
    for (int m = 1; m < hamiltonian_space().size(); ++m) {
      const std::string name = monomial_name(hamiltonian_space().exponents(m));
      const auto& pf = printed_formula_names();
      const bool listed = pf.count(name) != 0;
      ham.emplace_back(derivation_group::hamiltonian, name, listed ? pf.at(name) : "0 (absent from (4.4)-(4.6))",
                       listed ? "max(1, |printed|)" : "max(1, largest |printed coefficient| at the point)", tol);
    }
    // series_3_4: the series (3.4) as printed; section3: the rest of Section 3, which the derivation uses
    const auto s3_add = [&](const char* name, const char* printed, const char* scale, derivation_group group = derivation_group::section3,
                            const char* note = "") {
      s3.emplace_back(group, name, printed, scale, tol, note);
      return s3.size() - 1;
    };
    f_q1 = s3_add("f(zeta, q): q coefficient", "exp(-4 zeta) (small-q formula, Section 3)", "1");
    f_q3 = s3_add("f(zeta, q): q^3 coefficient", "(25/12) exp(-4 zeta) (1 - exp(-8 zeta)) (small-q formula, Section 3)", "1");
    f_q3_printed =
        s3_add("f(zeta, q): q^3 coefficient, (3.4) line 1", "(25/12) exp(-4 zeta) (1 - exp(8 zeta)) ((3.4) as printed)", "1", derivation_group::series_3_4,
               "the known misprint of (3.4) (MODEL.md section 6): the small-q formula above it, with exp(-8 zeta), is the one that agrees");
    p_eta = s3_add("p: eta coefficient", "exp(-4Q) ((3.4) line 2)", "1", derivation_group::series_3_4);
    p_xi2eta =
        s3_add("p: xi^2 eta coefficient", "(25/4) exp(-4Q) (1 - exp(-8Q)) ((3.4) line 2 as printed)", "max(1, |derived|)", derivation_group::series_3_4,
               "as printed, (3.4) line 2 is the series in q, not in xi: q = exp(4Q) xi + O(xi^3), so its xi^2 eta coefficient carries an extra exp(8Q) "
               "(next check); (4.5)-(4.7) are derived from (3.3) directly and do not depend on it");
    p_xi2eta_q = s3_add("p: xi^2 eta coefficient, (3.4) read in q", "(25/4) exp(-4Q) (1 - exp(-8Q)) exp(8Q) (q^2 = exp(8Q) xi^2 + ...)", "max(1, |printed|)");
    pz_xieta = s3_add("p_zeta - P: xi eta coefficient", "-4/R ((3.4) line 3)", "1", derivation_group::series_3_4);
    pz_xi3eta = s3_add("p_zeta - P: xi^3 eta coefficient", "50/(3R) ((3.4) line 3)", "1", derivation_group::series_3_4);
    df_dzeta = s3_add("df/dzeta of (3.3), as a series in q", "-4 sin xi / (1 + 4 sin^2 xi) (used in (3.2))", "1");
    df_dq = s3_add("df/dq of (3.3), as a series in q", "(1 + 4 sin^2 q) sin xi / (sin q (1 + 4 sin^2 xi)) (used in (3.2))", "1");
    pde = s3_add("f of (3.3) solves the PDE of Section 3", "df/dzeta + 4 sin q/(1 + 4 sin^2 q) df/dq = 0", "1");
    impact = s3_add("impact law (1.7) in the new variables", "P+ = -P- (3.1), at finite q, eta, P-", "max(1, |P-|)");
    const auto lin_add = [&](const char* name, const char* printed, const char* scale) { lin.emplace_back(derivation_group::linear, name, printed, scale, tol); return lin.size() - 1; };
    x_res = lin_add("X' - M X, M of the derived H2 (5.1)", "0: X(v) of (5.2) solves (5.1)", "max(1, |X'|)");
    x_init = lin_add("X(0) - E", "0 (5.2)", "1");
    x_det = lin_add("det X(2 pi)", "1", "1");
    x_tr = lin_add("tr X(2 pi)", "2A, A = cos 2a + a b sin 2a (5.3)", "max(1, |2A|)");
    n_res = lin_add("N' - M N + lambda N J", "0: N(v) of (6.3) turns (5.1) into (6.1)", "max(1, |N'|)");
    n_det = lin_add("det N(v)", "1 (canonical)", "1");
    n_per = lin_add("N(2 pi) - N(0)", "0 (2 pi-periodic)", "max(1, |N(0)|)");
  }

  // (4.4)-(4.7) at (a, b, v = pi t): every coefficient of the derived K against the printed one; returns K.
  J hamiltonian(const I& a, const I& b, const I& t, const std::string& where) {
    const J K = derived_hamiltonian(a, b, t);
    const auto printed = printed_hamiltonian(a, b, t);
    double big = 1;
    for (const auto& [m, v] : printed) big = std::max(big, magnitude_upper(v));
    for (int m = 1; m < hamiltonian_space().size(); ++m) {
      const auto it = printed.find(m);
      const I pv = it == printed.end() ? I(0) : it->second;
      ham[m - 1].add(K[m], pv, it == printed.end() ? big : scale_of(pv), where);
    }
    return K;
  }

  // Section 3 at zeta = Q (the unperturbed height at this v).
  void section3(const derivation_constants<I>& dc, const I& t, const std::string& where) {
    const I zeta = dc.h * (t * (I(2) - t));
    {
      const J u = solve_implicit_relation(J(-zeta), x1);  // f = q u, q = x1
      const J f = x1 * u;
      const I e4 = exp(I(-4) * zeta), e8 = exp(I(-8) * zeta);
      s3[f_q1].add(f.coefficient({1, 0, 0}), e4, 1, where);
      s3[f_q3].add(f.coefficient({3, 0, 0}), I(25) / I(12) * e4 * (I(1) - e8), 1, where);
      s3[f_q3_printed].add(f.coefficient({3, 0, 0}), I(25) / I(12) * e4 * (I(1) - exp(I(8) * zeta)), 1, where);
      const J w = solve_implicit_relation(J(zeta), x1);  // xi = x1, eta = x2
      const section3_momenta<I> m = section3_change(x1, x2, w);
      s3[p_eta].add(m.p.coefficient({0, 1, 0}), e4, 1, where);
      const I pr = I(25) / I(4) * e4 * (I(1) - e8);
      s3[p_xi2eta].add(m.p.coefficient({2, 1, 0}), pr, scale_of(m.p.coefficient({2, 1, 0})), where);
      const I prq = pr * exp(I(8) * zeta);
      s3[p_xi2eta_q].add(m.p.coefficient({2, 1, 0}), prq, scale_of(prq), where);
      s3[pz_xieta].add(m.pzeta_minus_P.coefficient({1, 1, 0}), I(-4), 1, where);
      s3[pz_xi3eta].add(m.pzeta_minus_P.coefficient({3, 1, 0}), I(50) / I(3), 1, where);
      // f as a jet in (q, dzeta) = (x1, x2): its partial derivatives against the closed forms
      const J uz = solve_implicit_relation(J(-zeta) - x2, x1);
      const J fz = x1 * uz;
      const J xi = fz.part_in(0), u0 = uz.part_in(0);
      const J sxi = sin(xi), sq = sin(x1);
      const J closed_dz = sxi * I(-4) / (one + sxi * sxi * I(4));
      const J closed_dq = (one + sq * sq * I(4)) * u0 * sinc_nilpotent(xi) / (sinc_nilpotent(x1) * (one + sxi * sxi * I(4)));
      const J jet_dq = fz.derivative_in(0);
      J jet_dz(hamiltonian_space());  // d f / d zeta: the x2-linear part, as a series in q (x1^0..x1^3)
      for (int i = 0; i <= 3; ++i) jet_dz[hamiltonian_space().index({i, 0, 0})] = fz.coefficient({i, 1, 0});
      const J pde_res = jet_dz + sq * I(4) / (one + sq * sq * I(4)) * jet_dq;
      for (int i = 0; i <= 3; ++i) {
        s3[df_dzeta].add(jet_dz.coefficient({i, 0, 0}), closed_dz.coefficient({i, 0, 0}), 1, where + ", q^" + std::to_string(i));
        s3[df_dq].add(jet_dq.coefficient({i, 0, 0}), closed_dq.coefficient({i, 0, 0}), 1, where + ", q^" + std::to_string(i));
        s3[pde].add(pde_res.coefficient({i, 0, 0}), I(0), 1, where + ", q^" + std::to_string(i));
      }
    }
  }

  // (4.1): the Poisson bracket in (v, J) with jets in (dv, dJ) = (x1, x2), and (2.9).
  void canonical(const derivation_constants<I>& dc, const I& t, const std::string& where) {
    {
      const J Jj = J(dc.action) + x2;
      const J tj = J(t) + x1 / pi;
      const J f1 = one - tj, f2 = tj * (J(I(2)) - tj);
      const J P = rational_power(Jj, 1, 3) * dc.cP * f1;
      const J Q = rational_power(Jj, 2, 3) * dc.cQ * f2;
      const I bracket = Q.coefficient({1, 0, 0}) * P.coefficient({0, 1, 0}) - Q.coefficient({0, 1, 0}) * P.coefficient({1, 0, 0});
      canon.add(bracket, I(1), 1, where);
      const J E = P * P / I(2) + Q * dc.g;
      const J Gamma = rational_power(Jj, 2, 3) * exp(log(I(9) * pi * pi * dc.g * dc.g / I(8)) / I(3));
      for (int i = 0; i <= 1; ++i) energy.add(E.coefficient({0, i, 0}), Gamma.coefficient({0, i, 0}), scale_of(Gamma.constant()), where + (i ? ", d/dJ" : ""));
    }
  }

  // The linear theory at v = pi t, with M from the derived H2: dx/dv = (dx/dt) / (dv/dt), dv/dt = dK/dr.
  void linear(const model_params<I>& mp, const J& K, const I& t, int k, const std::optional<I>& lambda, const std::optional<I>& kappa, mat<I>& N0,
              const std::string& where) {
    const auto X_at = [&](const I& v) { return fundamental_matrix(mp, flight(mp, D(v, I(1)))); };
    {
      const I Kr = K.coefficient({0, 0, 1});
      mat<I> M;
      M << I(0), I(2) * K.coefficient({0, 2, 0}) / Kr, -(I(2) * K.coefficient({2, 0, 0}) / Kr), I(0);
      const I v = pi * t;
      const mat2<D> Xd = X_at(v);
      mat<I> X, Xp;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) { X(i, j) = Xd(i, j).v; Xp(i, j) = Xd(i, j).d; }
      const mat<I> MX = mul(M, X);
      double sx = 1;
      for (int i = 0; i < 4; ++i) sx = std::max(sx, magnitude_upper(Xp(i)));
      for (int i = 0; i < 4; ++i) lin[x_res].add(Xp(i), MX(i), sx, where);
      if (k == 0)
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) lin[x_init].add(X(i, j), I(i == j ? 1 : 0), 1, where);
      if (kappa) {
        const mat2<D> Nd = normalising_matrix(mp, Xd, D(v, I(1)));
        mat<I> N, Np, Jm;
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) { N(i, j) = Nd(i, j).v; Np(i, j) = Nd(i, j).d; }
        Jm << I(0), I(1), I(-1), I(0);
        mat<I> rhs = mul(M, N);
        const mat<I> NJ = mul(N, Jm);
        for (int i = 0; i < 4; ++i) rhs(i) = rhs(i) - NJ(i) * *lambda;
        double sn = 1;
        for (int i = 0; i < 4; ++i) sn = std::max(sn, magnitude_upper(Np(i)));
        for (int i = 0; i < 4; ++i) lin[n_res].add(Np(i), rhs(i), sn, where);
        lin[n_det].add(N(0, 0) * N(1, 1) - N(0, 1) * N(1, 0), I(1), 1, where);
        if (k == 0) N0 = N;
      }
    }
  }

  // Once per point: the monodromy X(2 pi) and the periodicity of N.
  void monodromy(const model_params<I>& mp, const I& A, const std::optional<I>& kappa, const mat<I>& N0, const std::string& pt) {
    const auto X_at = [&](const I& v) { return fundamental_matrix(mp, flight(mp, D(v, I(1)))); };
    const mat2<D> X2d = X_at(I(2) * pi);
    mat<I> X2;
    for (int i = 0; i < 4; ++i) X2(i) = X2d(i).v;
    lin[x_det].add(X2(0, 0) * X2(1, 1) - X2(0, 1) * X2(1, 0), I(1), 1, pt);
    lin[x_tr].add(X2(0, 0) + X2(1, 1), I(2) * A, scale_of(I(2) * A), pt);
    if (kappa) {
      const mat2<D> N2d = normalising_matrix(mp, X2d, D(I(2) * pi, I(1)));
      double s0 = 1;
      for (int i = 0; i < 4; ++i) s0 = std::max(s0, magnitude_upper(N0(i)));
      for (int i = 0; i < 4; ++i) lin[n_per].add(N2d(i).v, N0(i), s0, pt);
    }
  }

  // The impact law at finite amplitudes: at zeta = 0, xi = f(0, q) = q by (3.3).
  void impact_law() {
{
  const char* qs[] = {"0.3", "-0.7", "1.2"};
  const char* etas[] = {"0.2", "-0.05"};
  const char* Ps[] = {"-0.9", "-0.1"};
  for (const char* qtext : qs)
    for (const char* etext : etas)
      for (const char* ptext : Ps) {
        const I q = parse_interval<I>(qtext), eta = parse_interval<I>(etext), Pm = parse_interval<I>(ptext);
        const I s = sin(q), xi = q, sx = sin(xi);
        const I dfdq = (I(1) + I(4) * s * s) * sx / (s * (I(1) + I(4) * sx * sx));
        const I dfdz = I(-4) * sx / (I(1) + I(4) * sx * sx);
        const I p = eta * dfdq, pz_minus = Pm + eta * dfdz;
        const I pz_plus = -pz_minus - I(8) * s * p / (I(1) + I(4) * s * s);  // (1.7), R = 1
        const I Pp = pz_plus - eta * dfdz;                                    // (3.2), eta unchanged
        s3[impact].add(Pp, -Pm, scale_of(Pm), std::string("q = ") + qtext + ", eta = " + etext + ", P- = " + ptext);
      }
}

  }

  void collect(derivation_result& res) {
    for (auto& a : ham) res.checks.push_back(a.finish());
    for (auto& a : s3) res.checks.push_back(a.finish());
    res.checks.push_back(canon.finish());
    res.checks.push_back(energy.finish());
    for (auto& a : lin)
      if (a.c.samples > 0) res.checks.push_back(a.finish());
    for (const auto& c : res.checks)
      (c.verdict == check_outcome::agrees ? res.agrees : c.verdict == check_outcome::disagrees ? res.disagrees : res.undecided)++;
  }
};

template <class I>
derivation_result run(const derivation_options& o) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  derivation_result res;
  res.options = o;
  res.arithmetic = interval_traits<I>::name;
  derivation_run<I> dr(o.tolerance);
  double t_ham = 0, t_s3 = 0, t_can = 0, t_lin = 0;
  const auto lap = [](clock::time_point& since) { const auto now = clock::now(); const double s = std::chrono::duration<double>(now - since).count(); since = now; return s; };
  for (const auto& [as, bs] : o.points) {
    const I a = parse_interval<I>(as), b = parse_interval<I>(bs);
    if (!(a.lower() > 0) || !(b.lower() > 0)) throw std::invalid_argument("derivation point a = " + as + ", b = " + bs + ": a and b must be > 0");
    const derivation_constants<I> dc = derivation_constants<I>::make(a, b);
    const std::string pt = "a = " + as + ", b = " + bs;
    // the linear normal form needs the point inside a stability region
    const I A = monodromy_half_trace(a, b);
    const auto strip = strip_of(a);
    const bool stable = strip && certainly_below(abs(A), 1);
    std::optional<I> lambda, kappa;
    if (stable) {
      lambda = characteristic_exponent(A, *strip);
      try { kappa = kappa_of(sin_two_pi_lambda(A, *strip), a); } catch (const std::domain_error&) {}
    }
    if (!kappa) res.skipped.push_back(pt + ": not certainly inside a stability region (|A| < 1), so the checks of N(v) do not apply");
    model_params<I> mp;
    mp.a = a;
    mp.b = b;
    mp.lambda = lambda.value_or(I(0));
    mp.kappa = kappa.value_or(I(1));
    mp.finish();
    mat<I> N0;
    for (int k = 0; k < o.v_samples; ++k) {
      auto since = clock::now();
      const I t = I(2 * k) / I(o.v_samples);
      const std::string where = pt + ", v = pi * " + std::to_string(2 * k) + "/" + std::to_string(o.v_samples);
      const jet<I> K = dr.hamiltonian(a, b, t, where);
      t_ham += lap(since);
      dr.section3(dc, t, where);
      t_s3 += lap(since);
      dr.canonical(dc, t, where);
      t_can += lap(since);
      dr.linear(mp, K, t, k, lambda, kappa, N0, where);
      t_lin += lap(since);
    }
    auto since = clock::now();
    dr.monodromy(mp, A, kappa, N0, pt);
    t_lin += lap(since);
  }
  dr.impact_law();
  dr.collect(res);
  res.step_seconds = {{"hamiltonian (4.4)-(4.7)", t_ham}, {"section 3 and (3.4)", t_s3}, {"(4.1) canonical, (2.9)", t_can}, {"linear theory (5.1)-(6.3)", t_lin}};
  res.seconds = std::chrono::duration<double>(clock::now() - t_start).count();
  return res;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parse_derivation_points(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream ps(text);
  for (std::string item; std::getline(ps, item, ';');) {
    std::istringstream is(item);
    std::vector<std::string> ab;
    for (std::string w; is >> w;) ab.push_back(w);
    if (ab.size() != 2 || !is_decimal_literal(ab[0]) || !is_decimal_literal(ab[1]) || !(std::stod(ab[0]) > 0 && std::stod(ab[1]) > 0))
      throw std::invalid_argument("points must be 'A B; A B; ...' with decimals A, B > 0, got '" + item + "'");
    out.emplace_back(ab[0], ab[1]);
  }
  if (out.empty()) throw std::invalid_argument("points must list at least one 'A B'");
  return out;
}

derivation_result check_derivation(const derivation_options& o) {
  if (o.points.empty()) throw std::invalid_argument("derivation: no sample points");
  for (const auto& [a, b] : o.points)
    if (!is_decimal_literal(a) || !is_decimal_literal(b)) throw std::invalid_argument("derivation point '" + a + " " + b + "' is not two decimals");
  if (o.v_samples < 1 || o.v_samples > 4096) throw std::invalid_argument("derivation: v samples must be in 1..4096");
  if (o.precision_bits < 53 || o.precision_bits > 4096) throw std::invalid_argument("derivation: precision must be in 53..4096 bits");
  if (!(o.tolerance > 0 && o.tolerance < 1)) throw std::invalid_argument("derivation: tolerance must be in (0, 1)");
  if (o.precision_bits == 53) return run<idouble>(o);
  precision_guard guard(o.precision_bits);
  return run<imp>(o);
}

json::value derivation_json(const derivation_result& r) {
  json::array checks, pts, skipped, steps;
  for (const auto& c : r.checks)
    checks.push_back(json::object{{"group", derivation_group_text(c.group)}, {"quantity", c.name}, {"compared_with", c.printed}, {"scale", c.scale}, {"verdict", check_outcome_text(c.verdict)},
                                  {"samples", c.samples}, {"max_scaled_discrepancy_upper", format_upper(idouble(c.max_discrepancy), 17)}, {"worst_point", c.worst_point},
                                  {"derived_at_worst", c.derived_at_worst}, {"printed_at_worst", c.printed_at_worst}, {"note", c.note}});
  for (const auto& [a, b] : r.options.points) pts.push_back(json::object{{"a", a}, {"b", b}});
  for (const auto& s : r.skipped) skipped.push_back(s);
  for (const auto& [s, t] : r.step_seconds) steps.push_back(json::object{{"step", s}, {"seconds", t}});
  return json::object{{"method", "truncated Taylor jets in (x1, x2, r), weights 1, 1, 2, weighted degree <= 4, over interval coefficients; "
                                 "implicit relation (3.3) solved by chord iteration in jets; derivatives of X and N by forward differentiation"},
                      {"arithmetic", r.arithmetic},
                      {"precision_bits", r.options.precision_bits},
                      {"tolerance", r.options.tolerance},
                      {"points", pts},
                      {"v_samples", r.options.v_samples},
                      {"agrees", r.agrees},
                      {"disagrees", r.disagrees},
                      {"undecided", r.undecided},
                      {"checks", checks},
                      {"skipped", skipped},
                      {"step_seconds", steps},
                      {"seconds", r.seconds},
                      {"software", software_json()},
                      {"run", run_json()}};
}

}  // namespace diskcert
