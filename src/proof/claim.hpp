#pragma once
// Claims of the paper as files, and the judgement of a claim against a certificate.
//
// Claim files (one claim each, "key: value" lines, '#' comments):
//   claim: endpoint | section | delta_zero_inside_section | end_stability | plane | perturbed_hamiltonian | series_3_4
//   region: L                          (endpoint, section, delta_zero_inside_section, end_stability, plane)
//   side: left | right                 (endpoint, end_stability)
//   published: 1.18188 [1.26758]       (endpoint, end_stability: one value, the printed end that locates the
//                                       bracket; section: left and right, as printed)
//   verdict: stable | unstable         (end_stability: the motion at the end itself, which the paper leaves
//                                       open; decided by the sixth-order test, doc/higher-order.md)
//   range: LO HI                       (section, delta_zero_inside_section: the b-range checked)
//   width: 1e-30                       (optional)
//   eta: E, b_min: B, b_max: B         (plane: the set S = {|A| <= 1 - eta, b_min <= b <= b_max}; defaults
//                                       1e-3, 1e-3, 20; plane/plane.hpp)
//   source: where the paper prints it  (optional, free text)
// and for the derivation claims (derivation/check_derivation.hpp):
//   points: A B; A B; ...              (sample parameter points, decimals)
//   v_samples: N                       (v = pi 2k/N, k < N; default 16)
//   precision: BITS                    (53: double intervals; default 128)
//   tolerance: T                       (on every scaled discrepancy; default 1e-25)
//
// Outcomes: certified (the printed statement holds, to its printed digits), refuted (it does not;
// the certified truth is reported beside it), undecided (the certificate does not decide).  A
// verdict that holds only at sample points says so in its scope.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "verify/curve_certificate.hpp"
#include "verify/plane_certificate.hpp"
#include "derivation/check_derivation.hpp"
#include "util/input.hpp"

namespace diskcert {

enum class claim_kind { endpoint, section, delta_zero_inside_section, end_stability, plane, perturbed_hamiltonian, series_3_4 };
const char* claim_kind_text(claim_kind k);

struct claim {
  std::string file, name, source, text;  // text: the file as read
  claim_kind kind = claim_kind::endpoint;
  int region = 0;
  curve_fn side = curve_fn::left;  // endpoint claims: left or right
  std::vector<std::string> published;
  std::optional<stability> verdict;  // end_stability: stable or unstable (the motion claimed at the end)
  std::string range_lo, range_hi;  // empty: endpoints only
  std::string eta = "1e-3", b_min = "1e-3", b_max = "20";  // plane: the set S, as decimals
  double width = 1e-30;
  witness witnesses = witness::paper;  // 'witness:' paper | map | both: whose sign change proves the zeros
  derivation_options derivation;  // the derivation claims
  bool is_derivation() const { return kind == claim_kind::perturbed_hamiltonian || kind == claim_kind::series_3_4; }
};

// Reads and checks a claim file; throws input_error naming file and line for anything malformed.
claim parse_claim(const std::string& path);
// The same for claim text given directly (`file` names it in messages).
claim parse_claim_text(const std::string& text, const std::string& file);

// The statement of the claim in words, as the paper makes it.
std::string claim_statement(const claim& c);

// The published values a claim's certify run compares: those of the file (data/published_sections.csv
// by default) and the claim's own printed values that the file does not list (a user checking a number
// of their own), noted as stated by the claim.  The checker derives the same list from the claim.
std::vector<published_endpoint> published_for(const claim& c, const std::vector<published_endpoint>& file);
std::vector<published_endpoint> own_printed_values(const claim& c, const std::vector<published_endpoint>& file);  // the second part

// A key shared by the claims that need the same certify run (certify/claim_job.hpp) or derivation.
std::string certify_job_key(const claim& c);
std::string derivation_job_key(const claim& c);

enum class claim_outcome { certified, refuted, undecided };
const char* claim_outcome_text(claim_outcome o);
std::optional<claim_outcome> claim_outcome_of(std::string_view t);  // the inverse of claim_outcome_text

struct claim_check {
  std::string what, result;
};

struct claim_verdict {
  claim_outcome outcome = claim_outcome::undecided;
  std::string scope;  // where the verdict holds when not everywhere ("at the sample points"), or empty
  std::vector<std::string> reasons;
  std::vector<claim_check> checks;
  std::string said() const { return std::string(claim_outcome_text(outcome)) + (scope.empty() ? "" : " " + scope); }
};

// The judgement of an endpoint, section, delta_zero_inside_section or end_stability claim on a certify_result
// made by certify_job(c, ...) (certify/claim_job.hpp).
claim_verdict judge(const claim& c, const certify_result& r);
// Whether a section end cut by the range, known to lie beyond `bound` (below it when `below`: a left end
// cut by the range's start; above it otherwise), can round to `printed` (plain decimal digits): false
// exactly when every number rounding to those digits lies on the wrong side of bound (or on it).
bool printed_end_possible(const std::string& printed, const mp_real& bound, bool below);
// plane: the run a plane claim needs (the set enclosed from its decimals so that S only grows), and
// its judgement: certified when the plane is (no box undecided, every delta = 0 chain a graph),
// otherwise undecided (a box certificate cannot refute the paper's sentence).
plane_options plane_job(const claim& c);
// The points of A = 0 in S are not claimed by the plane: its judgement names the section claim of the
// region as what decides them (a claim report stands on its own certificate alone).
claim_verdict judge_plane(const claim& c, const plane_result& r);
// perturbed_hamiltonian: every check the chain rests on agrees; series_3_4: the printed (3.4) agrees.
claim_verdict judge_derivation(const claim& c, const derivation_result& r);

}  // namespace diskcert
