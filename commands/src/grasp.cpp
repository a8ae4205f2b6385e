// The grasp: a simple explicit rule, not an optimiser (issue 10 item 3 asks
// for NLopt over the candidates' continuous parameters; not done yet).

#include "tenon/commands/grasp.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "tenon/core/text.hpp"

namespace tenon::commands {

namespace {

struct Candidate {
  std::vector<int> features;  // indices into the object's features, or empty for the body
  Eigen::Vector3d a, b;       // contact points, object frame
  double opening = 0;
  std::string name;
};

bool Round(FeatureType t) { return t == FeatureType::kCylindricalSurface || t == FeatureType::kCylindricalShaft; }
bool Face(FeatureType t) { return t == FeatureType::kRectangularFace || t == FeatureType::kCircularFace; }

}  // namespace

Robot::Gripper EffectiveGripper(const Workspace& workspace) {
  if (workspace.robot.gripper.given) return workspace.robot.gripper;
  double largest = 0;
  for (const Object& o : workspace.objects) largest = std::max(largest, o.size.maxCoeff());
  if (largest <= 0) largest = 100;
  Robot::Gripper g;
  g.opening = {0, 1.25 * largest};
  g.finger = Eigen::Vector3d(0.3, 0.1, 0.5) * largest;
  return g;
}

Grasp ChooseGrasp(const Workspace& workspace, int object, const kinematics::Pose& world_T_object,
                  const std::vector<int>& excluded, double mass, double safety, bool& ok) {
  const Object& o = workspace.objects[static_cast<std::size_t>(object)];
  const Robot::Gripper gripper = EffectiveGripper(workspace);
  Grasp grasp;
  std::vector<Candidate> candidates;
  auto allowed = [&](int i, std::vector<std::string>* reasons) {
    const Feature& f = o.features[static_cast<std::size_t>(i)];
    const std::string name = o.name + "." + f.name;
    if (std::find(excluded.begin(), excluded.end(), i) != excluded.end()) {
      if (reasons && (Round(f.type) || Face(f.type))) reasons->push_back(name + ": a mating feature");
      return false;
    }
    if (!f.graspable) {
      if (reasons) reasons->push_back(name + ": marked grasp: false");
      return false;
    }
    return !f.hidden;
  };
  for (int i = 0; i < static_cast<int>(o.features.size()); ++i) {
    const Feature& f = o.features[static_cast<std::size_t>(i)];
    if (!Round(f.type) || !allowed(i, &grasp.rejected)) continue;
    // The jaws across the diameter, at the feature's centre line.
    const Eigen::Vector3d across = f.normal.unitOrthogonal();
    const Eigen::Vector3d mid = f.center - f.normal * (f.height > 0 ? f.height / 2 : 0);
    candidates.push_back({{i}, mid + across * f.diameter / 2, mid - across * f.diameter / 2, f.diameter, o.name + "." + f.name});
  }
  for (int i = 0; i < static_cast<int>(o.features.size()); ++i) {
    const Feature& fi = o.features[static_cast<std::size_t>(i)];
    if (!Face(fi.type) || !allowed(i, &grasp.rejected)) continue;
    for (int j = i + 1; j < static_cast<int>(o.features.size()); ++j) {
      const Feature& fj = o.features[static_cast<std::size_t>(j)];
      if (!Face(fj.type) || !allowed(j, nullptr)) continue;
      if (fi.normal.dot(fj.normal) > -0.999) continue;  // not opposite
      const double gap = (fi.center - fj.center).dot(fi.normal);
      if (gap <= 0) continue;  // facing each other: a slot, not an outside grasp
      // Contacts: each face's centre, projected so the jaws close along the normal.
      const Eigen::Vector3d mid = (fi.center + fj.center) / 2;
      candidates.push_back({{i, j}, mid + fi.normal * gap / 2, mid - fi.normal * gap / 2, gap,
                            o.name + "." + fi.name + " and " + o.name + "." + fj.name});
    }
  }
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (c.opening > gripper.opening.max) {
      grasp.rejected.push_back(c.name + ": opening " + FormatNumber(c.opening) + " > " + FormatNumber(gripper.opening.max));
      continue;
    }
    if (c.opening < gripper.opening.min) {
      grasp.rejected.push_back(c.name + ": opening " + FormatNumber(c.opening) + " < " + FormatNumber(gripper.opening.min));
      continue;
    }
    if (!best || c.opening > best->opening) best = &c;
  }
  Candidate body;
  if (!best) {
    // Across the body's smallest extent (size is length >= width >= height,
    // along the object's x, y, z).
    const double h = o.size[2];
    if (h > 0 && h <= gripper.opening.max && h >= gripper.opening.min) {
      body = {{}, Eigen::Vector3d(0, 0, h / 2), Eigen::Vector3d(0, 0, -h / 2), h, o.name + ".body"};
      best = &body;
    }
  }
  ok = best != nullptr;
  if (!best) {
    grasp.why = "no grasp of " + o.name + " fits the gripper (opening " + FormatNumber(gripper.opening.min) + " to " +
                FormatNumber(gripper.opening.max) + ")";
    return grasp;
  }
  const Eigen::Vector3d pa = world_T_object * best->a, pb = world_T_object * best->b;
  if (best->features.empty()) {
    grasp.features = {{best->name, pa}, {best->name, pb}};
  } else {
    for (std::size_t k = 0; k < 2; ++k) {
      const int fi = best->features[std::min(k, best->features.size() - 1)];
      grasp.features.push_back({o.name + "." + o.features[static_cast<std::size_t>(fi)].name, k == 0 ? pa : pb});
    }
  }
  // Gripper frame: x closes the jaws (from a to b), z the approach, chosen
  // as near to straight down as x allows.
  const Eigen::Vector3d x = (pb - pa).normalized();
  Eigen::Vector3d z = -Eigen::Vector3d::UnitZ() - x * x.dot(-Eigen::Vector3d::UnitZ());
  if (z.norm() < 1e-6) z = x.unitOrthogonal();
  z.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  grasp.world_T_gripper = kinematics::Pose::Identity();
  grasp.world_T_gripper.linear() = r;
  grasp.world_T_gripper.translation() = (pa + pb) / 2;
  grasp.opening = best->opening;
  // Two friction contacts hold the weight: 2 mu F >= safety m g.
  const double needed = safety * mass * 9.81 / (2 * std::max(gripper.friction, 1e-6));
  grasp.force = std::clamp(needed, gripper.force.min, gripper.force.max);
  grasp.why = (best->features.empty() ? "no allowed grasp feature; across the body's height, opening "
                                      : "the widest allowed grasp, opening ") +
              FormatNumber(best->opening) + "; force " + FormatNumber(grasp.force) + " N holds " +
              FormatNumber(mass) + " kg with safety " + FormatNumber(safety);
  if (needed > gripper.force.max) {
    ok = false;
    grasp.why = "holding " + o.name + " (" + FormatNumber(mass) + " kg) needs " + FormatNumber(needed) + " N > " +
                FormatNumber(gripper.force.max) + " N";
  }
  return grasp;
}

}  // namespace tenon::commands
