#pragma once
// The diagram (diagram/diagram.hpp) as a figure (SVG), a table of boxes (CSV), a page (Markdown) and the
// certificate `check` rereads (diagram.json).
#include <string>

#include "diagram/diagram.hpp"
#include "json/json.hpp"

namespace diskcert {

std::string diagram_svg(const diagram_result& d);
std::string diagram_csv(const diagram_result& d);
std::string diagram_markdown(const diagram_result& d);
// diagram.json, the certificate `check` rereads: per region every chain with its boxes' exact ends
// (hexadecimal doubles) and gaps, and the certify certificate of the resonance curve.
json::value diagram_json(const diagram_result& d);

}  // namespace diskcert
