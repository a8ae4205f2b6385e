// The simulated execution and the strategic repairs (docs/execution.md): the
// acceptance cases of the execution issue, and the invariant after every
// event of many seeded runs.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/commands/json.hpp"
#include "tenon/execution/executor.hpp"
#include "tenon/execution/faults.hpp"
#include "tenon/motion/motion.hpp"
#include "tenon/planner/questions.hpp"
#include "instances.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::execution {
namespace {

using kinematics::Pose;

/// A workspace with its solid model and a prepared executor, as `tenon
/// execute --answers no` builds them.
struct Fixture {
  explicit Fixture(const std::string& file) : ws(LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/" + file)), model(ws),
                                                 answerer(model), no(false) {
    chain.Add(&answerer);
    chain.Add(&no);
    planner::PlanOptions options;
    options.answerer = &chain;
    executor = std::make_unique<Executor>(ws, &model, options);
    std::string reason;
    prepared = executor->Prepare(reason);
  }
  std::vector<Fault> Faults(const std::string& yaml) { return ParseFaults(yaml, "faults.yaml", executor->Scope()); }
  Workspace ws;
  assembly::GeometricModel model;
  assembly::GeometryAnswerer answerer;
  planner::FixedAnswerer no;
  planner::ChainAnswerer chain;
  std::unique_ptr<Executor> executor;
  bool prepared = false;
};

/// Runs with the invariant checked after every event.
RunResult Checked(const Fixture& f, ExecuteOptions options) {
  const WorldState initial = InitialWorld(f.ws);
  std::vector<std::string> problems;
  std::size_t events = 0;
  options.on_event = [&](const WorldState& w, const std::vector<Event>& log) {
    ++events;
    EXPECT_EQ(log.size(), events) << "an event was not reported";
    for (const std::string& p : CheckWorld(f.ws, w, initial, &f.model)) problems.push_back("after event " + std::to_string(log.size()) + " (" + log.back().command + "): " + p);
  };
  RunResult run = f.executor->Run(options);
  for (const std::string& p : CheckLog(run.events, run.executed)) problems.push_back("log: " + p);
  EXPECT_TRUE(problems.empty()) << problems.front();
  return run;
}

const Event* Find(const RunResult& run, const std::string& command, const std::string& result) {
  for (const Event& e : run.events)
    if (e.command == command && e.feedback.result == result) return &e;
  return nullptr;
}

TEST(Execution, HuberRunsCleanWithoutFaults) {
  Fixture f("examples/huber.yaml");
  ASSERT_TRUE(f.prepared);
  const RunResult run = Checked(f, {});
  EXPECT_TRUE(run.assembled) << run.reason;
  EXPECT_EQ(run.repairs, 0);
  EXPECT_EQ(run.executed, 3);
  // Every part ends mated in one group.
  for (std::size_t o = 0; o < f.ws.objects.size(); ++o) EXPECT_EQ(run.world.group[o], run.world.group[0]);
  // A threading reports the rotation asked and a travel and torque.
  const Event* thread = Find(run, "thread", "success");
  ASSERT_NE(thread, nullptr);
  EXPECT_GT(*thread->feedback.rotation, 0);
  EXPECT_GT(*thread->feedback.travel, 0);
  EXPECT_GT(*thread->feedback.torque, 0);
}

TEST(Execution, HuberJamAtStepOneEndsAssembledAfterAnExplainedRepair) {
  Fixture f("examples/huber.yaml");
  ASSERT_TRUE(f.prepared);
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 1, command: insert, fault: jam}\n");
  const RunResult run = Checked(f, options);
  EXPECT_TRUE(run.assembled) << run.reason;
  const Event* jam = Find(run, "insert", "failure");
  ASSERT_NE(jam, nullptr);
  EXPECT_EQ(jam->step, 1);
  EXPECT_EQ(jam->feedback.fault, "jam");
  ASSERT_TRUE(jam->feedback.inserted);
  EXPECT_GT(*jam->feedback.inserted, 0);
  EXPECT_LT(*jam->feedback.inserted, f.executor->initial_steps()[0].commands.back().amount + 10);
  EXPECT_NE(jam->repair.find("more compliance"), std::string::npos) << jam->repair;
  // The part is backed out before the retry.
  const auto at = std::find_if(run.events.begin(), run.events.end(), [&](const Event& e) { return &e == jam; });
  ASSERT_NE(at + 1, run.events.end());
  EXPECT_EQ((at + 1)->command, "back-out");
  EXPECT_EQ(run.repairs, 1);
  EXPECT_EQ(run.replans, 0);
}

TEST(Execution, HuberPersistentJamMakesThePairANogoodAndTheNextCandidateIsTaken) {
  Fixture f("examples/huber.yaml");
  ASSERT_TRUE(f.prepared);
  const MatingPair before = f.executor->initial_plan().goals[0].mating[0];
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 1, command: insert, fault: jam, persistent: true}\n");
  const RunResult run = Checked(f, options);
  EXPECT_GE(run.replans, 1);
  ASSERT_NE(Find(run, "replan", "success"), nullptr);
  if (run.assembled) {
    const MatingPair after = run.plan.goals[0].mating[0];
    EXPECT_FALSE(after.first == before.first && after.second == before.second) << "the jammed pair was used again";
  } else {
    EXPECT_NE(run.reason.find("step 1"), std::string::npos) << run.reason;
  }
}

