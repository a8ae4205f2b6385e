// Motion: every step of a workspace with a robot has a reachable grasp and a
// collision-free path, re-checked densely here in the exact FCL model; a
// wall between the parts and the assembly makes the plan infeasible naming
// the wall; a part in the way that a later task takes away is cleared by
// doing that task first.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/motion/motion.hpp"
#include "tenon/motion/validator.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::motion {
namespace {

std::string Data(const std::string& name) { return std::string(TENON_SOURCE_DIR) + "/tests/data/motion/" + name; }

/// Plans as `tenon plan` does with a robot: the solid model first, then the robot's check.
struct Planned {
  Workspace ws;
  RobotModel robot;
  planner::PlanResult result;
};

Planned PlanPath(const std::string& file, bool trace = false) {
  Planned p;
  p.ws = LoadWorkspace(file);
  p.robot = *MakeRobot(p.ws);
  assembly::GeometricModel model(p.ws);
  assembly::GeometryAnswerer answerer(model);
  assembly::GeometryValidator geometry(model);
  PathValidator paths(p.ws, p.robot);
  planner::ChainValidator chain;
  chain.Add(&geometry);
  chain.Add(&paths);
  planner::FixedAnswerer no(false);
  planner::ChainAnswerer answers;
  answers.Add(&answerer);
  answers.Add(&no);
  planner::PlanOptions po;
  po.answerer = &answers;
  po.validator = &chain;
  po.trace = trace;
  p.result = planner::Plan(p.ws, po);  // one search: the order-dependent nogoods are the planner's
  return p;
}

Planned PlanFile(const std::string& name, bool trace = false) { return PlanPath(Data(name), trace); }

/// Every joint vector between a and b, no joint turning more than 0.002 rad
/// from one to the next, is free in the exact model.
void ExpectFree(const Scene& scene, const JointVector& a, const JointVector& b, const std::vector<Contact>& allowed,
                const std::string& what) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / 0.002)));
  for (int i = 0; i <= n; ++i) {
    const JointVector q = a + (b - a) * (static_cast<double>(i) / n);
    const std::vector<Contact> c = scene.Collisions(q, allowed);
    ASSERT_TRUE(c.empty()) << what << ": " << scene.BodyName(c[0].body) << " meets " << scene.ObstacleName(c[0].obstacle)
                           << " at " << i << "/" << n;
  }
}

void ExpectDenselyFree(const Workspace& ws, const RobotModel& robot, const StepScene& sc, const StepPath& path) {
  ASSERT_TRUE(path.ok) << path.reason;
  ASSERT_GE(path.grasp, 0);
  Scene exact(ws, robot, sc, 0);
  exact.SetGrasp(path.grasps[static_cast<std::size_t>(path.grasp)].world_T_gripper);
  const kinematics::SerialArm& arm = robot.arm;
  // The key poses are the step's: the gripper at the pick, the moving part at the end.
  EXPECT_TRUE(arm.WorldTTool(path.pick).isApprox(path.grasps[static_cast<std::size_t>(path.grasp)].world_T_gripper, 1e-6));
  EXPECT_TRUE(exact.MovingAt(path.final_q).isApprox(sc.world_T_moving_final, 1e-6));
  EXPECT_TRUE(exact.MovingAt(path.pre_insert).translation().isApprox(
      sc.world_T_moving_final.translation() - sc.insert_direction * sc.pre_distance, 1e-6));
  ASSERT_GE(path.path.size(), 2u);
  EXPECT_TRUE(path.path.front().isApprox(path.pick));
  EXPECT_TRUE(path.path.back().isApprox(path.pre_insert));
  for (const JointVector& q : path.path) EXPECT_TRUE(arm.WithinLimits(q, 1e-9));
  // The lift may leave the part's support; from there on nothing may touch.
  for (std::size_t i = 1; i < path.path.size(); ++i)
    ExpectFree(exact, path.path[i - 1], path.path[i], static_cast<int>(i) <= path.lift ? path.allowed_lift : std::vector<Contact>{},
               "path segment " + std::to_string(i));
  for (std::size_t i = 1; i < path.approach.size(); ++i)
    ExpectFree(exact, path.approach[i - 1], path.approach[i], path.allowed_approach, "approach segment " + std::to_string(i));
  // The approach is straight along the insertion axis.
  const Eigen::Vector3d start = arm.WorldTTool(path.approach.front()).translation();
  for (const JointVector& q : path.approach) {
    const Eigen::Vector3d d = arm.WorldTTool(q).translation() - start;
    EXPECT_LT((d - sc.insert_direction * d.dot(sc.insert_direction)).norm(), 1e-6);
  }
  // The lift's contacts are the carried part's only.
  for (const Contact& c : path.allowed_lift)
    EXPECT_NE(std::find(sc.carried.begin(), sc.carried.end(), ws.ObjectIndex(exact.BodyName(c.body))), sc.carried.end());
}

