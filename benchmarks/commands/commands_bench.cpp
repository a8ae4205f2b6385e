// Issue 10 item 8: the commands of Torras's plan and of a 200-task instance,
// with the optimisers' evaluations counted; the grasp optimiser (NLopt)
// against a brute-force grid over the same two parameters.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "instances.hpp"
#include "peg_with_post.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon {
namespace {

planner::PlanResult PlanIt(const Workspace& ws) {
  planner::FixedAnswerer yes(true);
  planner::PlanOptions po;
  po.answerer = &yes;
  return planner::Plan(ws, po);
}

void RefineBench(benchmark::State& state, const Workspace& ws, bool clearance) {
  const planner::PlanResult plan = PlanIt(ws);
  if (plan.status != planner::PlanStatus::kPlanned) {
    state.SkipWithError("not planned");
    return;
  }
  const commands::Solids solids(ws);
  commands::Options o;
  o.solids = &solids;
  o.finger_clearance = clearance;
  commands::Refinement r;
  for (auto _ : state) {
    r = commands::Refine(ws, plan, o);
    benchmark::DoNotOptimize(r.steps.data());
  }
  if (!r.ok) state.SkipWithError(r.reason.c_str());
  state.counters["steps"] = static_cast<double>(r.steps.size());
  state.counters["grasp_evals"] = static_cast<double>(r.grasp_evaluations);
  state.counters["compliance_evals"] = static_cast<double>(r.compliance_evaluations);
}

// Torras's plan, the fingers' clearance on (the default).
void BM_TorrasCommands(benchmark::State& state) {
  static const Workspace ws = LoadWorkspace(TENON_SOURCE_DIR "/examples/torras.yaml");
  RefineBench(state, ws, true);
}
BENCHMARK(BM_TorrasCommands)->Unit(benchmark::kMillisecond);

void BM_ManyTasksCommands(benchmark::State& state) {
  // The instance's fits are line to line (nominal sizes, no chamfers), as in
  // the paper's examples: an ideal robot, as examples/torras.yaml has. Its
  // holes 3 apart (the planner's benchmarks pack them 0.2 apart), so that
  // a gripper's fingers fit between the pegs.
  static const Workspace ws = [&] {
    Workspace w = instances::ManyTasks(static_cast<int>(state.range(0)), 4 * static_cast<int>(state.range(0)), 7, 3.0);
    w.robot.accuracy_position = 0;
    w.robot.accuracy_angle = 0;
    return w;
  }();
  RefineBench(state, ws, state.range(1) != 0);
}
BENCHMARK(BM_ManyTasksCommands)->Args({200, 0})->Args({200, 1})->Unit(benchmark::kMillisecond);

void BM_PegWithPost(benchmark::State& state) {
  static const Workspace ws = ParseWorkspace(bench::PegWithPost(), "peg.yaml", ".");
  RefineBench(state, ws, true);
}
BENCHMARK(BM_PegWithPost)->Unit(benchmark::kMillisecond);

/// The grasp of the peg (a post beside the hole, the fingers' clearance on)
/// by NLopt and by an n x n grid: best quality and evaluations.
void BM_GraspSearch(benchmark::State& state) {
  static const Workspace ws = ParseWorkspace(bench::PegWithPost(), "peg.yaml", ".");
  const planner::PlanResult plan = PlanIt(ws);
  const commands::Solids solids(ws);
  commands::Options o;
  o.solids = &solids;
  o.grasp.search = state.range(0) == 0 ? commands::GraspSearch::kNlopt : commands::GraspSearch::kGrid;
  o.grasp.grid = static_cast<int>(state.range(0));
  commands::Refinement r;
  for (auto _ : state) r = commands::Refine(ws, plan, o);
  if (!r.ok) {
    state.SkipWithError(r.reason.c_str());
    return;
  }
  const commands::Grasp& g = *r.steps[0].commands[0].grasp;
  state.counters["quality"] = g.quality;
  state.counters["grasp_evals"] = static_cast<double>(r.grasp_evaluations);
  state.counters["turn_deg"] = g.turn;
  state.counters["position"] = g.position;
}
BENCHMARK(BM_GraspSearch)->Arg(0)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tenon

BENCHMARK_MAIN();
