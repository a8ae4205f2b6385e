#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "tenon/core/error.hpp"
#include "scenes.hpp"
#include "tenon/geometry/fcl_cross_check.hpp"
#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry {
namespace {

using testing::At;
using testing::Face;
using testing::Hole;
using testing::Peg;
using testing::Plate;
using testing::PointingDown;
using testing::Shaft;
using Names = std::vector<std::string>;

TEST(Accessibility, EmptyThroughHoleIsAccessible) {
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  const AccessResult r = s.Accessibility("plate", "hole");
  EXPECT_EQ(r.status, AccessStatus::kAccessible) << r.reason;
  EXPECT_TRUE(r.blocked_by.empty());
  EXPECT_TRUE(s.Accessibility("plate", "top").accessible());
  EXPECT_TRUE(s.Accessibility("plate", "bottom").accessible());
}

TEST(Accessibility, EmptyBlindHoleIsAccessible) {
  Subassembly s;
  s.AddPart("plate", Plate(1.0), At({0, 0, 0}));
  EXPECT_TRUE(s.Accessibility("plate", "hole").accessible());
}

TEST(Accessibility, CloseFittedPegBlocksHoleAndIsNamed) {
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  // Diameter 1.95 in a hole of 2: a close fit; end flush with the bottom.
  s.AddPart("peg", Peg(1.95, 4.0), PointingDown({0, 0, 1}));
  const AccessResult r = s.Accessibility("plate", "hole");
  EXPECT_EQ(r.status, AccessStatus::kBlocked);
  EXPECT_EQ(r.blocked_by, Names{"peg"});
  EXPECT_NE(r.reason.find("peg"), std::string::npos) << r.reason;
  // The peg's lower end is flush with the plate's bottom: free below.
  EXPECT_TRUE(s.Accessibility("peg", "end").accessible()) << s.Accessibility("peg", "end").reason;
  // Its upper end sticks out of the plate: free above.
  EXPECT_TRUE(s.Accessibility("peg", "tail").accessible());
}

TEST(Accessibility, PegWhollyInsideHoleBlocksIt) {
  // A short thin peg floating inside the hole touches no boundary of the
  // sweep: the containment test has to find it.
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  s.AddPart("pin", Peg(1.0, 1.0), PointingDown({0, 0, 0}));
  const AccessResult r = s.Accessibility("plate", "hole");
  EXPECT_EQ(r.status, AccessStatus::kBlocked);
  EXPECT_EQ(r.blocked_by, Names{"pin"});
}

TEST(Accessibility, PegInBlindHoleEndIsBlockedByThePlate) {
  Subassembly s;
  s.AddPart("plate", Plate(1.0), At({0, 0, 0}));
  s.AddPart("peg", Peg(1.95, 3.0), PointingDown({0, 0, 1.5}));  // end at z = 0, the hole's bottom
  const AccessResult r = s.Accessibility("peg", "end");
  EXPECT_EQ(r.status, AccessStatus::kBlocked);
  EXPECT_EQ(r.blocked_by, Names{"plate"});
}

TEST(Accessibility, BarAcrossHoleBlocksItAndIsNamed) {
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  auto bar = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {12, 1, 1}, {}));
  s.AddPart("bar", bar, At({0, 0, 1.5}));  // resting on the top face, across the hole
  const AccessResult r = s.Accessibility("plate", "hole");
  EXPECT_EQ(r.status, AccessStatus::kBlocked);
  EXPECT_EQ(r.blocked_by, Names{"bar"});
  // Moved aside, still on the plate: the hole is free, the top face is not.
  s.SetPose("bar", At({0, 3, 1.5}));
  EXPECT_TRUE(s.Accessibility("plate", "hole").accessible());
  EXPECT_EQ(s.Accessibility("plate", "top").blocked_by, Names{"bar"});
  // High above the plate, the bar still blocks the approach from far away.
  s.SetPose("bar", At({0, 0, 50}));
  EXPECT_EQ(s.Accessibility("plate", "hole").blocked_by, Names{"bar"});
}

