#pragma once
// What a claim's certificate does not prove: a pure function of the claim (its kind, range, witness),
// stated by every claim report and required equal by the checker.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "proof/claim.hpp"

namespace diskcert {

// What the certificate of claim c does not prove, one item per line (the "does_not_prove" key and
// the page's box): the rest of the curve or what lies beyond the range, the section ends, the rest of
// the region, the model it rests on; for derivation claims, what lies between the sample points.
enum class limit_kind { rest_of_curve, beyond_range, section_ends, off_curve, model, framework, between_samples, identities };
const char* limit_kind_text(limit_kind k);  // the "kind" of each does_not_prove item
std::optional<limit_kind> limit_kind_of(std::string_view t);  // its inverse
struct claim_limit {
  limit_kind kind;
  std::string text;
};
std::vector<claim_limit> claim_limits(const claim& c);

}  // namespace diskcert
