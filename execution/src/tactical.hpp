#pragma once
// The simulated tactical level's physical models (docs/execution.md): the
// seeded pose error, the insertion and threading outcomes, where a dropped
// part comes to rest.

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "tenon/execution/executor.hpp"
#include "tenon/execution/world.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::execution::detail {

/// A deterministic stream of uniform numbers: std::mt19937_64 seeded by a
/// splitmix64 mix of the run's seed and a stream key, read 53 bits at a time
/// (so the numbers do not depend on the standard library's distributions).
class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t key);
  /// Uniform in [0, 1).
  double Uniform();

 private:
  std::mt19937_64 engine_;
};

/// The pose error of the robot before contact: the lateral error uniform
/// over the disc of radius `accuracy_position` across `axis`, the tilt
/// uniform in [0, accuracy_angle] about a uniformly chosen axis across it.
struct PoseError {
  Eigen::Vector3d lateral = Eigen::Vector3d::Zero();  ///< workspace, across the axis (length)
  double tilt = 0;                                    ///< rad
  Eigen::Vector3d tilt_axis = Eigen::Vector3d::UnitX();
};
PoseError DrawError(Stream& stream, const Robot& robot, const Eigen::Vector3d& axis);

/// The share of the pose error the wrist's passive compliance takes up:
/// where `across` (length per N) sits in the robot's lateral range, on a
/// log scale, in [0, 1].
double Absorbed(double across, const Robot& robot);

/// One peg in one hole.
struct PegInHole {
  double hole = 0, peg = 0;  ///< diameters (profile sizes), length
  double chamfer = 0;        ///< hole's plus peg's
  double friction = 0.3;
  double depth = 0;          ///< travel past the mouth
};
/// The insertion of one peg: lands on the rim (inserted 0) when the lateral
/// error left after the compliance exceeds the chamfer plus the radial
/// clearance; wedges at Whitney's two-point depth when the tilt left can
/// wedge (tilt >= c / mu) and that depth is short of the full one; jams at
/// `jam_fraction` of the depth under an injected jam; else goes in fully.
Feedback Insert(const PegInHole& fit, const PoseError& error, double absorbed, bool jam, double jam_fraction);

/// A threading: cross-threads when the tilt left after the compliance
/// exceeds kCrossThreadAngle, or under an injected fault, stopping after
/// `stop_fraction` of the rotation with half the axial rate; the
/// termination torque is the drive's stop torque (0.8 x the grip's slip
/// torque) on a cross-thread, the seating torque (0.5 x) on success.
Feedback Thread(double rotation, double travel, double slip_torque, const PoseError& error, double absorbed,
                bool cross, double stop_fraction);
constexpr double kCrossThreadAngle = 1.5 * 3.14159265358979323846 / 180;  // rad

/// Where a dropped object comes to rest: its body axis nearest the
/// downward vertical turned onto it, the box's lowest point on the table
/// below where it fell, and moved along +x by its diagonal until it meets
/// no other part's box. Moves the object's rigid group with it.
kinematics::Pose Land(const Workspace& workspace, WorldState& world, int object, const kinematics::Pose& falling_from);

}  // namespace tenon::execution::detail
