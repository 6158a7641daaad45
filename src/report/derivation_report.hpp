#pragma once
// A derivation certificate in words (Markdown): every check with its outcome, samples and worst
// discrepancy (its JSON is derivation_json, derivation/check_derivation.hpp).
#include <string>

#include "derivation/check_derivation.hpp"

namespace diskcert {

std::string derivation_markdown(const derivation_result& r);

}  // namespace diskcert
