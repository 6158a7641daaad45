#pragma once
// What a certificate of a resonance curve states (certify_result and its parts: zeros, decided boxes,
// sections, the state at the range's ends, published comparisons) and the structure read off it
// (structure.cpp): shared by the search that writes it (certify/certify.hpp) and the checker that
// proves it again (check/).  No search here.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/curve_functions.hpp"
#include "verify/large_b_tail.hpp"
#include "verify/small_b_tail.hpp"
#include "interval/mp_real.hpp"
#include "util/enum_text.hpp"
#include "util/input.hpp"

namespace diskcert {

struct published_endpoint {
  int region = 0;
  curve_fn side = curve_fn::left;  // left | right
  std::string printed;  // exactly as printed, e.g. "1.18188"
  std::string source;   // where it is printed
  bool in_published_file = true;  // false: a claim's own value, which the published values file does not list
};

// Reads data/published_sections.csv-style files: region,side,printed,source (header line,
// '#' comments).  Throws std::invalid_argument naming file and line on a malformed line.
std::vector<published_endpoint> read_published(const std::string& path);
std::string default_published_path();

// Which route's sign change proves that a zero exists: the paper's (reduction and quadrature), the
// exact impact map's (map/map_route.hpp), or both.  The search and the uniqueness proof (a derivative
// over the bracket) are the paper route's in every case.
enum class witness { paper, map, both };
inline const char* witness_text(witness w) { return w == witness::paper ? "paper" : (w == witness::map ? "map" : "both"); }
inline std::optional<witness> witness_of(std::string_view s) { return enum_of_text(s, std::array{witness::paper, witness::map, witness::both}, witness_text); }
inline bool needs_paper(witness w) { return w != witness::map; }
inline bool needs_map(witness w) { return w != witness::paper; }

// A range of b as text: "[lo, hi]", or "(0, hi]" when it starts at 0 (b = 0 is not a point of the
// model; such a range's small-b tail is certified on (0, b1]), and "..., inf)" when it has no end.
inline bool range_starts_at_zero(const std::string& lo) { return decimal_is_zero(lo); }
inline std::string b_range_text(const std::string& lo, const std::string& hi) {
  return (range_starts_at_zero(lo) ? "(" : "[") + lo + ", " + hi + (hi == "inf" ? ")" : "]");
}

// Which route's enclosures decide a box of the whole curve: the paper's (centred forms of the
// quadrature's b-derivatives; finds and proves the zeros) or the exact impact map's (map_route.hpp:
// signs only, no zeros; its enclosures over a box widen like the box's relative width at any b, the
// paper route's like (ab)^2 times it, so the map route carries the curve to large b).
enum class box_route { paper, map };
inline const char* box_route_text(box_route r) { return r == box_route::paper ? "paper" : "map"; }

// Boxes of the whole curve above this b are decided by the map route (the sections and the delta = 0
// crossings of regions 1-3 lie below b = 1.3, those of higher regions lower still); an exact double.
inline constexpr double map_boxes_from_default = 20;

// A range's upper end "inf" (or "infinity", is_infinite_end in util/input.hpp): the curve on [lo, infinity),
// its last piece [b_from, infinity) the large-b tail (large_b_tail.hpp), b_from = max(lo, large_b_tail_from_default),
// the boxes below it.
inline constexpr double large_b_tail_from_default = 20;


// The map route's sign change at a zero's exact bracket ends.
struct route_witness {
  bool sign_change = false;
  int precision_bits = 0;
  std::string g_at_lo_lo, g_at_lo_hi, g_at_hi_lo, g_at_hi_hi;  // outward decimals
  std::optional<imp> at_lo, at_hi;  // the enclosures themselves (at precision_bits)
  std::string note;
};

// The sixth-order test at an end of a section (|delta| = rho on the resonance curve), enclosed over the
// whole bracket: Delta6 of the map's Lie normal form (map/lie_normal_form.hpp, doc/higher-order.md).
struct higher_order_result {
  std::string criterion = "Delta6";
  int order = 6;
  std::string value_lo, value_hi;  // outward decimals; empty when not computed
  std::optional<imp> value;        // the enclosure itself (at the precision it was computed in)
  std::optional<bool> beta1_positive;  // the sign of h22 = 2 a delta (certain); unset when not computed
  stability verdict = stability::undecided;
  std::string note;
};

// The sign of beta1 as certificates write it: "+", "-", or "" when not computed.
inline const char* beta1_sign_text(const higher_order_result& h) { return !h.beta1_positive ? "" : (*h.beta1_positive ? "+" : "-"); }

struct certified_root {
  curve_fn kind = curve_fn::left;  // left end (delta + rho = 0), right end (delta - rho = 0) or delta = 0
  bool exists = false, unique = false;
  mp_real lo, hi;  // exact bracket ends
  int precision_bits = 0;
  int steps = 0;
  double seconds = 0;
  // certificate strings (outward decimals)
  std::string g_at_lo_lo, g_at_lo_hi, g_at_hi_lo, g_at_hi_hi, derivative_lo, derivative_hi;
  std::string note;
  std::string stopped_because;  // why the refinement of this zero ended
  bool paper_sign_change = false;      // the paper route's sign change at lo, hi
  std::optional<route_witness> map;    // the map route's, when asked for
  std::optional<higher_order_result> higher_order;  // ends only, when asked for
};

struct published_check {
  published_endpoint pub;
  std::optional<size_t> root;             // index into roots
  std::optional<bool> inside_section;     // null when no certified section to compare with
  std::optional<std::string> correctly_rounded;  // certified endpoint rounded to the printed digits
  std::optional<bool> published_correctly_rounded;
  std::string distance_lo, distance_hi;   // published - certified endpoint, outward
};

struct undecided_box {
  mp_real b_lo, b_hi;  // exact ends
  std::string lo, hi, note;
};

// One decided box of the branch and bound, as a rechecker needs it: the box (exact ends) and,
// for each of delta + rho, delta - rho, delta, its sign (+1, -1; 0 = one simple zero) and the
// enclosure over the box that proves it (and the derivative enclosure for a zero).
// Typed to the end: exact ends throughout (the writer makes the text).
struct decided_box {
  mp_real b_lo, b_hi;  // exact ends
  int precision_bits = 53;  // the arithmetic that decided it (53: double intervals)
  box_route route = box_route::paper;
  std::array<int, 3> sign{};
  std::array<std::pair<mp_real, mp_real>, 3> value;  // the enclosure over the box (exact ends)
  // the derivative's enclosure over the box, where the sign was decided by monotonicity and the end values
  std::array<std::optional<std::pair<mp_real, mp_real>>, 3> derivative;
};

// Whether a finite list of boxes [lo_i, hi_i], in order, tiles [lo, hi]: lo_0 = lo, hi_i = lo_{i+1},
// hi_last = hi and lo_i < hi_i, all compared exactly.  `index` is the first box that breaks it.
enum class cover_status { tiles, empty, starts_off, gap_or_overlap, empty_box, ends_off };
const char* cover_status_text(cover_status s);
struct cover_check {
  cover_status status = cover_status::empty;
  size_t index = 0;
  bool ok() const { return status == cover_status::tiles; }
};
cover_check check_cover(const std::vector<std::pair<mp_real, mp_real>>& boxes, const mp_real& lo, const mp_real& hi);

// The motion at an end of the range: |delta| > rho (stable), |delta| < rho (unstable), or not
// decided by the enclosures there.
enum class range_end_state { stable, unstable, undecided };
const char* range_end_state_text(range_end_state s);

// An instability section on the range: its left and right certified ends (indices into roots), or
// nullopt where the range itself cuts it (the range starts or ends inside the section).
struct section {
  std::optional<size_t> left, right;
  bool cut() const { return !left || !right; }
};

// Whether the zeros pair into sections that lead from the state at the range's lower end to the state at
// its upper end, and (a whole curve) the boxes tile the range; else the first thing that does not fit.
enum class structure_status { fits, unproved_zero, two_left_ends, right_without_left, range_end_undecided, zeros_do_not_lead, boxes_do_not_tile };

struct certify_result {
  int region = 0, n = 0;
  witness witnesses = witness::paper;
  bool higher_order = false;
  std::string range_lo, range_hi;
  bool whole_curve = false;
  bool whole_curve_certified = false;
  // Where the whole curve's boxes change route: the paper route's below, the map route's above (a
  // double > 0, or +inf for the paper route everywhere); no map-route box starts below it.
  double map_boxes_from = map_boxes_from_default;
  int boxes = 0, boxes_evaluated = 0, boxes_mpfr = 0;
  std::vector<undecided_box> undecided;
  std::vector<decided_box> decided;                 // in order of b
  std::vector<certified_root> roots;               // sorted by position
  std::vector<section> sections;                   // in order of b
  range_end_state at_range_lo = range_end_state::undecided, at_range_hi = range_end_state::undecided;  // whole curve only
  mp_real range_lo_exact, range_hi_exact;          // the range covered (outward enclosure of the decimals)
  // A range starting at 0: the small-b tail (0, b1] (small_b_tail.hpp); the boxes then tile [b1, hi].
  std::optional<small_b_tail> tail;
  // A range to infinity: the large-b tail [b_from, infinity) (large_b_tail.hpp); range_hi_exact is then +inf.
  std::optional<large_b_tail> large_tail;
  cover_check cover;                               // the decided and undecided boxes tile the range
  std::vector<published_check> published;
  std::vector<std::pair<std::string, double>> timings;
  structure_status structure = structure_status::fits;  // whether the zeros, the range ends and the cover fit together
  double seconds = 0;
  double width = 0;
  std::string tolerance;  // as requested, or empty
  int start_bits = 0, cap_bits = 0;  // precision ladder of the refinement
};


// The structure of a certificate (structure.cpp), shared by certify_region and the checker.
// The motion from enclosures of left = delta + rho and right = delta - rho at one point: unstable where
// both signs are certain with -rho < delta < rho, stable where one of them certainly puts |delta| > rho,
// else undecided (an enclosure touching or containing 0 decides nothing).  idouble and imp.
template <class I>
range_end_state end_state_of(const I& left, const I& right);
// The motion at the exact point b of the curve of region l (double intervals if b is a double, then
// MPFR at >= 128 bits).
range_end_state motion_at(int l, const mp_real& b);
// The motion at the range's lower end: motion_at there, or, for a range starting at 0, the small-b
// tail's verdict on (0, b1] (stable when certified, else undecided).
range_end_state motion_at_range_lo(const certify_result& res);
// The motion at the range's upper end: motion_at there, or, for a range to infinity, the large-b tail's
// verdict on [b_from, infinity) (stable when certified, else undecided).
range_end_state motion_at_range_hi(const certify_result& res);
// Step 3 of certify_region: res.sections from res.roots (sorted) and, for a whole curve, the states at
// the range's ends; returns what does not fit (fits when they fit together).
structure_status pair_sections(certify_result& res, bool whole_curve);
// pair_sections into res.structure, then for a whole curve the cover (boxes_do_not_tile) and
// whole_curve_certified: no box undecided, the cover tiles the range and the structure fits.  The one
// rule of the search and the checker.
void settle_structure(certify_result& res, bool whole_curve);
// res.structure in words, as certificates carry it ("structure_note"; empty when it fits).
std::string structure_note(const certify_result& res);
// A value as a paper prints it: digits, optionally a point and digits; no sign, exponent or leading
// zero (so its number of decimals, which the comparisons round to, is what is printed).
bool is_printed_value(const std::string& t);
// Step 4: a published value against the certified zeros and sections of res.
published_check compare_published(const published_endpoint& p, const certify_result& res);
// The decided and undecided boxes of res against its exact range.
cover_check cover_of(const certify_result& res);
// Is hi - lo <= W for the decimal W the user gave (w the double nearest to it)?  Decided exactly:
// the width rounded up against the double below w, which is certainly <= W.
bool width_at_most(const mp_real& lo, const mp_real& hi, double w);
// The MPFR interval [lo, hi] at the working precision, rounded outward.
imp imp_box(const mp_real& lo, const mp_real& hi);

// Decimal rounding to `decimals` places of every number in [lo, hi]: the common result, or
// nullopt when a rounding boundary lies inside (the rounding is not decided).
std::optional<std::string> round_decimals(const mp_real& lo, const mp_real& hi, int decimals);

// Digits after the decimal point of a printed decimal ("1.18188" -> 5).
int decimals_of(const std::string& printed);

// Outward decimal and exact hexadecimal strings of an MPFR number.
std::string decimal_down(const mp_real& x, int digits);
std::string decimal_up(const mp_real& x, int digits);
std::string exact_hex(const mp_real& x);

}  // namespace diskcert
