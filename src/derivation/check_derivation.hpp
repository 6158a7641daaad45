#pragma once
// Verification of the paper's Sections 3-6 formulas from first principles.
//
// check_derivation(options) runs, at every sample point (a, b) of options.points and every
// v = pi t, t = 2k/N (k = 0..N-1, one free flight), in the chosen arithmetic:
//   * the jet of the perturbed Hamiltonian K derived from (1.6) (derivation/perturbed_hamiltonian.hpp)
//     against (4.5)-(4.7), monomial by monomial up to weight 4 (x1, x2 weight 1, r weight 2);
//   * Section 3: the small-q series of f and the series (3.4) for f, p and p_zeta, the
//     partial derivatives of f used in (3.2) against the jet of f from (3.3), and the PDE that
//     makes (1.7) become (3.1); the impact law P+ = -P- at finite (q, eta, P-);
//   * (4.1): the Poisson bracket {Q, P}_(v, J) = 1 (canonical);
//   * the linear theory: X(v) (5.2) solves the linear system of the derived H2 (5.1) (residual
//     X' - M X with X' by forward differentiation), X(0) = E, det X(2 pi) = 1, tr X(2 pi) = 2A
//     (5.3); N(v) (6.3) turns it into (6.1): N' - M N + lambda N J = 0, det N = 1, N(2 pi) = N(0)
//     (only at points inside a stability region, where lambda and kappa exist).
// Each check is a list of enclosures D of a scaled discrepancy (derived minus printed, divided by
// a scale S stated with the check, S >= 1).  A check
//   disagrees  if some D excludes 0 (the printed formula is certainly wrong there);
//   agrees     if every |D| <= tolerance (rigorous upper bounds);
//   undecided  otherwise.
// Agreement at sample points is a rigorous statement about those points, not a proof of an
// identity in (a, b, v); a disagreement at one point refutes the printed formula.
#include <string>
#include <vector>

#include "json/json.hpp"

namespace diskcert {

struct derivation_options {
  std::vector<std::pair<std::string, std::string>> points;  // (a, b) as decimal strings
  int v_samples = 16;
  int precision_bits = 128;  // 53: double intervals; otherwise MPFR intervals
  double tolerance = 1e-25;
};

// What a check compares: (4.5)-(4.7); the rest of Section 3 the chain uses; (3.4) as printed (not
// used by the chain); (4.1) and (2.9); the linear theory.
enum class derivation_group { hamiltonian, section3, series_3_4, canonical, linear };
inline const char* derivation_group_text(derivation_group g) {
  switch (g) {
    case derivation_group::hamiltonian: return "hamiltonian";
    case derivation_group::section3: return "section3";
    case derivation_group::series_3_4: return "series_3_4";
    case derivation_group::canonical: return "canonical";
    case derivation_group::linear: return "linear";
  }
  return "";
}
enum class check_outcome { agrees, disagrees, undecided };
inline const char* check_outcome_text(check_outcome c) {
  return c == check_outcome::agrees ? "agrees" : (c == check_outcome::disagrees ? "disagrees" : "undecided");
}

struct derivation_check {
  derivation_group group = derivation_group::hamiltonian;
  std::string name;       // e.g. "x1^2 r"
  std::string printed;    // the formula compared against, with its equation number
  std::string scale;      // what S is
  check_outcome verdict = check_outcome::undecided;
  int samples = 0;
  double max_discrepancy = 0;   // max over samples of an upper bound of |D|
  std::string worst_point;      // where it was reached
  std::string derived_at_worst, printed_at_worst;  // enclosures there (decimal, outward)
  std::string note;       // e.g. how a disagreeing formula reads correctly
};

struct derivation_result {
  derivation_options options;
  std::string arithmetic;
  std::vector<derivation_check> checks;
  int agrees = 0, disagrees = 0, undecided = 0;
  std::vector<std::string> skipped;  // points where the linear normal-form checks do not apply, and why
  double seconds = 0;
  std::vector<std::pair<std::string, double>> step_seconds;
};

// "A B; A B; ..." -> the (a, b) pairs; throws std::invalid_argument unless each is two decimals > 0.
std::vector<std::pair<std::string, std::string>> parse_derivation_points(const std::string& text);

// Throws std::invalid_argument for malformed points (not decimals, a <= 0 or b <= 0), a
// precision outside 53..4096 or a v_samples outside 1..4096.
derivation_result check_derivation(const derivation_options& options);

json::value derivation_json(const derivation_result& r);

}  // namespace diskcert
