// Cell-linked neighbour search. It never owns particle data: build() takes
// the positions, bins them into cells of the kernel support size with a
// counting sort, and for_each_neighbor() visits every point within the
// support radius of a given point. Cells along one axis are contiguous in
// the sorted order, so each row of neighbouring cells is one contiguous
// range; the axis with the most cells varies slowest.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sph/real.h"

namespace floatsph {

// A grid build refused: the particles' bounding box is not finite or needs
// too many cells.
struct GridTooLarge : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <int Dim>
class NeighborGrid {
 public:
  explicit NeighborGrid(Real radius = 1.0) { set_radius(radius); }

  void set_radius(Real radius) {
    radius_ = radius;
    radius2_ = radius * radius;
    inv_cell_ = 1.0 / radius;
  }
  Real radius() const { return radius_; }

  void build(const std::vector<Vec<Dim>>& x) {
    const std::size_t n = x.size();
    lo_ = Vec<Dim>::Constant(std::numeric_limits<Real>::max());
    Vec<Dim> hi = Vec<Dim>::Constant(std::numeric_limits<Real>::lowest());
    bool finite = true;  // min and max pass a NaN by
    for (const auto& p : x) {
      lo_ = lo_.cwiseMin(p);
      hi = hi.cwiseMax(p);
      finite = finite && p.allFinite();
    }
    if (n == 0) lo_.setZero(), hi.setZero();
    check_cell_count(n, hi, finite);
    for (int d = 0; d < Dim; ++d)
      dims_[d] = static_cast<int>(std::floor((hi[d] - lo_[d]) * inv_cell_)) + 1;
    // The axis with the most cells varies slowest: the particles within reach
    // of one (the cells of a plane, in 2D a row, either side) are then fewest,
    // which keeps a pair loop's working set small and the index distance of
    // its pairs short. The others keep their order; the first is the row.
    int slowest = 0;
    for (int d = 1; d < Dim; ++d)
      if (dims_[d] > dims_[slowest]) slowest = d;
    for (int d = 0, k = 0; d < Dim; ++d)
      if (d != slowest) axis_[k++] = d;
    axis_[Dim - 1] = slowest;
    std::int64_t total = 1;
    for (int k = 0; k < Dim; ++k) {
      stride_[axis_[k]] = total;
      total *= dims_[axis_[k]];
    }
    cell_of_.resize(n);
    cell_start_.assign(static_cast<std::size_t>(total) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t c = cell_index(x[i]);
      cell_of_[i] = c;
      ++cell_start_[c + 1];
    }
    for (std::int64_t c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
    sorted_.resize(n);
    std::vector<std::int64_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_of_[i]]++] = static_cast<int>(i);
  }

  // Particle indices in cell order (stable within a cell).
  const std::vector<int>& sorted_order() const { return sorted_; }

