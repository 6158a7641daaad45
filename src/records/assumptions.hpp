#pragma once
// What every certificate of the paper route rests on beyond the arithmetic, stated once for all
// reports: the formulas of the paper it takes as given, and how each is checked.
namespace diskcert {

inline const char* model_basis() {
  return "the Hamiltonian (4.4)-(4.7) of the paper as printed (it agrees with a derivation from (1.6) checked at sample points: "
         "claim perturbed_hamiltonian), X(v) (5.2) and N(v) (6.3) with the misprints corrected as in MODEL.md";
}

inline const char* integrand_basis() {
  return "the integrands of (6.7), (6.9) in closed form (averages and one Fourier coefficient of K2, K4 on the unit circle); "
         "their equality with the printed integrands is an algebraic identity, checked numerically at sample points by the "
         "test suite, not proved symbolically";
}

}  // namespace diskcert
