#pragma once
// The grasp of a moving part by a parallel-jaw gripper, chosen by NLopt
// (docs/commands.md, "Grasp").

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tenon/commands/clearance.hpp"
#include "tenon/commands/step.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::commands {

/// The gripper `robot` describes, or, without `gripper`, the default sized
/// to the parts: tenon::WorkspaceGripper (tenon/workspace/gripper.hpp), the
/// one definition the solid model's approach corridor also reads. A grasp
/// (ChooseGrasp) with the default gripper sizes its fingers to the part it
/// holds: 0.25, 0.1 and 1 of the part's smallest extent.
Robot::Gripper EffectiveGripper(const Workspace& workspace);

/// What the grasp must do and where it must stay clear.
struct GraspProblem {
  int object = -1;                      ///< the moving part (index into objects)
  kinematics::Pose world_T_pick = kinematics::Pose::Identity();   ///< its pose where it is picked
  kinematics::Pose world_T_final = kinematics::Pose::Identity();  ///< its pose after the step
  /// The last approach: the part comes to world_T_final along `approach`
  /// (world, unit, the direction of motion) over `standoff`.
  Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();
  double standoff = 0;
  /// Features the fingers must not touch (this step's mating features and
  /// those used by earlier steps), indices into the object's features.
  std::vector<int> excluded;
  /// Excluded shafts that enter the receiver only `length` back from their
  /// free end (a pin longer than its hole is deep): the part's body may be
  /// held on the rest of the shaft, which stays outside, unless the shaft
  /// is marked `grasp: false`.
  struct Entering {
    int feature = -1;
    double length = 0;
  };
  std::vector<Entering> entering;
  double mass = 0;                      ///< kg, what the grasp carries
  double safety = 2;                    ///< on every load
  /// The insertion's push on the part (N), along -normal of the moving
  /// feature, at its centre (`load_point`, object frame; `load_axis` the
  /// feature's normal, object frame); a thread's turning torque (N length) about it.
  double push = 0;
  double torque = 0;
  Eigen::Vector3d load_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d load_axis = Eigen::Vector3d::UnitZ();
  /// The parts the fingers must clear: object and world pose at the final
  /// pose; `carried` ones move with the part along the approach.
  struct Obstacle {
    int object = -1;
    kinematics::Pose world_T_object = kinematics::Pose::Identity();
    bool carried = false;
  };
  std::vector<Obstacle> obstacles;
  const Solids* solids = nullptr;       ///< nullptr: no clearance check
};

/// What the fingers' clearance of a grasp looked at (ChooseGrasp): the
/// region that every finger of every candidate stays within, with a
/// finger's thickness about it, at the final pose and along the last
/// approach; and the obstacles, not carried, whose solid's world box meets
/// it. A part outside the region, wherever it lies, cannot change the grasp
/// (RefineIncremental reuses a step on that). Empty without solids.
struct ClearanceScope {
  Eigen::AlignedBox3d region;
  std::vector<int> near;  ///< indices into GraspProblem::obstacles
};

/// The obstacles of `obstacles`, not carried, whose solid's world box meets
/// `region`: indices, in order.
std::vector<int> ObstaclesMeeting(const Solids& solids, const std::vector<GraspProblem::Obstacle>& obstacles,
                                  const Eigen::AlignedBox3d& region);

enum class GraspSearch { kNlopt, kGrid };

struct GraspOptions {
  GraspSearch search = GraspSearch::kNlopt;
  int grid = 64;  ///< kGrid: samples per parameter
};

/// Chooses the grasp. Candidates: each cylindrical surface or shaft of the
/// part (jaws across the diameter) and each pair of opposite outward faces;
/// never an excluded, hidden or `grasp: false` feature; when none is
/// feasible, the part's own body (across a cylinder's diameter or a box's
/// sides), with no contact on a forbidden feature. Each candidate's two
/// continuous parameters, where along the feature and the turn about the
/// closing axis (or, on a round feature, about its axis), are chosen by
/// NLopt (COBYLA) to maximise the grasp quality under the constraints: the
/// opening within the gripper's range; both fingers clear of the other parts
/// at the final pose and at four more points of the last approach; no
/// forbidden contact. The force is then the least that holds the loads with
/// the safety factor; beyond the gripper's force the candidate is rejected.
/// `ok` false when no candidate is left; `why` and `rejected` say why.
/// `scope`, when given, receives what the clearance looked at.
Grasp ChooseGrasp(const Workspace& workspace, const GraspProblem& problem, bool& ok, const GraspOptions& options = {},
                  ClearanceScope* scope = nullptr);

/// The grasp quality (docs/commands.md): the largest factor by which the
/// loads (weight at the centre of mass, the push at the load point, the
/// torque) can grow before a two-pad soft-finger grasp with the gripper's
/// full force slips, the task-oriented measure of Li and Sastry (1988) for
/// a parallel-jaw grasp. `a`, `b` the contacts, `approach` the finger
/// direction, object frame; `gravity` the unit weight direction, object frame.
double GraspQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Robot::Gripper& gripper,
                    const GraspProblem& problem, const Eigen::Vector3d& gravity);

}  // namespace tenon::commands
