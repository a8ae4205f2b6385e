// `tenon execute`: the plan run on the simulated tactical level, with faults
// and the strategic planner's repairs (docs/execution.md).

#include "execute.hpp"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/core/text.hpp"
#include "tenon/commands/json.hpp"
#include "tenon/execution/executor.hpp"
#include "tenon/pipeline/pipeline.hpp"
#include "tenon/workspace/operation.hpp"
#include "warnings.hpp"

namespace tenon::cli {

namespace {

using Json = nlohmann::ordered_json;

/// The plan as `tenon plan --commands --json` gives its core: status,
/// sequence, goals and steps.
std::string PlanJson(const planner::PlanResult& plan, const std::vector<commands::Step>& steps) {
  Json goals = Json::array();
  for (const auto& g : plan.goals) {
    Json mating = Json::array();
    for (const auto& [a, b] : g.mating_names) mating.push_back(Json::array({a, b}));
    goals.push_back({{"task", g.task + 1}, {"instruction", g.instruction}, {"operation", ToString(g.operation)}, {"mating", mating},
                     {"confidence", g.confidence}, {"alternatives", g.alternatives}});
  }
  std::vector<int> sequence;
  for (int t : plan.sequence) sequence.push_back(t + 1);
  Json out = {{"status", planner::ToString(plan.status)}, {"sequence", sequence}, {"goals", goals}};
  out["steps"] = Json::parse(commands::StepsJson(steps));
  return out.dump();
}

}  // namespace

int Execute(const Options& options, const ExecuteArgs& args) {
  if (args.rate_given && !(args.fault_rate >= 0 && args.fault_rate <= 1))
    throw InvalidInput(SourceLocation{"<command line>", 0, 0},
                       "--fault-rate " + FormatNumber(args.fault_rate) + " is outside [0, 1]");
  if (args.trials < 0 || args.trials > 1000000)
    throw InvalidInput(SourceLocation{"<command line>", 0, 0}, "--trials must be in [1, 1000000]");
  const Workspace ws = LoadInput(options);
  std::optional<assembly::GeometricModel> model;
  if (options.geometry) model.emplace(ws);

  planner::PlanOptions plan_options;
  plan_options.search = pipeline::SearchStrategyNamed(options.search).value_or(planner::SearchStrategy::kConflictDirected);
  if (options.max_steps > 0) plan_options.max_steps = options.max_steps;
  planner::ChainAnswerer chain;
  std::optional<assembly::GeometryAnswerer> by_geometry;
  std::optional<planner::FixedAnswerer> fallback;
  if (model) {
    by_geometry.emplace(*model);
    chain.Add(&*by_geometry);
  }
  if (options.answers == "yes" || options.answers == "no") {
    fallback.emplace(options.answers == "yes");
    chain.Add(&*fallback);
  }
  plan_options.answerer = &chain;

  commands::Options commands_options;
  commands_options.finger_clearance = options.finger_clearance;
  execution::Executor executor(ws, model ? &*model : nullptr, plan_options, commands_options);
  std::string reason;
  if (!executor.Prepare(reason)) {
    // No plan to run. With --json the document says so (one document on
    // every outcome, docs/cli.md); the reason goes to stderr as well.
    const bool undecided = executor.initial_plan().status == planner::PlanStatus::kUndecided;
    if (options.json) {
      Json out = {{"status", undecided ? "undecided" : "infeasible"}, {"reason", reason}};
      AddWarnings(out);
      std::cout << out.dump(2) << "\n";
    }
    std::cerr << (undecided ? "undecided: " : "infeasible: ") << reason << "\n";
    return undecided ? 3 : 1;
  }
  execution::ExecuteOptions run_options;
  if (!args.faults.empty()) run_options.faults = execution::LoadFaults(args.faults, executor.Scope());
  if (args.rate_given) run_options.fault_rate = args.fault_rate;
  run_options.seed = static_cast<std::uint64_t>(args.seed);
  Diagnose(options, "planned " + std::to_string(executor.initial_steps().size()) + " steps at " +
                        std::to_string(static_cast<long>(ElapsedMs())) + " ms");

  if (args.trials == 0) {
    const execution::RunResult run = executor.Run(run_options);
    if (options.json) {
      Json out = Json::parse(execution::RunJson(ws, run, PlanJson(run.plan, run.steps)));
      AddWarnings(out);
      std::cout << out.dump(2) << "\n";
    } else
      std::cout << execution::RunText(ws, run);
    if (!run.assembled) {
      std::cerr << "failed: " << run.reason << "\n";
      return 1;
    }
    return 0;
  }

  // Trials: seeds S, S+1, ..., each run once with repairs. A run without
  // replanning would stop at its first failure and is otherwise the same
  // run (the same seed draws the same numbers), so it would have assembled
  // exactly when this run met no failure.
  const auto start = std::chrono::steady_clock::now();
  int assembled = 0, assembled_without = 0;
  std::map<std::string, int> failures, repairs;
  Json unrecoverable = Json::array();
  bool bar = false;
  for (int i = 0; i < args.trials; ++i) {
    run_options.seed = static_cast<std::uint64_t>(args.seed) + static_cast<std::uint64_t>(i);
    const execution::RunResult run = executor.Run(run_options);
    if (run.assembled) ++assembled;
    if (run.assembled && run.failures == 0) ++assembled_without;
    for (const auto& [k, v] : run.failures_by_kind) failures[k] += v;
    for (const auto& [k, v] : run.repairs_by_kind) repairs[k] += v;
    if (!run.assembled) unrecoverable.push_back({{"seed", run_options.seed}, {"reason", run.reason}});
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > 1.0 || bar) {
      bar = true;
      const int width = 30, done = (i + 1) * width / args.trials;
      std::cerr << "\rtrials [" << std::string(static_cast<std::size_t>(done), '#') << std::string(static_cast<std::size_t>(width - done), '.')
                << "] " << (i + 1) << "/" << args.trials << std::flush;
    }
  }
  if (bar) std::cerr << "\n";
  if (options.json) {
    Json out = {{"trials", args.trials},
                {"assembled", assembled},
                {"assembled_without_replanning", assembled_without},
                {"failures_by_kind", failures},
                {"repairs_by_kind", repairs},
                {"unrecoverable", unrecoverable}};
    AddWarnings(out);
    std::cout << out.dump(2) << "\n";
  } else {
    std::ostringstream os;
    auto pct = [&](int n) { return std::to_string(static_cast<int>(std::lround(100.0 * n / args.trials))) + "%"; };
    os << "trials: " << args.trials << " (seeds " << args.seed << ".." << args.seed + args.trials - 1 << ")\n";
    os << "assembled with replanning: " << assembled << " (" << pct(assembled) << ")\n";
    os << "assembled without replanning: " << assembled_without << " (" << pct(assembled_without) << ")\n";
    os << "failures by kind:";
    if (failures.empty()) os << " none";
    for (const auto& [k, v] : failures) os << " " << k << " " << v << ";";
    os << "\nrepairs by kind:";
    if (repairs.empty()) os << " none";
    for (const auto& [k, v] : repairs) os << " " << k << " " << v << ";";
    os << "\n";
    for (const auto& u : unrecoverable) os << "unrecoverable: seed " << u["seed"].get<std::uint64_t>() << ": " << u["reason"].get<std::string>() << "\n";
    std::cout << os.str();
  }
  return 0;
}

}  // namespace tenon::cli
