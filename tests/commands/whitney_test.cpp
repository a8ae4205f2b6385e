// Whitney (1982)'s published relations, checked as he states them.

#include <gtest/gtest.h>

#include <cmath>

#include "tenon/commands/whitney.hpp"

namespace tenon::commands {
namespace {

TEST(Whitney, ClearanceRatioIsDiametralClearanceOverHoleDiameter) {
  EXPECT_NEAR(ClearanceRatio(10.0, 9.99), 0.001, 1e-12);
  EXPECT_EQ(ClearanceRatio(10.0, 10.0), 0.0);
  EXPECT_EQ(ClearanceRatio(10.0, 11.0), 0.0);
}

TEST(Whitney, WedgingCannotOccurBelowClearanceRatioOverFriction) {
  // theta0 < c / mu: no wedging; above it wedging is possible.
  const double c = 0.004, mu = 0.2;  // c / mu = 0.02 rad
  EXPECT_TRUE(WedgingImpossible(0.019, c, mu));
  EXPECT_FALSE(WedgingImpossible(0.021, c, mu));
  // More friction, or a tighter fit, lowers the bound.
  EXPECT_FALSE(WedgingImpossible(0.015, c, 0.3));
  EXPECT_FALSE(WedgingImpossible(0.015, 0.002, mu));
  EXPECT_TRUE(WedgingImpossible(1.0, c, 0.0));
}

TEST(Whitney, ChamferTakesUpLateralErrorWithinItsWidthPlusClearance) {
  EXPECT_TRUE(CrossesChamfer(0.4, 0.5, 10.0, 9.98));
  EXPECT_FALSE(CrossesChamfer(0.52, 0.5, 10.0, 9.98));
  EXPECT_TRUE(CrossesChamfer(0.005, 0.0, 10.0, 9.98));
}

TEST(Whitney, TwoPointContactDepthIsClearanceOverAngle) {
  EXPECT_NEAR(TwoPointDepth(0.01, 0.002, 10.0), 2.0, 1e-12);
  EXPECT_TRUE(std::isinf(TwoPointDepth(0.0, 0.002, 10.0)));
}

TEST(Whitney, CompliancecentreAtTheTipTurnsNoLateralForceIntoTilt) {
  EXPECT_EQ(TiltFromLateralForce(10.0, 1e-4, 0.0), 0.0);
  EXPECT_GT(std::abs(TiltFromLateralForce(10.0, 1e-4, 50.0)), 0.0);
  // The farther the centre from the tip, the larger the tilt.
  EXPECT_GT(TiltFromLateralForce(10.0, 1e-4, 80.0), TiltFromLateralForce(10.0, 1e-4, 50.0));
}

}  // namespace
}  // namespace tenon::commands
