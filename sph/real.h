// Scalar and vector types used throughout floatsph.
#pragma once

#include <Eigen/Core>

namespace floatsph {

using Real = double;

template <int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<Real, Dim, Dim>;

using Vec3 = Vec<3>;
using Mat3 = Mat<3>;

// 2D runs live in the x-z plane: component 0 is x, component 1 is z.
// Embed a Dim-vector into 3D world coordinates (y = 0 in 2D).
template <int Dim>
inline Vec3 to_world3(const Vec<Dim>& v) {
  if constexpr (Dim == 3) {
    return v;
  } else {
    return Vec3(v[0], 0.0, v[1]);
  }
}

// Project a 3D world vector onto the Dim-space (drop y in 2D).
template <int Dim>
inline Vec<Dim> from_world3(const Vec3& v) {
  if constexpr (Dim == 3) {
    return v;
  } else {
    return Vec<2>(v[0], v[2]);
  }
}

// Index of the vertical (gravity) axis.
template <int Dim>
constexpr int vertical_axis() {
  return Dim - 1;
}

}  // namespace floatsph
