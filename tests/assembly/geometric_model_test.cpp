// The planner with the geometric model of the subassembly: questions answered
// by geometry, and every accessibility precondition checked on the model.

#include <gtest/gtest.h>

#include "tenon/workspace/loader.hpp"
#include "tenon/assembly/geometric_model.hpp"
#include "tenon/planner/planner.hpp"

namespace tp = tenon::planner;
namespace ta = tenon::assembly;

namespace {

tenon::Workspace Example(const std::string& name) {
  return tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/" + name);
}

tp::PlanResult PlanWithGeometry(const tenon::Workspace& ws, const ta::GeometricModel& model) {
  ta::GeometryAnswerer answerer(model);
  ta::GeometryValidator validator(model);
  tp::PlanOptions options;
  options.answerer = &answerer;
  options.validator = &validator;
  return tp::Plan(ws, options);
}

// A plate with a snug hole h1 and a looser h2; a peg to fit; a bar lying on
// the plate across h1 (and, when `both`, across h2 too).
tenon::Workspace BarAcross(bool both) {
  const std::string bar_y = both ? "0" : "-2";
  const std::string bar_len = both ? "10" : "3";
  return tenon::ParseWorkspace(R"(tenon: 1
objects:
  plate:
    size: [10, 6, 1]
    fixed: true
    features:
      h1: {type: cylindrical-hole, diameter: 1.0, depth: 1, center: [-2, 0, 0.5]}
      h2: {type: cylindrical-hole, diameter: 1.2, depth: 1, center: [2, 0, 0.5]}
  peg:
    size: [2, 1, 1]
    pose: {position: [0, 10, 1]}
    features:
      s: {type: cylindrical-shaft, diameter: 1.0, height: 2, center: [0, 0, -0.5], normal: neg-h-axis}
  bar:
    size: [)" + bar_len + R"(, 1, 1]
    pose: {position: [)" + bar_y + R"(, 0, 1.0]}
    features:
      end: {type: rectangular-face, length: 1, width: 1, center: [0.5, 0, 0], normal: l-axis}
tasks:
  - fit peg into plate
)", "bar.yaml");
}

}  // namespace

TEST(GeometricModel, HuberPlansWithNoQuestionToTheUser) {
  const auto ws = Example("huber.yaml");
  const ta::GeometricModel model(ws);
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.goals[0].mating_names[0], (std::pair<std::string, std::string>{"part-b.b1", "part-a.a3"}));
  EXPECT_EQ(r.goals[1].mating_names[0], (std::pair<std::string, std::string>{"part-c.c2", "part-a.a4"}));
  EXPECT_EQ(r.goals[2].mating_names[0], (std::pair<std::string, std::string>{"part-d.d4", "part-b.b3"}));
  ASSERT_EQ(r.questions.size(), 1u);
  EXPECT_TRUE(r.questions[0].accessible);
  EXPECT_EQ(r.questions[0].by, tp::AnswerSource::kGeometry);
  EXPECT_EQ(r.stats.rejected_plans, 0);
}

TEST(GeometricModel, HuberA4IsAccessibleAfterB1IsFittedIntoA3) {
  const auto ws = Example("huber.yaml");
  const ta::GeometricModel model(ws);
  ta::AssemblyState state = model.Initial();
  const tenon::FeatureId b1{1, 0}, a3{0, 2}, a4{0, 3};
  model.Execute(state, 0, -1, {{b1, a3}});
  const tenon::geometry::AccessResult a = model.Check(state, a4);
  EXPECT_EQ(a.status, tenon::geometry::AccessStatus::kAccessible) << a.reason;
  // And A3 itself is now taken by B.
  const tenon::geometry::AccessResult hole = model.Check(state, a3);
  EXPECT_EQ(hole.status, tenon::geometry::AccessStatus::kBlocked);
  EXPECT_EQ(hole.blocked_by, std::vector<std::string>{"part-b"});
}