/// Every transfer of a step re-checked densely: the step's own, or after a
/// regrasp the transfer to the placement and the one from it; the part put
/// down lies on the bench there, touching nothing but in the exact model
/// free of the table and every other part.
void ExpectStepDenselyFree(const Workspace& ws, const RobotModel& robot, const StepScene& sc, const StepPath& path) {
  ASSERT_TRUE(path.ok) << path.reason;
  const std::vector<StepScene> scenes = TransferScenes(ws, sc, path);
  ASSERT_EQ(scenes.size(), path.regrasp.size() + 1);
  if (!path.regrasp.empty()) {
    SCOPED_TRACE("the transfer to the placement on the table");
    const StepPath& first = path.regrasp.front();
    ExpectDenselyFree(ws, robot, scenes[0], first);
    ASSERT_GE(first.grasp, 0);
    Scene exact(ws, robot, scenes[0], 0);
    exact.SetGrasp(first.grasps[static_cast<std::size_t>(first.grasp)].world_T_gripper);
    EXPECT_TRUE(exact.MovingAt(first.final_q).isApprox(path.placement, 1e-6));
    const std::vector<Contact> at = exact.Collisions(first.final_q);
    EXPECT_TRUE(at.empty()) << exact.BodyName(at[0].body) << " meets " << exact.ObstacleName(at[0].obstacle);
    // Resting on the bench: the carried parts' lowest point is its top.
    double lowest = std::numeric_limits<double>::infinity();
    const Pose delta = path.placement * sc.world_T_moving_pick.inverse();
    for (int o : sc.carried)
      for (int c = 0; c < 8; ++c)
        lowest = std::min(lowest, (delta * sc.world_T_object[static_cast<std::size_t>(o)] *
                                   exact.SolidBox(o).corner(static_cast<Eigen::AlignedBox3d::CornerType>(c))).z());
    EXPECT_NEAR(lowest, exact.BenchTop(), 1e-9);
    // The second transfer starts where the first left the part.
    EXPECT_TRUE(scenes[1].world_T_moving_pick.isApprox(path.placement, 1e-12));
  }
  SCOPED_TRACE(path.regrasp.empty() ? "the step's transfer" : "the transfer from the placement");
  ExpectDenselyFree(ws, robot, scenes.back(), path);
}

TEST(Motion, EveryExampleWithAnArmHasAReachableGraspAndACollisionFreePathForEveryStep) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TENON_SOURCE_DIR) + "/examples"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  int with_arm = 0;
  for (const std::string& file : files) {
    if (!MakeRobot(LoadWorkspace(file))) continue;
    ++with_arm;
    SCOPED_TRACE(file);
    Planned p = PlanPath(file);
    ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
    const commands::Refinement refined = commands::Refine(p.ws, p.result);
    ASSERT_TRUE(refined.ok) << refined.reason;
    const std::vector<StepScene> scenes = StepScenes(p.ws, refined.steps);
    ASSERT_EQ(scenes.size(), p.ws.tasks.size());
    for (const StepScene& sc : scenes) {
      SCOPED_TRACE("step " + std::to_string(sc.step + 1));
      const StepPath path = PlanStep(p.ws, p.robot, sc);
      ASSERT_GE(path.grasp, 0) << path.reason;
      EXPECT_TRUE(path.grasps[static_cast<std::size_t>(path.grasp)].reachable);
      ExpectStepDenselyFree(p.ws, p.robot, sc, path);
    }
  }
  // Not vacuous: the examples hold a cell with an arm.
  EXPECT_GE(with_arm, 1);
}

