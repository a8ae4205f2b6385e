// The grasp's fingers, checked on the solid model with FCL, independently
// of the optimiser and of commands' own separating-axis test.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <fcl/fcl.h>

#include "commands/peg_with_post.hpp"
#include "commands_test_support.hpp"
#include "tenon/commands/clearance.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::commands {
namespace {

std::string Peg(const std::string& grasp) { return bench::PegWithPost(grasp); }

Refinement RefinePeg(const Workspace& ws, planner::PlanResult& plan) {
  plan = PlanIt(ws);
  return RefineWith(ws, plan, true);  // the check under test
}

using Model = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Model> FclSolid(const geometry::PartGeometry& part) {
  auto m = std::make_shared<Model>();
  m->beginModel();
  for (const geometry::TriangleMesh& mesh : part.solids())
    for (const auto& t : mesh.triangles)
      m->addTriangle(mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                     mesh.vertices[static_cast<std::size_t>(t[2])]);
  m->endModel();
  return m;
}

/// Whether FCL finds the box meeting `object` at `pose` (the box shrunk by a
/// hair, so that a finger resting flush is not a hit, as in the optimiser).
bool FclHits(const Box& box, const geometry::PartGeometry& part, const kinematics::Pose& pose) {
  auto shape = std::make_shared<fcl::Boxd>(2 * box.half * (1 - 1e-3));
  fcl::CollisionObjectd a(shape, box.world_T_box.linear(), box.world_T_box.translation());
  fcl::CollisionObjectd b(FclSolid(part), pose.linear(), pose.translation());
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

TEST(FingerClearance, TheChosenGraspIsClearOfTheOtherPartsAtTheFinalPoseByFcl) {
  const Workspace ws = ParseWorkspace(Peg("true"), "peg.yaml", ".");
  planner::PlanResult plan;
  const Refinement r = RefinePeg(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  const Step& s = r.steps.at(0);
  ASSERT_TRUE(s.commands.front().grasp);
  const Grasp& g = *s.commands.front().grasp;
  // Only allowed features: never the mating tip.
  for (const auto& f : g.features) EXPECT_EQ(f.feature, "peg.collar");
  ASSERT_EQ(g.fingers.size(), 2u);
  const Solids solids(ws);
  for (const char* other : {"plate", "post"}) {
    const int o = ws.ObjectIndex(other);
    for (const Box& f : g.fingers) EXPECT_FALSE(FclHits(f, solids.part(o), ws.objects[static_cast<std::size_t>(o)].world_T_object)) << other;
  }
  // The post stands beside the hole: some turns of the grasp would put a
  // finger into it, and the optimiser did not.
  EXPECT_GT(g.evaluations, 0);
  EXPECT_GT(g.quality, 0);
}

TEST(FingerClearance, FclSeesAFingerPushedIntoThePlate) {
  // The independent check can fail: the same finger moved down into the plate.
  const Workspace ws = ParseWorkspace(Peg("true"), "peg.yaml", ".");
  planner::PlanResult plan;
  const Refinement r = RefinePeg(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  Box f = r.steps.at(0).commands.front().grasp->fingers.at(0);
  const int plate = ws.ObjectIndex("plate");
  f.world_T_box.translation().z() = 10;  // straddling the plate's top face
  const Solids solids(ws);
  EXPECT_TRUE(FclHits(f, solids.part(plate), ws.objects[static_cast<std::size_t>(plate)].world_T_object));
  EXPECT_LT(solids.Clearance(f, plate, ws.objects[static_cast<std::size_t>(plate)].world_T_object), 0);
}

TEST(FingerClearance, AForbiddenCollarLeavesNoGraspAndEveryCandidateSaysWhy) {
  // The peg's body is its collar: with the collar forbidden, the body's side
  // touches it too, and the tip is the mating feature.
  const Workspace ws = ParseWorkspace(Peg("false"), "peg.yaml", ".");
  planner::PlanResult plan;
  const Refinement r = RefinePeg(ws, plan);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failed_what, "grasp");
  EXPECT_NE(r.reason.find("peg.collar: marked grasp: false"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("peg.tip: a mating feature"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("peg.body: a finger touches peg.collar"), std::string::npos) << r.reason;
}

TEST(FingerClearance, SeparatingAxesAgreeWithFclOnBoxesAroundThePlate) {
  const Workspace ws = ParseWorkspace(Peg("true"), "peg.yaml", ".");
  const Solids solids(ws);
  const int plate = ws.ObjectIndex("plate");
  const kinematics::Pose& pose = ws.objects[static_cast<std::size_t>(plate)].world_T_object;
  int hits = 0, misses = 0;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 7; ++j) {
      Box b;
      b.half = Eigen::Vector3d(2, 3, 1);
      b.world_T_box.linear() = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
      b.world_T_box.translation() = Eigen::Vector3d(-30 + 7.5 * i, 3 * j - 9, 2.5 * j - 2);
      bool fcl_hit = FclHits(b, solids.part(plate), pose);
      // FCL meets surfaces only: a box wholly inside the plate (its corners
      // in the plate's box, [-25, 25] x [-25, 25] x [0, 10]) is a hit too.
      bool inside = true;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner = b.world_T_box * Eigen::Vector3d((k & 1 ? 1 : -1) * b.half.x(), (k & 2 ? 1 : -1) * b.half.y(), (k & 4 ? 1 : -1) * b.half.z());
        inside = inside && std::abs(corner.x()) < 25 && std::abs(corner.y()) < 25 && corner.z() > 0 && corner.z() < 10;
      }
      fcl_hit = fcl_hit || inside;
      const double c = solids.Clearance(b, plate, pose);
      if (std::abs(c) > 1e-2) {
        EXPECT_EQ(fcl_hit, c < 0) << i << " " << j << " clearance " << c;
      }
      (fcl_hit ? hits : misses)++;
    }
  EXPECT_GT(hits, 5);
  EXPECT_GT(misses, 5);
}

// Solids::ClearanceBound against Clearance: boxes of many sizes and turns
// placed anywhere inside balls about the plate (near it, into it and well
// clear of it), each box's clearance no less than the smaller of `enough`
// and the ball's bound; and the `below` and inverse-pose variants the
// grasp calls give the same result below `below`.
TEST(FingerClearance, ABallsBoundHoldsForEveryBoxInIt) {
  const Workspace ws = ParseWorkspace(Peg("true"), "peg.yaml", ".");
  const Solids solids(ws);
  const int plate = ws.ObjectIndex("plate");
  kinematics::Pose pose = ws.objects[static_cast<std::size_t>(plate)].world_T_object;
  pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix() * pose.linear();
  const kinematics::Pose inverse = pose.inverse(Eigen::Isometry);
  std::mt19937_64 rng(5);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) / 9007199254740992.0; };
  int bounded = 0, tight = 0;
  for (int ball = 0; ball < 300; ++ball) {
    const Eigen::Vector3d centre(uniform(-45, 45), uniform(-45, 45), uniform(-25, 35));
    const double radius = uniform(3, 12), enough = uniform(0.5, 6);
    const double bound = solids.ClearanceBound(centre, radius, plate, pose);
    bounded += std::isfinite(bound);
    for (int b = 0; b < 4; ++b) {
      Box box;
      box.half = Eigen::Vector3d(uniform(0.1, 1), uniform(0.1, 1.5), uniform(0.1, 1));
      box.world_T_box.linear() =
          Eigen::AngleAxisd(uniform(0, 3.14), Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), 1).normalized()).toRotationMatrix();
      // The box's bounding sphere inside the ball.
      const double room = std::max(0.0, radius - box.half.norm());
      const Eigen::Vector3d dir = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized();
      box.world_T_box.translation() = centre + dir * room * uniform(0.9, 1);
      const double c = solids.Clearance(box, plate, pose, enough);
      EXPECT_GE(c, std::min(enough, bound)) << "ball " << ball << " box " << b;
      if (std::isfinite(bound) && bound < enough && c < enough) ++tight;  // the bound is the one compared
      // Below `below`, the same; at or above it, at or above it.
      for (const double below : {c, c + 0.25, c - 1e-6, -0.1}) {
        const double d = solids.Clearance(box, plate, pose, inverse, enough, below);
        if (c < below) {
          EXPECT_EQ(d, c) << "ball " << ball << " box " << b << " below " << below;
        } else {
          EXPECT_GE(d, below) << "ball " << ball << " box " << b << " below " << below;
        }
      }
    }
  }
  // The bound says something, and is what the clearance is compared with.
  EXPECT_GT(bounded, 60) << bounded;
  EXPECT_GT(tight, 10) << tight;
}

}  // namespace
}  // namespace tenon::commands