TEST(Execution, ADroppedPartIsRegraspedWhereItLies) {
  Fixture f("examples/huber.yaml");
  ASSERT_TRUE(f.prepared);
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 2, command: move, fault: drop}\n");
  const RunResult run = Checked(f, options);
  EXPECT_TRUE(run.assembled) << run.reason;
  const auto drop = std::find_if(run.events.begin(), run.events.end(), [](const Event& e) { return e.feedback.result == "dropped"; });
  ASSERT_NE(drop, run.events.end());
  EXPECT_EQ(drop->step, 2);
  ASSERT_TRUE(drop->feedback.landed);
  EXPECT_NE(drop->repair.find("re-grasp"), std::string::npos);
  // It came to rest on the table: its box's lowest corner at the table.
  const int o = f.ws.ObjectIndex(drop->object);
  const Object& obj = f.ws.objects[static_cast<std::size_t>(o)];
  double lowest = 1e300;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1 ? 0.5 : -0.5) * obj.size.x(), (i & 2 ? 0.5 : -0.5) * obj.size.y(), (i & 4 ? 0.5 : -0.5) * obj.size.z());
    lowest = std::min(lowest, (*drop->feedback.landed * c).z());
  }
  EXPECT_NEAR(lowest, InitialWorld(f.ws).table_height, 1e-9);
  // The next event grasps the same part again.
  ASSERT_NE(drop + 1, run.events.end());
  EXPECT_EQ((drop + 1)->command, "grasp");
  EXPECT_EQ((drop + 1)->object, drop->object);
  EXPECT_EQ((drop + 1)->feedback.result, "success");
}

TEST(Execution, TorrasFailedInsertionMovesToAnotherHoleAndKeepsTheOtherSteps) {
  Fixture f("examples/torras.yaml");
  ASSERT_TRUE(f.prepared);
  const planner::PlanResult& first = f.executor->initial_plan();
  ASSERT_EQ(first.sequence.size(), 3u);
  const int last = first.sequence[2];
  const MatingPair failed = first.goals[static_cast<std::size_t>(last)].mating[0];
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 3, command: double-insert, fault: jam, persistent: true}\n");
  const RunResult run = Checked(f, options);
  ASSERT_TRUE(run.assembled) << run.reason;
  EXPECT_GE(run.replans, 1);
  // The other two steps are kept, in order, with their choices.
  EXPECT_EQ(run.plan.sequence, first.sequence);
  for (int i = 0; i < 2; ++i) {
    const int t = first.sequence[static_cast<std::size_t>(i)];
    EXPECT_EQ(run.plan.goals[static_cast<std::size_t>(t)].mating_names, first.goals[static_cast<std::size_t>(t)].mating_names);
  }
  // The failed peg went into another hole.
  bool moved = false;
  for (const MatingPair& p : run.plan.goals[static_cast<std::size_t>(last)].mating) {
    EXPECT_FALSE(p.first == failed.first && p.second == failed.second) << "the failed pair was used again";
    if (p.first == failed.first) moved = !(p.second == failed.second);
  }
  EXPECT_TRUE(moved);
}

