// `tenon view`: the plan as one self-contained HTML page (docs/cli.md): the
// parts as solids at each step, a step slider, the mating features of the
// step highlighted, the moving part's approach along its axis animated,
// the grasp's fingers and the approach path, blocked features in red with
// their blockers, the freedom left at the moving part (an arrow per free
// translation, an arc per free rotation), names on hover. three.js (from the npm registry, pinned
// by viewer/package-lock.json) and viewer/viewer.js are inlined when the
// command is built (viewer/embed.cmake), so the page opens offline.

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <set>
#include <string>

#include "commands.hpp"
#include "scene.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/workspace/loader.hpp"
#include "viewer_assets.hpp"

namespace tenon::cli {

namespace {

using Json = nlohmann::ordered_json;

/// Coordinates to a micrometre of the file's unit (or what it is): short,
/// and solver round-off reads as 0.
double R(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}

Json Vec(const Eigen::Vector3d& v) { return Json::array({R(v.x()), R(v.y()), R(v.z())}); }

/// Column-major, as three.js's Matrix4.fromArray reads it.
Json Matrix(const kinematics::Pose& pose) {
  Json m = Json::array();
  const Eigen::Matrix4d a = pose.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m.push_back(R(a(r, c)));
  return m;
}

std::string FeatureName(const Workspace& ws, FeatureId id) {
  const Object& o = ws.objects[static_cast<std::size_t>(id.object)];
  return o.name + "." + o.features[static_cast<std::size_t>(id.feature)].name;
}

bool SamePose(const kinematics::Pose& a, const kinematics::Pose& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-9;
}

Json PartsJson(const Workspace& ws, const PlanScene& scene) {
  Json parts = Json::array();
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    const Object& obj = ws.objects[o];
    Json positions = Json::array(), indices = Json::array();
    int base = 0;
    for (const geometry::TriangleMesh& mesh : scene.solids[o]) {
      for (const Eigen::Vector3d& v : mesh.vertices)
        for (int i = 0; i < 3; ++i) positions.push_back(R(v[i]));
      for (const auto& t : mesh.triangles)
        for (int i : t) indices.push_back(base + i);
      base += static_cast<int>(mesh.vertices.size());
    }
    Json features = Json::array();
    for (const Feature& f : obj.features) {
      const FeatureTypeTraits& info = Traits(f.type);
      features.push_back({{"name", f.name},
                          {"type", std::string(info.name)},
                          {"hollow", info.hollow || (f.type == FeatureType::kThread && f.internal)},
                          {"rectangular", info.rectangular},
                          {"center", Vec(f.center)},
                          {"normal", Vec(f.normal.normalized())},
                          {"diameter", R(f.diameter)},
                          {"depth", R(f.depth)},
                          {"length", R(f.length)},
                          {"width", R(f.width)},
                          {"height", R(f.height)}});
    }
    const Eigen::AlignedBox3d& box = scene.boxes[o];
    parts.push_back({{"name", obj.name},
                     {"fixed", obj.fixed},
                     {"positions", positions},
                     {"indices", indices},
                     {"box", Json::array({Vec(box.min()), Vec(box.max())})},
                     {"features", features}});
  }
  return parts;
}

/// The freedom the step's relations leave its moving part (the commands'
/// `dof` and `free_motions`, section 4.7), each motion with its axis, for
/// the page to draw: the refined step's relations solved again from the
/// scene's poses of the step (moving part free, stationary part held) by
/// commands::SolveStepRelations, the solve of commands::Refine, so that the
/// axes are those of the scene drawn; directions and points in the moving
/// part's frame, so that they move with it along its approach. `dof` is the commands' count, which the
/// motions' count matches (the test checks it).
Json FreedomJson(const Workspace& ws, const commands::Step& step, const assembly::AssemblyState& state) {
  const int mover = ws.ObjectIndex(step.moving), holder = ws.ObjectIndex(step.stationary);
  Json freedom = {{"part", step.moving}, {"dof", step.dof}, {"motions", Json::array()}};
  if (mover < 0 || holder < 0 || step.relations.empty()) return freedom;
  const kinematics::Pose& world_T_m = state.world_T_object[static_cast<std::size_t>(mover)];
  const commands::RelationSolution solved = commands::SolveStepRelations(
      ws, mover, world_T_m, holder, state.world_T_object[static_cast<std::size_t>(holder)], step.relations);
  if (!solved.ok) return freedom;
  const kinematics::Pose m_T_world = world_T_m.inverse();
  for (const solver::FreeMotion& f : solved.free_motions) {
    const char* kind = f.kind == solver::MotionKind::kRotation ? "rotation"
                       : f.kind == solver::MotionKind::kScrew  ? "screw"
                                                               : "translation";
    Json motion = {{"kind", kind}, {"direction", Vec((m_T_world.linear() * f.direction).normalized())}};
    if (f.kind != solver::MotionKind::kTranslation) motion["point"] = Vec(m_T_world * f.point);
    if (f.kind == solver::MotionKind::kScrew) motion["pitch"] = R(f.pitch);
    motion["description"] = f.description;
    freedom["motions"].push_back(motion);
  }
  return freedom;
}

}  // namespace

