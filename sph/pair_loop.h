// The reusable particle loop: runs body(i) for every particle in cell order
// with OpenMP, and a max-reduction helper. Physics lives in the callers.
#pragma once

#include <omp.h>

#include <algorithm>
#include <vector>

#include "sph/real.h"

namespace floatsph {

// Visit particles in the grid's cell order (neighbours are close in memory).
// body(i, max_a, max_b) may raise two per-thread maxima, reduced on return.
template <class Body>
void parallel_over(const std::vector<int>& order, Real& max_a, Real& max_b, Body&& body) {
  const int n = static_cast<int>(order.size());
  Real ma = max_a, mb = max_b;
#pragma omp parallel for schedule(static, 256) reduction(max : ma, mb)
  for (int k = 0; k < n; ++k) body(order[k], ma, mb);
  max_a = ma;
  max_b = mb;
}

template <class Body>
void parallel_over(const std::vector<int>& order, Body&& body) {
  const int n = static_cast<int>(order.size());
#pragma omp parallel for schedule(static, 256)
  for (int k = 0; k < n; ++k) body(order[k]);
}

}  // namespace floatsph
