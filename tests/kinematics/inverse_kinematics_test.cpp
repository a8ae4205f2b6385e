#include "tenon/core/error.hpp"
#include "tenon/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "kinematics/arm_samples.hpp"
#include "tenon/kinematics/builtin_arms.hpp"

namespace tenon::kinematics {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kPositionTolerance = 1e-6;     // mm
constexpr double kOrientationTolerance = 1e-9;  // rad

double PositionError(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }

double OrientationError(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// Largest joint difference with each difference taken modulo 2 pi.
double WrappedDistance(const JointVector& a, const JointVector& b) {
  double worst = 0.0;
  for (int i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2 * kPi)));
  }
  return worst;
}

// Every solution is finite, within the limits and reproduces the target.
// (Plain checks with one failure message: the round trips call this 10,000
// times and must stay fast under the sanitizers.)
void ExpectValidSolutions(const SerialArm& arm, const Pose& target, const IkResult& result, const std::string& what) {
  ASSERT_EQ(result.status, IkStatus::kSolved) << what << ": " << result.reason;
  ASSERT_FALSE(result.solutions.empty()) << what;
  EXPECT_LE(result.solutions.size(), 8u) << what;
  for (const JointVector& q : result.solutions) {
    ASSERT_TRUE(q.allFinite()) << what;
    const Pose reached = arm.WorldTTool(q);
    const double position = PositionError(reached, target);
    const double orientation = OrientationError(reached, target);
    if (!arm.WithinLimits(q) || !(position < kPositionTolerance) || !(orientation < kOrientationTolerance)) {
      ADD_FAILURE() << what << ": solution " << q.transpose() << " within limits " << arm.WithinLimits(q)
                    << ", " << position << " mm and " << orientation << " rad from the target";
    }
  }
}

// How far a joint vector is from the arm's singular configurations: |sin q5|
// (wrist), the elbow's distance from stretched, the wrist point's distance
// from the shoulder plane (mm), and the smallest singular value of the
// reach-scaled Jacobian relative to the largest.
double Conditioning(const SerialArm& arm, const JointVector& q) {
  Jacobian j = arm.ToolJacobian(q);
  j.bottomRows<3>() *= arm.Reach();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
  return svd.singularValues().minCoeff() / svd.singularValues().maxCoeff();
}

// FK(IK(x)) = x over 10,000 poses x = FK(q), q uniform within the limits:
// every solution valid, and q itself among them (up to 2 pi turns) unless q
// is within 1e-6 of a singularity (counted, and at most a few: such q are
// rare among uniform samples).
void RoundTrip(SerialArm arm, std::uint64_t seed) {
  arm.SetWorldTBase(bench::SampleWorldTBase());
  arm.SetFlangeTTool(bench::SampleFlangeTTool());
  const std::vector<JointVector> samples = bench::RandomJointSamples(arm, 10000, seed);
  int near_singular = 0;
  int eight = 0;
  std::size_t most = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const JointVector& q = samples[k];
    const Pose target = arm.WorldTTool(q);
    const IkResult result = SolveIk(arm, target);
    ExpectValidSolutions(arm, target, result, arm.Name() + " sample " + std::to_string(k));
    if (::testing::Test::HasFailure()) return;  // one broken pose is enough to read
    EXPECT_TRUE(result.closed_form);
    most = std::max(most, result.solutions.size());
    if (result.solutions.size() == 8) ++eight;
    bool found = false;
    for (const JointVector& s : result.solutions) found = found || WrappedDistance(s, q) < 1e-6;
    if (!found && Conditioning(arm, q) < 1e-6) {
      ++near_singular;  // q is one of a continuum there, or two branches merge
      continue;
    }
    EXPECT_TRUE(found) << arm.Name() << " sample " << k << ": the generating q " << q.transpose()
                       << " is not among the " << result.solutions.size() << " solutions";
    if (::testing::Test::HasFailure()) return;
  }
  std::printf("%s: 10000 poses, %d with all 8 solutions, %d missing q within 1e-6 of a singularity\n", arm.Name().c_str(),
              eight, near_singular);
  EXPECT_LT(near_singular, 10);
  EXPECT_EQ(most, 8u);
  EXPECT_GT(eight, 100) << "poses with all 8 solutions";
}

TEST(InverseKinematics, ReproducesEveryPoseWhenUr5eSamplesAreRandom) { RoundTrip(Ur5e(), 11); }