TEST(Execution, AFaultWithNoAlternativeEndsWithTheReason) {
  Fixture f("examples/torras.yaml");
  ASSERT_TRUE(f.prepared);
  const planner::PlanResult& first = f.executor->initial_plan();
  const int last = first.sequence[2];
  // Block the hole the last part needs: the holes left free are the two it
  // uses, so with one blocked no placement of it remains.
  const std::string hole = first.goals[static_cast<std::size_t>(last)].mating_names[0].second;
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 3, fault: blocked-feature, feature: " + hole + "}\n");
  const RunResult run = Checked(f, options);
  EXPECT_FALSE(run.assembled);
  EXPECT_NE(run.reason.find("step 3"), std::string::npos) << run.reason;
  EXPECT_NE(run.reason.find(hole), std::string::npos) << run.reason;
  EXPECT_NE(run.reason.find("no alternative"), std::string::npos) << run.reason;
  EXPECT_EQ(run.executed, 2);
}

TEST(Execution, WithoutReplanningTheFirstFailureEndsTheRun) {
  Fixture f("examples/huber.yaml");
  ASSERT_TRUE(f.prepared);
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 1, command: insert, fault: jam}\n");
  options.replan = false;
  const RunResult run = Checked(f, options);
  EXPECT_FALSE(run.assembled);
  EXPECT_EQ(run.repairs, 0);
  EXPECT_NE(run.reason.find("no replanning"), std::string::npos);
}

TEST(Execution, SameSeedSameRun) {
  Fixture f("examples/huber.yaml");
  ASSERT_TRUE(f.prepared);
  ExecuteOptions options;
  options.fault_rate = 0.2;
  options.seed = 42;
  const RunResult a = f.executor->Run(options), b = f.executor->Run(options);
  EXPECT_EQ(RunJson(f.ws, a, "{}"), RunJson(f.ws, b, "{}"));
  options.seed = 43;
  const RunResult c = f.executor->Run(options);
  EXPECT_NE(RunJson(f.ws, a, "{}"), RunJson(f.ws, c, "{}")) << "the seed changes nothing";
}

TEST(Execution, TheInvariantHoldsAfterEveryEventOfManySeededRuns) {
  int runs = 0, assembled = 0, failures = 0;
  for (const char* file : {"examples/huber.yaml", "examples/torras.yaml", "examples/arbib.yaml"}) {
    Fixture f(file);
    ASSERT_TRUE(f.prepared) << file;
    for (double rate : {0.01, 0.05, 0.2})
      for (std::uint64_t seed = 1; seed <= 150; ++seed) {
        ExecuteOptions options;
        options.fault_rate = rate;
        options.seed = seed;
        const RunResult run = Checked(f, options);
        ++runs;
        assembled += run.assembled;
        failures += run.failures;
        if (!run.assembled) EXPECT_FALSE(run.reason.empty());
        if (HasFailure()) return;
      }
  }
  EXPECT_EQ(runs, 1350);
  EXPECT_GT(failures, 0) << "no fault was injected";
  EXPECT_GT(assembled, 0);
}

