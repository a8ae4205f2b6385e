// Plans Arbib's example through the installed library: the C++ API as a
// user outside the project sees it.
#include <iostream>

#include "tenon/workspace/loader.hpp"
#include "tenon/planner/planner.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const tenon::Workspace ws = tenon::LoadWorkspace(argv[1]);
  const auto result = tenon::planner::Plan(ws);
  if (result.status != tenon::planner::PlanStatus::kPlanned) return 1;
  for (const auto& goal : result.goals)
    for (const auto& [moving, receiving] : goal.mating_names) std::cout << moving << " -> " << receiving << "\n";
  return 0;
}
