// geometry::BoxMaterial against the rule it documents, evaluated plainly:
// every cell centre of the box's grid tested with PartGeometry::IsMaterial,
// the answer the deepest material one. BoxMaterial tests only the cavities
// near the box and searches blocks of cells, leaving out those it proves
// empty or no deeper; its answers must be the plain scan's, on a plate of
// many holes (boxes anywhere, and fingers in the holes standing out of
// them), a part whose box is an envelope, and a mesh whose hole is cut;
// and, asked only for material deeper than a depth, the same answer when
// there is such.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>

#include <Eigen/Geometry>

#include "tenon/geometry/box_material.hpp"
#include "tenon/geometry/part_geometry.hpp"

namespace tenon::geometry {
namespace {

struct Plain {
  bool hits = false;
  double depth = 0;
};

// The grid of box_material.hpp: cells no larger than a quarter of the
// thinnest side nor than the part's own material cells, at most 32768.
Plain Scan(const PartGeometry& part, const kinematics::Pose& part_T_box, const Eigen::Vector3d& half) {
  Plain out;
  const Eigen::Vector3d size = part.bounding_box().sizes();
  const double part_cell = std::cbrt(size.prod() / MaterialSamples::kCells);
  double h = std::min(half.minCoeff() / 2.0, part_cell);
  Eigen::Vector3i n;
  for (;;) {
    for (int k = 0; k < 3; ++k) n[k] = std::clamp(static_cast<int>(std::ceil(2.0 * half[k] / h - 1e-9)), 1, 4096);
    if (static_cast<double>(n.x()) * n.y() * n.z() <= 32768.0) break;
    h *= 1.25;
  }
  const Eigen::Vector3d cell = (2.0 * half).cwiseQuotient(n.cast<double>());
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j)
      for (int k = 0; k < n.z(); ++k) {
        const Eigen::Vector3d c = -half + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        const double depth = (half - c.cwiseAbs()).minCoeff();
        if (depth > out.depth && part.IsMaterial(part_T_box * c)) out.hits = true, out.depth = depth;
      }
  return out;
}

std::vector<FeatureGeometry> Holes(int columns, int rows, double pitch, double diameter, double depth, double top) {
  std::vector<FeatureGeometry> out;
  for (int i = 0; i < columns; ++i)
    for (int j = 0; j < rows; ++j) {
      Feature f;
      f.name = "h" + std::to_string(i) + "-" + std::to_string(j);
      f.type = FeatureType::kCylindricalHole;
      f.diameter = diameter;
      f.depth = depth;
      f.center = Eigen::Vector3d((i - (columns - 1) / 2.0) * pitch, (j - (rows - 1) / 2.0) * pitch, top);
      f.normal = Eigen::Vector3d::UnitZ();
      out.emplace_back(f);
    }
  return out;
}

using Uniform = std::function<double(double, double)>;

// Fingers of many sizes and turns over the plate, from well clear to deep
// in, over the holes and between them.
void Anywhere(const Eigen::AlignedBox3d& bb, int b, const Uniform& uniform, kinematics::Pose& pose, Eigen::Vector3d& half) {
  const Eigen::Vector3d axis = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized();
  pose.linear() = Eigen::AngleAxisd(b % 3 == 0 ? 0.0 : uniform(0, 3.14159), axis).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(uniform(bb.min().x() - 3, bb.max().x() + 3), uniform(bb.min().y() - 3, bb.max().y() + 3),
                                       uniform(bb.min().z() - 5, bb.max().z() + 5));
  half = Eigen::Vector3d(uniform(0.2, 1.5), uniform(1, 6), uniform(0.5, 3));
}

using Place = std::function<void(const Eigen::AlignedBox3d&, int, const Uniform&, kinematics::Pose&, Eigen::Vector3d&)>;

void Compare(const PartGeometry& part, std::uint64_t seed, int boxes, int& hits, const Place& place = Anywhere) {
  std::mt19937_64 rng(seed);
  const Uniform uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) / 9007199254740992.0;
  };
  const Eigen::AlignedBox3d& bb = part.bounding_box();
  for (int b = 0; b < boxes; ++b) {
    kinematics::Pose pose = kinematics::Pose::Identity();
    Eigen::Vector3d half;
    place(bb, b, uniform, pose, half);
    const BoxMaterialResult r = BoxMaterial(part, pose, half);
    const Plain p = Scan(part, pose, half);
    ASSERT_EQ(r.hits, p.hits) << "box " << b;
    ASSERT_EQ(r.depth, p.depth) << "box " << b;
    if (!r.hits) {
      EXPECT_GE(r.gap, 0.0) << "box " << b;
    }
    hits += r.hits;
    // Asked only for material deeper than `t`: the same answer when the
    // deepest sample is deeper, else no hit (at the depth itself too).
    for (const double t : {0.5 * p.depth, std::nextafter(p.depth, 0.0), p.depth, 0.3 * half.minCoeff(), half.minCoeff()}) {
      const BoxMaterialResult d = BoxMaterial(part, pose, half, t);
      if (p.hits && p.depth > t) {
        ASSERT_TRUE(d.hits) << "box " << b << " deeper than " << t;
        ASSERT_EQ(d.depth, p.depth) << "box " << b << " deeper than " << t;
      } else {
        ASSERT_FALSE(d.hits) << "box " << b << " deeper than " << t;
        EXPECT_GE(d.gap, 0.0) << "box " << b;
        if (r.gap > 0.0) EXPECT_EQ(d.gap, r.gap) << "box " << b;
      }
    }
  }
}

