#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "scenes.hpp"
#include "tenon/geometry/fcl_cross_check.hpp"
#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry {
namespace {

using testing::At;
using testing::Peg;
using testing::Plate;
using testing::PointingDown;

TEST(FclCrossCheck, AgreesOnTheKnownScenes) {
  auto bolt = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(
      BaseShape::kBox, {3, 3, 1}, {testing::Shaft("shaft", {0, 0, -2.5}, {0, 0, -1}, 1.9, 2.0)}));
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  s.AddPart("bolt", bolt, At({0, 0, 1.5}));
  s.AddPart("other", Plate(), At({20, 0, 0}));
  s.AddPart("peg", Peg(1.95, 4.0), PointingDown({20, 0, 1}));
  for (const auto& [part, feature] : std::vector<std::pair<std::string, std::string>>{
           {"plate", "hole"}, {"plate", "top"}, {"plate", "bottom"}, {"bolt", "shaft"},
           {"other", "hole"}, {"other", "bottom"}, {"peg", "end"}, {"peg", "tail"}}) {
    const AccessResult cgal = s.Accessibility(part, feature);
    const AccessResult fcl = AccessibilityFcl(s, part, feature);
    EXPECT_EQ(cgal.status, fcl.status) << part << "." << feature << ": " << cgal.reason << " / " << fcl.reason;
    EXPECT_EQ(cgal.blocked_by, fcl.blocked_by) << part << "." << feature;
  }
  EXPECT_EQ(AccessibilityFcl(s, "other", "hole").blocked_by, std::vector<std::string>{"peg"});
}

// Random scenes of plates (with holes), pegs standing in or near the holes
// and loose bars, some axis-aligned and some at random orientations. Every
// feature of every part is queried with both methods.
TEST(FclCrossCheck, RandomScenesAgree) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> positive(0.0, 1.0);
  auto random_rotation = [&] {
    return Eigen::Quaterniond(Eigen::Vector4d(unit(rng), unit(rng), unit(rng), unit(rng)).normalized())
        .toRotationMatrix();
  };
  auto bar = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(
      BaseShape::kBox, {6, 1, 1},
      {testing::Face("top", {0, 0, 0.5}, {0, 0, 1}, 6, 1), testing::Face("end", {3, 0, 0}, {1, 0, 0}, 1, 1)}));
  int queries = 0, blocked = 0, accessible = 0, disagreements = 0;
  for (int scene = 0; scene < 80; ++scene) {
    Subassembly s;
    std::vector<std::string> names;
    const int plates = 2 + scene % 3;
    for (int i = 0; i < plates; ++i) {
      const Eigen::Vector3d at(12.0 * unit(rng), 12.0 * unit(rng), 3.0 * unit(rng));
      kinematics::Pose pose = At(at);
      if (i % 2 == 1) pose.linear() = random_rotation();
      const std::string name = "plate" + std::to_string(i);
      s.AddPart(name, Plate(), pose);
      names.push_back(name);
      // A peg in the hole, or floating above it, or off to the side.
      const double mode = positive(rng);
      if (mode < 0.7) {
        const double lift = mode < 0.35 ? 0.0 : 3.0 * positive(rng);
        const Eigen::Vector3d offset = mode < 0.5 ? Eigen::Vector3d::Zero()
                                                  : Eigen::Vector3d(2.0 * unit(rng), 2.0 * unit(rng), 0.0);
        kinematics::Pose peg = pose * PointingDown(Eigen::Vector3d(0, 0, 1 + lift) + offset);
        if (positive(rng) < 0.3) peg.linear() = random_rotation();  // knocked over
        s.AddPart("peg" + std::to_string(i), Peg(1.9, 4.0), peg);
        names.push_back("peg" + std::to_string(i));
      }
    }
    const int bars = 1 + scene % 4;
    for (int i = 0; i < bars; ++i) {
      kinematics::Pose pose = At({12.0 * unit(rng), 12.0 * unit(rng), 6.0 * unit(rng)});
      if (i % 2 == 0) pose.linear() = random_rotation();
      s.AddPart("bar" + std::to_string(i), bar, pose);
      names.push_back("bar" + std::to_string(i));
    }
    for (const std::string& name : names) {
      for (const FeatureGeometry& f : s.part(*s.FindPart(name)).geometry->features()) {
        const AccessResult cgal = s.Accessibility(name, f.name);
        const AccessResult fcl = AccessibilityFcl(s, name, f.name);
        ++queries;
        (cgal.status == AccessStatus::kBlocked ? blocked : accessible) += 1;
        if (cgal.status != fcl.status || cgal.blocked_by != fcl.blocked_by) {
          ++disagreements;
          std::printf("disagreement in scene %d: CGAL says '%s', FCL says '%s'\n", scene, cgal.reason.c_str(),
                      fcl.reason.c_str());
        }
      }
    }
  }
  std::printf("CGAL vs FCL: %d disagreements in %d queries (%d blocked, %d accessible by CGAL)\n", disagreements,
              queries, blocked, accessible);
  EXPECT_GT(blocked, queries / 10);
  EXPECT_GT(accessible, queries / 10);
  // Both use the exact disc, so they may differ only where a part grazes the
  // sweep within rounding; with the disc's radius cut by 10% the count was
  // 15, so this bound catches an error of that size.
  EXPECT_LE(disagreements, 3);
}

}  // namespace
}  // namespace tenon::geometry
