// The loader's additions to the format (docs/format-extensions.md): `box`,
// bounds of numbers, the warnings channel, the robot section's ranges, and
// JSON read as YAML is.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/units.hpp"

namespace {

std::vector<tenon::Diagnostic> ErrorsOf(const std::string& text) {
  try {
    tenon::ParseWorkspace(text, "test.yaml");
  } catch (const tenon::InvalidInput& e) {
    return e.diagnostics();
  }
  return {};
}

std::vector<tenon::Diagnostic> WarningsOf(const std::string& text) {
  return tenon::ParseWorkspaceWithWarnings(text, "test.yaml").warnings;
}

bool Says(const std::vector<tenon::Diagnostic>& ds, const std::string& text) {
  for (const auto& d : ds)
    if (d.message.find(text) != std::string::npos) return true;
  return false;
}

const std::string kHead = "tenon: 1\nobjects:\n";

TEST(Box, SizeIsTheBoxSortedAndTheBoxIsKept) {
  const tenon::Workspace ws = tenon::ParseWorkspace(kHead + "  bar:\n    box: [1, 5, 2]\n", "test.yaml");
  ASSERT_EQ(ws.objects.size(), 1u);
  EXPECT_EQ(ws.objects[0].size, Eigen::Vector3d(5, 2, 1));
  EXPECT_EQ(ws.objects[0].box, Eigen::Vector3d(1, 5, 2));
  EXPECT_DOUBLE_EQ(ws.objects[0].volume, 10);
}

TEST(Box, ASizeBesideItMustAgree) {
  EXPECT_TRUE(ErrorsOf(kHead + "  bar:\n    box: [1, 5, 2]\n    size: [5, 2, 1]\n").empty());
  const auto d = ErrorsOf(kHead + "  bar:\n    box: [1, 5, 2]\n    size: [5, 2, 2]\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(Says(d, "does not agree with box [1, 5, 2]")) << d[0].Format();
  EXPECT_EQ(d[0].location.line, 5);
}

TEST(Box, AWronglyOrderedSizeSaysToUseBox) {
  const auto d = ErrorsOf(kHead + "  bar:\n    size: [1, 5, 2]\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(Says(d, "largest first ([5, 2, 1]); for the extents along the part's own x, y, z axes, write "
                      "`box: [1, 5, 2]` instead"))
      << d[0].Format();
}

TEST(Bounds, NumbersThatOverflowAreErrorsAtTheirLine) {
  const auto normal = ErrorsOf(kHead +
                               "  b:\n    size: [4, 2, 1]\n    features:\n      top: {type: circular-face, diameter: 1, "
                               "center: [0, 0, 0.5],\n            normal: [1e308, 1e308, 0]}\n");
  ASSERT_EQ(normal.size(), 1u);
  EXPECT_TRUE(Says(normal, "overflows")) << normal[0].Format();
  EXPECT_EQ(normal[0].location.line, 7);
  EXPECT_TRUE(Says(ErrorsOf(kHead + "  b:\n    size: [1e200, 1e200, 1e200]\n"), "beyond the bound of lengths"));
  EXPECT_TRUE(Says(ErrorsOf(kHead + "  b:\n    size: [4, 2, 1]\n    pose: {position: [1.5e9, 0, 0]}\n"),
                   "a coordinate beyond the bound"));
  // At the bound itself, accepted.
  EXPECT_TRUE(ErrorsOf(kHead + "  b:\n    size: [4, 2, 1]\n    pose: {position: [1e9, 0, 0]}\n").empty());
}

TEST(Warnings, ASecondDocumentIsIgnoredWithAWarning) {
  const auto w = WarningsOf(kHead + "  b:\n    size: [4, 2, 1]\n---\ntenon: 1\n");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Says(w, "a second YAML document")) << w[0].Format();
  EXPECT_EQ(w[0].location.line, 5);
}

TEST(Warnings, AUnitTenonDoesNotReadIsWarnedOfAtItsKey) {
  const std::string body = "objects:\n  b:\n    size: [4, 2, 1]\n";
  for (const char* known : {"mm", "CM", "Millimetres", "meter", "inches", "in"})
    EXPECT_TRUE(WarningsOf(std::string("tenon: 1\nunits: ") + known + "\n" + body).empty()) << known;
  const auto w = WarningsOf("tenon: 1\nunits: furlongs\n" + body);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Says(w, "units \"furlongs\" is not a unit Tenon reads")) << w[0].Format();
  EXPECT_TRUE(Says(w, "as mm")) << w[0].Format();
  EXPECT_EQ(w[0].location.line, 2);
}

TEST(Units, TheWordsTenonReadsInMillimetres) {
  EXPECT_EQ(tenon::UnitInMm(""), 1);
  EXPECT_EQ(tenon::UnitInMm("mm"), 1);
  EXPECT_EQ(tenon::UnitInMm("Centimeters"), 10);
  EXPECT_EQ(tenon::UnitInMm("M"), 1000);
  EXPECT_EQ(tenon::UnitInMm("metres"), 1000);
  EXPECT_EQ(tenon::UnitInMm("inch"), 25.4);
  EXPECT_EQ(tenon::UnitInMm("inches"), 25.4);
  EXPECT_FALSE(tenon::UnitInMm("furlongs"));
  EXPECT_FALSE(tenon::UnitInMm("ms"));
  EXPECT_FALSE(tenon::UnitInMm("mm "));
}