TEST(Accessibility, BoltThroughPlateLeavesFarFaceAccessible) {
  // Head 3 x 3 x 1, shaft of diameter 1.9 protruding 2 below it.
  auto bolt = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(
      BaseShape::kBox, {3, 3, 1}, {Shaft("shaft", {0, 0, -2.5}, {0, 0, -1}, 1.9, 2.0)}));
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  s.AddPart("bolt", bolt, At({0, 0, 1.5}));  // head on the top face, shaft flush with the bottom
  const AccessResult far = s.Accessibility("plate", "bottom");
  EXPECT_EQ(far.status, AccessStatus::kAccessible) << far.reason;
  EXPECT_EQ(s.Accessibility("plate", "hole").blocked_by, Names{"bolt"});
  EXPECT_EQ(s.Accessibility("plate", "top").blocked_by, Names{"bolt"});
  EXPECT_TRUE(s.Accessibility("bolt", "shaft").accessible());
  // A longer shaft sticking out below blocks the far face.
  auto long_bolt = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(
      BaseShape::kBox, {3, 3, 1}, {Shaft("shaft", {0, 0, -3.0}, {0, 0, -1}, 1.9, 2.5)}));
  Subassembly t;
  t.AddPart("plate", Plate(), At({0, 0, 0}));
  t.AddPart("bolt", long_bolt, At({0, 0, 1.5}));
  EXPECT_EQ(t.Accessibility("plate", "bottom").blocked_by, Names{"bolt"});
}

TEST(Accessibility, FlushContactIsNotACollision) {
  Subassembly s;
  s.AddPart("a", Plate(), At({0, 0, 0}));
  s.AddPart("b", Plate(), At({10, 0, 0}));  // side by side, touching along x = 5
  EXPECT_TRUE(s.Accessibility("a", "top").accessible());
  EXPECT_TRUE(s.Accessibility("b", "top").accessible());
  // a's side face is covered by b.
  EXPECT_EQ(s.Accessibility("a", "side").blocked_by, Names{"b"});
  // Stacked: the faces that meet are covered, each by the other plate.
  s.AddPart("c", Plate(), At({0, 0, 2}));
  EXPECT_EQ(s.Accessibility("a", "top").blocked_by, Names{"c"});
  EXPECT_EQ(s.Accessibility("c", "bottom").blocked_by, Names{"a"});
  EXPECT_TRUE(s.Accessibility("c", "top").accessible());
}

TEST(Accessibility, OwnMaterialBlocksOutsideItsCavity) {
  // An L-shaped part as two solids: a base and an overhang above its face.
  auto base = PartGeometry::FromPrimitive(
      BaseShape::kBox, {4, 4, 1},
      {Face("top", {0, 0, 0.5}, {0, 0, 1}, 2, 2), Shaft("post", {0, 0, 3.0}, {0, 0, 1}, 1.0, 2.5)});
  Subassembly s;
  s.AddPart("l", std::make_shared<const PartGeometry>(base), At({0, 0, 0}));
  const AccessResult r = s.Accessibility("l", "top");
  EXPECT_EQ(r.blocked_by, Names{"l"});
  EXPECT_TRUE(s.Accessibility("l", "post").accessible());
}

TEST(Accessibility, ThreadedBoltBlocksTheNutsThread) {
  FeatureGeometry inner = testing::Feature("thread", FeatureType::kThread, {0, 0, 1}, {0, 0, 1});
  inner.internal = true;
  inner.diameter = 2;
  inner.width = 2;
  auto nut = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {4, 4, 2}, {inner}));
  FeatureGeometry outer = testing::Feature("thread", FeatureType::kThread, {0, 0, -2.5}, {0, 0, -1});
  outer.diameter = 2;
  outer.width = 3;
  auto bolt = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {3, 3, 1}, {outer}));
  Subassembly s;
  s.AddPart("nut", nut, At({0, 0, 0}));
  EXPECT_TRUE(s.Accessibility("nut", "thread").accessible());
  s.AddPart("bolt", bolt, At({10, 0, 0}));
  EXPECT_TRUE(s.Accessibility("bolt", "thread").accessible());
  // Screwed in: head on the nut, the thread band through it and 1 beyond.
  s.SetPose("bolt", At({0, 0, 1.5}));
  EXPECT_EQ(s.Accessibility("nut", "thread").blocked_by, Names{"bolt"});
  EXPECT_TRUE(s.Accessibility("bolt", "thread").accessible());
}

