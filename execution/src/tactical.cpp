// The simulated tactical level's physical models (docs/execution.md).

#include "tactical.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "tenon/commands/whitney.hpp"

namespace tenon::execution::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d a = std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return axis.cross(a).normalized();
}

}  // namespace

Stream::Stream(std::uint64_t seed, std::uint64_t key) : engine_(SplitMix(SplitMix(seed) ^ key)) {}

double Stream::Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

PoseError DrawError(Stream& stream, const Robot& robot, const Eigen::Vector3d& axis) {
  PoseError e;
  const Eigen::Vector3d u = AnyPerpendicular(axis), v = axis.normalized().cross(u);
  const double r = robot.accuracy_position * std::sqrt(stream.Uniform());
  const double phi = 2 * kPi * stream.Uniform();
  e.lateral = r * (std::cos(phi) * u + std::sin(phi) * v);
  e.tilt = robot.accuracy_angle * kPi / 180 * stream.Uniform();
  const double psi = 2 * kPi * stream.Uniform();
  e.tilt_axis = std::cos(psi) * u + std::sin(psi) * v;
  return e;
}

double Absorbed(double across, const Robot& robot) {
  const double lo = robot.lateral.min, hi = robot.lateral.max;
  if (!(lo > 0) || !(hi > lo) || !(across > 0)) return across >= hi ? 1.0 : 0.0;
  return std::clamp(std::log(across / lo) / std::log(hi / lo), 0.0, 1.0);
}

Feedback Insert(const PegInHole& fit, const PoseError& error, double absorbed, bool jam, double jam_fraction) {
  Feedback f;
  const double lateral = error.lateral.norm() * (1 - absorbed);
  const double tilt = error.tilt * (1 - absorbed);
  const double c = commands::ClearanceRatio(fit.hole, fit.peg);
  if (jam) {
    f.result = "failure";
    f.reason = "jammed";
    f.inserted = fit.depth * jam_fraction;
  } else if (!commands::CrossesChamfer(lateral, fit.chamfer, fit.hole, fit.peg) && lateral > 0) {
    f.result = "failure";
    f.reason = "landed on the rim: lateral error beyond chamfer and clearance";
    f.inserted = 0.0;
  } else if (!commands::WedgingImpossible(tilt, c, fit.friction) &&
             commands::TwoPointDepth(tilt, c, fit.hole) < fit.depth) {
    f.result = "failure";
    f.reason = "wedged at two-point contact";
    f.inserted = commands::TwoPointDepth(tilt, c, fit.hole);
  } else {
    f.inserted = fit.depth;
  }
  return f;
}

Feedback Thread(double rotation, double travel, double slip_torque, const PoseError& error, double absorbed, bool cross,
                double stop_fraction) {
  Feedback f;
  const double tilt = error.tilt * (1 - absorbed);
  if (cross || tilt > kCrossThreadAngle) {
    f.result = "failure";
    f.reason = cross ? "cross-threaded" : "cross-threaded: tilt beyond what the compliance absorbs";
    f.rotation = rotation * stop_fraction;
    f.travel = travel * stop_fraction * 0.5;
    f.torque = 0.8 * slip_torque;
  } else {
    f.rotation = rotation;
    f.travel = travel;
    f.torque = 0.5 * slip_torque;
  }
  return f;
}

kinematics::Pose Land(const Workspace& ws, WorldState& world, int object, const kinematics::Pose& falling_from) {
  const Object& o = ws.objects[static_cast<std::size_t>(object)];
  // The body axis nearest the downward vertical comes to rest on it.
  Eigen::Vector3d best = Eigen::Vector3d::UnitZ();
  double best_dot = -2;
  for (int i = 0; i < 3; ++i)
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d axis = sign * Eigen::Vector3d::Unit(i);
      const double d = (falling_from.linear() * axis).dot(-Eigen::Vector3d::UnitZ());
      if (d > best_dot + 1e-12) best_dot = d, best = axis;
    }
  kinematics::Pose landed = falling_from;
  landed.linear() = Eigen::Quaterniond::FromTwoVectors(falling_from.linear() * best, -Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    falling_from.linear();
  const double half = (o.Extents().cwiseProduct(best.cwiseAbs())).sum() / 2;
  landed.translation().z() = world.table_height + half;
  const int g = world.group[static_cast<std::size_t>(object)];
  const auto members = Members(world, g);
  const kinematics::Pose before = world.world_T_object[static_cast<std::size_t>(object)];
  auto place = [&](const kinematics::Pose& p) {
    const kinematics::Pose delta = p * before.inverse();
    for (int m : members) world.world_T_object[static_cast<std::size_t>(m)] = delta * world.world_T_object[static_cast<std::size_t>(m)];
  };
  const kinematics::Pose start = world.world_T_object[static_cast<std::size_t>(object)];
  const double step = std::max(o.size.norm(), 1e-3);
  double scale = 0;
  for (const Object& other : ws.objects) scale = std::max(scale, other.size.maxCoeff());
  for (int tries = 0; tries < 1000; ++tries) {
    // Restore, then put it down at the candidate place.
    const kinematics::Pose now = world.world_T_object[static_cast<std::size_t>(object)];
    const kinematics::Pose back = start * now.inverse();
    for (int m : members) world.world_T_object[static_cast<std::size_t>(m)] = back * world.world_T_object[static_cast<std::size_t>(m)];
    place(landed);
    bool clear = true;
    for (std::size_t b = 0; b < ws.objects.size() && clear; ++b)
      if (world.group[b] != g)
        for (int m : members)
          if (BoxesInterpenetrate(ws, world, m, static_cast<int>(b), 1e-6 * std::max(scale, 1.0))) clear = false;
    if (clear) break;
    landed.translation().x() += step;
  }
  return landed;
}

}  // namespace tenon::execution::detail
