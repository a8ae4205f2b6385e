// Regression tests of issue 14 for the planner: ties reported (item 4),
// pinned features in the task language (item 4), profile containment for
// the insertions (item 2), and the trace's wording (item 12). The
// workspaces are in tests/data/planner.

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/task_language.hpp"

namespace tp = tenon::planner;

namespace {

tenon::Workspace Data(const std::string& name) {
  return tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/tests/data/planner/" + name);
}

tenon::Workspace Example(const std::string& name) {
  return tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/" + name);
}

tp::PlanResult PlanTraced(const tenon::Workspace& ws) {
  tp::FixedAnswerer yes(true);
  tp::PlanOptions options;
  options.trace = true;
  options.answerer = &yes;
  return tp::Plan(ws, options);
}

bool TraceHas(const tp::PlanResult& r, const std::string& text) {
  return std::any_of(r.trace.begin(), r.trace.end(),
                     [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

using Pairs = std::vector<std::pair<std::string, std::string>>;

}  // namespace

// ---- Ties --------------------------------------------------------------------

TEST(PlannerTies, PenRearEndAndBodyTieAndThePlanSaysSo) {
  const tp::PlanResult r = PlanTraced(Data("pen.yaml"));
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  const tp::GoalChoice& g = r.goals[0];
  // Closeness of fit promotes the rear end and the body (both 3.0 in 3.2)
  // over the tip; nothing else tells them apart.
  EXPECT_EQ(g.mating_names, (Pairs{{"refill.body", "barrel.bore"}}));
  EXPECT_NEAR(g.confidence, 5.0 / 12.0, 1e-9);
  ASSERT_EQ(g.tied_with.size(), 1u);
  EXPECT_EQ(g.tied_with[0], (Pairs{{"refill.rear", "barrel.bore"}}));
  EXPECT_TRUE(TraceHas(r, "Tied at confidence 0.416667 with (fit feature rear of refill in feature bore of barrel)"));
}

TEST(PlannerTies, NoTieNoTiedWith) {
  // Huber's first goal: B1 is well ahead (0.8333 against 0.0833).
  const tp::PlanResult r = PlanTraced(Example("huber.yaml"));
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  EXPECT_TRUE(r.goals[0].tied_with.empty());
  EXPECT_TRUE(r.goals[1].tied_with.empty());
  // Its third: D4 and D2 both at 0.5; the paper's answer (D4) stands, and the tie is said.
  ASSERT_EQ(r.goals[2].tied_with.size(), 1u);
  EXPECT_EQ(r.goals[2].tied_with[0], (Pairs{{"part-d.d2", "part-b.b3"}}));
}

// ---- Pinned features ---------------------------------------------------------

TEST(PlannerPins, TaskLanguageReadsObjectDotFeatureOnEitherSide) {
  const tenon::Task t = tenon::ParseInstruction("fit refill.rear into barrel.bore", {});
  EXPECT_EQ(t.first, "refill");
  EXPECT_EQ(t.first_feature, "rear");
  EXPECT_EQ(t.second, "barrel");
  EXPECT_EQ(t.second_feature, "bore");
  const tenon::Task u = tenon::ParseInstruction("thread nut with bolt.shank", {});
  EXPECT_EQ(u.first_feature, "");
  EXPECT_EQ(u.second_feature, "shank");
  EXPECT_EQ(tenon::InstructionText(t), "fit refill.rear into barrel.bore");
  for (const char* bad : {"fit refill. into barrel", "fit .rear into barrel", "fit refill.rear.x into barrel"})
    EXPECT_THROW(tenon::ParseInstruction(bad, {}), tenon::InvalidInput) << bad;
}

TEST(PlannerPins, PinnedRearEndIsTheChoice) {
  const tp::PlanResult r = PlanTraced(Data("pen-pinned.yaml"));
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.goals[0].mating_names, (Pairs{{"refill.rear", "barrel.bore"}}));
  EXPECT_EQ(r.goals[0].instruction, "fit refill.rear into barrel.bore");
  EXPECT_TRUE(r.goals[0].tied_with.empty());
}

TEST(PlannerPins, EitherSideAloneRestrictsTheCandidates) {
  tenon::Workspace ws = Data("pen.yaml");
  ws.tasks[0].first_feature = "tip";
  tp::PlanResult r = tp::Plan(ws, {});
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.goals[0].mating_names, (Pairs{{"refill.tip", "barrel.bore"}}));
  // Pinned case-insensitively, as task words are matched.
  ws.tasks[0].first_feature = "";
  ws.tasks[0].second_feature = "BORE";
  r = tp::Plan(ws, {});
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.network.Candidates(0).size(), 3u);
}

