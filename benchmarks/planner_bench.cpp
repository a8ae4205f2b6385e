// Planner benchmarks (Google Benchmark). Figures and how to reproduce them:
// benchmarks/README.md.

#include <benchmark/benchmark.h>

#include "instances.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/planner/planner.hpp"

namespace tp = tenon::planner;

static void BM_PlanTorras(benchmark::State& state) {
  const auto ws = tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/torras.yaml");
  for (auto _ : state) benchmark::DoNotOptimize(tp::Plan(ws, {}));
}
BENCHMARK(BM_PlanTorras)->Unit(benchmark::kMicrosecond);

static void BM_Plan200TasksOver2000Features(benchmark::State& state) {
  const auto ws = tenon::instances::ManyTasks(200, 2000, 7);
  std::size_t features = 0;
  for (const auto& o : ws.objects) features += o.features.size();
  for (auto _ : state) {
    const auto r = tp::Plan(ws, {});
    if (r.status != tp::PlanStatus::kPlanned) state.SkipWithError("not planned");
  }
  state.counters["features"] = static_cast<double>(features);
}
BENCHMARK(BM_Plan200TasksOver2000Features)->Unit(benchmark::kMillisecond);

// n+1 pegs into n holes, both strategies side by side. The chronological
// search gets a budget of 2 million steps and reports whether it gave up.
static void PegsIntoHoles(benchmark::State& state, tp::SearchStrategy strategy) {
  const int n = static_cast<int>(state.range(0));
  const auto ws = tenon::instances::PegsIntoHoles(n + 1, n);
  tp::PlanOptions options;
  options.search = strategy;
  options.max_steps = 2'000'000;
  long steps = 0;
  bool gave_up = false;
  for (auto _ : state) {
    const auto r = tp::Plan(ws, options);
    steps = r.stats.steps;
    gave_up = r.status == tp::PlanStatus::kUndecided;
    if (r.status == tp::PlanStatus::kPlanned) state.SkipWithError("planned an impossible task");
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["gave_up"] = gave_up ? 1 : 0;
}
static void BM_PegsIntoHolesConflictDirected(benchmark::State& s) { PegsIntoHoles(s, tp::SearchStrategy::kConflictDirected); }
static void BM_PegsIntoHolesChronological(benchmark::State& s) { PegsIntoHoles(s, tp::SearchStrategy::kChronological); }
BENCHMARK(BM_PegsIntoHolesConflictDirected)->Arg(4)->Arg(6)->Arg(8)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PegsIntoHolesChronological)->Arg(4)->Arg(6)->Arg(8)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
