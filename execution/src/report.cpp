// The log's invariant and the printed forms of a run (docs/execution.md).

#include <nlohmann/json.hpp>

#include <sstream>

#include <Eigen/Geometry>

#include "tenon/core/text.hpp"
#include "tenon/execution/executor.hpp"

namespace tenon::execution {

namespace {

using Json = nlohmann::ordered_json;

Json PoseJson(const kinematics::Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  return {{"position", {p.translation().x(), p.translation().y(), p.translation().z()}}, {"rotation", {q.w(), q.x(), q.y(), q.z()}}};
}

Json FeedbackJson(const Feedback& f) {
  Json j = {{"result", f.result}};
  if (!f.phase.empty()) j["phase"] = f.phase;
  if (!f.reason.empty()) j["reason"] = f.reason;
  if (f.inserted) j["inserted"] = *f.inserted;
  if (f.rotation) j["rotation"] = *f.rotation;
  if (f.travel) j["travel"] = *f.travel;
  if (f.torque) j["torque"] = *f.torque;
  if (f.pose) j["pose"] = PoseJson(*f.pose);
  if (!f.unexecuted.empty()) {
    Json seg = Json::array();
    for (const auto& v : f.unexecuted) seg.push_back({v.x(), v.y(), v.z()});
    j["unexecuted_segment"] = seg;
  }
  if (!f.unexecuted_joints.empty()) {
    // Degrees, as the plan's `path` (docs/motion.md).
    Json joints = Json::array();
    for (const auto& q : f.unexecuted_joints) {
      Json row = Json::array();
      for (Eigen::Index i = 0; i < q.size(); ++i) row.push_back(q[i] * 180 / 3.14159265358979323846);
      joints.push_back(row);
    }
    j["unexecuted_path"] = joints;
  }
  if (f.fell_from) j["fell_from"] = PoseJson(*f.fell_from);
  if (f.landed) j["landed"] = PoseJson(*f.landed);
  if (!f.fault.empty()) j["fault"] = f.fault;
  return j;
}

std::string FeedbackText(const Feedback& f) {
  std::string s = f.result;
  if (!f.phase.empty()) s += " in the " + f.phase + " phase";
  if (f.inserted) s += ", inserted " + FormatNumber(*f.inserted);
  if (f.rotation) s += ", rotation " + FormatNumber(*f.rotation) + " deg, travel " + FormatNumber(*f.travel) + ", torque " + FormatNumber(*f.torque);
  if (f.pose) {
    const auto& t = f.pose->translation();
    s += ", stopped at (" + FormatNumber(t.x()) + ", " + FormatNumber(t.y()) + ", " + FormatNumber(t.z()) + ")";
  }
  if (f.unexecuted.size() == 2) {
    const auto& t = f.unexecuted[1];
    s += ", unexecuted segment to (" + FormatNumber(t.x()) + ", " + FormatNumber(t.y()) + ", " + FormatNumber(t.z()) + ")";
  } else if (f.unexecuted.size() > 2) {
    const auto& t = f.unexecuted.back();
    s += ", unexecuted path of " + std::to_string(f.unexecuted.size() - 1) + " segments to (" + FormatNumber(t.x()) + ", " +
         FormatNumber(t.y()) + ", " + FormatNumber(t.z()) + ")";
  }
  if (f.fell_from) {
    const auto& t = f.fell_from->translation();
    s += ", fell from (" + FormatNumber(t.x()) + ", " + FormatNumber(t.y()) + ", " + FormatNumber(t.z()) + ") on the path";
  }
  if (f.landed) {
    const auto& t = f.landed->translation();
    s += ", came to rest at (" + FormatNumber(t.x()) + ", " + FormatNumber(t.y()) + ", " + FormatNumber(t.z()) + ")";
  }
  if (!f.reason.empty()) s += " (" + f.reason + ")";
  if (!f.fault.empty()) s += " [fault: " + f.fault + "]";
  return s;
}

}  // namespace

std::vector<std::string> CheckLog(const std::vector<Event>& events, int steps_executed) {
  std::vector<std::string> problems;
  int released = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    const std::string at = "event " + std::to_string(i + 1);
    if (e.step < 1) problems.push_back(at + " names no step");
    if (e.command.empty()) problems.push_back(at + " names no command");
    if (e.feedback.result.empty()) problems.push_back(at + " has no feedback");
    if (e.feedback.result != "success" && e.repair.empty() && i + 2 < events.size())
      problems.push_back(at + " (" + e.command + ") failed without a repair, yet the run went on");
    if ((e.command == "insert" || e.command == "double-insert") && !e.feedback.inserted)
      problems.push_back(at + " (" + e.command + ") does not say the insertion amount");
    if (e.command == "thread" && !(e.feedback.rotation && e.feedback.travel && e.feedback.torque))
      problems.push_back(at + " (thread) does not say rotation, travel and torque");
    if (e.command == "release" && e.feedback.result == "success") {
      ++released;
      if (e.step != released) problems.push_back(at + ": step " + std::to_string(e.step) + " released out of order");
      bool manipulated = false;
      for (std::size_t j = i; j-- > 0;) {
        if (events[j].step != e.step) break;
        if (events[j].command == "insert" || events[j].command == "thread" || events[j].command == "double-insert") {
          manipulated = events[j].feedback.result == "success";
          break;
        }
      }
      if (!manipulated) problems.push_back(at + ": step " + std::to_string(e.step) + " released without a successful manipulation");
    }
  }
  if (released != steps_executed)
    problems.push_back(std::to_string(released) + " steps released in the log, " + std::to_string(steps_executed) + " executed");
  return problems;
}

