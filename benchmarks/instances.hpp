#pragma once
// Seeded random workspaces for the planner's property tests and benchmarks:
// plates with many holes (some with threads beside them), pegs, threaded
// parts and double pegs, in feasible and infeasible sets.

#include <cstdint>

#include "tenon/workspace/workspace.hpp"

namespace tenon::instances {

struct RandomOptions {
  int plates = 1;
  int holes_per_plate = 6;
  int pegs = 3;           ///< parts with one shaft, fitted into a plate
  int bolts = 1;          ///< parts with an external thread, threaded into a plate's internal thread
  int double_pegs = 1;    ///< parts with two shafts, double-inserted into a plate
  double thread_chance = 0.3;   ///< chance that a hole has an internal thread beside it
  bool partial_order = false;   ///< add a few random `order` constraints instead of the list order
};

/// A random workspace; the same seed gives the same workspace.
Workspace RandomWorkspace(std::uint64_t seed, const RandomOptions& options = {});

/// `pegs` identical pegs to fit into a plate with `holes` identical holes:
/// infeasible when pegs > holes.
Workspace PegsIntoHoles(int pegs, int holes);

/// About `tasks` tasks over about `features` features: plates with rows of
/// holes of a few sizes, and one peg per task. Feasible. The holes of a
/// plate stand on a 10 x 10 grid of `pitch` (0.2: the planner's and the
/// execution's benchmarks; their pegs are then closer than a gripper's
/// fingers would need); a plate is 20 square, or wider when the grid needs
/// it, and the grid is centred on (0.9, 0.9) as with the pitch of 0.2. With
/// that pitch every part starts at the origin; with any other, the plates
/// stand in a row along x, 5 apart, and the pegs lie in rows beyond them.
Workspace ManyTasks(int tasks, int features, std::uint64_t seed, double pitch = 0.2);

}  // namespace tenon::instances
