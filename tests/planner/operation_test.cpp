// An operation is one unit: a made-up operation registered in one place is
// read by the task language, the rules, the planner and the step's spatial
// relations, with nothing else changed.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "tenon/core/error.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/check.hpp"
#include "tenon/workspace/operation.hpp"

namespace tp = tenon::planner;

namespace {

/// PRESS-FIT X into Y: an interference fit. The pin is at most 2% larger
/// than the hole (never smaller), and the pair is consumed.
class PressFit : public tenon::OperationSpec {
 public:
  std::string_view Name() const override { return "press-fit"; }
  std::string_view Usage() const override { return "press-fit X into Y"; }
  std::vector<std::string_view> Joiners() const override { return {"into"}; }
  std::string_view DescriptionJoiner() const override { return "in"; }
  int Pairs() const override { return 1; }
  bool Insertion() const override { return true; }
  int ConstraintCount() const override { return 2; }
  bool Admits(int k, std::span<const tenon::PairView> pairs, const tenon::Tolerances&,
              std::string* why) const override {
    const tenon::PairView& p = pairs[0];
    if (k == 0) {
      if (p.second->type == tenon::FeatureType::kCylindricalHole && p.first->type == tenon::FeatureType::kCylindricalShaft)
        return true;
      if (why) *why = p.first.Name() + " and " + p.second.Name() + " are not a shaft and a hole";
      return false;
    }
    const double interference = p.first->diameter - p.second->diameter;
    if (interference >= 0 && interference <= 0.02 * p.second->diameter) return true;
    if (why) *why = p.first.Name() + " does not press into " + p.second.Name();
    return false;
  }
  bool Consumes(const tenon::Feature&, const tenon::Feature&, const tenon::Tolerances&) const override { return true; }
  tenon::OperatorStructure Structure(std::span<const tenon::PairView>) const override {
    tenon::OperatorStructure s;
    s.operation = *tenon::FindOperation("press-fit");
    return s;
  }
  std::vector<tenon::StructureSlot> Slots(const tenon::OperatorStructure&) const override { return {}; }
  std::string SummaryText(const tenon::OperatorStructure&) const override { return {}; }
  double InsertionDepth(std::span<const tenon::PairView> pairs) const override { return pairs[0].second->depth; }
};

tenon::Operation PressFitOperation() {
  static const tenon::Operation op = tenon::RegisterOperation(std::make_unique<PressFit>());
  return op;
}

const char* kBlock = R"(tenon: 1
objects:
  block:
    size: [4, 4, 2]
    fixed: true
    features:
      loose: {type: cylindrical-hole, diameter: 1.2, depth: 1.5, center: [-1, 0, 1]}
      tight: {type: cylindrical-hole, diameter: 1.0, depth: 1.5, center: [1, 0, 1]}
  pin:
    size: [3, 1.01, 1.01]
    shape: cylinder
    features:
      end: {type: cylindrical-shaft, diameter: 1.01, height: 3, center: [-1.5, 0, 0], normal: neg-l-axis}
tasks: [TASK]
)";

tenon::Workspace Load(const std::string& task) {
  std::string text = kBlock;
  text.replace(text.find("TASK"), 4, task);
  return tenon::ParseWorkspace(text, "press.yaml");
}

}  // namespace

TEST(Operation, MadeUpOperationRegisteredInOnePlacePlans) {
  const tenon::Operation op = PressFitOperation();
  EXPECT_EQ(tenon::ToString(op), "press-fit");
  EXPECT_EQ(tenon::FindOperation("press-fit"), op);
  const tenon::Workspace ws = Load("press-fit pin into block");
  ASSERT_EQ(ws.tasks.size(), 1u);
  EXPECT_EQ(ws.tasks[0].operation, op);
  EXPECT_EQ(ws.tasks[0].text, "press-fit pin into block");
  const tp::PlanResult r = tp::Plan(ws, {.trace = true});
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  // The loose hole is rejected by the operation's own constraint; the tight
  // one takes the pin.
  ASSERT_EQ(r.goals[0].mating_names.size(), 1u);
  EXPECT_EQ(r.goals[0].mating_names[0].first, "pin.end");
  EXPECT_EQ(r.goals[0].mating_names[0].second, "block.tight");
  EXPECT_EQ(r.goals[0].alternatives, 0);
  EXPECT_EQ(r.goals[0].description, "(press-fit feature end of pin in feature tight of block)");
  EXPECT_TRUE(std::any_of(r.trace.begin(), r.trace.end(), [](const std::string& l) {
    return l.find("(1 of 2 pairings pass the operation constraints)") != std::string::npos;
  }));
}