std::string RunJson(const Workspace& ws, const RunResult& run, const std::string& plan_json) {
  Json events = Json::array();
  for (const Event& e : run.events) {
    Json j = {{"step", e.step}, {"task", e.task}, {"command", e.command}};
    if (!e.object.empty()) j["object"] = e.object;
    j["feedback"] = FeedbackJson(e.feedback);
    if (!e.repair.empty()) j["repair"] = e.repair;
    events.push_back(j);
  }
  Json state = Json::object();
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    Json p = PoseJson(run.world.world_T_object[o]);
    p["place"] = ToString(run.world.place[o]);
    state[ws.objects[o].name] = p;
  }
  Json out = {{"status", run.assembled ? "assembled" : "failed"}, {"events", events}, {"repairs", run.repairs}};
  if (!run.assembled) out["reason"] = run.reason;
  out["plan"] = Json::parse(plan_json);
  out["state"] = state;
  return out.dump(2) + "\n";
}

std::string RunText(const Workspace& ws, const RunResult& run) {
  std::ostringstream os;
  for (const Event& e : run.events) {
    os << "step " << e.step << " (task " << e.task << ") " << e.command;
    if (!e.object.empty()) os << " " << e.object;
    os << ": " << FeedbackText(e.feedback) << "\n";
    if (!e.repair.empty()) os << "  repair: " << e.repair << "\n";
  }
  os << "status: " << (run.assembled ? "assembled" : "failed") << " after " << run.repairs << (run.repairs == 1 ? " repair" : " repairs") << "\n";
  if (!run.assembled) os << "reason: " << run.reason << "\n";
  os << "sequence:";
  for (int t : run.plan.sequence) os << " " << t + 1;
  os << "\n";
  for (const commands::Step& s : run.steps) {
    const auto& g = run.plan.goals[static_cast<std::size_t>(s.task)];
    os << "  " << s.task + 1 << ". " << g.instruction << ":";
    for (std::size_t i = 0; i < g.mating_names.size(); ++i) os << (i ? ";" : "") << " " << g.mating_names[i].first << " -> " << g.mating_names[i].second;
    os << "\n";
  }
  (void)ws;
  return os.str();
}

}  // namespace tenon::execution
