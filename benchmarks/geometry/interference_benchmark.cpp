// The interference check of a step's final pose (docs/geometry.md), on the
// paper's examples and on the bearing of tests/data/geometry: each plan is
// found once (rules and geometry), then its steps are executed on the model
// and every moving part is checked against every stationary one, as
// assembly::GeometryValidator does.
//   BM_InterferencePlan/NAME    : all the steps' checks of one plan, the
//                                 parts' material samples already made
//   BM_MaterialSamples/NAME     : making every part's samples (a fresh model
//                                 each time; BM_ModelOnly is the model alone)
// Counters: steps, pairs checked, the largest shared fraction over them.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace {

namespace ta = tenon::assembly;
namespace tp = tenon::planner;

const char* const kFiles[] = {"examples/huber.yaml", "examples/torras.yaml", "examples/arbib.yaml",
                              "tests/data/geometry/bearing-42-in-bore-42.yaml"};

tenon::Workspace Load(int i) { return tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/" + kFiles[i]); }

struct Step {
  int task, node;
  std::vector<tenon::MatingPair> mating;
  std::vector<int> moved, stationary;
};

// The plan's steps with the two sides of each.
std::vector<Step> Steps(const tenon::Workspace& ws, const ta::GeometricModel& model) {
  ta::GeometryAnswerer answerer(model);
  ta::GeometryValidator validator(model);
  tp::PlanOptions options;
  options.answerer = &answerer;
  options.validator = &validator;
  const tp::PlanResult plan = tp::Plan(ws, options);
  std::vector<Step> steps;
  if (plan.status != tp::PlanStatus::kPlanned) return steps;
  ta::AssemblyState state = model.Initial();
  for (const int t : plan.sequence) {
    Step s;
    s.task = t;
    s.node = plan.network.Goal(t).subgoals.front();
    s.mating = plan.goals[static_cast<std::size_t>(t)].mating;
    const int mover = ws.ObjectIndex(ws.tasks[static_cast<std::size_t>(t)].first);
    const int receiver = ws.ObjectIndex(ws.tasks[static_cast<std::size_t>(t)].second);
    for (int o = 0; o < static_cast<int>(ws.objects.size()); ++o) {
      if (state.group[static_cast<std::size_t>(o)] == state.group[static_cast<std::size_t>(mover)]) s.moved.push_back(o);
      else if (state.group[static_cast<std::size_t>(o)] == state.group[static_cast<std::size_t>(receiver)]) s.stationary.push_back(o);
    }
    model.Execute(state, t, s.node, s.mating);
    steps.push_back(std::move(s));
  }
  return steps;
}

void BM_InterferencePlan(benchmark::State& state) {
  const tenon::Workspace ws = Load(static_cast<int>(state.range(0)));
  const ta::GeometricModel model(ws);
  const std::vector<Step> steps = Steps(ws, model);
  // Loose tolerance: every pair is counted in full, none stops early.
  tenon::geometry::InterferenceOptions all;
  all.tolerance = 0.999;
  // Each step's final pose, made once: only the checks are timed.
  std::vector<ta::AssemblyState> after;
  double worst = 0;
  int pairs = 0;
  ta::AssemblyState s = model.Initial();
  for (const Step& step : steps) {
    model.Execute(s, step.task, step.node, step.mating);
    after.push_back(s);
    for (int a : step.moved)
      for (int b : step.stationary) {
        ++pairs;
        tenon::geometry::InterferenceOptions none;
        none.tolerance = 0;  // report any overlap, to measure the largest
        if (auto c = model.FindInterference(s, {a}, {b}, none)) worst = std::max(worst, c->overlap.fraction);
      }
  }
  for (auto _ : state) {
    for (std::size_t k = 0; k < steps.size(); ++k)
      benchmark::DoNotOptimize(model.FindInterference(after[k], steps[k].moved, steps[k].stationary, all));
  }
  state.SetLabel(kFiles[state.range(0)]);
  state.counters["steps"] = static_cast<double>(steps.size());
  state.counters["pairs"] = pairs;
  state.counters["worst_fraction"] = worst;
}

// The steps' poses alone (Execute, with the solver), for scale.
void BM_ExecuteOnly(benchmark::State& state) {
  const tenon::Workspace ws = Load(static_cast<int>(state.range(0)));
  const ta::GeometricModel model(ws);
  const std::vector<Step> steps = Steps(ws, model);
  for (auto _ : state) {
    ta::AssemblyState s = model.Initial();
    for (const Step& step : steps) model.Execute(s, step.task, step.node, step.mating);
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(kFiles[state.range(0)]);
}

void BM_MaterialSamples(benchmark::State& state) {
  const tenon::Workspace ws = Load(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const ta::GeometricModel model(ws);
    ta::AssemblyState s = model.Initial();
    std::vector<int> all;
    for (int o = 0; o < static_cast<int>(ws.objects.size()); ++o) all.push_back(o);
    // Every pair once: makes every part's samples.
    for (int a = 0; a < static_cast<int>(all.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(all.size()); ++b) {
        benchmark::DoNotOptimize(model.FindInterference(s, {a}, {b}));
      }
  }
  state.SetLabel(kFiles[state.range(0)]);
}

void BM_ModelOnly(benchmark::State& state) {
  const tenon::Workspace ws = Load(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const ta::GeometricModel model(ws);
    benchmark::DoNotOptimize(&model);
  }
  state.SetLabel(kFiles[state.range(0)]);
}

}  // namespace

BENCHMARK(BM_InterferencePlan)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ExecuteOnly)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MaterialSamples)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ModelOnly)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