TEST(Motion, APartTurnedOverIsPutDownOnItsSideAndGraspedAgainFromAbove) {
  // The peg lies upside down and goes into the bore shaft first. A half
  // turn about a horizontal axis reverses the vertical component of every
  // approach, so no grasp comes from above at both the pick and the final
  // pose; the peg is put down on its side and grasped again.
  const std::string file = std::string(TENON_SOURCE_DIR) + "/examples/flipped-peg-cell.yaml";
  Planned p = PlanPath(file);
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  const commands::Refinement refined = commands::Refine(p.ws, p.result);
  ASSERT_TRUE(refined.ok) << refined.reason;
  const std::vector<StepScene> scenes = StepScenes(p.ws, refined.steps);
  const StepScene& sc = scenes[0];
  ASSERT_EQ(p.ws.objects[static_cast<std::size_t>(sc.carried[0])].name, "peg");
  // Without the regrasp every grasp fails, the table or the arm in the way.
  PathOptions direct;
  direct.regrasp = false;
  const StepPath without = PlanStep(p.ws, p.robot, sc, direct);
  ASSERT_FALSE(without.ok);
  EXPECT_EQ(without.grasp, -1) << without.reason;
  const StepPath path = PlanStep(p.ws, p.robot, sc);
  ASSERT_TRUE(path.ok) << path.reason;
  ASSERT_EQ(path.regrasp.size(), 1u);
  // On its side: the peg's axis (its z) lies horizontal at the placement.
  EXPECT_LT(std::abs((path.placement.linear() * Eigen::Vector3d::UnitZ()).z()), 1e-9);
  // Both grasps approach from above where they hold the part.
  const std::vector<StepScene> two = TransferScenes(p.ws, sc, path);
  const StepPath& first = path.regrasp.front();
  auto down = [](const Pose& world_T_gripper) { return -(world_T_gripper.linear() * Eigen::Vector3d::UnitZ()).z(); };
  const Pose& g1 = first.grasps[static_cast<std::size_t>(first.grasp)].world_T_gripper;
  const Pose& g2 = path.grasps[static_cast<std::size_t>(path.grasp)].world_T_gripper;
  EXPECT_GT(down(g1), 0.1);
  EXPECT_GT(down(two[0].world_T_moving_final * two[0].world_T_moving_pick.inverse() * g1), 0.1);
  EXPECT_GT(down(g2), 0.1);
  EXPECT_GT(down(two[1].world_T_moving_final * two[1].world_T_moving_pick.inverse() * g2), 0.1);
  ExpectStepDenselyFree(p.ws, p.robot, sc, path);
}

TEST(Motion, EveryStepOfTheCellHasACollisionFreePathCheckedDensely) {
  Planned p = PlanFile("cell.yaml");
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  const commands::Refinement refined = commands::Refine(p.ws, p.result);
  ASSERT_TRUE(refined.ok) << refined.reason;
  const std::vector<StepScene> scenes = StepScenes(p.ws, refined.steps);
  ASSERT_EQ(scenes.size(), 2u);
  for (const StepScene& sc : scenes) {
    SCOPED_TRACE("step " + std::to_string(sc.step + 1));
    const StepPath path = PlanStep(p.ws, p.robot, sc);
    ExpectDenselyFree(p.ws, p.robot, sc, path);
  }
}

TEST(Motion, ThePathIsTheSameWhateverRanBefore) {
  Planned p = PlanFile("cell.yaml");
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  const commands::Refinement refined = commands::Refine(p.ws, p.result);
  const std::vector<StepScene> scenes = StepScenes(p.ws, refined.steps);
  const StepPath first = PlanStep(p.ws, p.robot, scenes[1]);
  const StepPath other = PlanStep(p.ws, p.robot, scenes[0]);
  const StepPath again = PlanStep(p.ws, p.robot, scenes[1]);
  ASSERT_TRUE(first.ok && other.ok && again.ok);
  ASSERT_EQ(first.path.size(), again.path.size());
  for (std::size_t i = 0; i < first.path.size(); ++i) EXPECT_EQ(first.path[i], again.path[i]);
  EXPECT_EQ(first.iterations, again.iterations);
}