TEST(PlannerPins, UnknownFeatureIsALocatedError) {
  // The loader rejects pen-unknown-feature.yaml (tests/data/bad/130); a
  // workspace built in C++ is checked by Plan itself.
  EXPECT_THROW(Data("pen-unknown-feature.yaml"), tenon::InvalidInput);
  tenon::Workspace ws = Data("pen.yaml");
  ws.tasks[0].first_feature = "nib";
  try {
    tp::Plan(ws, {});
    FAIL() << "no error for refill.nib";
  } catch (const tenon::InvalidInput& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const tenon::Diagnostic& d = e.diagnostics()[0];
    EXPECT_NE(d.message.find("`nib` is no feature of refill"), std::string::npos) << d.message;
    EXPECT_GT(d.location.line, 0);
    EXPECT_NE(d.location.file.find("pen.yaml"), std::string::npos);
  }
}

TEST(PlannerPins, PinThatNoCandidateUsesIsInfeasibleAndNamed) {
  // The body pinned, and the bore narrowed below it: the candidates that
  // use the pin all fail, and the explanation says the pin was the reason.
  tenon::Workspace ws = Data("pen.yaml");
  ws.tasks[0].first_feature = "body";
  ws.objects[0].features[0].diameter = 2.0;  // the bore now too small for the body
  const tp::PlanResult r = tp::Plan(ws, {});
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("that uses refill.body (pinned by the task)"), std::string::npos) << r.explanation;
}

// ---- Profile containment -----------------------------------------------------

TEST(PlannerProfiles, RoundPinDoesNotPlanIntoANarrowSlot) {
  const tp::PlanResult r = PlanTraced(Data("pin-in-slot.yaml"));
  EXPECT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("peg.pin (a circle of diameter 3) cannot pass plate.slot (a rectangle of 8 x 2)"),
            std::string::npos)
      << r.explanation;
  EXPECT_TRUE(TraceHas(r, "Rejected by profile-containment: (fit feature pin of peg in feature slot of plate)"));
}

TEST(PlannerProfiles, SquareBarDoesNotPlanIntoASlightlyLargerRoundHole) {
  const tp::PlanResult r = PlanTraced(Data("square-bar-in-round-hole.yaml"));
  EXPECT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("its diagonal against the diameter, 14.1421 > 10.5"), std::string::npos)
      << r.explanation;
}

TEST(PlannerProfiles, RectangleInRectangleEitherTurnAndCircleInRectangle) {
  tenon::Workspace ws = Data("pin-in-slot.yaml");
  // The slot widened to 8 x 3.1: the 3 mm pin passes.
  ws.objects[0].features[0].width = 3.1;
  EXPECT_EQ(tp::Plan(ws, {}).status, tp::PlanStatus::kPlanned);
  // A 6 x 2.5 rectangular face into the 8 x 3.1 slot: passes long side along long side.
  tenon::Feature face;
  face.name = "key";
  face.type = tenon::FeatureType::kRectangularFace;
  face.length = 2.5;
  face.width = 6;  // given the other way round: the turn does not matter
  face.normal = Eigen::Vector3d::UnitX();
  ws.objects[1].features = {face};
  EXPECT_EQ(tp::Plan(ws, {}).status, tp::PlanStatus::kPlanned);
  // 6 x 3.5: its shorter side is wider than the slot in every turn.
  ws.objects[1].features[0].length = 3.5;
  const tp::PlanResult r = tp::Plan(ws, {});
  EXPECT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("shorter side, 3.5 > 3.1"), std::string::npos) << r.explanation;
}

TEST(PlannerProfiles, PaperAnswersStandAndTheNearFitIsSaid) {
  // Huber's B1 (3.4 x 1.6, diagonal 3.76) into A3 (3.6) exceeds it by 4.3%,
  // within the file's nearly_equal (5%): admitted, with a note.
  const tp::PlanResult r = PlanTraced(Example("huber.yaml"));
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  EXPECT_EQ(r.network.Candidates(0).size(), 3u);
  EXPECT_TRUE(TraceHas(r, "Admitted by profile-containment: (fit feature b1 of part-b in feature a3 of part-a)"));
  // With a stricter tolerance the same data are rejected: the rule is not
  // special to the example.
  tenon::Workspace strict = Example("huber.yaml");
  strict.tolerances.nearly_equal = 0.01;
  tp::FixedAnswerer yes(true);
  tp::PlanOptions options;
  options.answerer = &yes;
  const tp::PlanResult s = tp::Plan(strict, options);
  EXPECT_EQ(s.network.Candidates(0).size(), 2u);
}

// ---- Wording -----------------------------------------------------------------

