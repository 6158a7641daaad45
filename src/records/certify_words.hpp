#pragma once
// The words a certify certificate carries, shared by its writer (report/certificate.cpp) and the
// checker (check/checker.cpp), which requires them equal: each is a fixed text, or a pure function of
// values the checker has re-proved (the roots, their sixth-order results).  Nothing here computes a
// number or decides anything; a certificate whose words were edited is refused by the checker.
#include <string>
#include <utility>
#include <vector>

#include "verify/curve_certificate.hpp"
#include "json/json.hpp"

namespace diskcert {

// The method block: how each item of the certificate was found and proved.
json::value certify_method_json();

// The fields of a certify certificate carried unchecked, as paths ("a.b", "list[].c": every element):
// provenance (the build, the run, timings) and the search's own history.  The certificate lists them
// under "unchecked_provenance"; the checker requires the list to be this one and reads nothing else
// unchecked.
const std::vector<std::string>& certify_provenance_paths();

// The fixed words of the small-b tail's block (its quantities, form, inequality, arithmetic).
json::object tail_words();
// The large-b tail's fixed words (large_b_tail.hpp): its variable, quantities, form, limits and inequality.
json::object large_tail_words();
// Everything of the large-b tail that is computed from (l, b_from): the bound on eps, the limits and the
// enclosures at eps = 0, the pieces, their hulls, status, verdict and note.  The checker recomputes it.
json::object large_tail_computed_json(const large_b_tail& t);

// The sixth-order criterion at an end, in words (doc/higher-order.md).
std::string end_criterion_text(const higher_order_result& h);

// The flagged points (the sections' ends that fourth order does not decide, and that the sixth-order
// test, when asked for, does not decide either) and the decided points (the crossings of delta = 0,
// unstable by (6.9); the ends decided at sixth order), from the roots in order.  `bracket(i)` is the
// decimal bracket of root i as the certificate prints it.
std::pair<json::array, json::array> point_decisions_json(const std::vector<certified_root>& roots, const std::vector<json::value>& brackets);

}  // namespace diskcert
