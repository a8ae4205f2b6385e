// The planner with the geometric model of the subassembly: questions answered
// by geometry, and every accessibility precondition checked on the model.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <utility>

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

// A plate with a snug hole h1 and a looser h2; a peg (a rod whose shaft is
// its whole length, so that nothing of it but the shaft enters a hole) to
// fit; a bar lying on the plate across h1 (and, when `both`, across h2 too).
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
    shape: rod
    size: [2, 1, 1]
    pose: {position: [0, 10, 1]}
    features:
      s: {type: cylindrical-shaft, diameter: 1.0, height: 2, center: [-1, 0, 0], normal: neg-l-axis}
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

namespace {

tenon::Workspace TestData(const std::string& name) {
  return tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/tests/data/geometry/" + name);
}

// The nut and bolt of tests/data/geometry/bar-across-bolt-corridor.yaml with
// the bar's centre `bar_z` up (the bolt's end is at 40) and, when `finger` is
// given, a robot section with fingers that long.
tenon::Workspace BoltWithBarAt(double bar_z, std::optional<double> finger) {
  std::string text = R"(tenon: 1
units: mm
objects:
  bolt:
    shape: cylinder
    size: [40, 10, 10]
    pose: {position: [0, 0, 20], rotation: [0.7071068, 0, -0.7071068, 0]}
    fixed: true
    features:
      thread: {type: thread, internal: false, diameter: 10, width: 8, pitch: 1.5, center: [20, 0, 0], normal: l-axis}
  nut:
    shape: cylinder
    size: [16, 16, 8]
    pose: {position: [100, 0, 4]}
    features:
      thread: {type: thread, internal: true, diameter: 10, width: 8, pitch: 1.5, center: [0, 0, -4], normal: neg-h-axis}
  bar:
    size: [100, 10, 10]
    pose: {position: [0, 0, )" + std::to_string(bar_z) + R"(]}
    features:
      end: {type: rectangular-face, length: 10, width: 10, center: [50, 0, 0], normal: l-axis}
tasks:
  - thread nut with bolt
)";
  if (finger) text += "robot:\n  gripper:\n    finger: [20, 8, " + std::to_string(*finger) + "]\n";
  return tenon::ParseWorkspace(text, "bolt.yaml");
}

}  // namespace

TEST(Interference, BearingLargerThanItsBoreIsInfeasibleNamingBothParts) {
  // Issue 14 item 3: the size rule passes the bearing's 40 mm face into the
  // 41 mm bore; its 42 mm body would penetrate the wall.
  const auto ws = TestData("bearing-42-in-bore-41.yaml");
  ASSERT_EQ(tp::Plan(ws, {}).status, tp::PlanStatus::kPlanned) << "the rules alone plan it";
  const ta::GeometricModel model(ws);
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  for (const char* word : {"bearing penetrates housing", "bearing.face", "housing.bore", "tolerance"})
    EXPECT_NE(r.explanation.find(word), std::string::npos) << word << " in: " << r.explanation;
  ASSERT_FALSE(r.nogoods.empty());
  EXPECT_NE(r.nogoods[0].reason.find("penetrates"), std::string::npos) << r.nogoods[0].reason;
}

TEST(Interference, TheClashOfAStepsOwnPartsHoldsInEveryOrderOnlyWhenNoOtherTaskMovesThem) {
  // Alone, the bearing and the housing are where the file puts them in any
  // order: the nogood holds in every order (the search keeps it when it
  // goes on to another order).
  const auto alone = TestData("bearing-42-in-bore-41.yaml");
  const ta::GeometricModel model(alone);
  const tp::PlanResult r = PlanWithGeometry(alone, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  ASSERT_FALSE(r.nogoods.empty());
  for (const tp::Nogood& g : r.nogoods) {
    EXPECT_NE(g.reason.find("bearing penetrates housing"), std::string::npos) << g.reason;
    EXPECT_TRUE(g.every_order) << g.reason;
    EXPECT_EQ(g.parts, (std::vector<std::string>{"bearing", "housing"}));
  }
  // A second task moves the bearing (into a tray), before the fit in
  // another order: its pose before the fit, so the clash, may depend on the
  // order, and the nogood is the order's.
  const std::string text = R"(tenon: 1
units: mm
objects:
  housing:
    shape: box
    size: [80, 80, 20]
    fixed: true
    features:
      bore: {type: cylindrical-hole, diameter: 41, depth: 12, center: [0, 0, 10], normal: h-axis}
  bearing:
    shape: disc
    size: [42, 42, 12]
    pose: {position: [100, 0, 6]}
    features:
      inner: {type: cylindrical-hole, diameter: 20, depth: 12, center: [0, 0, 6], normal: h-axis}
      face: {type: circular-face, diameter: 40, center: [0, 0, -6], normal: neg-h-axis}
  tray:
    shape: box
    size: [100, 100, 20]
    pose: {position: [-200, 0, 10]}
    features:
      pocket: {type: cylindrical-hole, diameter: 43, depth: 12, center: [0, 0, 10], normal: h-axis}
tasks:
  - fit bearing into housing
  - fit bearing into tray
)";
  const auto moved = tenon::ParseWorkspace(text, "moved.yaml");
  const ta::GeometricModel moved_model(moved);
  const tp::PlanResult m = PlanWithGeometry(moved, moved_model);
  int clashes = 0;
  for (const tp::Nogood& g : m.nogoods) {
    if (g.reason.find("bearing penetrates housing") == std::string::npos) continue;
    ++clashes;
    EXPECT_FALSE(g.every_order) << g.reason;
  }
  EXPECT_GT(clashes, 0) << tp::ToString(m.status) << ": " << m.explanation;
}

