#pragma once
// Small scenes shared by the geometry tests: a plate with a through hole, a
// peg that fits it, a bar, a bolt.

#include <cmath>
#include <memory>
#include <numbers>

#include "tenon/geometry/part_geometry.hpp"
#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry::testing {

inline FeatureGeometry Feature(std::string name, FeatureType type, Eigen::Vector3d center, Eigen::Vector3d normal) {
  FeatureGeometry f;
  f.name = std::move(name);
  f.type = type;
  f.center = center;
  f.normal = normal;
  return f;
}

inline FeatureGeometry Hole(std::string name, Eigen::Vector3d center, Eigen::Vector3d normal, double diameter,
                            double depth) {
  FeatureGeometry f = Feature(std::move(name), FeatureType::kCylindricalHole, center, normal);
  f.diameter = diameter;
  f.depth = depth;
  return f;
}

inline FeatureGeometry Face(std::string name, Eigen::Vector3d center, Eigen::Vector3d normal, double length,
                            double width) {
  FeatureGeometry f = Feature(std::move(name), FeatureType::kRectangularFace, center, normal);
  f.length = length;
  f.width = width;
  return f;
}

inline FeatureGeometry Shaft(std::string name, Eigen::Vector3d center, Eigen::Vector3d normal, double diameter,
                             double height) {
  FeatureGeometry f = Feature(std::move(name), FeatureType::kCylindricalShaft, center, normal);
  f.diameter = diameter;
  f.height = height;
  return f;
}

/// A 10 x 10 x 2 plate, centre at its centre of mass, with a through hole of
/// diameter 2 at the centre ("hole"), its top face ("top") and bottom ("bottom").
inline std::shared_ptr<const PartGeometry> Plate(double hole_depth = 2.0) {
  return std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(
      BaseShape::kBox, {10, 10, 2},
      {Hole("hole", {0, 0, 1}, {0, 0, 1}, 2.0, hole_depth), Face("top", {0, 0, 1}, {0, 0, 1}, 10, 10),
       Face("bottom", {0, 0, -1}, {0, 0, -1}, 10, 10), Face("side", {5, 0, 0}, {1, 0, 0}, 10, 2)}));
}

/// A round peg of diameter `diameter` and length `length` along its x axis,
/// with circular end faces "end" (+x) and "tail" (-x).
inline std::shared_ptr<const PartGeometry> Peg(double diameter, double length) {
  FeatureGeometry end = Feature("end", FeatureType::kCircularFace, {length / 2, 0, 0}, {1, 0, 0});
  end.diameter = diameter;
  FeatureGeometry tail = Feature("tail", FeatureType::kCircularFace, {-length / 2, 0, 0}, {-1, 0, 0});
  tail.diameter = diameter;
  return std::make_shared<const PartGeometry>(
      PartGeometry::FromPrimitive(BaseShape::kCylinder, {length, diameter, diameter}, {end, tail}));
}

/// Maps a part's +x axis to world -z (a peg standing in a hole, end down).
inline kinematics::Pose PointingDown(const Eigen::Vector3d& position) {
  kinematics::Pose pose = kinematics::Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

inline kinematics::Pose At(const Eigen::Vector3d& position) {
  kinematics::Pose pose = kinematics::Pose::Identity();
  pose.translation() = position;
  return pose;
}

}  // namespace tenon::geometry::testing
