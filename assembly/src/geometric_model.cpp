// The glue between the workspace, the planner and the solid model of the
// subassembly (planner/geometry): building each part, placing the moving part
// of an operation by its spatial relations (section 4.7), and asking the
// accessibility query of section 4.6.

#include "tenon/core/error.hpp"
#include "tenon/core/text.hpp"
#include "tenon/assembly/geometric_model.hpp"

#include "tenon/assembly/relation_compiler.hpp"
#include "tenon/workspace/gripper.hpp"
#include "tenon/workspace/operation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <stdexcept>

#include "tenon/geometry/mesh_error.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/geometry/subassembly.hpp"
#include "tenon/solver/solve.hpp"

namespace tenon::assembly {

namespace g = geometry;

/// The share of a step's insertion travel by which a part may seat short of
/// the nominal depth (a shoulder met first) without that being taken for an
/// interference (docs/geometry.md).
constexpr double kSeatAllowance = 0.25;
using planner::Answer;
using planner::AnswerSource;
using planner::GoalNetwork;
using planner::Nogood;
using planner::Question;

struct GeometricModel::Impl {
  std::vector<std::shared_ptr<const g::PartGeometry>> parts;  ///< per object
};

namespace {

/// Adds to `to` each choice of `from` that it does not hold yet.
void AddUnique(std::vector<std::pair<int, int>>& to, const std::vector<std::pair<int, int>>& from) {
  for (const auto& c : from)
    if (std::find(to.begin(), to.end(), c) == to.end()) to.push_back(c);
}

/// Whether object `x` is at its pose in the file before the step of task
/// `t` in every execution order: no other task names it, or it is fixed and
/// no other fixed part is joined to it by the other tasks (a side holding one
/// fixed part never moves; GeometricModel::Execute brings the other side).
bool UnmovedBefore(const Workspace& ws, int t, int x) {
  std::vector<int> root(ws.objects.size());
  for (std::size_t o = 0; o < root.size(); ++o) root[o] = static_cast<int>(o);
  auto find = [&](int o) {
    while (root[static_cast<std::size_t>(o)] != o) o = root[static_cast<std::size_t>(o)];
    return o;
  };
  bool named = false;
  for (std::size_t u = 0; u < ws.tasks.size(); ++u) {
    if (static_cast<int>(u) == t) continue;
    const int a = ws.ObjectIndex(ws.tasks[u].first), b = ws.ObjectIndex(ws.tasks[u].second);
    named = named || a == x || b == x;
    root[static_cast<std::size_t>(find(a))] = find(b);
  }
  if (!named) return true;
  if (!ws.objects[static_cast<std::size_t>(x)].fixed) return false;
  for (std::size_t o = 0; o < root.size(); ++o)
    if (static_cast<int>(o) != x && ws.objects[o].fixed && find(static_cast<int>(o)) == find(x)) return false;
  return true;
}

std::vector<PairView> Views(const Workspace& ws, const std::vector<MatingPair>& mating) {
  auto view = [&](FeatureId f) {
    const Object& o = ws.objects[static_cast<std::size_t>(f.object)];
    return FeatureView{&o.features[static_cast<std::size_t>(f.feature)], o.name, 0};
  };
  std::vector<PairView> views;
  for (const MatingPair& p : mating) views.push_back({view(p.first), view(p.second)});
  return views;
}

}  // namespace

GeometricModel::GeometricModel(const Workspace& workspace, bool solve_placements)
    : workspace_(&workspace), solve_placements_(solve_placements), impl_(std::make_unique<Impl>()) {
  std::vector<Diagnostic> problems;
  for (const Object& o : workspace.objects) {
    try {
      impl_->parts.push_back(std::make_shared<const g::PartGeometry>(g::PartGeometry::FromObject(o)));
    } catch (const g::MeshError& e) {
      problems.push_back({o.location, "object " + o.name + ": mesh " + e.file() + ": " + e.problem()});
    } catch (const tenon::InvalidArgument& e) {
      problems.push_back({o.location, "object " + o.name + ": cannot build its solid: " + e.what()});
    }
  }
  if (!problems.empty()) throw InvalidInput(std::move(problems));
}

GeometricModel::~GeometricModel() = default;
GeometricModel::GeometricModel(GeometricModel&&) noexcept = default;
GeometricModel& GeometricModel::operator=(GeometricModel&&) noexcept = default;

AssemblyState GeometricModel::Initial() const {
  AssemblyState s;
  const std::size_t n = workspace_->objects.size();
  for (std::size_t i = 0; i < n; ++i) {
    s.world_T_object.push_back(workspace_->objects[i].world_T_object);
    s.group.push_back(static_cast<int>(i));
  }
  s.placed_by.assign(n, {});
  return s;
}

void GeometricModel::Execute(AssemblyState& state, int task, int node, const std::vector<MatingPair>& mating) const {
  const Task& t = workspace_->tasks[static_cast<std::size_t>(task)];
  const int mover = workspace_->ObjectIndex(t.first);
  const int receiver = workspace_->ObjectIndex(t.second);
  auto feature = [&](FeatureId f) -> const Feature& {
    return workspace_->objects[static_cast<std::size_t>(f.object)].features[static_cast<std::size_t>(f.feature)];
  };
  auto pose_of = [&](FeatureId f) -> const kinematics::Pose& { return state.world_T_object[static_cast<std::size_t>(f.object)]; };
  const kinematics::Pose old_T = state.world_T_object[static_cast<std::size_t>(mover)];
  // The pairs are [mover's feature, receiver's feature] (fit, double-insert)
  // or [U's, V's] (thread, U moving): the first of each pair is on the mover.
  const Feature& m = feature(mating[0].first);
  const Feature& r = feature(mating[0].second);
  const Eigen::Vector3d r_center = pose_of(mating[0].second) * r.center;
  const Eigen::Vector3d r_normal = pose_of(mating[0].second).linear() * r.normal;
  // Orient: the mover's normal opposed to the receiver's (the smallest turn
  // from where the mover is).
  const Eigen::Matrix3d turn =
      Eigen::Quaterniond::FromTwoVectors(old_T.linear() * m.normal, -r_normal).toRotationMatrix();
  Eigen::Matrix3d rotation = turn * old_T.linear();
  const OperationSpec& spec = Spec(t.operation);
  const std::vector<PairView> views = Views(*workspace_, mating);
  const double depth = spec.InsertionDepth(views);
  if (mating.size() > 1) {
    // Turn about the first axis so that the second pair lines up.
    const Feature& r2 = feature(mating[1].second);
    const Eigen::Vector3d want = pose_of(mating[1].second) * r2.center - r_center;
    const Eigen::Vector3d have = rotation * (feature(mating[1].first).center - m.center);
    const Eigen::Vector3d a = want - r_normal * r_normal.dot(want);
    const Eigen::Vector3d b = have - r_normal * r_normal.dot(have);
    if (a.norm() > 1e-12 && b.norm() > 1e-12) {
      const double angle = std::atan2(r_normal.dot(b.cross(a)), b.dot(a));
      rotation = Eigen::AngleAxisd(angle, r_normal.normalized()).toRotationMatrix() * rotation;
    }
  }
  kinematics::Pose new_T = kinematics::Pose::Identity();
  new_T.linear() = rotation;
  new_T.translation() = r_center - r_normal * depth - rotation * m.center;
  if (solve_placements_) {
    // The operation's spatial relations (section 4.7), the receiver held
    // still: every pair's axes opposed, and the first pair's moving feature
    // at the depth the operation takes it to on the receiver's axis; the
    // other pairs' centres on their receivers' axes.
    RelationCompiler compiler(*workspace_);
    const int receiver_object = mating[0].second.object;
    compiler.Body(receiver_object, state.world_T_object[static_cast<std::size_t>(receiver_object)], true);
    const int mb = compiler.Body(mating[0].first.object, new_T, false);
    const std::vector<Relation> relations = spec.SpatialRelations(views);
    for (std::size_t i = 0; i < relations.size(); ++i) compiler.Add(relations[i], "step relation " + std::to_string(i));
    solver::Problem& problem = compiler.problem();
    solver::SolverOptions options;
    options.num_starts = 1;
    options.diagnose = false;
    options.find_conflicts = false;
    // A least-squares compromise is the placement even when the relations
    // hold only nearly (distances within the nearly-equal tolerance).
    new_T = solver::Solve(problem, options).bodies[static_cast<std::size_t>(mb)].world_T_body;
  }
  // The mover carries the parts mated to it; then they all join the receiver.
  // A fixed part, and whatever is mated to it, never moves (the robot spec):
  // when the first operand's side holds one and the receiver's does not, the
  // receiver's side is brought to it instead, to the same relative pose.
  kinematics::Pose delta = new_T * old_T.inverse();
  int from = state.group[static_cast<std::size_t>(mover)];
  int to = state.group[static_cast<std::size_t>(receiver)];
  auto holds_fixed = [&](int group) {
    for (std::size_t o = 0; o < state.group.size(); ++o)
      if (state.group[o] == group && workspace_->objects[o].fixed) return true;
    return false;
  };
  int stays = receiver;
  if (from != to && holds_fixed(from) && !holds_fixed(to)) {
    delta = delta.inverse();
    std::swap(from, to);
    stays = mover;
  }
  std::vector<std::pair<int, int>> decided = state.placed_by[static_cast<std::size_t>(stays)];
  if (node >= 0) AddUnique(decided, {{task, node}});
  for (std::size_t o = 0; o < state.group.size(); ++o) {
    if (state.group[o] != from || from == to) continue;
    state.world_T_object[o] = delta * state.world_T_object[o];
    state.group[o] = to;
    AddUnique(state.placed_by[o], decided);
  }
  for (const MatingPair& p : mating) {
    state.occupied.insert(state.occupied.end(), {p.first, p.second});
    // A close fit or a threading makes its features disappear (section 4.6).
    const bool consumed = spec.Consumes(feature(p.first), feature(p.second), workspace_->tolerances);
    if (consumed) state.consumed.insert(state.consumed.end(), {p.first, p.second});
    state.joints.emplace_back(p, consumed);
  }
}

SubassemblyGraph GeometricModel::FeatureGraph(const AssemblyState& state, int object) const {
  SubassemblyGraph g;
  const int group = state.group[static_cast<std::size_t>(object)];
  std::map<FeatureId, int> index;
  auto gone = [&](FeatureId f) { return std::find(state.consumed.begin(), state.consumed.end(), f) != state.consumed.end(); };
  for (std::size_t o = 0; o < workspace_->objects.size(); ++o) {
    if (state.group[o] != group) continue;
    const Object& obj = workspace_->objects[o];
    g.parts.push_back(obj.name);
    for (std::size_t f = 0; f < obj.features.size(); ++f) {
      const FeatureId id{static_cast<int>(o), static_cast<int>(f)};
      if (gone(id)) continue;
      index[id] = static_cast<int>(g.features.size());
      g.features.push_back(id);
      g.names.push_back(obj.name + "." + obj.features[f].name);
    }
  }
  std::set<std::tuple<int, int, int>> seen;
  auto add = [&](FeatureRelation r, FeatureId a, FeatureId b) {
    auto ia = index.find(a), ib = index.find(b);
    if (ia == index.end() || ib == index.end() || a == b) return;
    int x = ia->second, y = ib->second;
    if (r != FeatureRelation::kInclusive && x > y) std::swap(x, y);
    if (seen.insert({static_cast<int>(r), x, y}).second) g.edges.push_back({r, x, y});
  };
  // Each part's own relations among the features still there.
  for (const FeatureId id : g.features) {
    const Object& obj = workspace_->objects[static_cast<std::size_t>(id.object)];
    const Feature& f = obj.features[static_cast<std::size_t>(id.feature)];
    auto other = [&](const std::string& n) { return FeatureId{id.object, obj.FeatureIndex(n)}; };
    for (const auto& n : f.adjacent) add(FeatureRelation::kAdjacent, id, other(n));
    for (const auto& n : f.overlapping) add(FeatureRelation::kOverlapping, id, other(n));
    for (const auto& n : f.inclusive) add(FeatureRelation::kInclusive, id, other(n));
  }
  // The joints: a loose fit's features overlap; the neighbours of the two
  // mating features meet across the joint.
  for (const auto& [pair, consumed] : state.joints) {
    if (!consumed) add(FeatureRelation::kOverlapping, pair.first, pair.second);
    auto neighbours = [&](FeatureId f) {
      std::vector<FeatureId> out;
      const Object& obj = workspace_->objects[static_cast<std::size_t>(f.object)];
      for (const std::string& n : obj.features[static_cast<std::size_t>(f.feature)].Related())
        out.push_back({f.object, obj.FeatureIndex(n)});
      return out;
    };
    for (FeatureId a : neighbours(pair.first))
      for (FeatureId b : neighbours(pair.second)) add(FeatureRelation::kAdjacent, a, b);
  }
  return g;
}

double GeometricModel::ApproachLength(const AssemblyState& state, FeatureId feature,
                                      std::optional<FeatureId> partner) const {
  const auto& objects = workspace_->objects;
  double diagonal = 0.0;
  for (const Object& o : objects) diagonal = std::max(diagonal, o.size.norm());
  // What comes: the partner's side, measured along the partner's own axis
  // (the side is rigid, so its extent along that axis does not change when
  // the step turns it): the union of its parts' boxes projected on the axis.
  double length = diagonal;
  if (partner) {
    const Feature& pf = objects[static_cast<std::size_t>(partner->object)].features[static_cast<std::size_t>(partner->feature)];
    const Eigen::Vector3d axis =
        (state.world_T_object[static_cast<std::size_t>(partner->object)].linear() * pf.normal).normalized();
    double lo = INFINITY, hi = -INFINITY;
    const int group = state.group[static_cast<std::size_t>(partner->object)];
    for (std::size_t o = 0; o < objects.size(); ++o) {
      if (state.group[o] != group) continue;
      const Eigen::AlignedBox3d& box = impl_->parts[o]->bounding_box();
      if (box.isEmpty()) continue;
      for (int i = 0; i < 8; ++i) {
        const double x = axis.dot(state.world_T_object[o] * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    if (hi >= lo && std::isfinite(hi - lo)) length = hi - lo;
  }
  // The fingers holding it reach at most their length beyond it (the
  // workspace's gripper, or the default one: tenon/workspace/gripper.hpp).
  const double finger = WorkspaceGripper(*workspace_).finger.z();
  const Feature& f = objects[static_cast<std::size_t>(feature.object)].features[static_cast<std::size_t>(feature.feature)];
  const double margin = std::isfinite(f.ProfileSize()) ? f.ProfileSize() : 0.0;
  const double approach = length + finger + margin;
  return approach > 0.0 && std::isfinite(approach) ? approach : INFINITY;
}

g::AccessResult GeometricModel::Check(const AssemblyState& state, FeatureId feature, const std::vector<int>& ignore,
                                      std::optional<FeatureId> partner) const {
  g::Subassembly scene;
  for (std::size_t o = 0; o < workspace_->objects.size(); ++o) {
    if (std::find(ignore.begin(), ignore.end(), static_cast<int>(o)) != ignore.end() &&
        static_cast<int>(o) != feature.object)
      continue;
    scene.AddPart(workspace_->objects[o].name, impl_->parts[o], state.world_T_object[o]);
  }
  const Object& object = workspace_->objects[static_cast<std::size_t>(feature.object)];
  g::AccessOptions options;
  options.approach_length = ApproachLength(state, feature, partner);
  // Occupancy is the planner's business (AssemblyState); here only bodies count.
  return scene.Accessibility(object.name, object.features[static_cast<std::size_t>(feature.feature)].name, options);
}

std::optional<GeometricModel::Clash> GeometricModel::FindInterference(const AssemblyState& state,
                                                                      const std::vector<int>& moved,
                                                                      const std::vector<int>& stationary,
                                                                      const g::InterferenceOptions& options) const {
  auto placed = [&](int o) {
    return g::PlacedPart{workspace_->objects[static_cast<std::size_t>(o)].name, impl_->parts[static_cast<std::size_t>(o)],
                         state.world_T_object[static_cast<std::size_t>(o)]};
  };
  for (int a : moved) {
    for (int b : stationary) {
      if (a == b) continue;
      g::InterferenceResult overlap = g::Interference(placed(a), placed(b), options);
      if (overlap.interferes) return Clash{a, b, std::move(overlap)};
    }
  }
  return std::nullopt;
}

std::optional<Answer> GeometryAnswerer::Ask(const Question& q) {
  // The operation in question, on its two parts alone.
  const Workspace& ws = model_.workspace();
  const Task& t = ws.tasks[static_cast<std::size_t>(q.task)];
  const int a = ws.ObjectIndex(t.first), b = ws.ObjectIndex(t.second);
  AssemblyState state = model_.Initial();
  model_.Execute(state, q.task, -1, q.mating);
  std::vector<int> others;
  for (int o = 0; o < static_cast<int>(ws.objects.size()); ++o)
    if (o != a && o != b) others.push_back(o);
  // The feature's partner is one of a later step: not known here.
  const g::AccessResult r = model_.Check(state, q.feature, others);
  if (r.status == g::AccessStatus::kUndecided) return std::nullopt;
  return Answer{r.accessible(), AnswerSource::kGeometry, r.blocked_by};
}

std::optional<Nogood> GeometryValidator::Check(const std::vector<int>& order, const std::vector<int>& choice,
                                               const GoalNetwork& network) {
  const Workspace& ws = model_.workspace();
  AssemblyState state = model_.Initial();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int t = order[k];
    const int node = choice[static_cast<std::size_t>(t)];
    const auto& mating = network.nodes[static_cast<std::size_t>(node)].mating;
    const int mover = ws.ObjectIndex(ws.tasks[static_cast<std::size_t>(t)].first);
    // The robot carries the moving part and what is mated to it.
    const int receiver = ws.ObjectIndex(ws.tasks[static_cast<std::size_t>(t)].second);
    std::vector<int> carried, left, stationary;
    for (int o = 0; o < static_cast<int>(ws.objects.size()); ++o) {
      const int group = state.group[static_cast<std::size_t>(o)];
      (group == state.group[static_cast<std::size_t>(mover)] ? carried : left).push_back(o);
      if (group == state.group[static_cast<std::size_t>(receiver)] && group != state.group[static_cast<std::size_t>(mover)])
        stationary.push_back(o);
    }
    for (const MatingPair& p : mating) {
      // The receiving feature past everything left on the bench or mated;
      // the moving feature past what the robot carries with it; each over
      // the corridor that the other comes through.
      struct Access {
        FeatureId feature;
        const std::vector<int>& ignore;
        FeatureId partner;
      };
      for (const Access& a : {Access{p.second, carried, p.first}, Access{p.first, left, p.second}}) {
        const FeatureId f = a.feature;
        const g::AccessResult r = model_.Check(state, f, a.ignore, a.partner);
        if (r.status != g::AccessStatus::kBlocked) continue;
        Nogood nogood;
        nogood.choices = {{t, node}};
        AddUnique(nogood.choices, state.placed_by[static_cast<std::size_t>(f.object)]);
        std::string blockers;
        for (const std::string& name : r.blocked_by) {
          AddUnique(nogood.choices, state.placed_by[static_cast<std::size_t>(ws.ObjectIndex(name))]);
          blockers += (blockers.empty() ? "" : ", ") + name;
        }
        nogood.parts = r.blocked_by;  // where they are depends on the order: the order's nogood
        const Object& o = ws.objects[static_cast<std::size_t>(f.object)];
        nogood.reason = "goal " + std::to_string(t + 1) + " (" + ws.tasks[static_cast<std::size_t>(t)].text + "): " +
                        o.name + "." + o.features[static_cast<std::size_t>(f.feature)].name +
                        " is not accessible at step " + std::to_string(k + 1) + ", blocked by " + blockers;
        return nogood;
      }
    }
    model_.Execute(state, t, node, mating);
    // At its final pose the moving side must not penetrate the stationary
    // one (a 42 mm bearing in a 41 mm bore). An overlap that goes when the
    // moving side is backed off a quarter of its travel along the insertion
    // axis is a part seated a little short (a shoulder met before the
    // nominal depth), not an interference (docs/geometry.md).
    const g::InterferenceOptions interference;
    std::optional<GeometricModel::Clash> clash;
    double backoff = 0.0;
    if (model_.FindInterference(state, carried, stationary, interference)) {
      const double travel = Spec(ws.tasks[static_cast<std::size_t>(t)].operation).InsertionDepth(Views(ws, mating));
      backoff = travel > 0.0 && std::isfinite(travel) ? kSeatAllowance * travel : 0.0;
      const FeatureId r = mating[0].second;
      const Feature& rf = ws.objects[static_cast<std::size_t>(r.object)].features[static_cast<std::size_t>(r.feature)];
      const Eigen::Vector3d out = (state.world_T_object[static_cast<std::size_t>(r.object)].linear() * rf.normal).normalized();
      AssemblyState backed = state;
      for (int o : carried) backed.world_T_object[static_cast<std::size_t>(o)].pretranslate(backoff * out);
      clash = model_.FindInterference(backed, carried, stationary, interference);
    }
    if (clash) {
      Nogood nogood;
      nogood.choices = {{t, node}};
      AddUnique(nogood.choices, state.placed_by[static_cast<std::size_t>(clash->a)]);
      AddUnique(nogood.choices, state.placed_by[static_cast<std::size_t>(clash->b)]);
      nogood.parts = {ws.objects[static_cast<std::size_t>(clash->a)].name, ws.objects[static_cast<std::size_t>(clash->b)].name};
      // The step's own two parts, each where the file puts it in every
      // order: their poses at the step's end follow from the mating alone,
      // so the clash holds whatever the order.
      const bool own_parts = (clash->a == mover && clash->b == receiver) || (clash->a == receiver && clash->b == mover);
      nogood.every_order = own_parts && UnmovedBefore(ws, t, mover) && UnmovedBefore(ws, t, receiver);      auto name = [&](FeatureId f) {
        const Object& o = ws.objects[static_cast<std::size_t>(f.object)];
        return o.name + "." + o.features[static_cast<std::size_t>(f.feature)].name;
      };
      std::string pairs;
      for (const MatingPair& p : mating) pairs += (pairs.empty() ? "" : " and ") + name(p.first) + " with " + name(p.second);
      const g::InterferenceResult& o = clash->overlap;
      nogood.reason = "goal " + std::to_string(t + 1) + " (" + ws.tasks[static_cast<std::size_t>(t)].text + "): " +
                      ws.objects[static_cast<std::size_t>(clash->a)].name + " penetrates " +
                      ws.objects[static_cast<std::size_t>(clash->b)].name + " at step " + std::to_string(k + 1) +
                      " (mating " + pairs + "): backed off " + FormatNumber(backoff) +
                      " along the insertion axis (a quarter of its travel), they still share " +
                      FormatNumber(100.0 * o.fraction) + "% of " + o.smaller + "'s volume, more than the " +
                      FormatNumber(100.0 * interference.tolerance) + "% tolerance";
      return nogood;
    }
  }
  return std::nullopt;
}

}  // namespace tenon::assembly
