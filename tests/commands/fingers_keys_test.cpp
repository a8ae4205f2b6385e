// Issue 10, what was left: the fingers' clearance against the parts'
// material (cavities not counted), on by default; the keying turn of a FIT
// with an angle of rotation; the reorientation commands of the other
// relations (against, merge, coplanar, place-parallel, place-perpendicular).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "commands_test_support.hpp"
#include "tenon/commands/json.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::commands {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(FingerMaterial, AFingerInsideAnotherPartsHoleIsClear) {
  const Workspace ws = ParseWorkspace(Replace(kWell, "WELL", "50"), "well.yaml", ".");
  const Refinement r = RefineWith(ws, PlanIt(ws), true);
  ASSERT_TRUE(r.ok) << r.reason;
  const Grasp& g = *r.steps.at(0).commands.front().grasp;
  EXPECT_EQ(g.features.at(0).feature, "peg.collar");
  // The fingers are inside the ring's outline at the final pose: they are in
  // its well, not beside the ring.
  for (const Box& f : g.fingers) {
    const Eigen::Vector3d c = f.world_T_box.translation();
    EXPECT_LT(std::hypot(c.x(), c.y()), 25.0);
    EXPECT_GT(c.z(), 20.0);
    EXPECT_LT(c.z(), 50.0);
  }
  // The same finger moved into the ring's wall is a hit, naming nothing
  // else: the check sees the material around the cavity.
  Solids solids(ws);
  const int ring = ws.ObjectIndex("ring");
  const kinematics::Pose& pose = ws.objects[static_cast<std::size_t>(ring)].world_T_object;
  for (const Box& f : g.fingers) EXPECT_GE(solids.Clearance(f, ring, pose), 0);
  Box wall = g.fingers.at(0);
  wall.world_T_box.translation() = Eigen::Vector3d(30, 0, 35);
  EXPECT_LT(solids.Clearance(wall, ring, pose), 0);
}

TEST(FingerMaterial, AFingerThatCutsIntoANeighboursWallIsRejectedNamingIt) {
  const Workspace ws = ParseWorkspace(Replace(kWell, "WELL", "14"), "well.yaml", ".");
  const planner::PlanResult plan = PlanIt(ws);
  const Refinement r = RefineWith(ws, plan, true);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failed_what, "grasp");
  EXPECT_NE(r.reason.find("peg.collar: fingers hit ring"), std::string::npos) << r.reason;
  // Without the check the same plan has a grasp.
  EXPECT_TRUE(RefineWith(ws, plan, false).ok);
}

// A keyed peg: its key starts turned 40 degrees about the peg's axis from
// the block's keyway.
constexpr const char* kKeyed = R"(tenon: 1
units: mm
objects:
  block:
    size: [40, 40, 20]
    fixed: true
    features:
      bore: {type: cylindrical-hole, diameter: 10, depth: 15, center: [0, 0, 10], normal: h-axis, chamfer: 1}
      keyway: {type: rectangular-face, length: 2, width: 2, center: [5, 0, 4], normal: neg-l-axis, encompassing: bore, details: {kind: keyway}}
  peg:
    box: [16, 16, 20]
    pose: {position: [60, 0, 10], rotation: ROTATION}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.9, height: 15, center: [0, 0, -25], normal: neg-h-axis, adjacent: [key]}
      key: {type: rectangular-face, length: 2, width: 2, center: [4.95, 0, -18], normal: l-axis, details: {kind: key}}
robot:
  accuracy: {position: 0.1, angle: 0.1}
tasks:
  - fit peg into block
)";

std::string TurnedAboutZ(double degrees) {
  const double h = degrees * kPi / 360;
  char text[96];
  std::snprintf(text, sizeof text, "[%.17g, 0, 0, %.17g]", std::cos(h), std::sin(h));
  return text;
}

