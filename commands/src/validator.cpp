// CommandsValidator: a step without a feasible grasp or insertion is a nogood.

#include "tenon/commands/validator.hpp"

#include <numeric>

namespace tenon::commands {

std::optional<planner::Nogood> CommandsValidator::Check(const std::vector<int>& order, const std::vector<int>& choice,
                                                        const planner::GoalNetwork& network) {
  ++checked_;
  const Workspace& ws = workspace_;
  planner::PlanResult plan;
  plan.status = planner::PlanStatus::kPlanned;
  plan.sequence = order;
  plan.goals.resize(ws.tasks.size());
  for (std::size_t t = 0; t < ws.tasks.size(); ++t) {
    planner::GoalChoice& g = plan.goals[t];
    g.task = static_cast<int>(t);
    g.instruction = ws.tasks[t].text;
    g.operation = ws.tasks[t].operation;
    const int node = choice[t];
    if (node < 0) continue;
    g.mating = network.nodes[static_cast<std::size_t>(node)].mating;
    g.op = network.Structure(node);
  }
  const Refinement r = Refine(ws, plan, options_);
  if (r.ok || r.failed_step < 0) return std::nullopt;
  const std::size_t k = static_cast<std::size_t>(r.failed_step);
  const int t = order[k];
  // The rigid groups before step k: the earlier steps' tasks join their parts.
  std::vector<int> group(ws.objects.size());
  std::iota(group.begin(), group.end(), 0);
  auto find = [&](int o) {
    while (group[static_cast<std::size_t>(o)] != o) o = group[static_cast<std::size_t>(o)];
    return o;
  };
  auto ends = [&](int task) {
    const Task& x = ws.tasks[static_cast<std::size_t>(task)];
    return std::pair{ws.ObjectIndex(x.first), ws.ObjectIndex(x.second)};
  };
  for (std::size_t j = 0; j < k; ++j) {
    const auto [p, q] = ends(order[j]);
    group[static_cast<std::size_t>(find(p))] = find(q);
  }
  const auto [a, b] = ends(t);
  planner::Nogood nogood;
  nogood.choices = {{t, choice[static_cast<std::size_t>(t)]}};
  for (std::size_t j = 0; j < k; ++j) {
    const auto [p, q] = ends(order[j]);
    const int gp = find(p);
    if (gp == find(a) || gp == find(b) || find(q) == find(a) || find(q) == find(b))
      nogood.choices.emplace_back(order[j], choice[static_cast<std::size_t>(order[j])]);
  }
  nogood.reason = "goal " + std::to_string(t + 1) + " (" + ws.tasks[static_cast<std::size_t>(t)].text + "): " + r.reason;
  return nogood;
}

}  // namespace tenon::commands
