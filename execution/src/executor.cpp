// A plan executed on the simulated tactical level, and the strategic
// planner's repairs (docs/execution.md). Section 3.3 of the paper gives the
// feedback of every command; section 4 (figure 4) says that problems met at
// a level percolate up to change the decisions made above it: here a failed
// command is retried with more compliance, then with another grasp, and
// when that is not enough its choice becomes a nogood of the planner's
// search, which keeps the executed steps and takes the next candidate.

#include "tenon/execution/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "tactical.hpp"
#include "tenon/commands/clearance.hpp"
#include "tenon/commands/grasp.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/core/text.hpp"
#include "tenon/workspace/operation.hpp"

namespace tenon::execution {

namespace {

using kinematics::Pose;
constexpr double kGravity = 9.81;

bool SamePair(const MatingPair& a, const MatingPair& b) {
  return (a.first == b.first && a.second == b.second) || (a.first == b.second && a.second == b.first);
}
bool SameMating(const std::vector<MatingPair>& a, const std::vector<MatingPair>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].first == b[i].first && a[i].second == b[i].second)) return false;
  return true;
}

std::string FeatureName(const Workspace& ws, FeatureId f) {
  const Object& o = ws.objects[static_cast<std::size_t>(f.object)];
  return o.name + "." + o.features[static_cast<std::size_t>(f.feature)].name;
}
std::string PairText(const Workspace& ws, const MatingPair& p) { return FeatureName(ws, p.first) + " -> " + FeatureName(ws, p.second); }
std::string MatingText(const Workspace& ws, const std::vector<MatingPair>& m) {
  std::string s;
  for (const MatingPair& p : m) s += (s.empty() ? "" : "; ") + PairText(ws, p);
  return s;
}

/// What the run learned: a choice, a pair or a feature that must not be used.
struct Learned {
  int task = -1;                  ///< 0-based; -1 any task
  std::vector<MatingPair> pairs;  ///< a choice containing every one of these
  std::optional<FeatureId> feature;  ///< or a choice using this feature
  std::string reason;
};

bool Matches(const Learned& l, int task, const std::vector<MatingPair>& mating) {
  if (l.task >= 0 && l.task != task) return false;
  if (l.feature) {
    for (const MatingPair& p : mating)
      if (p.first == *l.feature || p.second == *l.feature) return true;
    return false;
  }
  for (const MatingPair& want : l.pairs)
    if (std::none_of(mating.begin(), mating.end(), [&](const MatingPair& p) { return SamePair(p, want); })) return false;
  return !l.pairs.empty();
}

/// The planner's validator with what execution taught: the executed steps
/// stay first, in their order and with their choices, and no later step
/// uses what failed. Each rejection names one choice (task, node), so the
/// search drops that candidate and keeps every other decision.
class RuntimeValidator : public planner::PlanValidator {
 public:
  explicit RuntimeValidator(const Workspace& ws) : ws_(ws) {}
  std::vector<std::pair<int, std::vector<MatingPair>>> executed;
  std::vector<Learned> learned;

  std::optional<planner::Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                                       const planner::GoalNetwork& network) override {
    for (std::size_t i = 0; i < executed.size(); ++i)
      if (i >= order.size() || order[i] != executed[i].first)
        return planner::Nogood{{}, "the executed steps must come first, in the order executed", {}, false, {}};
    for (const auto& [t, mating] : executed) {
      const int node = choice[static_cast<std::size_t>(t)];
      if (!SameMating(network.nodes[static_cast<std::size_t>(node)].mating, mating))
        return planner::Nogood{{{t, node}}, "task " + std::to_string(t + 1) + " was executed with " + MatingText(ws_, mating), {}, false, {}};
    }
    for (std::size_t i = executed.size(); i < order.size(); ++i) {
      const int t = order[i];
      const int node = choice[static_cast<std::size_t>(t)];
      for (const Learned& l : learned)
        if (Matches(l, t, network.nodes[static_cast<std::size_t>(node)].mating))
          return planner::Nogood{{{t, node}}, l.reason, {}, false, {}};
    }
    return std::nullopt;
  }

 private:
  const Workspace& ws_;
};

/// The workspace a replan searches after the steps `executed` (in the order
/// executed: task, mating pairs): each executed task names the features it
/// mated on both sides (the task language's pins, `fit peg.s into
/// plate.h3`), so that it keeps the candidates that use them (one for a
/// single pair); and the `order` puts the executed tasks first, in their
/// order, before every other task. The other tasks keep the constraints
/// among them: the file's `order` (a constraint with an executed task is
/// met, or was overturned by a path the planner found blocked), or without
/// one, when `list_order`, the list order (the one order the planner tries
/// without `order`). Every task stays in the search, so the accessibility
/// propagation sees what the executed ones occupy and consume.
Workspace PinnedWorkspace(const Workspace& ws, const std::vector<std::pair<int, std::vector<MatingPair>>>& executed, bool list_order) {
  Workspace pinned = ws;
  std::vector<bool> done(ws.tasks.size(), false);
  for (const auto& [t, mating] : executed) {
    done[static_cast<std::size_t>(t)] = true;
    if (mating.empty()) continue;
    Task& task = pinned.tasks[static_cast<std::size_t>(t)];
    const int a = ws.ObjectIndex(task.first), b = ws.ObjectIndex(task.second);
    const MatingPair& p = mating.front();
    auto name = [&](FeatureId f) { return ws.objects[static_cast<std::size_t>(f.object)].features[static_cast<std::size_t>(f.feature)].name; };
    if (p.first.object == a && p.second.object == b) {
      task.first_feature = name(p.first);
      task.second_feature = name(p.second);
    } else if (p.first.object == b && p.second.object == a) {
      task.first_feature = name(p.second);
      task.second_feature = name(p.first);
    }
  }
  std::vector<std::pair<int, int>> order;
  for (std::size_t i = 1; i < executed.size(); ++i) order.emplace_back(executed[i - 1].first, executed[i].first);
  std::vector<int> rest;
  for (std::size_t t = 0; t < ws.tasks.size(); ++t)
    if (!done[t]) rest.push_back(static_cast<int>(t));
  if (!executed.empty())
    for (int t : rest) order.emplace_back(executed.back().first, t);
  if (ws.has_order) {
    for (auto [a, b] : ws.order)
      if (!done[static_cast<std::size_t>(a)] && !done[static_cast<std::size_t>(b)]) order.emplace_back(a, b);
  } else if (list_order) {
    for (std::size_t i = 1; i < rest.size(); ++i) order.emplace_back(rest[i - 1], rest[i]);
  }
  pinned.order = std::move(order);
  pinned.has_order = true;
  return pinned;
}

Pose Translated(const Pose& p, const Eigen::Vector3d& by) {
  Pose q = p;
  q.translation() += by;
  return q;
}

