// Refine: each planned step's moving part, relations, pose and commands.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "commands_test_support.hpp"
#include "tenon/commands/json.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/commands/validator.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/operation.hpp"

namespace tenon::commands {
namespace {

// Plans `ws` into `plan` and refines it with the default options (the
// fingers' clearance on).
Refinement RefineFile(const Workspace& ws, planner::PlanResult& plan) {
  plan = PlanIt(ws);
  return Refine(ws, plan);
}

const Feature& F(const Workspace& ws, FeatureId id) {
  return ws.objects[static_cast<std::size_t>(id.object)].features[static_cast<std::size_t>(id.feature)];
}

TEST(Refine, EveryHuberStepHasMovingPartRelationsPoseAndCommands) {
  const Workspace ws = LoadWorkspace("examples/huber.yaml");
  planner::PlanResult plan;
  const Refinement r = RefineFile(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.steps.size(), plan.sequence.size());
  for (const Step& s : r.steps) {
    EXPECT_FALSE(s.moving.empty());
    EXPECT_NE(s.moving, s.stationary);
    EXPECT_FALSE(s.relations.empty());
    EXPECT_EQ(s.solve_status, "solved") << s.instruction;
    EXPECT_TRUE(s.world_T_moving.matrix().allFinite());
    ASSERT_GE(s.commands.size(), 5u);
    EXPECT_EQ(s.commands.front().command, "grasp");
    EXPECT_EQ(s.subgoals.front().what, "stabilize " + s.stationary);
    // Every relation's first argument is on the moving part.
    for (const Relation& rel : s.relations) EXPECT_EQ(rel.args[0].object, s.moving);
    // A round peg keeps its turn about the axis.
    if (s.operation == Operation::kFit) {
      EXPECT_GE(s.dof, 0);
    }
  }
  const std::string json = StepsJson(r.steps);
  EXPECT_NE(json.find("\"moving\""), std::string::npos);
  EXPECT_NE(json.find("\"commands\""), std::string::npos);
}

// A dowel pin is all shaft: its fingers may not touch the 10 of the shaft
// that enters the hole, and hold it on the 20 that stay out.
TEST(Refine, APinThatIsAllShaftIsHeldOnThePartOfItsShaftThatStaysOut) {
  const Workspace ws = LoadWorkspace("tests/data/planner/dowel-pins.yaml");
  planner::PlanResult plan;
  const Refinement r = RefineFile(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.steps.size(), 2u);
  for (const Step& s : r.steps) {
    const Object& pin = ws.objects[static_cast<std::size_t>(ws.ObjectIndex(s.moving))];
    const Feature& shaft = pin.features[0];
    ASSERT_EQ(s.commands.front().command, "grasp");
    const Grasp& g = *s.commands.front().grasp;
    ASSERT_EQ(g.features.size(), 2u);
    for (const Grasp::Contact& c : g.features) {
      // How far back from the shaft's free end, in the pin's frame at the pick.
      const Eigen::Vector3d local = pin.world_T_object.inverse() * c.position;
      const double back = (shaft.center - local).dot(shaft.normal.normalized());
      EXPECT_GT(back, 10.0) << s.instruction << ": a finger on the entering part of " << shaft.name;
      EXPECT_LE(back, 30.0) << s.instruction;
    }
  }
}

// The lowest point (workspace z) of `object`'s solid at `world_T_object`:
// the lowest vertex of the solid model's meshes.
double Lowest(const geometry::PartGeometry& part, const kinematics::Pose& world_T_object) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const geometry::TriangleMesh& mesh : part.solids())
    for (const Eigen::Vector3d& v : mesh.vertices) lowest = std::min(lowest, (world_T_object * v).z());
  return lowest;
}

