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

bool SamePairs(const std::vector<MatingPair>& a, const std::vector<MatingPair>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].first == b[i].first && a[i].second == b[i].second)) return false;
  return true;
}

bool SameRecord(const StepRecord& a, const StepRecord& b) {
  if (a.task != b.task || !SamePairs(a.mating, b.mating) || a.first_side != b.first_side || a.second_side != b.second_side ||
      a.moving != b.moving || a.stationary != b.stationary || a.used != b.used || a.used_added != b.used_added ||
      a.faces_begin != b.faces_begin || a.faces_end != b.faces_end || a.grasp_evaluations != b.grasp_evaluations ||
      a.compliance_evaluations != b.compliance_evaluations || a.fingers_checked != b.fingers_checked ||
      a.clearance_poses.size() != b.clearance_poses.size() || a.turn.has_value() != b.turn.has_value())
    return false;
  if (a.first_pose.matrix() != b.first_pose.matrix() || a.second_pose.matrix() != b.second_pose.matrix()) return false;
  if (a.turn && a.turn->matrix() != b.turn->matrix()) return false;
  if (a.clearance_region.isEmpty() != b.clearance_region.isEmpty() ||
      (!a.clearance_region.isEmpty() && (a.clearance_region.min() != b.clearance_region.min() || a.clearance_region.max() != b.clearance_region.max())))
    return false;
  for (std::size_t i = 0; i < a.clearance_poses.size(); ++i)
    if (a.clearance_poses[i].first != b.clearance_poses[i].first || a.clearance_poses[i].second.matrix() != b.clearance_poses[i].second.matrix())
      return false;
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

/// The stationary part's feature of `goal`'s single mating pair, or null.
FeatureId* StationaryFeature(const Workspace& ws, planner::GoalChoice& goal) {
  if (goal.mating.size() != 1) return nullptr;
  const int stationary = ws.ObjectIndex(ws.tasks[static_cast<std::size_t>(goal.task)].second);
  FeatureId& f = goal.mating[0].first.object == stationary ? goal.mating[0].first : goal.mating[0].second;
  return f.object == stationary ? &f : nullptr;
}

/// The features of `f`'s part of its type and size that no goal of `plan` uses.
std::vector<int> FreeAlike(const Workspace& ws, const planner::PlanResult& plan, FeatureId f) {
  const Object& o = ws.objects[static_cast<std::size_t>(f.object)];
  const Feature& now = o.features[static_cast<std::size_t>(f.feature)];
  std::vector<int> free;
  for (std::size_t j = 0; j < o.features.size(); ++j) {
    const Feature& c = o.features[j];
    if (static_cast<int>(j) == f.feature || c.type != now.type || c.diameter != now.diameter) continue;
    const FeatureId id{f.object, static_cast<int>(j)};
    bool used = false;
    for (const planner::GoalChoice& g : plan.goals)
      for (const MatingPair& p : g.mating) used = used || p.first == id || p.second == id;
    if (!used) free.push_back(static_cast<int>(j));
  }
  return free;
}

/// `plan` with step `j`'s stationary feature moved to the `choice`-th
/// (modulo their number) of FreeAlike, the order kept: a replan's failed
/// insertion moved to another hole. False when there is none.
bool MovedTo(const Workspace& ws, planner::PlanResult& plan, std::size_t j, std::size_t choice) {
  FeatureId* f = StationaryFeature(ws, plan.goals[static_cast<std::size_t>(plan.sequence[j])]);
  if (!f) return false;
  const std::vector<int> free = FreeAlike(ws, plan, *f);
  if (free.empty()) return false;
  f->feature = free[choice % free.size()];
  return true;
}

/// For every `stride`-th step j of `plan` whose stationary feature can be
/// moved (MovedTo): the plan with it moved, refined in full and from
/// `before`, the two the same (ExpectSame); then, when it refined,
/// `check(j, full, incremental)`. Returns how many steps were moved.
template <typename Check>
int EachStepMoved(const Workspace& ws, const planner::PlanResult& plan, const Refinement& before, const Options& options,
                  std::size_t stride, Check check) {
  int moved = 0;
  for (std::size_t j = 0; j < plan.sequence.size(); j += stride) {
    planner::PlanResult other = plan;
    if (!MovedTo(ws, other, j, j)) continue;
    ++moved;
    const Refinement full = Refine(ws, other, options);
    const Refinement incremental = RefineIncremental(ws, other, before, options);
    ExpectSame(full, incremental, "step " + std::to_string(j + 1) + " moved");
    if (full.ok) check(j, full, incremental);
  }
  return moved;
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
    FeatureId* f = StationaryFeature(ws, out.goals[static_cast<std::size_t>(out.sequence[i])]);
    if (!f) continue;
    const std::vector<int> free = FreeAlike(ws, out, *f);
    if (!free.empty()) f->feature = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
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

// With the fingers' clearance the grasp reads the parts near the fingers: a
// peg moved into another hole of the plate changes what the fingers of the
// later steps must clear (here a later grasp fails, or is another), and
// those steps are refined again: taken as they were, they would differ.
TEST(RefineIncremental, WithTheFingersClearanceThePartsNearTheFingersAreRead) {
  const Workspace ws = Chamfered(instances::ManyTasks(4, 28, 3));
  Options options;
  options.finger_clearance = true;
  const Solids solids(ws);
  options.solids = &solids;
  int reused = 0;
  CheckChain(ws, false, options, 4, 3, reused);
  const planner::PlanResult plan = PlanOf(ws, false);
  const Refinement before = Refine(ws, plan, options);
  ASSERT_TRUE(before.ok) << before.reason;
  for (const StepRecord& r : before.records) {
    EXPECT_TRUE(r.fingers_checked);
    EXPECT_FALSE(r.clearance_region.isEmpty());
    // The plate the peg goes into is in the region of its fingers.
    EXPECT_TRUE(std::any_of(r.clearance_poses.begin(), r.clearance_poses.end(), [&](const auto& p) { return p.first == r.stationary; }));
  }
  int changed = 0;
  for (std::size_t j : {0, 1}) {
    planner::PlanResult other = plan;
    ASSERT_TRUE(MovedTo(ws, other, j, 0));
    const Refinement full = Refine(ws, other, options);
    const Refinement incremental = RefineIncremental(ws, other, before, options);
    ExpectSame(full, incremental, "step " + std::to_string(j + 1) + " moved");
    EXPECT_EQ(incremental.reused, static_cast<int>(j)) << "step " << j + 1 << " moved";
    bool differs = !full.ok;
    for (std::size_t i = j + 1; i < full.steps.size(); ++i) differs = differs || StepsJson({full.steps[i]}) != StepsJson({before.steps[i]});
    changed += differs;
  }
  EXPECT_EQ(changed, 2);
}

// Pegs 3 apart, fingers checked: a peg moved into another hole changes the
// steps whose fingers come near either hole, and no other. The steps whose
// fingers' region holds neither the peg's old place nor its new one are
// taken from the refinement before (with every part's pose read, none after
// the moved step was), and the result is still Refine's.
TEST(RefineIncremental, WithTheFingersClearanceAPegMovedFarAwayLeavesTheLaterStepsToBeTaken) {
  const Workspace ws = Chamfered(instances::ManyTasks(20, 140, 7, 3.0));
  const planner::PlanResult plan = PlanOf(ws, false);
  Options options;
  const Solids solids(ws);
  options.solids = &solids;
  const Refinement before = Refine(ws, plan, options);
  ASSERT_TRUE(before.ok) << before.reason;
  int later_taken = 0;
  const int moved = EachStepMoved(ws, plan, before, options, 3, [&](std::size_t j, const Refinement&, const Refinement& incremental) {
    EXPECT_GE(incremental.reused, static_cast<int>(j)) << "step " << j + 1 << " moved";
    later_taken += std::max(0, incremental.reused - static_cast<int>(j));
  });
  EXPECT_GT(moved, 3);
  EXPECT_GT(later_taken, 0);
}

// One peg of a plate put into another hole, as a replan does after a failed
// insertion: every other step is taken from the refinement before (the
// steps after it into the same plate meet a plate whose group holds that peg
// elsewhere, which they do not read but for the faces flush with theirs),
// and the result is still Refine's. Some later steps' flush faces do change
// with the moved peg: taken with the faces they had, they would differ.
TEST(RefineIncremental, APegMovedInItsPlateLeavesTheOtherStepsToBeTaken) {
  const Workspace ws = Chamfered(instances::ManyTasks(20, 140, 7));
  const planner::PlanResult plan = PlanOf(ws, false);
  // Its pegs start 0.2 apart, closer than any finger fits: the locality
  // is that of a step without the fingers' clearance (with it, see
  // WithTheFingersClearanceAPegMovedFarAwayLeavesTheLaterStepsToBeTaken).
  Options options;
  options.finger_clearance = false;
  const Refinement before = Refine(ws, plan, options);
  ASSERT_TRUE(before.ok) << before.reason;
  const std::size_t n = plan.sequence.size();
  int faces_changed = 0;
  const int moved = EachStepMoved(ws, plan, before, options, 1, [&](std::size_t j, const Refinement& full, const Refinement& incremental) {
    EXPECT_EQ(incremental.reused, static_cast<int>(n) - 1) << "step " << j + 1 << " moved";
    for (std::size_t i = j + 1; i < n; ++i) faces_changed += StepsJson({full.steps[i]}) != StepsJson({before.steps[i]});
  });
  EXPECT_GT(moved, 10);
  EXPECT_GT(faces_changed, 0);
}

}  // namespace
}  // namespace tenon::commands
