// Faults files: what is accepted, and every rejection located.

#include <gtest/gtest.h>

#include "tenon/core/error.hpp"
#include "tenon/execution/faults.hpp"

namespace tenon::execution {
namespace {

FaultScope Scope() {
  FaultScope s;
  s.commands = {{"grasp", "oppose", "align-point", "approach", "place", "insert", "release", "retreat"},
                {"grasp", "oppose", "approach", "place", "thread", "release", "retreat"}};
  s.features = {"part-a.a1", "part-a.a3", "part-b.b1"};
  return s;
}

/// The diagnostics of a rejected file.
std::vector<Diagnostic> Rejected(const std::string& yaml) {
  try {
    ParseFaults(yaml, "f.yaml", Scope());
  } catch (const InvalidInput& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return {};
}

TEST(Faults, ParsesEveryKindWithItsParameters) {
  const auto faults = ParseFaults(
      "- {step: 1, command: insert, fault: jam}\n"
      "- {step: 1, command: insert, fault: jam, persistent: true, feature: part-a.a3}\n"
      "- {step: 2, command: move, fault: drop}\n"
      "- {step: 2, command: grasp, fault: slip}\n"
      "- {step: 2, command: path, fault: obstacle, object: box, pose: {position: [1, 2, 3]}}\n"
      "- {step: 1, fault: blocked-feature, feature: part-b.b1}\n"
      "- {step: 2, command: thread, fault: cross-thread}\n",
      "f.yaml", Scope());
  ASSERT_EQ(faults.size(), 7u);
  EXPECT_EQ(faults[0].kind, FaultKind::kJam);
  EXPECT_FALSE(faults[0].persistent);
  EXPECT_TRUE(faults[1].persistent);
  EXPECT_EQ(faults[1].feature, "part-a.a3");
  EXPECT_EQ(faults[2].kind, FaultKind::kDrop);
  EXPECT_EQ(faults[3].kind, FaultKind::kSlip);
  EXPECT_EQ(faults[4].object, "box");
  ASSERT_TRUE(faults[4].pose);
  EXPECT_DOUBLE_EQ(faults[4].pose->translation().y(), 2);
  EXPECT_EQ(faults[5].kind, FaultKind::kBlockedFeature);
  EXPECT_EQ(faults[6].kind, FaultKind::kCrossThread);
  EXPECT_EQ(faults[6].location.line, 7);
  EXPECT_TRUE(ParseFaults("", "f.yaml", Scope()).empty());
}

TEST(Faults, AStepThatDoesNotExistIsLocated) {
  const auto d = Rejected("- {step: 1, command: insert, fault: jam}\n- {step: 9, command: insert, fault: jam}\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].location.file, "f.yaml");
  EXPECT_EQ(d[0].location.line, 2);
  EXPECT_EQ(d[0].location.column, 10);
  EXPECT_NE(d[0].message.find("step 9 does not exist: the plan has 2 steps"), std::string::npos) << d[0].message;
}

TEST(Faults, ACommandTheStepDoesNotHaveIsLocated) {
  const auto d = Rejected("- {step: 2, command: insert, fault: jam}\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].location.line, 1);
  EXPECT_EQ(d[0].location.column, 22);
  EXPECT_NE(d[0].message.find("step 2 has no command `insert`"), std::string::npos) << d[0].message;
}

TEST(Faults, AnUnknownFaultIsLocated) {
  const auto d = Rejected("- step: 1\n  command: insert\n  fault: melt\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].location.line, 3);
  EXPECT_EQ(d[0].location.column, 10);
  EXPECT_NE(d[0].message.find("unknown fault `melt`"), std::string::npos);
}

TEST(Faults, EveryProblemIsReportedTogether) {
  const auto d = Rejected(
      "- {step: 1, command: grasp, fault: jam}\n"     // jam does not strike a grasp
      "- {step: 0, command: grasp, fault: slip}\n"    // no step 0
      "- {step: 1, command: grasp, fault: slip, colour: red}\n"
      "- {step: 1, fault: blocked-feature, feature: part-z.z9}\n"
      "- {step: 1, fault: blocked-feature}\n"
      "- [1, 2]\n");
  ASSERT_EQ(d.size(), 6u);
  EXPECT_NE(d[0].message.find("cannot strike `grasp`"), std::string::npos) << d[0].message;
  EXPECT_NE(d[1].message.find("whole number >= 1"), std::string::npos) << d[1].message;
  EXPECT_NE(d[2].message.find("unknown key `colour`"), std::string::npos) << d[2].message;
  EXPECT_NE(d[3].message.find("no feature `part-z.z9`"), std::string::npos) << d[3].message;
  EXPECT_NE(d[4].message.find("needs `feature"), std::string::npos) << d[4].message;
  EXPECT_NE(d[5].message.find("is a mapping"), std::string::npos) << d[5].message;
  for (int i = 0; i < 6; ++i) EXPECT_EQ(d[static_cast<std::size_t>(i)].location.line, i + 1);
}

TEST(Faults, AYamlErrorIsLocated) {
  const auto d = Rejected("- {step: 1, command: insert\n- fault: jam\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_GT(d[0].location.line, 0);
  EXPECT_NE(d[0].message.find("YAML"), std::string::npos);
  const auto top = Rejected("step: 1\n");
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NE(top[0].message.find("a list of faults"), std::string::npos);
}

}  // namespace
}  // namespace tenon::execution
