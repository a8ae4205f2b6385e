// Sections 4.7 and 3.3 of the paper: each step's goal refined to spatial
// relationships, those solved into the moving part's pose, and the grasp,
// reorientation and manipulation commands that make them hold.

#include "tenon/commands/refine.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "tenon/assembly/relation_compiler.hpp"
#include "tenon/commands/grasp.hpp"
#include "tenon/commands/whitney.hpp"
#include "tenon/core/text.hpp"
#include "tenon/solver/solve.hpp"
#include "tenon/workspace/keying.hpp"
#include "tenon/workspace/operation.hpp"
#include "tenon/workspace/units.hpp"

namespace tenon::commands {

namespace {

constexpr double kSteelDensity = 7850;  // kg / m^3
constexpr double kPi = 3.14159265358979323846;

std::string Vec(const Eigen::Vector3d& v) {
  return "(" + FormatNumber(v.x()) + ", " + FormatNumber(v.y()) + ", " + FormatNumber(v.z()) + ")";
}

/// The state of the bench as the steps run: poses, rigid groups, used features.
struct Bench {
  std::vector<kinematics::Pose> world_T_object;
  std::vector<int> group;
  std::vector<FeatureId> used;
};

/// The reorientation command of section 3.3 for `r` (its first argument on
/// `moving`, the second on the stationary part at `world_T_s`), or nothing
/// for a predicate without one (on-plane of a point, colinear, engaged,
/// distance): opposed -> oppose, aligned -> align, parallel ->
/// place-parallel, perpendicular -> place-perpendicular, coincident ->
/// place, on-line -> align-point, on-plane of an axis -> coplanar, coplanar
/// planes -> merge, against -> against.
std::optional<Command> RelationCommand(const Workspace& ws, const Relation& r, const std::string& moving,
                                       const kinematics::Pose& world_T_s) {
  static const std::pair<Predicate, const char*> kCommands[] = {
      {Predicate::kOpposed, "oppose"},         {Predicate::kAligned, "align"},
      {Predicate::kParallel, "place-parallel"}, {Predicate::kPerpendicular, "place-perpendicular"},
      {Predicate::kCoincident, "place"},       {Predicate::kOnLine, "align-point"},
      {Predicate::kOnPlane, "coplanar"},       {Predicate::kCoplanar, "merge"},
      {Predicate::kAgainst, "against"}};
  const char* name = nullptr;
  for (const auto& [p, n] : kCommands)
    if (p == r.predicate) name = n;
  if (!name || r.args.size() != 2) return std::nullopt;
  if (r.predicate == Predicate::kOnPlane && r.args[0].entity != EntityKind::kAxis && r.args[0].entity != EntityKind::kThread)
    return std::nullopt;
  auto entity = [&](const EntityRef& ref, bool object_frame) -> std::optional<Entity> {
    const int o = ws.ObjectIndex(ref.object);
    if (o < 0) return std::nullopt;
    const Feature* f = ws.objects[static_cast<std::size_t>(o)].FindFeature(ref.feature);
    if (!f) return std::nullopt;
    Entity e;
    e.kind = ref.entity == EntityKind::kPlane ? Entity::Kind::kPlane
             : ref.entity == EntityKind::kPoint ? Entity::Kind::kPoint
                                                : Entity::Kind::kAxis;
    e.point = object_frame ? f->center : Eigen::Vector3d(world_T_s * f->center);
    e.direction = (object_frame ? f->normal : Eigen::Vector3d(world_T_s.linear() * f->normal)).normalized();
    e.frame = object_frame ? moving : "workspace";
    e.name = ref.object + "." + ref.feature + "." + std::string(FileWord(ref.entity));
    return e;
  };
  const auto a = entity(r.args[0], true), b = entity(r.args[1], false);
  if (!a || !b) return std::nullopt;
  Command c;
  c.command = name;
  c.object = moving;
  c.args = {*a, *b};
  c.amount = (r.predicate == Predicate::kAgainst || r.predicate == Predicate::kCoplanar || r.predicate == Predicate::kOnPlane) ? r.offset : 0;
  return c;
}

bool Planar(FeatureType t) { return t == FeatureType::kRectangularFace || t == FeatureType::kCircularFace; }

/// The moving part's faces that lie, at its final pose `world_T_m`, in the
/// plane of a face of a stationary part (`stationary`, at `world_T`) with
/// their outlines meeting: normals opposed -> against (the face mates, as a
/// collar seated on a block's top), normals equal -> merge (the faces flush,
/// as a pin's end level with the plate around it). Within 1e-6 of the
/// larger part's size.
std::vector<Command> FaceContacts(const Workspace& ws, int mover, const kinematics::Pose& world_T_m,
                                  const std::vector<int>& stationary, const std::vector<kinematics::Pose>& world_T) {
  std::vector<Command> out;
  const Object& m = ws.objects[static_cast<std::size_t>(mover)];
  for (const Feature& fm : m.features) {
    if (!Planar(fm.type)) continue;
    const Eigen::Vector3d cm = world_T_m * fm.center, nm = (world_T_m.linear() * fm.normal).normalized();
    for (int o : stationary) {
      const Object& so = ws.objects[static_cast<std::size_t>(o)];
      const kinematics::Pose& w = world_T[static_cast<std::size_t>(o)];
      const double tol = 1e-6 * std::max({1.0, m.size.maxCoeff(), so.size.maxCoeff()});
      for (const Feature& fs : so.features) {
        if (!Planar(fs.type)) continue;
        const Eigen::Vector3d cs = w * fs.center, ns = (w.linear() * fs.normal).normalized();
        const double d = ns.dot(nm);
        if (std::abs(std::abs(d) - 1) > 1e-9) continue;
        if (std::abs((cm - cs).dot(ns)) > tol) continue;  // not in one plane
        const Eigen::Vector3d across = (cm - cs) - ns * ns.dot(cm - cs);
        if (across.norm() > (fm.ProfileSize() + fs.ProfileSize()) / 2 + tol) continue;  // outlines apart
        Command c;
        c.command = d < 0 ? "against" : "merge";
        c.object = m.name;
        c.args = {Entity{Entity::Kind::kPlane, fm.center, fm.normal.normalized(), m.name, m.name + "." + fm.name + ".plane"},
                  Entity{Entity::Kind::kPlane, cs, ns, "workspace", so.name + "." + fs.name + ".plane"}};
        c.why = d < 0 ? m.name + "." + fm.name + " lies against " + so.name + "." + fs.name + " at the final pose"
                      : m.name + "." + fm.name + " is flush with " + so.name + "." + fs.name + " at the final pose";
        out.push_back(c);
      }
    }
  }
  return out;
}

}  // namespace

RelationSolution SolveStepRelations(const Workspace& ws, int moving, const kinematics::Pose& world_T_start, int stationary,
                                    const kinematics::Pose& world_T_stationary, const std::vector<Relation>& relations,
                                    std::size_t operation_relations) {
  RelationSolution out;
  assembly::RelationCompiler compiler(ws);
  compiler.Body(stationary, world_T_stationary, true);
  const int body = compiler.Body(moving, world_T_start, false);
  for (std::size_t i = 0; i < relations.size(); ++i) {
    try {
      compiler.Add(relations[i], i < operation_relations ? "step relation " + std::to_string(i) : "workspace relation");
    } catch (const std::exception& e) {
      out.error = e.what();
      return out;
    }
  }
  solver::SolverOptions so;
  so.num_starts = 1;
  so.find_conflicts = false;
  const solver::Summary summary = solver::Solve(compiler.problem(), so);
  const solver::BodySolution& solved = summary.bodies[static_cast<std::size_t>(body)];
  out.ok = true;
  out.status = solver::SolveStatusName(summary.status);
  out.world_T_moving = solved.world_T_body;
  out.dof = solved.dof;
  out.free_motions = solved.free_motions;
  return out;
}

double Mass(const Object& object, const std::string& units) {
  if (object.mass) return *object.mass;
  // The file's length unit in metres; the spec's default unit is mm, and an
  // unknown unit is read as mm too (docs/commands.md).
  const double metre = UnitInMm(units).value_or(1) * 1e-3;
  return object.volume * metre * metre * metre * kSteelDensity;
}

namespace {

/// The lowest height (workspace z) of the solids of `members`, each at
/// `moved * world_T_object[o]`: the lowest vertex of their meshes.
double LowestPoint(const Solids& solids, const std::vector<int>& members, const std::vector<kinematics::Pose>& world_T_object,
                   const kinematics::Pose& moved) {
  double lowest = std::numeric_limits<double>::infinity();
  for (int o : members) {
    const kinematics::Pose world_T = moved * world_T_object[static_cast<std::size_t>(o)];
    for (const geometry::TriangleMesh& mesh : solids.part(o).solids())
      for (const Eigen::Vector3d& v : mesh.vertices) lowest = std::min(lowest, (world_T * v).z());
  }
  return lowest;
}

bool SameOperator(const OperatorStructure& a, const OperatorStructure& b) {
  return a.operation == b.operation && a.angle_of_rotation == b.angle_of_rotation && a.receiver_distance == b.receiver_distance &&
         a.insertion_distance == b.insertion_distance && a.threading_rotation == b.threading_rotation;
}

bool SamePose(const kinematics::Pose& a, const kinematics::Pose& b) { return a.matrix() == b.matrix(); }

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool SameInsertion(const StepRecord::Insertion& r, const InsertionTask& t, const ComplianceRanges& g) {
  const InsertionTask& a = r.task;
  const ComplianceRanges& b = r.ranges;
  return SameBits(a.hole_diameter, t.hole_diameter) && SameBits(a.peg_diameter, t.peg_diameter) && SameBits(a.friction, t.friction) &&
         SameBits(a.chamfer, t.chamfer) && SameBits(a.depth, t.depth) && SameBits(a.tip_distance, t.tip_distance) &&
         SameBits(a.lateral_error, t.lateral_error) && SameBits(a.angular_error, t.angular_error) && SameBits(a.hold_force, t.hold_force) &&
         SameBits(a.reference_force, t.reference_force) && SameBits(b.lateral_min, g.lateral_min) && SameBits(b.lateral_max, g.lateral_max) &&
         SameBits(b.axial_min, g.axial_min) && SameBits(b.axial_max, g.axial_max) && SameBits(b.angular_min, g.angular_min) &&
         SameBits(b.angular_max, g.angular_max) && SameBits(b.center_min, g.center_min) && SameBits(b.center_max, g.center_max);
}

/// Refine, taking from `previous` (when given) each step whose record matches.
Refinement RefineSteps(const Workspace& ws, const planner::PlanResult& plan, const Options& options, const Refinement* previous) {
  Refinement out;
  if (plan.status != planner::PlanStatus::kPlanned) {
    out.reason = "no plan to refine: the plan is " + planner::ToString(plan.status);
    return out;
  }
  const std::size_t n = ws.objects.size();
  Bench bench;
  bench.world_T_object.resize(n);
  bench.group.resize(n);
  for (std::size_t o = 0; o < n; ++o) {
    bench.world_T_object[o] = ws.objects[o].world_T_object;
    bench.group[o] = static_cast<int>(o);
  }
  auto members = [&](int g) {
    std::vector<int> m;
    for (std::size_t o = 0; o < n; ++o)
      if (bench.group[o] == g) m.push_back(static_cast<int>(o));
    return m;
  };
  auto fixed_member = [&](int g) -> int {
    for (int o : members(g))
      if (ws.objects[static_cast<std::size_t>(o)].fixed) return o;
    return -1;
  };
  auto group_mass = [&](int g) {
    double m = 0;
    for (int o : members(g)) m += Mass(ws.objects[static_cast<std::size_t>(o)], ws.units);
    return m;
  };
  auto feature = [&](FeatureId f) -> const Feature& {
    return ws.objects[static_cast<std::size_t>(f.object)].features[static_cast<std::size_t>(f.feature)];
  };
  auto name = [&](FeatureId f) { return ws.objects[static_cast<std::size_t>(f.object)].name + "." + feature(f).name; };
  const Robot& robot = ws.robot;
  std::optional<Solids> own_solids;
  const Solids* solids = options.solids;
  if (!solids) solids = &own_solids.emplace(ws);
  long& grasp_evaluations = out.grasp_evaluations;
  auto used_on = [&](int object) {
    std::vector<FeatureId> u;
    for (const FeatureId& f : bench.used)
      if (f.object == object) u.push_back(f);
    return u;
  };
  auto turn_group = [&](int g, const kinematics::Pose& turn) {
    for (int o : members(g)) bench.world_T_object[static_cast<std::size_t>(o)] = turn * bench.world_T_object[static_cast<std::size_t>(o)];
  };
  // Subgoal 2's turn of the stationary side of `holder`: the smallest
  // rotation taking `s0`'s normal to +Z about its centre, then the vertical
  // shift (`rise`) that keeps the side's lowest point where it was: a
  // fixture holds the turned side where it rests (on the table, or on what
  // it stood on), so the turn never sinks it into the bench.
  auto resting_turn = [&](int holder, FeatureId s0, double& rise) {
    const kinematics::Pose& world_T_s = bench.world_T_object[static_cast<std::size_t>(holder)];
    const Eigen::Vector3d ns = (world_T_s.linear() * feature(s0).normal).normalized();
    const Eigen::Vector3d c = world_T_s * feature(s0).center;
    kinematics::Pose turn = kinematics::Pose::Identity();
    turn.linear() = Eigen::Quaterniond::FromTwoVectors(ns, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    turn.translation() = c - turn.linear() * c;
    const std::vector<int> side = members(bench.group[static_cast<std::size_t>(holder)]);
    rise = LowestPoint(*solids, side, bench.world_T_object, kinematics::Pose::Identity()) -
           LowestPoint(*solids, side, bench.world_T_object, turn);
    turn.translation().z() += rise;
    return turn;
  };
  // The end of a step, refined or taken from `previous`: the faces of the
  // moving part that end up against or flush with a face of the stationary
  // side (FaceContacts, on the bench as it is), then the moving side joins
  // the stationary one at the solved pose.
  auto finish = [&](Step& step, StepRecord& record) {
    const int mover = record.moving, gs = bench.group[static_cast<std::size_t>(record.stationary)];
    const int gm = bench.group[static_cast<std::size_t>(mover)];
    const std::vector<Command> faces = FaceContacts(ws, mover, step.world_T_moving, members(gs), bench.world_T_object);
    const auto at = step.commands.begin() + static_cast<std::ptrdiff_t>(record.faces_begin);
    step.commands.insert(step.commands.erase(at, step.commands.begin() + static_cast<std::ptrdiff_t>(record.faces_end)), faces.begin(), faces.end());
    record.faces_end = record.faces_begin + faces.size();
    const kinematics::Pose delta = step.world_T_moving * bench.world_T_object[static_cast<std::size_t>(mover)].inverse();
    for (int o : members(gm)) {
      bench.world_T_object[static_cast<std::size_t>(o)] = delta * bench.world_T_object[static_cast<std::size_t>(o)];
      bench.group[static_cast<std::size_t>(o)] = gs;
    }
    bench.used.insert(bench.used.end(), record.used_added.begin(), record.used_added.end());
  };
  // OptimizeCompliance of an insertion solved before, bit for bit, in this
  // refinement or in `previous`, is that solution (it is deterministic).
  auto solve_insertion = [&](const InsertionTask& it, const ComplianceRanges& ranges, StepRecord& record) {
    const std::vector<StepRecord>* before = previous ? &previous->records : nullptr;
    for (const std::vector<StepRecord>* rs : {static_cast<const std::vector<StepRecord>*>(&out.records), before})
      for (std::size_t i = 0; rs && i < rs->size(); ++i)
        for (const StepRecord::Insertion& done : (*rs)[i].insertions)
          if (SameInsertion(done, it, ranges)) {
            record.insertions.push_back(done);
            return done.solution;
          }
    for (const StepRecord::Insertion& done : record.insertions)
      if (SameInsertion(done, it, ranges)) return done.solution;
    record.insertions.push_back({it, ranges, OptimizeCompliance(it, ranges)});
    return record.insertions.back().solution;
  };
  // The record of each task in `previous` (a plan has a task once).
  std::vector<int> previous_of(ws.tasks.size(), -1);
  if (previous)
    for (std::size_t i = 0; i < previous->records.size() && i < previous->steps.size(); ++i) {
      const int task = previous->records[i].task;
      if (task >= 0 && task < static_cast<int>(ws.tasks.size()) && previous_of[static_cast<std::size_t>(task)] < 0)
        previous_of[static_cast<std::size_t>(task)] = static_cast<int>(i);
    }

  // The parts that a step's grasp could meet, as its grasp sees them: every
  // object but the moving part (those carried with it marked), at its pose
  // on the bench, the stationary side turned by `turn` (subgoal 2) when the
  // step is yet to turn it.
  auto clearance_poses = [&](int mover, const Eigen::AlignedBox3d& region, const std::optional<kinematics::Pose>& turn,
                             int stationary) {
    std::vector<GraspProblem::Obstacle> obstacles;
    const int gm = bench.group[static_cast<std::size_t>(mover)], gs = bench.group[static_cast<std::size_t>(stationary)];
    for (std::size_t o = 0; o < n; ++o)
      if (static_cast<int>(o) != mover)
        obstacles.push_back({static_cast<int>(o), turn && bench.group[o] == gs ? *turn * bench.world_T_object[o] : bench.world_T_object[o],
                             bench.group[o] == gm});
    std::vector<std::pair<int, kinematics::Pose>> poses;
    for (int i : ObstaclesMeeting(*solids, obstacles, region))
      poses.emplace_back(obstacles[static_cast<std::size_t>(i)].object, obstacles[static_cast<std::size_t>(i)].world_T_object);
    return poses;
  };
  // The same parts in the record's clearance region, at the same poses.
  auto same_clearance_scope = [&](const StepRecord& r) {
    const auto now = clearance_poses(r.moving, r.clearance_region, r.turn, r.stationary);
    return std::equal(now.begin(), now.end(), r.clearance_poses.begin(), r.clearance_poses.end(),
                      [](const auto& x, const auto& y) { return x.first == y.first && SamePose(x.second, y.second); });
  };

  for (std::size_t k = 0; k < plan.sequence.size(); ++k) {
    const int t = plan.sequence[k];
    const planner::GoalChoice& goal = plan.goals[static_cast<std::size_t>(t)];
    const Task& task = ws.tasks[static_cast<std::size_t>(t)];
    const OperationSpec& spec = Spec(task.operation);
    const std::string where = "step " + std::to_string(k + 1) + " (task " + std::to_string(t + 1) + ": " + task.text + ")";
    const int a = ws.ObjectIndex(task.first), b = ws.ObjectIndex(task.second);
    const int ga = bench.group[static_cast<std::size_t>(a)], gb = bench.group[static_cast<std::size_t>(b)];
    // A step of the refinement before that read the same of the bench (its
    // record, StepRecord) is taken as it was, its flush faces found again.
    if (previous && previous_of[static_cast<std::size_t>(t)] >= 0) {
      const std::size_t i = static_cast<std::size_t>(previous_of[static_cast<std::size_t>(t)]);
      const StepRecord& r = previous->records[i];
      if (r.mating.size() == goal.mating.size() &&
          std::equal(r.mating.begin(), r.mating.end(), goal.mating.begin(),
                     [](const MatingPair& x, const MatingPair& y) { return x.first == y.first && x.second == y.second; }) &&
          SameOperator(r.op, goal.op) && SamePose(r.first_pose, bench.world_T_object[static_cast<std::size_t>(a)]) &&
          SamePose(r.second_pose, bench.world_T_object[static_cast<std::size_t>(b)]) && r.first_side == members(ga) &&
          r.second_side == members(gb) && r.used == used_on(r.moving) && r.fingers_checked == options.finger_clearance &&
          (!options.finger_clearance || same_clearance_scope(r)) &&
          // The turn's rest reads every member of the stationary side.
          (!r.turn || [&] {
            double rise = 0;
            const FeatureId s0 = r.moving == a ? goal.mating[0].second : goal.mating[0].first;
            return SamePose(resting_turn(r.stationary, s0, rise), *r.turn);
          }())) {
        StepRecord record = r;
        Step step = previous->steps[i];
        if (record.turn) turn_group(bench.group[static_cast<std::size_t>(record.stationary)], *record.turn);
        finish(step, record);
        out.grasp_evaluations += record.grasp_evaluations;
        out.compliance_evaluations += record.compliance_evaluations;
        out.steps.push_back(std::move(step));
        out.records.push_back(std::move(record));
        ++out.reused;
        continue;
      }
    }
    StepRecord record;
    record.task = t;
    record.mating = goal.mating;
    record.op = goal.op;
    record.first_side = members(ga);
    record.second_side = members(gb);
    record.first_pose = bench.world_T_object[static_cast<std::size_t>(a)];
    record.second_pose = bench.world_T_object[static_cast<std::size_t>(b)];
    record.fingers_checked = options.finger_clearance;
    const long grasp_before = out.grasp_evaluations, compliance_before = out.compliance_evaluations;
    Step step;
    step.task = t;
    step.instruction = task.text;
    step.operation = task.operation;

    // Which part moves (spec: never a fixed part or one mated to a fixed
    // part; otherwise the lighter side; ties the task's first object).
    const int fa = fixed_member(ga), fb = fixed_member(gb);
    bool first_moves = true;
    auto held = [&](int object, int fixed) {
      const std::string& o = ws.objects[static_cast<std::size_t>(object)].name;
      return fixed == object ? o + " is fixed" : o + " is mated to " + ws.objects[static_cast<std::size_t>(fixed)].name + ", which is fixed";
    };
    if (fa >= 0 && fb >= 0) {
      out.reason = where + ": neither part can move: " + held(a, fa) + " and " + held(b, fb);
      out.failed_step = static_cast<int>(k);
      out.failed_what = "fixed";
      return out;
    } else if (fa >= 0) {
      first_moves = false;
      step.why_moving = held(a, fa);
    } else if (fb >= 0) {
      step.why_moving = held(b, fb);
    } else {
      const double ma = group_mass(ga), mb = group_mass(gb);
      const bool tie = std::abs(ma - mb) <= 1e-9 * std::max(ma, mb);
      first_moves = tie || ma < mb;
      step.why_moving = tie ? "equal masses (" + FormatNumber(ma) + " kg): the task's first object moves"
                            : "the lighter side moves (" + FormatNumber(std::min(ma, mb)) + " kg against " +
                                  FormatNumber(std::max(ma, mb)) + " kg)";
    }
    const int mover = first_moves ? a : b, holder = first_moves ? b : a;
    const int gm = bench.group[static_cast<std::size_t>(mover)], gs = bench.group[static_cast<std::size_t>(holder)];
    const bool holder_fixed = fixed_member(gs) >= 0;
    record.moving = mover;
    record.stationary = holder;
    record.used = used_on(mover);
    step.moving = ws.objects[static_cast<std::size_t>(mover)].name;
    step.stationary = ws.objects[static_cast<std::size_t>(holder)].name;
    step.carried = {step.moving};
    for (int o : members(gm))
      if (o != mover) step.carried.push_back(ws.objects[static_cast<std::size_t>(o)].name);

    // The pairs, [moving feature, stationary feature].
    std::vector<std::pair<FeatureId, FeatureId>> pairs;
    std::vector<PairView> views;
    for (const MatingPair& p : goal.mating) {
      pairs.push_back(first_moves ? std::pair{p.first, p.second} : std::pair{p.second, p.first});
      views.push_back({{&feature(p.first), ws.objects[static_cast<std::size_t>(p.first.object)].name, 0},
                       {&feature(p.second), ws.objects[static_cast<std::size_t>(p.second.object)].name, 0}});
    }
    const double depth = spec.InsertionDepth(views);

    // Subgoal 1: stabilize the stationary part (mandatory).
    step.subgoals.push_back({"stabilize " + step.stationary, true, holder_fixed ? "holds" : "applied",
                             holder_fixed ? held(holder, fixed_member(gs)) : "held in a fixture"});
    // Subgoal 2: its mating feature's normal parallel to the workspace Z
    // axis (desirable): applied by turning the stationary side about the
    // feature's centre, relaxed when a fixed part holds it otherwise.
    {
      const FeatureId s0 = pairs[0].second;
      const kinematics::Pose& world_T_s = bench.world_T_object[static_cast<std::size_t>(holder)];
      const Eigen::Vector3d ns = (world_T_s.linear() * feature(s0).normal).normalized();
      Subgoal z{"orient " + step.stationary + ": " + feature(s0).name + "'s normal parallel to the workspace Z axis",
                false, "holds", ""};
      if (ns.dot(Eigen::Vector3d::UnitZ()) < 1 - 1e-9) {
        if (holder_fixed) {
          z.status = "relaxed";
          z.note = held(holder, fixed_member(gs)) + " with " + name(s0) + "'s normal along " + Vec(ns);
        } else {
          const Eigen::Vector3d c = world_T_s * feature(s0).center;
          double rise = 0;
          const kinematics::Pose turn = resting_turn(holder, s0, rise);
          turn_group(gs, turn);
          record.turn = turn;
          z.status = "applied";
          const double angle = std::acos(std::clamp(ns.dot(Eigen::Vector3d::UnitZ()), -1.0, 1.0)) * 180 / kPi;
          z.note = step.stationary + " turned " + FormatNumber(angle) + " deg about " + name(s0) + "'s centre (from " + Vec(ns) + ")" +
                   (std::abs(rise) > 1e-9 * std::max(1.0, std::abs(c.z())) ? ", then " + std::string(rise > 0 ? "raised " : "lowered ") + FormatNumber(std::abs(rise)) +
                                                 " so that its lowest point rests where it did"
                                           : "");
        }
      }
      step.subgoals.push_back(z);
    }
    const int dbl = static_cast<int>(pairs.size()) > 1;
    std::string ms, ss;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      ms += (i ? " and " : "") + name(pairs[i].first);
      ss += (i ? " and " : "") + name(pairs[i].second);
    }
    step.subgoals.push_back({"orient " + step.moving + ": the normal " + std::string(dbl ? "axes of " : "axis of ") + ms +
                                 " opposed to " + ss, true, "solved", ""});
    if (task.operation == Operation::kThread) {
      step.subgoals.push_back({"move " + step.moving + " along the axis until the threads are in contact", true, "solved", ""});
      step.subgoals.push_back({"turn " + step.moving + " about the merged axes by " + FormatNumber(goal.op.threading_rotation) +
                                   " deg (width / pitch turns)", true, "solved", "monitored by force feedback"});
    } else {
      step.subgoals.push_back({"move " + step.moving + " along the normal until " + ms + " is " + FormatNumber(depth) +
                                   " below " + ss + (dbl ? " (the smaller of the two depths)" : " (its depth)"),
                               true, "solved", ""});
    }

    // The relations of the operation, with the first argument on the moving
    // part: opposed is symmetric, and with the axes opposed, a point on the
    // other's axis and at -depth from the other's plane is symmetric too
    // ((c2 - c1) . n1 = -depth when (c1 - c2) . n2 = -depth and n1 = -n2).
    step.relations = spec.SpatialRelations(views);
    if (!first_moves)
      for (Relation& r : step.relations) {
        std::swap(r.args[0].object, r.args[1].object);
        std::swap(r.args[0].feature, r.args[1].feature);
      }

    // Solve for the moving part, the stationary one held, started from the
    // closed form: the smallest turn opposing the first pair's normals, then
    // (double insert) a turn about that axis lining the second pair up.
    const kinematics::Pose old_T = bench.world_T_object[static_cast<std::size_t>(mover)];
    const kinematics::Pose& world_T_s = bench.world_T_object[static_cast<std::size_t>(holder)];
    const Feature& m0 = feature(pairs[0].first);
    const Feature& s0 = feature(pairs[0].second);
    const Eigen::Vector3d s_center = world_T_s * s0.center;
    const Eigen::Vector3d s_normal = (world_T_s.linear() * s0.normal).normalized();
    Eigen::Matrix3d rotation =
        Eigen::Quaterniond::FromTwoVectors(old_T.linear() * m0.normal, -s_normal).toRotationMatrix() * old_T.linear();
    if (dbl) {
      const Eigen::Vector3d want = world_T_s * feature(pairs[1].second).center - s_center;
      const Eigen::Vector3d have = rotation * (feature(pairs[1].first).center - m0.center);
      const Eigen::Vector3d p = want - s_normal * s_normal.dot(want), q = have - s_normal * s_normal.dot(have);
      if (p.norm() > 1e-12 && q.norm() > 1e-12)
        rotation = Eigen::AngleAxisd(std::atan2(s_normal.dot(q.cross(p)), q.dot(p)), s_normal).toRotationMatrix() * rotation;
    }
    // Section 4.7: for a FIT with an angle of rotation, the turn about the
    // axis that lines the keying details up (Huber's grooves of B with the
    // flanges of A), between the opposing (3) and the move along the axis (4).
    std::optional<Command> keying;
    if (goal.op.angle_of_rotation > 0) {
      auto keys = [&](FeatureId f) {
        std::vector<int> out;
        const Object& o = ws.objects[static_cast<std::size_t>(f.object)];
        for (const std::string& r : feature(f).Related()) {
          const int i = o.FeatureIndex(r);
          if (i >= 0 && IsKeyingDetail(o.features[static_cast<std::size_t>(i)].DetailKind())) out.push_back(i);
        }
        return out;
      };
      const std::vector<int> mk = keys(pairs[0].first), sk = keys(pairs[0].second);
      const Eigen::Vector3d e1 = s_normal.unitOrthogonal(), e2 = s_normal.cross(e1);
      // A key's angle about the axis (world), or nothing when it sits on it.
      auto angle = [&](const Eigen::Vector3d& d) -> std::optional<double> {
        const Eigen::Vector3d p = d - s_normal * s_normal.dot(d);
        if (p.norm() <= 1e-9 * std::max(1.0, d.norm())) return std::nullopt;
        return std::atan2(p.dot(e2), p.dot(e1));
      };
      std::vector<std::pair<int, double>> ma, sa;
      for (int i : mk)
        if (auto t = angle(rotation * (ws.objects[static_cast<std::size_t>(mover)].features[static_cast<std::size_t>(i)].center - m0.center)))
          ma.emplace_back(i, *t);
      for (int i : sk)
        if (auto t = angle(world_T_s.linear() * (ws.objects[static_cast<std::size_t>(holder)].features[static_cast<std::size_t>(i)].center - s0.center)))
          sa.emplace_back(i, *t);
      auto wrap = [](double x) { return std::remainder(x, 2 * kPi); };
      if (!ma.empty() && !sa.empty()) {
        // Each candidate turn brings the first moving key onto a stationary
        // one; the best lines every moving key up with its nearest (the
        // least sum of misfits), then the smallest turn.
        double best = 0, best_cost = INFINITY;
        for (const auto& [j, ts] : sa) {
          const double delta = wrap(ts - ma[0].second);
          double cost = 0;
          for (const auto& [i, tm] : ma) {
            double least = INFINITY;
            for (const auto& [jj, t2] : sa) least = std::min(least, std::abs(wrap(tm + delta - t2)));
            cost += least;
          }
          if (cost < best_cost - 1e-9 || (cost <= best_cost + 1e-9 && std::abs(delta) < std::abs(best) - 1e-12)) best = delta, best_cost = cost;
        }
        rotation = Eigen::AngleAxisd(best, s_normal).toRotationMatrix() * rotation;
        const Object& mo = ws.objects[static_cast<std::size_t>(mover)];
        const Object& so = ws.objects[static_cast<std::size_t>(holder)];
        std::string pairing;
        int first_s = sa[0].first;
        for (std::size_t q = 0; q < ma.size(); ++q) {
          int nearest = sa[0].first;
          double least = INFINITY;
          for (const auto& [jj, t2] : sa)
            if (const double d = std::abs(wrap(ma[q].second + best - t2)); d < least - 1e-12) least = d, nearest = jj;
          if (q == 0) first_s = nearest;
          pairing += (q ? ", " : "") + mo.name + "." + mo.features[static_cast<std::size_t>(ma[q].first)].name + " to " + so.name + "." +
                     so.features[static_cast<std::size_t>(nearest)].name;
        }
        const double degrees = best * 180 / kPi;
        step.keying_rotation = degrees;
        step.subgoals.insert(step.subgoals.end() - 1,
                             {"rotate " + step.moving + " about " + name(pairs[0].first) + "'s normal axis by " + FormatNumber(degrees) +
                                  " deg to line up the keying details (" + pairing + ")",
                              true, "solved", "angle of rotation up to " + FormatNumber(goal.op.angle_of_rotation) + " deg"});
        // The command: the first key's radial line (object frame) parallel to
        // its partner's (workspace), in the plane across the axis.
        const Feature& kf = mo.features[static_cast<std::size_t>(ma[0].first)];
        const Feature& ks = so.features[static_cast<std::size_t>(first_s)];
        const Eigen::Vector3d mn = m0.normal.normalized();
        Eigen::Vector3d radial_m = kf.center - m0.center;
        radial_m = (radial_m - mn * mn.dot(radial_m)).normalized();
        Eigen::Vector3d radial_s = world_T_s.linear() * (ks.center - s0.center);
        radial_s = (radial_s - s_normal * s_normal.dot(radial_s)).normalized();
        Command c;
        c.command = "place-parallel";
        c.object = step.moving;
        c.args = {Entity{Entity::Kind::kAxis, kf.center, radial_m, step.moving, mo.name + "." + kf.name + ".radial"},
                  Entity{Entity::Kind::kAxis, world_T_s * ks.center, radial_s, "workspace", so.name + "." + ks.name + ".radial"},
                  Entity{Entity::Kind::kPlane, world_T_s * ks.center, s_normal, "workspace", ""}};
        c.amount = degrees;
        c.why = "turn " + FormatNumber(degrees) + " deg about the mating axis so that the keys line up (" + pairing + ")";
        keying = c;
      }
    }
    kinematics::Pose guess = kinematics::Pose::Identity();
    guess.linear() = rotation;
    guess.translation() = s_center - s_normal * depth - rotation * m0.center;
    // The workspace's own `relations` between the two parts of the task join
    // the step's (first argument on the moving part where the predicate
    // allows the swap): their commands follow the operation's.
    const std::size_t operation_relations = step.relations.size();
    for (const Relation& wr : ws.relations) {
      if (wr.args.size() != 2) continue;
      const int o0 = ws.ObjectIndex(wr.args[0].object), o1 = ws.ObjectIndex(wr.args[1].object);
      Relation r = wr;
      if (o0 == mover && o1 == holder) {
      } else if (o0 == holder && o1 == mover) {
        const Predicate p = r.predicate;
        if (p == Predicate::kOnPlane || p == Predicate::kOnLine) continue;  // not expressible with the moving side first
        std::swap(r.args[0], r.args[1]);
        if (p == Predicate::kCoplanar) r.offset = -r.offset;  // along the other plane's normal, which is the same one
      } else {
        continue;
      }
      step.relations.push_back(r);
    }
    const RelationSolution solved = SolveStepRelations(ws, mover, guess, holder, world_T_s, step.relations, operation_relations);
    if (!solved.ok) {
      out.reason = where + ": the relation cannot be solved: " + solved.error;
      out.failed_step = static_cast<int>(k);
      out.failed_what = "relations";
      return out;
    }
    step.world_T_moving = solved.world_T_moving;
    step.solve_status = solved.status;
    step.dof = solved.dof;
    for (const solver::FreeMotion& f : solved.free_motions) step.free_motions.push_back(f.description);

    // The commands.
    const std::string verb(spec.Name());
    auto entity = [&](Entity::Kind kind, const Eigen::Vector3d& p, const Eigen::Vector3d& d, std::string frame, std::string nm) {
      return Entity{kind, p, d, std::move(frame), std::move(nm)};
    };
    std::vector<int> excluded;
    for (const auto& pr : pairs) excluded.push_back(pr.first.feature);
    for (const FeatureId& u : bench.used)
      if (u.object == mover) excluded.push_back(u.feature);
    double carried_mass = 0;
    for (int o : members(gm)) carried_mass += Mass(ws.objects[static_cast<std::size_t>(o)], ws.units);
    const double standoff = options.approach_distance > 0 ? options.approach_distance : std::max(m0.ProfileSize(), 1e-3);
    // The grasp problem: the part at the pick and at its final pose, the last
    // approach along the stationary feature's normal, every other part to
    // clear (those carried with it at the final pose, moved with it).
    const kinematics::Pose delta_T = step.world_T_moving * old_T.inverse();
    GraspProblem gp;
    gp.object = mover;
    gp.world_T_pick = old_T;
    gp.world_T_final = step.world_T_moving;
    gp.approach = -s_normal;
    gp.standoff = standoff;
    gp.excluded = excluded;
    if (task.operation != Operation::kThread)
      for (const auto& pr : pairs) gp.entering.push_back({pr.first.feature, depth});
    gp.mass = carried_mass;
    gp.safety = options.grip_safety;
    gp.load_point = m0.center;
    gp.load_axis = m0.normal;
    for (std::size_t o = 0; o < n; ++o) {
      if (static_cast<int>(o) == mover) continue;
      const bool with_it = bench.group[o] == gm;
      gp.obstacles.push_back({static_cast<int>(o), with_it ? delta_T * bench.world_T_object[o] : bench.world_T_object[o], with_it});
    }
    gp.solids = options.finger_clearance ? solids : nullptr;
    bool grasp_ok = false;
    ClearanceScope scope;
    Grasp grasp = ChooseGrasp(ws, gp, grasp_ok, options.grasp, &scope);
    grasp_evaluations += grasp.evaluations;
    record.clearance_region = scope.region;
    auto no_grasp = [&]() {
      out.reason = where + ": no feasible grasp: " + grasp.why;
      out.failed_step = static_cast<int>(k);
      out.failed_what = "grasp";
      return out;
    };
    if (!grasp_ok) return no_grasp();
    for (const auto& pr : pairs) {
      const Feature& mf = feature(pr.first);
      grasp.mating_axes.push_back(entity(Entity::Kind::kAxis, old_T * mf.center, old_T.linear() * mf.normal, "workspace", name(pr.first) + ".axis"));
    }
    ComplianceChoice& cc = step.compliance;
    const Robot::Gripper gripper = EffectiveGripper(ws);
    const double weight = carried_mass * 9.81;
    double thread_diameter = 0;
    auto choose_compliance = [&]() -> bool {
      // Compliance: NLopt over Whitney's quasi-static model (FIT,
      // DOUBLE-INSERT: the first pair; the hollow feature is the hole, the
      // other the peg, whichever moves) or the thread-start model.
      ComplianceChoice& cc = step.compliance;
      const Robot::Gripper gripper = EffectiveGripper(ws);
      const double weight = carried_mass * 9.81;
      {
        const Feature& hole = IsHollow(feature(goal.mating[0].second).type) ? feature(goal.mating[0].second) : feature(goal.mating[0].first);
        const Feature& peg = &hole == &feature(goal.mating[0].second) ? feature(goal.mating[0].first) : feature(goal.mating[0].second);
        const double D = hole.ProfileSize(), d = peg.ProfileSize();
        thread_diameter = D;
        const Eigen::Vector3d axis = (old_T.linear() * m0.normal).normalized();
        cc.tip_distance = std::abs((old_T * m0.center - grasp.world_T_gripper.translation()).dot(axis));
        cc.friction = std::min(ws.objects[static_cast<std::size_t>(a)].friction, ws.objects[static_cast<std::size_t>(b)].friction);
        cc.lateral_error = robot.accuracy_position;
        cc.angular_error = robot.accuracy_angle * kPi / 180;
        cc.chamfer = hole.chamfer + peg.chamfer;
        ComplianceRanges ranges{robot.lateral.min, robot.lateral.max, robot.axial.min, robot.axial.max,
                                robot.angular.min, robot.angular.max, robot.center.min, robot.center.max};
        const double reference = 2 * gripper.friction * gripper.force.min;
        bool feasible = false;
        std::string why;
        if (task.operation == Operation::kThread) {
          cc.model = "thread-start";
          ThreadTask tt;
          tt.diameter = D;
          tt.pitch = std::max(hole.pitch, peg.pitch);
          tt.chamfer = cc.chamfer;
          tt.friction = cc.friction;
          tt.tip_distance = cc.tip_distance;
          tt.lateral_error = cc.lateral_error;
          tt.angular_error = cc.angular_error;
          tt.start_force = reference;
          const ThreadSolution ts = OptimizeThreadCompliance(tt, ranges);
          feasible = ts.feasible;
          why = ts.why;
          cc.chamfer_crossing = cc.lateral_error <= tt.chamfer + tt.pitch / 2;
          cc.lateral = ts.compliance.lateral;
          cc.axial = ts.compliance.axial;
          cc.angular = ts.compliance.angular;
          cc.center = ts.compliance.center;
          cc.peak_force = ts.axial_force;
          cc.peak_phase = "thread start";
          cc.measure = ts.measure;
          cc.evaluations = ts.evaluations;
          out.compliance_evaluations += ts.evaluations;
        } else {
          cc.model = "peg-in-hole";
          cc.clearance_ratio = ClearanceRatio(D, d);
          InsertionTask it;
          it.hole_diameter = D;
          it.peg_diameter = d;
          it.friction = cc.friction;
          it.chamfer = cc.chamfer;
          it.depth = depth;
          it.tip_distance = cc.tip_distance;
          it.lateral_error = cc.lateral_error;
          it.angular_error = cc.angular_error;
          it.hold_force = 2 * gripper.friction * gripper.force.max / options.grip_safety - weight;
          it.reference_force = reference;
          const ComplianceSolution cs = solve_insertion(it, ranges, record);
          feasible = cs.feasible;
          why = cs.why;
          cc.chamfer_crossing = cc.lateral_error <= std::max(0.0, (D - d) / 2) + cc.chamfer + 1e-12;
          cc.wedging_free = feasible && !cs.worst.wedging;
          cc.jamming_free = feasible && !cs.worst.jamming;
          cc.two_point = cs.worst.two_point;
          cc.two_point_depth = std::isfinite(cs.worst.two_point_depth) ? cs.worst.two_point_depth : 0;
          cc.tilt = cs.worst.tilt;
          cc.lateral = cs.compliance.lateral;
          cc.axial = cs.compliance.axial;
          cc.angular = cs.compliance.angular;
          cc.center = cs.compliance.center;
          cc.peak_force = cs.worst.peak_force;
          cc.peak_phase = cs.worst.phase;
          cc.required_lateral = cs.required_lateral;
          cc.measure = cs.measure;
          cc.evaluations = cs.evaluations;
          out.compliance_evaluations += cs.evaluations;
        }
        cc.why = why;
        if (!feasible) {
          out.reason = where + ": no feasible insertion of " + name(pairs[0].first) + " into " + name(pairs[0].second) + ": " + why;
          out.failed_step = static_cast<int>(k);
          out.failed_what = "insertion";
          return false;
        }
        cc.compliance = Eigen::Vector3d(cc.axial, cc.lateral, cc.lateral);
      }

      return true;
    };
    if (!choose_compliance()) return out;
    // With the insertion's push (and a thread's torque) known, the grasp
    // again under those loads; the compliance again if the tip moved.
    gp.push = cc.peak_force;
    gp.torque = task.operation == Operation::kThread ? cc.friction * cc.peak_force * thread_diameter / 2 : 0;
    {
      std::vector<Entity> axes = grasp.mating_axes;
      grasp = ChooseGrasp(ws, gp, grasp_ok, options.grasp, &scope);
      grasp_evaluations += grasp.evaluations;
      if (!grasp_ok) return no_grasp();
      grasp.mating_axes = axes;
      record.clearance_region.extend(scope.region);
      if (options.finger_clearance) record.clearance_poses = clearance_poses(mover, record.clearance_region, std::nullopt, holder);
    }
    {
      const Eigen::Vector3d axis = (old_T.linear() * m0.normal).normalized();
      const double tip = std::abs((old_T * m0.center - grasp.world_T_gripper.translation()).dot(axis));
      if (std::abs(tip - cc.tip_distance) > 1e-9 * std::max(1.0, tip) && !choose_compliance()) return out;
    }
    grasp.why += "; grip force " + FormatNumber(grasp.force) + " N holds the weight " + FormatNumber(weight) + " N and the push " +
                 FormatNumber(cc.peak_force) + " N" + (gp.torque > 0 ? " and the turning torque " + FormatNumber(gp.torque) + " N length" : "") +
                 " with safety " + FormatNumber(options.grip_safety);
    grasp.compliance_measure = cc.measure;
    grasp.operation = verb;
    Command g;
    g.command = "grasp";
    g.object = step.moving;
    g.why = grasp.why;
    g.grasp = grasp;
    step.commands.push_back(g);
    for (const auto& pr : pairs) {
      const Feature& mf = feature(pr.first);
      const Feature& sf = feature(pr.second);
      Command c;
      c.command = "oppose";
      c.object = step.moving;
      c.args = {entity(Entity::Kind::kAxis, mf.center, mf.normal, step.moving, name(pr.first) + ".axis"),
                entity(Entity::Kind::kAxis, world_T_s * sf.center, world_T_s.linear() * sf.normal, "workspace", name(pr.second) + ".axis")};
      step.commands.push_back(c);
    }
    if (keying) step.commands.push_back(*keying);
    for (const auto& pr : pairs) {
      const Feature& mf = feature(pr.first);
      const Feature& sf = feature(pr.second);
      Command c;
      c.command = "align-point";
      c.object = step.moving;
      c.args = {entity(Entity::Kind::kPoint, mf.center, mf.normal, step.moving, name(pr.first) + ".center"),
                entity(Entity::Kind::kAxis, world_T_s * sf.center, world_T_s.linear() * sf.normal, "workspace", name(pr.second) + ".axis")};
      step.commands.push_back(c);
    }
    // The reorientation commands of the other relations (section 3.3): the
    // workspace's between the two parts, and the faces that end up against
    // or flush with a face of the stationary side at the final pose.
    for (std::size_t i = operation_relations; i < step.relations.size(); ++i) {
      if (auto c = RelationCommand(ws, step.relations[i], step.moving, world_T_s)) {
        c->why = "the workspace's relation " + std::string(kinematics::ToString(step.relations[i].predicate));
        step.commands.push_back(*c);
      }
    }
    record.faces_begin = record.faces_end = step.commands.size();  // the flush faces: finish()
    {
      Command c;
      c.command = "approach";
      c.object = step.moving;
      c.args = {entity(Entity::Kind::kPoint, m0.center, m0.normal, step.moving, name(pairs[0].first) + ".center"),
                entity(Entity::Kind::kPoint, s_center + s_normal * standoff, s_normal, "workspace", "")};
      c.amount = standoff;
      c.why = "to " + FormatNumber(standoff) + " above the mouth of " + name(pairs[0].second);
      step.commands.push_back(c);
      Command p;
      p.command = "place";
      p.object = step.moving;
      p.args = {entity(Entity::Kind::kPoint, m0.center, m0.normal, step.moving, name(pairs[0].first) + ".center"),
                entity(Entity::Kind::kPoint, s_center, s_normal, "workspace", name(pairs[0].second) + ".center")};
      p.why = task.operation == Operation::kThread ? "move until the threads are in contact" : "to the mouth of the hole";
      step.commands.push_back(p);
    }
    {
      Command c;
      c.command = task.operation == Operation::kThread ? "thread" : dbl ? "double-insert" : "insert";
      for (const auto& pr : pairs) {
        const Feature& sf = feature(pr.second);
        c.axes.push_back(entity(Entity::Kind::kAxis, world_T_s * sf.center, -(world_T_s.linear() * sf.normal), "workspace", name(pr.second) + ".axis"));
      }
      c.compliance = cc.compliance;
      if (task.operation == Operation::kThread) {
        c.amount = goal.op.threading_rotation;
        c.why = "width / pitch turns x 360, right-handed about the axis (the direction of travel)";
      } else {
        c.amount = depth;
        c.why = dbl ? "the smaller of the two depths" : "the depth of the hole";
      }
      step.commands.push_back(c);
    }
    {
      Command r;
      r.command = "release";
      r.object = step.moving;
      step.commands.push_back(r);
      Command b2;
      b2.command = "retreat";
      b2.axes = {entity(Entity::Kind::kAxis, s_center, s_normal, "workspace", "")};
      b2.amount = standoff;
      step.commands.push_back(b2);
    }

    for (const auto& pr : pairs) record.used_added.insert(record.used_added.end(), {pr.first, pr.second});
    finish(step, record);
    record.grasp_evaluations = out.grasp_evaluations - grasp_before;
    record.compliance_evaluations = out.compliance_evaluations - compliance_before;
    out.records.push_back(std::move(record));
    out.steps.push_back(std::move(step));
  }
  out.ok = true;
  return out;
}

}  // namespace

Refinement Refine(const Workspace& ws, const planner::PlanResult& plan, const Options& options) {
  return RefineSteps(ws, plan, options, nullptr);
}

Refinement RefineIncremental(const Workspace& ws, const planner::PlanResult& plan, const Refinement& previous, const Options& options) {
  return RefineSteps(ws, plan, options, &previous);
}

}  // namespace tenon::commands