TEST(World, TheSolidInvariantTellsAPegInItsHoleFromAPartPushedIntoAnother) {
  {
    Fixture f("examples/torras.yaml");
    ASSERT_TRUE(f.prepared);
    const WorldState initial = InitialWorld(f.ws);
    // The assembled world, each part in a group of its own: every peg sits
    // in its hole. The boxes overlap there; the solids share nothing.
    const RunResult run = f.executor->Run({});
    ASSERT_TRUE(run.assembled);
    WorldState w = run.world;
    for (std::size_t o = 0; o < w.group.size(); ++o) {
      w.group[o] = static_cast<int>(o);
      w.place[o] = Place::kTable;
    }
    EXPECT_FALSE(CheckWorld(f.ws, w, initial).empty()) << "the box bound takes a peg in its hole for a collision";
    const auto solid = CheckWorld(f.ws, w, initial, &f.model);
    EXPECT_TRUE(solid.empty()) << solid.front();
  }
  // The held part pushed into the middle of the part it is being mated to:
  // the box bound leaves that pair out from the approach on, the solid
  // model does not.
  Workspace ws;
  Object a, b;
  a.name = "block";
  b.name = "cube";
  a.size = Eigen::Vector3d(4, 4, 4);
  b.size = Eigen::Vector3d(1, 1, 1);
  b.world_T_object.translation() = Eigen::Vector3d(10, 0, 0);
  ws.objects = {a, b};
  const assembly::GeometricModel model(ws, false);
  const WorldState initial = InitialWorld(ws);
  WorldState w = initial;
  w.world_T_object[1].translation() = Eigen::Vector3d(0.5, 0, 0);
  w.held = 1;
  w.mating_with = 0;
  w.place[1] = Place::kHeld;
  EXPECT_TRUE(CheckWorld(ws, w, initial).empty());
  const auto pushed = CheckWorld(ws, w, initial, &model);
  ASSERT_EQ(pushed.size(), 1u);
  EXPECT_NE(pushed[0].find("block and cube interpenetrate"), std::string::npos) << pushed[0];
  // Moved out to touch its face: nothing shared.
  w.world_T_object[1].translation() = Eigen::Vector3d(2.5, 0, 0);
  EXPECT_TRUE(CheckWorld(ws, w, initial, &model).empty());
}

/// The robot's joint path of a step as the held part's poses, densely (FK
/// of the linearly interpolated joints, as the motion room moves the arm).
std::vector<Eigen::Vector3d> DensePath(const Workspace& ws, const motion::StepPath& path) {
  const std::optional<motion::RobotModel> robot = motion::MakeRobot(ws);
  const Pose tool_T_part = robot->arm.WorldTTool(path.path.front()).inverse() * path.held.front();
  std::vector<Eigen::Vector3d> out;
  for (std::size_t j = 0; j + 1 < path.path.size(); ++j)
    for (int i = 0; i <= 40000; ++i)
      out.push_back((robot->arm.WorldTTool(path.path[j] + (i / 40000.0) * (path.path[j + 1] - path.path[j])) * tool_T_part).translation());
  return out;
}
double Nearest(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p) {
  double best = 1e300;
  for (const auto& q : points) best = std::min(best, (q - p).norm());
  return best;
}

TEST(Execution, WithAnArmTheStepsFollowTheRobotsPaths) {
  Fixture f("tests/data/motion/cell.yaml");
  ASSERT_TRUE(f.prepared);
  ASSERT_TRUE(f.executor->has_robot());
  ASSERT_EQ(f.executor->initial_paths().size(), f.executor->initial_steps().size());
  for (const motion::StepPath& p : f.executor->initial_paths()) ASSERT_TRUE(p.ok) << p.reason;
  const RunResult run = Checked(f, {});
  EXPECT_TRUE(run.assembled) << run.reason;
  EXPECT_EQ(run.paths.size(), run.steps.size());
  EXPECT_EQ(run.paths_planned, 0) << "the world matched every step's scene";
}