TEST(GeometricModel, PlacementPutsTheMatingFeaturesTogether) {
  const auto ws = Example("torras.yaml");
  const ta::GeometricModel model(ws);
  ta::AssemblyState state = model.Initial();
  const tenon::FeatureId j3{2, 2}, h3{0, 2}, j1{2, 0}, h4{0, 3};
  model.Execute(state, 1, -1, {{j3, h3}, {j1, h4}});
  auto world = [&](tenon::FeatureId f) {
    return Eigen::Vector3d(state.world_T_object[static_cast<std::size_t>(f.object)] *
                           ws.objects[static_cast<std::size_t>(f.object)].features[static_cast<std::size_t>(f.feature)].center);
  };
  // Both pegs a depth of 1.0 down their holes, on the holes' axes.
  EXPECT_NEAR((world(j3) - (world(h3) - Eigen::Vector3d(0, 0, 1))).norm(), 0, 1e-9);
  EXPECT_NEAR((world(j1) - (world(h4) - Eigen::Vector3d(0, 0, 1))).norm(), 0, 1e-9);
  EXPECT_EQ(state.group[2], state.group[0]) << "J joins H's subassembly";
}

TEST(GeometricModel, BarAcrossTheBestHoleMakesThePlannerChooseAnother) {
  const auto ws = BarAcross(false);
  const ta::GeometricModel model(ws);
  const tp::PlanResult without = tp::Plan(ws, {});
  ASSERT_EQ(without.status, tp::PlanStatus::kPlanned);
  EXPECT_EQ(without.goals[0].mating_names[0].second, "plate.h1") << "closeness of fit prefers h1";
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.goals[0].mating_names[0].second, "plate.h2");
  ASSERT_EQ(r.nogoods.size(), 1u);
  EXPECT_NE(r.nogoods[0].reason.find("plate.h1 is not accessible"), std::string::npos) << r.nogoods[0].reason;
  EXPECT_NE(r.nogoods[0].reason.find("bar"), std::string::npos);
}

TEST(GeometricModel, BarAcrossEveryHoleIsProvedInfeasibleAndNamed) {
  const auto ws = BarAcross(true);
  const ta::GeometricModel model(ws);
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("plate.h1 is not accessible"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("plate.h2 is not accessible"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("blocked by bar"), std::string::npos) << r.explanation;
}

TEST(GeometricModel, BrokenMeshIsReportedAtTheObject) {
  const std::string dir = std::string(TENON_SOURCE_DIR) + "/tests/data/meshes";
  const auto ws = tenon::ParseWorkspace(R"(tenon: 1
objects:
  a:
    size: [1, 1, 1]
    mesh: not_closed.off
    features: {f: {type: circular-face, diameter: 0.5}}
)", "m.yaml", dir);
  try {
    ta::GeometricModel model(ws);
    FAIL() << "a mesh with a hole in its surface was accepted";
  } catch (const tenon::InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("error: m.yaml:3:3: object a: mesh"), std::string::npos) << what;
    EXPECT_NE(what.find("not closed"), std::string::npos) << what;
  }
}

TEST(GeometricModel, SolverPlacementAgreesWithTheClosedFormWhereBothAreExact) {
  for (const char* name : {"huber.yaml", "arbib.yaml", "torras.yaml"}) {
    const auto ws = Example(name);
    const ta::GeometricModel solved(ws, true), closed(ws, false);
    tp::FixedAnswerer yes(true);
    tp::PlanOptions options;
    options.answerer = &yes;
    const auto plan = tp::Plan(ws, options);
    ASSERT_EQ(plan.status, tp::PlanStatus::kPlanned) << name;
    ta::AssemblyState a = solved.Initial(), b = closed.Initial();
    for (int step : plan.sequence) {
      const auto& goal = plan.goals[static_cast<std::size_t>(step)];
      solved.Execute(a, step, -1, goal.mating);
      closed.Execute(b, step, -1, goal.mating);
    }
    for (std::size_t o = 0; o < ws.objects.size(); ++o) {
      EXPECT_NEAR((a.world_T_object[o].translation() - b.world_T_object[o].translation()).norm(), 0, 1e-5)
          << name << " " << ws.objects[o].name;
      // Rotation about the insertion axis is free: compare where the axes go.
      for (const auto& f : ws.objects[o].features)
        EXPECT_NEAR((a.world_T_object[o].linear() * f.normal - b.world_T_object[o].linear() * f.normal).norm(), 0, 1e-5)
            << name << " " << ws.objects[o].name << "." << f.name;
    }
  }
}

