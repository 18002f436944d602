#include "sph/neighbor_list.h"

#include <omp.h>

#include <algorithm>

namespace floatsph {

template <int Dim>
void NeighborList<Dim>::build(const std::vector<Vec<Dim>>& x, const std::vector<ParticleKind>& kind,
                              Real radius, Real skin) {
  radius_ = radius;
  skin_ = skin;
  built_at_ = x;
  const int n = static_cast<int>(x.size());
  grid_.set_radius(radius + skin);
  grid_.build(x);

  // Pass 1: each fluid particle counts its fluid and solid neighbours; each
  // solid counts the fluid particles that list it (its own list's length).
  std::vector<int> fluid_count(n, 0), solid_count(n, 0), lower_count(n, 0);
#pragma omp parallel for schedule(static, 256)
  for (int a = 0; a < n; ++a) {
    if (kind[a] != ParticleKind::Fluid) continue;
    int nf = 0, ns = 0, nl = 0;
    grid_.for_each_neighbor(a, x, [&](int b, const Vec<Dim>&, Real) {
      if (kind[b] == ParticleKind::Fluid) {
        ++nf;
        nl += b < a;
      } else {
        ++ns;
#pragma omp atomic
        ++solid_count[b];
      }
    });
    fluid_count[a] = nf;
    solid_count[a] = ns;
    lower_count[a] = nl;
  }
  // A fluid particle's list is nf + ns long, a solid's is its count of fluid neighbours.
  offset_.assign(n + 1, 0);
  split_.resize(n);
  upper_.resize(n);
  for (int a = 0; a < n; ++a) {
    const bool fluid = kind[a] == ParticleKind::Fluid;
    offset_[a + 1] = offset_[a] + (fluid ? fluid_count[a] + solid_count[a] : solid_count[a]);
    split_[a] = offset_[a] + (fluid ? fluid_count[a] : solid_count[a]);
    upper_[a] = fluid ? offset_[a] + lower_count[a] : split_[a];
  }
  neighbors_.resize(static_cast<std::size_t>(offset_[n]));

  // Pass 2: fill the fluid particles' lists, fluid neighbours (lower, then
  // upper index) then solid ones, each part in the grid's order.
  int span = 0;
#pragma omp parallel for schedule(static, 256) reduction(max : span)
  for (int a = 0; a < n; ++a) {
    if (kind[a] != ParticleKind::Fluid) continue;
    std::int64_t lo = offset_[a], hi = upper_[a], s = split_[a];
    grid_.for_each_neighbor(a, x, [&](int b, const Vec<Dim>&, Real) {
      if (kind[b] != ParticleKind::Fluid) {
        neighbors_[s++] = b;
      } else if (b < a) {
        neighbors_[lo++] = b;
      } else {
        neighbors_[hi++] = b;
        span = std::max(span, b - a);
      }
    });
  }
  upper_span_ = span;
  // Pass 3: the solids' lists are the transpose of the fluid particles'
  // solid parts; filled in order of the fluid index, so the list (and the
  // order in which its pairs are summed) does not depend on the threads.
  std::vector<std::int64_t> fill(offset_.begin(), offset_.end() - 1);
  for (int a = 0; a < n; ++a) {
    if (kind[a] != ParticleKind::Fluid) continue;
    for (std::int64_t k = split_[a]; k < offset_[a + 1]; ++k) neighbors_[fill[neighbors_[k]]++] = a;
  }
  build_row_ranges(x, kind);
}

template <int Dim>
void NeighborList<Dim>::build_row_ranges(const std::vector<Vec<Dim>>& x,
                                         const std::vector<ParticleKind>& kind) {
  const int n = static_cast<int>(x.size());
  const bool sorted = want_rows_ && grid_.in_order_along_rows(x);
  has_rows_ = sorted;
  row_span_ = 0;
  if (!sorted) {
    rows_.clear();
    return;
  }
  rows_.assign(static_cast<std::size_t>(n) * kRowsPerParticle * 2, 0);
  int span = 0;
#pragma omp parallel for schedule(static, 256) reduction(max : span)
  for (int a = 0; a < n; ++a) {
    int* r = rows_.data() + static_cast<std::size_t>(a) * kRowsPerParticle * 2;
    for (int k = 0; k < kRowsPerParticle; ++k) r[2 * k] = r[2 * k + 1] = a + 1;
    if (kind[a] != ParticleKind::Fluid) continue;
    int k = 0;
    grid_.for_each_upper_row(a, x, [&](int b, int e) {
      r[2 * k] = b, r[2 * k + 1] = e, ++k;
      span = std::max(span, e - 1 - a);
    });
  }
  row_span_ = span;
}

template <int Dim>
std::vector<int> NeighborList<Dim>::sort_order(const std::vector<Vec<Dim>>& x, Real radius,
                                               Real skin) {
  grid_.set_radius(radius + skin);
  grid_.build(x);
  return grid_.sorted_along_rows(x);
}

template <int Dim>
bool NeighborList<Dim>::stale(const std::vector<Vec<Dim>>& x) const {
  if (x.size() != built_at_.size() || offset_.empty()) return true;
  const int n = static_cast<int>(x.size());
  Real max_d2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max_d2)
  for (int i = 0; i < n; ++i) max_d2 = std::max(max_d2, (x[i] - built_at_[i]).squaredNorm());
  // 2 max|dx| >= skin, in squares.
  return !(4.0 * max_d2 < skin_ * skin_);
}

template <int Dim>
std::size_t NeighborList<Dim>::bytes() const {
  return (neighbors_.capacity() + rows_.capacity()) * sizeof(int) +
         (offset_.capacity() + split_.capacity() + upper_.capacity()) * sizeof(std::int64_t) +
         built_at_.capacity() * sizeof(Vec<Dim>);
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace floatsph
