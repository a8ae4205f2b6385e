// The keys of robot-and-commands: an object's mass and friction, a
// feature's chamfer and grasp, and the `robot` section.

#include "loader_internal.hpp"

namespace tenon::loader {

void ReadObjectExtras(const Layers& layers, const std::string& what, Object& object, Values& values) {
  if (const Node v = layers.Get("mass")) {
    if (auto x = values.Positive(v, what + ".mass")) object.mass = *x;
  }
  if (const Node v = layers.Get("friction")) {
    if (auto x = values.Number(v, what + ".friction")) {
      if (*x < 0 || *x > 2)
        values.Error(v, what + ".friction: must lie in [0, 2], found " + Echo(v.Text()));
      else
        object.friction = *x;
    }
  }
}

bool ReadFeatureExtras(const Layers& layers, const std::string& what, Feature& f, Values& values) {
  bool ok = true;
  if (const Node v = layers.Get("chamfer")) {
    if (auto x = values.Number(v, what + ".chamfer")) {
      if (*x < 0) {
        values.Error(v, what + ".chamfer: must be 0 or more, found " + Echo(v.Text()));
        ok = false;
      } else {
        f.chamfer = *x;
      }
    } else {
      ok = false;
    }
  }
  if (const Node v = layers.Get("grasp")) {
    if (auto b = values.Bool(v, what + ".grasp")) f.graspable = *b; else ok = false;
  }
  return ok;
}

void ReadRobot(const Node& n, Robot& robot, Values& values) {
  if (!values.CheckMap(n, "robot", {"arm", "base", "gripper", "accuracy", "compliance"})) return;
  robot.given = true;
  if (const Node arm = n["arm"]) {
    if (arm.IsScalar()) {
      if (auto s = values.String(arm, "robot.arm")) {
        if (*s == "ur5e" || *s == "puma560")
          robot.arm = *s;
        else
          values.Error(arm, "robot.arm: unknown arm `" + Echo(*s) + "` (expected ur5e, puma560 or {dh: [...]})");
      }
    } else if (values.CheckMap(arm, "robot.arm", {"dh"}) && arm["dh"]) {
      const Node rows = arm["dh"];
      if (!rows.IsSequence() || rows.size() == 0) {
        values.Error(rows, "robot.arm.dh: expected a list of joints");
      } else {
        robot.arm = "dh";
        for (std::size_t i = 0; i < rows.size(); ++i) {
          const std::string w = "robot.arm.dh[" + std::to_string(i) + "]";
          if (!values.CheckMap(rows[i], w, {"a", "alpha", "d", "offset", "limits"})) continue;
          Robot::DhRow row;
          for (auto [k, slot] : {std::pair{"a", &row.a}, std::pair{"alpha", &row.alpha}, std::pair{"d", &row.d},
                                 std::pair{"offset", &row.offset}})
            if (rows[i][k]) {
              if (auto x = values.Number(rows[i][k], w + "." + k)) *slot = *x;
            }
          if (rows[i]["limits"]) {
            if (auto r = values.ReadRange(rows[i]["limits"], w + ".limits", Values::Ends::kAny); r) row.limits = *r;
          }
          robot.dh.push_back(row);
        }
      }
    }
  }
  if (n["base"]) values.ReadPose(n["base"], "robot.base", robot.world_T_base);
  if (const Node g = n["gripper"]; g && values.CheckMap(g, "robot.gripper", {"opening", "finger", "force", "friction"})) {
    robot.gripper.given = true;
    if (g["opening"]) {
      if (auto r = values.ReadRange(g["opening"], "robot.gripper.opening", Values::Ends::kNonNegative)) robot.gripper.opening = *r;
    }
    if (g["force"]) {
      if (auto r = values.ReadRange(g["force"], "robot.gripper.force", Values::Ends::kNonNegative)) robot.gripper.force = *r;
    }
    if (g["finger"]) {
      if (auto v = values.Vector(g["finger"], "robot.gripper.finger", false)) {
        if (v->minCoeff() <= 0)
          values.Error(g["finger"], "robot.gripper.finger: width, thickness and length must be greater than 0");
        else
          robot.gripper.finger = *v;
      }
    }
    if (g["friction"]) {
      if (auto x = values.Number(g["friction"], "robot.gripper.friction")) {
        if (*x < 0 || *x > 2)
          values.Error(g["friction"], "robot.gripper.friction: must lie in [0, 2], found " + Echo(g["friction"].Text()));
        else
          robot.gripper.friction = *x;
      }
    }
  }
  if (const Node a = n["accuracy"]; a && values.CheckMap(a, "robot.accuracy", {"position", "angle"})) {
    for (auto [k, slot] : {std::pair{"position", &robot.accuracy_position}, std::pair{"angle", &robot.accuracy_angle}})
      if (a[k]) {
        if (auto x = values.Number(a[k], std::string("robot.accuracy.") + k)) {
          if (*x < 0)
            values.Error(a[k], std::string("robot.accuracy.") + k + ": must be 0 or more, found " + Echo(a[k].Text()));
          else
            *slot = *x;
        }
      }
  }
  if (const Node c = n["compliance"];
      c && values.CheckMap(c, "robot.compliance", {"lateral", "axial", "angular", "center"})) {
    for (auto [k, slot] : {std::pair{"lateral", &robot.lateral}, std::pair{"axial", &robot.axial},
                           std::pair{"angular", &robot.angular}, std::pair{"center", &robot.center}})
      if (c[k]) {
        if (auto r = values.ReadRange(c[k], std::string("robot.compliance.") + k, std::string(k) != "center" ? Values::Ends::kPositive : Values::Ends::kNonNegative)) *slot = *r;
      }
  }
}

}  // namespace tenon::loader
