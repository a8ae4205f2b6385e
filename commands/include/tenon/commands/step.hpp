#pragma once
// One step of a plan as the robot executes it (docs/commands.md):
// the part that moves, the section 4.7 subgoals and relations, the pose they
// solve to, and the section 3.3 commands.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tenon/kinematics/spatial.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::commands {

/// A point, an oriented axis (line) or a plane (point and normal), in the
/// frame named by `frame`: an object's name (object frame) or `workspace`.
struct Entity {
  enum class Kind { kPoint, kAxis, kPlane };
  Kind kind = Kind::kPoint;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit; axis direction or plane normal
  std::string frame = "workspace";
  std::string name;  ///< `part-b.b1.axis`, or empty
};

/// One section 4.7 subgoal of a step, in words, with what became of it.
struct Subgoal {
  std::string what;        ///< "stabilize part-a", "orient part-a: a3's normal parallel to the workspace Z axis"
  bool mandatory = true;
  /// "holds" (already true), "applied" (made true by this step), "relaxed"
  /// (a desirable subgoal given up), "solved" (by the relations below).
  std::string status;
  std::string note;        ///< why relaxed, how applied
};

/// An oriented box: its centre and axes (world_T_box) and half extents.
struct Box {
  kinematics::Pose world_T_box = kinematics::Pose::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

/// The paper's grasp command's object structure (section 3.3) and the
/// gripper's configuration.
struct Grasp {
  struct Contact {
    std::string feature;       ///< `part-b.b3`, or `part-b.body` for a grasp across the body
    Eigen::Vector3d position;  ///< workspace, at the pick
  };
  std::vector<Contact> features;
  std::vector<Entity> mating_axes;   ///< the moving part's mating features' normal axes, workspace, at the pick
  double compliance_measure = 0;     ///< 0 firm .. 10 most compliant
  std::string operation;             ///< the operation's verb
  kinematics::Pose world_T_gripper = kinematics::Pose::Identity();  ///< at the pick
  double opening = 0;                ///< length
  double force = 0;                  ///< N
  std::string why;                   ///< why this grasp
  std::vector<std::string> rejected; ///< each rejected candidate with its reason
  std::string candidate;             ///< the chosen candidate, in words
  double quality = 0;                ///< GraspQuality of the chosen grasp
  double position = 0, turn = 0;     ///< its parameters: along the feature (0..1), turn (deg)
  int evaluations = 0;               ///< grasp evaluations over all candidates
  std::vector<Box> fingers;          ///< both fingers at the part's final pose, workspace
};

/// One command of section 3.3, or one of the additions (approach, retreat, release).
struct Command {
  /// `grasp`, `oppose`, `align-point`, `place`, `approach`, `insert`,
  /// `thread`, `double-insert`, `release`, `retreat`.
  std::string command;
  std::string object;             ///< the carried object (grasp, reorientations, release)
  /// Reorientations: the first in the object frame, the others in the workspace frame.
  std::vector<Entity> args;
  /// insert, thread: one axis; double-insert: two (workspace, the motion's direction).
  std::vector<Entity> axes;
  /// [along, across, across], length per N.
  Eigen::Vector3d compliance = Eigen::Vector3d::Zero();
  /// insert, double-insert: travel past the mouth (length); thread: rotation
  /// (degrees); approach, retreat: distance (length).
  double amount = 0;
  std::optional<Grasp> grasp;     ///< grasp only
  std::string why;
};

/// What the insertion model (whitney.hpp) and NLopt chose for a step.
struct ComplianceChoice {
  std::string model;              ///< "peg-in-hole" (Whitney 1982) or "thread-start"
  double clearance_ratio = 0;     ///< (D - d) / D
  double friction = 0;
  double lateral_error = 0;       ///< length, from the robot's accuracy
  double angular_error = 0;       ///< rad
  double chamfer = 0;             ///< length, hole's plus peg's
  double tip_distance = 0;        ///< fingertips to the moving feature's centre along the axis
  bool chamfer_crossing = true;   ///< the lateral error is within the chamfer and the clearance
  bool wedging_free = true;       ///< over the whole error box
  bool jamming_free = true;       ///< over the whole error box
  bool two_point = false;         ///< two-point contact somewhere in the box
  double two_point_depth = 0;     ///< the shallowest, length
  double tilt = 0;                ///< the largest tilt entering the hole, rad
  double peak_force = 0;          ///< worst-case peak insertion push, N
  std::string peak_phase;         ///< chamfer, one-point, two-point, free
  double lateral = 0, axial = 0, angular = 0;  ///< the chosen compliances
  double center = 0;              ///< compliance centre ahead of the fingertips, length
  Eigen::Vector3d compliance = Eigen::Vector3d::Zero();  ///< [along, across, across]
  double required_lateral = 0;    ///< the tip compliance the errors need (the measure's input)
  double measure = 0;             ///< 0..10
  int evaluations = 0;            ///< model evaluations by NLopt
  std::string why;
};

/// One step of the plan, in execution order.
struct Step {
  int task = 0;  ///< 1-based
  std::string instruction;
  Operation operation = Operation::kFit;
  std::string moving;       ///< the object the robot carries
  std::string stationary;   ///< the object it is mated to
  std::vector<std::string> carried;  ///< every object that moves with `moving` (itself first)
  std::string why_moving;   ///< fixed, mass comparison or tie
  std::vector<Subgoal> subgoals;
  /// The spatial relations solved for the moving part's pose, first
  /// argument on the moving part (`object.feature`), stationary part held.
  std::vector<Relation> relations;
  kinematics::Pose world_T_moving = kinematics::Pose::Identity();  ///< after the step
  std::string solve_status; ///< "solved", "inconsistent" or "undecided"
  int dof = 0;              ///< freedom the relations leave the moving part
  std::vector<std::string> free_motions;  ///< described
  /// FIT with an angle of rotation and keying details on both sides: the
  /// turn about the stationary axis (degrees, right-handed, in (-180, 180])
  /// that lines the moving part's keys up with the stationary ones, applied
  /// before the move along the axis; nothing otherwise.
  std::optional<double> keying_rotation;
  ComplianceChoice compliance;
  std::vector<Command> commands;
};

}  // namespace tenon::commands
