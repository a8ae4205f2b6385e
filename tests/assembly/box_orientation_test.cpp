// A part described by `box: [x, y, z]` (its extents along its own axes, in
// any order of size) is built, swept and collided along those axes (issue 14
// item 15): the same scene written with `size` (largest first, the frame
// along length, width, height) and with `box` in a turned frame gives the
// same answers, and a part whose `box` runs along y blocks what only that
// orientation covers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace tp = tenon::planner;
namespace ta = tenon::assembly;
namespace tg = tenon::geometry;

namespace {

tp::PlanResult PlanWithGeometry(const tenon::Workspace& ws, const ta::GeometricModel& model) {
  ta::GeometryAnswerer answerer(model);
  ta::GeometryValidator validator(model);
  tp::PlanOptions options;
  options.answerer = &answerer;
  options.validator = &validator;
  return tp::Plan(ws, options);
}

std::string Num(double x) {
  if (std::abs(x) < 1e-15) x = 0;  // no "-0"
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string Vec(const Eigen::Vector3d& v) { return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]"; }

struct FeatureSpec {
  std::string name, type, dimensions;  // dimensions: "diameter: 1, depth: 1"
  Eigen::Vector3d center, normal;
};

struct ObjectSpec {
  std::string name, shape;
  Eigen::Vector3d size;  // largest first, along x, y, z of the size frame
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool fixed = false;
  std::vector<FeatureSpec> features;
};

/// The scene as a workspace file. With `turn`, every object's frame is
/// turned by `turn` (a point p of the size frame is turn * p in the new one):
/// the object is written with `box` (the extents along the new axes), its
/// features in the new frame, and a pose that puts it where it was.
std::string Write(const std::vector<ObjectSpec>& objects, const std::string& tasks,
                  const Eigen::Matrix3d* turn) {
  std::string out = "tenon: 1\nobjects:\n";
  for (const ObjectSpec& o : objects) {
    const Eigen::Matrix3d r = turn ? *turn : Eigen::Matrix3d::Identity();
    out += "  " + o.name + ":\n";
    if (!o.shape.empty()) out += "    shape: " + o.shape + "\n";
    if (turn)
      out += "    box: " + Vec(r.cwiseAbs() * o.size) + "\n";
    else
      out += "    size: " + Vec(o.size) + "\n";
    if (o.fixed) out += "    fixed: true\n";
    // world_T_new = world_T_size * turn^-1.
    const Eigen::Quaterniond q(r.transpose());
    out += "    pose: {position: " + Vec(o.position) + ", rotation: [" + Num(q.w()) + ", " + Num(q.x()) + ", " +
           Num(q.y()) + ", " + Num(q.z()) + "]}\n";
    out += "    features:\n";
    for (const FeatureSpec& f : o.features)
      out += "      " + f.name + ": {type: " + f.type + ", " + f.dimensions + ", center: " + Vec(r * f.center) +
             ", normal: " + Vec(r * f.normal) + "}\n";
  }
  return out + "tasks:\n" + tasks;
}

/// A plate with a snug hole h1 and a looser h2, a rod-shaped peg to fit,
/// and a bar lying on the plate 1.2 to the side of h1, 3 long along its
/// own x (`length_along_y` false) or y.
std::vector<ObjectSpec> BarScene() {
  ObjectSpec plate{"plate", "", {10, 6, 1}, {0, 0, 0}, true, {}};
  plate.features = {{"h1", "cylindrical-hole", "diameter: 1.0, depth: 1", {-2, 0, 0.5}, {0, 0, 1}},
                    {"h2", "cylindrical-hole", "diameter: 1.2, depth: 1", {2, 0, 0.5}, {0, 0, 1}}};
  ObjectSpec peg{"peg", "rod", {2, 1, 1}, {0, 10, 1}, false, {}};
  peg.features = {{"s", "cylindrical-shaft", "diameter: 1.0, height: 2", {-1, 0, 0}, {-1, 0, 0}}};
  ObjectSpec bar{"bar", "", {3, 1, 1}, {-2, 1.7, 1}, false, {}};
  bar.features = {{"end", "rectangular-face", "length: 1, width: 1", {1.5, 0, 0}, {1, 0, 0}}};
  return {plate, peg, bar};
}

/// The 42 mm bearing and the 41 mm bore of tests/data/geometry: a disc
/// whose axis is its smallest extent.
std::vector<ObjectSpec> BearingScene() {
  ObjectSpec housing{"housing", "box", {80, 80, 20}, {0, 0, 0}, true, {}};
  housing.features = {{"bore", "cylindrical-hole", "diameter: 41, depth: 12", {0, 0, 10}, {0, 0, 1}}};
  ObjectSpec bearing{"bearing", "disc", {42, 42, 12}, {100, 0, 6}, false, {}};
  bearing.features = {{"inner", "cylindrical-hole", "diameter: 20, depth: 12", {0, 0, 6}, {0, 0, 1}},
                      {"face", "circular-face", "diameter: 40", {0, 0, -6}, {0, 0, -1}}};
  return {housing, bearing};
}

/// The turns tried: x to y, y to z, z to x (a third of a turn about the
/// diagonal, box [h, l, w]), and a quarter turn about x (box [l, h, w]).
std::vector<Eigen::Matrix3d> Turns() {
  Eigen::Matrix3d cyclic;
  cyclic << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Eigen::Matrix3d quarter;  // exactly, so that the extents stay exact
  quarter << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return {cyclic, quarter};
}

/// Every feature's accessibility on the bench, as "part.feature: status by".
std::vector<std::string> Accessibility(const tenon::Workspace& ws, const ta::GeometricModel& model,
                                       const ta::AssemblyState& state) {
  std::vector<std::string> out;
  for (int o = 0; o < static_cast<int>(ws.objects.size()); ++o)
    for (int f = 0; f < static_cast<int>(ws.objects[static_cast<std::size_t>(o)].features.size()); ++f) {
      const tg::AccessResult a = model.Check(state, tenon::FeatureId{o, f});
      std::string line = ws.objects[static_cast<std::size_t>(o)].name + "." +
                         ws.objects[static_cast<std::size_t>(o)].features[static_cast<std::size_t>(f)].name + ": " +
                         std::to_string(static_cast<int>(a.status));
      for (const std::string& b : a.blocked_by) line += " " + b;
      out.push_back(line);
    }
  return out;
}

std::string Choices(const tp::PlanResult& r) {
  std::string out = std::to_string(static_cast<int>(r.status)) + ":";
  for (const auto& g : r.goals)
    for (const auto& [a, b] : g.mating_names) out += " " + a + "->" + b;
  for (const auto& n : r.nogoods) out += " | " + n.reason;
  return out;
}

}  // namespace

TEST(BoxOrientation, SolidLiesAlongTheBoxNotTheSortedSize) {
  const tenon::Workspace ws = tenon::ParseWorkspace(R"(tenon: 1
objects:
  post:
    box: [2, 3, 10]
  disc:
    shape: disc
    box: [12, 42, 42]
  rod:
    shape: rod
    box: [1, 9, 2]
)", "box.yaml");
  ASSERT_EQ(ws.objects[0].size, Eigen::Vector3d(10, 3, 2)) << "size stays the sorted extents";
  const tg::PartGeometry post = tg::PartGeometry::FromObject(ws.objects[0]);
  EXPECT_TRUE(post.bounding_box().sizes().isApprox(Eigen::Vector3d(2, 3, 10)));
  // The disc's axis is x, its smallest extent; the rod's y, its largest.
  const tg::PartGeometry disc = tg::PartGeometry::FromObject(ws.objects[1]);
  EXPECT_NEAR(disc.bounding_box().sizes().x(), 12, 1e-9);
  EXPECT_NEAR(disc.bounding_box().sizes().y(), 42, 1e-9);
  EXPECT_NEAR(disc.bounding_box().sizes().z(), 42, 0.5);  // the 32-gon across its flats
  EXPECT_TRUE(disc.IsMaterial({5.9, 0, 20}));
  EXPECT_TRUE(disc.IsMaterial({0, 20, 0}));
  EXPECT_FALSE(disc.IsMaterial({6.5, 0, 0}));
  const tg::PartGeometry rod = tg::PartGeometry::FromObject(ws.objects[2]);
  EXPECT_NEAR(rod.bounding_box().sizes().y(), 9, 1e-9);
  EXPECT_TRUE(rod.IsMaterial({0, 4.4, 0}));
  EXPECT_FALSE(rod.IsMaterial({4.4, 0, 0}));
}

TEST(BoxOrientation, DerivedSizeKeepsTheFeaturesAxes) {
  // No size: the box of the features (each a disc of its profile's 3),
  // 3 x 8 x 3 along x, y, z.
  const tenon::Workspace ws = tenon::ParseWorkspace(R"(tenon: 1
objects:
  slab:
    features:
      a: {type: rectangular-face, length: 2, width: 3, center: [0, 4, 0], normal: [0, 1, 0]}
      b: {type: rectangular-face, length: 2, width: 3, center: [0, -4, 0], normal: [0, -1, 0]}
)", "derived.yaml");
  ASSERT_TRUE(ws.objects[0].size_derived);
  EXPECT_EQ(ws.objects[0].size, Eigen::Vector3d(8, 3, 3));
  EXPECT_EQ(ws.objects[0].Extents(), Eigen::Vector3d(3, 8, 3));
  const tg::PartGeometry slab = tg::PartGeometry::FromObject(ws.objects[0]);
  EXPECT_NEAR(slab.bounding_box().sizes().y(), 8, 1e-9);
  EXPECT_TRUE(slab.IsMaterial({0, 3.9, 0}));
}

TEST(BoxOrientation, BarAlongItsBoxYBlocksTheHoleItCovers) {
  // The bar's box runs along y from 1.2 to the side of h1 over it; read as
  // the sorted size it would lie along x, beside the hole, and h1 (the
  // closer fit) would be chosen.
  std::vector<ObjectSpec> scene = BarScene();
  ObjectSpec& bar = scene[2];
  bar.position = {-2, 1.2, 1};
  bar.features[0] = {"end", "rectangular-face", "length: 1, width: 1", {0, 1.5, 0}, {0, 1, 0}};
  std::string text = Write(scene, "  - fit peg into plate\n", nullptr);
  const std::string size_line = "    size: [3, 1, 1]\n";
  const std::size_t at = text.rfind(size_line);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, size_line.size(), "    box: [1, 3, 1]\n");
  const tenon::Workspace ws = tenon::ParseWorkspace(text, "bar-along-y.yaml");
  const ta::GeometricModel model(ws);
  const tg::AccessResult h1 = model.Check(model.Initial(), tenon::FeatureId{0, 0});
  EXPECT_EQ(h1.status, tg::AccessStatus::kBlocked) << h1.reason;
  EXPECT_EQ(h1.blocked_by, std::vector<std::string>{"bar"});
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.goals[0].mating_names[0].second, "plate.h2");
  ASSERT_EQ(r.nogoods.size(), 1u);
  EXPECT_NE(r.nogoods[0].reason.find("plate.h1 is not accessible"), std::string::npos) << r.nogoods[0].reason;
}