TEST(Execution, AnObstacleOnTheRobotsPathStopsTheSweepBeforeItAndTheRealRemainderIsReturned) {
  Fixture f("tests/data/motion/cell.yaml");
  ASSERT_TRUE(f.prepared);
  const motion::StepPath& path = f.executor->initial_paths()[0];
  ASSERT_GE(path.path.size(), 3u);
  // An obstacle at the held part's origin halfway along the path's last
  // joint segment (off the chord between its waypoints: the arm moves in
  // joint space).
  const std::optional<motion::RobotModel> robot = motion::MakeRobot(f.ws);
  const Pose tool_T_part = robot->arm.WorldTTool(path.path.front()).inverse() * path.held.front();
  const std::size_t last = path.path.size() - 2;
  const Eigen::Vector3d at =
      (robot->arm.WorldTTool(0.5 * (path.path[last] + path.path[last + 1])) * tool_T_part).translation();
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 1, command: path, fault: obstacle, object: crate, pose: {position: [" + std::to_string(at.x()) +
                            ", " + std::to_string(at.y()) + ", " + std::to_string(at.z()) + "]}}\n");
  const RunResult run = Checked(f, options);
  const Event* stop = Find(run, "oppose", "pose-not-achieved");
  ASSERT_NE(stop, nullptr);
  ASSERT_TRUE(stop->feedback.pose);
  // Stopped on the path, short of the obstacle, with the part's box clear of it.
  const std::vector<Eigen::Vector3d> dense = DensePath(f.ws, path);
  EXPECT_LT(Nearest(dense, stop->feedback.pose->translation()), 1e-2);
  // Not on the chord between the waypoints' poses.
  const Eigen::Vector3d a = path.held[last].translation(), b = path.held[last + 1].translation();
  const Eigen::Vector3d p = stop->feedback.pose->translation();
  const double along = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  EXPECT_GT((a + along * (b - a) - p).norm(), 1.0) << "the part went along the chord, not the arm's motion";
  const Eigen::Vector3d local = stop->feedback.pose->inverse() * at;
  const Eigen::Vector3d half = f.ws.objects[static_cast<std::size_t>(f.ws.ObjectIndex("peg-a"))].size / 2;
  EXPECT_FALSE((local.cwiseAbs().array() <= half.array()).all()) << "stopped inside the obstacle";
  EXPECT_LT((stop->feedback.pose->translation() - at).norm(), half.norm() + 20) << "stopped far before the obstacle";
  // The unexecuted segment: from where it stopped, along the rest of the
  // path, to its end; in joint space too.
  const auto& seg = stop->feedback.unexecuted;
  ASSERT_GE(seg.size(), 2u);
  EXPECT_TRUE(seg.front().isApprox(stop->feedback.pose->translation(), 1e-12));
  EXPECT_TRUE(seg.back().isApprox(path.held.back().translation(), 1e-9));
  for (std::size_t i = 1; i + 1 < seg.size(); ++i) EXPECT_LT(Nearest(dense, seg[i]), 1e-6);
  ASSERT_EQ(stop->feedback.unexecuted_joints.size(), seg.size());
  EXPECT_TRUE(stop->feedback.unexecuted_joints.back().isApprox(path.path.back(), 1e-12));
  // The motion goes on from there; the run ends assembled.
  EXPECT_EQ(stop->repair_kind, "another-path");
  EXPECT_TRUE(run.assembled) << run.reason;
}

TEST(Execution, AnObstacleOffTheRobotsPathDoesNotStopIt) {
  Fixture f("tests/data/motion/cell.yaml");
  ASSERT_TRUE(f.prepared);
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 1, command: path, fault: obstacle, object: crate, pose: {position: [0, 0, -1000]}}\n");
  const RunResult run = Checked(f, options);
  EXPECT_TRUE(run.assembled) << run.reason;
  EXPECT_EQ(run.failures, 0);
  EXPECT_EQ(Find(run, "oppose", "pose-not-achieved"), nullptr);
}

TEST(Execution, APartDroppedOnTheRobotsPathFallsFromItsPointOfThePath) {
  Fixture f("tests/data/motion/cell.yaml");
  ASSERT_TRUE(f.prepared);
  ExecuteOptions options;
  options.faults = f.Faults("- {step: 1, command: move, fault: drop}\n");
  const RunResult run = Checked(f, options);
  const Event* drop = Find(run, "oppose", "dropped");
  ASSERT_NE(drop, nullptr);
  ASSERT_TRUE(drop->feedback.fell_from && drop->feedback.landed);
  const motion::StepPath& path = f.executor->initial_paths()[0];
  EXPECT_LT(Nearest(DensePath(f.ws, path), drop->feedback.fell_from->translation()), 1e-2);
  // It lands below that point (moved along +x only if something is there).
  EXPECT_NEAR(drop->feedback.landed->translation().y(), drop->feedback.fell_from->translation().y(), 1e-9);
  EXPECT_GE(drop->feedback.landed->translation().x(), drop->feedback.fell_from->translation().x() - 1e-9);
  EXPECT_LT(drop->feedback.landed->translation().z(), drop->feedback.fell_from->translation().z());
  // Re-grasped where it lies, on a path planned from there.
  EXPECT_EQ(drop->repair_kind, "regrasp-dropped");
  EXPECT_GE(run.paths_planned, 1);
  EXPECT_TRUE(run.assembled) << run.reason;
}

