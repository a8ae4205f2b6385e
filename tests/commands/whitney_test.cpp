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


// --- The quasi-static model and NLopt ---------------------------------------

InsertionTask Peg(double peg_diameter, double angular_error) {
  InsertionTask t;
  t.hole_diameter = 10;
  t.peg_diameter = peg_diameter;
  t.friction = 0.3;
  t.chamfer = 1;
  t.depth = 20;
  t.tip_distance = 50;
  t.lateral_error = 0.5;
  t.angular_error = angular_error;
  return t;
}

ComplianceRanges Ranges() { return ComplianceRanges{0.001, 1.0, 0.001, 1.0, 1e-6, 1e-3, 0, 200}; }

TEST(WhitneyModel, WithTheCentreAtTheTipWedgingIsImpossibleBelowCOverMu) {
  // Whitney: with the compliance centre at the tip a lateral contact force
  // adds no tilt, so two-point contact can wedge only when theta0 > c / mu.
  const InsertionTask base = Peg(9.98, 0);  // c = 0.002, c / mu = 0.00667 rad
  const double bound = ClearanceRatio(10, 9.98) / 0.3;
  for (double lateral : {0.001, 0.01, 0.5})
    for (double angular : {1e-6, 1e-4, 1e-3}) {
      const Compliance at_tip{lateral, 0.01, angular, base.tip_distance};
      InsertionTask below = base, above = base;
      below.angular_error = 0.95 * bound;
      above.angular_error = 1.05 * bound;
      EXPECT_FALSE(WorstCase(below, at_tip).wedging) << lateral << " " << angular;
      EXPECT_TRUE(WorstCase(above, at_tip).wedging) << lateral << " " << angular;
    }
}

TEST(WhitneyModel, ACentreAwayFromTheTipTurnsLateralErrorIntoTilt) {
  const InsertionTask t = Peg(9.98, 0.004);
  const double at_tip = WorstCase(t, {0.01, 0.01, 1e-4, t.tip_distance}).tilt;
  EXPECT_NEAR(at_tip, 0.004, 1e-12);
  EXPECT_GT(WorstCase(t, {0.01, 0.01, 1e-4, t.tip_distance - 10}).tilt, at_tip);
  EXPECT_GT(WorstCase(t, {0.01, 0.01, 1e-4, t.tip_distance + 10}).tilt, at_tip);
}

TEST(WhitneyModel, OptimumPutsTheComplianceCentreNearTheTip) {
  // Below c / mu at the tip, but a centre far from it would wedge: NLopt
  // must find the remote centre (Whitney's result).
  const InsertionTask t = Peg(9.98, 0.006);
  const ComplianceSolution s = OptimizeCompliance(t, Ranges());
  ASSERT_TRUE(s.feasible) << s.why;
  EXPECT_NEAR(s.compliance.center, t.tip_distance, 0.1 * t.tip_distance) << s.why;
  EXPECT_FALSE(s.worst.wedging);
  EXPECT_FALSE(s.worst.jamming);
  EXPECT_GT(s.evaluations, 0);
  // The result is the model's: every error of the box re-evaluated agrees.
  EXPECT_FALSE(WorstCase(t, s.compliance).wedging);
}

TEST(WhitneyModel, LateralErrorBeyondTheChamferIsInfeasibleWhateverTheCompliance) {
  InsertionTask t = Peg(9.98, 0.001);
  t.lateral_error = 1.2;  // > chamfer 1 + radial clearance 0.01
  const ComplianceSolution s = OptimizeCompliance(t, Ranges());
  EXPECT_FALSE(s.feasible);
  EXPECT_NE(s.why.find("lands on the rim"), std::string::npos) << s.why;
}

TEST(WhitneyModel, AboveCOverMuNoComplianceAvoidsWedging) {
  const InsertionTask t = Peg(9.98, 0.01);  // > c / mu = 0.00667
  const ComplianceSolution s = OptimizeCompliance(t, Ranges());
  EXPECT_FALSE(s.feasible);
  EXPECT_NE(s.why.find("wedging"), std::string::npos) << s.why;
}

TEST(WhitneyModel, AStiffWristPushesTooHardForTheGrip) {
  InsertionTask t = Peg(9.98, 0.001);
  t.hold_force = 50;
  ComplianceRanges stiff = Ranges();
  stiff.lateral_max = stiff.lateral_min = 0.001;
  stiff.angular_max = stiff.angular_min = 1e-6;
  const ComplianceSolution s = OptimizeCompliance(t, stiff);
  EXPECT_FALSE(s.feasible);
  EXPECT_NE(s.why.find("grip"), std::string::npos) << s.why;
  EXPECT_TRUE(OptimizeCompliance(t, Ranges()).feasible);
}

TEST(WhitneyModel, MoreComplianceLowersTheChamferPush) {
  const InsertionTask t = Peg(9.98, 0.001);
  const double firm = Insertion(t, {0.001, 0.01, 1e-6, t.tip_distance}, 0.5, 0).peak_force;
  const double soft = Insertion(t, {0.1, 0.01, 1e-6, t.tip_distance}, 0.5, 0).peak_force;
  // Tip pushed over by 0.5 - 0.01 = 0.49 on a 45-degree chamfer: N (1 + mu) / (1 - mu).
  EXPECT_NEAR(firm, 0.49 / 0.001 * 1.3 / 0.7, 1e-6);
  EXPECT_LT(soft, firm);
}

TEST(WhitneyModel, TighterClearanceSameErrorsHigherMeasure) {
  double last = -1;
  for (double peg : {9.5, 9.9, 9.98}) {
    const ComplianceSolution s = OptimizeCompliance(Peg(peg, 0.0005), Ranges());
    ASSERT_TRUE(s.feasible) << peg << ": " << s.why;
    EXPECT_GT(s.measure, last) << peg;
    EXPECT_GE(s.measure, 0);
    EXPECT_LE(s.measure, 10);
    last = s.measure;
  }
}

TEST(WhitneyModel, ThreadStartNeedsTheTiltBelowHalfAPitchAcross) {
  ThreadTask t;
  t.diameter = 8;
  t.pitch = 1.25;
  t.chamfer = 0.5;
  t.tip_distance = 30;
  t.lateral_error = 0.2;
  t.angular_error = 0.01;  // 8 x 0.01 = 0.08 < 0.625
  const ThreadSolution ok = OptimizeThreadCompliance(t, Ranges());
  EXPECT_TRUE(ok.feasible) << ok.why;
  t.angular_error = 0.1;  // 0.8 > 0.625: cross-threads
  EXPECT_FALSE(OptimizeThreadCompliance(t, Ranges()).feasible);
}

}  // namespace
}  // namespace tenon::commands