TEST(InverseKinematics, ReproducesEveryPoseWhenPuma560SamplesAreRandom) { RoundTrip(Puma560(), 12); }

// The closed forms hold for any arm of the two structures, not only the
// built-in numbers: other lengths, theta offsets, d2 and d3 on the UR type,
// d1 and d6 on the PUMA type (1,000 poses each, limits +-2 pi).
TEST(InverseKinematics, ReproducesEveryPoseWhenArmsOfBothStructuresHaveOtherParameters) {
  const double pi2 = kPi / 2;
  const double lim = 2 * kPi;
  const SerialArm ur_like({{0, pi2, 180.7, 0.3, -lim, lim},
                           {-612.7, 0, 25.0, -pi2, -lim, lim},
                           {-571.6, 0, -10.0, 0.2, -lim, lim},
                           {0, pi2, 174.2, -0.4, -lim, lim},
                           {0, -pi2, 119.9, 1.0, -lim, lim},
                           {0, 0, 116.6, -2.0, -lim, lim}},
                          bench::SampleWorldTBase(), bench::SampleFlangeTTool(), "ur-like");
  const SerialArm puma_like({{0, pi2, 670.0, 0.1, -lim, lim},
                             {450.0, 0, 30.0, pi2, -lim, lim},
                             {-35.0, -pi2, 120.0, -0.3, -lim, lim},
                             {0, pi2, 410.0, 0.5, -lim, lim},
                             {0, -pi2, 0, -0.2, -lim, lim},
                             {0, 0, 95.0, 1.5, -lim, lim}},
                            bench::SampleWorldTBase(), bench::SampleFlangeTTool(), "puma-like");
  ASSERT_EQ(ur_like.Structure(), ArmStructure::kThreeParallel);
  ASSERT_EQ(puma_like.Structure(), ArmStructure::kSphericalWrist);
  for (const SerialArm* arm : {&ur_like, &puma_like}) {
    int missed = 0;
    for (const JointVector& q : bench::RandomJointSamples(*arm, 1000, 41)) {
      const Pose target = arm->WorldTTool(q);
      const IkResult result = SolveIk(*arm, target);
      ExpectValidSolutions(*arm, target, result, arm->Name());
      if (::testing::Test::HasFailure()) return;
      bool found = false;
      for (const JointVector& s : result.solutions) found = found || WrappedDistance(s, q) < 1e-6;
      if (!found && !(Conditioning(*arm, q) < 1e-6)) ++missed;
    }
    EXPECT_EQ(missed, 0) << arm->Name();
  }
}

// Singular configurations: the pose is still solved, without NaN, and the
// Jacobian proves the configuration singular.
void ExpectSolvedAtSingularity(const SerialArm& arm, const JointVector& q, const std::string& what) {
  EXPECT_LT(Conditioning(arm, q), 1e-9) << what << " is not singular";
  const Pose target = arm.WorldTTool(q);
  const IkResult result = SolveIk(arm, target);
  ExpectValidSolutions(arm, target, result, what);
  IkOptions near_q;
  near_q.reference = q;
  const IkResult from_q = SolveIk(arm, target, near_q);
  ExpectValidSolutions(arm, target, from_q, what + " (reference q)");
  // With the reference at q, q itself (the free joint at its reference value) comes first.
  EXPECT_LT(WrappedDistance(from_q.solutions.front(), q), 1e-6) << what;
}

// Bisection on joint `joint` for a zero of f(q), starting from q over [lo, hi].
JointVector Bisect(JointVector q, int joint, double lo, double hi, const std::function<double(const JointVector&)>& f) {
  q[joint] = lo;
  const double f_lo = f(q);
  for (int it = 0; it < 200; ++it) {
    q[joint] = 0.5 * (lo + hi);
    if ((f(q) > 0) == (f_lo > 0)) lo = q[joint]; else hi = q[joint];
  }
  return q;
}

