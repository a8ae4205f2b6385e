// The path of a step in JSON and text.

#include "tenon/motion/path_json.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "tenon/core/text.hpp"

namespace tenon::motion {

namespace {

using Json = nlohmann::ordered_json;
constexpr double kPi = 3.14159265358979323846;

/// Degrees, rounded to 1e-6 (the planner's last digits are noise).
double Deg(double rad) {
  const double r = std::round(rad * 180 / kPi * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}
double Clean(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}
Json Joints(const JointVector& q) {
  Json a = Json::array();
  for (int i = 0; i < q.size(); ++i) a.push_back(Deg(q[i]));
  return a;
}
Json PoseJson(const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  const Eigen::Vector3d t = p.translation();
  return {{"position", Json::array({Clean(t.x()), Clean(t.y()), Clean(t.z())})},
          {"rotation", Json::array({Clean(q.w()), Clean(q.x()), Clean(q.y()), Clean(q.z())})}};
}
Json Names(const Workspace& ws, const std::vector<int>& obstacles) {
  Json a = Json::array();
  for (int o : obstacles) a.push_back(ObstacleNames(ws, {o}));
  return a;
}

}  // namespace

std::string PathJson(const Workspace& ws, const StepPath& path) {
  Json out = Json::object();
  Json reach = Json::array();
  for (std::size_t i = 0; i < path.grasps.size(); ++i) {
    const GraspTry& g = path.grasps[i];
    Json j = {{"grasp", g.label}, {"reachable", g.reachable}};
    if (!g.reachable) j["reason"] = g.reason;
    if (g.reachable) j["pose"] = PoseJson(g.world_T_gripper);
    reach.push_back(j);
  }
  if (!path.ok) {
    out["path_failure"] = path.reason;
    out["obstacles"] = Names(ws, path.obstacles);
    out["obstacles_found_by"] = path.obstacles_found_by;
    out["reach"] = reach;
    return out.dump();
  }
  Json p = Json::array(), held = Json::array(), approach = Json::array(), approach_held = Json::array();
  for (const JointVector& q : path.path) p.push_back(Joints(q));
  for (const Pose& h : path.held) held.push_back(PoseJson(h));
  for (const JointVector& q : path.approach) approach.push_back(Joints(q));
  for (const Pose& h : path.approach_held) approach_held.push_back(PoseJson(h));
  out["path"] = p;
  out["joints_at"] = {{"pick", Joints(path.pick)}, {"pre_insert", Joints(path.pre_insert)}, {"final", Joints(path.final_q)}};
  out["held"] = held;
  out["approach"] = approach;
  out["approach_held"] = approach_held;
  out["lift_waypoints"] = path.lift;
  out["same_branch"] = path.same_branch;
  out["path_length_deg"] = Deg(path.length);
  out["planner_iterations"] = path.iterations;
  out["reach"] = reach;
  if (!path.regrasp.empty())
    out["regrasp"] = {{"placement", PoseJson(path.placement)},
                      {"placements_tried", path.placements_tried},
                      {"transfer", Json::parse(PathJson(ws, path.regrasp.front()))}};
  return out.dump();
}

std::string RegraspCommandsJson(const Workspace&, const StepPath& path, const std::string& grasp_command) {
  Json out = Json::array();
  if (path.regrasp.empty() || path.grasp < 0 || path.regrasp.front().held.empty()) return out.dump();
  const Json grasp = Json::parse(grasp_command);
  const std::string object = grasp.value("object", std::string());
  // The part's motion from the pick to the placement.
  const Pose delta = path.placement * path.regrasp.front().held.front().inverse();
  auto point = [&](const Json& p) {
    const Eigen::Vector3d v = delta * Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    return Json::array({Clean(v.x()), Clean(v.y()), Clean(v.z())});
  };
  auto direction = [&](const Json& p) {
    const Eigen::Vector3d v = delta.linear() * Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    return Json::array({Clean(v.x()), Clean(v.y()), Clean(v.z())});
  };
  out.push_back({{"command", "move"},
                 {"object", object},
                 {"pose", PoseJson(path.placement)},
                 {"why", "put down on the table, turned: no grasp approaches both the pick and the final pose from above (a regrasp)"}});
  out.push_back({{"command", "release"}, {"object", object}, {"why", "let go of it on the table"}});
  Json again = grasp;
  if (again.contains("features"))
    for (Json& f : again["features"])
      if (f.contains("position")) f["position"] = point(f["position"]);
  if (again.contains("mating_axes"))
    for (Json& a : again["mating_axes"]) {
      if (a.contains("point")) a["point"] = point(a["point"]);
      if (a.contains("direction")) a["direction"] = direction(a["direction"]);
    }
  if (again.contains("gripper")) again["gripper"]["pose"] = PoseJson(path.grasps[static_cast<std::size_t>(path.grasp)].world_T_gripper);
  again["why"] = "again where it was put down, " + path.grasps[static_cast<std::size_t>(path.grasp)].label +
                 ", the same contacts moved with it: from there a grasp approaches the final pose from above";
  out.push_back(again);
  return out.dump();
}

std::string RegraspCommandsText(const StepPath& path, const std::string& object, const std::string& grasp_line) {
  if (path.regrasp.empty() || path.grasp < 0) return "";
  const Eigen::Vector3d t = path.placement.translation();
  const Eigen::Quaterniond q(path.placement.linear());
  auto v = [](std::initializer_list<double> xs) {
    std::string s = "(";
    for (double x : xs) s += (s.size() > 1 ? ", " : "") + FormatNumber(Clean(x));
    return s + ")";
  };
  std::ostringstream os;
  os << "  move(" << object << ", " << v({t.x(), t.y(), t.z()}) << ", rotation " << v({q.w(), q.x(), q.y(), q.z()}) << ")\n";
  os << "  release(" << object << ")\n";
  os << grasp_line << "; again where it was put down, " << path.grasps[static_cast<std::size_t>(path.grasp)].label << "\n";
  return os.str();
}

std::string PathText(const Workspace& ws, const StepPath& path) {
  std::ostringstream os;
  if (!path.regrasp.empty()) {
    const Eigen::Vector3d t = path.placement.translation();
    os << "  regrasp: put down on the table at [" << FormatNumber(Clean(t.x())) << ", " << FormatNumber(Clean(t.y())) << ", "
       << FormatNumber(Clean(t.z())) << "], turned (" << path.placements_tried << (path.placements_tried == 1 ? " placement" : " placements")
       << " tried); to the placement:\n";
    std::istringstream first(PathText(ws, path.regrasp.front()));
    for (std::string line; std::getline(first, line);) os << "  " << line << "\n";
    os << "  from the placement:\n";
  }
  for (const GraspTry& g : path.grasps)
    os << "  grasp " << g.label << ": " << (g.reachable ? "reachable" : "rejected: " + g.reason) << "\n";
  if (!path.ok) {
    os << "  no path: " << path.reason << "\n";
    if (!path.obstacles.empty()) os << "  obstacles: " << ObstacleNames(ws, path.obstacles) << " (by " << path.obstacles_found_by << ")\n";
    return os.str();
  }
  auto joints = [&](const JointVector& q) {
    std::string s = "[";
    for (int i = 0; i < q.size(); ++i) s += (i ? ", " : "") + FormatNumber(Deg(q[i]));
    return s + "]";
  };
  os << "  joints at the pick " << joints(path.pick) << ", pre-insertion " << joints(path.pre_insert) << ", final "
     << joints(path.final_q) << (path.same_branch ? " (one IK branch)" : " (the branch changes)") << "\n";
  os << "  path: " << path.path.size() << " waypoints (lift " << path.lift << "), " << FormatNumber(Deg(path.length))
     << " deg of joint motion, " << path.iterations << " planner iterations; approach " << path.approach.size()
     << " waypoints along the insertion axis\n";
  return os.str();
}

}  // namespace tenon::motion
