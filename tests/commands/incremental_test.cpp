// RefineIncremental: the same result as Refine, field for field, on plans
// that differ from the one refined before as a replan's do (the steps
// before some position kept, the rest reordered, some on other features).

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "instances.hpp"
#include "tenon/commands/json.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::commands {
namespace {

/// The plan with every accessibility question answered `answer` (the
/// examples plan with yes, the randomised pegs and plates with no).
planner::PlanResult PlanOf(const Workspace& ws, bool answer) {
  planner::FixedAnswerer fixed(answer);
  planner::PlanOptions po;
  po.answerer = &fixed;
  planner::PlanResult plan = planner::Plan(ws, po);
  EXPECT_EQ(plan.status, planner::PlanStatus::kPlanned) << plan.explanation;
  return plan;
}

/// ManyTasks with chamfered holes, as the execution benchmark has them (a
/// peg the size of its hole needs a chamfer to go in).
Workspace Chamfered(Workspace ws) {
  for (Object& o : ws.objects)
    for (Feature& f : o.features)
      if (IsHollow(f.type)) f.chamfer = 0.2;
  return ws;
}

std::string PoseText(const kinematics::Pose& p) {
  std::string s;
  for (int i = 0; i < 16; ++i) s += std::to_string(p.matrix().data()[i]) + " ";
  return s;
}

bool SameRecord(const StepRecord& a, const StepRecord& b) {
  if (a.task != b.task || a.objects != b.objects || a.group_before != b.group_before || a.group_after != b.group_after || a.used != b.used ||
      a.used_added != b.used_added || a.grasp_evaluations != b.grasp_evaluations || a.compliance_evaluations != b.compliance_evaluations ||
      a.mating.size() != b.mating.size() || a.poses_before.size() != b.poses_before.size() || a.poses_after.size() != b.poses_after.size())
    return false;
  for (std::size_t i = 0; i < a.mating.size(); ++i)
    if (!(a.mating[i].first == b.mating[i].first && a.mating[i].second == b.mating[i].second)) return false;
  for (std::size_t i = 0; i < a.poses_before.size(); ++i)
    if (a.poses_before[i].matrix() != b.poses_before[i].matrix()) return false;
  for (std::size_t i = 0; i < a.poses_after.size(); ++i)
    if (a.poses_after[i].matrix() != b.poses_after[i].matrix()) return false;
  return true;
}

/// Every field of the two refinements but `reused`.
void ExpectSame(const Refinement& full, const Refinement& incremental, const std::string& what) {
  EXPECT_EQ(full.ok, incremental.ok) << what;
  EXPECT_EQ(full.reason, incremental.reason) << what;
  EXPECT_EQ(full.failed_step, incremental.failed_step) << what;
  EXPECT_EQ(full.failed_what, incremental.failed_what) << what;
  EXPECT_EQ(full.grasp_evaluations, incremental.grasp_evaluations) << what;
  EXPECT_EQ(full.compliance_evaluations, incremental.compliance_evaluations) << what;
  ASSERT_EQ(full.steps.size(), incremental.steps.size()) << what;
  EXPECT_EQ(StepsJson(full.steps), StepsJson(incremental.steps)) << what;
  // What the JSON rounds: the poses bit for bit.
  for (std::size_t i = 0; i < full.steps.size(); ++i)
    EXPECT_EQ(PoseText(full.steps[i].world_T_moving), PoseText(incremental.steps[i].world_T_moving)) << what << ", step " << i + 1;
  ASSERT_EQ(full.records.size(), incremental.records.size()) << what;
  for (std::size_t i = 0; i < full.records.size(); ++i) EXPECT_TRUE(SameRecord(full.records[i], incremental.records[i])) << what << ", record " << i + 1;
}

/// A plan like a replan's after `k` executed steps: the first `k` steps
/// kept, the rest shuffled, and about a third of those moved to another
/// feature of the stationary part of the same type and size that no other
/// goal uses.
planner::PlanResult Perturbed(const Workspace& ws, const planner::PlanResult& plan, std::mt19937_64& rng, std::size_t& k) {
  planner::PlanResult out = plan;
  k = std::uniform_int_distribution<std::size_t>(0, plan.sequence.size() - 1)(rng);
  std::shuffle(out.sequence.begin() + static_cast<std::ptrdiff_t>(k), out.sequence.end(), rng);
  for (std::size_t i = k; i < out.sequence.size(); ++i) {
    if (std::uniform_real_distribution<double>(0, 1)(rng) > 1.0 / 3) continue;
    planner::GoalChoice& goal = out.goals[static_cast<std::size_t>(out.sequence[i])];
    if (goal.mating.size() != 1) continue;
    const int stationary = ws.ObjectIndex(ws.tasks[static_cast<std::size_t>(goal.task)].second);
    MatingPair& pair = goal.mating[0];
    FeatureId& f = pair.first.object == stationary ? pair.first : pair.second;
    if (f.object != stationary) continue;
    const Object& o = ws.objects[static_cast<std::size_t>(stationary)];
    const Feature& now = o.features[static_cast<std::size_t>(f.feature)];
    std::vector<int> free;
    for (std::size_t j = 0; j < o.features.size(); ++j) {
      const Feature& c = o.features[j];
      if (static_cast<int>(j) == f.feature || c.type != now.type || c.diameter != now.diameter) continue;
      bool used = false;
      for (const planner::GoalChoice& g : out.goals)
        for (const MatingPair& p : g.mating)
          used = used || p.first == FeatureId{stationary, static_cast<int>(j)} || p.second == FeatureId{stationary, static_cast<int>(j)};
      if (!used) free.push_back(static_cast<int>(j));
    }
    if (!free.empty()) f.feature = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
  }
  return out;
}

/// Over `rounds` seeded plans, each refined incrementally from the
/// refinement before (a chain, as the replans of one run are) and in full.
void CheckChain(const Workspace& ws, bool answer, const Options& options, int rounds, std::uint64_t seed, int& reused) {
  const planner::PlanResult first = PlanOf(ws, answer);
  ASSERT_EQ(first.status, planner::PlanStatus::kPlanned);
  Refinement previous = Refine(ws, first, options);
  ASSERT_EQ(previous.records.size(), previous.steps.size());
  std::mt19937_64 rng(seed);
  planner::PlanResult plan = first;
  for (int round = 0; round < rounds; ++round) {
    std::size_t k = 0;
    plan = Perturbed(ws, plan, rng, k);
    const Refinement full = Refine(ws, plan, options);
    const Refinement incremental = RefineIncremental(ws, plan, previous, options);
    ExpectSame(full, incremental, ws.file + ", round " + std::to_string(round) + " (steps 1.." + std::to_string(k) + " kept)");
    EXPECT_EQ(full.reused, 0);
    // The steps kept, and refined before, are taken as they were.
    EXPECT_GE(incremental.reused, static_cast<int>(std::min(k, previous.steps.size()))) << ws.file << ", round " << round;
    reused += incremental.reused;
    previous = incremental;
  }
}

TEST(RefineIncremental, GivesRefinesResultOnManyReplanLikePlans) {
  const Workspace ws = Chamfered(instances::ManyTasks(20, 140, 7));
  // Its pegs start 0.2 apart, closer than any finger fits: the fingers'
  // clearance is left out (the test below has it).
  Options options;
  options.finger_clearance = false;
  int reused = 0;
  CheckChain(ws, false, options, 30, 11, reused);
  EXPECT_GT(reused, 0);
}

TEST(RefineIncremental, GivesRefinesResultOnTheExamples) {
  for (const char* file : {"examples/huber.yaml", "examples/torras.yaml", "examples/arbib.yaml"}) {
    const Workspace ws = LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/" + file);
    int reused = 0;
    CheckChain(ws, true, Options{}, 12, 5, reused);
  }
}

TEST(RefineIncremental, WithTheFingersClearanceEveryPartIsRead) {
  const Workspace ws = Chamfered(instances::ManyTasks(4, 28, 3));
  Options options;
  options.finger_clearance = true;
  const Solids solids(ws);
  options.solids = &solids;
  int reused = 0;
  CheckChain(ws, false, options, 4, 3, reused);
  const planner::PlanResult plan = PlanOf(ws, false);
  const Refinement full = Refine(ws, plan, options);
  for (const StepRecord& r : full.records) EXPECT_EQ(r.objects.size(), ws.objects.size());
}

}  // namespace
}  // namespace tenon::commands