TEST(Warnings, AHoleDeeperThanItsPart) {
  const std::string part = "  b:\n    size: [4, 2, 1]\n    features:\n      h: {type: cylindrical-hole, diameter: 0.5, "
                           "center: [0, 0, 0.5], normal: h-axis, depth: ";
  EXPECT_TRUE(WarningsOf(kHead + part + "1}\n").empty());  // a through hole
  const auto w = WarningsOf(kHead + part + "3}\n");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Says(w, "depth 3 reaches past the part")) << w[0].Format();
  EXPECT_EQ(w[0].location.line, 6);
}

TEST(Warnings, AFeatureOutsideItsPartsBox) {
  const auto w = WarningsOf(kHead +
                            "  b:\n    size: [4, 2, 1]\n    features:\n      f: {type: circular-face, diameter: 0.5, "
                            "center: [0, 0, 3], normal: h-axis}\n");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Says(w, "lies outside the part's box")) << w[0].Format();
}

// A shaft's free end may stand out of the box when the shaft runs back to
// it (Torras's bars); one that ends short of the box is still suspicious.
TEST(Warnings, AShaftStandingOutOfItsPartsBoxIsNot) {
  const std::string part = "  b:\n    size: [2, 1.5, 0.5]\n    features:\n      s: {type: cylindrical-shaft, diameter: 0.5, "
                           "normal: neg-w-axis, center: [0.75, ";
  EXPECT_TRUE(WarningsOf(kHead + part + "-2.75, 0], height: 2}\n").empty());
  const auto w = WarningsOf(kHead + part + "-2.75, 0], height: 1.5}\n");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Says(w, "lies outside the part's box")) << w[0].Format();
}

TEST(Warnings, PartsOverlappingWhereTheyStart) {
  const std::string two = "  a:\n    size: [4, 2, 1]\n  b:\n    size: [2, 1, 1]\n";
  const auto w = WarningsOf(kHead + two);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Says(w, "objects a and b overlap where they start")) << w[0].Format();
  // Apart, or merely touching, no warning.
  EXPECT_TRUE(WarningsOf(kHead + two + "    pose: {position: [10, 0, 0]}\n").empty());
  EXPECT_TRUE(WarningsOf(kHead + two + "    pose: {position: [3, 0, 0]}\n").empty());
}

TEST(Warnings, EngagedThreadsThatCannotMesh) {
  const std::string file = kHead +
                           "  nut:\n    size: [4, 4, 1]\n    features:\n      t: {type: thread, internal: true, "
                           "diameter: 1, width: 1, pitch: 0.2, center: [0, 0, 0.5], normal: h-axis}\n"
                           "  bolt:\n    size: [3, 1, 1]\n    pose: {position: [10, 0, 0]}\n    features:\n"
                           "      t: {type: thread, internal: false, diameter: DIA, width: 1, pitch: 0.2, center: "
                           "[1.5, 0, 0], normal: l-axis}\n"
                           "relations:\n  - engaged: [nut.t, bolt.t]\n";
  auto with = [&](const std::string& d) {
    std::string s = file;
    s.replace(s.find("DIA"), 3, d);
    return s;
  };
  EXPECT_TRUE(WarningsOf(with("1")).empty());
  const auto w = WarningsOf(with("0.6"));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Says(w, "cannot mesh: their diameters differ")) << w[0].Format();
}

TEST(Robot, JointLimitsMayBeNegative) {
  // [-360, 360] is the spec's own example of a DH row's limits.
  const auto d = ErrorsOf(kHead + "  b:\n    size: [4, 2, 1]\nrobot:\n  arm:\n    dh:\n      - {a: 0, alpha: 90, d: "
                                  "162.5, offset: 0, limits: [-360, 360]}\n");
  EXPECT_TRUE(d.empty()) << d[0].Format();
}

TEST(Json, AJsonFileLoadsAsItsYaml) {
  const std::string yaml = kHead + "  b:\n    box: [1, 5, 2]\n    features:\n      f: {type: circular-face, diameter: "
                                   "0.5, center: [0, 0, 1], normal: h-axis, grasp: false}\n";
  const std::string json = "{\"tenon\": 1, \"objects\": {\"b\": {\"box\": [1, 5, 2], \"features\": {\"f\": {\"type\": "
                           "\"circular-face\", \"diameter\": 0.5, \"center\": [0, 0, 1], \"normal\": \"h-axis\", "
                           "\"grasp\": false}}}}}";
  const tenon::Workspace a = tenon::ParseWorkspace(yaml, "a.yaml");
  const tenon::Workspace b = tenon::ParseWorkspace(json, "a.json");
  ASSERT_EQ(b.objects.size(), 1u);
  EXPECT_EQ(a.objects[0].size, b.objects[0].size);
  ASSERT_EQ(b.objects[0].features.size(), 1u);
  EXPECT_EQ(a.objects[0].features[0].center, b.objects[0].features[0].center);
  EXPECT_FALSE(b.objects[0].features[0].graspable);
  EXPECT_EQ(b.objects[0].features[0].location.line, 1);
  EXPECT_EQ(b.objects[0].features[0].location.column, 63);  // the key's opening quote
}

}  // namespace
