// Golden tests: the paper's three traces (Appendix D), every number and
// choice in docs/paper-reproduction.md, from the example files and
// the general mechanism.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "tenon/workspace/loader.hpp"
#include "tenon/planner/database.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/planner/rulebase.hpp"

namespace tp = tenon::planner;

namespace {

tenon::Workspace Load(const std::string& name) {
  return tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/" + name);
}

/// The paper-style text of a feature-level node (the network does not hold it).
std::string Text(const tp::PlanResult& r, int c, const tenon::Workspace& ws) {
  return tp::Describe(r.network.nodes[static_cast<std::size_t>(c)], tp::Database(ws));
}

/// Confidence of the feature-level subgoal described as `text` of task `t`.
double Confidence(const tp::PlanResult& r, int t, const std::string& text, const tenon::Workspace& ws) {
  for (int c : r.network.Candidates(t))
    if (Text(r, c, ws) == text)
      return r.network.nodes[static_cast<std::size_t>(c)].confidence;
  ADD_FAILURE() << "no candidate " << text << " for task " << t + 1;
  return -1;
}

std::size_t CandidateCount(const tp::PlanResult& r, int t) { return r.network.Candidates(t).size(); }

std::vector<std::pair<std::string, std::string>> Mating(const tp::PlanResult& r, int t) {
  return r.goals[static_cast<std::size_t>(t)].mating_names;
}

bool TraceHas(const tp::PlanResult& r, const std::string& text) {
  return std::any_of(r.trace.begin(), r.trace.end(),
                     [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

}  // namespace

TEST(PlannerGolden, HuberCandidatesConfidencesAndPlan) {
  const auto ws = Load("huber.yaml");
  tp::FixedAnswerer yes(true);
  tp::PlanOptions options;
  options.answerer = &yes;
  options.trace = true;
  const tp::PlanResult r = tp::Plan(ws, options);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(CandidateCount(r, 0), 3u);
  EXPECT_EQ(CandidateCount(r, 1), 1u);
  EXPECT_EQ(CandidateCount(r, 2), 2u);
  EXPECT_TRUE(TraceHas(r, "(3 of 16 pairings pass")) << "16 pairings for fit B into A";
  EXPECT_TRUE(TraceHas(r, "(1 of 12 pairings pass")) << "12 pairings for thread C with A";
  const std::string b1 = "(fit feature b1 of part-b in feature a3 of part-a)";
  const std::string b2 = "(fit feature b2 of part-b in feature a3 of part-a)";
  const std::string b4 = "(fit feature b4 of part-b in feature a3 of part-a)";
  EXPECT_NEAR(Confidence(r, 0, b1, ws), 0.833333, 1e-4);
  EXPECT_NEAR(Confidence(r, 0, b2, ws), 0.083333, 1e-4);
  EXPECT_NEAR(Confidence(r, 0, b4, ws), 0.083333, 1e-4);
  // Closeness of fit alone: 0.6667 / 0.1667 / 0.1667, then the distinguishing feature.
  EXPECT_TRUE(TraceHas(r, b1 + "  0.666667"));
  EXPECT_TRUE(TraceHas(r, b2 + "  0.166667"));
  EXPECT_NEAR(Confidence(r, 1, "(thread feature c2 of part-c with feature a4 of part-a)", ws), 1.0, 1e-4);
  EXPECT_NEAR(Confidence(r, 2, "(thread feature d2 of part-d with feature b3 of part-b)", ws), 0.5, 1e-4);
  EXPECT_NEAR(Confidence(r, 2, "(thread feature d4 of part-d with feature b3 of part-b)", ws), 0.5, 1e-4);
  // The sensor finds the flanges and grooves, and the lip of D1.
  EXPECT_TRUE(TraceHas(r, "reveals part-a.a5 (rectangular-face, flange)"));
  EXPECT_TRUE(TraceHas(r, "reveals part-b.b5 (semi-cylindrical-depression, groove)"));
  EXPECT_TRUE(TraceHas(r, "reveals part-d.d5 (cylindrical-surface, lip)"));
  // D2 and D4 are not symmetric once the lip is known: neither is deferred by symmetry.
  EXPECT_FALSE(TraceHas(r, "(thread feature d2 of part-d with feature b3 of part-b) is being moved"));
  using P = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(Mating(r, 0), (P{{"part-b.b1", "part-a.a3"}}));
  EXPECT_EQ(Mating(r, 1), (P{{"part-c.c2", "part-a.a4"}}));
  EXPECT_EQ(Mating(r, 2), (P{{"part-d.d4", "part-b.b3"}}));
  EXPECT_EQ(r.sequence, (std::vector<int>{0, 1, 2}));
  // The one question of the paper: is A4 accessible after B1 goes into A3?
  ASSERT_EQ(r.questions.size(), 1u);
  EXPECT_NE(r.questions[0].text.find("part-a.a4"), std::string::npos);
  EXPECT_NE(r.questions[0].text.find("(fit feature b1 of part-b in feature a3 of part-a)"), std::string::npos);
  EXPECT_TRUE(TraceHas(r, "(ACCESSIBLE part-a.a4) is propagated forward"));
  // Figure 5's angle of rotation: 180 degrees to line up flanges and grooves.
  EXPECT_DOUBLE_EQ(r.goals[0].op.angle_of_rotation, 180);
}

TEST(PlannerGolden, HuberUnansweredQuestionIsUndecided) {
  const auto ws = Load("huber.yaml");
  const tp::PlanResult r = tp::Plan(ws, {});
  EXPECT_EQ(r.status, tp::PlanStatus::kUndecided);
  EXPECT_NE(r.explanation.find("part-a.a4"), std::string::npos);
}

TEST(PlannerGolden, HuberAnswerNoIsInfeasibleAndNamesTheFeature) {
  const auto ws = Load("huber.yaml");
  tp::FixedAnswerer no(false);
  tp::PlanOptions options;
  options.answerer = &no;
  const tp::PlanResult r = tp::Plan(ws, options);
  EXPECT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("part-a.a4"), std::string::npos) << r.explanation;
}

TEST(PlannerGolden, ArbibSymmetryDefersAndPropagationRejectsE3) {
  const auto ws = Load("arbib.yaml");
  tp::PlanOptions options;
  options.trace = true;
  const tp::PlanResult r = tp::Plan(ws, options);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(CandidateCount(r, 0), 4u);
  EXPECT_EQ(CandidateCount(r, 1), 4u);
  for (int t = 0; t < 2; ++t)
    for (int c : r.network.Candidates(t))
      EXPECT_NEAR(r.network.nodes[static_cast<std::size_t>(c)].confidence, 0.25, 1e-4);
  EXPECT_FALSE(TraceHas(r, "Heuristic closeness-of-fit applies")) << "a promotion of all changes nothing";
  EXPECT_TRUE(TraceHas(r, "(fit feature g3 of part-g in feature e2 of part-e) is being moved to the list of choice points"));
  EXPECT_TRUE(TraceHas(r, "symmetrical alternative in (fit feature f3 of part-f in feature e3 of part-e)"));
  using P = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(Mating(r, 0), (P{{"part-f.f3", "part-e.e2"}}));
  EXPECT_EQ(Mating(r, 1), (P{{"part-g.g3", "part-e.e3"}}));
  // F3-E3 is tried first and rejected: it consumes E3, which G3 needs.
  ASSERT_GE(r.attempts.size(), 3u);
  EXPECT_EQ(r.attempts[0].description, "(fit feature g3 of part-g in feature e3 of part-e)");
  EXPECT_EQ(r.attempts[1].description, "(fit feature f3 of part-f in feature e3 of part-e)");
  EXPECT_FALSE(r.attempts[1].accepted);
  EXPECT_EQ(r.attempts[1].conflict, "part-e.e3");
  EXPECT_EQ(r.attempts[2].description, "(fit feature f3 of part-f in feature e2 of part-e)");
  EXPECT_TRUE(r.attempts[2].accepted);
  EXPECT_TRUE(TraceHas(r, "feature part-e.e3 will be eliminated"));
  EXPECT_TRUE(r.questions.empty());
}

TEST(PlannerGolden, TorrasConfidencesSymmetryClassesAndAlternatives) {
  const auto ws = Load("torras.yaml");
  for (auto strategy : {tp::SearchStrategy::kConflictDirected, tp::SearchStrategy::kChronological}) {
    tp::PlanOptions options;
    options.search = strategy;
    options.trace = true;
    const tp::PlanResult r = tp::Plan(ws, options);
    ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
    EXPECT_EQ(CandidateCount(r, 0), 5u);
    EXPECT_EQ(CandidateCount(r, 1), 16u);
    EXPECT_EQ(CandidateCount(r, 2), 16u);
    for (int c : r.network.Candidates(0))
      EXPECT_NEAR(r.network.nodes[static_cast<std::size_t>(c)].confidence, 0.2, 1e-4);
    for (int t = 1; t < 3; ++t) {
      int with_h2 = 0, without = 0;
      for (int c : r.network.Candidates(t)) {
        const auto& node = r.network.nodes[static_cast<std::size_t>(c)];
        const std::string text = Text(r, c, ws);
        const bool h2 = text.find("feature h2 ") != std::string::npos;
        EXPECT_NEAR(node.confidence, h2 ? 0.03125 : 0.114583, 1e-4) << text;
        (h2 ? with_h2 : without)++;
      }
      EXPECT_EQ(with_h2, 10);
      EXPECT_EQ(without, 6);
    }
    using P = std::vector<std::pair<std::string, std::string>>;
    EXPECT_EQ(Mating(r, 0), (P{{"part-i.i1", "part-h.h2"}, {"part-i.i3", "part-h.h7"}}));
    EXPECT_EQ(Mating(r, 1), (P{{"part-j.j3", "part-h.h3"}, {"part-j.j1", "part-h.h4"}}));
    EXPECT_EQ(Mating(r, 2), (P{{"part-k.k3", "part-h.h5"}, {"part-k.k1", "part-h.h6"}}));
    // G2's alternatives, in the paper's order, until one holds.
    std::vector<std::string> tried;
    for (const auto& a : r.attempts)
      if (a.task == 1) tried.push_back(a.description);
    const std::vector<std::string> expected = {
        "(double-insert feature j3 of part-j in feature h5 of part-h and feature j1 in feature h6)",
        "(double-insert feature j1 of part-j in feature h5 of part-h and feature j3 in feature h6)",
        "(double-insert feature j3 of part-j in feature h4 of part-h and feature j1 in feature h5)",
        "(double-insert feature j1 of part-j in feature h4 of part-h and feature j3 in feature h5)",
        "(double-insert feature j3 of part-j in feature h3 of part-h and feature j1 in feature h4)",
    };
    EXPECT_EQ(tried, expected);
    // Symmetry keeps H7 for I, and one of each class for J.
    EXPECT_TRUE(TraceHas(r, "symmetrical alternative in (double-insert feature i1 of part-i in feature h2 of part-h and feature i3 in feature h7)"));
    EXPECT_TRUE(TraceHas(r, "symmetrical alternative in (double-insert feature j3 of part-j in feature h2 of part-h and feature j1 in feature h7)"));
    EXPECT_TRUE(TraceHas(r, "(ACCESSIBLE part-h.h5) is propagated forward from goal (double-insert feature k3"));
  }
}

TEST(PlannerGolden, ThreadWhosePitchMatchesNothingSaysSo) {
  auto ws = Load("huber.yaml");
  // Give A4 a pitch that C2 does not have.
  ws.objects[0].features[3].pitch = 0.4;
  const tp::PlanResult r = tp::Plan(ws, {});
  EXPECT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("goal 2"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("pitches of part-c.c2 and part-a.a4 differ"), std::string::npos) << r.explanation;
}

TEST(PlannerGolden, ListOfGoalsNamesEveryGoalAsAppendixD) {
  // Appendix D's "List of Goals" of each example, line for line. The paper
  // prints Arbib's second goal as "(FIT PART-G WITH PART-E)"; the joining
  // word of fit is "in" everywhere else, and that is what is pinned.
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"huber.yaml", {"  1 : (FIT PART-B IN PART-A)", "  2 : (THREAD PART-C WITH PART-A)", "  3 : (THREAD PART-D WITH PART-B)"}},
      {"arbib.yaml", {"  1 : (FIT PART-F IN PART-E)", "  2 : (FIT PART-G IN PART-E)"}},
      {"torras.yaml",
       {"  1 : (DOUBLE-INSERT PART-I IN PART-H)", "  2 : (DOUBLE-INSERT PART-J IN PART-H)",
        "  3 : (DOUBLE-INSERT PART-K IN PART-H)"}},
  };
  for (const auto& [file, goals] : cases) {
    const auto ws = Load(file);
    tp::FixedAnswerer yes(true);
    tp::PlanOptions options;
    options.answerer = &yes;
    options.trace = true;
    const tp::PlanResult r = tp::Plan(ws, options);
    const auto list = std::find(r.trace.begin(), r.trace.end(), "List of Goals");
    ASSERT_NE(list, r.trace.end()) << file;
    ASSERT_GE(static_cast<std::size_t>(r.trace.end() - list), goals.size() + 2) << file;
    for (std::size_t i = 0; i < goals.size(); ++i) EXPECT_EQ(*(list + 1 + static_cast<std::ptrdiff_t>(i)), goals[i]) << file;
    EXPECT_EQ(*(list + 1 + static_cast<std::ptrdiff_t>(goals.size())), "Ordering Constraints") << file;
  }
}
