#pragma once
// The outputs of `diskcert simulate` (map/simulate.hpp): numerical evidence, not a proof, and labelled so
// in every one of them.  One run as CSV, SVG and JSON; a sweep in b as CSV and SVG (the published ends
// of the region's section marked).
#include <string>
#include <vector>

#include "json/json.hpp"
#include "map/simulate.hpp"
#include "verify/curve_certificate.hpp"

namespace diskcert {

extern const char* const evidence_label;  // "numerical evidence, not a proof: ..."
std::string simulation_csv(const simulation_result& r);
std::string simulation_svg(const simulation_result& r);
json::value simulation_json(const simulation_result& r);
std::string sweep_csv(const std::vector<simulation_result>& rs);
std::string sweep_svg(const std::vector<simulation_result>& rs, const std::vector<published_endpoint>& ends);

}  // namespace diskcert
