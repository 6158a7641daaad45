#pragma once
// What a plane certificate states (plane_result: the set S, the rectangle and its columns, the boxes,
// counts, areas, chains, verdict) and what is derived from its boxes (plane_tally, the chains, the
// verdict), with the disk's functions that decide a box (verify/plane_box.hpp): shared by the search
// (plane/plane.hpp) and the checker.  No search here.
#include <optional>
#include <string>
#include <vector>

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
  int threads = 1;
  int tiles = 1, tile = 0;  // compute tile `tile` of `tiles` (deterministic shares of the columns)
  plane_bnb_options bnb;
};

// The set S from decimal strings, each checked (eta in (2^-40, 0.5), b in (1e-12, 1e6); input_error
// otherwise) and enclosed from its string, rounded so that S only grows (eta and b_min down, b_max
// up): the certified set contains the one asked for.
void set_plane_set(plane_options& o, const std::string& eta, const std::string& b_min, const std::string& b_max);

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

// One end of a chain: the vertical line a it ends on, the b-range of its last box there, and the kinds
// of the boxes across that line next to it (none: the rectangle's edge).
struct plane_chain_end {
  double a = 0, b_lo = 0, b_hi = 0;
  std::vector<plane_kind> next_to;
};

// A maximal run of joined zero_curve boxes.  Two zero_curve boxes join when one's right edge lies on
// the other's left edge (the same line a = c), their b-ranges overlap in more than a point and delta
// has the same sign on their bottom edges: then delta is monotone in b on the union of the two edge
// segments, so the one zero of each is the same point, and the curve runs on from one to the other.
// graph: the boxes, ordered by a, follow each other with no overlap in a (a_hi of one = a_lo of the
// next): then each vertical line through the chain's a-range meets its zero set exactly once.
struct plane_chain {
  size_t boxes = 0;
  double a_lo = 0, a_hi = 0;
  bool graph = true;
  plane_chain_end left, right;
};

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
  double seconds = 0;
};


// The checker's side: every box's recorded kind proved again from its ends alone (verify_plane_box,
// the disk's functions); the first box that fails, or nullopt.
std::optional<size_t> first_unproved_box(const plane_result& r, int threads);

// Counts, areas (rounded up), the order of the boxes (by a, then b), the chains and the verdict,
// from r.boxes.
void plane_tally(plane_result& r);

// The zero_curve chains of a finished cover, in order of a_lo (verify/plane_chains.cpp).
std::vector<plane_chain> zero_curve_chains(const std::vector<plane_box<idouble>>& boxes);

// The boxes whose kind is in `kinds` (bit 1 << kind), as rectangles {a_lo, a_hi, b_lo, b_hi} with every run
// of boxes on the same a-range, each on top of the last, joined into one (boxes in the order plane_tally
// leaves them: by a, then b).  For drawing: the union of the rectangles is the union of the boxes.
std::vector<std::array<double, 4>> plane_columns(const std::vector<plane_box<idouble>>& boxes, unsigned kinds);
inline constexpr unsigned plane_kind_bit(plane_kind k) { return 1u << static_cast<unsigned>(k); }

// certified: no box undecided and every chain a graph.
bool plane_verdict(const std::array<long, 6>& count, const std::vector<plane_chain>& chains);

}  // namespace diskcert