TEST(GeometricModel, SolverSharesTheMismatchOfANearlyEqualDoubleInsert) {
  // Pegs 2.0 apart into holes 2.06 apart (nearly equal at 5%).
  const auto ws = tenon::ParseWorkspace(R"(tenon: 1
objects:
  plate:
    size: [6, 3, 1]
    fixed: true
    features:
      a: {type: cylindrical-hole, diameter: 0.6, depth: 1, center: [-1.03, 0, 0.5]}
      b: {type: cylindrical-hole, diameter: 0.6, depth: 1, center: [1.03, 0, 0.5]}
  fork:
    size: [3, 1, 1]
    pose: {position: [0, 5, 1]}
    features:
      p: {type: cylindrical-shaft, diameter: 0.5, height: 1, center: [-1, 0, -0.5], normal: neg-h-axis}
      q: {type: cylindrical-shaft, diameter: 0.5, height: 1, center: [1, 0, -0.5], normal: neg-h-axis}
tasks: [double-insert fork into plate]
)", "fork.yaml");
  const auto plan = tp::Plan(ws, {});
  ASSERT_EQ(plan.status, tp::PlanStatus::kPlanned);
  const auto& mating = plan.goals[0].mating;
  auto worst_offset = [&](const ta::GeometricModel& model) {
    ta::AssemblyState s = model.Initial();
    model.Execute(s, 0, -1, mating);
    double worst = 0;
    for (const auto& pair : mating) {
      const auto& m = ws.objects[1].features[static_cast<std::size_t>(pair.first.feature)];
      const auto& r = ws.objects[0].features[static_cast<std::size_t>(pair.second.feature)];
      const Eigen::Vector3d pm = s.world_T_object[1] * m.center, pr = s.world_T_object[0] * r.center;
      worst = std::max(worst, std::hypot(pm.x() - pr.x(), pm.y() - pr.y()));
    }
    return worst;
  };
  const double closed = worst_offset(ta::GeometricModel(ws, false));
  const double solved = worst_offset(ta::GeometricModel(ws, true));
  EXPECT_NEAR(closed, 0.06, 1e-9) << "the closed form puts all the mismatch on the second peg";
  EXPECT_LT(solved, 0.04) << "the solver shares it between the two";
}

namespace {

bool HasEdge(const ta::SubassemblyGraph& g, tenon::FeatureRelation r, const std::string& a, const std::string& b) {
  for (const auto& e : g.edges) {
    const std::string& x = g.names[static_cast<std::size_t>(e.a)];
    const std::string& y = g.names[static_cast<std::size_t>(e.b)];
    if (e.relation == r && ((x == a && y == b) || (x == b && y == a))) return true;
  }
  return false;
}

bool HasFeature(const ta::SubassemblyGraph& g, const std::string& name) {
  return std::find(g.names.begin(), g.names.end(), name) != g.names.end();
}

}  // namespace

TEST(SubassemblyGraph, CloseFitConsumesItsFeaturesAndJoinsTheirNeighbours) {
  const auto ws = Example("arbib.yaml");
  const ta::GeometricModel model(ws);
  ta::AssemblyState s = model.Initial();
  const tenon::FeatureId f3{1, 2}, e2{0, 1};
  model.Execute(s, 0, -1, {{f3, e2}});
  const ta::SubassemblyGraph g = model.FeatureGraph(s, 0);
  EXPECT_EQ(g.parts, (std::vector<std::string>{"part-e", "part-f"}));
  EXPECT_FALSE(HasFeature(g, "part-e.e2")) << "the peg fills the hole";
  EXPECT_FALSE(HasFeature(g, "part-f.f3"));
  EXPECT_TRUE(HasFeature(g, "part-e.e3"));
  EXPECT_TRUE(HasEdge(g, tenon::FeatureRelation::kInclusive, "part-e.e1", "part-e.e3"));
  EXPECT_TRUE(HasEdge(g, tenon::FeatureRelation::kAdjacent, "part-e.e1", "part-f.f1"))
      << "the plate's face now meets the peg's side";
  // Part G is not in the subassembly.
  EXPECT_FALSE(HasFeature(g, "part-g.g1"));
}