TEST(Keying, AKeyTurnedFortyDegreesGetsTheTurnThatAlignsIt) {
  const Workspace ws = ParseWorkspace(Replace(kKeyed, "ROTATION", TurnedAboutZ(40)), "keyed.yaml", ".");
  const planner::PlanResult plan = PlanIt(ws);
  ASSERT_GT(plan.goals.at(0).op.angle_of_rotation, 0);
  const Refinement r = RefineWith(ws, plan, false);  // the grasp is not under test
  ASSERT_TRUE(r.ok) << r.reason;
  const Step& s = r.steps.at(0);
  ASSERT_TRUE(s.keying_rotation.has_value());
  EXPECT_NEAR(*s.keying_rotation, -40, 1e-6);
  // At the final pose the key points where the keyway does (+x from the
  // bore's axis), at the key's own radius.
  const Feature& key = *ws.objects[static_cast<std::size_t>(ws.ObjectIndex("peg"))].FindFeature("key");
  const Eigen::Vector3d k = s.world_T_moving * key.center;
  EXPECT_NEAR(std::atan2(k.y(), k.x()), 0, 1e-6) << k.transpose();
  EXPECT_GT(k.x(), 4);
  // The command that does it, between the oppose and the move.
  const Command* c = Find(s, "place-parallel");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->amount, -40, 1e-6);
  ASSERT_EQ(c->args.size(), 3u);
  EXPECT_EQ(c->args[0].frame, "peg");
  EXPECT_EQ(c->args[1].name, "block.keyway.radial");
  EXPECT_NE(StepsJson(r.steps).find("\"keying_rotation\""), std::string::npos);
  bool subgoal = false;
  for (const Subgoal& g : s.subgoals) subgoal = subgoal || g.what.find("line up the keying details (peg.key to block.keyway)") != std::string::npos;
  EXPECT_TRUE(subgoal);
}

TEST(Keying, AnAlignedKeyNeedsNoTurnAndAKeylessFitNoKeyingStep) {
  const Workspace ws = ParseWorkspace(Replace(kKeyed, "ROTATION", TurnedAboutZ(0)), "keyed.yaml", ".");
  const Refinement r = RefineWith(ws, PlanIt(ws), false);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_TRUE(r.steps.at(0).keying_rotation.has_value());
  EXPECT_NEAR(*r.steps.at(0).keying_rotation, 0, 1e-6);
  const Workspace ws2 = ParseWorkspace(Replace(kWell, "WELL", "50"), "well.yaml", ".");
  const Refinement r2 = RefineWith(ws2, PlanIt(ws2), false);
  ASSERT_TRUE(r2.ok) << r2.reason;
  EXPECT_FALSE(r2.steps.at(0).keying_rotation.has_value());
  EXPECT_EQ(Find(r2.steps.at(0), "place-parallel"), nullptr);
}

// A collared peg seated on a block: the collar ends against the block's top;
// the workspace's relations ask for the peg's side parallel to the block's,
// perpendicular to its top, and the peg's axis on the block's datum plane.
constexpr const char* kSeated = R"(tenon: 1
units: mm
objects:
  block:
    size: [40, 40, 20]
    fixed: true
    features:
      top: {type: rectangular-face, length: 40, width: 40, center: [0, 0, 10], normal: h-axis, inclusive: [bore]}
      side: {type: rectangular-face, length: 40, width: 20, center: [20, 0, 0], normal: l-axis}
      datum: {type: rectangular-face, length: 40, width: 20, center: [0, 0, 0], normal: w-axis}
      bore: {type: cylindrical-hole, diameter: 10, depth: 15, center: [0, 0, 10], normal: h-axis, chamfer: 1}
  peg:
    box: [16, 16, 20]
    pose: {position: [60, 0, 10]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.9, height: 15, center: [0, 0, -25], normal: neg-h-axis}
      collar: {type: circular-face, diameter: 16, center: [0, 0, -10], normal: neg-h-axis}
      flat: {type: rectangular-face, length: 16, width: 20, center: [8, 0, 0], normal: l-axis}
RELATIONS
robot:
  accuracy: {position: 0.1, angle: 0.1}
tasks:
  - fit peg into block
)";

