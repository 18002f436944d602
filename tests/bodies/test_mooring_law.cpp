#include <gtest/gtest.h>

#include "bodies/mooring_law.h"

namespace floatsph {
namespace {

MooringLine line_with(MooringLaw law) {
  MooringLine l;
  l.law = law;
  l.k1 = 100;
  l.k2 = 400;
  l.d1 = 0.05;
  return l;
}

TEST(MooringLaw, StudyIsDiscontinuousAtD1) {
  const MooringLine l = line_with(MooringLaw::Study);
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.02, 0), 2.0);
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.05, 0), 5.0);  // d <= d1 uses k1
  EXPECT_NEAR(mooring_tension(l, 0.05 + 1e-12, 0), 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.1, 0), 40.0);
  EXPECT_EQ(mooring_tension(l, -0.01, 0), 0.0);
}

TEST(MooringLaw, BilinearIsContinuous) {
  const MooringLine l = line_with(MooringLaw::Bilinear);
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.03, 0), 3.0);
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.05, 0), 5.0);
  EXPECT_NEAR(mooring_tension(l, 0.05 + 1e-9, 0), 5.0, 1e-6);
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.1, 0), 5.0 + 400 * 0.05);
  EXPECT_EQ(mooring_tension(l, -0.2, 0), 0.0);
}

TEST(MooringLaw, LinearAndTwoSided) {
  MooringLine l = line_with(MooringLaw::Linear);
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.3, 0), 30.0);
  EXPECT_EQ(mooring_tension(l, -0.3, 0), 0.0);
  l.two_sided = true;
  EXPECT_DOUBLE_EQ(mooring_tension(l, -0.3, 0), -30.0);
  MooringLine b = line_with(MooringLaw::Bilinear);
  b.two_sided = true;
  EXPECT_DOUBLE_EQ(mooring_tension(b, -0.1, 0), -10.0);  // compressive side uses k1
  EXPECT_DOUBLE_EQ(mooring_tension(b, 0.1, 0), 25.0);
}

TEST(MooringLaw, DampingNeverPushesATensionOnlyLine) {
  MooringLine l = line_with(MooringLaw::Bilinear);
  l.damping = 10;
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.02, 0.1), 2.0 + 1.0);
  EXPECT_EQ(mooring_tension(l, 0.02, -1.0), 0.0);  // would be 2 - 10: clipped
  EXPECT_EQ(mooring_tension(l, -0.01, 5.0), 0.0);  // slack
  l.two_sided = true;
  EXPECT_DOUBLE_EQ(mooring_tension(l, 0.02, -1.0), -8.0);
  EXPECT_DOUBLE_EQ(mooring_tension(l, -0.01, 0.5), -1.0 + 5.0);
}

TEST(MooringLaw, ForceAlongTheLineTowardTheAnchor) {
  MooringLine l = line_with(MooringLaw::Linear);
  l.anchor = Vec3(0, 0, -10);
  l.rest_length = 4.0;
  l.damping = 2.0;
  // fairlead at (3, 0, -6): 5 m from the anchor, stretch 1
  const MooringForce f = mooring_force(l, Vec3(3, 0, -6), Vec3(0.6, 0, 0.8));
  EXPECT_NEAR(f.stretch, 1.0, 1e-14);
  // moving away from the anchor along the line at 1 m/s
  EXPECT_NEAR(f.stretch_rate, 1.0, 1e-14);
  EXPECT_NEAR(f.tension, 100 + 2, 1e-12);
  EXPECT_NEAR((f.force - 102 * Vec3(-0.6, 0, -0.8)).norm(), 0, 1e-12);
  // slack: no force
  const MooringForce s = mooring_force(l, Vec3(0, 0, -7), Vec3::Zero());
  EXPECT_NEAR(s.stretch, -1.0, 1e-14);
  EXPECT_EQ(s.tension, 0.0);
  EXPECT_EQ(s.force, Vec3::Zero());
}

TEST(MooringLaw, Validation) {
  MooringLine l = line_with(MooringLaw::Linear);
  l.k1 = -1;
  EXPECT_THROW(validate_mooring_line(l), std::invalid_argument);
  l.k1 = 1;
  l.rest_length = -2;
  EXPECT_THROW(validate_mooring_line(l), std::invalid_argument);
  l.rest_length = 2;
  EXPECT_NO_THROW(validate_mooring_line(l));
}

}  // namespace
}  // namespace floatsph