TEST(SubassemblyGraph, LooseFitOverlapsAndThreadingConsumes) {
  const auto ws = Example("huber.yaml");
  const ta::GeometricModel model(ws);
  ta::AssemblyState s = model.Initial();
  model.Execute(s, 0, -1, {{{1, 0}, {0, 2}}});  // B1 into A3: 3.4 in 3.6, not close
  ta::SubassemblyGraph g = model.FeatureGraph(s, 1);
  EXPECT_TRUE(HasEdge(g, tenon::FeatureRelation::kOverlapping, "part-b.b1", "part-a.a3"));
  EXPECT_TRUE(HasEdge(g, tenon::FeatureRelation::kAdjacent, "part-a.a4", "part-b.b5"));
  model.Execute(s, 1, -1, {{{2, 1}, {0, 3}}});  // C2 threaded onto A4
  g = model.FeatureGraph(s, 0);
  EXPECT_FALSE(HasFeature(g, "part-a.a4"));
  EXPECT_FALSE(HasFeature(g, "part-c.c2"));
  EXPECT_TRUE(HasEdge(g, tenon::FeatureRelation::kAdjacent, "part-c.c1", "part-a.a3"));
  EXPECT_EQ(g.parts.size(), 3u);
}

TEST(GeometricModel, FixedPartIsNeverMovedTheOtherSideComesToIt) {
  // `thread block with bolt`: the block (the enclosing part, first operand)
  // is fixed and tilted, so the bolt is brought to it and the block stays.
  const auto ws = tenon::ParseWorkspace(R"(tenon: 1
objects:
  block:
    size: [4, 4, 2]
    fixed: true
    pose: {position: [10, 0, 5], rotation: [0.9238795, 0.3826834, 0, 0]}
    features:
      nut: {type: thread, internal: true, diameter: 1, width: 1.5, pitch: 0.25, center: [0, 0, 1]}
  bolt:
    size: [3, 1, 1]
    pose: {position: [0, -6, 0]}
    features:
      screw: {type: thread, internal: false, diameter: 1, width: 1.5, pitch: 0.25, center: [1.5, 0, 0], normal: l-axis}
tasks: [thread block with bolt]
)", "fixed.yaml");
  const auto plan = tp::Plan(ws, {});
  ASSERT_EQ(plan.status, tp::PlanStatus::kPlanned) << plan.explanation;
  for (bool solve : {false, true}) {
    const ta::GeometricModel model(ws, solve);
    ta::AssemblyState s = model.Initial();
    model.Execute(s, 0, -1, plan.goals[0].mating);
    EXPECT_TRUE(s.world_T_object[0].isApprox(ws.objects[0].world_T_object, 1e-12)) << "the fixed block moved";
    EXPECT_FALSE(s.world_T_object[1].isApprox(ws.objects[1].world_T_object, 1e-6)) << "the bolt did not come";
    // The threads engage: axes opposed, the bolt's band end at the nut's depth.
    const auto& nut = ws.objects[0].features[0];
    const auto& screw = ws.objects[1].features[0];
    const Eigen::Vector3d nut_n = s.world_T_object[0].linear() * nut.normal;
    const Eigen::Vector3d screw_n = s.world_T_object[1].linear() * screw.normal;
    EXPECT_NEAR(nut_n.dot(screw_n), -1.0, 1e-6);
    const Eigen::Vector3d gap = s.world_T_object[1] * screw.center - s.world_T_object[0] * nut.center;
    EXPECT_NEAR((gap - nut_n * nut_n.dot(gap)).norm(), 0.0, 1e-6) << "off the nut's axis";
    EXPECT_NEAR(nut_n.dot(gap), -1.5, 1e-6) << "not run in over the band";
  }
}
