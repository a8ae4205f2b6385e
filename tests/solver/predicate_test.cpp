// Each predicate, solved from a random start, checked against its meaning in
// the workspace-format table using the kinematics geometry functions (an
// independent implementation of the same predicates).

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "tenon/solver/solve.hpp"

namespace tenon::solver {
namespace {

using kinematics::Axis;
using kinematics::DistanceToLine;
using kinematics::Plane;
using kinematics::Pose;
using kinematics::SignedDistance;
using kinematics::Transform;
using Eigen::Vector3d;

Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vector3d(n(rng), n(rng), n(rng)).normalized();
}
Vector3d RandomPoint(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vector3d(u(rng), u(rng), u(rng));
}
Pose RandomPose(std::mt19937_64& rng) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(2.0, RandomUnit(rng)).toRotationMatrix();
  p.translation() = 2.0 * RandomPoint(rng);
  return p;
}

class PredicateTest : public ::testing::TestWithParam<Predicate> {};

TEST_P(PredicateTest, SolvedPosesSatisfyThePredicateMeaning) {
  const Predicate kind = GetParam();
  std::mt19937_64 rng(100 + static_cast<int>(kind));
  for (int trial = 0; trial < 5; ++trial) {
    Problem p;
    const int base = p.AddBody("base", RandomPose(rng), true);
    const int part = p.AddBody("part", RandomPose(rng));
    const int other = p.AddBody("other", RandomPose(rng));
    const Axis axis_part{RandomPoint(rng), RandomUnit(rng)};
    const Axis axis_base{RandomPoint(rng), RandomUnit(rng)};
    const Vector3d point_part = RandomPoint(rng);
    const Vector3d point_other = RandomPoint(rng);
    const Vector3d point_base = RandomPoint(rng);
    const Plane plane_part{axis_part.point, axis_part.direction};
    const Plane plane_base{axis_base.point, axis_base.direction};
    Relation r;
    r.kind = kind;
    r.label = std::string(kinematics::ToString(kind)) + " trial " + std::to_string(trial);
    switch (kind) {
      case Predicate::kOpposed:
      case Predicate::kAligned:
      case Predicate::kParallel:
      case Predicate::kPerpendicular:
        r.arguments = {Entity::MakeAxis(part, axis_part), Entity::MakeAxis(base, axis_base)};
        break;
      case Predicate::kCoincident:
        r.arguments = {Entity::MakePoint(part, point_part), Entity::MakePoint(base, point_base)};
        break;
      case Predicate::kDistance:
        r.arguments = {Entity::MakePoint(part, point_part), Entity::MakePoint(base, point_base)};
        r.value = 0.75;
        break;
      case Predicate::kColinear:
        r.arguments = {Entity::MakePoint(part, point_part), Entity::MakePoint(other, point_other),
                       Entity::MakeAxis(base, axis_base)};
        break;
      case Predicate::kOnLine:
        r.arguments = {Entity::MakePoint(part, point_part), Entity::MakeAxis(base, axis_base)};
        break;
      case Predicate::kOnPlane:
        r.arguments = {trial % 2 == 0 ? Entity::MakePoint(part, point_part) : Entity::MakeAxis(part, axis_part),
                       Entity::MakePlane(base, plane_base)};
        r.offset = 0.3;
        break;
      case Predicate::kCoplanar:
      case Predicate::kAgainst:
        r.arguments = {Entity::MakePlane(part, plane_part), Entity::MakePlane(base, plane_base)};
        r.offset = -0.2;
        break;
      case Predicate::kEngaged:
        r.arguments = {Entity::MakeThread(part, axis_part, 0.5), Entity::MakeThread(base, axis_base, 0.5)};
        break;
    }
    p.AddRelation(r);
    const Summary s = Solve(p);
    ASSERT_EQ(s.status, SolveStatus::kSolved) << r.label << ": " << s.message;
    const Pose& world_T_part = s.bodies[static_cast<std::size_t>(part)].world_T_body;
    const Pose& world_T_base = s.bodies[static_cast<std::size_t>(base)].world_T_body;
    const Pose& world_T_other = s.bodies[static_cast<std::size_t>(other)].world_T_body;
    EXPECT_TRUE(world_T_base.isApprox(p.bodies()[static_cast<std::size_t>(base)].world_T_body)) << "fixed body moved";
    const Axis a = Transform(world_T_part, axis_part);
    const Axis b = Transform(world_T_base, axis_base);
    const Plane pb = Transform(world_T_base, plane_base);
    const Vector3d pp = world_T_part * point_part;
    const Vector3d pbase = world_T_base * point_base;
    constexpr double kTol = 1e-5;
    switch (kind) {
      case Predicate::kOpposed:
      case Predicate::kEngaged:
        EXPECT_NEAR(a.direction.dot(b.direction), -1.0, kTol) << r.label;
        EXPECT_NEAR(DistanceToLine(a.point, b), 0.0, kTol) << r.label;
        if (kind == Predicate::kEngaged) {
          // Bands [a.point - 0.5 a.dir, a.point] and [b.point - 0.5 b.dir, b.point] overlap along b.
          const double a0 = (a.point - b.point).dot(b.direction);
          const double a1 = a0 + 0.5;  // a's band runs back along -a.dir = +b.dir
          EXPECT_LE(std::max(a0, -0.5), std::min(a1, 0.0) + kTol) << r.label;
        }
        break;
      case Predicate::kAligned:
        EXPECT_NEAR(a.direction.dot(b.direction), 1.0, kTol) << r.label;
        EXPECT_NEAR(DistanceToLine(a.point, b), 0.0, kTol) << r.label;
        break;
      case Predicate::kParallel:
        EXPECT_NEAR(std::abs(a.direction.dot(b.direction)), 1.0, kTol) << r.label;
        break;
      case Predicate::kPerpendicular:
        EXPECT_NEAR(a.direction.dot(b.direction), 0.0, kTol) << r.label;
        break;
      case Predicate::kCoincident:
        EXPECT_NEAR((pp - pbase).norm(), 0.0, kTol) << r.label;
        break;
      case Predicate::kDistance:
        EXPECT_NEAR((pp - pbase).norm(), 0.75, kTol) << r.label;
        break;
      case Predicate::kColinear:
        EXPECT_NEAR(DistanceToLine(pp, b), 0.0, kTol) << r.label;
        EXPECT_NEAR(DistanceToLine(world_T_other * point_other, b), 0.0, kTol) << r.label;
        break;
      case Predicate::kOnLine:
        EXPECT_NEAR(DistanceToLine(pp, b), 0.0, kTol) << r.label;
        break;
      case Predicate::kOnPlane:
        if (trial % 2 == 0) {
          EXPECT_NEAR(SignedDistance(pp, pb), 0.3, kTol) << r.label;
        } else {
          EXPECT_NEAR(SignedDistance(a.point, pb), 0.3, kTol) << r.label;
          EXPECT_NEAR(a.direction.dot(pb.normal), 0.0, kTol) << r.label;
        }
        break;
      case Predicate::kCoplanar:
      case Predicate::kAgainst:
        EXPECT_NEAR(a.direction.dot(pb.normal), kind == Predicate::kCoplanar ? 1.0 : -1.0, kTol) << r.label;
        EXPECT_NEAR(SignedDistance(a.point, pb), -0.2, kTol) << r.label;
        break;
    }
    EXPECT_TRUE(s.relations[0].satisfied);
  }
}

INSTANTIATE_TEST_SUITE_P(AllPredicates, PredicateTest,
                         ::testing::Values(Predicate::kOpposed, Predicate::kAligned, Predicate::kParallel,
                                           Predicate::kPerpendicular, Predicate::kCoincident,
                                           Predicate::kColinear, Predicate::kOnLine, Predicate::kOnPlane,
                                           Predicate::kCoplanar, Predicate::kAgainst, Predicate::kEngaged,
                                           Predicate::kDistance),
                         [](const ::testing::TestParamInfo<Predicate>& param_info) {
                           std::string name(kinematics::ToString(param_info.param));
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace tenon::solver
