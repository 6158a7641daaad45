#pragma once
// The report of one claim: its JSON certificate (claim, statement, verdict, checks, and the
// certificate it was judged on) and its Markdown page.
#include <string>
#include <vector>

#include "proof/claim.hpp"
#include "proof/claim_limits.hpp"
#include "json/json.hpp"

namespace diskcert {

// `certificate` is certify_json or derivation_json of the result the claim was judged on.
json::value claim_report_json(const claim& c, const claim_verdict& v, const json::value& certificate);
// `certificate_md` is certify_markdown or derivation_markdown of that result.
std::string claim_report_markdown(const claim& c, const claim_verdict& v, const std::string& certificate_md);

}  // namespace diskcert
