// Tait equation of state.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/equation_of_state.h"

namespace floatsph {
namespace {

TEST(TaitEos, BFormula) {
  TaitEquationOfState eos;
  eos.rho0 = 1000.0;
  eos.c0 = 20.0;
  eos.gamma = 7.0;
  EXPECT_DOUBLE_EQ(eos.B(), 20.0 * 20.0 * 1000.0 / 7.0);
  eos.rho0 = 1025.0;
  eos.c0 = 35.5;
  eos.gamma = 1.4;
  EXPECT_DOUBLE_EQ(eos.B(), 35.5 * 35.5 * 1025.0 / 1.4);
}

TEST(TaitEos, PressureValues) {
  TaitEquationOfState eos;
  eos.c0 = 20.0;
  EXPECT_EQ(eos.pressure(eos.rho0), 0.0);
  EXPECT_EQ(eos.sound_speed(eos.rho0), eos.c0);
  // p = B ((rho/rho0)^7 - 1) against pow.
  for (Real rho : {900.0, 990.0, 1001.0, 1050.0, 1100.0})
    EXPECT_NEAR(eos.pressure(rho), eos.B() * (std::pow(rho / eos.rho0, 7.0) - 1.0),
                1e-12 * eos.B());
  // Compression raises the pressure, expansion gives tension.
  EXPECT_GT(eos.pressure(1000.1), 0.0);
  EXPECT_LT(eos.pressure(999.9), 0.0);
  // Linearised: p ~ c0^2 (rho - rho0) for small changes.
  EXPECT_NEAR(eos.pressure(1000.001), eos.c0 * eos.c0 * 0.001, 1e-5 * eos.c0 * eos.c0 * 0.001);
}

TEST(TaitEos, RoundTrip) {
  for (Real c0 : {10.0, 20.0, 60.0}) {
    TaitEquationOfState eos;
    eos.c0 = c0;
    Real worst = 0.0;
    for (int i = 0; i <= 2000; ++i) {
      const Real rho = 900.0 + 0.1 * i;
      const Real back = eos.density(eos.pressure(rho));
      worst = std::max(worst, std::abs(back - rho) / rho);
    }
    EXPECT_LT(worst, 1e-12) << "c0 " << c0;
    // And the other way round, pressure(density(p)) == p.
    for (Real p : {-5000.0, -10.0, 0.0, 3.0, 2943.0, 1e5}) {
      EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-11 * eos.B()) << "p " << p;
    }
  }
}

TEST(TaitEos, RoundTripNonIntegerGamma) {
  TaitEquationOfState eos;
  eos.gamma = 1.4;
  eos.c0 = 15.0;
  eos.rho0 = 1.2;
  EXPECT_EQ(eos.pressure(eos.rho0), 0.0);
  for (Real rho : {1.0, 1.1, 1.2, 1.3, 1.4}) {
    EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-12 * rho);
    EXPECT_NEAR(eos.pressure(rho), eos.B() * (std::pow(rho / eos.rho0, 1.4) - 1.0),
                1e-12 * eos.B());
  }
}

// c^2 = dp/drho, by central differences.
TEST(TaitEos, SoundSpeedIsPressureDerivative) {
  TaitEquationOfState eos;
  eos.c0 = 20.0;
  for (Real rho : {900.0, 950.0, 1000.0, 1033.0, 1100.0}) {
    const Real e = 1e-4;
    const Real dpdrho = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2.0 * e);
    const Real c = eos.sound_speed(rho);
    EXPECT_NEAR(c * c, dpdrho, 1e-7 * dpdrho) << "rho " << rho;
  }
}

}  // namespace
}  // namespace floatsph
