#pragma once
// Random joint vectors and poses for the arm tests and benchmarks, so that
// both draw the same instances from the same seeds.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "tenon/kinematics/serial_arm.hpp"

namespace tenon::bench {

/// A joint vector uniform within the arm's limits.
inline kinematics::JointVector RandomJoints(const kinematics::SerialArm& arm, std::mt19937_64& random) {
  kinematics::JointVector q(arm.Dof());
  for (int i = 0; i < arm.Dof(); ++i) {
    const auto& row = arm.Rows()[static_cast<std::size_t>(i)];
    q[i] = std::uniform_real_distribution<double>(row.lower, row.upper)(random);
  }
  return q;
}

/// `count` joint vectors uniform within the limits, from `seed`.
inline std::vector<kinematics::JointVector> RandomJointSamples(const kinematics::SerialArm& arm, int count,
                                                               std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<kinematics::JointVector> samples;
  samples.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) samples.push_back(RandomJoints(arm, random));
  return samples;
}

/// A base pose that is not the identity: the arm off the world origin, turned
/// and tilted (mm).
inline kinematics::Pose SampleWorldTBase() {
  kinematics::Pose pose = kinematics::Pose::Identity();
  pose.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 1, 0).normalized()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(120.0, -400.0, 35.0);
  return pose;
}

/// A tool pose on the flange: a gripper 150 mm long, offset and turned.
inline kinematics::Pose SampleFlangeTTool() {
  kinematics::Pose pose = kinematics::Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(10.0, -5.0, 150.0);
  return pose;
}

}  // namespace tenon::bench