TEST(InverseKinematics, SolvesWithoutNanWhenUr5eIsSingular) {
  const SerialArm arm = Ur5e();
  const JointVector nominal = (JointVector(6) << 0.4, -1.2, 1.5, -0.9, 1.1, 0.6).finished();
  JointVector wrist = nominal;
  wrist[4] = 0.0;  // axes 2, 3, 4 and 6 parallel
  ExpectSolvedAtSingularity(arm, wrist, "ur5e wrist singularity");
  JointVector elbow = nominal;
  elbow[2] = 0.0;  // upper arm and forearm in line
  ExpectSolvedAtSingularity(arm, elbow, "ur5e elbow stretched");
  // Shoulder: the origin of frame 5 in the plane of axes 1 and 2.
  const auto radial = [&](const JointVector& q) {
    const Eigen::Vector3d p5 = arm.WorldTFrames(q)[5].translation();
    return std::cos(q[0]) * p5.x() + std::sin(q[0]) * p5.y();
  };
  const JointVector shoulder = Bisect(nominal, 1, -2.5, -1.2, radial);
  ASSERT_LT(std::abs(radial(shoulder)), 1e-9);
  ExpectSolvedAtSingularity(arm, shoulder, "ur5e shoulder singularity");
  JointVector all = shoulder;
  all[4] = 0.0;
  ExpectSolvedAtSingularity(arm, all, "ur5e shoulder and wrist singularity");
}

TEST(InverseKinematics, SolvesWithoutNanWhenPuma560IsSingular) {
  const SerialArm arm = Puma560();
  const JointVector nominal = (JointVector(6) << 0.3, 0.6, -0.5, 0.4, 0.8, -0.7).finished();
  JointVector wrist = nominal;
  wrist[3] = 0.0;
  wrist[4] = 0.0;  // axes 4 and 6 in line
  ExpectSolvedAtSingularity(arm, wrist, "puma560 wrist singularity");
  JointVector elbow = nominal;
  elbow[2] = -std::atan2(431.8, 20.3);  // the forearm (a3, d4) in line with the upper arm
  ExpectSolvedAtSingularity(arm, elbow, "puma560 elbow stretched");
  // Shoulder: the wrist centre in the plane of axes 1 and 2 (on the circle of
  // the shoulder offset about axis 1).
  const auto radial = [&](const JointVector& q) {
    const Eigen::Vector3d w = arm.WorldTFrames(q)[4].translation();
    return std::cos(q[0]) * w.x() + std::sin(q[0]) * w.y();
  };
  const JointVector shoulder = Bisect(nominal, 1, 0.6, 2.2, radial);
  ASSERT_LT(std::abs(radial(shoulder)), 1e-9);
  ExpectSolvedAtSingularity(arm, shoulder, "puma560 shoulder singularity");
}

TEST(InverseKinematics, ReportsUnreachableWhenPoseIsBeyondReach) {
  const SerialArm arm = Ur5e();
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(3000.0, 0.0, 0.0);
  const IkResult result = SolveIk(arm, far);
  EXPECT_EQ(result.status, IkStatus::kUnreachable);
  EXPECT_TRUE(result.solutions.empty());
  EXPECT_NE(result.reason.find("outside the workspace of arm 'ur5e'"), std::string::npos) << result.reason;
  // Inside the base column of the PUMA (within its shoulder offset of axis 1).
  Pose inside = Pose::Identity();
  inside.translation() = Eigen::Vector3d(10.0, 0.0, 400.0);
  EXPECT_EQ(SolveIk(Puma560(), inside).status, IkStatus::kUnreachable);
}

// The UR5e with its elbow stretched, the target moved outward along the arm
// by `delta` mm (orientation kept): just beyond the edge the acos argument is
// clamped and the branch checked; further out there is no solution.
TEST(InverseKinematics, ClampsOntoWorkspaceEdgeWhenTargetIsJustBeyondReach) {
  const SerialArm arm = Ur5e();
  const JointVector q = (JointVector(6) << 0.4, -0.7, 0.0, -0.9, 1.1, 0.6).finished();
  const std::vector<Pose> frames = arm.WorldTFrames(q);
  const Eigen::Vector3d outward = (frames[3].translation() - frames[1].translation()).normalized();
  for (const double delta : {1e-8, 1e-3}) {
    Pose target = arm.WorldTTool(q);
    target.translation() += delta * outward;
    const IkResult result = SolveIk(arm, target);
    if (delta < 1e-6) {
      ExpectValidSolutions(arm, target, result, "1e-8 mm beyond the edge");
    } else {
      EXPECT_EQ(result.status, IkStatus::kUnreachable) << IkStatusName(result.status);
    }
  }
}

