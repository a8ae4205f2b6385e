// The robot of a workspace's `robot` section, and each step's scene from the
// commands' steps.

#include <algorithm>
#include <cmath>

#include "tenon/commands/grasp.hpp"
#include "tenon/core/error.hpp"
#include "tenon/kinematics/builtin_arms.hpp"
#include "tenon/workspace/units.hpp"
#include "tenon/motion/motion.hpp"

namespace tenon::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::optional<RobotModel> MakeRobot(const Workspace& ws) {
  const Robot& r = ws.robot;
  if (!r.given || r.arm.empty()) return std::nullopt;
  RobotModel model;
  model.unit_mm = UnitInMm(ws.units).value_or(1);  // the loader warned of any other text
  const double s = 1 / model.unit_mm;  // mm to the file's unit
  try {
    if (r.arm == "dh") {
      std::vector<kinematics::DhRow> rows;
      double reach = 0;
      for (const Robot::DhRow& d : r.dh) {
        kinematics::DhRow row;
        row.a = d.a;
        row.alpha = d.alpha * kPi / 180;
        row.d = d.d;
        row.offset = d.offset * kPi / 180;
        row.lower = d.limits.min * kPi / 180;
        row.upper = d.limits.max * kPi / 180;
        reach += std::abs(d.a) + std::abs(d.d);
        rows.push_back(row);
      }
      model.arm = kinematics::SerialArm(rows, r.world_T_base, Pose::Identity(), "dh");
      model.link_radius = std::max(0.03 * reach, 1e-6);
    } else {
      kinematics::SerialArm builtin = kinematics::BuiltinArm(r.arm);
      std::vector<kinematics::DhRow> rows = builtin.Rows();
      for (kinematics::DhRow& row : rows) {
        row.a *= s;
        row.d *= s;
      }
      model.arm = kinematics::SerialArm(rows, r.world_T_base, Pose::Identity(), r.arm);
      // Capsules about the size of the published arms' links.
      model.link_radius = (r.arm == "puma560" ? 50 : 40) * s;
    }
  } catch (const tenon::InvalidArgument& e) {
    throw InvalidInput({Diagnostic{{ws.file, 0, 0}, std::string("robot.arm: ") + e.what()}});
  }
  model.gripper = commands::EffectiveGripper(ws);
  const double length = model.gripper.finger[2], thickness = model.gripper.finger[1];
  model.tip = 0.15 * length;
  model.palm = 2 * thickness;
  // Flange, palm, fingers along the gripper's z: the flange lies behind the
  // palm, which lies behind the fingers; the pads are `tip` before the tips.
  Pose flange_T_tool = Pose::Identity();
  flange_T_tool.translation() = Eigen::Vector3d(0, 0, length - model.tip + model.palm);
  model.arm.SetFlangeTTool(flange_T_tool);
  return model;
}

std::vector<StepScene> StepScenes(const Workspace& ws, const std::vector<commands::Step>& steps) {
  const std::size_t n = ws.objects.size();
  std::vector<Pose> world_T(n);
  std::vector<int> group(n);
  for (std::size_t o = 0; o < n; ++o) {
    world_T[o] = ws.objects[o].world_T_object;
    group[o] = static_cast<int>(o);
  }
  auto members = [&](int g) {
    std::vector<int> m;
    for (std::size_t o = 0; o < n; ++o)
      if (group[o] == g) m.push_back(static_cast<int>(o));
    return m;
  };
  std::vector<StepScene> out;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const commands::Step& st = steps[k];
    StepScene sc;
    sc.step = static_cast<int>(k);
    sc.task = st.task;
    const int mover = ws.ObjectIndex(st.moving), holder = ws.ObjectIndex(st.stationary);
    const int gm = group[static_cast<std::size_t>(mover)], gs = group[static_cast<std::size_t>(holder)];
    // The commands may turn the stationary side about its first mating
    // feature's centre (subgoal 2) before the step: the oppose command
    // gives that feature's axis after the turn; the smallest turn taking the
    // old axis to it, about its centre, is the one they made.
    for (const commands::Command& c : st.commands) {
      if (c.command != "oppose" || c.args.size() < 2) continue;
      const commands::Entity& after = c.args[1];
      const std::string& nm = after.name;  // `object.feature.axis`
      const std::size_t dot = nm.find('.');
      const std::size_t dot2 = nm.find('.', dot + 1);
      if (dot == std::string::npos || dot2 == std::string::npos) break;
      const Object* o = ws.FindObject(nm.substr(0, dot));
      if (!o) break;
      const Feature* f = o->FindFeature(nm.substr(dot + 1, dot2 - dot - 1));
      if (!f) break;
      const Pose& world_T_s = world_T[static_cast<std::size_t>(ws.ObjectIndex(o->name))];
      const Eigen::Vector3d n_old = (world_T_s.linear() * f->normal).normalized();
      const Eigen::Vector3d c_old = world_T_s * f->center;
      if ((n_old - after.direction).norm() > 1e-9 || (c_old - after.point).norm() > 1e-9) {
        Pose turn = Pose::Identity();
        turn.linear() = Eigen::Quaterniond::FromTwoVectors(n_old, after.direction).toRotationMatrix();
        turn.translation() = after.point - turn.linear() * c_old;
        for (int m : members(gs)) world_T[static_cast<std::size_t>(m)] = turn * world_T[static_cast<std::size_t>(m)];
      }
      break;
    }
    sc.world_T_object = world_T;
    sc.carried = {mover};
    for (int m : members(gm))
      if (m != mover) sc.carried.push_back(m);
    sc.stationary = members(gs);
    sc.world_T_moving_pick = world_T[static_cast<std::size_t>(mover)];
    sc.world_T_moving_final = st.world_T_moving;
    double approach = 0, depth = 0;
    const commands::Command* contact = nullptr;  // `place`: the moving feature to the mouth
    bool thread = false;
    for (const commands::Command& c : st.commands) {
      if (c.command == "grasp" && c.grasp) {
        sc.world_T_gripper = c.grasp->world_T_gripper;
        sc.opening = c.grasp->opening;
      } else if (c.command == "approach") {
        approach = c.amount;
      } else if (c.command == "place" && c.args.size() == 2) {
        contact = &c;
      } else if ((c.command == "insert" || c.command == "double-insert" || c.command == "thread") && !c.axes.empty()) {
        sc.insert_direction = c.axes[0].direction.normalized();
        thread = c.command == "thread";
        if (!thread) depth = c.amount;
      }
    }
    // A thread's amount is a rotation: its travel along the axis is how far
    // the final pose has carried the moving feature past the mouth.
    if (thread && contact)
      depth = std::max(0.0, (st.world_T_moving * contact->args[0].point - contact->args[1].point).dot(sc.insert_direction));
    sc.pre_distance = approach + depth;
    out.push_back(std::move(sc));
    // The moving side joins the stationary one at its final pose.
    const Pose delta = st.world_T_moving * world_T[static_cast<std::size_t>(mover)].inverse();
    for (int m : members(gm)) {
      world_T[static_cast<std::size_t>(m)] = delta * world_T[static_cast<std::size_t>(m)];
      group[static_cast<std::size_t>(m)] = gs;
    }
  }
  return out;
}

std::string ObstacleNames(const Workspace& ws, const std::vector<int>& obstacles) {
  std::string out;
  for (int o : obstacles) {
    out += out.empty() ? "" : ", ";
    out += o >= 0 && o < static_cast<int>(ws.objects.size()) ? ws.objects[static_cast<std::size_t>(o)].name : "table";
  }
  return out;
}

}  // namespace tenon::motion
