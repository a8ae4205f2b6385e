// The workspace model and loader: what a valid file becomes.

#include <gtest/gtest.h>

#include <string>

#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/task_language.hpp"

namespace {

tenon::Workspace Parse(const std::string& text) { return tenon::ParseWorkspace(text, "test.yaml"); }

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const tenon::InvalidInput& e) {
    return e.what();
  }
  return "";
}

const char* kTwoParts = R"(tenon: 1
objects:
  plate:
    size: [4, 4, 1]
    features:
      top: {type: rectangular-face, length: 4, width: 4, center: [0, 0, 0.5], normal: h-axis, inclusive: [hole]}
      hole: {type: cylindrical-hole, diameter: 1, depth: 1, center: [0, 0, 0.5], normal: h-axis, adjacent: [thr]}
      thr: {type: thread, internal: true, diameter: 1, width: 0.5, pitch: 0.1, center: [0, 0, 0.5], normal: [0, 0, 2]}
  peg:
    size: [2, 1, 1]
    features:
      end: {type: cylindrical-shaft, diameter: 0.9, height: 2, center: [1, 0, 0], normal: l-axis}
tasks:
  - FIT peg IN plate
order: []
)";

}  // namespace

TEST(Loader, CompletesSymmetricAndInverseRelations) {
  const tenon::Workspace ws = Parse(kTwoParts);
  const tenon::Object& plate = *ws.FindObject("plate");
  EXPECT_EQ(plate.FindFeature("hole")->encompassing, "top");
  EXPECT_EQ(plate.FindFeature("thr")->adjacent, std::vector<std::string>{"hole"});
  EXPECT_TRUE(plate.FindFeature("top")->IsRelatedTo("hole"));
  EXPECT_FALSE(plate.FindFeature("top")->IsRelatedTo("thr"));
}

TEST(Loader, NormalisesNormalsAndReadsAxisWords) {
  const tenon::Workspace ws = Parse(kTwoParts);
  const tenon::Object& plate = *ws.FindObject("plate");
  EXPECT_NEAR(plate.FindFeature("thr")->normal.z(), 1.0, 1e-12);
  EXPECT_NEAR(ws.FindObject("peg")->FindFeature("end")->normal.x(), 1.0, 1e-12);
}

TEST(Loader, TaskLanguageIsCaseInsensitiveAndNormalised) {
  const tenon::Workspace ws = Parse(kTwoParts);
  ASSERT_EQ(ws.tasks.size(), 1u);
  EXPECT_EQ(ws.tasks[0].operation, tenon::Operation::kFit);
  EXPECT_EQ(ws.tasks[0].text, "fit peg into plate");
  EXPECT_TRUE(ws.has_order);
}

TEST(Loader, ProfileSizeFollowsTheFeatureType) {
  tenon::Feature f;
  f.type = tenon::FeatureType::kCylindricalSurface;
  f.diameter = 2.6;
  f.height = 3.1;
  EXPECT_DOUBLE_EQ(f.ProfileSize(), 3.1);
  f.type = tenon::FeatureType::kRectangularFace;
  f.length = 3.4;
  f.width = 1.6;
  EXPECT_DOUBLE_EQ(f.ProfileSize(), 3.4);
  f.type = tenon::FeatureType::kThread;
  EXPECT_DOUBLE_EQ(f.ProfileSize(), 2.6);
}

TEST(Loader, ClassesGiveFeaturesAndInstancesOverrideDimensions) {
  const tenon::Workspace ws = Parse(R"(tenon: 1
classes:
  bolt:
    shape: bolt
    size: [4, 1, 1]
    features:
      shank: {type: cylindrical-shaft, diameter: 1, height: 4, center: [2, 0, 0], normal: l-axis}
      head: {type: circular-face, diameter: 1, center: [-2, 0, 0], normal: neg-l-axis, adjacent: [shank]}
  long-bolt: {class: bolt, size: [6, 1, 1]}
objects:
  m8: {class: long-bolt, features: {shank: {diameter: 0.8}}}
)");
  const tenon::Object& m8 = *ws.FindObject("m8");
  EXPECT_EQ(m8.class_name, "long-bolt");
  EXPECT_EQ(m8.shape, "bolt");
  EXPECT_DOUBLE_EQ(m8.size[0], 6);
  ASSERT_EQ(m8.features.size(), 2u);
  EXPECT_EQ(m8.features[0].name, "shank");
  EXPECT_DOUBLE_EQ(m8.features[0].diameter, 0.8);
  EXPECT_DOUBLE_EQ(m8.features[0].height, 4);
  EXPECT_EQ(m8.features[1].adjacent, std::vector<std::string>{"shank"});
}