TEST(Motion, AWallBetweenThePartsAndTheAssemblyIsNamed) {
  Planned p = PlanFile("wall.yaml");
  ASSERT_NE(p.result.status, planner::PlanStatus::kPlanned);
  EXPECT_EQ(p.result.status, planner::PlanStatus::kInfeasible) << p.result.explanation;
  EXPECT_NE(p.result.explanation.find("wall"), std::string::npos) << p.result.explanation;
  // The step alone says the same, with the wall among its obstacles.
  Workspace ws = LoadWorkspace(Data("wall.yaml"));
  planner::PlanResult plain = planner::Plan(ws);
  ASSERT_EQ(plain.status, planner::PlanStatus::kPlanned);
  const commands::Refinement refined = commands::Refine(ws, plain);
  const std::vector<StepScene> scenes = StepScenes(ws, refined.steps);
  const StepPath path = PlanStep(ws, p.robot, scenes[0]);
  EXPECT_FALSE(path.ok);
  EXPECT_NE(std::find(path.obstacles.begin(), path.obstacles.end(), ws.ObjectIndex("wall")), path.obstacles.end()) << path.reason;
}

TEST(Motion, ATaskThatClearsTheWayIsMovedEarlier) {
  // In the file's order the spacer is in the way of the peg's fingers.
  Workspace ws = LoadWorkspace(Data("reorder.yaml"));
  const RobotModel robot = *MakeRobot(ws);
  planner::PlanResult plain = planner::Plan(ws);
  ASSERT_EQ(plain.status, planner::PlanStatus::kPlanned);
  ASSERT_EQ(plain.sequence, (std::vector<int>{0, 1}));
  const commands::Refinement refined = commands::Refine(ws, plain);
  const std::vector<StepScene> scenes = StepScenes(ws, refined.steps);
  const StepPath blocked = PlanStep(ws, robot, scenes[0]);
  ASSERT_FALSE(blocked.ok);
  EXPECT_NE(std::find(blocked.obstacles.begin(), blocked.obstacles.end(), ws.ObjectIndex("spacer")), blocked.obstacles.end())
      << blocked.reason;
  // The planner with the robot's check takes the spacer away first, in one
  // search: the blocked path is a nogood that names the order (spacer's
  // task before the peg's), and the search adds that precedence itself.
  Planned p = PlanFile("reorder.yaml");
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  EXPECT_EQ(p.result.sequence, (std::vector<int>{1, 0}));
  EXPECT_EQ(p.result.added_order, (std::vector<std::pair<int, int>>{{1, 0}}));
  const commands::Refinement again = commands::Refine(p.ws, p.result);
  ASSERT_TRUE(again.ok) << again.reason;
  const std::vector<StepScene> ordered = StepScenes(p.ws, again.steps);
  for (const StepScene& sc : ordered) {
    SCOPED_TRACE("step " + std::to_string(sc.step + 1));
    ExpectDenselyFree(p.ws, p.robot, sc, PlanStep(p.ws, p.robot, sc));
  }
}

TEST(Motion, TheBlockedPathsNogoodIsTheOrdersAndSaysWhyTheOrderWasAdded) {
  Planned p = PlanFile("reorder.yaml");
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  // Where the spacer is depends on the order: the path's nogood is never
  // one of every order.
  for (const planner::Nogood& g : p.result.nogoods) EXPECT_FALSE(g.every_order) << g.reason;
  // Why the order was added: goal 1 with its features, the spacer in the way.
  ASSERT_EQ(p.result.added_order_reasons.size(), 1u);
  const planner::AddedOrderReason& why = p.result.added_order_reasons[0];
  EXPECT_EQ(why.goal, 0);
  EXPECT_EQ(why.mating, (std::vector<std::pair<std::string, std::string>>{{"peg.tip", "block.bore"}}));
  EXPECT_NE(std::find(why.obstacles.begin(), why.obstacles.end(), "spacer"), why.obstacles.end());
  EXPECT_NE(why.reason.find("spacer"), std::string::npos) << why.reason;
}

