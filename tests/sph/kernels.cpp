// Kernel normalisation, gradient, compact support and continuity.
#include "sph/kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <type_traits>
#include <vector>

#include "sph/kernel_dispatch.h"

namespace floatsph {
namespace {

const std::vector<Real> kSmoothingLengths = {1.3, 0.015, 0.7, 2.0, 0.0123};

// sum_x W(|x|) dx^Dim over a lattice of spacing dx, shifted off the origin so
// that the sum does not profit from the symmetry of a centred lattice.
template <int Dim, class Kernel>
Real lattice_integral(const Kernel& k, int per_h) {
  const Real dx = k.h / per_h;
  const int n = 2 * per_h + 2;  // covers [-2h - dx, 2h + dx]
  const Real shift[3] = {0.37 * dx, 0.11 * dx, 0.73 * dx};
  Real sum = 0.0;
  if constexpr (Dim == 2) {
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const Real x = (i + shift[0]) * dx, z = (j + shift[1]) * dx;
        sum += k.W(std::sqrt(x * x + z * z));
      }
  } else {
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int l = -n; l <= n; ++l) {
          const Real x = (i + shift[0]) * dx, y = (j + shift[1]) * dx, z = (l + shift[2]) * dx;
          sum += k.W(std::sqrt(x * x + y * y + z * z));
        }
  }
  return sum * std::pow(dx, Dim);
}

template <class Kernel>
void expect_normalised(int per_h) {
  constexpr int Dim = Kernel::dim_for_test;
  Real worst = 0.0;
  for (Real h : kSmoothingLengths) {
    const Kernel k(h);
    const Real integral = lattice_integral<Dim>(k, per_h);
    EXPECT_NEAR(integral, 1.0, 1e-6) << Kernel::name << " Dim " << Dim << " h " << h;
    worst = std::max(worst, std::abs(integral - 1.0));
  }
  std::printf("[ measured ] %s %dD: max |sum W dx^D - 1| = %.2e (dx = h/%d)\n", Kernel::name, Dim,
              worst, per_h);
}

// Thin wrappers that expose the dimension to the generic helpers.
template <int Dim>
struct Cubic : CubicSpline<Dim> {
  static constexpr int dim_for_test = Dim;
  using CubicSpline<Dim>::CubicSpline;
};
template <int Dim>
struct Wendland : WendlandC2<Dim> {
  static constexpr int dim_for_test = Dim;
  using WendlandC2<Dim>::WendlandC2;
};

TEST(Kernels, NormalisedCubicSpline2D) {
  expect_normalised<Cubic<2>>(40);
}
TEST(Kernels, NormalisedWendland2D) {
  expect_normalised<Wendland<2>>(40);
}
TEST(Kernels, NormalisedCubicSpline3D) {
  expect_normalised<Cubic<3>>(16);
}
TEST(Kernels, NormalisedWendland3D) {
  expect_normalised<Wendland<3>>(16);
}

// The normalisation constants themselves, as written in SCHEME.md.
TEST(Kernels, NormalisationConstants) {
  const Real h = 1.3, pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(CubicSpline<2>(h).W(0.0), 10.0 / (7.0 * pi * h * h));
  EXPECT_DOUBLE_EQ(CubicSpline<3>(h).W(0.0), 1.0 / (pi * h * h * h));
  EXPECT_DOUBLE_EQ(WendlandC2<2>(h).W(0.0), 7.0 / (4.0 * pi * h * h));
  EXPECT_DOUBLE_EQ(WendlandC2<3>(h).W(0.0), 21.0 / (16.0 * pi * h * h * h));
}

// grad_factor(r) * r must be dW/dr; central differences with a step of 1e-6 h
// have a truncation error ~1e-12 relative and round-off ~1e-10 relative.
template <class Kernel>
void expect_gradient_matches_derivative() {
  for (Real h : kSmoothingLengths) {
    const Kernel k(h);
    const Real e = 1e-6 * h;
    int checked = 0;
    for (int s = 1; s < 400; ++s) {
      const Real q = 0.005 * s;  // q in (0, 2)
      if (q > 1.995) continue;
      if (std::abs(q - 1.0) < 1e-3) continue;  // cubic spline: W''' jumps at q = 1
      const Real r = q * h;
      const Real fd = (k.W(r + e) - k.W(r - e)) / (2.0 * e);
      const Real analytic = k.grad_factor(r) * r;
      EXPECT_NEAR(analytic, fd, 1e-6 * std::abs(fd))
          << Kernel::name << " Dim " << Kernel::dim_for_test << " h " << h << " q " << q;
      EXPECT_LT(analytic, 0.0) << "kernel must decrease, q " << q;
      ++checked;
    }
    EXPECT_GT(checked, 390);
  }
}

TEST(Kernels, GradientCubicSpline2D) {
  expect_gradient_matches_derivative<Cubic<2>>();
}
TEST(Kernels, GradientCubicSpline3D) {
  expect_gradient_matches_derivative<Cubic<3>>();
}
TEST(Kernels, GradientWendland2D) {
  expect_gradient_matches_derivative<Wendland<2>>();
}
TEST(Kernels, GradientWendland3D) {
  expect_gradient_matches_derivative<Wendland<3>>();
}