  // Particle indices in cell order and, within each cell, by the coordinate
  // along the rows (ties by index): a row of cells is then sorted along
  // itself, so for_each_upper_row can trim each row to the points within
  // the radius along it. x: the positions build() binned.
  std::vector<int> sorted_along_rows(const std::vector<Vec<Dim>>& x) const {
    std::vector<int> order = sorted_;
    const int row = axis_[0];
    const std::int64_t cells = static_cast<std::int64_t>(cell_start_.size()) - 1;
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::int64_t c = 0; c < cells; ++c) {
      auto b = order.begin() + cell_start_[c], e = order.begin() + cell_start_[c + 1];
      if (e - b > 1)
        std::sort(b, e, [&](int i, int j) {
          return x[i][row] < x[j][row] || (x[i][row] == x[j][row] && i < j);
        });
    }
    return order;
  }
  // True when sorted_along_rows(x) is the identity, tested in one pass.
  bool in_order_along_rows(const std::vector<Vec<Dim>>& x) const {
    const std::int64_t n = static_cast<std::int64_t>(sorted_.size());
    for (std::int64_t k = 0; k < n; ++k)
      if (sorted_[k] != k) return false;
    const int row = axis_[0];
    for (std::int64_t k = 0; k + 1 < n; ++k)
      if (cell_of_[k] == cell_of_[k + 1] && x[k + 1][row] < x[k][row]) return false;
    return true;
  }

  // Calls fn(j, r_ij, r2) for every j != i with |x_i - x_j| < radius.
  template <class Fn>
  void for_each_neighbor(int i, const std::vector<Vec<Dim>>& x, Fn&& fn) const {
    for_each_near_point(x[i], x, [&](int j, const Vec<Dim>& r, Real r2) {
      if (j != i) fn(j, r, r2);
    });
  }

  // Calls fn(j, p - x_j, r2) for every j with |p - x_j| < radius.
  template <class Fn>
  void for_each_near_point(const Vec<Dim>& p, const std::vector<Vec<Dim>>& x, Fn&& fn) const {
    int c[Dim];
    for (int d = 0; d < Dim; ++d) c[d] = static_cast<int>(std::floor((p[d] - lo_[d]) * inv_cell_));
    // Rows of cells along axis_[0] are contiguous in the sorted order.
    const int row = axis_[0];
    const int x0 = std::max(c[row] - 1, 0), x1 = std::min(c[row] + 1, dims_[row] - 1);
    if (x0 > x1) return;
    auto visit_row = [&](std::int64_t row_base) {
      const std::int64_t b = cell_start_[row_base + x0], e = cell_start_[row_base + x1 + 1];
      for (std::int64_t k = b; k < e; ++k) {
        const int j = sorted_[k];
        const Vec<Dim> r = p - x[j];
        const Real r2 = r.squaredNorm();
        if (r2 < radius2_) fn(j, r, r2);
      }
    };
    const int u = axis_[1];
    if constexpr (Dim == 2) {
      for (int z = std::max(c[u] - 1, 0); z <= std::min(c[u] + 1, dims_[u] - 1); ++z)
        visit_row(z * stride_[u]);
    } else {
      const int w = axis_[2];
      for (int z = std::max(c[w] - 1, 0); z <= std::min(c[w] + 1, dims_[w] - 1); ++z)
        for (int y = std::max(c[u] - 1, 0); y <= std::min(c[u] + 1, dims_[u] - 1); ++y)
          visit_row(z * stride_[w] + y * stride_[u]);
    }
  }

  // For points stored in cell order and along the rows within each cell
  // (sorted_along_rows() was the identity): calls fn(begin, end) for each
  // contiguous range of indices above i in the rows of cells around i,
  // trimmed to the points less than the radius from x_i along the row;
  // together they hold every j > i within the radius, each once. The same
  // row from i + 1, then the rows that follow it in the order (in 2D the
  // next row; in 3D the next row of i's plane and the three rows of the
  // next plane).
  template <class Fn>
  void for_each_upper_row(int i, const std::vector<Vec<Dim>>& x, Fn&& fn) const {
    const Vec<Dim>& p = x[i];
    int c[Dim];
    for (int d = 0; d < Dim; ++d) {
      c[d] = static_cast<int>(std::floor((p[d] - lo_[d]) * inv_cell_));
      c[d] = std::clamp(c[d], 0, dims_[d] - 1);
    }
    const int row = axis_[0], u = axis_[1];
    const int x0 = std::max(c[row] - 1, 0), x1 = std::min(c[row] + 1, dims_[row] - 1);
    const Real along = p[row];
    auto row_range = [&](std::int64_t row_base, std::int64_t from) {
      std::int64_t b = std::max(cell_start_[row_base + x0], from);
      std::int64_t e = cell_start_[row_base + x1 + 1];
      // The row is sorted along itself: keep |x_j - x_i| < radius along it.
      auto coord = [&](std::int64_t k) { return x[k][row]; };
      std::int64_t lo = b, hi = e;
      while (lo < hi) {  // first with x_j > x_i - radius
        const std::int64_t mid = lo + (hi - lo) / 2;
        if (coord(mid) > along - radius_)
          hi = mid;
        else
          lo = mid + 1;
      }
      b = lo;
      hi = e;
      while (lo < hi) {  // first with x_j >= x_i + radius
        const std::int64_t mid = lo + (hi - lo) / 2;
        if (coord(mid) >= along + radius_)
          hi = mid;
        else
          lo = mid + 1;
      }
      e = lo;
      if (b < e) fn(static_cast<int>(b), static_cast<int>(e));
    };
    std::int64_t base = 0;
    for (int d = 1; d < Dim; ++d) base += c[axis_[d]] * stride_[axis_[d]];
    row_range(base, i + 1);
    if (c[u] + 1 < dims_[u]) row_range(base + stride_[u], 0);
    if constexpr (Dim == 3) {
      const int w = axis_[2];
      if (c[w] + 1 < dims_[w]) {
        const std::int64_t plane = base - c[u] * stride_[u] + stride_[w];
        for (int y = std::max(c[u] - 1, 0); y <= std::min(c[u] + 1, dims_[u] - 1); ++y)
          row_range(plane + y * stride_[u], 0);
      }
    }
  }

 private:
  // Refuses (GridTooLarge) a bounding box [lo_, hi] that is not finite or
  // needs more than kMinCellLimit + kCellsPerParticle n cells, before
  // anything is allocated or cast to int: a particle far away must not
  // exhaust memory (FluidSolver's ParticleGuard names it before this).
  void check_cell_count(std::size_t n, const Vec<Dim>& hi, bool finite) const {
    double cells = 1.0;
    for (int d = 0; d < Dim; ++d) cells *= std::floor((hi[d] - lo_[d]) * inv_cell_) + 1.0;
    // At most INT_MAX too: the cell counts per axis are ints.
    const double limit =
        std::min<double>(kMinCellLimit + kCellsPerParticle * static_cast<double>(n),
                         std::numeric_limits<int>::max());
    if (finite && lo_.allFinite() && hi.allFinite() && cells <= limit) return;
    std::ostringstream m;
    m << "neighbour grid: the particles span [" << lo_.transpose() << "] to [" << hi.transpose()
      << "] m, " << cells << " cells of " << radius_ << " m, more than the limit " << limit
      << " for " << n << " particles (a particle far outside the domain or not finite)";
    throw GridTooLarge(m.str());
  }

  std::int64_t cell_index(const Vec<Dim>& p) const {
    std::int64_t idx = 0;
    for (int d = 0; d < Dim; ++d) {
      int c = static_cast<int>(std::floor((p[d] - lo_[d]) * inv_cell_));
      c = std::clamp(c, 0, dims_[d] - 1);
      idx += c * stride_[d];
    }
    return idx;
  }

  static constexpr double kMinCellLimit = 1 << 24;  // 128 MiB of cell starts
  static constexpr double kCellsPerParticle = 64.0;
  Real radius_ = 1.0, radius2_ = 1.0, inv_cell_ = 1.0;
  Vec<Dim> lo_ = Vec<Dim>::Zero();
  int dims_[Dim] = {};
  int axis_[Dim] = {};  // axes from the fastest-varying (rows) to the slowest
  std::int64_t stride_[Dim] = {};
  std::vector<std::int64_t> cell_of_;
  std::vector<std::int64_t> cell_start_;
  std::vector<int> sorted_;
};

}  // namespace floatsph