TEST(InverseKinematics, KeepsSameSolutionsWhenEverySolutionIsChecked) {
  for (const SerialArm& arm : {Ur5e(), Puma560()}) {
    IkOptions checked;
    checked.check_every_solution = true;
    for (const JointVector& q : bench::RandomJointSamples(arm, 1000, 31)) {
      const Pose target = arm.WorldTTool(q);
      const IkResult fast = SolveIk(arm, target);
      const IkResult slow = SolveIk(arm, target, checked);
      ASSERT_EQ(fast.solutions.size(), slow.solutions.size()) << arm.Name();
      for (std::size_t i = 0; i < fast.solutions.size(); ++i) EXPECT_EQ(fast.solutions[i], slow.solutions[i]);
    }
  }
}

TEST(InverseKinematics, RejectsBranchesEarlyByLimitsWithoutChangingTheAnswer) {
  // Branches are dropped by the limits as soon as one joint is known (not
  // finished, only counted) unless every solution is checked by forward
  // kinematics: both must give the same solutions, the same count ignoring
  // the limits and the same status, also where the limits cut most branches
  // (the UR5e with every joint kept to +-100 deg, whose full-turn limits
  // never reject; the PUMA's own limits and narrower ones).
  auto narrowed = [](const SerialArm& arm, double half_range) {
    std::vector<DhRow> rows = arm.Rows();
    for (DhRow& row : rows) {
      row.lower = std::max(row.lower, -half_range);
      row.upper = std::min(row.upper, half_range);
    }
    return SerialArm(rows, arm.WorldTBase(), arm.FlangeTTool(), arm.Name() + " narrowed");
  };
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  int outside = 0;
  int cut = 0;
  for (const auto& [arm, narrow] : {std::pair{Ur5e(), narrowed(Ur5e(), 100 * kDeg)},
                                    std::pair{Puma560(), Puma560()},
                                    std::pair{Puma560(), narrowed(Puma560(), 60 * kDeg)}}) {
    IkOptions checked;
    checked.check_every_solution = true;
    for (const JointVector& q : bench::RandomJointSamples(arm, 1000, 37)) {
      const Pose target = arm.WorldTTool(q);
      const IkResult fast = SolveIk(narrow, target);
      const IkResult slow = SolveIk(narrow, target, checked);
      ASSERT_EQ(fast.status, slow.status) << narrow.Name();
      ASSERT_EQ(fast.solutions_ignoring_limits, slow.solutions_ignoring_limits) << narrow.Name();
      ASSERT_EQ(fast.solutions.size(), slow.solutions.size()) << narrow.Name();
      for (std::size_t i = 0; i < fast.solutions.size(); ++i) EXPECT_EQ(fast.solutions[i], slow.solutions[i]);
      ClosedFormSolutions fixed;
      ASSERT_TRUE(SolveIkClosedForm(narrow, target, {}, fixed));
      EXPECT_EQ(fixed.solutions_ignoring_limits, slow.solutions_ignoring_limits);
      outside += fast.status == IkStatus::kOutsideLimits ? 1 : 0;
      cut += fast.solutions_ignoring_limits > static_cast<int>(fast.solutions.size()) ? 1 : 0;
    }
  }
  // The limits did cut: some poses have no solution within them, many lose some.
  EXPECT_GT(outside, 0);
  EXPECT_GT(cut, 1000);
}

TEST(InverseKinematics, ReportsOutsideLimitsWhenOnlyBranchesBeyondLimitsReach) {
  std::vector<DhRow> rows = Puma560().Rows();
  const JointVector q = (JointVector(6) << 1.0, 0.6, -0.5, 0.4, 0.8, -0.7).finished();
  const Pose target = Puma560().WorldTTool(q);
  // Joint 1 kept to [-0.2, 0.2]: neither shoulder branch fits (1.0, and
  // 1.0 + pi - 2 asin(D / r) with the shoulder offset D = 150 mm).
  rows[0].lower = -0.2;
  rows[0].upper = 0.2;
  const SerialArm narrow(rows);
  const IkResult result = SolveIk(narrow, target);
  EXPECT_EQ(result.status, IkStatus::kOutsideLimits) << IkStatusName(result.status);
  EXPECT_GT(result.solutions_ignoring_limits, 0);
  EXPECT_NE(result.reason.find("none within the joint limits"), std::string::npos);
}

TEST(InverseKinematics, ChoosesTurnsNearReferenceWhenLimitsAdmitTwo) {
  const SerialArm arm = Ur5e();
  const JointVector q = (JointVector(6) << 4.0, -1.2, 1.5, -5.0, 1.1, 6.0).finished();
  IkOptions options;
  options.reference = q;
  const IkResult result = SolveIk(arm, arm.WorldTTool(q), options);
  ASSERT_EQ(result.status, IkStatus::kSolved);
  EXPECT_LT((result.solutions.front() - q).cwiseAbs().maxCoeff(), 1e-9);  // not only modulo 2 pi
}

