// Smoothing kernels. Each has compact support r < 2h.
// W(r) is the kernel value; grad_factor(r) = (dW/dr) / r, so that
// grad_a W_ab = r_ab * grad_factor(|r_ab|).
// A new kernel: its template here (type, name, support, W, grad_factor), one
// line in sph/kernel_list.def, and its tests (tests/sph/kernels.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sph/real.h"

namespace floatsph {

// One value per entry of sph/kernel_list.def, in its order.
enum class KernelType {
#define FLOATSPH_KERNEL(T) T,
#include "sph/kernel_list.def"
#undef FLOATSPH_KERNEL
};

// Monaghan & Lattanzio (1985) cubic B-spline.
template <int Dim>
struct CubicSpline {
  static constexpr KernelType type = KernelType::CubicSpline;
  static constexpr const char* name = "cubic_spline";
  Real h, inv_h, two_h, alpha, alpha_over_h2;

  explicit CubicSpline(Real h_) : h(h_), inv_h(1.0 / h_), two_h(2.0 * h_) {
    alpha = (Dim == 2) ? 10.0 / (7.0 * std::numbers::pi * h * h)
                       : 1.0 / (std::numbers::pi * h * h * h);
    alpha_over_h2 = alpha * inv_h * inv_h;
  }
  Real support() const { return two_h; }

  Real W(Real r) const {
    if (r >= two_h) return 0.0;
    const Real q = r * inv_h;
    if (q < 1.0) return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const Real t = 2.0 - q;
      return alpha * 0.25 * t * t * t;
    }
    return 0.0;
  }

  Real grad_factor(Real r) const {
    if (r >= two_h) return 0.0;
    const Real q = r * inv_h;
    if (q < 1.0) return alpha_over_h2 * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const Real t = 2.0 - q;
      return -0.75 * alpha_over_h2 * t * t / q;
    }
    return 0.0;
  }
};

// Wendland (1995) C2 kernel, W = alpha (1 - q/2)^4 (2q + 1).
template <int Dim>
struct WendlandC2 {
  static constexpr KernelType type = KernelType::WendlandC2;
  static constexpr const char* name = "wendland_c2";
  Real h, inv_h, two_h, alpha, grad_coeff;

  explicit WendlandC2(Real h_) : h(h_), inv_h(1.0 / h_), two_h(2.0 * h_) {
    alpha = (Dim == 2) ? 7.0 / (4.0 * std::numbers::pi * h * h)
                       : 21.0 / (16.0 * std::numbers::pi * h * h * h);
    grad_coeff = -5.0 * alpha * inv_h * inv_h;
  }
  Real support() const { return two_h; }

  Real W(Real r) const {
    if (r >= two_h) return 0.0;
    const Real q = std::min(r * inv_h, 2.0);
    const Real t = 1.0 - 0.5 * q;
    const Real t2 = t * t;
    return alpha * t2 * t2 * (2.0 * q + 1.0);
  }

  Real grad_factor(Real r) const {
    if (r >= two_h) return 0.0;
    const Real q = std::min(r * inv_h, 2.0);
    const Real t = 1.0 - 0.5 * q;
    return grad_coeff * t * t * t;
  }
};

}  // namespace floatsph
