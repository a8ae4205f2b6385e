// Side-by-side harness (docs/execution.md, benchmarks/README.md): the share
// of runs that end assembled with replanning and with abort-on-first-failure
// (the same runs: a run without replanning assembles exactly when it meets
// no failure), and the wall time of each strategic repair that replanned.
//
//   build/benchmarks/execution/execution_bench [RUNS] [--many-only]
//
// The randomised workspaces are ManyTasks(T, 7 T, seed 7): 5 T holes of five
// diameters, so every peg's diameter has T holes and the instance plans
// (with 3 T features, as before, ManyTasks(10, 30, 7) had two holes a
// diameter for up to four pegs and no plan); each hole is given a chamfer
// of 0.2 (ManyTasks' pegs are their holes' size: with no chamfer the
// robot's lateral error of 0.1 lands every peg on the rim, and the
// refinement finds no feasible insertion). The last column is the
// process's peak resident memory after the row (getrusage). A replan is the
// planner's search (with its validators) and the refinement of the new plan
// into commands; the search's median is given on its own.
//
// The fingers' clearance (commands::Options::finger_clearance, on by
// default, as in `tenon execute`) is checked on the examples' rows and left
// out on the first ManyTasks rows: ManyTasks starts its pegs 0.2 apart,
// closer than any finger fits, and the first figures in benchmarks/README.md
// were measured so. The rows marked "pitch 3, fingers checked" set the pegs
// and holes 3 apart, so that the fingers fit between them, and check them.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "instances.hpp"
#include "tenon/assembly/geometric_model.hpp"
#include "tenon/execution/executor.hpp"
#include "tenon/planner/questions.hpp"
#include "tenon/workspace/loader.hpp"

namespace {

void Measure(const std::string& name, const tenon::Workspace& ws, bool geometry, int runs, bool fingers_checked) {
  std::optional<tenon::assembly::GeometricModel> model;
  if (geometry) model.emplace(ws);
  std::optional<tenon::assembly::GeometryAnswerer> answerer;
  tenon::planner::FixedAnswerer no(false);
  tenon::planner::ChainAnswerer chain;
  if (model) {
    answerer.emplace(*model);
    chain.Add(&*answerer);
  }
  chain.Add(&no);
  tenon::planner::PlanOptions options;
  options.answerer = &chain;
  tenon::commands::Options commands_options;
  commands_options.finger_clearance = fingers_checked;  // see the top of the file
  tenon::execution::Executor executor(ws, model ? &*model : nullptr, options, commands_options);
  std::string reason;
  if (!executor.Prepare(reason)) {
    std::printf("| %s | no plan: %s |\n", name.c_str(), reason.c_str());
    return;
  }
  {
    // The peak so far is the first plan's (and the workspaces before it):
    // the rows' peaks above it are what the runs and their replans added.
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::fprintf(stderr, "  %s: planned, peak RSS %.0f MB\n", name.c_str(), static_cast<double>(usage.ru_maxrss) / 1024);
  }
  for (double rate : {0.01, 0.05, 0.2}) {
    int assembled = 0, without = 0;
    std::vector<double> repair_ms, search_ms;
    std::vector<std::string> unrecoverable;
    for (int s = 1; s <= runs; ++s) {
      tenon::execution::ExecuteOptions run_options;
      run_options.fault_rate = rate;
      run_options.seed = static_cast<std::uint64_t>(s);
      const auto run = executor.Run(run_options);
      assembled += run.assembled;
      without += run.assembled && run.failures == 0;
      repair_ms.insert(repair_ms.end(), run.repair_ms.begin(), run.repair_ms.end());
      search_ms.insert(search_ms.end(), run.search_ms.begin(), run.search_ms.end());
      if (!run.assembled) unrecoverable.push_back("seed " + std::to_string(s) + ": " + run.reason);
    }
    auto median_of = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0 : v[v.size() / 2];
    };
    const double median = median_of(repair_ms), search = median_of(search_ms);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("| %s | %zu | %.2f | %d/%d | %d/%d | %zu | %.3f | %.3f | %.0f MB |\n", name.c_str(), executor.initial_steps().size(), rate,
                assembled, runs, without, runs, repair_ms.size(), median, search, static_cast<double>(usage.ru_maxrss) / 1024);
    for (std::size_t i = 0; i < unrecoverable.size() && i < 3; ++i) std::fprintf(stderr, "  %s @%.2f %s\n", name.c_str(), rate, unrecoverable[i].c_str());
  }
}

}  // namespace

/// ManyTasks with chamfered holes (see the top of the file).
tenon::Workspace Chamfered(tenon::Workspace ws) {
  for (tenon::Object& o : ws.objects)
    for (tenon::Feature& f : o.features)
      if (tenon::IsHollow(f.type)) f.chamfer = 0.2;
  return ws;
}

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each row as soon as it is measured
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  const bool many_only = argc > 2 && std::string(argv[2]) == "--many-only";
  std::printf("| workspace | steps | fault rate | assembled, replanning | assembled, abort on first failure | replans | median replan ms | median search ms (planner) | peak RSS |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  if (!many_only)
    for (const char* file : {"examples/huber.yaml", "examples/torras.yaml", "examples/arbib.yaml"})
      Measure(file, tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/" + file), true, runs, true);
  for (int tasks : {10, 50, 100})
    Measure("ManyTasks(" + std::to_string(tasks) + ", " + std::to_string(7 * tasks) + ", seed 7), chamfered, geometry off",
            Chamfered(tenon::instances::ManyTasks(tasks, 7 * tasks, 7)), false, std::max(1, runs / 5), false);
  for (int tasks : {10, 50, 100})
    Measure("ManyTasks(" + std::to_string(tasks) + ", " + std::to_string(7 * tasks) + ", seed 7, pitch 3), chamfered, geometry off, fingers checked",
            Chamfered(tenon::instances::ManyTasks(tasks, 7 * tasks, 7, 3.0)), false, std::max(1, runs / 5), true);
  return 0;
}
