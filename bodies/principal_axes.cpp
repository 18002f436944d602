#include "bodies/principal_axes.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace floatsph {

PrincipalAxes principal_axes(const Mat3& inertia, bool planar_y) {
  PrincipalAxes pa;
  const Real scale = inertia.diagonal().cwiseAbs().maxCoeff();
  const Real tiny = 1e-15 * scale;
  const bool diagonal_xz = std::abs(inertia(0, 2)) <= tiny;
  if (planar_y) {
    if (diagonal_xz) {
      pa.moments = inertia.diagonal();
      return pa;
    }
    // Turn about +y by phi so that the x-z block becomes diagonal:
    // tan(2 phi) = 2 I_xz / (I_zz - I_xx).
    const Real ixx = inertia(0, 0), izz = inertia(2, 2), ixz = inertia(0, 2);
    const Real phi = 0.5 * std::atan2(2.0 * ixz, izz - ixx);
    const Real c = std::cos(phi), s = std::sin(phi);
    // Q = rotation by phi about +y: columns e1' = (c, 0, -s), e3' = (s, 0, c).
    pa.rotation = Eigen::Quaterniond(std::cos(0.5 * phi), 0.0, std::sin(0.5 * phi), 0.0);
    pa.moments = Vec3(c * c * ixx - 2.0 * c * s * ixz + s * s * izz, inertia(1, 1),
                      s * s * ixx + 2.0 * c * s * ixz + c * c * izz);
    return pa;
  }
  const bool diagonal =
      diagonal_xz && std::abs(inertia(0, 1)) <= tiny && std::abs(inertia(1, 2)) <= tiny;
  if (diagonal) {
    pa.moments = inertia.diagonal();
    return pa;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (inertia + inertia.transpose()));
  Mat3 q = eig.eigenvectors();
  if (q.determinant() < 0) q.col(2) = -q.col(2);
  pa.moments = eig.eigenvalues();
  pa.rotation = Eigen::Quaterniond(q).normalized();
  return pa;
}

}  // namespace floatsph
