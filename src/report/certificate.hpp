#pragma once
// Rendering of a certify_result: JSON (its keys are a contract: scripts read them), Markdown for people, text.
#include <string>

#include "verify/curve_certificate.hpp"
#include "json/json.hpp"

namespace diskcert {

json::value certify_json(const certify_result& r);
std::string certify_markdown(const certify_result& r);
std::string certify_text(const certify_result& r);

}  // namespace diskcert