/// The execution benchmark's randomised pegs and plates,
/// ManyTasks(tasks, 7 tasks, seed 7) with chamfered holes, solid model off,
/// and an executor prepared on them.
struct PegsAndPlates {
  // Holes 3 apart, so that the fingers fit between the pegs.
  explicit PegsAndPlates(int tasks) : ws(instances::ManyTasks(tasks, 7 * tasks, 7, 3.0)), no(false) {
    for (Object& o : ws.objects)
      for (Feature& feature : o.features)
        if (IsHollow(feature.type)) feature.chamfer = 0.2;
    planner::PlanOptions plan_options;
    plan_options.answerer = &no;
    executor = std::make_unique<Executor>(ws, nullptr, plan_options);
    prepared = executor->Prepare(reason);
  }
  Workspace ws;
  planner::FixedAnswerer no;
  std::unique_ptr<Executor> executor;
  std::string reason;
  bool prepared = false;
};

// The executor refines with the commands' options it is given: the
// benchmark's pegs 0.2 apart leave no room for the fingers, which the
// default (the fingers' clearance on) says, and with the check left out
// (`tenon execute --no-finger-clearance`) the plan is refined.
TEST(Execution, TheFingersClearanceIsTheExecutorsCommandsOption) {
  Workspace ws = instances::ManyTasks(10, 70, 7);
  for (Object& o : ws.objects)
    for (Feature& feature : o.features)
      if (IsHollow(feature.type)) feature.chamfer = 0.2;
  planner::FixedAnswerer no(false);
  planner::PlanOptions plan_options;
  plan_options.answerer = &no;
  std::string reason;
  Executor checked(ws, nullptr, plan_options);
  EXPECT_FALSE(checked.Prepare(reason));
  EXPECT_NE(reason.find("fingers hit"), std::string::npos) << reason;
  commands::Options off;
  off.finger_clearance = false;
  Executor unchecked(ws, nullptr, plan_options, off);
  EXPECT_TRUE(unchecked.Prepare(reason)) << reason;
}

// A replan searches what is left: the executed steps are pinned, so the
// validator never turns down a plan for another choice of an executed task
// (before, a replan after step k could take one validation round for each
// other candidate of each executed task: benchmarks/README.md). Randomised
// pegs and plates (the execution benchmark's instance, its holes 3 apart so
// that the fingers fit between the pegs), solid model off.
TEST(Execution, AReplanKeepsTheExecutedStepsWithoutRejectedPlans) {
  PegsAndPlates f(10);
  ASSERT_TRUE(f.prepared) << f.reason;
  const Workspace& ws = f.ws;
  Executor& executor = *f.executor;
  const WorldState initial = InitialWorld(ws);
  int replans = 0, later = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    ExecuteOptions options;
    options.fault_rate = 0.2;
    options.seed = seed;
    std::vector<std::string> problems;
    options.on_event = [&](const WorldState& w, const std::vector<Event>&) {
      for (const std::string& p : CheckWorld(ws, w, initial)) problems.push_back(p);
    };
    const RunResult run = executor.Run(options);
    EXPECT_TRUE(problems.empty()) << "seed " << seed << ": " << problems.front();
    EXPECT_TRUE(CheckLog(run.events, run.executed).empty()) << "seed " << seed;
    replans += run.replans;
    for (const Event& e : run.events)
      if (e.command == "replan" && e.step > 1) ++later;
    if (run.replans == 0) continue;
    // The last replan's search: no nogood of an executed step's choice or order.
    for (const planner::Nogood& g : run.plan.nogoods) {
      EXPECT_EQ(g.reason.find("was executed with"), std::string::npos) << "seed " << seed << ": " << g.reason;
      EXPECT_EQ(g.reason.find("executed steps must come first"), std::string::npos) << "seed " << seed << ": " << g.reason;
    }
  }
  EXPECT_GT(later, 0) << "no replan after an executed step: the test checks nothing";
  EXPECT_GE(replans, later);
}

