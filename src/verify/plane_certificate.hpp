#pragma once
// What a plane certificate states (plane_result: the set S, the rectangle and its columns, the boxes,
// counts, areas, chains, verdict) and what is derived from its boxes (plane_tally, the chains, the
// verdict), with the disk's functions that decide a box (verify/plane_box.hpp): shared by the search
// (plane/plane.hpp) and the checker.  No search here.
#include <optional>
#include <string>
#include <vector>

#include "verify/large_b_plane.hpp"
#include "verify/plane_box.hpp"

namespace diskcert {

// The disk's functions for plane_branch_and_bound (double intervals): A (5.3) over a box by its mean
// value form; "delta" is kappa^4 delta (delta_form::kappa4: kappa^2 = sin 2 pi lambda / sin 2a, certified
// positive, so the same signs and zero set as delta, without delta's growth as |A| -> 1), over a box and
// over a thick-a edge by Taylor's theorem to second order with the Hessian enclosed over the box
// (model/delta_slope.hpp), quadrature truncation 2^-24 relative (cost, not validity: the bound is added).
// Every rule of plane_bnb.hpp needs only the sign and the b-monotonicity of the function, both shared
// by delta and kappa^4 delta on a vertical segment where kappa^4 delta is monotone.
struct disk_plane_functions {
  idouble first_approximation(const idouble& a, const idouble& b) const;
  plane_enclosure<idouble> delta(const idouble& a, const idouble& b) const;
  idouble delta_edge(const idouble& a, const idouble& b) const;
  static constexpr int quad_bits = 24;
};

struct plane_options {
  int region = 1;
  double eta = 1e-3, b_min = 1e-3, b_max = 20;
  // b_infinite: the set reaches b = infinity; then b_max = max(b_min, 20), the boxes in (a, b) cover
  // [b_min, b_max] (none when b_min >= 20) and the large-b chart (verify/large_b_plane.hpp) b >= b_max
  bool b_infinite = false;
  int threads = 1;
  int tiles = 1, tile = 0;  // compute tile `tile` of `tiles` (deterministic shares of the columns)
  plane_bnb_options bnb;
};

// The set S from decimal strings, each checked (eta in (2^-40, 0.5), b in (1e-12, 1e6); input_error
// otherwise) and enclosed from its string, rounded so that S only grows (eta and b_min down, b_max
// up): the certified set contains the one asked for.  b_max "inf" (or "infinity") sets b_infinite.
void set_plane_set(plane_options& o, const std::string& eta, const std::string& b_min, const std::string& b_max);

// Whether a set read back is one set_plane_set can make: eta in [2^-41, 0.5], b_min in [1e-13, 1e6], and
// b_min < b_max <= 1.0000001e6 unless b_infinite (the decimal limits, with room for their rounding).
bool plane_set_valid(const plane_options& o);

// Whether the set has boxes in (a, b): b_min < b_max (false only for b_infinite with b_min >= 20).
inline bool plane_has_boxes(const plane_options& o) { return o.b_min < o.b_max; }

// The rectangle the boxes tile: a in the strip (ends rounded inward; a >= 2^-40 in region 1), b in
// [b_min, b_max] (exact doubles).
struct plane_rectangle {
  idouble a{0}, b{0};
};
plane_rectangle plane_rectangle_of(int region, double b_min, double b_max);

// The columns the rectangle is split into before the branch and bound: max(32, tiles) equal a-parts
// (ends computed the same way on every machine); tile i of t has columns [i C / t, (i + 1) C / t).
std::vector<idouble> plane_columns(const plane_rectangle& R, int tiles);
std::pair<size_t, size_t> tile_columns(size_t columns, int tiles, int tile);

struct plane_result {
  plane_options options;
  idouble a_range{0}, b_range{0};
  idouble tile_a{0};                      // the a-range this result covers (the whole a_range unless tiled)
  std::vector<plane_box<idouble>> boxes;  // in order of a, then b
  long evaluated = 0;
  std::array<long, 6> count{};            // by plane_kind
  std::array<double, 6> area{};           // by plane_kind, rounded up
  std::vector<plane_chain> chains;
  bool certified = false;
  int merged_tiles = 0;                   // > 0: merged from that many tile results (plane/merge.hpp)
  std::optional<plane_large_b> large_b;   // options.b_infinite: the chart beyond b = options.b_max
  double seconds = 0;
};


// The checker's side: every box's recorded kind proved again from its ends alone (verify_plane_box,
// the disk's functions); the first box that fails, or nullopt.
std::optional<size_t> first_unproved_box(const plane_result& r, int threads);

// Counts, areas (rounded up), the order of the boxes (by a, then b), the chains and the verdict,
// from r.boxes, and the large-b chart's (large_b_tally); certified: both parts certified.
void plane_tally(plane_result& r);


// The boxes whose kind is in `kinds` (bit 1 << kind), as rectangles {a_lo, a_hi, b_lo, b_hi} with every run
// of boxes on the same a-range, each on top of the last, joined into one (boxes in the order plane_tally
// leaves them: by a, then b).  For drawing: the union of the rectangles is the union of the boxes.
std::vector<std::array<double, 4>> plane_columns(const std::vector<plane_box<idouble>>& boxes, unsigned kinds);
inline constexpr unsigned plane_kind_bit(plane_kind k) { return 1u << static_cast<unsigned>(k); }


}  // namespace diskcert