TEST(Accessibility, CylindricalSurfaceIsApproachedToTheEndOfItsSpan) {
  FeatureGeometry surface = testing::Feature("surface", FeatureType::kCylindricalSurface, {0, 0, 0}, {1, 0, 0});
  surface.diameter = 2;
  surface.height = 10;
  auto rod = std::make_shared<const PartGeometry>(
      PartGeometry::FromPrimitive(BaseShape::kCylinder, {10, 2, 2}, {surface}));
  Subassembly s;
  s.AddPart("rod", rod, At({0, 0, 0}));
  EXPECT_TRUE(s.Accessibility("rod", "surface").accessible()) << s.Accessibility("rod", "surface").reason;
  auto wall = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {1, 5, 5}, {}));
  s.AddPart("wall", wall, At({5.5, 0, 0}));  // flush against the rod's end
  EXPECT_EQ(s.Accessibility("rod", "surface").blocked_by, Names{"wall"});
}

TEST(Accessibility, ZeroSizeFeatureIsUndecided) {
  FeatureGeometry flat = Hole("flat", {0, 0, 1}, {0, 0, 1}, 0.0, 1.0);
  FeatureGeometry shallow = Hole("shallow", {2, 0, 1}, {0, 0, 1}, 1.0, 0.0);
  FeatureGeometry lost = Face("lost", {0, 0, 1}, {0, 0, 0}, 1.0, 1.0);
  auto part = std::make_shared<const PartGeometry>(
      PartGeometry::FromPrimitive(BaseShape::kBox, {10, 10, 2}, {flat, shallow, lost}));
  Subassembly s;
  s.AddPart("p", part, At({0, 0, 0}));
  const AccessResult r = s.Accessibility("p", "flat");
  EXPECT_EQ(r.status, AccessStatus::kUndecided);
  EXPECT_NE(r.reason.find("diameter"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("p.flat"), std::string::npos) << r.reason;
  EXPECT_EQ(s.Accessibility("p", "shallow").status, AccessStatus::kUndecided);
  EXPECT_NE(s.Accessibility("p", "shallow").reason.find("depth"), std::string::npos);
  EXPECT_EQ(s.Accessibility("p", "lost").status, AccessStatus::kUndecided);
  EXPECT_NE(s.Accessibility("p", "lost").reason.find("normal"), std::string::npos);
}

TEST(Accessibility, AnswersDoNotDependOnTheWorldFrame) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    kinematics::Pose world_T_scene = kinematics::Pose::Identity();
    world_T_scene.linear() = Eigen::Quaterniond(Eigen::Vector4d(unit(rng), unit(rng), unit(rng), unit(rng)).normalized())
                                 .toRotationMatrix();
    world_T_scene.translation() = 20.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    Subassembly s;
    s.AddPart("plate", Plate(), world_T_scene * At({0, 0, 0}));
    s.AddPart("peg", Peg(1.95, 4.0), world_T_scene * PointingDown({0, 0, 1}));
    auto bar = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {12, 1, 1}, {}));
    s.AddPart("bar", bar, world_T_scene * At({0, 3, 1.5}));
    EXPECT_EQ(s.Accessibility("plate", "hole").blocked_by, Names{"peg"}) << trial;
    EXPECT_EQ(s.Accessibility("plate", "top").blocked_by, (Names{"bar", "peg"})) << trial;
    EXPECT_TRUE(s.Accessibility("plate", "bottom").accessible()) << trial;
    EXPECT_TRUE(s.Accessibility("peg", "end").accessible()) << trial;
  }
}

TEST(Accessibility, RectangularHoleWithTightBlockIsBlocked) {
  FeatureGeometry slot = Face("slot", {0, 0, 1}, {0, 0, 1}, 4, 2);
  slot.type = FeatureType::kRectangularHole;
  slot.depth = 2;
  slot.length_direction = {0, 1, 0};  // length along the plate's y
  auto plate = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {10, 10, 2}, {slot}));
  Subassembly s;
  s.AddPart("plate", plate, At({0, 0, 0}));
  EXPECT_TRUE(s.Accessibility("plate", "slot").accessible());
  auto key = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {1.9, 3.9, 2}, {}));
  s.AddPart("key", key, At({0, 0, 0}));
  EXPECT_EQ(s.Accessibility("plate", "slot").blocked_by, Names{"key"});
}

