#pragma once
// A serial arm of revolute joints described by standard Denavit-Hartenberg
// rows: forward kinematics, the geometric Jacobian and joint limits. Lengths
// are in whatever unit the rows are written in (the workspace's, mm by
// default); angles are radians everywhere in this API.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tenon/core/error.hpp"
#include "tenon/kinematics/spatial.hpp"

namespace tenon::kinematics {

/// A joint vector, one angle (rad) a joint, in the order of the DH rows.
using JointVector = Eigen::VectorXd;

/// The geometric Jacobian: 6 rows, one column a joint. Rows 0-2 are the
/// linear velocity of the tool point (length unit / rad), rows 3-5 the angular
/// velocity (rad / rad), both in the world frame.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One revolute joint as a standard (distal) DH row: frame i-1 to frame i is
/// `Rz(q + offset) * Tz(d) * Tx(a) * Rx(alpha)`, q the joint value.
struct DhRow {
  /// Link length along x_i, length unit.
  double a = 0.0;
  /// Link twist about x_i, rad.
  double alpha = 0.0;
  /// Link offset along z_{i-1}, length unit.
  double d = 0.0;
  /// Added to the joint value to give the DH theta, rad.
  double offset = 0.0;
  /// Lowest allowed joint value q (not theta), rad.
  double lower = -3.141592653589793;
  /// Highest allowed joint value q (not theta), rad.
  double upper = 3.141592653589793;
};

/// Which closed-form inverse kinematics an arm's geometry admits.
enum class ArmStructure {
  kGeneral,        ///< none: only the numerical solver applies
  kThreeParallel,  ///< UR type: joints 2-4 parallel, alpha = (90, 0, 0, 90, -90, 0) deg
  kSphericalWrist, ///< PUMA type: axes 4-6 meet in a point, alpha = (90, 0, -90, 90, -90, 0) deg
};

/// Spelling of a structure for messages: "general", "three-parallel", "spherical-wrist".
const char* ArmStructureName(ArmStructure structure);

/// A serial arm of revolute joints: DH rows, joint limits, the base pose in
/// the world (`world_T_base`) and the tool on the flange (`flange_T_tool`,
/// the flange being DH frame n). Immutable except for the two poses.
class SerialArm {
 public:
  /// An arm from its DH rows, in order from the base. `name` is for messages.
  /// Throws tenon::InvalidArgument when there are no rows, when a row has a
  /// non-finite a, alpha, d, offset, lower or upper (the message names the
  /// row as "DH row i (joint i+1)" and the field), when a row's lower > upper
  /// or when a pose is not rigid. Twists within 1e-12 rad of a multiple of
  /// 90 degrees are taken as exact.
  explicit SerialArm(std::vector<DhRow> rows, const Pose& world_T_base = Pose::Identity(),
                     const Pose& flange_T_tool = Pose::Identity(), std::string name = "dh");

  /// Number of joints (rows).
  int Dof() const { return static_cast<int>(rows_.size()); }
  /// The DH rows as given.
  const std::vector<DhRow>& Rows() const { return rows_; }
  /// The name given at construction ("ur5e", "puma560", "dh", ...).
  const std::string& Name() const { return name_; }
  /// Which closed-form inverse kinematics applies (decided from the rows).
  ArmStructure Structure() const { return structure_; }
  /// Where the arm's base (DH frame 0) is in the world.
  const Pose& WorldTBase() const { return world_T_base_; }
  /// The tool frame in the flange (DH frame n) frame.
  const Pose& FlangeTTool() const { return flange_T_tool_; }
  /// Moves the base. Throws tenon::InvalidArgument if the pose is not rigid.
  void SetWorldTBase(const Pose& world_T_base);
  /// Changes the tool. Throws tenon::InvalidArgument if the pose is not rigid.
  void SetFlangeTTool(const Pose& flange_T_tool);

  /// Lower joint limits, rad.
  JointVector LowerLimits() const;
  /// Upper joint limits, rad.
  JointVector UpperLimits() const;
  /// Whether every joint value lies within its limits, widened by `tolerance` rad.
  /// Throws tenon::InvalidArgument if q has the wrong size.
  bool WithinLimits(const JointVector& q, double tolerance = 0.0) const;
  /// Brings every joint value into its limits by adding multiples of 2 pi,
  /// choosing among several admissible values the one nearest the
  /// corresponding entry of `reference`. Returns false (q then unspecified)
  /// if some joint has no admissible value. Values within 1e-10 rad outside a
  /// limit are clamped onto it. Throws tenon::InvalidArgument on wrong sizes.
  bool WrapIntoLimits(JointVector& q, const JointVector& reference) const;
  /// The same on Dof() values at `q` and at `reference` (no size check, no
  /// allocation: the closed-form solver's fixed-size storage).
  bool WrapIntoLimits(double* q, const double* reference) const;
  /// Whether joint `index` (0-based, no range check) has an admissible value
  /// for q: one that `WrapIntoLimits` would accept for that joint (q within
  /// its limits up to 2 pi turns and the same 1e-10 rad slack; finite).
  bool Admissible(int index, double q) const;

  /// DH frame i-1 to frame i (i from 1 to Dof()) at joint value q_i (rad).
  Pose LinkTransform(int i, double q_i) const;
  /// The same from the cosine and sine of the DH theta (q_i + offset), which
  /// the closed-form solver has without calling cos and sin.
  Pose LinkTransformCosSin(int i, double cos_theta, double sin_theta) const;
  /// Forward kinematics to the flange: `base_T_flange` (DH frame n in frame 0).
  /// Throws tenon::InvalidArgument if q has the wrong size.
  Pose BaseTFlange(const JointVector& q) const;
  /// The same on Dof() values at `q` (no size check, no allocation).
  Pose BaseTFlange(const double* q) const;
  /// Forward kinematics: `world_T_tool` = world_T_base * base_T_flange(q) * flange_T_tool.
  /// Throws tenon::InvalidArgument if q has the wrong size.
  Pose WorldTTool(const JointVector& q) const;
  /// Every DH frame in the world: element i is `world_T_frame_i`, i = 0
  /// (the base) to Dof() (the flange), followed by the tool frame (Dof()+2
  /// poses). Throws tenon::InvalidArgument if q has the wrong size.
  std::vector<Pose> WorldTFrames(const JointVector& q) const;
  /// The geometric Jacobian of the tool point at q, world frame, linear rows
  /// over angular rows (see `Jacobian`). Throws tenon::InvalidArgument if q
  /// has the wrong size.
  kinematics::Jacobian ToolJacobian(const JointVector& q) const;

  /// A characteristic length of the arm: the sum over rows of |a| + |d|
  /// (length unit); at least 1. Used to weigh orientation against position.
  double Reach() const { return reach_; }

 private:
  void CheckSize(const JointVector& q, const char* what) const;
  // start * base_T_flange(q), q of the right size.
  Pose Chain(const double* q, const Pose& start) const;

  std::vector<DhRow> rows_;
  std::vector<double> cos_alpha_;
  std::vector<double> sin_alpha_;
  Pose world_T_base_;
  Pose flange_T_tool_;
  std::string name_;
  ArmStructure structure_ = ArmStructure::kGeneral;
  double reach_ = 1.0;
};

}  // namespace tenon::kinematics