TEST(Motion, TraceSaysWhyAnOrderWasAddedWhenATaskClearsTheWay) {
  Planned p = PlanFile("reorder.yaml", true);
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  ASSERT_EQ(p.result.added_order, (std::vector<std::pair<int, int>>{{1, 0}}));
  // One line for the precedence, with the blocked step's goal, its
  // features and the part in the way, before the search in the new order.
  std::vector<std::string> added;
  std::size_t at = 0;
  for (std::size_t i = 0; i < p.result.trace.size(); ++i) {
    if (p.result.trace[i].rfind("Order added: ", 0) == 0) {
      added.push_back(p.result.trace[i]);
      at = i;
    }
  }
  ASSERT_EQ(added.size(), 1u);
  const std::string& line = added[0];
  EXPECT_EQ(line.rfind("Order added: task 2 before task 1, because goal 1 (fit peg into block, peg.", 0), 0u) << line;
  EXPECT_NE(line.find("spacer"), std::string::npos) << line;
  // The search in the new order follows it, and ends in the plan 2, 1.
  bool search_after = false;
  for (std::size_t i = at + 1; i < p.result.trace.size(); ++i) search_after = search_after || !p.result.trace[i].empty();
  EXPECT_TRUE(search_after);
  // Without the robot's check nothing is added, and nothing is said.
  planner::PlanOptions plain;
  plain.trace = true;
  const planner::PlanResult without = planner::Plan(p.ws, plain);
  EXPECT_TRUE(without.added_order.empty());
  for (const std::string& l : without.trace) EXPECT_EQ(l.find("Order added"), std::string::npos) << l;
}

TEST(Motion, APillarInTheWayIsPassedByTheSearchOrNamedWhenTheBudgetIsTooSmall) {
  Planned p = PlanFile("pillar.yaml");
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  const commands::Refinement refined = commands::Refine(p.ws, p.result);
  ASSERT_TRUE(refined.ok) << refined.reason;
  const std::vector<StepScene> scenes = StepScenes(p.ws, refined.steps);
  int searched = -1;
  for (const StepScene& sc : scenes) {
    SCOPED_TRACE("step " + std::to_string(sc.step + 1));
    const StepPath path = PlanStep(p.ws, p.robot, sc);
    ExpectDenselyFree(p.ws, p.robot, sc, path);
    if (path.iterations > 1 && searched < 0) searched = sc.step;
  }
  // The pillar stands between the pick and the block for some step: the
  // straight joint motion does not pass and the search goes round it.
  ASSERT_GE(searched, 0);
  PathOptions tiny;
  tiny.max_iterations = 1;
  const StepPath blocked = PlanStep(p.ws, p.robot, scenes[static_cast<std::size_t>(searched)], tiny);
  ASSERT_FALSE(blocked.ok);
  EXPECT_EQ(blocked.obstacles, (std::vector<int>{p.ws.ObjectIndex("pillar")})) << blocked.reason;
  EXPECT_EQ(blocked.obstacles_found_by, "removal");
  EXPECT_NE(blocked.reason.find("blocked by pillar"), std::string::npos) << blocked.reason;
}

/// Scene 0 of the cell with every part and the table left out: only the
/// arm's own bodies remain.
Scene ArmAlone(const Workspace& ws, const RobotModel& robot, const StepScene& sc) {
  Scene scene(ws, robot, sc, 0);
  for (int o = 0; o < scene.Obstacles(); ++o) scene.SetEnabled(o, false);
  return scene;
}