TEST(BoxOrientation, TurnedFrameWithBoxGivesTheSameAccessibility) {
  const std::vector<ObjectSpec> scenes[] = {BarScene(), [] {
                                              std::vector<ObjectSpec> s = BarScene();
                                              s[2].position = {-2, 0, 1};  // across h1
                                              return s;
                                            }()};
  for (const std::vector<ObjectSpec>& scene : scenes) {
    const tenon::Workspace plain = tenon::ParseWorkspace(Write(scene, "  - fit peg into plate\n", nullptr), "size.yaml");
    const ta::GeometricModel plain_model(plain);
    const std::vector<std::string> expected = Accessibility(plain, plain_model, plain_model.Initial());
    const std::string expected_plan = Choices(PlanWithGeometry(plain, plain_model));
    for (const Eigen::Matrix3d& turn : Turns()) {
      const std::string text = Write(scene, "  - fit peg into plate\n", &turn);
      SCOPED_TRACE(text);
      const tenon::Workspace turned = tenon::ParseWorkspace(text, "box.yaml");
      ASSERT_GT(turned.objects[0].box.maxCoeff(), 0);
      ASSERT_EQ(turned.objects[0].size, plain.objects[0].size);
      const ta::GeometricModel turned_model(turned);
      EXPECT_EQ(Accessibility(turned, turned_model, turned_model.Initial()), expected);
      EXPECT_EQ(Choices(PlanWithGeometry(turned, turned_model)), expected_plan);
    }
  }
}