int View(const Options& options) {
  const Workspace ws = LoadInput(options);
  if (!HaveViewerAssets())
    throw std::runtime_error("this tenon was built without three.js: scripts/setup.sh installs it (npm ci into "
                             "build/viewer) before building");
  const assembly::GeometricModel model(ws);
  const PlanScene scene = BuildScene(ws, model, options);
  const planner::PlanResult& plan = scene.plan;
  const bool planned = plan.status == planner::PlanStatus::kPlanned;
  std::optional<commands::Refinement> refined;
  if (planned) refined = commands::Refine(ws, plan);

  // The features the plan mates, step by step: a blocked one among those
  // still to come is drawn red at each step.
  std::vector<std::vector<FeatureId>> receiving;  // per step
  for (int t : plan.sequence) {
    receiving.emplace_back();
    for (const MatingPair& p : plan.goals[static_cast<std::size_t>(t)].mating) receiving.back().push_back(p.second);
  }

  Json steps = Json::array();
  for (std::size_t k = 0; k < scene.states.size(); ++k) {
    const assembly::AssemblyState& state = scene.states[k];
    Json poses = Json::array();
    for (const auto& p : state.world_T_object) poses.push_back(Matrix(p));
    Json step = {{"poses", poses}};
    if (k == 0) {
      step["label"] = planned ? "the bench: nothing mated yet" : "the bench; " + plan.explanation;
    } else {
      const int t = plan.sequence[k - 1];
      const planner::GoalChoice& goal = plan.goals[static_cast<std::size_t>(t)];
      step["label"] = std::to_string(k) + ". " + goal.instruction;
      step["task"] = t + 1;
      Json mating = Json::array();
      for (const MatingPair& p : goal.mating) mating.push_back({FeatureName(ws, p.first), FeatureName(ws, p.second)});
      step["mating"] = mating;
      // What moved in this step, and along which axis it came: out of the
      // first receiving feature's mouth, its normal in the workspace.
      Json moving = Json::array();
      double reach = 0;
      for (std::size_t o = 0; o < ws.objects.size(); ++o) {
        if (SamePose(state.world_T_object[o], scene.states[k - 1].world_T_object[o])) continue;
        moving.push_back(ws.objects[o].name);
        reach = std::max(reach, scene.boxes[o].sizes().maxCoeff());
      }
      step["moving"] = moving;
      const FeatureId r = goal.mating.front().second;
      const Feature& rf = ws.objects[static_cast<std::size_t>(r.object)].features[static_cast<std::size_t>(r.feature)];
      const Eigen::Vector3d axis = (state.world_T_object[static_cast<std::size_t>(r.object)].linear() * rf.normal).normalized();
      step["approach"] = {{"direction", Vec(axis)}, {"distance", R(1.2 * reach)}};
      // The grasp of the refined step: where the fingers touch the carried
      // part, in that part's frame (they move with it).
      if (refined && refined->ok && k - 1 < refined->steps.size()) {
        const commands::Step& s = refined->steps[k - 1];
        for (const commands::Command& c : s.commands) {
          if (c.command != "grasp" || !c.grasp) continue;
          const int carried = ws.ObjectIndex(s.moving);
          const kinematics::Pose pick = scene.states[k - 1].world_T_object[static_cast<std::size_t>(carried)];
          Json fingers = Json::array();
          for (const auto& contact : c.grasp->features) fingers.push_back({{"feature", contact.feature}, {"at", Vec(pick.inverse() * contact.position)}});
          step["grasp"] = {{"part", s.moving}, {"fingers", fingers}, {"opening", R(c.grasp->opening)}};
        }
        step["freedom"] = FreedomJson(ws, s, state);
      }
    }
    // Blocked: the receiving features of the steps still to come.
    Json blocked = Json::array();
    std::set<FeatureId> seen;
    for (std::size_t j = k; j < receiving.size(); ++j)
      for (const FeatureId& id : receiving[j]) {
        if (!seen.insert(id).second) continue;
        const geometry::AccessResult a = model.Check(state, id);
        if (a.status == geometry::AccessStatus::kBlocked)
          blocked.push_back({{"feature", FeatureName(ws, id)}, {"by", a.blocked_by}});
      }
    step["blocked"] = blocked;
    steps.push_back(step);
  }

  Json data = {{"file", ws.file},
               {"units", ws.units},
               {"status", planner::ToString(plan.status)},
               {"explanation", plan.explanation},
               {"parts", PartsJson(ws, scene)},
               {"steps", steps}};
  const std::string out_path = options.output.empty() ? "plan.html" : options.output;
  WriteFileAtomically(out_path, ViewerPage(ws.file, data.dump()));
  Diagnose(options, "wrote " + out_path + " at " + std::to_string(static_cast<long>(ElapsedMs())) + " ms");
  if (!planned) std::cerr << planner::ToString(plan.status) << ": " << plan.explanation << "\n";
  return ExitStatus(plan.status);
}

}  // namespace tenon::cli