// The cavity model (holes not cut, the sweep ignoring a part's material inside
// its coaxial cavities) against a plate whose hole is really cut in the mesh,
// in random scenes of pegs and bars around the hole.
TEST(Accessibility, CavityModelAgreesWithACutHole) {
  const auto mesh_path = std::filesystem::path(TENON_SOURCE_DIR) / "tests/data/meshes/plate_with_hole.off";
  auto cut = std::make_shared<const PartGeometry>(
      PartGeometry::FromMeshFile(mesh_path, Plate()->features(), {}, /*holes_as_cavities=*/false));
  ASSERT_TRUE(cut->cavities().empty());
  auto modelled = Plate();
  auto bar = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(
      BaseShape::kBox, {6, 1, 1}, {Face("top", {0, 0, 0.5}, {0, 0, 1}, 6, 1), Face("end", {3, 0, 0}, {1, 0, 0}, 1, 1)}));
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int queries = 0, disagreements = 0, blocked = 0;
  for (int scene = 0; scene < 60; ++scene) {
    kinematics::Pose world_T_plate = At({unit(rng), unit(rng), unit(rng)});
    world_T_plate.linear() = Eigen::Quaterniond(Eigen::Vector4d(unit(rng), unit(rng), unit(rng), unit(rng)).normalized())
                                 .toRotationMatrix();
    // A peg in the hole, lifted, offset, or tilted; a bar somewhere near.
    kinematics::Pose plate_T_peg = PointingDown({0.6 * unit(rng), 0.6 * unit(rng), 1.0 + 4.0 * std::abs(unit(rng))});
    if (scene % 3 == 0) plate_T_peg = PointingDown({0, 0, 1.0 + 2.0 * unit(rng)});
    if (scene % 5 == 0) plate_T_peg.linear() = plate_T_peg.linear() * Eigen::AngleAxisd(0.3 * unit(rng), Eigen::Vector3d::UnitY()).toRotationMatrix();
    kinematics::Pose plate_T_bar = At({3.0 * unit(rng), 3.0 * unit(rng), 1.5 + 4.0 * std::abs(unit(rng))});
    plate_T_bar.linear() = Eigen::AngleAxisd(3.0 * unit(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double peg_diameter = scene % 2 ? 1.9 : 1.0;
    Subassembly with_cavity, with_cut;
    with_cavity.AddPart("plate", modelled, world_T_plate);
    with_cut.AddPart("plate", cut, world_T_plate);
    for (Subassembly* s : {&with_cavity, &with_cut}) {
      s->AddPart("peg", Peg(peg_diameter, 4.0), world_T_plate * plate_T_peg);
      s->AddPart("bar", bar, world_T_plate * plate_T_bar);
    }
    for (const auto& [part, feature] : std::vector<std::pair<std::string, std::string>>{
             {"plate", "hole"}, {"plate", "top"}, {"plate", "bottom"}, {"plate", "side"}, {"peg", "end"},
             {"peg", "tail"}, {"bar", "top"}, {"bar", "end"}}) {
      const AccessResult a = with_cavity.Accessibility(part, feature);
      const AccessResult b = with_cut.Accessibility(part, feature);
      ++queries;
      blocked += a.status == AccessStatus::kBlocked ? 1 : 0;
      if (a.status != b.status || a.blocked_by != b.blocked_by) {
        ++disagreements;
        std::printf("scene %d: cavity model says '%s', cut hole says '%s'\n", scene, a.reason.c_str(), b.reason.c_str());
      }
    }
  }
  std::printf("cavity model vs cut hole: %d disagreements in %d queries (%d blocked)\n", disagreements, queries, blocked);
  EXPECT_GT(blocked, queries / 10);
  EXPECT_LT(blocked, queries * 9 / 10);
  EXPECT_LE(disagreements, queries / 100);
}

TEST(Accessibility, BadRequestsThrowWithTheName) {
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  try {
    s.Accessibility("plate", "nothing");
    FAIL() << "expected tenon::InvalidArgument";
  } catch (const tenon::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("nothing"), std::string::npos);
  }
  EXPECT_THROW(s.Accessibility("ghost", "hole"), tenon::InvalidArgument);
  EXPECT_THROW(s.AddPart("plate", Plate(), At({0, 0, 0})), tenon::InvalidArgument);
  kinematics::Pose sheared = kinematics::Pose::Identity();
  sheared.matrix()(0, 1) = 0.5;
  EXPECT_THROW(s.AddPart("other", Plate(), sheared), tenon::InvalidArgument);
  AccessOptions bad;
  bad.contact_tolerance = 0.7;
  EXPECT_THROW(s.Accessibility("plate", "hole", bad), tenon::InvalidArgument);
}

