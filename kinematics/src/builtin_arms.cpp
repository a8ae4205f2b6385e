#include "tenon/core/error.hpp"
#include "tenon/kinematics/builtin_arms.hpp"

#include <stdexcept>
#include <string>

namespace tenon::kinematics {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;

}  // namespace

SerialArm Ur5e() {
  // https://www.universal-robots.com/articles/ur/application-installation/
  //   dh-parameters-for-calculations-of-kinematics-and-dynamics/
  // UR5e: a = (0, -0.425, -0.3922, 0, 0, 0) m, d = (0.1625, 0, 0, 0.1333,
  // 0.0997, 0.0996) m, alpha = (pi/2, 0, 0, pi/2, -pi/2, 0); in mm here.
  // Working range of every joint +-360 deg (UR5e technical specifications).
  const double lo = -360.0 * kDeg;
  const double hi = 360.0 * kDeg;
  return SerialArm({{0.0, kPi / 2, 162.5, 0.0, lo, hi},
                    {-425.0, 0.0, 0.0, 0.0, lo, hi},
                    {-392.2, 0.0, 0.0, 0.0, lo, hi},
                    {0.0, kPi / 2, 133.3, 0.0, lo, hi},
                    {0.0, -kPi / 2, 99.7, 0.0, lo, hi},
                    {0.0, 0.0, 99.6, 0.0, lo, hi}},
                   Pose::Identity(), Pose::Identity(), "ur5e");
}

SerialArm Puma560() {
  // P. Corke, Robotics Toolbox for MATLAB, models/mdl_puma560.m (standard
  // DH, SI units; here mm): the kinematic parameters of B. Armstrong,
  // O. Khatib, J. Burdick, "The explicit dynamic model and inertial
  // parameters of the PUMA 560 arm", ICRA 1986, as reconciled in P. Corke,
  // B. Armstrong-Helouvry, "A search for consensus among model parameters
  // reported for the PUMA 560 robot", ICRA 1994. Joint limits as in that
  // model, from Wang and Chen, IEEE Trans. Robotics and Automation 7(4), 1991.
  return SerialArm({{0.0, kPi / 2, 0.0, 0.0, -160.0 * kDeg, 160.0 * kDeg},
                    {431.8, 0.0, 0.0, 0.0, -45.0 * kDeg, 225.0 * kDeg},
                    {20.3, -kPi / 2, 150.05, 0.0, -225.0 * kDeg, 45.0 * kDeg},
                    {0.0, kPi / 2, 431.8, 0.0, -110.0 * kDeg, 170.0 * kDeg},
                    {0.0, -kPi / 2, 0.0, 0.0, -100.0 * kDeg, 100.0 * kDeg},
                    {0.0, 0.0, 0.0, 0.0, -266.0 * kDeg, 266.0 * kDeg}},
                   Pose::Identity(), Pose::Identity(), "puma560");
}

std::vector<std::string_view> BuiltinArmNames() { return {"ur5e", "puma560"}; }

SerialArm BuiltinArm(std::string_view name) {
  if (name == "ur5e") return Ur5e();
  if (name == "puma560") return Puma560();
  throw tenon::InvalidArgument("unknown built-in arm '" + std::string(name) + "': expected ur5e or puma560");
}

}  // namespace tenon::kinematics