// A replan refines again only the steps that differ from those of the plan
// before (commands::RefineIncremental): the steps a run ends with are those
// of a full refinement of its final plan, after chains of replans.
TEST(Execution, AReplansIncrementalRefinementIsTheFullOne) {
  PegsAndPlates f(20);
  ASSERT_TRUE(f.prepared) << f.reason;
  const Workspace& ws = f.ws;
  Executor& executor = *f.executor;
  const commands::Solids solids(ws);
  commands::Options options;
  options.solids = &solids;
  int replans = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    ExecuteOptions run_options;
    run_options.fault_rate = 0.1;
    run_options.seed = seed;
    const RunResult run = executor.Run(run_options);
    if (run.replans == 0 || run.plan.status != planner::PlanStatus::kPlanned) continue;
    replans += run.replans;
    const commands::Refinement full = commands::Refine(ws, run.plan, options);
    ASSERT_TRUE(full.ok) << "seed " << seed << ": " << full.reason;
    EXPECT_EQ(commands::StepsJson(full.steps), commands::StepsJson(run.steps)) << "seed " << seed;
  }
  EXPECT_GT(replans, 0) << "no replan: the test checks nothing";
}

TEST(World, BoxesInterpenetrateOnlyWhenTheyOverlap) {
  Workspace ws;
  Object a, b;
  a.name = "a";
  b.name = "b";
  a.size = b.size = Eigen::Vector3d(2, 2, 2);
  ws.objects = {a, b};
  WorldState w = InitialWorld(ws);
  w.world_T_object[1].translation() = Eigen::Vector3d(1.5, 0, 0);
  EXPECT_TRUE(BoxesInterpenetrate(ws, w, 0, 1, 1e-6));
  w.world_T_object[1].translation() = Eigen::Vector3d(2.0, 0, 0);  // touching faces
  EXPECT_FALSE(BoxesInterpenetrate(ws, w, 0, 1, 1e-6));
  // Turned 45 degrees about z: the corner reaches sqrt(2) from its centre.
  w.world_T_object[1].linear() = Eigen::AngleAxisd(3.14159265358979 / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w.world_T_object[1].translation() = Eigen::Vector3d(2.3, 0, 0);
  EXPECT_TRUE(BoxesInterpenetrate(ws, w, 0, 1, 1e-6));
  w.world_T_object[1].translation() = Eigen::Vector3d(2.5, 0, 0);
  EXPECT_FALSE(BoxesInterpenetrate(ws, w, 0, 1, 1e-6));
}

TEST(World, CheckWorldFindsAPartInTwoPlacesAndAFeatureConsumedTwice) {
  Fixture f("examples/huber.yaml");
  WorldState w = InitialWorld(f.ws);
  const WorldState initial = w;
  EXPECT_TRUE(CheckWorld(f.ws, w, initial).empty());
  w.place[0] = Place::kHeld;  // held, yet the gripper is empty
  EXPECT_FALSE(CheckWorld(f.ws, w, initial).empty());
  w = initial;
  w.occupied = {FeatureId{0, 0}};
  w.consumed = {{FeatureId{0, 0}, 1}, {FeatureId{0, 0}, 2}};
  const auto problems = CheckWorld(f.ws, w, initial);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].find("consumed twice"), std::string::npos);
  w = initial;
  w.world_T_object[1] = w.world_T_object[0];  // two parts in one place
  w.place[1] = Place::kTable;
  const auto overlap = CheckWorld(f.ws, w, initial);
  ASSERT_EQ(overlap.size(), 1u);
  EXPECT_NE(overlap[0].find("interpenetrate"), std::string::npos) << overlap[0];
}

}  // namespace
}  // namespace tenon::execution
