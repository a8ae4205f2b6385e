// Every relation residual against finite differences (ceres::GradientChecker)
// on the pose manifold, at random and at degenerate configurations.

#include <random>
#include <vector>

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "../../solver/src/relation_cost.hpp"

namespace tenon::solver::internal {
namespace {

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Eigen::Vector3d RandomPoint(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

PoseParameters RandomPose(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector4d q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  const Eigen::Vector3d t = RandomPoint(rng);
  return {q[0], q[1], q[2], q[3], t[0], t[1], t[2]};
}

Entity RandomEntity(EntityKind kind, int body, std::mt19937_64& rng) {
  Entity e;
  e.kind = kind;
  e.body = body;
  e.point = RandomPoint(rng);
  e.direction = RandomUnit(rng);
  e.width = kind == EntityKind::kThread ? 1.5 : 0.0;
  return e;
}

struct Case {
  Predicate kind;
  EntityKind a;
  EntityKind b;
};

const std::vector<Case>& AllCases() {
  static const std::vector<Case> cases = {
      {Predicate::kOpposed, EntityKind::kAxis, EntityKind::kAxis},
      {Predicate::kAligned, EntityKind::kAxis, EntityKind::kAxis},
      {Predicate::kParallel, EntityKind::kAxis, EntityKind::kAxis},
      {Predicate::kPerpendicular, EntityKind::kAxis, EntityKind::kAxis},
      {Predicate::kCoincident, EntityKind::kPoint, EntityKind::kPoint},
      {Predicate::kOnLine, EntityKind::kPoint, EntityKind::kAxis},
      {Predicate::kOnPlane, EntityKind::kPoint, EntityKind::kPlane},
      {Predicate::kOnPlane, EntityKind::kAxis, EntityKind::kPlane},
      {Predicate::kCoplanar, EntityKind::kPlane, EntityKind::kPlane},
      {Predicate::kAgainst, EntityKind::kPlane, EntityKind::kPlane},
      {Predicate::kEngaged, EntityKind::kThread, EntityKind::kThread},
      {Predicate::kDistance, EntityKind::kPoint, EntityKind::kPoint},
  };
  return cases;
}

// Checks the autodiff Jacobian of `piece` at poses xa, xb against central
// differences, both in the tangent space of the pose manifold.
void ExpectGradientMatches(const Piece& piece, PoseParameters xa, PoseParameters xb, const std::string& what) {
  std::unique_ptr<ceres::CostFunction> cost(NewPieceCost(piece));
  std::unique_ptr<ceres::Manifold> manifold(NewPoseManifold());
  const std::vector<const ceres::Manifold*> manifolds = {manifold.get(), manifold.get()};
  // GradientChecker differentiates by Ridders' method from a relative step
  // of 1e-2, which straddles the kinks of the engaged hinge; start smaller.
  ceres::NumericDiffOptions numeric_options;
  numeric_options.ridders_relative_initial_step_size = 1e-5;
  ceres::GradientChecker checker(cost.get(), &manifolds, numeric_options);
  ceres::GradientChecker::ProbeResults results;
  const double* params[2] = {xa.data(), xb.data()};
  // Probe's own verdict is a purely relative test, which fails on entries
  // that are exactly zero (rounding noise on both sides). Compare the tangent
  // Jacobians it computed with a mixed absolute/relative tolerance instead.
  checker.Probe(params, 1e-6, &results);
  ASSERT_EQ(results.residuals.size(), NumResiduals(piece)) << what;
  EXPECT_TRUE(results.residuals.allFinite()) << what;
  ASSERT_EQ(results.local_jacobians.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const Eigen::MatrixXd& user = results.local_jacobians[k];
    const Eigen::MatrixXd& numeric = results.local_numeric_jacobians[k];
    ASSERT_EQ(user.cols(), kTangentSize);
    const double scale = std::max(1.0, numeric.cwiseAbs().maxCoeff());
    EXPECT_LE((user - numeric).cwiseAbs().maxCoeff(), 1e-6 * scale)
        << what << " block " << k << " residuals " << results.residuals.transpose() << "\nuser\n" << user << "\nnumeric\n" << numeric;
  }
}

TEST(RelationCost, GradientMatchesFiniteDifferencesAtRandomPoses) {
  std::mt19937_64 rng(7);
  for (const Case& c : AllCases()) {
    for (int trial = 0; trial < 20; ++trial) {
      Piece piece;
      piece.kind = c.kind;
      piece.a = RandomEntity(c.a, 0, rng);
      piece.b = RandomEntity(c.b, 1, rng);
      piece.offset = 0.3;
      piece.value = 0.7;
      piece.inv_length = 0.5;
      ExpectGradientMatches(piece, RandomPose(rng), RandomPose(rng),
                            std::string(kinematics::ToString(c.kind)) + " trial " + std::to_string(trial));
    }
  }
}

// At a solution: both bodies at the identity and the entities placed so that
// each predicate holds exactly (directions opposed or equal, points equal).
TEST(RelationCost, GradientMatchesFiniteDifferencesAtSatisfiedConfigurations) {
  std::mt19937_64 rng(11);
  const PoseParameters identity = {0, 0, 0, 1, 0, 0, 0};
  for (const Case& c : AllCases()) {
    for (int trial = 0; trial < 10; ++trial) {
      Piece piece;
      piece.kind = c.kind;
      piece.a = RandomEntity(c.a, 0, rng);
      piece.b = RandomEntity(c.b, 1, rng);
      piece.b.point = piece.a.point;  // coincident points, lines and planes
      switch (c.kind) {
        case Predicate::kOpposed:
        case Predicate::kAgainst:
        case Predicate::kEngaged:
          piece.b.direction = -piece.a.direction;
          break;
        case Predicate::kPerpendicular:
          piece.b.direction = piece.a.direction.unitOrthogonal();
          break;
        case Predicate::kOnPlane:
          piece.b.direction = piece.a.direction.unitOrthogonal();
          break;
        default:
          piece.b.direction = piece.a.direction;
      }
      if (c.kind == Predicate::kEngaged) piece.b.point += 0.5 * piece.b.direction;  // bands overlap by 1
      std::unique_ptr<ceres::CostFunction> cost(NewPieceCost(piece));
      std::vector<double> r(static_cast<std::size_t>(NumResiduals(piece)));
      const double* params[2] = {identity.data(), identity.data()};
      ASSERT_TRUE(cost->Evaluate(params, r.data(), nullptr));
      for (double v : r) EXPECT_NEAR(v, 0.0, 1e-12) << kinematics::ToString(c.kind);
      ExpectGradientMatches(piece, identity, identity, std::string(kinematics::ToString(c.kind)) + " satisfied");
    }
  }
}

// A parallel piece given one direction (the conflict evidence searches the
// branches of parallel relations one at a time) holds on that branch only,
// and its Jacobian is right on both.
TEST(RelationCost, ParallelWithADirectionSignHoldsOnItsBranchOnly) {
  std::mt19937_64 rng(13);
  const PoseParameters identity = {0, 0, 0, 1, 0, 0, 0};
  for (int trial = 0; trial < 10; ++trial) {
    Piece piece;
    piece.kind = Predicate::kParallel;
    piece.a = RandomEntity(EntityKind::kAxis, 0, rng);
    piece.b = RandomEntity(EntityKind::kAxis, 1, rng);
    for (int sign : {1, -1}) {
      for (int same : {1, -1}) {
        piece.direction_sign = sign;
        piece.b.direction = same * piece.a.direction;
        std::unique_ptr<ceres::CostFunction> cost(NewPieceCost(piece));
        Eigen::Vector3d r;
        const double* params[2] = {identity.data(), identity.data()};
        ASSERT_TRUE(cost->Evaluate(params, r.data(), nullptr));
        if (sign == same) {
          EXPECT_NEAR(r.norm(), 0.0, 1e-12);
        } else {
          EXPECT_NEAR(r.norm(), 2.0, 1e-12);  // |a - (-a)|
        }
        ExpectGradientMatches(piece, RandomPose(rng), RandomPose(rng), "parallel with sign " + std::to_string(sign));
      }
    }
  }
}

TEST(RelationCost, EngagedIsZeroWhileBandsOverlapAndGrowsWithTheGap) {
  const PoseParameters identity = {0, 0, 0, 1, 0, 0, 0};
  Piece piece;
  piece.kind = Predicate::kEngaged;
  piece.a = Entity::MakeThread(0, {Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ()}, 1.0);  // band z in [0, 1]
  piece.b = Entity::MakeThread(1, {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}, 2.0);   // band z in [-2, 0] + shift
  auto hinge = [&](double shift) {
    PoseParameters xb = identity;
    xb[6] = shift;
    std::unique_ptr<ceres::CostFunction> cost(NewPieceCost(piece));
    std::vector<double> r(7);
    const double* params[2] = {identity.data(), xb.data()};
    EXPECT_TRUE(cost->Evaluate(params, r.data(), nullptr));
    return r[6];
  };
  EXPECT_DOUBLE_EQ(hinge(0.5), 0.0);  // b's band [-1.5, 0.5] overlaps [0, 1]
  EXPECT_DOUBLE_EQ(hinge(2.5), 0.0);  // [0.5, 2.5]
  EXPECT_NEAR(hinge(-0.5), 0.5, 1e-12);  // [-2.5, -0.5]: gap 0.5
  EXPECT_NEAR(hinge(4.0), 1.0, 1e-12);   // [2, 4]: gap 1
}

TEST(RelationCost, DistanceStaysFiniteWhenPointsMeet) {
  std::mt19937_64 rng(3);
  Piece piece;
  piece.kind = Predicate::kDistance;
  piece.a = Entity::MakePoint(0, Eigen::Vector3d(1, 0, 0));
  piece.b = Entity::MakePoint(1, Eigen::Vector3d(1, 0, 0));
  piece.value = 0.0;
  const PoseParameters identity = {0, 0, 0, 1, 0, 0, 0};
  ExpectGradientMatches(piece, identity, identity, "distance at coincident points");
}

TEST(PoseManifold, PlusKeepsTheQuaternionUnit) {
  std::mt19937_64 rng(5);
  std::unique_ptr<ceres::Manifold> manifold(NewPoseManifold());
  ASSERT_EQ(manifold->AmbientSize(), kPoseSize);
  ASSERT_EQ(manifold->TangentSize(), kTangentSize);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const PoseParameters x = RandomPose(rng);
    double delta[6];
    for (double& d : delta) d = 3.0 * n(rng);
    PoseParameters y{};
    ASSERT_TRUE(manifold->Plus(x.data(), delta, y.data()));
    EXPECT_NEAR(Eigen::Vector4d(y[0], y[1], y[2], y[3]).norm(), 1.0, 1e-12);
    // Translation part is Euclidean.
    EXPECT_NEAR(y[4], x[4] + delta[3], 1e-12);
    // Minus inverts Plus for small steps.
    for (double& d : delta) d *= 0.01;
    ASSERT_TRUE(manifold->Plus(x.data(), delta, y.data()));
    double back[6];
    ASSERT_TRUE(manifold->Minus(y.data(), x.data(), back));
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(back[i], delta[i], 1e-9);
  }
}

TEST(PoseParameters, RoundTripThroughPose) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const PoseParameters x = RandomPose(rng);
    const PoseParameters y = ToParameters(FromParameters(x.data()));
    const double sign = (x[3] * y[3] + x[0] * y[0] + x[1] * y[1] + x[2] * y[2]) < 0 ? -1.0 : 1.0;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(sign * y[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)], 1e-12);
    for (int i = 4; i < 7; ++i) EXPECT_NEAR(y[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)], 1e-12);
  }
}

}  // namespace
}  // namespace tenon::solver::internal
