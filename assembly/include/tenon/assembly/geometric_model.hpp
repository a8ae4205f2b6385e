#pragma once
// The geometric model of a workspace's parts and of the subassembly as a plan
// runs on it (sections 4.6 and 6 of the paper): it answers the planner's
// accessibility questions and checks every accessibility precondition of a
// plan, instead of asking the user.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tenon/geometry/accessibility.hpp"
#include "tenon/geometry/interference.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/planner/questions.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::assembly {

/// Where every part is after some steps of a plan.
struct AssemblyState {
  std::vector<kinematics::Pose> world_T_object;  ///< per workspace object
  /// Per object, the rigid group it belongs to (parts mated so far move together).
  std::vector<int> group;
  /// Per object, the (task, feature-level node) choices that decided its pose.
  std::vector<std::vector<std::pair<int, int>>> placed_by;
  /// Mating features used by the steps so far.
  std::vector<FeatureId> occupied;
  /// Those among them that a close fit or a threading made disappear.
  std::vector<FeatureId> consumed;
  /// The mating pairs of the steps so far, with whether each was consumed.
  std::vector<std::pair<MatingPair, bool>> joints;
};

/// The feature graph of a subassembly (the paper's section 6 and its
/// reference [17]): the features of its parts that are still there, named
/// `part.feature`, with each part's own relations among them, and the
/// relations the operations made between parts: a loose fit leaves its two
/// features overlapping (one inside the other), and what was next to the two
/// mating features of a step is now next to each other across the joint.
struct SubassemblyGraph {
  std::vector<std::string> parts;     ///< object names, workspace order
  std::vector<FeatureId> features;    ///< workspace order
  std::vector<std::string> names;     ///< `part.feature`, parallel to `features`
  struct Edge {
    FeatureRelation relation;
    int a, b;  ///< indices into `features`; for kInclusive, b lies inside a
  };
  std::vector<Edge> edges;
};

class GeometricModel {
 public:
  /// Builds each part's solid: from its `mesh`, or from its size, shape and
  /// features (shafts and threads as cylinders, holes as cavities). A mesh
  /// that cannot be used raises tenon::InvalidInput naming the object, the
  /// file and the problem. The workspace must outlive the model.
  /// With `solve_placements`, each step's pose is the one the solver
  /// finds for the operation's spatial relations, started from the closed
  /// form (it differs when a double-insert's distances are only nearly
  /// equal); without, the closed form alone.
  explicit GeometricModel(const Workspace& workspace, bool solve_placements = true);
  ~GeometricModel();
  GeometricModel(GeometricModel&&) noexcept;
  GeometricModel& operator=(GeometricModel&&) noexcept;

  const Workspace& workspace() const { return *workspace_; }

  /// The bench: every part at its workspace pose, nothing mated.
  AssemblyState Initial() const;

  /// Executes one step: the moving part of `task` (the first operand) and the
  /// parts mated to it so far are placed by the operation's spatial
  /// relations with `mating` (FIT: axes opposed, inserted to the depth of
  /// the hole; THREAD: engaged over the threads' width; DOUBLE-INSERT: both
  /// pairs, to the smaller depth), the receiver staying where it is. When
  /// the first operand's side holds a fixed part and the receiver's does
  /// not, the receiver's side moves instead, to the same relative pose: a
  /// fixed part is never moved.
  void Execute(AssemblyState& state, int task, int node, const std::vector<MatingPair>& mating) const;

  /// The feature graph of the subassembly that holds `object` in `state`.
  SubassemblyGraph FeatureGraph(const AssemblyState& state, int object) const;

  /// Whether `feature` can be reached in `state`: the mating part's profile
  /// swept along the feature's normal axis meets none of the parts, leaving
  /// out the objects in `ignore`. The sweep covers the corridor that the
  /// mating part passes (`ApproachLength`), not the whole scene: what lies
  /// beyond it is an obstacle for the path, not a blocker of the feature.
  /// `partner` is the feature that comes to mate with this one; without it
  /// (a question about a later step, `tenon access`), the largest part is
  /// assumed to come.
  geometry::AccessResult Check(const AssemblyState& state, FeatureId feature, const std::vector<int>& ignore = {},
                               std::optional<FeatureId> partner = std::nullopt) const;

  /// How far out from `feature` its approach is tested (docs/geometry.md):
  /// the length along the axis of what comes to it (the partner's part and
  /// the parts mated to it in `state`; without a partner, the largest part's
  /// diagonal), plus the finger length (the `robot.gripper` section's, else
  /// the default gripper's: half the largest part's size), plus a margin of
  /// the feature's profile size.
  double ApproachLength(const AssemblyState& state, FeatureId feature, std::optional<FeatureId> partner) const;

  /// Two parts that penetrate each other beyond the tolerance.
  struct Clash {
    int a = -1, b = -1;  ///< objects: a among `moved`, b among `stationary`
    geometry::InterferenceResult overlap;
  };
  /// The first pair (in workspace order) of a part of `moved` and a part of
  /// `stationary` whose material overlaps in `state` by more than
  /// `options.tolerance` of the smaller one's volume (docs/geometry.md), or
  /// nothing. A peg in its hole shares nothing with it, however close the
  /// fit: a part's cavities are not material.
  std::optional<Clash> FindInterference(const AssemblyState& state, const std::vector<int>& moved,
                                        const std::vector<int>& stationary,
                                        const geometry::InterferenceOptions& options = {}) const;

 private:
  struct Impl;
  const Workspace* workspace_;
  bool solve_placements_ = true;
  std::unique_ptr<Impl> impl_;
};

/// Answers the planner's questions on the model: the operation in question
/// is executed on its two parts, and the feature is checked there. Says
/// nothing when the feature has too little geometry.
class GeometryAnswerer : public planner::Answerer {
 public:
  explicit GeometryAnswerer(const GeometricModel& model) : model_(model) {}
  std::optional<planner::Answer> Ask(const planner::Question& question) override;

 private:
  const GeometricModel& model_;
};

/// Checks a plan step by step on the model: before each step, the receiving
/// features must be reachable past every part not carried by the robot, and
/// the moving features past the parts mated to the moving part; after it,
/// the moving side at its final pose must not penetrate the stationary side
/// (`FindInterference`), unless backing it off a quarter of the step's
/// insertion travel clears it (seated short against a shoulder; see
/// docs/geometry.md). The first failure is returned as a nogood: the
/// step's choice with the choices that put the parts concerned where they
/// are.
class GeometryValidator : public planner::PlanValidator {
 public:
  explicit GeometryValidator(const GeometricModel& model) : model_(model) {}
  std::optional<planner::Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                                       const planner::GoalNetwork& network) override;

 private:
  const GeometricModel& model_;
};

}  // namespace tenon::assembly