TEST(Refine, AStationarySideTurnedAtASubgoalStillRestsOnTheBench) {
  // Subgoal 2 turns a free stationary side so that its mating normal points
  // up. A fixture holds it on the bench: after the turn no point of it is
  // below the table plane (the lowest point of any part where the file puts
  // it), its lowest point is where it was (it rests, not floats), and after
  // every step no part is below the table. Huber's part-b, turned about the
  // centre of b1, used to end 1.8 into the table.
  int turned = 0;
  for (const char* file : {"examples/huber.yaml", "examples/torras.yaml", "examples/arbib.yaml", "examples/peg-in-block.yaml"}) {
    SCOPED_TRACE(file);
    const Workspace ws = LoadWorkspace(file);
    planner::PlanResult plan;
    const Refinement r = RefineFile(ws, plan);
    ASSERT_TRUE(r.ok) << r.reason;
    ASSERT_EQ(r.records.size(), r.steps.size());
    const std::size_t n = ws.objects.size();
    std::vector<geometry::PartGeometry> parts;
    std::vector<kinematics::Pose> pose(n);
    std::vector<int> group(n);
    double table = std::numeric_limits<double>::infinity();
    for (std::size_t o = 0; o < n; ++o) {
      parts.push_back(geometry::PartGeometry::FromObject(ws.objects[o]));
      pose[o] = ws.objects[o].world_T_object;
      group[o] = static_cast<int>(o);
      table = std::min(table, Lowest(parts[o], pose[o]));
    }
    const double tol = 1e-9 * std::max(1.0, std::abs(table));
    for (std::size_t k = 0; k < r.steps.size(); ++k) {
      SCOPED_TRACE("step " + std::to_string(k + 1));
      const StepRecord& rec = r.records[k];
      const int gs = group[static_cast<std::size_t>(rec.stationary)], gm = group[static_cast<std::size_t>(rec.moving)];
      if (rec.turn) {
        ++turned;
        double before = std::numeric_limits<double>::infinity(), after = before;
        for (std::size_t o = 0; o < n; ++o) {
          if (group[o] != gs) continue;
          before = std::min(before, Lowest(parts[o], pose[o]));
          pose[o] = *rec.turn * pose[o];
          const double low = Lowest(parts[o], pose[o]);
          EXPECT_GE(low, table - tol) << ws.objects[o].name << " turned below the table";
          after = std::min(after, low);
        }
        EXPECT_NEAR(after, before, tol) << "the turned side does not rest where it did";
        // The oppose command names the turned feature where the turn left it.
        const Command* oppose = Find(r.steps[k], "oppose");
        ASSERT_NE(oppose, nullptr);
        ASSERT_GE(oppose->args.size(), 2u);
        const Entity& axis = oppose->args[1];  // `object.feature.axis`, workspace
        const std::size_t dot = axis.name.find('.'), dot2 = axis.name.find('.', dot + 1);
        ASSERT_NE(dot2, std::string::npos) << axis.name;
        const int so = ws.ObjectIndex(axis.name.substr(0, dot));
        ASSERT_GE(so, 0) << axis.name;
        const Feature* f = ws.objects[static_cast<std::size_t>(so)].FindFeature(axis.name.substr(dot + 1, dot2 - dot - 1));
        ASSERT_NE(f, nullptr) << axis.name;
        EXPECT_LT((pose[static_cast<std::size_t>(so)] * f->center - axis.point).norm(), tol) << axis.name;
      }
      const kinematics::Pose delta = r.steps[k].world_T_moving * pose[static_cast<std::size_t>(rec.moving)].inverse();
      for (std::size_t o = 0; o < n; ++o)
        if (group[o] == gm) {
          pose[o] = delta * pose[o];
          group[o] = gs;
        }
      for (std::size_t o = 0; o < n; ++o) EXPECT_GE(Lowest(parts[o], pose[o]), table - tol) << ws.objects[o].name << " below the table";
    }
  }
  // Not vacuous: Huber's plan turns part-b at step 1 and part-a with it at step 2.
  EXPECT_GE(turned, 2);
}