TEST(Interference, ExactFitBearingSharesNothingAndPlans) {
  const auto ws = TestData("bearing-42-in-bore-42.yaml");
  const ta::GeometricModel model(ws);
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_TRUE(r.nogoods.empty());
}

TEST(Interference, IsCheckedAtTheStepsFinalPose) {
  // Before the step the bearing lies on the bench, 100 mm away: no overlap;
  // after it, in the bore, about 5.3% of its volume is in the housing's wall
  // (the ring between the bore's 20.5 mm radius and the bearing's 32-gon).
  const auto ws = TestData("bearing-42-in-bore-41.yaml");
  const ta::GeometricModel model(ws);
  ta::AssemblyState state = model.Initial();
  const int housing = 0, bearing = 1;
  EXPECT_FALSE(model.FindInterference(state, {bearing}, {housing}).has_value());
  model.Execute(state, 0, -1, {{tenon::FeatureId{bearing, 1}, tenon::FeatureId{housing, 0}}});
  const auto clash = model.FindInterference(state, {bearing}, {housing});
  ASSERT_TRUE(clash.has_value());
  EXPECT_EQ(clash->a, bearing);
  EXPECT_EQ(clash->b, housing);
  EXPECT_EQ(clash->overlap.smaller, "bearing");
  // The exact share: the 32-gon less the bore's disc, over the bearing's
  // material (the 32-gon less its own 20 mm hole). The cells (0.86 mm) are
  // wider than the 0.47 mm ring, so the estimate is coarse: within 30%.
  const double pi = 3.14159265358979;
  const double polygon = 16 * 21.0 * 21.0 * std::sin(2 * pi / 32);
  const double exact = (polygon - pi * 20.5 * 20.5) / (polygon - pi * 10.0 * 10.0);
  EXPECT_NEAR(clash->overlap.fraction, exact, 0.3 * exact);
  tenon::geometry::InterferenceOptions loose;
  loose.tolerance = 0.1;
  EXPECT_FALSE(model.FindInterference(state, {bearing}, {housing}, loose).has_value());
}

TEST(BoundedApproach, FarBoxOnTheBoltsAxisDoesNotBlockTheThread) {
  // Issue 11 item 5: a box 1.5 m up the bolt's axis blocked `thread nut with
  // bolt` when the sweep ran to the far side of the scene.
  const auto ws = TestData("far-box-on-bolt-axis.yaml");
  const ta::GeometricModel model(ws);
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_TRUE(r.nogoods.empty());
  // The corridor: the nut's 8 along its axis, a default finger of half the
  // largest part (the box, 100), a margin of the thread's diameter, 10.
  const tenon::FeatureId bolt_thread{0, 0}, nut_thread{1, 0};
  EXPECT_NEAR(model.ApproachLength(model.Initial(), bolt_thread, nut_thread), 8 + 50 + 10, 1e-6);
}

TEST(BoundedApproach, BarAcrossTheCorridorStillBlocksAndIsNamed) {
  const auto ws = TestData("bar-across-bolt-corridor.yaml");
  const ta::GeometricModel model(ws);
  const tp::PlanResult r = PlanWithGeometry(ws, model);
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("bolt.thread is not accessible"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("blocked by bar"), std::string::npos) << r.explanation;
}

TEST(BoundedApproach, TheGrippersFingerLengthSetsTheCorridor) {
  // The bar's underside 65 above the bolt's end. Default fingers (half the
  // bar's 100): a corridor of 8 + 50 + 10 = 68, the bar is in it. Fingers of
  // 40 from the robot section: 58, the bar is past it. Fingers of 60: 78.
  for (const auto& [finger, planned] : {std::pair{std::optional<double>{}, false}, std::pair{std::optional<double>{40.0}, true},
                                        std::pair{std::optional<double>{60.0}, false}}) {
    const auto ws = BoltWithBarAt(40 + 65 + 5, finger);
    const ta::GeometricModel model(ws);
    const tp::PlanResult r = PlanWithGeometry(ws, model);
    EXPECT_EQ(r.status, planned ? tp::PlanStatus::kPlanned : tp::PlanStatus::kInfeasible)
        << (finger ? *finger : -1.0) << ": " << r.explanation;
  }
}