template <class Kernel>
void expect_compact_support(Real h) {
  const Kernel k(h);
  EXPECT_EQ(k.support(), 2.0 * h);
  for (Real r : {2.0 * h, std::nextafter(2.0 * h, 1e300), 2.0 * h * (1.0 + 1e-12), 2.5 * h, 3.0 * h,
                 100.0 * h}) {
    EXPECT_EQ(k.W(r), 0.0) << Kernel::name << " h " << h << " r/h " << r / h;
    EXPECT_EQ(k.grad_factor(r), 0.0) << Kernel::name << " h " << h << " r/h " << r / h;
  }
  // Just inside the support the kernel is positive and still decreasing.
  for (Real q : {1.999, 1.99, 1.9}) {
    EXPECT_GT(k.W(q * h), 0.0) << Kernel::name << " q " << q;
    EXPECT_LT(k.grad_factor(q * h), 0.0) << Kernel::name << " q " << q;
  }
}

TEST(Kernels, CompactSupport) {
  for (Real h : kSmoothingLengths) {
    expect_compact_support<Cubic<2>>(h);
    expect_compact_support<Cubic<3>>(h);
    expect_compact_support<Wendland<2>>(h);
    expect_compact_support<Wendland<3>>(h);
  }
}

// Every kernel of sph/kernel_list.def, a new one included, with_kernel picks
// from the list: normalised, gradient consistent with W, compact, 2D and 3D.
template <int Dim, class Kernel>
struct Listed : Kernel {
  static constexpr int dim_for_test = Dim;
  using Kernel::Kernel;
};

template <int Dim>
void expect_every_listed_kernel_sound() {
  for (const auto& [type, name] : kernel_names) {
    with_kernel<Dim>(type, 1.0, [&](const auto& kernel) {
      using K = Listed<Dim, std::decay_t<decltype(kernel)>>;
      expect_normalised<K>(Dim == 2 ? 40 : 16);
      expect_gradient_matches_derivative<K>();
      for (Real h : kSmoothingLengths) expect_compact_support<K>(h);
    });
  }
}

TEST(Kernels, EveryListedKernelIsSound2D) {
  expect_every_listed_kernel_sound<2>();
}
TEST(Kernels, EveryListedKernelIsSound3D) {
  expect_every_listed_kernel_sound<3>();
}

// (Fixed) kernels.h computes q = r * inv_h with inv_h = 1/h rounded, so for
// about one h in eight q(2h) rounds to 2 - 2^-52 < 2 and W(2h), grad_factor(2h)
// come out as tiny non-zero values (~1e-43 and ~1e-21 for h ~ 1e-3) instead of
// the 0 that "compact support r < 2h" promises. Harmless in the solver (the
// neighbour grid drops pairs with r >= 2h) but a real violation of the contract.
TEST(Kernels, ExactlyZeroAtSupportRadiusForAnyH) {
  int nonzero = 0, total = 0;
  for (Real h = 0.001; h < 3.0; h *= 1.0137) {
    ++total;
    const Real r = 2.0 * h;
    const bool bad = CubicSpline<2>(h).W(r) != 0.0 || CubicSpline<2>(h).grad_factor(r) != 0.0 ||
                     WendlandC2<2>(h).W(r) != 0.0 || WendlandC2<2>(h).grad_factor(r) != 0.0 ||
                     CubicSpline<3>(h).W(r) != 0.0 || WendlandC2<3>(h).W(r) != 0.0;
    if (bad && nonzero++ < 3)
      ADD_FAILURE() << "h = " << h << ": W(2h) = " << CubicSpline<2>(h).W(r)
                    << " (cubic 2D), grad_factor(2h) = " << CubicSpline<2>(h).grad_factor(r);
  }
  EXPECT_EQ(nonzero, 0) << "of " << total << " smoothing lengths";
}

TEST(Kernels, CubicSplineContinuousAtQ1) {
  for (Real h : kSmoothingLengths) {
    const CubicSpline<2> k2(h);
    const CubicSpline<3> k3(h);
    const Real below = std::nextafter(h, 0.0), above = std::nextafter(h, 1e300);
    EXPECT_NEAR(k2.W(below), k2.W(above), 1e-12 * k2.W(h));
    EXPECT_NEAR(k3.W(below), k3.W(above), 1e-12 * k3.W(h));
    // Both branches give W(h) = alpha / 4.
    EXPECT_NEAR(k2.W(h), 0.25 * k2.W(0.0), 1e-14 * k2.W(0.0));
    EXPECT_NEAR(k3.W(h), 0.25 * k3.W(0.0), 1e-14 * k3.W(0.0));
    // The first derivative is continuous too (the spline is C2).
    EXPECT_NEAR(k2.grad_factor(below), k2.grad_factor(above), 1e-12 * std::abs(k2.grad_factor(h)));
  }
}

// Wendland C2 is zero at q = 2 with zero slope; its value at q = 1.
TEST(Kernels, WendlandValues) {
  const Real h = 0.7;
  const WendlandC2<2> k(h);
  EXPECT_NEAR(k.W(h), k.W(0.0) * std::pow(0.5, 4) * 3.0, 1e-14 * k.W(0.0));
  EXPECT_NEAR(k.W(1.5 * h), k.W(0.0) * std::pow(0.25, 4) * 4.0, 1e-14 * k.W(0.0));
}

}  // namespace
}  // namespace floatsph