TEST(Refine, WithAnArmTheGraspHoldsEveryPartInItsUpperHalfWhereItIsPicked) {
  // An arm's fingers reach a part from above; a contact low on the part,
  // just above the table, is one they can hardly reach. Huber's part-a was
  // held 0.5 above the table (its height is 2.4). With an arm, every grasp's
  // contacts lie at or above the middle of the part's height at the pick;
  // without one the choice is left to the grasp quality alone.
  Workspace ws = LoadWorkspace("examples/huber.yaml");
  ws.robot.arm = "ur5e";
  planner::PlanResult plan;
  const Refinement r = RefineFile(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  int checked = 0;
  for (const Step& s : r.steps) {
    SCOPED_TRACE(s.instruction);
    const Command* g = Find(s, "grasp");
    ASSERT_TRUE(g != nullptr && g->grasp);
    const int o = ws.ObjectIndex(s.moving);
    // The part where it is picked: as the file puts it (each moving part of
    // Huber's plan moves once, from where it lies).
    const geometry::PartGeometry part = geometry::PartGeometry::FromObject(ws.objects[static_cast<std::size_t>(o)]);
    const kinematics::Pose& pick = ws.objects[static_cast<std::size_t>(o)].world_T_object;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const geometry::TriangleMesh& mesh : part.solids())
      for (const Eigen::Vector3d& v : mesh.vertices) {
        lo = std::min(lo, (pick * v).z());
        hi = std::max(hi, (pick * v).z());
      }
    ASSERT_EQ(g->grasp->features.size(), 2u);
    for (const Grasp::Contact& c : g->grasp->features) {
      EXPECT_GE(c.position.z(), (lo + hi) / 2 - 1e-6 * (hi - lo)) << c.feature << " held at " << c.position.z() << " on a part from " << lo << " to " << hi;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
}

TEST(Refine, AmountsAreHoleDepthsAndThreadRotationsAreWidthOverPitch) {
  const Workspace ws = LoadWorkspace("examples/huber.yaml");
  planner::PlanResult plan;
  const Refinement r = RefineFile(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  int inserts = 0, threads = 0;
  for (const Step& s : r.steps) {
    const planner::GoalChoice& g = plan.goals[static_cast<std::size_t>(s.task)];
    if (const Command* c = Find(s, "insert")) {
      const Feature& hole = F(ws, g.mating[0].second);
      EXPECT_NEAR(c->amount, hole.depth, 1e-12);
      ++inserts;
    }
    if (const Command* c = Find(s, "thread")) {
      const Feature& u = F(ws, g.mating[0].first);
      const Feature& v = F(ws, g.mating[0].second);
      EXPECT_NEAR(c->amount, std::min(u.width, v.width) / std::max(u.pitch, v.pitch) * 360, 1e-9);
      ++threads;
    }
  }
  EXPECT_EQ(inserts, 1);
  EXPECT_EQ(threads, 2);
}

TEST(Refine, DoubleInsertAmountIsTheSmallerDepth) {
  const Workspace ws = LoadWorkspace("examples/torras.yaml");
  planner::PlanResult plan;
  const Refinement r = RefineFile(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  int doubles = 0;
  for (const Step& s : r.steps) {
    const planner::GoalChoice& g = plan.goals[static_cast<std::size_t>(s.task)];
    const Command* c = Find(s, "double-insert");
    if (!c) continue;
    ++doubles;
    EXPECT_EQ(c->axes.size(), 2u);
    EXPECT_NEAR(c->amount, std::min(F(ws, g.mating[0].second).depth, F(ws, g.mating[1].second).depth), 1e-12);
    // Both pairs opposed.
    EXPECT_EQ(std::count_if(s.commands.begin(), s.commands.end(), [](const Command& x) { return x.command == "oppose"; }), 2);
  }
  EXPECT_GT(doubles, 0);
}

// The solve of a step's relations is one function, which Refine and the
// viewer's freedom arrows (src/view.cpp) both call: solved again from the
// step's own final pose with the fixed plate held where it stands, each of
// Torras's steps gives back its pose, its freedom and its motions.
TEST(Refine, SolvingAStepsRelationsAgainGivesItsPoseAndFreedom) {
  const Workspace ws = LoadWorkspace("examples/torras.yaml");
  planner::PlanResult plan;
  const Refinement r = RefineFile(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  const int plate = ws.ObjectIndex("part-h");
  ASSERT_EQ(r.steps.size(), 3u);
  for (const Step& s : r.steps) {
    ASSERT_EQ(s.stationary, "part-h");
    const RelationSolution again = SolveStepRelations(ws, ws.ObjectIndex(s.moving), s.world_T_moving, plate,
                                                      ws.objects[static_cast<std::size_t>(plate)].world_T_object, s.relations);
    ASSERT_TRUE(again.ok) << again.error;
    EXPECT_EQ(again.status, s.solve_status);
    EXPECT_EQ(again.dof, s.dof);
    EXPECT_LT((again.world_T_moving.matrix() - s.world_T_moving.matrix()).cwiseAbs().maxCoeff(), 1e-6);
    std::vector<std::string> motions;
    for (const solver::FreeMotion& f : again.free_motions) motions.push_back(f.description);
    EXPECT_EQ(motions, s.free_motions);
  }
  // From elsewhere (the part a little off its place) the relations bring it back.
  const Step& s = r.steps.front();
  kinematics::Pose off = s.world_T_moving;
  off.translation() += Eigen::Vector3d(0.01, -0.02, 0.03);
  const RelationSolution back = SolveStepRelations(ws, ws.ObjectIndex(s.moving), off, plate,
                                                   ws.objects[static_cast<std::size_t>(plate)].world_T_object, s.relations);
  ASSERT_TRUE(back.ok) << back.error;
  EXPECT_EQ(back.status, "solved");
  EXPECT_LT((back.world_T_moving.translation() - s.world_T_moving.translation()).norm(), 1e-6);
}

TEST(Refine, NoCommandCarriesAFixedPart) {
  for (const char* file : {"examples/huber.yaml", "examples/torras.yaml"}) {
    const Workspace ws = LoadWorkspace(file);
    planner::PlanResult plan;
    const Refinement r = RefineFile(ws, plan);
    ASSERT_TRUE(r.ok) << r.reason;
    for (const Step& s : r.steps) {
      for (const std::string& o : s.carried) EXPECT_FALSE(ws.FindObject(o)->fixed) << file << ": " << o;
      for (const Command& c : s.commands)
        if (!c.object.empty()) {
          EXPECT_FALSE(ws.FindObject(c.object)->fixed) << file << ": " << c.command;
        }
    }
  }
}

constexpr const char* kBoltInBlock = R"(tenon: 1
units: mm
objects:
  block:
    size: [60, 40, 30]
    fixed: true
    pose: {position: [0, 0, 15], rotation: [0.7071067811865476, 0.7071067811865476, 0, 0]}
    features:
      tapped:
        type: thread
        internal: true
        diameter: 8
        width: 12
        pitch: 1.25
        center: [0, 0, 15]
        normal: h-axis
  bolt:
    shape: rod
    size: [40, 8, 8]
    pose: {position: [100, 0, 4]}
    features:
      shank:
        type: thread
        internal: false
        diameter: 8
        width: 12
        pitch: 1.25
        center: [20, 0, 0]
        normal: l-axis
      head:
        type: cylindrical-surface
        diameter: 13
        height: 5
        center: [-20, 0, 0]
        normal: neg-l-axis
tasks:
  - thread block with bolt
)";

TEST(Refine, FixedBlockIsNeverMovedOrTurnedTheBoltTurns) {
  const Workspace ws = ParseWorkspace(kBoltInBlock, "bolt.yaml", ".");
  planner::PlanResult plan;
  const Refinement r = RefineFile(ws, plan);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.steps.size(), 1u);
  const Step& s = r.steps[0];
  EXPECT_EQ(s.moving, "bolt");
  EXPECT_EQ(s.stationary, "block");
  // The block is fixed with its thread's normal along -Y: the Z subgoal is relaxed.
  EXPECT_EQ(s.subgoals[1].status, "relaxed");
  EXPECT_NE(s.subgoals[1].note.find("block is fixed"), std::string::npos);
  const Command* t = Find(s, "thread");
  ASSERT_NE(t, nullptr);
  EXPECT_NEAR(t->amount, 12 / 1.25 * 360, 1e-9);
  for (const Command& c : s.commands) EXPECT_NE(c.object, "block");
  // The bolt's thread ends opposed to the block's, on its axis.
  const Eigen::Vector3d block_n = ws.objects[0].world_T_object.linear() * ws.objects[0].features[0].normal;
  const Eigen::Vector3d bolt_n = s.world_T_moving.linear() * ws.objects[1].features[0].normal;
  EXPECT_NEAR(block_n.dot(bolt_n), -1, 1e-6);
  // The grasp is on the head, never on the thread.
  const Command& g = s.commands.front();
  ASSERT_TRUE(g.grasp);
  for (const auto& f : g.grasp->features) EXPECT_EQ(f.feature, "bolt.head");
}

TEST(Refine, TighterClearanceGivesHigherComplianceMeasure) {
  auto measure = [](double peg) {
    const std::string text = std::string(R"(tenon: 1
objects:
  plate:
    size: [50, 50, 10]
    features:
      hole: {type: cylindrical-hole, diameter: 10, depth: 10, center: [0, 0, 5], normal: h-axis, chamfer: 0.5}
  peg:
    shape: rod
    size: [30, 12, 12]
    pose: {position: [60, 0, 6]}
    features:
      tip: {type: cylindrical-shaft, diameter: )") + std::to_string(peg) + R"(, height: 20, center: [15, 0, 0], normal: l-axis}
      collar: {type: cylindrical-surface, diameter: 12, height: 10, center: [-15, 0, 0], normal: neg-l-axis}
robot:
  accuracy: {position: 0.1, angle: 0.1}
tasks:
  - fit peg into plate
)";
    const Workspace ws = ParseWorkspace(text, "peg.yaml", ".");
    planner::PlanResult plan;
    const Refinement r = RefineFile(ws, plan);
    EXPECT_TRUE(r.ok) << r.reason;
    return r.steps.at(0).compliance.measure;
  };
  EXPECT_GT(measure(9.99), measure(9.9));
  EXPECT_GT(measure(9.9), measure(9.5));
}

TEST(Refine, MassDefaultsToSteelInTheFileUnit) {
  Object o;
  o.volume = 1000;  // 1 cm^3 in mm
  EXPECT_NEAR(Mass(o, "mm"), 7.85e-3, 1e-12);
  EXPECT_NEAR(Mass(o, ""), 7.85e-3, 1e-12);
  EXPECT_NEAR(Mass(o, "cm"), 7.85, 1e-9);
  EXPECT_NEAR(Mass(o, "CM"), 7.85, 1e-9);
  EXPECT_NEAR(Mass(o, "centimetres"), 7.85, 1e-9);
  EXPECT_NEAR(Mass(o, "furlongs"), 7.85e-3, 1e-12);  // read as mm, and warned of by the loader
  o.mass = 2.5;
  EXPECT_EQ(Mass(o, "mm"), 2.5);
}


constexpr const char* kTwoHoles = R"(tenon: 1
units: mm
objects:
  plate:
    size: [80, 50, 10]
    fixed: true
    features:
      near: {type: cylindrical-hole, diameter: 10, depth: 10, center: [-20, 0, 5], normal: h-axis, chamfer: CHAMFER_NEAR}
      far: {type: cylindrical-hole, diameter: 10, depth: 10, center: [20, 0, 5], normal: h-axis, chamfer: CHAMFER_FAR}
  peg:
    shape: rod
    size: [30, 12, 12]
    pose: {position: [100, 0, 6]}
    features:
      tip: {type: cylindrical-shaft, diameter: 9.98, height: 20, center: [15, 0, 0], normal: l-axis}
      collar: {type: cylindrical-surface, diameter: 12, height: 10, center: [-15, 0, 0], normal: neg-l-axis}
robot:
  accuracy: {position: 0.5, angle: 0.1}
COMPLIANCEtasks:
  - fit peg into plate
)";

// An uncompliant wrist: every compliance range a single, stiff value.
constexpr const char* kStiff =
    "  compliance: {lateral: [0.001, 0.001], axial: [0.001, 0.001], angular: [1.0e-6, 1.0e-6], center: [0, 0]}\n";

std::string TwoHoles(const std::string& near, const std::string& far, const std::string& compliance = "") {
  std::string text = kTwoHoles;
  text.replace(text.find("COMPLIANCE"), 10, compliance);
  text.replace(text.find("CHAMFER_NEAR"), 12, near);
  text.replace(text.find("CHAMFER_FAR"), 11, far);
  return text;
}

planner::PlanResult PlanWithCommands(const Workspace& ws) {
  planner::FixedAnswerer yes(true);
  CommandsValidator validator(ws);
  planner::PlanOptions po;
  po.answerer = &yes;
  po.validator = &validator;
  return planner::Plan(ws, po);
}

TEST(CommandsValidator, AnUncompliantWristWithErrorBeyondTheChamferIsInfeasibleNamingTheStep) {
  // Both holes have a chamfer of 0.2 < the error 0.5: no insertion, the
  // plan is infeasible and the reason names the step and the features.
  const Workspace ws = ParseWorkspace(TwoHoles("0.2", "0.2", kStiff), "two.yaml", ".");
  const planner::PlanResult plan = PlanWithCommands(ws);
  EXPECT_EQ(plan.status, planner::PlanStatus::kInfeasible);
  EXPECT_NE(plan.explanation.find("step 1 (task 1: fit peg into plate)"), std::string::npos) << plan.explanation;
  EXPECT_NE(plan.explanation.find("lands on the rim"), std::string::npos) << plan.explanation;
  EXPECT_NE(plan.explanation.find("plate.near"), std::string::npos) << plan.explanation;
  EXPECT_NE(plan.explanation.find("plate.far"), std::string::npos) << plan.explanation;
  // Without the validator the rules alone plan it.
  planner::PlanResult rules_only;
  const Refinement r = RefineFile(ws, rules_only);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, 0);
  EXPECT_EQ(r.failed_what, "insertion");
}

TEST(CommandsValidator, TheSearchTakesTheOtherHoleWhenOneCannotBeInserted) {
  // Whichever hole the rules prefer, only the one with the wide chamfer can
  // take the peg: the validator's nogood sends the search to it.
  for (const auto& [near, far, want] : {std::tuple{"0.2", "1.0", "plate.far"}, std::tuple{"1.0", "0.2", "plate.near"}}) {
    const Workspace ws = ParseWorkspace(TwoHoles(near, far), "two.yaml", ".");
    const planner::PlanResult plan = PlanWithCommands(ws);
    ASSERT_EQ(plan.status, planner::PlanStatus::kPlanned) << plan.explanation;
    EXPECT_EQ(plan.goals[0].mating_names[0].second, want);
    const Refinement r = Refine(ws, plan);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_TRUE(r.steps[0].compliance.wedging_free);
    EXPECT_TRUE(r.steps[0].compliance.jamming_free);
  }
}

}  // namespace
}  // namespace tenon::commands
