#pragma once
// The certificate checker: re-verifies a certificate from its JSON alone, without searching.
//
// check_document(doc) takes what `prove` writes per claim (a claim report: claim text, verdict and
// the certificate it was judged on) or what `certify`, `derive`, `eval`, `physical` (--format json)
// and `diagram` (diagram.json) write, and checks, in this order, every item another person needs to trust it:
//   certify certificates
//     region        : region in 1..max_region and n = 2l - 1;
//     zeros         : each bracket's decimal ends are the exact (hexadecimal) ends rounded outward
//                     to the digits printed; its exact ends are representable at the recorded
//                     precision; "exists": the curve function has certified opposite signs at the
//                     two exact ends, evaluated at that precision; "unique": an enclosure of its
//                     derivative over the whole bracket excludes 0; the width is <= the recorded width;
//     whole curve   : the decimal range lies inside the exact range; every decided box, evaluated
//                     again in its recorded arithmetic, gives the recorded sign of each of
//                     delta + rho, delta - rho, delta (certain on the box, or a simple zero or none
//                     by a derivative excluding 0 and certified signs at the box's exact ends); the
//                     boxes tile the exact range with no gap or overlap (exact comparison); the motion
//                     at both ends of the range is the recorded one;
//     structure     : the sections read off the zeros again (verify/structure.cpp) are the recorded
//                     ones, and so is whole_curve_certified;
//     published     : every published-value comparison is recomputed from the exact brackets;
//   derivation certificates: the checks are run again at the recorded points, samples, precision
//     and tolerance (they involve no search) and each outcome must be the recorded one;
//   claim reports: the claim is parsed again from the recorded claim text and judged again on the
//     rechecked certificate (proof/claim.hpp); the outcome must be the recorded verdict;
//   eval and physical certificates (check_eval.cpp): the point is evaluated again from its recorded
//     input texts (model/point_eval.hpp; physical: (4.8) from the SI inputs) in the recorded
//     arithmetic and precision, by the recorded route (required); every recorded enclosure must contain
//     the recomputed one (exact comparison of its decimal ends), the verdicts and routes_agree must be
//     the recomputed ones, and the whole certificate must be the one derived from the recomputation
//     (check/derived.hpp: region, n, reasons, proof, the map block, the --tol record; only the blocks of
//     the recorded route);
//   diagram certificates (check_diagram.cpp): every box of every chain has its guarantee, proved again
//     from its exact ends (chain_box_holds, verify/chain_box.hpp); a region's chains are the border, the
//     resonance curve and delta = 0 in that order (kinds and guarantee texts derived); a chain's boxes
//     are consecutive in a except at its recorded gaps; the resonance curve's certify certificate is
//     rechecked as above;
//   plane certificates (check_plane.cpp): every box proved again from its ends, the exact cover of the
//     rectangle or of the tile's a-range (derived from its index and count), and the whole certificate
//     derived from the set and the boxes (counts, chains, areas, the set's decimals, texts);
//   dashed certificates (check_dashed.cpp): the chain as a diagram's (of kind delta_zero), every special
//     point's box proved again and its record derived from the proof, every chain box's tree walked and
//     each node tested again and its record derived from the test, the counts and verdict_along_curve
//     recomputed;
//   regions certificates (check_regions.cpp): every row's certify certificate rechecked as above (a whole
//     curve on (0, inf) with the sixth-order test, of the row's region) and its dashed certificate, if
//     any, as above; each row and the totals derived from them (records/regions_record.hpp); the rows
//     are exactly the regions that from, to and tile give, in order.
// Eval, physical, plane, dashed, regions and diagram certificates are read strictly (reads_strictly): a field
// the checker never read fails (unchecked_field); provenance (software, run, timings, seconds) is
// carried unchecked.
// The first item that fails ends the check and is named in the result.
//
// What it calls: the evaluator (model/, model/point_eval.hpp), the diagram box predicate, the curve functions and the per-box decision
// (model/curve_functions.hpp, decide_box in roots/decide.hpp, prove_unique_zero in
// roots/root_refine.hpp), the certificate structure (verify/structure.cpp), the claim judgement
// (proof/claim.cpp), the derivation checks, the JSON reader and the interval layer.  Not the
// branch-and-bound search, the root refinement, the precision ladders or the report writers.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "verify/curve_certificate.hpp"
#include "json/json.hpp"

namespace diskcert {

enum class check_item {
  none,          // every item holds
  not_a_certificate,  // the document is of no kind diskcert writes (exit 2, not a failed certificate)
  format,        // a field missing, malformed, of the wrong type, or null where a value is needed
  unchecked_field,  // a field that the checker neither rechecks nor derives (nothing is taken on trust)
  region,
  zero_decimal,  // a bracket's decimal ends do not match its exact ends
  zero_precision,
  zero_existence,
  zero_uniqueness,
  zero_width,
  range,
  box,           // a decided box does not give its recorded signs
  cover,
  range_state,
  tail,          // the small-b tail does not give its recorded status when recomputed
  large_tail,    // the large-b tail [b_from, inf): its scaled form recomputed from (l, b_from)
  structure,     // sections or whole_curve_certified differ
  published,
  derivation,
  enclosure,     // a recorded enclosure of eval / physical does not contain the recomputed one
  chain_box,     // a diagram box does not have its guarantee
  chain_cover,   // a diagram chain's boxes are not consecutive in a (beyond its recorded gaps)
  plane_box,     // a plane box does not have the guarantee of its recorded kind
  plane_cover,   // the plane boxes do not tile their rectangle exactly
  dashed_box,    // a node of a dashed curve's tree does not give its recorded outcome, or the tree is broken
  dashed_special,  // a dashed curve's special point is not proved again as recorded
  derived,       // a stated value differs from the one the checker derives from what it re-proves
  verdict        // the claim's recomputed verdict differs from the recorded one
};
const char* check_item_text(check_item i);

struct check_result {
  check_item failed = check_item::none;
  std::string detail;  // the first failing item, in words
  int items = 0;       // items checked
  bool reused = false;  // its certificate was rechecked with an earlier document of this run (check_options::cache)
  // a claim report's name and verdict as derived (not read), and the box list file it names (plane claims)
  std::string claim, verdict, box_list_file;
  bool ok() const { return failed == check_item::none; }
};

struct certify_result;

struct check_options {
  int threads = 1;  // box checks in parallel; the result does not depend on it
  // Certificates already rechecked in this run, by their text (claims sharing one certify run carry
  // the same certificate: it is rechecked once).  May be null.
  std::map<std::string, std::shared_ptr<const certify_result>>* cache = nullptr;
  // The directory of the document (check_file sets it): files a certificate names (a plane claim's
  // box list) are read from there.
  std::string directory = ".";
  // The published values a certify certificate must compare (with a claim's own printed values): read
  // from this file, never from the certificate.
  std::string published_file = default_published_path();
};

check_result check_document(const json::value& doc, const check_options& opts = {});

// A folder's index.json (what `prove` writes beside its claim reports), against the reports of that
// folder as rechecked (`reports`: file name -> its check_result): every entry names a rechecked report
// with its derived claim name and verdict, every report is listed once, and every *.boxes.json of the
// folder is the box list of a listed plane claim.  `files` are the folder's file names.
check_result check_index(const json::value& index, const std::map<std::string, check_result>& reports, const std::vector<std::string>& files);

// Reads and checks one file.  Throws std::invalid_argument if it cannot be read or is not JSON.
check_result check_file(const std::string& path, const check_options& opts = {});

}  // namespace diskcert
