#pragma once
// A plan's steps refined to the robot's commands (sections 3.3 and 4.7 of
// the paper; docs/commands.md).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tenon/commands/grasp.hpp"
#include "tenon/commands/step.hpp"
#include "tenon/commands/whitney.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/solver/summary.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::commands {

struct Options {
  /// Distance of the approach point from the mouth of the stationary
  /// feature, along its normal (length); <= 0: the moving feature's largest
  /// profile size.
  double approach_distance = 0;
  /// Safety factor of the grip on the part's weight.
  double grip_safety = 2.0;
  /// The parts' solids for the fingers' clearance; nullptr: Refine builds
  /// them (once per call; the validator keeps one).
  const Solids* solids = nullptr;
  /// Check the fingers' clearance on the solid model (`tenon plan
  /// --commands --finger-clearance`; `--no-finger-clearance` leaves it out):
  /// the fingers against the other parts' material at the final pose and
  /// along the last approach, their cavities (holes, bores) not counted, so
  /// a finger may enter a hole but not cut into a wall. On by default.
  bool finger_clearance = true;
  /// How the grasp's parameters are searched (NLopt, or a grid for the benchmark).
  GraspOptions grasp;
};

/// What one refined step read of the bench, and what it did there:
/// RefineIncremental reuses a step whose record matches the bench it meets
/// (docs/commands.md). A step reads the members of the rigid groups of its
/// task's two objects (which side moves, the masses, what is carried), the
/// poses of those two objects (the turn of the stationary side, the solved
/// pose, the grasp at the pick and the insertion from it) and the features
/// the moving part used before (the fingers keep off them); with the
/// fingers' clearance, every part's pose too (the grasp's obstacles). The
/// other members' poses are read only by the faces found flush with or
/// against the stationary side at the final pose, which are computed again
/// on the bench met each time the step is taken.
struct StepRecord {
  int task = -1;
  std::vector<MatingPair> mating;
  OperatorStructure op;
  std::vector<int> first_side, second_side;  ///< the members of the task's first and second object's groups, by index
  kinematics::Pose first_pose = kinematics::Pose::Identity(), second_pose = kinematics::Pose::Identity();  ///< those two objects'
  int moving = -1, stationary = -1;          ///< object indices
  std::vector<FeatureId> used;               ///< the moving part's used features, in order
  /// Whether the grasp checked the fingers' clearance; if so, the region it
  /// looked at and the parts it found there with their poses
  /// (ClearanceScope): a part elsewhere cannot change the step.
  bool fingers_checked = false;
  Eigen::AlignedBox3d clearance_region;
  std::vector<std::pair<int, kinematics::Pose>> clearance_poses;
  /// What it did: the turn of the stationary side (subgoal 2), the commands
  /// the flush faces gave (`commands[faces_begin, faces_end)` of the step),
  /// the features it used.
  std::optional<kinematics::Pose> turn;
  std::size_t faces_begin = 0, faces_end = 0;
  std::vector<FeatureId> used_added;
  long grasp_evaluations = 0, compliance_evaluations = 0;
  /// The insertions it solved (OptimizeCompliance, deterministic): a later
  /// step, or a step of a later refinement, with the same task and ranges,
  /// bit for bit, takes the solution.
  struct Insertion {
    InsertionTask task;
    ComplianceRanges ranges;
    ComplianceSolution solution;
  };
  std::vector<Insertion> insertions;
};

/// The commands of a plan, or why there are none.
struct Refinement {
  bool ok = false;
  std::vector<Step> steps;  ///< in execution order
  std::string reason;       ///< when !ok: the step and what failed
  /// When !ok: the position in `plan.sequence` of the step that failed
  /// (-1 when the plan itself was not refinable), and what failed: "grasp",
  /// "insertion", "fixed".
  int failed_step = -1;
  std::string failed_what;
  /// Model evaluations: grasp candidates' (GraspQuality with clearance) and
  /// the insertion model's (WorstCase), over all steps.
  long grasp_evaluations = 0;
  long compliance_evaluations = 0;
  /// One record for each step of `steps` (RefineIncremental's input).
  std::vector<StepRecord> records;
  /// RefineIncremental: the steps taken from the previous refinement; 0
  /// from Refine. The one field in which the two differ.
  int reused = 0;
};

/// Refines every step of a planned `plan` (status planned) on `workspace`:
/// which part moves (a fixed part never, nor what is mated to one; otherwise
/// the lighter side, ties the task's first object), the section 4.7
/// subgoals, the relations solved into the moving part's pose, and the
/// commands. Poses in the workspace frame, lengths in the file's unit. A
/// plan that is not planned, or a step whose two sides are both held by a
/// fixed part, gives ok = false with the reason. Never throws on user data
/// that loaded.
Refinement Refine(const Workspace& workspace, const planner::PlanResult& plan, const Options& options = {});

/// Refine's result, exactly (every field but `reused`), computed again only
/// for the steps of `plan` whose record in `previous` does not match: a step
/// is taken from `previous` when it is the same task with the same mating
/// pairs and operator structure and meets the same bench where it reads it
/// (StepRecord), its flush faces found again, as the executed steps before
/// a replan's failed step do, and the steps after it whose groups, parts
/// and moving part's features the change did not touch. `previous` must be
/// a refinement of a plan on the same `workspace` with the same `options`
/// (docs/commands.md).
Refinement RefineIncremental(const Workspace& workspace, const planner::PlanResult& plan, const Refinement& previous,
                             const Options& options = {});

/// A step's relations solved for its moving part.
struct RelationSolution {
  bool ok = false;     ///< false: a relation cannot be put to the solver (`error` says why)
  std::string error;   ///< when !ok: the relation's location and the problem
  std::string status;  ///< the solver's: "solved", "inconsistent" or "undecided"
  kinematics::Pose world_T_moving = kinematics::Pose::Identity();  ///< the moving part's solved pose
  int dof = 0;         ///< freedom the relations leave the moving part
  std::vector<solver::FreeMotion> free_motions;  ///< each with its axis (world frame)
};

/// Solves `relations` (section 4.7) for `moving` (an object index), free
/// from `world_T_start`, with `stationary` held at `world_T_stationary`: one
/// start, no conflict search. Refine's solve of each step, and the one the
/// viewer's freedom arrows read (src/view.cpp), so that both see the same
/// pose and motions. The first `operation_relations` relations are labelled
/// as the step's, the others as the workspace's. Never throws on user data
/// that loaded.
RelationSolution SolveStepRelations(const Workspace& workspace, int moving, const kinematics::Pose& world_T_start,
                                    int stationary, const kinematics::Pose& world_T_stationary,
                                    const std::vector<Relation>& relations,
                                    std::size_t operation_relations = static_cast<std::size_t>(-1));

/// The mass of `object` in kg: its `mass`, or its volume x 7850 kg/m^3
/// (steel) with the volume in the cube of `units` (mm when empty or unknown).
double Mass(const Object& object, const std::string& units);

}  // namespace tenon::commands
