#pragma once
// Reading a plane certificate back, for the checker and for plane merge (which proves every box of
// every tile again before it says certified).
#include "json/json.hpp"
#include "verify/plane_certificate.hpp"

namespace diskcert {

// A plane certificate written by plane_json(r, true) read back: options (region, the exact set,
// tile), rectangle, evaluated, merged_from_tiles, seconds and every box with its kind (and a zero_curve
// box's bottom_sign and meets_resonance).  Counts, areas, chains and the verdict are not read: they are
// recomputed from the boxes (plane_tally).  input_error on anything malformed.
plane_result read_plane_certificate(const json::value& j);

}  // namespace diskcert