/// A pose a fraction `s` along the gross motion from `a` to `b`: up to the
/// height `safe`, across, and down (no path planner here: the motion keeps
/// above every part), the orientation turned in proportion.
Pose Interpolate(const Pose& a, const Pose& b, double s, double safe) {
  const Eigen::Vector3d pa = a.translation(), pb = b.translation();
  const Eigen::Vector3d ua(pa.x(), pa.y(), std::max(safe, pa.z())), ub(pb.x(), pb.y(), std::max(safe, pb.z()));
  const double l1 = (ua - pa).norm(), l2 = (ub - ua).norm(), l3 = (pb - ub).norm(), total = l1 + l2 + l3;
  Pose p = Pose::Identity();
  double d = s * total;
  if (total <= 0) p.translation() = pa;
  else if (d <= l1) p.translation() = pa + (l1 > 0 ? d / l1 : 0) * (ua - pa);
  else if ((d -= l1) <= l2) p.translation() = ua + (l2 > 0 ? d / l2 : 0) * (ub - ua);
  else p.translation() = ub + (l3 > 0 ? (d - l2) / l3 : 0) * (pb - ub);
  p.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return p;
}

/// A height above every part by the largest part's size.
double SafeHeight(const Workspace& ws, const WorldState& w) {
  double top = w.table_height, size = 0;
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    top = std::max(top, w.world_T_object[o].translation().z() + ws.objects[o].size.norm() / 2);
    size = std::max(size, ws.objects[o].size.norm());
  }
  return top + size;
}

void MoveGroup(WorldState& w, int object, const Pose& to) {
  const Pose delta = to * w.world_T_object[static_cast<std::size_t>(object)].inverse();
  for (int m : Members(w, w.group[static_cast<std::size_t>(object)]))
    w.world_T_object[static_cast<std::size_t>(m)] = delta * w.world_T_object[static_cast<std::size_t>(m)];
  w.world_T_object[static_cast<std::size_t>(object)] = to;  // exactly
}

void SetPlace(WorldState& w, int object, Place place) {
  for (int m : Members(w, w.group[static_cast<std::size_t>(object)])) {
    const bool mated = Members(w, w.group[static_cast<std::size_t>(m)]).size() > 1;
    w.place[static_cast<std::size_t>(m)] = (mated && (place == Place::kBench || place == Place::kTable || place == Place::kFixture)) ? Place::kMated : place;
  }
}

bool IsMotion(const std::string& c) {
  return c == "oppose" || c == "align" || c == "align-point" || c == "approach" || c == "place" || c == "place-parallel" ||
         c == "place-perpendicular" || c == "coplanar" || c == "merge" || c == "against" || c == "move";
}
bool IsManipulation(const std::string& c) { return c == "insert" || c == "thread" || c == "double-insert"; }

/// A motion of the held part: the poses it passes, in order (the part moves
/// along straight segments between them, turning in proportion), and, on
/// the robot's path, the joint vector at each (else empty).
struct Track {
  std::vector<Pose> poses;
  std::vector<kinematics::JointVector> joints;
  /// With joints: the arm, and the held part in its tool frame; between two
  /// waypoints the joints move linearly (the motion room's interpolation)
  /// and the part is where the arm's forward kinematics puts it.
  const kinematics::SerialArm* arm = nullptr;
  Pose tool_T_part = Pose::Identity();
};

/// The pose a fraction `f` along segment `j` of the track.
Pose OnSegment(const Track& t, std::size_t j, double f) {
  if (j + 1 >= t.poses.size()) return t.poses.back();
  if (f <= 0) return t.poses[j];
  if (f >= 1) return t.poses[j + 1];
  if (t.arm && t.joints.size() == t.poses.size())
    return t.arm->WorldTTool(t.joints[j] + f * (t.joints[j + 1] - t.joints[j])) * t.tool_T_part;
  const Pose& a = t.poses[j];
  const Pose& b = t.poses[j + 1];
  Pose p = Pose::Identity();
  p.translation() = a.translation() + f * (b.translation() - a.translation());
  p.linear() = Eigen::Quaterniond(a.linear()).slerp(f, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return p;
}

/// Segment and fraction a share `u` of the way along the track, by the
/// travel of the part's origin (by segment count when it does not move).
std::pair<std::size_t, double> Locate(const Track& t, double u) {
  const std::size_t n = t.poses.size();
  if (n < 2) return {0, 0.0};
  double total = 0;
  for (std::size_t j = 0; j + 1 < n; ++j) total += (t.poses[j + 1].translation() - t.poses[j].translation()).norm();
  if (!(total > 0)) {
    const double x = u * static_cast<double>(n - 1);
    const std::size_t j = std::min(n - 2, static_cast<std::size_t>(x));
    return {j, x - static_cast<double>(j)};
  }
  double d = u * total;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double l = (t.poses[j + 1].translation() - t.poses[j].translation()).norm();
    if (d <= l || j + 2 == n) return {j, l > 0 ? std::min(1.0, d / l) : 0.0};
    d -= l;
  }
  return {n - 2, 1.0};
}

/// The track from segment `j` at fraction `f` on: the pose (and joints)
/// there, then the remaining waypoints.
Track Remainder(const Track& t, std::size_t j, double f) {
  Track r;
  r.arm = t.arm;
  r.tool_T_part = t.tool_T_part;
  r.poses.push_back(OnSegment(t, j, f));
  if (!t.joints.empty()) {
    const std::size_t jb = std::min(j + 1, t.joints.size() - 1);
    r.joints.push_back(t.joints[j] + f * (t.joints[jb] - t.joints[j]));
  }
  for (std::size_t i = j + 1; i < t.poses.size(); ++i) {
    r.poses.push_back(t.poses[i]);
    if (!t.joints.empty()) r.joints.push_back(t.joints[i]);
  }
  return r;
}