TEST(Loader, DerivesSizeFromFeaturesWhenAbsent) {
  const tenon::Workspace ws = Parse(R"(tenon: 1
objects:
  rod:
    features:
      a: {type: cylindrical-shaft, diameter: 1, height: 4, center: [2, 0, 0], normal: l-axis}
)");
  const tenon::Object& rod = *ws.FindObject("rod");
  EXPECT_TRUE(rod.size_derived);
  EXPECT_NEAR(rod.size[0], 4, 1e-12);
  EXPECT_NEAR(rod.size[1], 1, 1e-12);
  EXPECT_NEAR(rod.size[2], 1, 1e-12);
  EXPECT_GT(rod.volume, 0);
}

TEST(Loader, ReadsJsonAndMatrixPoses) {
  const tenon::Workspace ws = Parse(R"({"tenon": 1, "objects": {"a": {"size": [1, 1, 1],
    "pose": {"matrix": [[0, -1, 0, 5], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]},
    "features": {"f": {"type": "circular-face", "diameter": 1}}}}})");
  const tenon::Object& a = *ws.FindObject("a");
  EXPECT_NEAR(a.world_T_object.translation().x(), 5, 1e-12);
  EXPECT_NEAR((a.world_T_object.linear() * Eigen::Vector3d::UnitX()).y(), 1, 1e-9);
}

TEST(Loader, ReadsRelationsWithDefaultEntities) {
  const tenon::Workspace ws = Parse(std::string(kTwoParts) + R"(relations:
  - {opposed: [peg.end, plate.hole]}
  - {against: [peg.end.plane, plate.top], offset: 0.2}
  - {distance: [peg.end, plate.hole.center], value: 3}
)");
  ASSERT_EQ(ws.relations.size(), 3u);
  EXPECT_EQ(ws.relations[0].args[0].entity, tenon::EntityKind::kAxis);
  EXPECT_EQ(ws.relations[1].args[1].entity, tenon::EntityKind::kPlane);
  EXPECT_DOUBLE_EQ(ws.relations[1].offset, 0.2);
  EXPECT_EQ(ws.relations[2].args[0].entity, tenon::EntityKind::kPoint);
  EXPECT_DOUBLE_EQ(*ws.relations[2].value, 3);
}

TEST(Loader, ErrorsNameFileLineAndColumn) {
  const std::string e = ErrorOf("tenon: 1\nobjects:\n  a:\n    size: [1, 1, -1]\n");
  EXPECT_NE(e.find("error: test.yaml:4:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("greater than 0"), std::string::npos) << e;
}

TEST(Loader, ReportsEveryProblemTogether) {
  try {
    Parse("tenon: 2\nobjects:\n  a: {size: [1, 1, 1], colour: red}\n  b: {size: [1, 1, .nan]}\n");
    FAIL() << "no error";
  } catch (const tenon::InvalidInput& e) {
    EXPECT_EQ(e.diagnostics().size(), 3u) << e.what();
  }
}

TEST(TaskLanguage, RejectsWrongJoinerAndCountsWords) {
  const tenon::SourceLocation where{"f", 1, 1};
  EXPECT_THROW(tenon::ParseInstruction("thread a into b", where), tenon::InvalidInput);
  EXPECT_THROW(tenon::ParseInstruction("fit a into", where), tenon::InvalidInput);
  EXPECT_THROW(tenon::ParseInstruction("insert a into b", where), tenon::InvalidInput);
  EXPECT_EQ(tenon::ParseInstruction("double-insert  A\tin B", where).operation, tenon::Operation::kDoubleInsert);
  EXPECT_EQ(tenon::ParseOrderConstraint("2 PRECEDES 3", where), std::make_pair(2, 3));
  EXPECT_THROW(tenon::ParseOrderConstraint("2 precedes -3", where), tenon::InvalidInput);
  EXPECT_THROW(tenon::ParseOrderConstraint("99999999999 precedes 1", where), tenon::InvalidInput);
}

TEST(Examples, AllThreeValidate) {
  for (const char* name : {"huber", "arbib", "torras"}) {
    const tenon::Workspace ws = tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/" + name + ".yaml");
    EXPECT_FALSE(ws.tasks.empty()) << name;
  }
  const tenon::Workspace torras = tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/torras.yaml");
  // The reconstructed layout: H2 is 1.5 from each small hole, H3..H6 1.5 from their neighbours.
  const tenon::Object& h = *torras.FindObject("part-h");
  auto d = [&](const char* a, const char* b) { return (h.FindFeature(a)->center - h.FindFeature(b)->center).norm(); };
  for (const char* k : {"h3", "h4", "h5", "h6", "h7"}) EXPECT_NEAR(d("h2", k), 1.5, 1e-9);
  EXPECT_NEAR(d("h3", "h4"), 1.5, 1e-9);
  EXPECT_NEAR(d("h5", "h6"), 1.5, 1e-9);
  EXPECT_GT(d("h6", "h7"), 2.0);
}
