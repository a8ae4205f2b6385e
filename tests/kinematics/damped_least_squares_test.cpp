#include "tenon/core/error.hpp"
#include "tenon/kinematics/damped_least_squares.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "kinematics/arm_samples.hpp"

namespace tenon::kinematics {
namespace {

// A 6R arm with no closed form: twists and offsets away from multiples of 90
// degrees, every length non-zero (mm, rad).
SerialArm General6R() {
  return SerialArm({{50, 1.2, 300, 0.1, -3, 3},
                    {420, 0.3, 40, -0.2, -3, 3},
                    {30, -1.4, -20, 0.0, -3, 3},
                    {10, 1.0, 350, 0.3, -3, 3},
                    {15, -1.1, 20, 0.0, -3, 3},
                    {5, 0.4, 90, 0.2, -3, 3}},
                   bench::SampleWorldTBase(), bench::SampleFlangeTTool(), "general-6r");
}

TEST(DampedLeastSquares, ConvergesWhenSeedIsNearASolutionOfGeneral6RArm) {
  const SerialArm arm = General6R();
  ASSERT_EQ(arm.Structure(), ArmStructure::kGeneral);
  std::mt19937_64 random(21);
  std::normal_distribution<double> noise(0.0, 0.1);
  DlsOptions options;
  options.restarts = 0;  // the seed's own start only
  for (int trial = 0; trial < 100; ++trial) {
    JointVector q = bench::RandomJoints(arm, random);
    q = q.cwiseMax(arm.LowerLimits() * 0.95).cwiseMin(arm.UpperLimits() * 0.95);
    JointVector seed = q;
    for (int i = 0; i < 6; ++i) seed[i] += noise(random);
    const Pose target = arm.WorldTTool(q);
    const DlsResult result = SolveDampedLeastSquares(arm, target, seed, options);
    ASSERT_TRUE(result.converged) << "trial " << trial << ": " << result.position_error << " mm, "
                                  << result.orientation_error << " rad after " << result.iterations;
    EXPECT_EQ(result.starts, 1);
    EXPECT_LE(result.iterations, options.max_iterations);
    const Pose reached = arm.WorldTTool(result.q);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle(), 1e-9);
    EXPECT_TRUE(arm.WithinLimits(result.q));
  }
}

TEST(DampedLeastSquares, ConvergesWhenArmIsRedundant) {
  std::vector<DhRow> rows = General6R().Rows();
  rows.push_back({40, 0.8, 60, 0.0, -3, 3});
  const SerialArm arm(rows);
  const JointVector q = (JointVector(7) << 0.2, -0.4, 0.9, 1.1, -0.3, 0.5, 0.7).finished();
  const DlsResult result =
      SolveDampedLeastSquares(arm, arm.WorldTTool(q), q + JointVector::Constant(7, 0.1));
  EXPECT_TRUE(result.converged) << result.position_error;
}

TEST(DampedLeastSquares, ReportsFailureWhenPoseIsUnreachable) {
  const SerialArm arm = General6R();
  Pose far = arm.WorldTBase();
  far.translation() += Eigen::Vector3d(5000.0, 0.0, 0.0);
  DlsOptions options;
  options.restarts = 3;
  const DlsResult result = SolveDampedLeastSquares(arm, far, JointVector::Zero(6), options);
  EXPECT_FALSE(result.converged);
  EXPECT_GT(result.position_error, 3000.0);
  EXPECT_EQ(result.starts, 4);
  EXPECT_LE(result.iterations, 4 * options.max_iterations);
  ASSERT_EQ(result.q.size(), 6);
  EXPECT_TRUE(result.q.allFinite());
  EXPECT_TRUE(arm.WithinLimits(result.q));
}

TEST(DampedLeastSquares, GivesSameAnswerWhenRunTwiceWithSameSeed) {
  const SerialArm arm = General6R();
  const Pose target = arm.WorldTTool((JointVector(6) << 2.0, -1.0, 0.5, 2.5, -2.0, 1.0).finished());
  DlsOptions options;
  options.max_iterations = 10;  // force restarts, which draw from the generator
  options.restarts = 5;
  options.random_seed = 99;
  const DlsResult a = SolveDampedLeastSquares(arm, target, JointVector::Zero(6), options);
  const DlsResult b = SolveDampedLeastSquares(arm, target, JointVector::Zero(6), options);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.converged, b.converged);
}

TEST(DampedLeastSquares, ThrowsNamingOptionWhenOptionsAreInvalid) {
  DlsOptions options;
  options.max_iterations = 0;
  options.position_tolerance = -1.0;
  EXPECT_EQ(options.Validate(),
            "max_iterations must be > 0, found 0; position_tolerance must be a finite number > 0, found -1");
  try {
    SolveDampedLeastSquares(General6R(), Pose::Identity(), JointVector::Zero(6), options);
    ADD_FAILURE() << "no exception";
  } catch (const tenon::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("damped least-squares options: max_iterations"), std::string::npos);
  }
  EXPECT_THROW(SolveDampedLeastSquares(General6R(), Pose::Identity(), JointVector::Zero(5)), tenon::InvalidArgument);
}

}  // namespace
}  // namespace tenon::kinematics
