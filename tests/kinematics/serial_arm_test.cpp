#include "tenon/core/error.hpp"
#include "tenon/kinematics/serial_arm.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "kinematics/arm_samples.hpp"
#include "tenon/kinematics/builtin_arms.hpp"

namespace tenon::kinematics {
namespace {

constexpr double kPi = 3.141592653589793;

// The message of the tenon::InvalidArgument that `f` throws ("" if none).
template <typename F>
std::string ThrownMessage(F&& f) {
  try {
    f();
  } catch (const tenon::InvalidArgument& e) {
    return e.what();
  }
  return "";
}

std::vector<DhRow> SomeRows() {
  return {{0.0, kPi / 2, 100.0, 0.0, -kPi, kPi}, {300.0, 0.0, 0.0, 0.1, -kPi, kPi}, {0.0, -kPi / 2, 50.0, 0.0, -1, 1}};
}

TEST(SerialArm, ThrowsNamingRowAndFieldWhenValueNotFinite) {
  std::vector<DhRow> rows = SomeRows();
  rows[2].alpha = std::numeric_limits<double>::quiet_NaN();
  const std::string message = ThrownMessage([&] { SerialArm arm(rows); });
  EXPECT_NE(message.find("DH row 2 (joint 3): alpha must be a finite number"), std::string::npos) << message;

  rows = SomeRows();
  rows[1].d = std::numeric_limits<double>::infinity();
  EXPECT_NE(ThrownMessage([&] { SerialArm arm(rows); }).find("DH row 1 (joint 2): d must be a finite"),
            std::string::npos);
  rows = SomeRows();
  rows[0].upper = std::numeric_limits<double>::infinity();
  EXPECT_NE(ThrownMessage([&] { SerialArm arm(rows); }).find("DH row 0 (joint 1): upper limit"), std::string::npos);
  rows = SomeRows();
  rows[1].offset = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ThrownMessage([&] { SerialArm arm(rows); }).find("DH row 1 (joint 2): offset"), std::string::npos);
}

TEST(SerialArm, ThrowsNamingRowWhenLowerLimitAboveUpper) {
  std::vector<DhRow> rows = SomeRows();
  rows[1].lower = 1.0;
  rows[1].upper = -1.0;
  const std::string message = ThrownMessage([&] { SerialArm arm(rows); });
  EXPECT_NE(message.find("DH row 1 (joint 2): limits must have lower <= upper, found lower 1 > upper -1"),
            std::string::npos)
      << message;
}

TEST(SerialArm, ThrowsWhenThereAreNoRows) {
  EXPECT_NE(ThrownMessage([] { SerialArm arm({}); }).find("at least one row, found none"), std::string::npos);
}

TEST(SerialArm, ThrowsWhenJointVectorHasWrongCount) {
  const SerialArm arm = Ur5e();
  const std::string message = ThrownMessage([&] { arm.WorldTTool(JointVector::Zero(5)); });
  EXPECT_NE(message.find("has 5 values, the arm 'ur5e' has 6 joints"), std::string::npos) << message;
  EXPECT_FALSE(ThrownMessage([&] { arm.ToolJacobian(JointVector::Zero(7)); }).empty());
  EXPECT_FALSE(ThrownMessage([&] { arm.WithinLimits(JointVector::Zero(2)); }).empty());
}

TEST(SerialArm, ThrowsWhenBaseOrToolIsNotRigid) {
  Pose sheared = Pose::Identity();
  sheared.matrix()(0, 1) = 0.5;
  EXPECT_NE(ThrownMessage([&] { SerialArm arm(SomeRows(), sheared); }).find("world_T_base must be a rigid"),
            std::string::npos);
  SerialArm arm(SomeRows());
  EXPECT_NE(ThrownMessage([&] { arm.SetFlangeTTool(sheared); }).find("flange_T_tool must be a rigid"),
            std::string::npos);
}

TEST(BuiltinArm, ThrowsNamingArmWhenUnknown) {
  const std::string message = ThrownMessage([] { BuiltinArm("ur5"); });
  EXPECT_NE(message.find("unknown built-in arm 'ur5': expected ur5e or puma560"), std::string::npos) << message;
  EXPECT_EQ(BuiltinArm("puma560").Name(), "puma560");
  EXPECT_EQ(BuiltinArmNames().size(), 2u);
}

TEST(BuiltinArm, StructuresAreRecognisedWhenBuiltIn) {
  EXPECT_EQ(Ur5e().Structure(), ArmStructure::kThreeParallel);
  EXPECT_EQ(Puma560().Structure(), ArmStructure::kSphericalWrist);
  EXPECT_EQ(SerialArm(SomeRows()).Structure(), ArmStructure::kGeneral);
  std::vector<DhRow> rows = Ur5e().Rows();
  rows[3].a = 5.0;  // the three parallel axes no longer decouple the wrist
  EXPECT_EQ(SerialArm(rows).Structure(), ArmStructure::kGeneral);
}

// Known flange positions at q = 0: UR5e (a2 + a3, -(d4 + d6), d1 - d5) and
// Corke's p560.fkine(qz) = (0.4521, -0.15005, 0.4318) m.
TEST(SerialArm, ForwardKinematicsMatchesPublishedPoseWhenJointsAreZero) {
  const Pose ur = Ur5e().WorldTTool(JointVector::Zero(6));
  EXPECT_NEAR((ur.translation() - Eigen::Vector3d(-817.2, -232.9, 62.8)).norm(), 0.0, 1e-9);
  const Pose puma = Puma560().WorldTTool(JointVector::Zero(6));
  EXPECT_NEAR((puma.translation() - Eigen::Vector3d(452.1, -150.05, 431.8)).norm(), 0.0, 1e-9);
  EXPECT_TRUE(puma.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(SerialArm, ForwardKinematicsComposesBaseAndToolWhenGiven) {
  SerialArm arm = Puma560();
  const JointVector q = (JointVector(6) << 0.3, 0.5, -1.0, 0.2, 0.7, -0.4).finished();
  const Pose bare = arm.WorldTTool(q);
  arm.SetWorldTBase(bench::SampleWorldTBase());
  arm.SetFlangeTTool(bench::SampleFlangeTTool());
  const Pose expected = bench::SampleWorldTBase() * bare * bench::SampleFlangeTTool();
  EXPECT_TRUE(arm.WorldTTool(q).isApprox(expected, 1e-12));
  const std::vector<Pose> frames = arm.WorldTFrames(q);
  ASSERT_EQ(frames.size(), 8u);
  EXPECT_TRUE(frames.back().isApprox(expected, 1e-12));
  EXPECT_TRUE(frames.front().isApprox(bench::SampleWorldTBase(), 1e-15));
}

// The geometric Jacobian against central differences of the forward
// kinematics: the position for the linear rows, log(R(q+h) R(q-h)^T) / 2h for
// the angular rows.
void CheckJacobian(const SerialArm& arm, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = bench::RandomJoints(arm, random);
    const Jacobian j = arm.ToolJacobian(q);
    ASSERT_EQ(j.cols(), arm.Dof());
    for (int i = 0; i < arm.Dof(); ++i) {
      JointVector plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      const Pose a = arm.WorldTTool(plus);
      const Pose b = arm.WorldTTool(minus);
      const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
      const Eigen::AngleAxisd turn(a.linear() * b.linear().transpose());
      const Eigen::Vector3d angular = turn.angle() * turn.axis() / (2 * h);
      EXPECT_LT((j.block<3, 1>(0, i) - linear).norm(), 1e-6 * arm.Reach()) << arm.Name() << " joint " << i;
      EXPECT_LT((j.block<3, 1>(3, i) - angular).norm(), 1e-8) << arm.Name() << " joint " << i;
    }
  }
}

TEST(SerialArm, JacobianMatchesCentralDifferencesWhenArmsAreBuiltIn) {
  CheckJacobian(Ur5e(), 1);
  CheckJacobian(Puma560(), 2);
}

TEST(SerialArm, JacobianMatchesCentralDifferencesWhenArmIsGeneralWithBaseAndTool) {
  std::vector<DhRow> rows = {{50, 0.4, 120, 0.2, -3, 3},   {400, -1.1, 30, -0.3, -3, 3},
                             {20, 0.9, -40, 0.0, -3, 3},   {0, 1.3, 300, 0.5, -3, 3},
                             {10, -0.7, 0, 0.0, -3, 3},    {0, 0.2, 80, 0.1, -3, 3},
                             {30, 0.5, 60, 0.0, -3, 3}};
  CheckJacobian(SerialArm(rows, bench::SampleWorldTBase(), bench::SampleFlangeTTool()), 3);
}

TEST(SerialArm, WrapIntoLimitsPicksTurnNearestReferenceWhenSeveralFit) {
  const SerialArm arm = Ur5e();  // +-2 pi on every joint
  JointVector q = JointVector::Constant(6, 1.0);
  JointVector reference = JointVector::Zero(6);
  reference[2] = -5.0;
  ASSERT_TRUE(arm.WrapIntoLimits(q, reference));
  EXPECT_DOUBLE_EQ(q[0], 1.0);
  EXPECT_NEAR(q[2], 1.0 - 2 * kPi, 1e-15);
  q = JointVector::Constant(6, 7.0);  // beyond 2 pi: one turn back on every joint
  ASSERT_TRUE(arm.WrapIntoLimits(q, JointVector::Constant(6, 7.0)));
  EXPECT_NEAR(q[0], 7.0 - 2 * kPi, 1e-15);
}

TEST(SerialArm, WrapIntoLimitsFailsWhenNoTurnFits) {
  const SerialArm arm = Puma560();  // joint 5 within +-100 deg
  JointVector q = JointVector::Zero(6);
  q[4] = kPi;
  EXPECT_FALSE(arm.WrapIntoLimits(q, JointVector::Zero(6)));
  q[4] = -kPi / 2 + 2 * kPi;
  EXPECT_TRUE(arm.WrapIntoLimits(q, JointVector::Zero(6)));
  EXPECT_NEAR(q[4], -kPi / 2, 1e-15);
  EXPECT_TRUE(arm.WithinLimits(q));
}

}  // namespace
}  // namespace tenon::kinematics