TEST(BoxOrientation, TurnedFrameWithBoxGivesTheSameInterference) {
  const std::vector<ObjectSpec> scene = BearingScene();
  const tenon::Workspace plain = tenon::ParseWorkspace(Write(scene, "  - fit bearing into housing\n", nullptr), "size.yaml");
  const ta::GeometricModel plain_model(plain);
  const tp::PlanResult plain_plan = PlanWithGeometry(plain, plain_model);
  ASSERT_EQ(plain_plan.status, tp::PlanStatus::kInfeasible) << "the bearing penetrates the bore's wall";
  ta::AssemblyState plain_state = plain_model.Initial();
  const tenon::FeatureId face{1, 1}, bore{0, 0};
  plain_model.Execute(plain_state, 0, -1, {{face, bore}});
  const auto plain_clash = plain_model.FindInterference(plain_state, {1}, {0});
  ASSERT_TRUE(plain_clash.has_value());
  for (const Eigen::Matrix3d& turn : Turns()) {
    const std::string text = Write(scene, "  - fit bearing into housing\n", &turn);
    SCOPED_TRACE(text);
    const tenon::Workspace turned = tenon::ParseWorkspace(text, "box.yaml");
    const ta::GeometricModel model(turned);
    ta::AssemblyState state = model.Initial();
    EXPECT_FALSE(model.FindInterference(state, {1}, {0}).has_value());
    model.Execute(state, 0, -1, {{face, bore}});
    const auto clash = model.FindInterference(state, {1}, {0});
    ASSERT_TRUE(clash.has_value());
    EXPECT_EQ(clash->overlap.smaller, "bearing");
    EXPECT_NEAR(clash->overlap.fraction, plain_clash->overlap.fraction, 1e-6);
    EXPECT_EQ(Choices(PlanWithGeometry(turned, model)), Choices(plain_plan));
  }
}