/// Where the held group, swept along the track, first meets the point
/// `obstacle`: the last sampled pose before the contact, as (segment,
/// fraction), or nothing when the sweep misses it. Each member is bounded
/// by its box of `size` (as in the world's invariant); the samples are at
/// most a quarter of the smallest member's size apart, the turn included.
std::optional<std::pair<std::size_t, double>> FirstContact(const Workspace& ws, const WorldState& w, int mover, const Track& t,
                                                           const Eigen::Vector3d& obstacle) {
  const std::vector<int> members = Members(w, w.group[static_cast<std::size_t>(mover)]);
  const Pose mover_T_world = w.world_T_object[static_cast<std::size_t>(mover)].inverse();
  double smallest = std::numeric_limits<double>::infinity(), reach = 0;
  std::vector<Pose> mover_T_member;
  for (int m : members) {
    const Object& o = ws.objects[static_cast<std::size_t>(m)];
    smallest = std::min(smallest, o.size.minCoeff());
    mover_T_member.push_back(mover_T_world * w.world_T_object[static_cast<std::size_t>(m)]);
    reach = std::max(reach, mover_T_member.back().translation().norm() + o.size.norm() / 2);
  }
  const double step = std::max(smallest / 4, 1e-9);
  auto hits = [&](const Pose& world_T_mover) {
    for (std::size_t i = 0; i < members.size(); ++i) {
      const Object& o = ws.objects[static_cast<std::size_t>(members[i])];
      const Eigen::Vector3d local = (world_T_mover * mover_T_member[i]).inverse() * obstacle;
      if ((local.cwiseAbs().array() <= (o.size / 2).array()).all()) return true;
    }
    return false;
  };
  std::size_t last_j = 0;
  double last_f = 0;
  if (t.poses.empty()) return std::nullopt;
  if (hits(t.poses.front())) return std::pair<std::size_t, double>{0, 0.0};
  for (std::size_t j = 0; j + 1 < t.poses.size(); ++j) {
    const Pose& a = t.poses[j];
    const Pose& b = t.poses[j + 1];
    const double angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
    const double travel = (b.translation() - a.translation()).norm() + angle * reach;
    int n = std::max(1, static_cast<int>(std::ceil(travel / step)));
    // In joint space the part leaves the chord: at most 0.005 rad a joint
    // between two samples as well.
    if (t.arm && t.joints.size() == t.poses.size())
      n = std::max(n, static_cast<int>(std::ceil((t.joints[j + 1] - t.joints[j]).cwiseAbs().maxCoeff() / 0.005)));
    for (int i = 1; i <= n; ++i) {
      const double f = static_cast<double>(i) / n;
      if (hits(OnSegment(t, j, f))) return std::pair<std::size_t, double>{last_j, last_f};
      last_j = j;
      last_f = f;
    }
  }
  return std::nullopt;
}

/// A fault that struck a command.
struct Strike {
  FaultKind kind;
  bool persistent = false;
  std::string object;
  std::string feature;
  std::string text;
  std::optional<Pose> pose;  ///< an obstacle's position, when the fault gives it
};

}  // namespace

Executor::Executor(const Workspace& workspace, const assembly::GeometricModel* model, planner::PlanOptions plan_options,
                   commands::Options commands_options)
    : ws_(workspace),
      model_(model),
      plan_options_(std::move(plan_options)),
      commands_options_(commands_options),
      robot_(motion::MakeRobot(workspace)) {
  if (robot_) path_validator_ = std::make_unique<motion::PathValidator>(workspace, *robot_);
}

Executor::~Executor() = default;

commands::Refinement Executor::RefinePlan(const planner::PlanResult& plan, const commands::Refinement* previous) const {
  commands::Options options = commands_options_;
  options.solids = solids_.get();  // nullptr before Prepare: Refine builds its own
  return previous ? commands::RefineIncremental(ws_, plan, *previous, options) : commands::Refine(ws_, plan, options);
}

planner::PlanResult Executor::PlanWith(planner::PlanValidator& runtime, std::vector<motion::StepPath>& paths,
                                       const std::vector<std::pair<int, std::vector<MatingPair>>>& executed) const {
  planner::PlanOptions options = plan_options_;
  planner::ChainValidator chain;
  chain.Add(&runtime);
  std::optional<assembly::GeometryValidator> geometry;
  if (model_) {
    geometry.emplace(*model_);
    chain.Add(&*geometry);
  }
  // With an arm, every step's grasp reached and its path planned; a path
  // blocked by a part a later task moves makes the planner's search move
  // that task earlier (docs/motion.md), as `tenon plan` does.
  if (path_validator_) chain.Add(path_validator_.get());
  options.validator = &chain;
  paths.clear();
  // A replan searches only what is left: the executed steps pinned in a
  // copy of the workspace (the validators still see the original; the task
  // indices and features are the same).
  auto plan_in = [&](bool list_order) {
    if (executed.empty()) return planner::Plan(ws_, options);
    return planner::Plan(PinnedWorkspace(ws_, executed, list_order), options);
  };
  planner::PlanResult plan = plan_in(true);
  // Without `order` the list order of the tasks left is kept; a path
  // blocked by a part a later task moves needs that order overturned, as
  // the planner does without `order` (docs/motion.md): then the tasks left
  // are searched in any order.
  const bool precede = std::any_of(plan.nogoods.begin(), plan.nogoods.end(), [](const planner::Nogood& g) { return !g.precede.empty(); });
  if (plan.status != planner::PlanStatus::kPlanned && !executed.empty() && !ws_.has_order && precede) plan = plan_in(false);
  if (plan.status == planner::PlanStatus::kPlanned && path_validator_) paths = path_validator_->PathsOf(plan);
  return plan;
}

bool Executor::Prepare(std::string& reason) {
  if (!solids_) solids_ = std::make_unique<commands::Solids>(ws_);
  RuntimeValidator none(ws_);
  plan_ = PlanWith(none, paths_);
  if (plan_.status != planner::PlanStatus::kPlanned) {
    reason = "no plan (" + planner::ToString(plan_.status) + "): " + plan_.explanation;
    return false;
  }
  commands::Refinement refined = RefinePlan(plan_);
  if (!refined.ok) {
    reason = refined.reason;
    return false;
  }
  refined_ = std::move(refined);
  return true;
}

FaultScope Executor::Scope() const {
  FaultScope scope;
  for (const commands::Step& s : refined_.steps) {
    scope.commands.emplace_back();
    for (const commands::Command& c : s.commands)
      if (std::find(scope.commands.back().begin(), scope.commands.back().end(), c.command) == scope.commands.back().end())
        scope.commands.back().push_back(c.command);
  }
  for (const Object& o : ws_.objects)
    for (const Feature& f : o.features) scope.features.push_back(o.name + "." + f.name);
  return scope;
}

