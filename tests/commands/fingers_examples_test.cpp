// The paper's examples: every grasp's fingers against the other parts'
// material at the step's final pose, checked on the solid model
// independently of the grasp optimiser and of its clearance test
// (commands::Solids, geometry::BoxMaterial): points sampled in each finger
// box, each asked of geometry::PartGeometry::IsMaterial of every other part
// of the subassembly the step forms, the parts placed as the planner's
// geometric model executes the plan (assembly::GeometricModel::Execute),
// not as the refinement's bench holds them.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "commands_test_support.hpp"
#include "tenon/assembly/geometric_model.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::commands {
namespace {

struct Hit {
  int step = 0;             ///< 1-based
  std::string finger_part;  ///< the part held
  std::string other;        ///< the part whose material is inside a finger
};

struct Checked {
  Refinement refinement;
  std::vector<Hit> hits;
  int fingers = 0;  ///< finger boxes checked
  int samples = 0;  ///< material tests made
};

/// Plans `file`, refines it with `options`, and checks every grasp's
/// fingers: an n x n x n grid of cell centres in each finger box (none on
/// its surface, so a finger resting flush on a face is not a hit).
Checked CheckExample(const std::string& file, const Options& options, int n = 8) {
  Checked out;
  const Workspace ws = LoadWorkspace(file);
  const planner::PlanResult plan = PlanIt(ws);
  out.refinement = Refine(ws, plan, options);
  if (!out.refinement.ok) return out;
  std::vector<geometry::PartGeometry> parts;
  for (const Object& o : ws.objects) parts.push_back(geometry::PartGeometry::FromObject(o));
  const assembly::GeometricModel model(ws);
  assembly::AssemblyState state = model.Initial();
  for (std::size_t k = 0; k < plan.sequence.size(); ++k) {
    const int t = plan.sequence[k];
    model.Execute(state, t, plan.network.Goal(t).subgoals.front(), plan.goals[static_cast<std::size_t>(t)].mating);
    const Step& step = out.refinement.steps.at(k);
    const int mover = ws.ObjectIndex(step.moving);
    // The fingers in the moving part's frame (they hold it), then in the
    // planner's world at the end of the step.
    const kinematics::Pose world_T_mover = state.world_T_object[static_cast<std::size_t>(mover)];
    const kinematics::Pose planner_T_commands = world_T_mover * step.world_T_moving.inverse(Eigen::Isometry);
    for (const Command& c : step.commands) {
      if (c.command != "grasp" || !c.grasp) continue;
      EXPECT_EQ(c.grasp->fingers.size(), 2u);
      for (const Box& finger : c.grasp->fingers) {
        ++out.fingers;
        const kinematics::Pose world_T_box = planner_T_commands * finger.world_T_box;
        for (std::size_t o = 0; o < ws.objects.size(); ++o) {
          if (static_cast<int>(o) == mover || state.group[o] != state.group[static_cast<std::size_t>(mover)]) continue;
          const kinematics::Pose part_T_box = state.world_T_object[o].inverse(Eigen::Isometry) * world_T_box;
          bool hit = false;
          for (int i = 0; i < n && !hit; ++i)
            for (int j = 0; j < n && !hit; ++j)
              for (int l = 0; l < n && !hit; ++l) {
                const Eigen::Vector3d u((i + 0.5) / n * 2 - 1, (j + 0.5) / n * 2 - 1, (l + 0.5) / n * 2 - 1);
                ++out.samples;
                hit = parts[o].IsMaterial(part_T_box * Eigen::Vector3d(u.cwiseProduct(finger.half)));
              }
          if (hit) out.hits.push_back({static_cast<int>(k) + 1, step.moving, ws.objects[o].name});
        }
      }
    }
  }
  return out;
}

std::string Describe(const std::vector<Hit>& hits) {
  std::string s;
  for (const Hit& h : hits) s += "step " + std::to_string(h.step) + ": a finger on " + h.finger_part + " meets " + h.other + "\n";
  return s;
}

// With the default options: the fingers' clearance is on.
TEST(FingersOnTheExamples, HubersGraspsAreClearOfTheOtherPartsMaterial) {
  const Checked c = CheckExample(std::string(TENON_SOURCE_DIR) + "/examples/huber.yaml", Options{});
  ASSERT_TRUE(c.refinement.ok) << c.refinement.reason;
  EXPECT_EQ(c.fingers, 6);  // two per step
  EXPECT_TRUE(c.hits.empty()) << Describe(c.hits);
}

TEST(FingersOnTheExamples, ArbibsGraspsAreClearOfTheOtherPartsMaterial) {
  const Checked c = CheckExample(std::string(TENON_SOURCE_DIR) + "/examples/arbib.yaml", Options{});
  ASSERT_TRUE(c.refinement.ok) << c.refinement.reason;
  EXPECT_EQ(c.fingers, 4);
  EXPECT_TRUE(c.hits.empty()) << Describe(c.hits);
}

// Torras's bars J and K have their pegs standing out of the bar, so the
// bar is material above the plate and the fingers on J2 and K2 stay out of
// part-h and part-i.
TEST(FingersOnTheExamples, TorrassGraspsAreClearOfTheOtherPartsMaterial) {
  const Checked c = CheckExample(std::string(TENON_SOURCE_DIR) + "/examples/torras.yaml", Options{});
  ASSERT_TRUE(c.refinement.ok) << c.refinement.reason;
  EXPECT_EQ(c.fingers, 6);
  EXPECT_TRUE(c.hits.empty()) << Describe(c.hits);
}

}  // namespace
}  // namespace tenon::commands