TEST(BoxMaterial, APlateOfManyHolesGivesThePlainScansAnswers) {
  const PartGeometry plate = PartGeometry::FromPrimitive(BaseShape::kBox, Eigen::Vector3d(40, 30, 6), Holes(8, 6, 5, 3, 4, 3));
  ASSERT_EQ(plate.cavities().size(), 48u);
  int hits = 0;
  Compare(plate, 1, 400, hits);
  // Both answers occur: the comparison says something either way.
  EXPECT_GT(hits, 40);
  EXPECT_LT(hits, 360);
}

TEST(BoxMaterial, AnEnvelopeBoxIsNotMaterialOnlyItsShaftsAre) {
  // Two shafts whose free ends are on the box's bottom, running back into
  // it: the box is an envelope.
  std::vector<FeatureGeometry> shafts;
  for (int s = 0; s < 2; ++s) {
    Feature f;
    f.name = "s" + std::to_string(s);
    f.type = FeatureType::kCylindricalShaft;
    f.diameter = 4;
    f.height = 6;
    f.center = Eigen::Vector3d(s ? 6 : -6, 0, -3);
    f.normal = -Eigen::Vector3d::UnitZ();
    shafts.emplace_back(f);
  }
  const PartGeometry staple = PartGeometry::FromPrimitive(BaseShape::kBox, Eigen::Vector3d(20, 8, 6), shafts);
  ASSERT_TRUE(staple.box_is_envelope());
  int hits = 0;
  Compare(staple, 2, 300, hits);
  EXPECT_GT(hits, 10);
}

// A finger standing in a hole (the hole centred at `mouth`, `radius`
// across, axis z), nearly upright, from inside it to beside its rim, from
// its bottom to well out of it: the search must prove the cells in the hole
// and above the face empty together.
Place InHole(Eigen::Vector3d mouth, double radius) {
  return [mouth, radius](const Eigen::AlignedBox3d&, int b, const Uniform& uniform, kinematics::Pose& pose,
                         Eigen::Vector3d& half) {
    const Eigen::Vector3d axis = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), 0).normalized();
    pose.linear() = Eigen::AngleAxisd(b % 4 == 0 ? 0.0 : uniform(0, 0.3), axis).toRotationMatrix() *
                    Eigen::AngleAxisd(uniform(0, 3.14159), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    half = Eigen::Vector3d(uniform(0.05, 0.5) * radius, uniform(0.05, 0.5) * radius, uniform(0.5, 3.0));
    const double r = uniform(0, 1.2) * radius, a = uniform(0, 6.28318);
    pose.translation() = mouth + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), uniform(-3.0, 2.0));
  };
}

TEST(BoxMaterial, FingersInHolesGiveThePlainScansAnswers) {
  // Blind holes 4 deep and through holes in a plate 6 thick (top at z = 3).
  std::vector<FeatureGeometry> holes = Holes(2, 1, 10, 3, 4, 3);
  for (FeatureGeometry f : Holes(2, 1, 10, 3, 6, 3)) {
    f.name += "-through";
    f.center.y() = 8;
    holes.push_back(f);
  }
  const PartGeometry plate = PartGeometry::FromPrimitive(BaseShape::kBox, Eigen::Vector3d(30, 30, 6), holes);
  ASSERT_EQ(plate.cavities().size(), 4u);
  int blind = 0, through = 0;
  Compare(plate, 3, 300, blind, InHole({-5, 0, 3}, 1.5));
  Compare(plate, 4, 300, through, InHole({5, 8, 3}, 1.5));
  EXPECT_GT(blind, 30);
  EXPECT_LT(blind, 270);
  EXPECT_GT(through, 30);
  EXPECT_LT(through, 270);
}

TEST(BoxMaterial, AMeshWithACutHoleGivesThePlainScansAnswers) {
  // Not convex: the solid's own AABB tree decides, the hole cut in the mesh
  // (no cavity), then the same hole also kept as a cavity.
  const auto path = std::filesystem::path(TENON_SOURCE_DIR) / "tests/data/meshes/plate_with_hole.off";
  Feature hole;
  hole.name = "hole";
  hole.type = FeatureType::kCylindricalHole;
  hole.diameter = 2;
  hole.depth = 2;
  hole.center = Eigen::Vector3d(0, 0, 1);
  hole.normal = Eigen::Vector3d::UnitZ();
  for (const bool cavity : {false, true}) {
    const PartGeometry plate = PartGeometry::FromMeshFile(path, {FeatureGeometry(hole)}, {}, cavity);
    ASSERT_EQ(plate.cavities().size(), cavity ? 1u : 0u);
    int in_hole = 0, anywhere = 0;
    Compare(plate, 5, 150, in_hole, InHole({0, 0, 1}, 1.0));
    Compare(plate, 6, 150, anywhere);
    EXPECT_GT(in_hole, 15);
    EXPECT_LT(in_hole, 135);
    EXPECT_GT(anywhere, 10);
  }
}

}  // namespace
}  // namespace tenon::geometry
