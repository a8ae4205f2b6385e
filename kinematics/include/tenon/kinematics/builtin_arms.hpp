#pragma once
// The arms Tenon knows by name, with their published standard-DH parameters
// and joint limits. Lengths in mm, angles in rad.

#include <string_view>
#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/kinematics/serial_arm.hpp"

namespace tenon::kinematics {

/// Universal Robots UR5e: Universal Robots' published standard-DH table
/// ("DH parameters for calculations of kinematics and dynamics"), limits
/// +-360 deg on every joint (UR5e technical specification). Base at the
/// identity, no tool. Structure: three-parallel.
SerialArm Ur5e();

/// Unimation PUMA 560 in standard DH as in Corke's Robotics Toolbox
/// (mdl_puma560; kinematics after Armstrong, Khatib and Burdick 1986, via
/// Corke and Armstrong-Helouvry 1994), limits as there (Wang and Chen 1991).
/// Base at the identity, no tool. Structure: spherical-wrist.
SerialArm Puma560();

/// The names `BuiltinArm` accepts: "ur5e", "puma560".
std::vector<std::string_view> BuiltinArmNames();

/// A built-in arm by name (exact, lower case). Throws tenon::InvalidArgument
/// naming the arm and the known names if there is no such arm.
SerialArm BuiltinArm(std::string_view name);

}  // namespace tenon::kinematics
