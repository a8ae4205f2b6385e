// Issue 10 item 8: the grasp optimiser (NLopt COBYLA) against a brute-force
// grid over the same two parameters (position along the candidate, turn), on
// every step of several instances, the fingers' clearance on. Prints one
// Markdown row per step: the best quality each search finds, how far apart
// they are, and the evaluations each made (benchmarks/README.md, "Robot
// commands").
//
//   grasp_search [GRID]     GRID samples per parameter (default 64)

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "instances.hpp"
#include "peg_with_post.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace {

using namespace tenon;

const commands::Grasp* GraspOf(const commands::Step& s) {
  for (const commands::Command& c : s.commands)
    if (c.command == "grasp" && c.grasp) return &*c.grasp;
  return nullptr;
}

struct Totals {
  int steps = 0, within = 0, worse = 0;
  long nlopt = 0, grid = 0;
};

void Compare(const std::string& name, const Workspace& ws, int grid, Totals& totals) {
  planner::FixedAnswerer yes(true);
  planner::PlanOptions po;
  po.answerer = &yes;
  const planner::PlanResult plan = planner::Plan(ws, po);
  if (plan.status != planner::PlanStatus::kPlanned) {
    std::printf("| %s | not planned: %s |\n", name.c_str(), plan.explanation.c_str());
    return;
  }
  const commands::Solids solids(ws);
  commands::Options o;
  o.solids = &solids;
  o.finger_clearance = true;
  const commands::Refinement by_nlopt = commands::Refine(ws, plan, o);
  o.grasp.search = commands::GraspSearch::kGrid;
  o.grasp.grid = grid;
  const commands::Refinement by_grid = commands::Refine(ws, plan, o);
  if (!by_nlopt.ok || !by_grid.ok) {
    std::printf("| %s | not refined: NLopt: %s; grid: %s |\n", name.c_str(), by_nlopt.ok ? "ok" : by_nlopt.reason.c_str(),
                by_grid.ok ? "ok" : by_grid.reason.c_str());
    return;
  }
  for (std::size_t k = 0; k < by_nlopt.steps.size() && k < by_grid.steps.size(); ++k) {
    const commands::Grasp* a = GraspOf(by_nlopt.steps[k]);
    const commands::Grasp* b = GraspOf(by_grid.steps[k]);
    if (!a || !b) continue;
    // How much lower NLopt's best is than the grid's (negative: higher).
    const double gap = (b->quality - a->quality) / b->quality * 100;
    const double ratio = static_cast<double>(b->evaluations) / std::max(a->evaluations, 1);
    std::printf("| %s | %zu %s | %s | %.6g | %s | %.6g | %.2f%% | %d | %d | %.1f |\n", name.c_str(), k + 1,
                by_nlopt.steps[k].moving.c_str(), a->candidate.c_str(), a->quality, b->candidate.c_str(), b->quality, gap,
                a->evaluations, b->evaluations, ratio);
    ++totals.steps;
    if (gap <= 1.0) ++totals.within;
    if (gap > 1.0) ++totals.worse;
    totals.nlopt += a->evaluations;
    totals.grid += b->evaluations;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int grid = argc > 1 ? std::atoi(argv[1]) : 64;
  std::printf("| instance | step | NLopt's candidate | NLopt's quality | grid's candidate | grid's quality | NLopt below the grid | "
              "NLopt evaluations | grid evaluations (%d x %d a candidate) | ratio |\n",
              grid, grid);
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  Totals t;
  for (const char* example : {"huber", "arbib", "torras"})
    Compare(std::string("examples/") + example + ".yaml",
            LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/" + example + ".yaml"), grid, t);
  Compare("peg beside a post", ParseWorkspace(bench::PegWithPost(), "peg.yaml", "."), grid, t);
  for (std::uint64_t seed : {1, 2, 3}) {
    Workspace w = instances::ManyTasks(4, 16, seed, 3.0);
    w.robot.accuracy_position = 0;
    w.robot.accuracy_angle = 0;
    Compare("ManyTasks(4, 16, seed " + std::to_string(seed) + ", pitch 3)", w, grid, t);
  }
  std::printf("\n%d steps: %d with NLopt's best within 1%% of the grid's, %d more than 1%% below; evaluations %ld (NLopt) "
              "against %ld (grid), %.1f times fewer\n",
              t.steps, t.within, t.worse, t.nlopt, t.grid, static_cast<double>(t.grid) / std::max(t.nlopt, 1L));
  return 0;
}
