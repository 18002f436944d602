// The damping zone: v <- v (1 - dt beta s^2) with the quadratic ramp s,
// on fluid particles only, either way along x.
#include "sph/damping_zone.h"

#include <gtest/gtest.h>

namespace floatsph {
namespace {

TEST(DampingZone, QuadraticRampOnFluidOnly) {
  ParticleSet<2> ps;
  for (const double x : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0})
    ps.add(Vec<2>(x, 0.1), Vec<2>(0.2, -0.1), 1000, 1, ParticleKind::Fluid);
  ps.add(Vec<2>(2.5, 0.0), Vec<2>(0.3, 0.0), 1000, 1, ParticleKind::Wall);
  const DampingZone z{1.0, 3.0, 10.0};
  EXPECT_EQ(damping_weight(z, 0.5), 0);
  EXPECT_EQ(damping_weight(z, 2.0), 0.25);
  EXPECT_EQ(damping_weight(z, 4.0), 1);  // held beyond the end
  apply_damping_zone(ps, z, 0.01);
  // s = 0, 0, 0.25, 0.5, 0.75, 1: factors 1, 1, 1 - 0.1/16, 1 - 0.1/4, 1 - 0.1*9/16, 0.9.
  const double expected[] = {1.0, 1.0, 1 - 0.1 / 16, 1 - 0.1 / 4, 1 - 0.1 * 9 / 16, 0.9};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(ps.velocity[i].x(), 0.2 * expected[i], 1e-15) << i;
    EXPECT_NEAR(ps.velocity[i].y(), -0.1 * expected[i], 1e-15) << i;
  }
  EXPECT_EQ(ps.velocity[6].x(), 0.3);  // a wall particle keeps its velocity
  // A zone facing -x, and a step longer than 1 / beta stops the fluid only.
  const DampingZone left{2.0, 0.0, 10.0};
  EXPECT_EQ(damping_weight(left, 0.0), 1);
  EXPECT_EQ(damping_weight(left, 1.0), 0.25);
  EXPECT_EQ(damping_weight(left, 2.5), 0);
  apply_damping_zone(ps, left, 0.5);
  EXPECT_EQ(ps.velocity[0].x(), 0.0);  // s = 0.75: 1 - 5 * 0.5625 < 0, clipped to 0
  EXPECT_NEAR(ps.velocity[5].x(), 0.2 * 0.9, 1e-15);
}

}  // namespace
}  // namespace floatsph
