#pragma once
// A plan executed on the simulated tactical level, with the strategic
// planner repairing it from the feedback (section 4 and figure 4 of the
// paper: "problems encountered at any of the levels will percolate to change
// decisions made at higher levels"; docs/execution.md).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/commands/step.hpp"
#include "tenon/execution/faults.hpp"
#include "tenon/execution/world.hpp"
#include "tenon/motion/motion.hpp"
#include "tenon/motion/validator.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::execution {

/// The section 3.3 feedback of one command (the fields its command has).
struct Feedback {
  /// `success`, `failure`, `dropped` (a motion), `pose-not-achieved` (a motion).
  std::string result = "success";
  std::string phase;   ///< grasp failure: `preshape` or `grip`
  std::string reason;  ///< in words: `obstacle box`, `unstable`, `jammed`, ...
  /// insert, double-insert: the actual insertion amount (length).
  std::optional<double> inserted;
  /// thread: rotation achieved (degrees), travel along the axis (length),
  /// termination torque (N x length).
  std::optional<double> rotation, travel, torque;
  /// pose not achieved: the held part's current pose and the unexecuted
  /// path segment (positions of the part's origin, workspace): [from, to]
  /// without an arm; with one, from the current position through the
  /// remaining waypoints of the robot's path to the motion's end.
  std::optional<kinematics::Pose> pose;
  std::vector<Eigen::Vector3d> unexecuted;
  /// pose not achieved with an arm: the unexecuted part of the robot's path
  /// in joint space (the joint vector where it stopped, then the remaining
  /// waypoints), radians.
  std::vector<kinematics::JointVector> unexecuted_joints;
  /// dropped: where the part came to rest.
  std::optional<kinematics::Pose> landed;
  /// dropped on the robot's path (with an arm): the pose it had at the
  /// point of the path where it fell, from which it landed.
  std::optional<kinematics::Pose> fell_from;
  std::string fault;   ///< the injected fault behind it, if any
};

/// One event of the log: a command, what the tactical level said, and the
/// strategic planner's repair when it failed.
struct Event {
  int step = 0;         ///< 1-based position in the plan's sequence
  int task = 0;         ///< 1-based task
  std::string command;  ///< a command name, or `fixture`, `back-out`, `return`, `replan`
  std::string object;
  Feedback feedback;
  std::string repair;   ///< empty when the command succeeded
  std::string repair_kind;  ///< `more-compliance`, `regrip`, `another-grasp`, `regrasp-dropped`, `another-path`, `nogood`
};

struct ExecuteOptions {
  std::uint64_t seed = 1;
  /// Faults at random: each command execution fails with this probability
  /// (docs/execution.md says which fault each command gets). 0: none.
  double fault_rate = 0;
  std::vector<Fault> faults;  ///< from a file
  /// Stop at the first failure instead of repairing.
  bool replan = true;
  /// Called after every event with the world and the log so far.
  std::function<void(const WorldState&, const std::vector<Event>&)> on_event;
  /// Repairs before the run gives up (a guard against endless loops).
  int max_repairs = 200;
};

/// The outcome of one run.
struct RunResult {
  bool assembled = false;
  std::vector<Event> events;
  int repairs = 0;
  int failures = 0;
  int executed = 0;               ///< steps completed
  int replans = 0;                ///< times the strategic planner replanned
  std::map<std::string, int> failures_by_kind;
  std::map<std::string, int> repairs_by_kind;
  std::vector<double> repair_ms;  ///< wall time of each strategic repair that replanned
  /// The planner's part of each (the search, with the validators and, with
  /// an arm, the paths); the rest is the refinement of the plan's commands.
  std::vector<double> search_ms;
  planner::PlanResult plan;       ///< the plan finally executed
  std::vector<commands::Step> steps;
  /// With an arm: the robot's path of each step of `plan` (execution
  /// order), as the motion room planned them; empty without an arm.
  std::vector<motion::StepPath> paths;
  /// With an arm: the steps whose path was planned again at run time on the
  /// world as it was (a part not where the plan put it, another grasp).
  int paths_planned = 0;
  WorldState world;
  std::string reason;             ///< when not assembled: the step and what failed
};

/// The strategic planner with run-time knowledge: the workspace, the solid
/// model (may be null: the rules alone), the planner's options (its
/// answerer; the validator is set here) and the commands' (the fingers'
/// clearance; the solid model is set here).
class Executor {
 public:
  Executor(const Workspace& workspace, const assembly::GeometricModel* model, planner::PlanOptions plan_options,
           commands::Options commands_options = {});
  ~Executor();

  /// Plans and refines the first plan (no run-time knowledge). Returns false
  /// with the reason when there is no plan or no commands.
  bool Prepare(std::string& reason);
  const planner::PlanResult& initial_plan() const { return plan_; }
  const std::vector<commands::Step>& initial_steps() const { return refined_.steps; }
  /// With an arm: the robot's path of each initial step (else empty).
  const std::vector<motion::StepPath>& initial_paths() const { return paths_; }
  /// Whether the workspace has an arm (the steps are executed on its paths).
  bool has_robot() const { return robot_.has_value(); }
  /// The step command names and the features, for checking a faults file.
  FaultScope Scope() const;

  /// Executes the prepared plan once. Deterministic for given options.
  RunResult Run(const ExecuteOptions& options) const;

 private:
  const Workspace& ws_;
  const assembly::GeometricModel* model_;
  planner::PlanOptions plan_options_;
  commands::Options commands_options_;
  planner::PlanResult plan_;
  /// The first plan's refinement (its steps, and the records a replan's
  /// refinement reuses).
  commands::Refinement refined_;
  std::vector<motion::StepPath> paths_;
  std::optional<motion::RobotModel> robot_;
  /// The robot's check of every plan (its cache of step paths is kept
  /// across runs: a step's path depends on the step alone, not on what was
  /// planned before, docs/motion.md).
  std::unique_ptr<motion::PathValidator> path_validator_;
  /// The parts' solids the refinement of every plan uses (built once, not
  /// at each replan's refinement).
  std::unique_ptr<commands::Solids> solids_;

  /// Plans with the run-time validator `runtime` first in the chain, then
  /// the solid model's and, with an arm, the robot's (reordering around
  /// blocked paths); `paths` receives the steps' paths of a plan.
  /// `executed`: the steps done, in order (task, its mating pairs); the plan
  /// is searched in a copy of the workspace where they are pinned (their
  /// features named in the task, their order first), so that a replan is one
  /// search over what is left (docs/execution.md).
  planner::PlanResult PlanWith(planner::PlanValidator& runtime, std::vector<motion::StepPath>& paths,
                               const std::vector<std::pair<int, std::vector<MatingPair>>>& executed = {}) const;
  /// The commands of a plan (commands::Refine with the solids kept here);
  /// with `previous`, the refinement of the plan before, only the steps
  /// that differ from its steps are refined again (commands::RefineIncremental).
  commands::Refinement RefinePlan(const planner::PlanResult& plan, const commands::Refinement* previous = nullptr) const;
};

/// The invariant of the log (docs/execution.md): every event names a step
/// and a command and says a result; a failure has a repair unless it ended
/// the run; every step executed ends with a successful manipulation and a
/// release, in plan order. Empty when it holds.
std::vector<std::string> CheckLog(const std::vector<Event>& events, int steps_executed);

/// The JSON document of one run (docs/execution.md), given the plan's JSON.
std::string RunJson(const Workspace& workspace, const RunResult& run, const std::string& plan_json);
/// The log in text, one event a line, and the outcome.
std::string RunText(const Workspace& workspace, const RunResult& run);

}  // namespace tenon::execution
