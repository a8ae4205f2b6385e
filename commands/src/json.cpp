// The `steps` JSON of docs/commands.md, and a text form.

#include "tenon/commands/json.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "tenon/core/text.hpp"
#include "tenon/workspace/operation.hpp"

namespace tenon::commands {

namespace {

using Json = nlohmann::ordered_json;

/// Rounds away the solver's last-digit noise (1e-9 of the unit).
double Clean(double x) {
  const double r = std::round(x * 1e9) / 1e9;
  return r == 0 ? 0.0 : r;
}
Json Vec(const Eigen::Vector3d& v) { return Json::array({Clean(v.x()), Clean(v.y()), Clean(v.z())}); }
Json PoseJson(const kinematics::Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  return {{"position", Vec(p.translation())}, {"rotation", Json::array({Clean(q.w()), Clean(q.x()), Clean(q.y()), Clean(q.z())})}};
}
Json EntityJson(const Entity& e) {
  Json j = {{"point", Vec(e.point)}};
  if (e.kind == Entity::Kind::kAxis) j["direction"] = Vec(e.direction);
  if (e.kind == Entity::Kind::kPlane) j["normal"] = Vec(e.direction);
  if (!e.name.empty()) j["name"] = e.name;
  j["frame"] = e.frame;
  return j;
}
std::string Ref(const EntityRef& r) { return r.object + "." + r.feature + "." + std::string(FileWord(r.entity)); }

Json CommandJson(const Command& c) {
  Json j = {{"command", c.command}};
  if (c.command == "grasp" && c.grasp) {
    const Grasp& g = *c.grasp;
    j["object"] = c.object;
    Json fs = Json::array();
    for (const auto& f : g.features) fs.push_back({{"feature", f.feature}, {"position", Vec(f.position)}});
    j["features"] = fs;
    Json axes = Json::array();
    for (const Entity& e : g.mating_axes) axes.push_back(EntityJson(e));
    j["mating_axes"] = axes;
    j["compliance_measure"] = Clean(g.compliance_measure);
    j["operation"] = g.operation;
    j["gripper"] = {{"pose", PoseJson(g.world_T_gripper)}, {"opening", Clean(g.opening)}, {"force", Clean(g.force)}};
    j["why"] = g.why;
    if (!g.rejected.empty()) j["rejected"] = g.rejected;
    j["candidate"] = g.candidate;
    j["quality"] = Clean(g.quality);
    j["position"] = Clean(g.position);
    j["turn"] = Clean(g.turn);
    j["evaluations"] = g.evaluations;
    return j;
  }
  if (!c.object.empty()) j["object"] = c.object;
  if (!c.args.empty()) {
    Json a = Json::array();
    for (const Entity& e : c.args) a.push_back(EntityJson(e));
    j["args"] = a;
  }
  if (c.command == "insert" || c.command == "thread") j["axis"] = EntityJson(c.axes.at(0));
  if (c.command == "double-insert") {
    Json a = Json::array();
    for (const Entity& e : c.axes) a.push_back(EntityJson(e));
    j["axes"] = a;
  }
  if (c.command == "retreat") j["direction"] = Vec(c.axes.at(0).direction);
  if (c.command == "insert" || c.command == "thread" || c.command == "double-insert") j["compliance"] = Vec(c.compliance);
  static const std::set<std::string> kReorientation = {"oppose",   "align",   "place-parallel", "place-perpendicular", "place",
                                                        "align-point", "coplanar", "merge", "against"};
  if (c.command == "thread") {
    j["rotation"] = Clean(c.amount);
  } else if (kReorientation.count(c.command)) {
    // The keying turn of a place-parallel; the offset of a plane relation.
    if (c.amount != 0 && c.command == "place-parallel") j["rotation"] = Clean(c.amount);
    if (c.amount != 0 && (c.command == "against" || c.command == "merge" || c.command == "coplanar")) j["offset"] = Clean(c.amount);
  } else if (c.command != "release") {
    j[c.command == "approach" || c.command == "retreat" ? "distance" : "amount"] = Clean(c.amount);
  }
  if (!c.why.empty()) j["why"] = c.why;
  return j;
}

Json StepJson(const Step& s) {
  Json rel = Json::array();
  for (const Relation& r : s.relations) {
    Json args = Json::array();
    for (const EntityRef& e : r.args) args.push_back(Ref(e));
    Json jr = {{"predicate", std::string(kinematics::ToString(r.predicate))}, {"args", args}};
    if (r.predicate == Predicate::kOnPlane || r.predicate == Predicate::kAgainst || r.predicate == Predicate::kCoplanar)
      jr["offset"] = Clean(r.offset);
    rel.push_back(jr);
  }
  Json subgoals = Json::array();
  for (const Subgoal& g : s.subgoals) {
    Json jg = {{"subgoal", g.what}, {"mandatory", g.mandatory}, {"status", g.status}};
    if (!g.note.empty()) jg["note"] = g.note;
    subgoals.push_back(jg);
  }
  Json commands = Json::array();
  for (const Command& c : s.commands) commands.push_back(CommandJson(c));
  const ComplianceChoice& cc = s.compliance;
  Json j = {{"task", s.task + 1},
          {"moving", s.moving},
          {"stationary", s.stationary},
          {"carried", s.carried},
          {"why_moving", s.why_moving},
          {"subgoals", subgoals},
          {"relations", rel},
          {"pose", PoseJson(s.world_T_moving)},
          {"solve_status", s.solve_status},
          {"dof", s.dof},
          {"free_motions", s.free_motions},
          {"insertion_model",
           {{"model", cc.model},
            {"clearance_ratio", Clean(cc.clearance_ratio)},
            {"friction", Clean(cc.friction)},
            {"lateral_error", Clean(cc.lateral_error)},
            {"angular_error", Clean(cc.angular_error)},
            {"chamfer", Clean(cc.chamfer)},
            {"tip_distance", Clean(cc.tip_distance)},
            {"chamfer_crossing", cc.chamfer_crossing},
            {"wedging_free", cc.wedging_free},
            {"jamming_free", cc.jamming_free},
            {"two_point_contact", cc.two_point},
            {"two_point_depth", Clean(cc.two_point_depth)},
            {"tilt", Clean(cc.tilt)},
            {"peak_force", Clean(cc.peak_force)},
            {"peak_phase", cc.peak_phase},
            {"lateral", Clean(cc.lateral)},
            {"axial", Clean(cc.axial)},
            {"angular", Clean(cc.angular)},
            {"center", Clean(cc.center)},
            {"required_lateral", Clean(cc.required_lateral)},
            {"measure", Clean(cc.measure)},
            {"evaluations", cc.evaluations},
            {"why", cc.why}}},
          {"commands", commands}};
  if (s.keying_rotation) {
    // After free_motions: the turn that lines the keying details up.
    Json k;
    for (auto it = j.begin(); it != j.end(); ++it) {
      k[it.key()] = it.value();
      if (it.key() == "free_motions") k["keying_rotation"] = Clean(*s.keying_rotation);
    }
    j = std::move(k);
  }
  return j;
}

std::string Text(const Entity& e) {
  std::ostringstream os;
  const auto v = [](const Eigen::Vector3d& x) {
    return "(" + FormatNumber(Clean(x.x())) + ", " + FormatNumber(Clean(x.y())) + ", " + FormatNumber(Clean(x.z())) + ")";
  };
  os << (e.name.empty() ? std::string() : e.name + " ") << v(e.point);
  if (e.kind != Entity::Kind::kPoint) os << " " << v(e.direction);
  return os.str();
}

}  // namespace

std::string StepsJson(const std::vector<Step>& steps) {
  Json a = Json::array();
  for (const Step& s : steps) a.push_back(StepJson(s));
  return a.dump();
}

std::string StepsText(const std::vector<Step>& steps) {
  std::ostringstream os;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    os << "step " << k + 1 << " (task " << s.task + 1 << ", " << s.instruction << "): " << s.moving << " moves onto "
       << s.stationary << " (" << s.why_moving << "); dof left " << s.dof << "\n";
    for (const Subgoal& g : s.subgoals)
      os << "  subgoal: " << g.what << " [" << g.status << (g.note.empty() ? "" : ": " + g.note) << "]\n";
    for (const Command& c : s.commands) {
      os << "  " << c.command << "(";
      if (c.command == "grasp" && c.grasp) {
        os << c.object << ", " << FormatNumber(Clean(c.grasp->compliance_measure)) << ", " << c.grasp->operation << ") on ";
        // Each feature the fingers touch, once (both pads on one round
        // feature or on the body name it twice in the JSON, one a pad).
        for (std::size_t i = 0; i < c.grasp->features.size(); ++i) {
          const std::string& name = c.grasp->features[i].feature;
          bool said = false;
          for (std::size_t j = 0; j < i; ++j) said = said || c.grasp->features[j].feature == name;
          if (!said) os << (i ? ", " : "") << name;
        }
        os << "; opening " << FormatNumber(Clean(c.grasp->opening)) << ", force " << FormatNumber(Clean(c.grasp->force)) << " N\n";
        continue;
      }
      std::string sep;
      for (const Entity& e : c.args) os << sep << Text(e), sep = ", ";
      for (const Entity& e : c.axes) os << sep << Text(e), sep = ", ";
      if (c.command == "insert" || c.command == "thread" || c.command == "double-insert")
        os << sep << "compliance (" << FormatNumber(c.compliance.x()) << ", " << FormatNumber(c.compliance.y()) << ", "
           << FormatNumber(c.compliance.z()) << ")";
      if (c.command == "release") os << c.object;
      if (c.amount != 0) os << ", " << FormatNumber(Clean(c.amount));
      os << ")\n";
    }
  }
  return os.str();
}

}  // namespace tenon::commands
