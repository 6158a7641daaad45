#pragma once
// The checker's parts, one per certificate kind (see checker.hpp).  Each throws
// check_detail::failure (reading.hpp) at the first item that fails; `items` counts those that held.
// Not an API: check_document is the entry point.
#include <optional>
#include <vector>

#include "verify/curve_certificate.hpp"
#include "check/checker.hpp"
#include "json/json.hpp"

namespace diskcert {
struct plane_result;
struct curve_box;
enum class chain_kind;
}

namespace diskcert::check_detail {

enum class certificate_kind { none, claim_report, derivation, certify, diagram, plane, dashed, regions, physical, evaluation };
certificate_kind kind_of(const json::value& doc);  // by the keys that tell the kinds apart (not marked read)
bool reads_strictly(certificate_kind k);

bool is_evaluation_certificate(const json::value& doc);
bool is_physical_certificate(const json::value& doc);
bool is_diagram_certificate(const json::value& doc);
bool is_plane_certificate(const json::value& doc);
bool is_dashed_certificate(const json::value& doc);
bool is_regions_certificate(const json::value& doc);

void check_evaluation(const json::value& doc, int& items);  // check_eval.cpp
void check_physical(const json::value& doc, int& items);    // check_eval.cpp
void check_diagram(const json::value& doc, const check_options& opts, int& items);  // check_diagram.cpp
// A plane certificate with its box list: every box proved again, the exact cover of its rectangle
// (a tile's: its a-range), and the counts, chains and verdict recomputed against the recorded ones.
plane_result check_plane(const json::value& doc, const check_options& opts, int& items);  // check_plane.cpp
// A plane claim's box list, read from the file its certificate names (in opts.directory).
json::value read_box_list_file(const json::value& cert, const check_options& opts);        // check_plane.cpp
// A dashed-curve certificate (check_dashed.cpp): its chain, every node of every chain box's tree and every
// special point recomputed, the counts and the verdict.
void check_dashed(const json::value& doc, const check_options& opts, int& items);
// A regions certificate (check_regions.cpp): every row's certify and dashed certificate rechecked, the
// rows and totals derived, the set of regions the one its from, to and tile give.
void check_regions(const json::value& doc, const check_options& opts, int& items);
// A chain {kind, guarantee, boxes (exact ends), gaps} of region l whose kind k is derived from where it
// stands (a dashed certificate's chain is of kind delta_zero; a diagram region's chains are border,
// resonance, delta_zero in that order): the recorded kind and guarantee must be k's, every box has
// k's guarantee, and the chain's order (check_diagram.cpp).
void check_chain(int l, const json::value& chain, chain_kind k, int threads, int& items);
// Exact (hexadecimal) ends that must be doubles.
double exact_double(const json::value& b, const std::string& key);
curve_box exact_curve_box(const json::value& b);
// What a certify certificate is checked against, from outside it: the published values it must compare
// (the claim's and data/published_sections.csv's, never its own list), and whether its ends carry the
// sixth-order test (an end_stability claim's do; unset: as the certificate records it).
struct certify_expectation {
  std::vector<published_endpoint> published;
  std::optional<bool> higher_order;
};
certify_result check_certify(const json::value& c, const certify_expectation& e, const check_options& opts, int& items);  // check_certify.cpp
// The published values of the check's file (a file that cannot be read fails the published item), and
// what a certify certificate on its own is checked against: those values for its region (checker.cpp).
std::vector<published_endpoint> published_values_of(const check_options& opts);
certify_expectation bare_certify_expectation(const check_options& opts);
// One zero of a certify certificate: re-proved whatever the file says (check_certify.cpp); `bracket`
// receives its decimal bracket as printed.
struct zero_check_args {
  int l;
  witness wit;
  double width;
  bool higher_order;
};
certified_root check_zero(const zero_check_args& a, const json::value& z, json::value& bracket, int& items);

}  // namespace diskcert::check_detail
