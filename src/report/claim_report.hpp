#pragma once
// The report of one claim: its JSON certificate (claim, statement, verdict, checks, and the
// certificate it was judged on) and its Markdown page.
#include <string>
#include <vector>

#include "proof/claim.hpp"
#include "report/json.hpp"

namespace diskcert {

// What the certificate of claim c does not prove, one item per line (the "does_not_prove" key and
// the page's box): the rest of the curve or what lies beyond the range, the section ends, the rest of
// the region, the model it rests on; for derivation claims, what lies between the sample points.
enum class limit_kind { rest_of_curve, beyond_range, section_ends, off_curve, model, framework, between_samples, identities };
const char* limit_kind_text(limit_kind k);  // the "kind" of each does_not_prove item
struct claim_limit {
  limit_kind kind;
  std::string text;
};
std::vector<claim_limit> claim_limits(const claim& c);

// `certificate` is certify_json or derivation_json of the result the claim was judged on.
json::value claim_report_json(const claim& c, const claim_verdict& v, const json::value& certificate);
// `certificate_md` is certify_markdown or derivation_markdown of that result.
std::string claim_report_markdown(const claim& c, const claim_verdict& v, const std::string& certificate_md);

}  // namespace diskcert