TEST(InverseKinematics, AgreesWithNumericalSolverWhenBothApply) {
  const SerialArm arm = Puma560();
  std::mt19937_64 random(5);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = bench::RandomJoints(arm, random);
    const Pose target = arm.WorldTTool(q);
    const IkResult closed = SolveIk(arm, target);
    IkOptions numerical;
    numerical.force_numerical = true;
    numerical.reference = q + JointVector::Constant(6, 0.05);
    const IkResult dls = SolveIk(arm, target, numerical);
    ASSERT_EQ(dls.status, IkStatus::kSolved) << dls.reason;
    EXPECT_FALSE(dls.closed_form);
    bool among = false;
    for (const JointVector& s : closed.solutions) among = among || WrappedDistance(s, dls.solutions.front()) < 1e-6;
    EXPECT_TRUE(among) << "trial " << trial;
  }
}

TEST(InverseKinematics, UsesNumericalSolverWhenArmHasNoClosedForm) {
  std::vector<DhRow> rows = Ur5e().Rows();
  rows[3].a = 5.0;
  const SerialArm arm(rows);
  const JointVector q = (JointVector(6) << 0.4, -1.2, 1.5, -0.9, 1.1, 0.6).finished();
  IkOptions options;
  options.reference = q + JointVector::Constant(6, 0.1);
  const IkResult result = SolveIk(arm, arm.WorldTTool(q), options);
  EXPECT_FALSE(result.closed_form);
  ExpectValidSolutions(arm, arm.WorldTTool(q), result, "general arm");
}

TEST(InverseKinematics, ThrowsWhenReferenceHasWrongSizeOrTargetIsNotRigid) {
  IkOptions options;
  options.reference = JointVector::Zero(4);
  try {
    SolveIk(Ur5e(), Pose::Identity(), options);
    ADD_FAILURE() << "no exception";
  } catch (const tenon::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("must have 6 finite values, found 4"), std::string::npos) << e.what();
  }
  Pose bad = Pose::Identity();
  bad.matrix()(0, 0) = std::nan("");
  EXPECT_THROW(SolveIk(Ur5e(), bad), tenon::InvalidArgument);
}

}  // namespace
}  // namespace tenon::kinematics

namespace tenon::kinematics {
namespace {

// The fixed-storage closed form is SolveIk's: the same solutions, in the
// same order, on 2,000 random poses of each arm, with and without a
// reference; and it declines an arm without a closed form.
TEST(InverseKinematics, FixedStorageGivesSolveIksSolutions) {
  for (SerialArm arm : {Ur5e(), Puma560()}) {
    arm.SetWorldTBase(bench::SampleWorldTBase());
    const std::vector<JointVector> samples = bench::RandomJointSamples(arm, 2000, 51);
    const std::vector<JointVector> references = bench::RandomJointSamples(arm, 2000, 52);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      IkOptions options;
      if (k % 2 == 1) options.reference = references[k];
      const Pose target = arm.WorldTTool(samples[k]);
      const IkResult result = SolveIk(arm, target, options);
      ClosedFormSolutions fixed;
      ASSERT_TRUE(SolveIkClosedForm(arm, target, options, fixed));
      EXPECT_EQ(fixed.status, result.status);
      EXPECT_EQ(fixed.solutions_ignoring_limits, result.solutions_ignoring_limits);
      ASSERT_EQ(static_cast<std::size_t>(fixed.count), result.solutions.size()) << arm.Name() << " sample " << k;
      for (int i = 0; i < fixed.count; ++i)
        for (int j = 0; j < 6; ++j)
          EXPECT_EQ(fixed.q[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], result.solutions[static_cast<std::size_t>(i)][j]);
      if (::testing::Test::HasFailure()) return;
    }
  }
  std::vector<DhRow> rows = Ur5e().Rows();
  rows[1].alpha = 0.3;  // no longer three parallel axes
  const SerialArm general(rows);
  ASSERT_EQ(general.Structure(), ArmStructure::kGeneral);
  ClosedFormSolutions untouched;
  untouched.count = 5;
  EXPECT_FALSE(SolveIkClosedForm(general, general.WorldTTool(JointVector::Zero(6)), {}, untouched));
  EXPECT_EQ(untouched.count, 5);
}

}  // namespace
}  // namespace tenon::kinematics