TEST(Motion, AConfigurationFoldingTheArmIntoItselfIsRejected) {
  Workspace ws = LoadWorkspace(Data("cell.yaml"));
  const RobotModel robot = *MakeRobot(ws);
  ASSERT_EQ(robot.arm.Name(), "ur5e");
  const planner::PlanResult plan = planner::Plan(ws);
  ASSERT_EQ(plan.status, planner::PlanStatus::kPlanned);
  const commands::Refinement refined = commands::Refine(ws, plan);
  const std::vector<StepScene> scenes = StepScenes(ws, refined.steps);
  ASSERT_FALSE(scenes.empty());
  const Scene scene = ArmAlone(ws, robot, scenes[0]);
  EXPECT_GT(scene.SelfPairs(), 0);
  constexpr double kDeg = 3.14159265358979323846 / 180;
  // The usual upright pose: nothing touches.
  JointVector home(6);
  home << 0, -90 * kDeg, 90 * kDeg, -90 * kDeg, -90 * kDeg, 0;
  EXPECT_TRUE(scene.Free(home)) << [&] {
    const std::vector<Contact> c = scene.Collisions(home);
    return c.empty() ? std::string() : scene.BodyName(c[0].body) + " meets " + scene.ObstacleName(c[0].obstacle);
  }();
  // The elbow folded to 175 degrees: the forearm lies back along the upper
  // arm and the wrist meets the upper arm near the shoulder.
  JointVector folded = home;
  folded[2] = 175 * kDeg;
  const std::vector<Contact> contacts = scene.Collisions(folded);
  ASSERT_FALSE(contacts.empty());
  bool self = false;
  for (const Contact& c : contacts) {
    self = self || IsSelf(c.obstacle);
    EXPECT_TRUE(IsSelf(c.obstacle)) << scene.BodyName(c.body) << " meets " << scene.ObstacleName(c.obstacle);
  }
  EXPECT_TRUE(self);
  EXPECT_NE(scene.ObstacleName(contacts[0].obstacle).find("(the arm itself)"), std::string::npos);
  EXPECT_FALSE(scene.Free(folded));
  // With the self-collision checks off (the benchmark's switch) the folded
  // arm meets nothing in this empty scene; back on, it is rejected again.
  Scene off = ArmAlone(ws, robot, scenes[0]);
  off.SetSelfCollision(false);
  EXPECT_TRUE(off.Free(folded));
  EXPECT_TRUE(off.Collisions(folded).empty());
  off.SetSelfCollision(true);
  EXPECT_FALSE(off.Free(folded));
}

TEST(Motion, AThreadsPreInsertionPoseIsAboveTheMouthOfTheTappedHole) {
  // The thread's command carries a rotation, not a travel: the approach must
  // still start above the mouth, not from the final pose less the standoff
  // (where the shank is still inside the tapped hole).
  Planned p = PlanFile("screw.yaml");
  ASSERT_EQ(p.result.status, planner::PlanStatus::kPlanned) << p.result.explanation;
  const commands::Refinement refined = commands::Refine(p.ws, p.result);
  ASSERT_TRUE(refined.ok) << refined.reason;
  const std::vector<StepScene> scenes = StepScenes(p.ws, refined.steps);
  ASSERT_EQ(scenes.size(), 1u);
  const StepScene& sc = scenes[0];
  double standoff = -1;
  for (const commands::Command& c : refined.steps[0].commands)
    if (c.command == "approach") standoff = c.amount;
  ASSERT_GT(standoff, 0);
  // The shank's free end: at the final pose 12 (the thread's width) down
  // the tapped hole, whose mouth is the block's top at z = 30.
  const Feature& shank = *p.ws.FindObject("bolt")->FindFeature("shank");
  const Eigen::Vector3d end_final = sc.world_T_moving_final * shank.center;
  EXPECT_NEAR(end_final.z(), 30 - 12, 1e-6);
  EXPECT_NEAR(sc.pre_distance, standoff + 12, 1e-6);
  const Eigen::Vector3d end_pre = end_final - sc.insert_direction * sc.pre_distance;
  EXPECT_NEAR(end_pre.z(), 30 + standoff, 1e-6);
  const StepPath path = PlanStep(p.ws, p.robot, sc);
  ExpectDenselyFree(p.ws, p.robot, sc, path);
}

TEST(Motion, NoArmNoRobot) {
  Workspace ws = LoadWorkspace(Data("cell.yaml"));
  ws.robot.arm.clear();
  EXPECT_FALSE(MakeRobot(ws).has_value());
}

}  // namespace
}  // namespace tenon::motion
