// The robot's check of a tentative plan: a step without a path is a nogood,
// order-dependent (Nogood::precede) when a later task moves a blocking part
// away, so that the planner's search moves that task earlier.

#include "tenon/motion/validator.hpp"

#include <algorithm>

#include "tenon/commands/refine.hpp"
#include "tenon/workspace/operation.hpp"

namespace tenon::motion {

namespace {

/// The PlanResult the commands refine: the order and the chosen nodes.
planner::PlanResult AsPlan(const Workspace& ws, const std::vector<int>& order, const std::vector<int>& choice,
                           const planner::GoalNetwork& network) {
  planner::PlanResult plan;
  plan.status = planner::PlanStatus::kPlanned;
  plan.sequence = order;
  for (std::size_t t = 0; t < ws.tasks.size(); ++t) {
    const planner::GoalNode& node = network.nodes[static_cast<std::size_t>(choice[t])];
    planner::GoalChoice g;
    g.task = static_cast<int>(t);
    g.instruction = ws.tasks[t].text;
    g.operation = ws.tasks[t].operation;
    g.mating = node.mating;
    g.op = network.Structure(node);
    plan.goals.push_back(g);
  }
  return plan;
}

/// A plan prefix's step: its task and mating pairs.
void AppendKey(std::vector<int>& key, int task, const std::vector<MatingPair>& mating) {
  key.push_back(task);
  for (const MatingPair& m : mating) key.insert(key.end(), {m.first.object, m.first.feature, m.second.object, m.second.feature});
  key.push_back(-1);
}

}  // namespace

std::vector<StepPath> PathValidator::PathsOf(const planner::PlanResult& plan) {
  std::vector<StepPath> out;
  const commands::Refinement refined = commands::Refine(workspace_, plan);
  const std::vector<StepScene> scenes = StepScenes(workspace_, refined.steps);
  std::vector<int> key;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const int t = plan.sequence[k];
    AppendKey(key, t, plan.goals[static_cast<std::size_t>(t)].mating);
    auto found = cache_.find(key);
    if (found == cache_.end()) found = cache_.emplace(key, PlanStep(workspace_, robot_, scenes[k], options_)).first;
    out.push_back(found->second);
  }
  return out;
}

PathValidator::PathValidator(const Workspace& workspace, const RobotModel& robot, const PathOptions& options)
    : workspace_(workspace), robot_(robot), options_(options) {}

std::optional<planner::Nogood> PathValidator::Check(const std::vector<int>& order, const std::vector<int>& choice,
                                                    const planner::GoalNetwork& network) {
  const Workspace& ws = workspace_;
  paths_.clear();
  const planner::PlanResult plan = AsPlan(ws, order, choice, network);
  const commands::Refinement refined = commands::Refine(ws, plan);
  const std::vector<StepScene> scenes = StepScenes(ws, refined.steps);
  // Which step last moved each object (its task), for the nogood.
  std::vector<int> moved_by(ws.objects.size(), -1);
  std::vector<std::pair<int, int>> prefix;
  std::vector<int> key;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const int t = order[k];
    prefix.push_back({t, choice[static_cast<std::size_t>(t)]});
    AppendKey(key, t, network.nodes[static_cast<std::size_t>(prefix.back().second)].mating);
    auto found = cache_.find(key);
    if (found == cache_.end()) found = cache_.emplace(key, PlanStep(ws, robot_, scenes[k], options_)).first;
    const StepPath& path = found->second;
    paths_.push_back(path);
    if (!path.ok) {
      planner::Nogood nogood;
      nogood.choices = {prefix.back()};
      std::string features;
      for (const MatingPair& m : network.nodes[static_cast<std::size_t>(prefix.back().second)].mating) {
        auto nm = [&](FeatureId f) {
          const Object& o = ws.objects[static_cast<std::size_t>(f.object)];
          return o.name + "." + o.features[static_cast<std::size_t>(f.feature)].name;
        };
        features += (features.empty() ? "" : ", ") + nm(m.first) + " -> " + nm(m.second);
      }
      nogood.reason = "goal " + std::to_string(t + 1) + " (" + ws.tasks[static_cast<std::size_t>(t)].text + ", " + features +
                      "): " + path.reason;
      // Where every part is depends on the order: the order's nogood
      // (never Nogood::every_order).
      for (int o : path.obstacles) nogood.parts.push_back(ObstacleNames(ws, {o}));
      for (int o : path.obstacles) {
        if (o >= static_cast<int>(ws.objects.size())) continue;
        const int by = moved_by[static_cast<std::size_t>(o)];
        if (by >= 0) {
          // An earlier step put it in the way: that choice is part of the conflict.
          const std::pair<int, int> c{by, choice[static_cast<std::size_t>(by)]};
          if (std::find(nogood.choices.begin(), nogood.choices.end(), c) == nogood.choices.end()) nogood.choices.push_back(c);
        } else {
          // A later task moves it away: doing that task first may clear the
          // way, an order-dependent nogood the planner's search acts on.
          for (std::size_t k2 = k + 1; k2 < order.size(); ++k2) {
            const Task& later = ws.tasks[static_cast<std::size_t>(order[k2])];
            const std::string& name = ws.objects[static_cast<std::size_t>(o)].name;
            if (later.first == name || later.second == name) {
              const std::pair<int, int> p{order[k2], t};
              if (std::find(nogood.precede.begin(), nogood.precede.end(), p) == nogood.precede.end())
                nogood.precede.push_back(p);
              break;
            }
          }
        }
      }
      return nogood;
    }
    for (int o : scenes[k].carried) moved_by[static_cast<std::size_t>(o)] = t;
  }
  if (!refined.ok) return std::nullopt;  // the commands' own failure is reported by their caller
  return std::nullopt;
}

PlannedMotions PlanMotions(const Workspace& workspace, const RobotModel& robot, const std::vector<commands::Step>& steps,
                           const PathOptions& options) {
  PlannedMotions out;
  for (const StepScene& sc : StepScenes(workspace, steps)) {
    out.paths.push_back(PlanStep(workspace, robot, sc, options));
    if (!out.paths.back().ok) {
      out.reason = out.paths.back().reason;
      return out;
    }
  }
  out.ok = true;
  return out;
}

}  // namespace tenon::motion