TEST(PlannerWording, AfterAGeometricRejectionTheTraceShowsTheNewChoice) {
  // The validator here is a stand-in for the geometric model: it rejects
  // the first plan it sees (the closer-fitting hole h1).
  struct RejectFirst : tp::PlanValidator {
    bool done = false;
    std::optional<tp::Nogood> Check(const std::vector<int>&, const std::vector<int>& choice,
                                    const tp::GoalNetwork&) override {
      if (done) return std::nullopt;
      done = true;
      return tp::Nogood{{{0, choice[0]}}, "h1 is blocked", {}, false, {}};
    }
  } validator;
  tp::PlanOptions options;
  options.trace = true;
  options.validator = &validator;
  const tp::PlanResult r = tp::Plan(Data("bar-across-hole.yaml"), options);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.goals[0].mating_names, (Pairs{{"peg.s", "plate.h2"}}));
  EXPECT_TRUE(TraceHas(r, "The geometric model rejects the tentative plan: h1 is blocked"));
  EXPECT_TRUE(TraceHas(r, "After the geometric model's rejection, the object level goal (fit peg in plate) takes "
                          "(fit feature s of peg in feature h2 of plate) instead of (fit feature s of peg in feature h1 of plate)."));
  EXPECT_TRUE(TraceHas(r, "to avoid the combination of choices the geometric model rejected."));
  EXPECT_FALSE(TraceHas(r, "arose from the constraint propagation")) << "no propagation conflict here";
}

TEST(PlannerOrders, ANogoodOfEveryOrderIsKeptWhenTheSearchAddsAnOrder) {
  // Two tasks; the peg's preferred hole h1 is rejected by a stand-in for the
  // solid model, marked as holding in every order; its other hole h2 is
  // rejected only while task 1 comes first, asking for task 2 before it
  // (as a path blocked by a part task 2 takes away).
  const tenon::Workspace ws = tenon::ParseWorkspace(R"(tenon: 1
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
  base:
    size: [4, 4, 1]
    fixed: true
    pose: {position: [20, 0, 0]}
    features:
      h: {type: cylindrical-hole, diameter: 1.0, depth: 1, center: [0, 0, 0.5]}
  pin:
    size: [2, 1, 1]
    pose: {position: [20, 10, 1]}
    features:
      s: {type: cylindrical-shaft, diameter: 1.0, height: 2, center: [0, 0, -0.5], normal: neg-h-axis}
tasks:
  - fit peg into plate
  - fit pin into base
)", "orders.yaml");
  struct StandIn : tp::PlanValidator {
    int h1_checks = 0;
    std::optional<tp::Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                                    const tp::GoalNetwork& network) override {
      const tenon::MatingPair& m = network.nodes[static_cast<std::size_t>(choice[0])].mating[0];
      if (m.second.feature == 0) {  // plate.h1
        ++h1_checks;
        return tp::Nogood{{{0, choice[0]}}, "goal 1: peg penetrates plate", {}, true, {"peg", "plate"}};
      }
      if (order.front() == 0) return tp::Nogood{{{0, choice[0]}}, "goal 1: in the way: pin", {{1, 0}}, false, {"pin"}};
      return std::nullopt;
    }
  } validator;
  tp::PlanOptions options;
  options.validator = &validator;
  const tp::PlanResult r = tp::Plan(ws, options);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.sequence, (std::vector<int>{1, 0}));
  EXPECT_EQ(r.added_order, (std::vector<std::pair<int, int>>{{1, 0}}));
  EXPECT_EQ(r.goals[0].mating_names, (Pairs{{"peg.s", "plate.h2"}}));
  // h1 was checked once, in the first order: the search in the order it
  // added already knew it (before, h1 was tried and rejected again there).
  EXPECT_EQ(validator.h1_checks, 1);
  EXPECT_EQ(r.stats.rejected_plans, 2);
  ASSERT_EQ(r.added_order_reasons.size(), 1u);
  EXPECT_EQ(r.added_order_reasons[0].goal, 0);
  EXPECT_EQ(r.added_order_reasons[0].mating, (Pairs{{"peg.s", "plate.h2"}}));
  EXPECT_EQ(r.added_order_reasons[0].reason, "goal 1: in the way: pin");
  EXPECT_EQ(r.added_order_reasons[0].obstacles, (std::vector<std::string>{"pin"}));
}

TEST(PlannerWording, SearchStatisticsInWords) {
  const tp::PlanResult r = PlanTraced(Example("torras.yaml"));
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  ASSERT_FALSE(r.trace.empty());
  const std::string& last = r.trace.back();
  EXPECT_EQ(last.rfind("Search: ", 0), 0u) << last;
  EXPECT_NE(last.find(std::to_string(r.stats.steps) + " candidates tried"), std::string::npos) << last;
  EXPECT_NE(last.find("1 execution order tried"), std::string::npos) << last;
  EXPECT_EQ(tp::SearchStatisticsText(tp::SearchStats{1, 1, 1, 0, 1, 2}),
            "1 candidate tried, 1 passed over for a conflict, 1 abandoned after being chosen, "
            "1 conflicting pair of choices found, 2 execution orders tried");
}