TEST(Operation, MadeUpOperationExplainsWhyNoPairPasses) {
  PressFitOperation();
  std::string text = kBlock;
  text.replace(text.find("diameter: 1.01"), 14, "diameter: 0.90");
  text.replace(text.find("TASK"), 4, "press-fit pin into block");
  const tp::PlanResult r = tp::Plan(tenon::ParseWorkspace(text, "press.yaml"), {});
  EXPECT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("PRESS-FIT constraints"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("pin.end does not press into block.loose"), std::string::npos) << r.explanation;
}

TEST(Operation, MadeUpOperationGivesTheSection47Relations) {
  const tenon::OperationSpec& spec = tenon::Spec(PressFitOperation());
  const tenon::Workspace ws = Load("press-fit pin into block");
  const tenon::PairView pair{{&ws.objects[1].features[0], "pin", 0}, {&ws.objects[0].features[1], "block", 0}};
  const std::vector<tenon::Relation> relations = spec.SpatialRelations({&pair, 1});
  ASSERT_EQ(relations.size(), 3u);
  EXPECT_EQ(relations[0].predicate, tenon::Predicate::kOpposed);
  EXPECT_EQ(relations[0].args[0].object, "pin");
  EXPECT_EQ(relations[0].args[1].feature, "tight");
  EXPECT_EQ(relations[2].predicate, tenon::Predicate::kOnPlane);
  EXPECT_DOUBLE_EQ(relations[2].offset, -1.5);  // the hole's depth below its opening
}

TEST(Operation, TaskLanguageListsRegisteredOperationsAndRejectsUnknownOnes) {
  PressFitOperation();
  try {
    Load("glue pin onto block");
    FAIL() << "an unknown verb loaded";
  } catch (const tenon::InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown operation `glue`"), std::string::npos) << what;
    EXPECT_NE(what.find("`press-fit X into Y`"), std::string::npos) << what;
  }
  EXPECT_THROW(tenon::RegisterOperation(std::make_unique<PressFit>()), tenon::InvalidArgument);
  EXPECT_THROW(tenon::Spec(static_cast<tenon::Operation>(1000)), tenon::InvalidArgument);
}

TEST(Plan, WorkspaceBuiltInCodeIsCheckedAndEveryProblemNamed) {
  tenon::Workspace ws = Load("fit pin into block");
  ws.tasks[0].second = "bench";                                  // no such object
  ws.objects[0].features[0].normal = Eigen::Vector3d::Zero();    // no direction
  ws.objects[0].features[1].adjacent.push_back("nowhere");      // no such feature
  ws.order.push_back({0, 6});
  try {
    tp::Plan(ws, {});
    FAIL() << "planned an unchecked workspace";
  } catch (const tenon::InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.diagnostics().size(), 4u) << what;
    EXPECT_NE(what.find("task 0 (`fit pin into block`): no object named `bench`"), std::string::npos) << what;
    EXPECT_NE(what.find("feature block.loose: the normal is not a finite unit vector"), std::string::npos) << what;
    EXPECT_NE(what.find("adjacent names `nowhere`, which is no feature of block"), std::string::npos) << what;
    EXPECT_NE(what.find("order: (0, 6) needs two different task indices 0..0"), std::string::npos) << what;
  }
}

TEST(Plan, LoadedExamplesPassTheWorkspaceCheck) {
  for (const char* name : {"huber.yaml", "arbib.yaml", "torras.yaml", "peg-in-block.yaml"}) {
    const tenon::Workspace ws = tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/" + name);
    EXPECT_TRUE(tenon::CheckWorkspace(ws).empty()) << name;
  }
}