TEST(Accessibility, ExternalFeatureIsApproachedBySleeve) {
  // A post of diameter 2 standing on a base; a thin pin of diameter 0.5 stands
  // on the post's end, on its axis. A part mating with the post comes as a
  // sleeve and takes the pin into its hollow; a cap wider than the post,
  // resting on its end, is in the way.
  auto post = std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(
      BaseShape::kBox, {4, 4, 1}, {Shaft("post", {0, 0, 3.5}, {0, 0, 1}, 2.0, 3.0)}));
  Subassembly s;
  s.AddPart("base", post, At({0, 0, 0}));
  s.AddPart("pin", Peg(0.5, 2.0), PointingDown({0, 0, 4.5}));
  const AccessResult with_pin = s.Accessibility("base", "post");
  EXPECT_TRUE(with_pin.accessible()) << with_pin.reason;
  EXPECT_TRUE(AccessibilityFcl(s, "base", "post").accessible());
  Subassembly t;
  t.AddPart("base", post, At({0, 0, 0}));
  t.AddPart("cap", Plate(), At({0, 0, 4.5 + 1e-3}));
  EXPECT_EQ(t.Accessibility("base", "post").blocked_by, Names{"cap"});
  EXPECT_EQ(AccessibilityFcl(t, "base", "post").blocked_by, Names{"cap"});
  AccessOptions bad;
  bad.sleeve_wall = 0;
  EXPECT_THROW(s.Accessibility("base", "post", bad), tenon::InvalidArgument);
}

TEST(Accessibility, ApproachLengthBoundsTheCorridor) {
  // A bar lying across the plate's hole 20 above the plate's top: it blocks
  // an approach tested 25 out, not one tested 15 out; the unbounded default
  // reaches it as before. The FCL cross-check agrees on both.
  Subassembly s;
  s.AddPart("plate", Plate(), At({0, 0, 0}));
  s.AddPart("bar", Peg(1.0, 20.0), At({0, 0, 1 + 20 + 0.5}));
  EXPECT_EQ(s.Accessibility("plate", "hole").blocked_by, Names{"bar"});
  AccessOptions near;
  near.approach_length = 15;
  EXPECT_TRUE(s.Accessibility("plate", "hole", near).accessible()) << s.Accessibility("plate", "hole", near).reason;
  EXPECT_TRUE(AccessibilityFcl(s, "plate", "hole", near).accessible());
  AccessOptions far;
  far.approach_length = 25;
  EXPECT_EQ(s.Accessibility("plate", "hole", far).blocked_by, Names{"bar"});
  EXPECT_EQ(AccessibilityFcl(s, "plate", "hole", far).blocked_by, Names{"bar"});
  // A bar lying across the corridor still blocks, however short it is: one
  // 0.2 above the plate, in a corridor of 0.5.
  Subassembly t;
  t.AddPart("plate", Plate(), At({0, 0, 0}));
  t.AddPart("bar", Peg(1.0, 20.0), At({0, 0, 1.7}));
  AccessOptions short_corridor;
  short_corridor.approach_length = 0.5;
  EXPECT_EQ(t.Accessibility("plate", "hole", short_corridor).blocked_by, Names{"bar"});
  AccessOptions bad;
  bad.approach_length = 0;
  EXPECT_THROW(s.Accessibility("plate", "hole", bad), tenon::InvalidArgument);
  bad.approach_length = std::nan("");
  EXPECT_THROW(s.Accessibility("plate", "hole", bad), tenon::InvalidArgument);
}

}  // namespace
}  // namespace tenon::geometry