RunResult Executor::Run(const ExecuteOptions& options) const {
  const Workspace& ws = ws_;
  const Robot& robot = ws.robot;
  RunResult r;
  r.plan = plan_;
  r.steps = refined_.steps;
  // The refinement of the plan being executed: a replan refines again only
  // the steps that differ from its steps.
  const commands::Refinement* refinement = &refined_;
  commands::Refinement replanned_refinement;
  r.paths = paths_;
  WorldState w = InitialWorld(ws);
  const WorldState initial = w;
  RuntimeValidator runtime(ws);
  detail::Stream physics(options.seed, 0x7ac71ca1ULL);
  detail::Stream randoms(options.seed, 0xfa0175ULL);
  std::vector<bool> fired(options.faults.size(), false);
  std::vector<std::string> bound(options.faults.size());
  struct RandomPersistent {
    int step;
    std::string command, key;
    FaultKind kind;
  };
  std::vector<RandomPersistent> random_persistent;
  bool stopped = false;

  auto log = [&](Event e) {
    if (e.feedback.result != "success" && e.command != "replan") {
      ++r.failures;
      std::string kind = e.command == "inspect" ? "blocked-feature" : e.command;
      if (!e.feedback.phase.empty()) kind += "-" + e.feedback.phase;
      if (e.feedback.result == "dropped" || e.feedback.result == "pose-not-achieved") kind = e.feedback.result;
      ++r.failures_by_kind[kind];
    }
    if (!e.repair.empty()) {
      ++r.repairs;
      ++r.repairs_by_kind[e.repair_kind];
    }
    r.events.push_back(std::move(e));
    if (options.on_event) options.on_event(w, r.events);
  };
  auto feature_of = [&](FeatureId f) -> const Feature& {
    return ws.objects[static_cast<std::size_t>(f.object)].features[static_cast<std::size_t>(f.feature)];
  };

  std::size_t k = 0;
  while (k < r.steps.size() && !stopped) {
    const commands::Step step = r.steps[k];  // a copy: a replan replaces r.steps
    const int pos = static_cast<int>(k) + 1;
    const int task = step.task;
    const planner::GoalChoice& goal = r.plan.goals[static_cast<std::size_t>(task)];
    const std::vector<MatingPair> mating = goal.mating;
    const std::string key = MatingText(ws, mating);
    const int mover = ws.ObjectIndex(step.moving), holder = ws.ObjectIndex(step.stationary);
    auto event = [&](std::string command) {
      Event e;
      e.step = pos;
      e.task = task + 1;
      e.command = std::move(command);
      return e;
    };
    // The pairs as [moving feature, stationary feature].
    std::vector<std::pair<FeatureId, FeatureId>> pairs;
    for (const MatingPair& p : mating)
      pairs.push_back(p.first.object == mover || w.group[static_cast<std::size_t>(p.first.object)] == w.group[static_cast<std::size_t>(mover)]
                          ? std::pair{p.first, p.second}
                          : std::pair{p.second, p.first});
    const commands::Command* grasp_cmd = nullptr;
    const commands::Command* manip = nullptr;
    const commands::Command* place_cmd = nullptr;
    const commands::Command* approach_cmd = nullptr;
    const commands::Command* first_oppose = nullptr;
    std::vector<const commands::Command*> motions;
    for (const commands::Command& c : step.commands) {
      if (c.command == "grasp") grasp_cmd = &c;
      if (IsManipulation(c.command)) manip = &c;
      if (c.command == "place") place_cmd = &c;
      if (c.command == "approach") approach_cmd = &c;
      if (c.command == "oppose" && !first_oppose) first_oppose = &c;
      if (IsMotion(c.command)) motions.push_back(&c);
    }
    if (!grasp_cmd || !manip || !place_cmd || !approach_cmd || !first_oppose || motions.empty()) {
      r.reason = "step " + std::to_string(pos) + ": its commands lack a grasp, a reorientation or a manipulation";
      stopped = true;
      break;
    }
    const std::string first_motion = motions.front()->command;

    // Faults that strike `command` now.
    auto strike = [&](const std::string& command) -> std::optional<Strike> {
      for (std::size_t i = 0; i < options.faults.size(); ++i) {
        const Fault& f = options.faults[i];
        if (f.step != pos || f.kind == FaultKind::kBlockedFeature) continue;
        const bool named = f.command == command || ((f.command == "move" || f.command == "path") && command == first_motion);
        if (!named) continue;
        if (f.persistent ? (!bound[i].empty() && bound[i] != key) : fired[i]) continue;
        fired[i] = true;
        if (f.persistent) bound[i] = key;
        return Strike{f.kind, f.persistent, f.object, f.feature, ToString(f.kind) + (f.persistent ? " (persistent)" : ""), f.pose};
      }
      for (const RandomPersistent& p : random_persistent)
        if (p.step == pos && p.command == command && p.key == key) return Strike{p.kind, true, "", "", ToString(p.kind) + " (random, persistent)", std::nullopt};
      if (options.fault_rate > 0 && randoms.Uniform() < options.fault_rate) {
        const double v = randoms.Uniform();
        FaultKind kind;
        if (command == "grasp") kind = v < 0.75 ? FaultKind::kSlip : FaultKind::kObstacle;
        else if (command == first_motion) kind = v < 0.5 ? FaultKind::kDrop : FaultKind::kObstacle;
        else if (IsMotion(command)) kind = FaultKind::kDrop;
        else if (command == "thread") kind = FaultKind::kCrossThread;
        else kind = FaultKind::kJam;
        const bool persistent = randoms.Uniform() < 0.25;
        if (persistent) random_persistent.push_back({pos, command, key, kind});
        return Strike{kind, persistent, "", "", ToString(kind) + (persistent ? " (random, persistent)" : " (random)"), std::nullopt};
      }
      return std::nullopt;
    };

    // Turns a failure into a nogood and replans; false when no plan is left.
    auto replan = [&](Learned learned, const std::string& what) -> bool {
      runtime.learned.push_back(learned);
      runtime.executed.clear();
      for (std::size_t i = 0; i < k; ++i) runtime.executed.emplace_back(r.steps[i].task, r.plan.goals[static_cast<std::size_t>(r.steps[i].task)].mating);
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<motion::StepPath> paths;
      planner::PlanResult plan = PlanWith(runtime, paths, runtime.executed);
      r.search_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (plan.status == planner::PlanStatus::kPlanned)
        for (const auto& done : runtime.executed) {
          // The executed goals as they were chosen, with the alternatives
          // they had then and the file's instruction (the pins left them
          // none in this search; `tied_nodes` are the nodes of the network
          // they were chosen in).
          plan.goals[static_cast<std::size_t>(done.first)] = r.plan.goals[static_cast<std::size_t>(done.first)];
        }
      std::optional<commands::Refinement> refined;
      if (plan.status == planner::PlanStatus::kPlanned) refined = RefinePlan(plan, refinement);
      r.repair_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ++r.replans;
      Event e = event("replan");
      const std::string where = "step " + std::to_string(pos) + " (task " + std::to_string(task + 1) + ": " + step.instruction + ")";
      if (plan.status != planner::PlanStatus::kPlanned || !refined || !refined->ok) {
        e.feedback.result = "failure";
        e.feedback.reason = plan.status != planner::PlanStatus::kPlanned ? "no plan left (" + planner::ToString(plan.status) + "): " + plan.explanation
                                                                          : refined->reason;
        if (plan.status != planner::PlanStatus::kPlanned && k > 0) {
          // The search kept the executed steps' choices (pinned): what they
          // hold is part of why nothing is left.
          std::string kept;
          for (const auto& done : runtime.executed)
            kept += (kept.empty() ? "" : "; ") + std::string("task ") + std::to_string(done.first + 1) + " with " + MatingText(ws, done.second);
          e.feedback.reason += "; the executed steps keep their choices: " + kept;
        }
        r.reason = where + ": " + what + "; no alternative is left: " + e.feedback.reason;
        log(e);
        return false;
      }
      bool prefix = true;
      for (std::size_t i = 0; i < k; ++i)
        prefix = prefix && refined->steps[i].task == r.steps[i].task &&
                 SameMating(plan.goals[static_cast<std::size_t>(r.steps[i].task)].mating, r.plan.goals[static_cast<std::size_t>(r.steps[i].task)].mating);
      if (!prefix) {
        e.feedback.result = "failure";
        e.feedback.reason = "the new plan does not keep the executed steps";
        r.reason = where + ": " + what + "; " + e.feedback.reason;
        log(e);
        return false;
      }
      const int new_task = refined->steps[k].task;
      e.feedback.reason = "steps 1.." + std::to_string(k) + " kept; step " + std::to_string(pos) + " is now task " + std::to_string(new_task + 1) +
                          " with " + MatingText(ws, plan.goals[static_cast<std::size_t>(new_task)].mating);
      if (k == 0) e.feedback.reason = "step 1 is now task " + std::to_string(new_task + 1) + " with " + MatingText(ws, plan.goals[static_cast<std::size_t>(new_task)].mating);
      r.plan = std::move(plan);
      r.steps = refined->steps;
      replanned_refinement = std::move(*refined);
      refinement = &replanned_refinement;
      r.paths = std::move(paths);
      log(e);
      return true;
    };

    // A blocked feature, found when the step starts.
    {
      std::optional<FeatureId> blocked;
      std::string fault_text;
      for (std::size_t i = 0; i < options.faults.size() && !blocked; ++i) {
        const Fault& f = options.faults[i];
        if (f.step != pos || f.kind != FaultKind::kBlockedFeature || fired[i]) continue;
        const auto dot = f.feature.find('.');
        const int o = ws.ObjectIndex(f.feature.substr(0, dot));
        const Feature* feat = o >= 0 ? ws.objects[static_cast<std::size_t>(o)].FindFeature(f.feature.substr(dot + 1)) : nullptr;
        if (!feat) continue;
        fired[i] = true;
        blocked = FeatureId{o, static_cast<int>(feat - ws.objects[static_cast<std::size_t>(o)].features.data())};
        fault_text = "blocked-feature";
      }
      if (!blocked && options.fault_rate > 0 && randoms.Uniform() < options.fault_rate / 4) {
        blocked = pairs[static_cast<std::size_t>(randoms.Uniform() * static_cast<double>(pairs.size())) % pairs.size()].second;
        fault_text = "blocked-feature (random)";
      }
      if (blocked) {
        Event e = event("inspect");
        e.object = ws.objects[static_cast<std::size_t>(blocked->object)].name;
        e.feedback.result = "failure";
        e.feedback.reason = FeatureName(ws, *blocked) + " found blocked";
        e.feedback.fault = fault_text;
        bool used_later = false;
        for (std::size_t i = k; i < r.steps.size(); ++i)
          for (const MatingPair& p : r.plan.goals[static_cast<std::size_t>(r.steps[i].task)].mating)
            used_later = used_later || p.first == *blocked || p.second == *blocked;
        Learned l;
        l.feature = *blocked;
        l.reason = FeatureName(ws, *blocked) + " was found blocked during execution";
        if (!options.replan && used_later) {
          r.reason = "step " + std::to_string(pos) + ": " + e.feedback.reason + " (no replanning)";
          log(e);
          stopped = true;
          break;
        }
        if (used_later) {
          e.repair = "nogood: every choice using " + FeatureName(ws, *blocked) + "; replan";
          e.repair_kind = "nogood";
          log(e);
          if (!replan(l, e.feedback.reason)) stopped = true;
          continue;  // the step again, from the new plan
        }
        e.repair = "recorded: " + FeatureName(ws, *blocked) + " is not used by the rest of the plan";
        e.repair_kind = "record";
        runtime.learned.push_back(l);
        log(e);
      }
    }

    // The poses of the step: final, at the mouth (pre-insertion), approach.
    const Pose final_pose = step.world_T_moving;
    const Eigen::Vector3d m0c = place_cmd->args.at(0).point, sc = place_cmd->args.at(1).point;
    const Pose mouth = Translated(final_pose, sc - final_pose * m0c);
    const Pose approach = Translated(mouth, approach_cmd->args.at(1).point - sc);
    const Eigen::Vector3d dir = manip->axes.at(0).direction.normalized();

    // Stabilize the stationary part: the fixture holds it with its mating
    // feature where the commands' first oppose says (the refinement's
    // turn of section 4.7's second subgoal).
    {
      const Feature& sf = feature_of(pairs[0].second);
      const Pose& world_T_s = w.world_T_object[static_cast<std::size_t>(holder)];
      const Eigen::Vector3d n_now = (world_T_s.linear() * sf.normal).normalized();
      const Eigen::Vector3d n_want = first_oppose->args.at(1).direction.normalized();
      Pose turn = Pose::Identity();
      turn.linear() = Eigen::Quaterniond::FromTwoVectors(n_now, n_want).toRotationMatrix();
      turn.translation() = first_oppose->args.at(1).point - turn.linear() * (world_T_s * sf.center);
      Event e = event("fixture");
      e.object = step.stationary;
      if (!turn.isApprox(Pose::Identity(), 1e-12)) {
        MoveGroup(w, holder, turn * world_T_s);
        e.feedback.reason = "held in the fixture, " + FeatureName(ws, pairs[0].second) + " turned to face the approach";
      } else {
        e.feedback.reason = "held in the fixture";
      }
      if (w.place[static_cast<std::size_t>(holder)] == Place::kBench || w.place[static_cast<std::size_t>(holder)] == Place::kTable)
        SetPlace(w, holder, Place::kFixture);
      log(e);
    }

    // The step, with its repairs.
    enum class Phase { kGrasp, kMove, kManipulate };
    Phase phase = Phase::kGrasp;
    std::size_t motion_from = 0;
    commands::Grasp grasp = *grasp_cmd->grasp;
    double force = grasp.force;
    double across = manip->compliance.y();
    std::vector<std::vector<std::string>> tried_grasps;
    int regrips = 0, path_retries = 0, drops = 0;
    Pose pick = w.world_T_object[static_cast<std::size_t>(mover)];
    Place pick_place = w.place[static_cast<std::size_t>(mover)];
    bool replanned = false;
    std::optional<MatingPair> failed_pair;
    // With an arm, the step's motions follow the robot's path
    // (docs/motion.md): the plan's, or one planned now on the world as it
    // is, when that differs from what the plan assumed (a part dropped or
    // put back elsewhere, another grasp).
    std::optional<motion::StepPath> local_path;
    const motion::StepPath* path = nullptr;
    Track remaining;  // the rest of the first motion after an obstacle stopped it
    double mass = 0;
    for (int m : Members(w, w.group[static_cast<std::size_t>(mover)])) mass += commands::Mass(ws.objects[static_cast<std::size_t>(m)], ws.units);

    auto excluded_for_grasp = [&] {
      std::vector<int> excluded;
      for (const auto& pr : pairs) excluded.push_back(pr.first.feature);
      for (const FeatureId& u : w.occupied)
        if (u.object == mover) excluded.push_back(u.feature);
      for (const auto& tried : tried_grasps)
        for (const std::string& name : tried) {
          const auto dot = name.find('.');
          if (const Feature* f = ws.objects[static_cast<std::size_t>(mover)].FindFeature(name.substr(dot + 1)))
            excluded.push_back(static_cast<int>(f - ws.objects[static_cast<std::size_t>(mover)].features.data()));
        }
      return excluded;
    };
    // A grasp of the part where it is now, for the step's final pose (the
    // simulator checks no finger clearance: the commands did at planning).
    auto grasp_problem = [&](const Pose& world_T_pick) {
      commands::GraspProblem gp;
      gp.object = mover;
      gp.world_T_pick = world_T_pick;
      gp.world_T_final = final_pose;
      gp.excluded = excluded_for_grasp();
      gp.mass = mass;
      gp.safety = 2.0;
      return gp;
    };
    auto contact_names = [](const commands::Grasp& g) {
      std::vector<std::string> names;
      for (const auto& c : g.features) names.push_back(c.feature);
      return names;
    };
    // Another grasp than those tried, at the part's pose now; false if none.
    auto another_grasp = [&]() -> bool {
      tried_grasps.push_back(contact_names(grasp));
      bool ok = false;
      commands::Grasp g = commands::ChooseGrasp(ws, grasp_problem(w.world_T_object[static_cast<std::size_t>(mover)]), ok);
      if (!ok) return false;
      for (const auto& tried : tried_grasps)
        if (tried == contact_names(g)) return false;
      grasp = g;
      force = g.force;
      return true;
    };
    // The robot's path for the step as the world is now: the plan's when
    // every part is where the plan's scene of the step has it and the hand
    // holds the part with the commands' grasp, else planned again here.
    auto path_now = [&]() -> const motion::StepPath* {
      const motion::StepPath* planned = k < r.paths.size() ? &r.paths[k] : nullptr;
      const std::vector<motion::StepScene> scenes = motion::StepScenes(ws, r.steps);
      if (k >= scenes.size()) return planned;
      motion::StepScene scene = scenes[k];
      bool same = planned != nullptr && grasp.world_T_gripper.isApprox(scene.world_T_gripper, 1e-9);
      for (std::size_t o = 0; same && o < ws.objects.size(); ++o)
        same = scene.world_T_object[o].isApprox(w.world_T_object[o], 1e-9);
      if (same) return planned;
      scene.world_T_object = w.world_T_object;
      scene.world_T_moving_pick = w.world_T_object[static_cast<std::size_t>(mover)];
      scene.world_T_gripper = grasp.world_T_gripper;
      scene.opening = grasp.opening;
      local_path = motion::PlanStep(ws, *robot_, scene);
      ++r.paths_planned;
      return &*local_path;
    };
    // Puts the held part back where it was picked.
    auto give_back = [&] {
      if (w.engaged_with >= 0) {
        Event b = event("back-out");
        b.object = step.moving;
        MoveGroup(w, mover, approach);
        w.engaged_with = -1;
        SetPlace(w, mover, Place::kHeld);
        log(b);
      }
      if (w.held < 0) return;
      Event e = event("return");
      e.object = step.moving;
      e.feedback.reason = "put back where it was picked";
      MoveGroup(w, mover, pick);
      w.held = -1;
      w.mating_with = -1;
      SetPlace(w, mover, pick_place);
      log(e);
    };
    auto fail_step = [&](Event& e, Learned l) {
      if (!options.replan) {
        r.reason = "step " + std::to_string(pos) + ": " + e.command + " " + e.feedback.result + (e.feedback.reason.empty() ? "" : " (" + e.feedback.reason + ")") + " (no replanning)";
        log(e);
        stopped = true;
        return;
      }
      e.repair = "nogood: " + l.reason + "; replan";
      e.repair_kind = "nogood";
      const std::string what = e.command + " " + e.feedback.result + (e.feedback.reason.empty() ? "" : " (" + e.feedback.reason + ")");
      log(e);
      give_back();
      if (!replan(l, what)) stopped = true;
      replanned = true;
    };
    auto choice_nogood = [&](const std::string& why) {
      Learned l;
      l.task = task;
      l.pairs = mating;
      l.reason = "task " + std::to_string(task + 1) + " with " + key + ": " + why;
      return l;
    };

    while (!stopped && !replanned) {
      if (r.repairs > options.max_repairs) {
        r.reason = "step " + std::to_string(pos) + ": more than " + std::to_string(options.max_repairs) + " repairs";
        stopped = true;
        break;
      }
      if (phase == Phase::kGrasp) {
        // The grasp of the commands holds at the pick pose they assumed; a
        // part that is elsewhere (dropped, or left in a fixture) is grasped
        // where it lies.
        const Pose& now = w.world_T_object[static_cast<std::size_t>(mover)];
        if (!grasp.mating_axes.empty()) {
          const Eigen::Vector3d expected = grasp.mating_axes[0].point;
          const Eigen::Vector3d here = now * feature_of(pairs[0].first).center;
          if ((expected - here).norm() > 1e-9 * std::max(1.0, expected.norm())) {
            bool ok = false;
            commands::Grasp g = commands::ChooseGrasp(ws, grasp_problem(now), ok);
            if (ok) {
              grasp = g;
              force = g.force;
              for (const auto& pr : pairs)
                grasp.mating_axes.push_back({commands::Entity::Kind::kAxis, now * feature_of(pr.first).center,
                                             now.linear() * feature_of(pr.first).normal, "workspace", FeatureName(ws, pr.first) + ".axis"});
            }
          }
        }
        pick = now;
        pick_place = w.place[static_cast<std::size_t>(mover)];
        Event e = event("grasp");
        e.object = step.moving;
        const std::optional<Strike> s = strike("grasp");
        bool overconstrains = false;
        for (const auto& c : grasp.features)
          for (const auto& pr : pairs) overconstrains = overconstrains || c.feature == FeatureName(ws, pr.first);
        const double holding = 2 * robot.gripper.friction * force;
        if (s && s->kind == FaultKind::kObstacle) {
          e.feedback.result = "failure";
          e.feedback.phase = "preshape";
          e.feedback.reason = "obstacle " + (s->object.empty() ? std::string("in the way of the preshaped hand") : s->object);
          e.feedback.fault = s->text;
        } else if (s && s->kind == FaultKind::kSlip) {
          e.feedback.result = "failure";
          e.feedback.phase = "grip";
          e.feedback.reason = "unstable: the part slipped in the fingers";
          e.feedback.fault = s->text;
        } else if (holding < mass * kGravity) {
          e.feedback.result = "failure";
          e.feedback.phase = "grip";
          e.feedback.reason = "unstable: grip " + FormatNumber(holding) + " N < weight " + FormatNumber(mass * kGravity) + " N";
        } else if (overconstrains) {
          e.feedback.result = "failure";
          e.feedback.phase = "grip";
          e.feedback.reason = "overconstrains the next operation: the fingers touch a mating feature";
        }
        if (e.feedback.result == "success") {
          std::string on;
          for (const auto& c : grasp.features) on += (on.empty() ? "" : ", ") + c.feature;
          e.feedback.reason = "on " + on;
          w.held = mover;
          SetPlace(w, mover, Place::kHeld);
          log(e);
          phase = Phase::kMove;
          motion_from = 0;
          continue;
        }
        if (!options.replan) {
          fail_step(e, {});
          break;
        }
        if (e.feedback.phase == "grip" && regrips == 0 && force < robot.gripper.force.max) {
          ++regrips;
          force = std::min(robot.gripper.force.max, 2 * force);
          e.repair = "retry the grip with more force (" + FormatNumber(force) + " N)";
          e.repair_kind = "regrip";
          log(e);
          continue;
        }
        if (another_grasp()) {
          std::string on;
          for (const auto& c : grasp.features) on += (on.empty() ? "" : ", ") + c.feature;
          e.repair = "another grasp, on " + on;
          e.repair_kind = "another-grasp";
          log(e);
          continue;
        }
        fail_step(e, choice_nogood("no grasp of " + step.moving + " succeeds"));
        break;
      }
      if (phase == Phase::kMove) {
        if (robot_ && motion_from == 0 && remaining.poses.empty()) path = path_now();
        if (path && !path->ok) {
          Event e = event(motions.front()->command);
          e.object = step.moving;
          e.feedback.result = "pose-not-achieved";
          e.feedback.reason = "no path of the robot from where " + step.moving + " is: " + path->reason;
          e.feedback.pose = w.world_T_object[static_cast<std::size_t>(mover)];
          e.feedback.unexecuted = {e.feedback.pose->translation(), approach.translation()};
          if (!options.replan) {
            fail_step(e, {});
            break;
          }
          fail_step(e, choice_nogood("the robot has no path for " + step.moving + " from where it is"));
          break;
        }
        bool again = false;
        for (std::size_t i = motion_from; i < motions.size() && !again; ++i) {
          const commands::Command& c = *motions[i];
          const Pose from = w.world_T_object[static_cast<std::size_t>(mover)];
          const Pose to = c.command == "place" ? mouth : approach;
          Event e = event(c.command);
          e.object = step.moving;
          const std::optional<Strike> s = strike(c.command);
          // On the robot's path: the first motion follows its waypoints
          // (the rest of them after an obstacle stopped it), the others
          // are straight (the approach along the insertion axis).
          Track track;
          if (path) {
            if (i == 0 && !remaining.poses.empty()) {
              track = remaining;
            } else if (i == 0) {
              track.poses = path->held;
              track.joints = path->path;
              if (!track.joints.empty() && track.joints.size() == track.poses.size()) {
                track.arm = &robot_->arm;
                track.tool_T_part = robot_->arm.WorldTTool(track.joints.front()).inverse() * track.poses.front();
              }
              if (track.poses.empty() || !track.poses.front().isApprox(from, 1e-9)) {
                track.poses.insert(track.poses.begin(), from);
                if (!track.joints.empty()) track.joints.insert(track.joints.begin(), path->pick);
              }
              if (!track.poses.back().isApprox(to, 1e-9)) {
                track.poses.push_back(to);
                if (!track.joints.empty()) track.joints.push_back(path->pre_insert);
              }
            } else {
              track.poses = {from, to};
            }
          }
          if (s && s->kind == FaultKind::kDrop) {
            const double u = 0.2 + 0.6 * physics.Uniform();
            Pose falling;
            if (path) {
              const auto [j, f] = Locate(track, u);
              falling = OnSegment(track, j, f);
              e.feedback.fell_from = falling;
            } else {
              falling = Interpolate(from, to, u, SafeHeight(ws, w));
            }
            remaining = Track{};
            MoveGroup(w, mover, falling);
            w.held = -1;
            w.mating_with = -1;
            w.engaged_with = -1;
            const Pose landed = detail::Land(ws, w, mover, falling);
            SetPlace(w, mover, Place::kTable);
            e.feedback.result = "dropped";
            e.feedback.reason = "the part fell during the motion";
            e.feedback.landed = landed;
            e.feedback.fault = s->text;
            if (!options.replan) {
              fail_step(e, {});
              again = true;
              break;
            }
            if (++drops <= 3) {
              e.repair = "re-grasp " + step.moving + " where it lies";
              e.repair_kind = "regrasp-dropped";
              log(e);
              phase = Phase::kGrasp;
              again = true;
              break;
            }
            fail_step(e, choice_nogood(step.moving + " drops on the way, again and again"));
            again = true;
            break;
          }
          std::string clear_of_path;
          if (s && s->kind == FaultKind::kObstacle) {
            // Where the motion stops: on the robot's path, before the first
            // contact of the held part's sweep with an obstacle put at a
            // position, or at a random point of it; without an arm, at a
            // random point of the gross motion.
            std::optional<std::pair<std::size_t, double>> stop_at;
            if (path && s->pose) {
              stop_at = FirstContact(ws, w, mover, track, s->pose->translation());
              if (!stop_at) {
                const Eigen::Vector3d& o = s->pose->translation();
                clear_of_path = "obstacle " + (s->object.empty() ? std::string("") : s->object + " ") + "at (" + FormatNumber(o.x()) + ", " +
                                FormatNumber(o.y()) + ", " + FormatNumber(o.z()) + ") is clear of the path";
              }
            } else if (path) {
              stop_at = Locate(track, 0.2 + 0.6 * physics.Uniform());
            }
            if (clear_of_path.empty()) {
              Pose stop;
              Track rest;
              if (path) {
                rest = Remainder(track, stop_at->first, stop_at->second);
                stop = rest.poses.front();
              } else {
                stop = Interpolate(from, to, 0.2 + 0.6 * physics.Uniform(), SafeHeight(ws, w));
              }
              MoveGroup(w, mover, stop);
              e.feedback.result = "pose-not-achieved";
              e.feedback.reason = "obstacle " + (s->object.empty() ? std::string("on the path") : s->object);
              e.feedback.pose = stop;
              if (path) {
                for (const Pose& p : rest.poses) e.feedback.unexecuted.push_back(p.translation());
                e.feedback.unexecuted_joints = rest.joints;
              } else {
                e.feedback.unexecuted = {stop.translation(), to.translation()};
              }
              e.feedback.fault = s->text;
              if (!options.replan) {
                fail_step(e, {});
                again = true;
                break;
              }
              if (path_retries == 0) {
                ++path_retries;
                // The motion goes on from where it stopped (the rest of the
                // robot's path: the motion room's scene holds the
                // workspace's parts only, so it cannot plan around a
                // foreign obstacle).
                e.repair = "another path around the obstacle from the current pose";
                e.repair_kind = "another-path";
                log(e);
                if (path && i == 0) remaining = rest;
                motion_from = i;
                again = true;
                break;
              }
              fail_step(e, choice_nogood("the path to " + FeatureName(ws, pairs[0].second) + " is blocked by " +
                                         (s->object.empty() ? std::string("an obstacle") : s->object)));
              again = true;
              break;
            }
          }
          if (i == 0) remaining = Track{};
          MoveGroup(w, mover, to);
          if (!clear_of_path.empty()) {
            e.feedback.reason = clear_of_path;
            e.feedback.fault = s->text;
          }
          w.mating_with = holder;  // at the approach, or past it
          if (c.command == "place") {
            // At the mouth the part touches the one it is mated to.
            w.engaged_with = holder;
            SetPlace(w, mover, Place::kEngaged);
          }
          log(e);
        }
        if (again) continue;
        phase = Phase::kManipulate;
      }
      if (phase == Phase::kManipulate) {
        Event e = event(manip->command);
        e.object = step.moving;
        const std::optional<Strike> s = strike(manip->command);
        const detail::PoseError error = detail::DrawError(physics, robot, dir);
        const double absorbed = detail::Absorbed(across, robot);
        double amount_done = 0;  // travel past the mouth, length
        if (manip->command == "thread") {
          const Eigen::Vector3d tip = final_pose * m0c;
          const double travel = std::abs((tip - sc).dot(dir));
          const Feature& mf = feature_of(pairs[0].first);
          const double slip_torque = 2 * robot.gripper.friction * force * mf.ProfileSize() / 2;
          e.feedback = detail::Thread(manip->amount, travel, slip_torque, error, absorbed, s && s->kind == FaultKind::kCrossThread,
                                      0.05 + 0.25 * physics.Uniform());
          amount_done = *e.feedback.travel;
        } else {
          const bool jam = s && s->kind == FaultKind::kJam;
          const double jam_fraction = 0.2 + 0.6 * physics.Uniform();
          double inserted = manip->amount;
          failed_pair.reset();
          for (std::size_t i = 0; i < pairs.size(); ++i) {
            const Feature& mf = feature_of(pairs[i].first);
            const Feature& sf = feature_of(pairs[i].second);
            const bool stationary_hollow = IsHollow(sf.type);
            detail::PegInHole fit;
            fit.hole = (stationary_hollow ? sf : mf).ProfileSize();
            // The planner takes a peg within the close-fit tolerance of its
            // hole for a close fit: the model gives it at least that
            // clearance (a peg the size of its hole could not go in at all).
            fit.peg = std::min((stationary_hollow ? mf : sf).ProfileSize(), fit.hole * (1 - ws.tolerances.close_fit));
            fit.chamfer = mf.chamfer + sf.chamfer;
            fit.friction = std::min(ws.objects[static_cast<std::size_t>(mover)].friction, ws.objects[static_cast<std::size_t>(holder)].friction);
            fit.depth = manip->amount;
            // An injected jam strikes the named hole, or the first pair.
            const bool here = jam && (s->feature.empty() ? i == 0 : (s->feature == FeatureName(ws, pairs[i].second) || s->feature == FeatureName(ws, pairs[i].first)));
            const Feedback one = detail::Insert(fit, error, absorbed, here, jam_fraction);
            if (one.result != "success" && *one.inserted < inserted) {
              inserted = *one.inserted;
              e.feedback.result = "failure";
              e.feedback.reason = one.reason + " at " + PairText(ws, {pairs[i].first, pairs[i].second});
              failed_pair = MatingPair{pairs[i].first, pairs[i].second};
            }
          }
          e.feedback.inserted = inserted;
          amount_done = inserted;
        }
        if (s) e.feedback.fault = s->text;
        if (e.feedback.result == "success") {
          MoveGroup(w, mover, final_pose);
          // The validator's allowance for a part seated short (the
          // solid invariant reads it until the release).
          const double seat_travel = manip->command == "thread" ? std::abs((final_pose * m0c - sc).dot(dir)) : manip->amount;
          w.seat_backoff = -dir * 0.25 * seat_travel;
          log(e);
          w.seat_backoff = Eigen::Vector3d::Zero();
          w.engaged_with = -1;
          // Release: the moving side joins the stationary one.
          const int gs = w.group[static_cast<std::size_t>(holder)];
          for (int m : Members(w, w.group[static_cast<std::size_t>(mover)])) w.group[static_cast<std::size_t>(m)] = gs;
          w.held = -1;
          w.mating_with = -1;
          for (int m : Members(w, gs)) w.place[static_cast<std::size_t>(m)] = Place::kMated;
          const OperationSpec& spec = Spec(goal.operation);
          for (const MatingPair& p : mating) {
            w.occupied.insert(w.occupied.end(), {p.first, p.second});
            if (spec.Consumes(feature_of(p.first), feature_of(p.second), ws.tolerances))
              w.consumed.insert(w.consumed.end(), {{p.first, pos}, {p.second, pos}});
          }
          Event rel = event("release");
          rel.object = step.moving;
          log(rel);
          log(event("retreat"));
          ++r.executed;
          ++k;
          break;
        }
        // Half in: the part is engaged, then backed out before any repair.
        MoveGroup(w, mover, Translated(mouth, dir * amount_done));
        w.engaged_with = holder;
        SetPlace(w, mover, Place::kEngaged);
        if (!options.replan) {
          fail_step(e, {});
          break;
        }
        const bool more = across < robot.lateral.max * (1 - 1e-9);
        std::optional<MatingPair> failed = failed_pair;
        if (more) {
          across = std::min(robot.lateral.max, robot.lateral.min * std::pow(robot.lateral.max / robot.lateral.min,
                                                                              std::min(1.0, detail::Absorbed(across, robot) + 0.5)));
          e.repair = "back out, retry with more compliance (across " + FormatNumber(across) + " per N)";
          e.repair_kind = "more-compliance";
          log(e);
          {
            Event b = event("back-out");
            b.object = step.moving;
            b.feedback.reason = "from " + FormatNumber(amount_done) + " in";
            MoveGroup(w, mover, approach);
            w.engaged_with = -1;
            SetPlace(w, mover, Place::kHeld);
            log(b);
          }
          phase = Phase::kMove;
          motion_from = static_cast<std::size_t>(std::find(motions.begin(), motions.end(), place_cmd) - motions.begin());
          continue;
        }
        {
          // Another grasp: the part goes back, the hand takes it otherwise.
          const commands::Grasp before = grasp;
          if (another_grasp()) {
            std::string on;
            for (const auto& c : grasp.features) on += (on.empty() ? "" : ", ") + c.feature;
            e.repair = "back out, another grasp, on " + on;
            e.repair_kind = "another-grasp";
            log(e);
            give_back();
            phase = Phase::kGrasp;
            continue;
          }
          grasp = before;
        }
        Learned l;
        l.task = task;
        if (failed) l.pairs = {*failed};
        else l.pairs = mating;
        l.reason = (failed ? PairText(ws, *failed) : key) + " failed in task " + std::to_string(task + 1) + " (" + e.feedback.reason + ")";
        fail_step(e, l);
        break;
      }
    }
  }
  r.assembled = !stopped && k == r.steps.size();
  r.world = w;
  return r;
}

}  // namespace tenon::execution
