// Verlet neighbour list with a skin (Verlet 1967): for every particle, the
// indices of the particles within the kernel support plus a skin, kept over
// several steps until some particle has moved half the skin since the list
// was built. A pair outside the list was farther apart than support + skin
// when it was built; its distance has since shrunk by at most twice the
// largest displacement, so no pair inside the support is ever missed while
// 2 max|x - x_built| < skin (stale() tests exactly that).
//
// Each fluid particle lists its fluid neighbours first, then its solid
// (wall and body) ones, so the pair loop runs a fluid-fluid and a
// fluid-solid loop with no kind test inside. The fluid part holds the
// neighbours of lower index first, then those of higher index: the upper
// half, [upper(a), split(a)), lists every fluid-fluid pair exactly once, for
// the pair loop that evaluates each pair once (sph/fluid_forces.h). A wall or body particle lists
// its fluid neighbours only (the transpose of the fluid particles' solid
// parts, so solids far from the fluid cost nothing to find).
//
// Like NeighborGrid it never owns the particle data: build() reads the
// positions and kinds, in the set's current order, and the list holds
// indices into that order.
#pragma once

#include <cstdint>
#include <vector>

#include "sph/neighbor_grid.h"
#include "sph/particle_set.h"
#include "sph/real.h"

namespace floatsph {

template <int Dim>
class NeighborList {
 public:
  // Lists the pairs closer than radius + skin on the positions x.
  void build(const std::vector<Vec<Dim>>& x, const std::vector<ParticleKind>& kind, Real radius,
             Real skin);

  // True when the list may miss a pair within `radius` for the positions x:
  // never built, another particle count, or a particle moved by half the
  // skin or more since the build (always true with a zero skin).
  bool stale(const std::vector<Vec<Dim>>& x) const;

  // Neighbours of a: fluid ones in [begin(a), split(a)), solid ones in
  // [split(a), end(a)) (empty for a wall or body particle), as indices into
  // neighbors().
  std::int64_t begin(int a) const { return offset_[a]; }
  std::int64_t split(int a) const { return split_[a]; }
  // The fluid neighbours of a with an index above a: [upper(a), split(a)).
  std::int64_t upper(int a) const { return upper_[a]; }
  // The largest b - a over the upper halves (0 when empty): a pair's partner
  // lies at most span() indices above the particle that lists it.
  int upper_span() const { return upper_span_; }
  std::int64_t end(int a) const { return offset_[a + 1]; }
  const int* neighbors() const { return neighbors_.data(); }

  // Row ranges: when the particles were built in the list's own cell order,
  // sorted along the rows within each cell (sort_order() applied before
  // build()), each fluid particle a also gets the contiguous index ranges
  // above a of the rows of cells around it, trimmed along each row to
  // radius + skin (NeighborGrid::for_each_upper_row): every pair (a, b > a)
  // within the support is in one of them, with the solids and some far
  // particles of those rows too. A pair loop can then read b's values contiguously,
  // without the list's indices (sph/fluid_forces.h). Ranges of a:
  // row_ranges() + kRowsPerParticle * 2 * a, kRowsPerParticle [begin, end)
  // pairs, empty ones (begin == end) last.
  static constexpr int kRowsPerParticle = Dim == 2 ? 2 : 5;
  bool has_row_ranges() const { return has_rows_; }
  // Whether build() makes row ranges (default true; off, it skips the work).
  void set_row_ranges(bool on) { want_rows_ = on; }
  const int* row_ranges() const { return rows_.data(); }
  // The largest end - 1 - a over the row ranges: a partner of a lies at most
  // row_span() indices above it.
  int row_span() const { return row_span_; }
  // The order (a permutation, as NeighborGrid::sorted_order()) that sorts
  // the positions x by the cells build() will bin them in, so that the list
  // built after applying it has row ranges.
  std::vector<int> sort_order(const std::vector<Vec<Dim>>& x, Real radius, Real skin);
  std::size_t pair_count() const { return neighbors_.size(); }
  std::size_t size() const { return built_at_.size(); }

  Real radius() const { return radius_; }
  Real skin() const { return skin_; }
  // The positions the list was built on (the checkpoint saves them, so that a
  // restarted run rebuilds the same list and sums its pairs in the same order).
  const std::vector<Vec<Dim>>& built_at() const { return built_at_; }
  // Memory held by the list, in bytes.
  std::size_t bytes() const;

 private:
  void build_row_ranges(const std::vector<Vec<Dim>>& x, const std::vector<ParticleKind>& kind);

  NeighborGrid<Dim> grid_;
  Real radius_ = 0.0, skin_ = 0.0;
  std::vector<Vec<Dim>> built_at_;
  std::vector<std::int64_t> offset_, split_, upper_;
  int upper_span_ = 0;
  std::vector<int> neighbors_;
  bool has_rows_ = false, want_rows_ = true;
  int row_span_ = 0;
  std::vector<int> rows_;
};

}  // namespace floatsph
