// Smoothing kernels. Each has compact support r < 2h.
// W(r) is the kernel value; grad_factor(r) = (dW/dr) / r, so that
// grad_a W_ab = r_ab * grad_factor(|r_ab|). Both are branch-free (selects,
// no early return) and templated on the arithmetic type, so that the
// vectorised pair loop evaluates them in float or double; both are 0 for
// r >= 2h, which lets the pair loop skip no pair of a neighbour list.
// A new kernel: its template here (type, name, support, W, grad_factor), one
// line in sph/kernel_list.def, and its tests (tests/sph/kernels.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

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
    alpha =
        (Dim == 2) ? 10.0 / (7.0 * std::numbers::pi * h * h) : 1.0 / (std::numbers::pi * h * h * h);
    alpha_over_h2 = alpha * inv_h * inv_h;
  }
  Real support() const { return two_h; }

  template <class T = Real>
  T W(std::type_identity_t<T> r) const {
    const T q = r * T(inv_h);
    const T t = std::max(T(2) - q, T(0));
    const T inner = T(1) - T(1.5) * q * q + T(0.75) * q * q * q;
    const T w = T(alpha) * (q < T(1) ? inner : T(0.25) * t * t * t);
    return r < T(two_h) ? w : T(0);  // exactly 0 from 2h on, whatever q rounds to
  }

  template <class T = Real>
  T grad_factor(std::type_identity_t<T> r) const {
    const T q = r * T(inv_h);
    const T t = std::max(T(2) - q, T(0));
    // q > 0 for every pair (j != i); the max only keeps the unused branch finite at q = 0.
    const T outer = T(-0.75) * t * t / std::max(q, T(1e-12));
    const T f = T(alpha_over_h2) * (q < T(1) ? T(-3) + T(2.25) * q : outer);
    return r < T(two_h) ? f : T(0);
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

  // The support test multiplies (times 1 or 0) rather than selects: a
  // select compiled as a branch mispredicts on a neighbour list's skin pairs.
  template <class T = Real>
  T W(std::type_identity_t<T> r) const {
    const T q = std::min(r * T(inv_h), T(2));
    const T t = std::max(T(1) - T(0.5) * q, T(0));
    const T t2 = t * t;
    return T(alpha) * t2 * t2 * (T(2) * q + T(1)) * T(r < T(two_h));
  }

  template <class T = Real>
  T grad_factor(std::type_identity_t<T> r) const {
    const T t = std::max(T(1) - T(0.5) * (r * T(inv_h)), T(0));
    return T(grad_coeff) * t * t * t * T(r < T(two_h));
  }
};

}  // namespace floatsph
