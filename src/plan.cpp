// `tenon plan`: the feature-level plan of a workspace's tasks.

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "warnings.hpp"
#include "format.hpp"
#include "tenon/workspace/operation.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/assembly/geometric_model.hpp"
#include "tenon/commands/json.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/pipeline/pipeline.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/motion/path_json.hpp"

namespace tenon::cli {

namespace {

using Json = nlohmann::ordered_json;

/// Task indices (0-based, the API's) as the task numbers people read (1-based).
std::vector<int> TaskNumbers(std::vector<int> tasks) {
  for (int& t : tasks) ++t;
  return tasks;
}

/// Asks on the terminal; an answer other than yes or no is asked again, and
/// the end of input leaves the question unanswered.
std::optional<bool> AskOnTerminal(const planner::Question& q) {
  for (int tries = 0; tries < 3; ++tries) {
    std::cerr << q.text << " (yes/no): " << std::flush;
    std::string line;
    if (!std::getline(std::cin, line)) return std::nullopt;
    for (char& c : line) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (line == "yes" || line == "y") return true;
    if (line == "no" || line == "n") return false;
  }
  return std::nullopt;
}

}  // namespace

int ExitStatus(planner::PlanStatus status) {
  switch (status) {
    case planner::PlanStatus::kPlanned: return 0;
    case planner::PlanStatus::kInfeasible: return 1;
    case planner::PlanStatus::kUndecided: return 3;
  }
  return 3;
}

pipeline::Outcome RunPipeline(const Workspace& ws, const Options& options, const assembly::GeometricModel* model) {
  pipeline::Options run;
  run.plan.trace = options.trace;
  run.plan.search = pipeline::SearchStrategyNamed(options.search).value_or(planner::SearchStrategy::kConflictDirected);
  if (options.max_steps > 0) run.plan.max_steps = options.max_steps;
  run.model = model;
  // What the solid model does not answer goes to the user or the flag.
  std::unique_ptr<planner::Answerer> fallback;
  const std::string mode = options.answers.empty() && isatty(STDIN_FILENO) ? "ask" : options.answers;
  if (mode == "yes" || mode == "no")
    fallback = std::make_unique<planner::FixedAnswerer>(mode == "yes");
  else if (mode == "ask")
    fallback = std::make_unique<planner::UserAnswerer>(AskOnTerminal);
  run.fallback = fallback.get();
  run.commands = options.commands;
  run.commands_options.finger_clearance = options.finger_clearance;
  run.robot_paths = options.robot_paths;
  Diagnose(options, std::string("planning ") + std::to_string(ws.tasks.size()) + " tasks, " + options.search +
                        " search, geometry " + (model ? "on" : "off") + ", answers " + (mode.empty() ? "none" : mode));
  pipeline::Outcome out = pipeline::Run(ws, run);
  Diagnose(options, std::string("plan ") + std::string(planner::ToString(out.plan.status)) + ": " +
                        planner::SearchStatisticsText(out.plan.stats) + "; at " +
                        std::to_string(static_cast<long>(ElapsedMs())) + " ms");
  return out;
}

planner::PlanResult RunPlanner(const Workspace& ws, const Options& options, const assembly::GeometricModel* model) {
  return RunPipeline(ws, options, model).plan;
}

int Plan(const Options& options) {
  const Workspace ws = LoadInput(options);
  std::optional<assembly::GeometricModel> model;
  if (options.geometry) model.emplace(ws);
  const pipeline::Outcome outcome = RunPipeline(ws, options, model ? &*model : nullptr);
  const planner::PlanResult& result = outcome.plan;
  const std::vector<motion::StepPath>& paths = outcome.paths;
  const std::optional<commands::Refinement>& refined = outcome.refinement;
  if (options.json) {
    Json goals = Json::array();
    for (const auto& g : result.goals) {
      Json mating = Json::array();
      for (const auto& [a, b] : g.mating_names) mating.push_back(Json::array({a, b}));
      Json jg = {{"task", g.task + 1},
                 {"instruction", g.instruction},
                 {"operation", ToString(g.operation)},
                 {"mating", mating},
                 {"confidence", g.confidence},
                 {"alternatives", g.alternatives}};
      if (!g.tied_with.empty()) {
        Json tied = Json::array();
        for (const auto& pairs : g.tied_with) {
          Json candidate = Json::array();
          for (const auto& [a, b] : pairs) candidate.push_back(Json::array({a, b}));
          tied.push_back(candidate);
        }
        jg["tied_with"] = tied;
      }
      for (const StructureSlot& slot : Spec(g.operation).Slots(g.op)) jg[std::string(slot.key)] = slot.value;
      goals.push_back(jg);
    }
    Json questions = Json::array();
    for (const auto& q : result.questions)
      questions.push_back({{"text", q.text}, {"answer", q.accessible ? "yes" : "no"}, {"by", planner::ToString(q.by)}});
    Json out = {{"status", planner::ToString(result.status)},
                {"sequence", TaskNumbers(result.sequence)},
                {"goals", goals},
                {"questions", questions}};
    if (!result.explanation.empty()) out["explanation"] = result.explanation;
    if (!result.nogoods.empty()) {
      Json rejected = Json::array();
      for (const auto& g : result.nogoods) rejected.push_back(g.reason);
      out["geometry_rejections"] = rejected;
    }
    if (!result.added_order.empty()) {
      Json added = Json::array();
      for (std::size_t k = 0; k < result.added_order.size(); ++k) {
        const auto [before, after] = result.added_order[k];
        Json entry = {{"before", before + 1}, {"after", after + 1}};
        if (k < result.added_order_reasons.size()) {
          const planner::AddedOrderReason& why = result.added_order_reasons[k];
          Json mating = Json::array();
          for (const auto& [a, b] : why.mating) mating.push_back(Json::array({a, b}));
          if (!why.mating.empty()) {
            entry["goal"] = why.goal + 1;
            entry["mating"] = mating;
          }
          entry["obstacles"] = why.obstacles;
          entry["reason"] = why.reason;
        }
        added.push_back(entry);
      }
      out["added_order"] = added;
    }
    out["search"] = {{"strategy", options.search},
                     {"steps", result.stats.steps},
                     {"backtracks", result.stats.backtracks},
                     {"conflicts", result.stats.conflicts},
                     {"orders_tried", result.stats.orders_tried}};
    if (options.trace) out["trace"] = result.trace;
    if (refined && refined->ok) out["steps"] = Json::parse(commands::StepsJson(refined->steps));
    if (refined && refined->ok && paths.size() == refined->steps.size())
      for (std::size_t k = 0; k < paths.size(); ++k) {
        const Json p = Json::parse(motion::PathJson(ws, paths[k]));
        for (auto it = p.begin(); it != p.end(); ++it) out["steps"][k][it.key()] = it.value();
        if (!paths[k].regrasp.empty()) {
          // The regrasp's commands follow the step's grasp.
          Json& commands = out["steps"][k]["commands"];
          for (std::size_t c = 0; c < commands.size(); ++c) {
            if (commands[c].value("command", std::string()) != "grasp") continue;
            const Json added = Json::parse(motion::RegraspCommandsJson(ws, paths[k], commands[c].dump()));
            commands.insert(commands.begin() + static_cast<std::ptrdiff_t>(c + 1), added.begin(), added.end());
            break;
          }
        }
      }
    if (refined && !refined->ok) out["commands_failure"] = refined->reason;
    AddWarnings(out);
    std::cout << out.dump(2) << "\n";
  } else {
    std::ostringstream os;
    if (options.trace) {
      for (const auto& line : result.trace) os << line << "\n";
      os << "\n";
    }
    os << "status: " << planner::ToString(result.status) << "\n";
    if (result.status == planner::PlanStatus::kPlanned) {
      os << "sequence:";
      for (int t : result.sequence) os << " " << t + 1;
      os << "\n";
      for (int t : result.sequence) {
        const auto& g = result.goals[static_cast<std::size_t>(t)];
        os << "  " << g.task + 1 << ". " << g.instruction << ": ";
        for (std::size_t i = 0; i < g.mating_names.size(); ++i)
          os << (i ? "; " : "") << g.mating_names[i].first << " -> " << g.mating_names[i].second;
        os << "  (confidence " << Num(g.confidence) << ", " << g.alternatives << (g.alternatives == 1 ? " alternative" : " alternatives");
        os << Spec(g.operation).SummaryText(g.op);
        // A tie the planner broke by its rule: name what it tied with.
        for (std::size_t k = 0; k < g.tied_with.size() && k < 3; ++k) {
          os << (k == 0 ? "; tied with " : ", ");
          const auto& pairs = g.tied_with[k];
          if (pairs.size() > 1) os << "(";
          for (std::size_t i = 0; i < pairs.size(); ++i) os << (i ? "; " : "") << pairs[i].first << " -> " << pairs[i].second;
          if (pairs.size() > 1) os << ")";
        }
        if (g.tied_with.size() > 3) os << " and " << g.tied_with.size() - 3 << " more";
        os << ")\n";
      }
    } else {
      os << result.explanation << "\n";
    }
    for (const auto& q : result.questions)
      os << "question: " << q.text << " -> " << (q.accessible ? "yes" : "no") << " (by " << planner::ToString(q.by) << ")\n";
    if (refined && refined->ok) {
      // A regrasp's commands follow its step's grasp, as in the JSON.
      std::istringstream lines(commands::StepsText(refined->steps));
      os << "commands:\n";
      int step = -1;
      bool grasped = false;
      for (std::string line; std::getline(lines, line);) {
        os << line << "\n";
        if (line.rfind("step ", 0) == 0) ++step, grasped = false;
        if (grasped || line.rfind("  grasp(", 0) != 0 || step < 0 || static_cast<std::size_t>(step) >= paths.size()) continue;
        grasped = true;
        os << motion::RegraspCommandsText(paths[static_cast<std::size_t>(step)], refined->steps[static_cast<std::size_t>(step)].moving, line);
      }
    }
    if (refined && refined->ok && paths.size() == refined->steps.size()) {
      os << "paths:\n";
      for (std::size_t k = 0; k < paths.size(); ++k) os << "step " << k + 1 << ":\n" << motion::PathText(ws, paths[k]);
    }
    std::cout << os.str();
  }
  if (refined && !refined->ok) {
    std::cerr << "infeasible: " << refined->reason << "\n";
    return 1;
  }
  if (result.status != planner::PlanStatus::kPlanned) std::cerr << planner::ToString(result.status) << ": " << result.explanation << "\n";
  return ExitStatus(result.status);
}

}  // namespace tenon::cli