Refinement RefineSeated(const std::string& relations) {
  static Workspace ws;  // Refinement refers to nothing in it; kept for the steps' names
  ws = ParseWorkspace(Replace(kSeated, "RELATIONS", relations), "seated.yaml", ".");
  return RefineWith(ws, PlanIt(ws), false);
}

TEST(Reorientation, ACollarSeatedOnTheTopGetsAgainst) {
  const Refinement r = RefineSeated("");
  ASSERT_TRUE(r.ok) << r.reason;
  const Command* c = Find(r.steps.at(0), "against");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->args.at(0).name, "peg.collar.plane");
  EXPECT_EQ(c->args.at(0).frame, "peg");
  EXPECT_EQ(c->args.at(1).name, "block.top.plane");
  EXPECT_EQ(c->args.at(1).frame, "workspace");
  EXPECT_EQ(Find(r.steps.at(0), "merge"), nullptr);
  EXPECT_NE(StepsJson(r.steps).find("\"command\":\"against\""), std::string::npos);
}

TEST(Reorientation, TheWorkspacesRelationsBecomePlaceParallelPerpendicularAndCoplanar) {
  const Refinement r = RefineSeated(
      "relations:\n  - parallel: [peg.flat, block.side]\n  - perpendicular: [block.top, peg.flat]\n"
      "  - on-plane: [peg.tip.axis, block.datum.plane]\n");
  ASSERT_TRUE(r.ok) << r.reason;
  const Step& s = r.steps.at(0);
  EXPECT_EQ(s.solve_status, "solved");
  const Command* p = Find(s, "place-parallel");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->args.at(0).name, "peg.flat.axis");
  EXPECT_EQ(p->args.at(1).name, "block.side.axis");
  const Command* q = Find(s, "place-perpendicular");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->args.at(0).name, "peg.flat.axis");  // the moving side first
  EXPECT_EQ(q->args.at(1).name, "block.top.axis");
  const Command* c = Find(s, "coplanar");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->args.at(0).name, "peg.tip.axis");
  EXPECT_EQ(c->args.at(1).kind, Entity::Kind::kPlane);
  // They hold at the step's pose: the flat's normal along the block's side.
  const Eigen::Vector3d n = s.world_T_moving.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::abs(n.x()), 1, 1e-6);
}

// A pin that goes wholly into a plate's hole: its head ends flush with the
// plate's top. The task pins the shaft (the head's face would tie with it);
// the gripper holds the pin's side above the shaft.
TEST(Reorientation, APinFlushWithThePlateGetsMerge) {
  const Workspace ws = ParseWorkspace(R"(tenon: 1
units: mm
objects:
  plate:
    size: [40, 40, 10]
    fixed: true
    features:
      top: {type: rectangular-face, length: 40, width: 40, center: [0, 0, 5], normal: h-axis, inclusive: [hole]}
      hole: {type: cylindrical-hole, diameter: 10, depth: 10, center: [0, 0, 5], normal: h-axis}
  pin:
    shape: cylinder
    box: [9.9, 9.9, 10]
    pose: {position: [50, 0, 5]}
    features:
      shaft: {type: cylindrical-shaft, diameter: 9.9, height: 6, center: [0, 0, -5], normal: neg-h-axis}
      side: {type: cylindrical-surface, diameter: 9.9, height: 4, center: [0, 0, 3], normal: h-axis}
      head: {type: circular-face, diameter: 9.9, center: [0, 0, 5], normal: h-axis}
robot:
  accuracy: {position: 0.01, angle: 0.01}
tasks:
  - fit pin.shaft into plate
)", "pin.yaml", ".");
  const Refinement r = RefineWith(ws, PlanIt(ws), false);
  ASSERT_TRUE(r.ok) << r.reason;
  const Command* c = Find(r.steps.at(0), "merge");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->args.at(0).name, "pin.head.plane");
  EXPECT_EQ(c->args.at(1).name, "plate.top.plane");
  EXPECT_EQ(Find(r.steps.at(0), "against"), nullptr);
}

}  // namespace
}  // namespace tenon::commands
