// A step's motion: the grasps' reachability by the closed-form IK, the lift
// and the approach as straight Cartesian segments, and between them a
// joint-space path from OMPL's RRT-Connect (Kuffner and LaValle, "RRT-Connect:
// An efficient approach to single-query path planning", ICRA 2000; OMPL:
// Sucan, Moll and Kavraki, IEEE RAM 2012), greedily shortcut and smoothed
// with OMPL's B-spline smoother, every motion checked in FCL (scene.cpp).
//
// Determinism: the sampler is ours, seeded locally for each search
// (ompl::RNG::setLocalSeed), nearest neighbours are a linear scan (no
// random pivots), the search ends after a number of iterations (a
// termination condition that counts its own evaluations, not the clock),
// and the shortcut is greedy, not random. The same step gives the same path
// whatever ran before it in the process.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "tenon/core/text.hpp"
#include "tenon/kinematics/inverse_kinematics.hpp"
#include "tenon/motion/motion.hpp"

namespace tenon::motion {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr double kPi = 3.14159265358979323846;

void QuietOmpl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // Only the generators we do not seed ourselves draw from this.
    ompl::RNG::setSeed(1);
  });
}

/// Motion checks in one scene: a configuration, and a straight joint-space
/// segment sampled so that no point of the robot moves more than `step`
/// between two checks (the bound: each joint's turn times the farthest any
/// point lies from its axis).
struct Checker {
  const Scene* scene = nullptr;
  std::vector<double> lever;  // per joint
  double step = 1;
  std::map<int, int>* hits = nullptr;  // obstacle -> failed checks, while searching

  std::optional<Contact> Hit(const JointVector& q, const std::vector<Contact>& allowed) const {
    const std::vector<Contact> c = scene->Collisions(q, allowed, true);
    if (c.empty()) return std::nullopt;
    if (hits) ++(*hits)[c[0].obstacle];
    return c[0];
  }
  int Steps(const JointVector& a, const JointVector& b) const {
    double s = 0;
    for (int j = 0; j < a.size(); ++j) s += std::abs(b[j] - a[j]) * lever[static_cast<std::size_t>(j)];
    return std::max(1, static_cast<int>(std::ceil(s / step)));
  }
  std::optional<Contact> SegmentHit(const JointVector& a, const JointVector& b, const std::vector<Contact>& allowed,
                                    double* last_valid = nullptr) const {
    const int n = Steps(a, b);
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      if (auto c = Hit(a + (b - a) * t, allowed)) {
        if (last_valid) *last_valid = static_cast<double>(i - 1) / n;
        return c;
      }
    }
    return std::nullopt;
  }
};

JointVector FromState(const ob::State* s, int n) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  JointVector q(n);
  for (int i = 0; i < n; ++i) q[i] = r->values[i];
  return q;
}

void ToState(const JointVector& q, ob::State* s) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < q.size(); ++i) r->values[i] = q[i];
}

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const Checker& c, int n) : ob::StateValidityChecker(si), c_(c), n_(n) {}
  bool isValid(const ob::State* s) const override { return !c_.Hit(FromState(s, n_), {}); }

 private:
  const Checker& c_;
  int n_;
};

class Motion : public ob::MotionValidator {
 public:
  Motion(const ob::SpaceInformationPtr& si, const Checker& c, int n) : ob::MotionValidator(si), c_(c), n_(n) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool ok = !c_.SegmentHit(FromState(a, n_), FromState(b, n_), {});
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    const JointVector qa = FromState(a, n_), qb = FromState(b, n_);
    double t = 1;
    const bool ok = !c_.SegmentHit(qa, qb, {}, &t);
    if (!ok) {
      if (last.first) ToState(qa + (qb - qa) * t, last.first);
      last.second = t;
    }
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  const Checker& c_;
  int n_;
};

double Length(const std::vector<JointVector>& path) {
  double s = 0;
  for (std::size_t i = 1; i < path.size(); ++i) s += (path[i] - path[i - 1]).norm();
  return s;
}

/// One RRT-Connect search from `start` to any of `goals`; the path, or
/// nothing. `iterations` gets the iterations used.
std::optional<std::vector<JointVector>> Search(const RobotModel& robot, const Checker& checker, const JointVector& start,
                                               const std::vector<JointVector>& goals, const PathOptions& options,
                                               int& iterations) {
  QuietOmpl();
  const int n = robot.arm.Dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  const JointVector lo = robot.arm.LowerLimits(), hi = robot.arm.UpperLimits();
  for (int j = 0; j < n; ++j) {
    bounds.setLow(static_cast<unsigned>(j), lo[j]);
    bounds.setHigh(static_cast<unsigned>(j), hi[j]);
  }
  space->setBounds(bounds);
  const std::uint32_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, checker, n));
  si->setMotionValidator(std::make_shared<Motion>(si, checker, n));
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  {
    ob::ScopedState<> s(space);
    ToState(start, s.get());
    pdef->addStartState(s);
  }
  auto goal = std::make_shared<ob::GoalStates>(si);
  for (const JointVector& g : goals) {
    ob::ScopedState<> s(space);
    ToState(g, s.get());
    goal->addState(s);
  }
  pdef->setGoal(goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(options.range);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  planner->setProblemDefinition(pdef);
  planner->setup();
  int count = 0;
  const int budget = std::max(1, options.max_iterations);
  ob::PlannerTerminationCondition ptc([&count, budget] { return ++count > budget; });
  const ob::PlannerStatus status = planner->solve(ptc);
  iterations = std::min(count, budget);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<JointVector> raw;
  for (std::size_t i = 0; i < path->getStateCount(); ++i) raw.push_back(FromState(path->getState(i), n));
  return raw;
}

/// Greedy shortcut: from each kept waypoint, straight to the farthest one
/// reachable without collision.
std::vector<JointVector> Shortcut(const Checker& checker, const std::vector<JointVector>& path) {
  if (path.size() <= 2) return path;
  std::vector<JointVector> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && checker.SegmentHit(path[i], path[j], {})) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

/// OMPL's B-spline smoothing (each change kept only where the motion stays
/// valid), then the path checked once more; on any doubt the shortcut path.
std::vector<JointVector> Smooth(const RobotModel& robot, const Checker& checker, const std::vector<JointVector>& path) {
  if (path.size() <= 2) return path;
  QuietOmpl();
  const int n = robot.arm.Dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  const JointVector lo = robot.arm.LowerLimits(), hi = robot.arm.UpperLimits();
  for (int j = 0; j < n; ++j) {
    bounds.setLow(static_cast<unsigned>(j), lo[j]);
    bounds.setHigh(static_cast<unsigned>(j), hi[j]);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, checker, n));
  si->setMotionValidator(std::make_shared<Motion>(si, checker, n));
  si->setup();
  og::PathGeometric p(si);
  for (const JointVector& q : path) {
    ob::ScopedState<> s(space);
    ToState(q, s.get());
    p.append(s.get());
  }
  og::PathSimplifier simplifier(si);
  simplifier.smoothBSpline(p, 3);
  std::vector<JointVector> out;
  for (std::size_t i = 0; i < p.getStateCount(); ++i) out.push_back(FromState(p.getState(i), n));
  if (out.size() < 2 || (out.front() - path.front()).norm() > 1e-12 || (out.back() - path.back()).norm() > 1e-12) return path;
  for (std::size_t i = 1; i < out.size(); ++i)
    if (checker.SegmentHit(out[i - 1], out[i], {})) return path;
  return out;
}

std::string Degrees(double rad) { return FormatNumber(rad * 180 / kPi); }

/// Straight Cartesian motion of the tool by `displacement` from q0 (its
/// orientation kept), solved by IK near the previous joint vector at each
/// step; every joint motion checked. Appends the joint vectors after q0.
bool Chain(const RobotModel& robot, const Checker& checker, const JointVector& q0, const Eigen::Vector3d& displacement,
           const std::vector<Contact>& allowed, std::vector<JointVector>& out, std::string& why,
           std::optional<Contact>& hit) {
  const Pose from = robot.arm.WorldTTool(q0);
  const int steps = std::max(1, static_cast<int>(std::ceil(displacement.norm() / checker.step)));
  JointVector q = q0;
  for (int i = 1; i <= steps; ++i) {
    Pose target = from;
    target.translation() += displacement * (static_cast<double>(i) / steps);
    kinematics::IkOptions o;
    o.reference = q;
    const kinematics::IkResult r = kinematics::SolveIk(robot.arm, target, o);
    if (r.status != kinematics::IkStatus::kSolved || r.solutions.empty()) {
      why = std::string("no joint solution along the way (") + kinematics::IkStatusName(r.status) + ")";
      return false;
    }
    const JointVector& next = r.solutions.front();
    if ((next - q).cwiseAbs().maxCoeff() > 0.35) {
      why = "the straight line passes a singularity (a joint turns " + Degrees((next - q).cwiseAbs().maxCoeff()) + " deg in one step)";
      return false;
    }
    if ((hit = checker.SegmentHit(q, next, allowed))) {
      why = "collision";
      return false;
    }
    out.push_back(next);
    q = next;
  }
  return true;
}

std::string Meets(const Scene& scene, const Contact& c) {
  return scene.BodyName(c.body) + " meets " + scene.ObstacleName(c.obstacle);
}

void AddObstacle(std::vector<int>& to, int o) {
  if (std::find(to.begin(), to.end(), o) == to.end()) to.push_back(o);
}

/// The downward component (world) of the approach of the commands' grasp
/// turned by `angle` about its closing axis, the smaller of the two at the
/// pick and at the final pose (the part's turn between them carries the
/// approach with it): > 0 from above at both, < 0 from below at one.
double Downward(const StepScene& sc, double angle) {
  const Eigen::Vector3d a = sc.world_T_gripper.linear() * (Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ());
  const Eigen::Matrix3d turn = sc.world_T_moving_final.linear() * sc.world_T_moving_pick.linear().transpose();
  return std::min(-a.z(), -(turn * a).z());
}

/// The turn about the closing axis, in whole degrees, whose approach points
/// down the most at both poses (the first of equals from -179 degrees up),
/// and that downward component.
double BestDownward(const StepScene& sc, double* angle = nullptr) {
  double best = -2;
  for (int k = -179; k <= 180; ++k) {
    const double a = k * kPi / 180, d = Downward(sc, a);
    if (d > best + 1e-12) {
      best = d;
      if (angle) *angle = a;
    }
  }
  return best;
}

/// The two transfers of a regrasp through `placement` (TransferScenes).
std::vector<StepScene> RegraspScenes(const Workspace& ws, const StepScene& sc, const Pose& placement) {
  StepScene down = sc;
  down.world_T_moving_final = placement;
  down.insert_direction = -Eigen::Vector3d::UnitZ();
  double extent = 0;
  for (int o : sc.carried) extent = std::max(extent, ws.objects[static_cast<std::size_t>(o)].size.maxCoeff());
  down.pre_distance = std::max(sc.pre_distance, extent);
  down.stationary = {static_cast<int>(ws.objects.size())};  // the table
  StepScene again = sc;
  const Pose delta = placement * sc.world_T_moving_pick.inverse();
  for (int o : sc.carried) again.world_T_object[static_cast<std::size_t>(o)] = delta * sc.world_T_object[static_cast<std::size_t>(o)];
  again.world_T_moving_pick = placement;
  again.world_T_gripper = delta * sc.world_T_gripper;
  return {down, again};
}

/// Where the carried parts may be put down for a regrasp: resting on a face
/// of the moving part's bounding box (its x, -x, y, -y, z, -z face down),
/// turned 0, 90, 180 or 270 degrees about the vertical, at the pick's
/// place with their lowest point on the bench top; not where it lies, nor
/// a turn about the vertical alone. Only those from which the commands'
/// grasp, turned about its closing axis, approaches from above (by at least
/// `min_down`) in both transfers, the most downward first.
std::vector<Pose> Placements(const Workspace& ws, const Scene& scene, const StepScene& sc, double min_down) {
  const Pose& pick = sc.world_T_moving_pick;
  std::vector<std::pair<double, Pose>> ranked;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d n = Eigen::Vector3d::Unit(k / 2) * (k % 2 == 0 ? 1.0 : -1.0);
    const Eigen::Vector3d down = pick.linear() * n;
    if (down.z() < -1 + 1e-9) continue;  // already the face it rests on
    const Eigen::Matrix3d tip = Eigen::Quaterniond::FromTwoVectors(down, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int yaw = 0; yaw < 4; ++yaw) {
      Pose p = Pose::Identity();
      p.linear() = Eigen::AngleAxisd(yaw * kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * tip * pick.linear();
      p.translation() = pick.translation();
      const Pose delta = p * pick.inverse();
      double lowest = std::numeric_limits<double>::infinity();
      for (int o : sc.carried) {
        const Eigen::AlignedBox3d& b = scene.SolidBox(o);
        for (int c = 0; c < 8; ++c)
          lowest = std::min(lowest, (delta * sc.world_T_object[static_cast<std::size_t>(o)] *
                                     b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c))).z());
      }
      p.translation().z() += scene.BenchTop() - lowest;
      const std::vector<StepScene> two = RegraspScenes(ws, sc, p);
      const double d = std::min(BestDownward(two[0]), BestDownward(two[1]));
      if (d >= min_down) ranked.push_back({-d, p});
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first - 1e-9; });
  std::vector<Pose> out;
  for (const auto& [d, p] : ranked) out.push_back(p);
  return out;
}

/// What a grasp needs for the search: the lift, the start, the goals with
/// their approaches.
struct Reached {
  JointVector pick;
  std::vector<JointVector> lift;  // after pick
  std::vector<Contact> allowed_lift_exact, allowed_lift_plan;
  struct Goal {
    JointVector pre;
    std::vector<JointVector> approach;  // after pre
    std::vector<Contact> allowed_exact, allowed_plan;
  };
  std::vector<Goal> goals;
};

}  // namespace

namespace {

/// One transfer: the grasps tried, their reach, the path of the first reachable.
StepPath PlanDirect(const Workspace& ws, const RobotModel& robot, const StepScene& sc, const PathOptions& options) {
  StepPath out;
  const kinematics::SerialArm& arm = robot.arm;
  const int n = arm.Dof();
  const double step = options.check_step > 0 ? options.check_step : 0.01 * arm.Reach();
  const double margin = step / 2;
  Scene exact(ws, robot, sc, 0);
  Scene plan(ws, robot, sc, margin);
  exact.SetSelfCollision(options.self_collision);
  plan.SetSelfCollision(options.self_collision);
  // The farthest a point of the robot lies from joint j's axis.
  double held_extent = 0;
  for (int o : sc.carried) held_extent += ws.objects[static_cast<std::size_t>(o)].size.norm();
  const double hand = robot.gripper.finger[2] + robot.palm + robot.gripper.opening.max;
  Checker exact_check{&exact, {}, step, nullptr};
  Checker plan_check{&plan, {}, step, nullptr};
  for (int j = 0; j < n; ++j) {
    double lever = hand + held_extent + robot.link_radius + margin;
    for (int i = j; i < n; ++i) lever += std::abs(arm.Rows()[static_cast<std::size_t>(i)].a) + std::abs(arm.Rows()[static_cast<std::size_t>(i)].d);
    exact_check.lever.push_back(lever);
    plan_check.lever.push_back(lever);
  }
  auto stationary = [&](int o) { return std::find(sc.stationary.begin(), sc.stationary.end(), o) != sc.stationary.end(); };
  // The table is stationary only for a part put down on it (a regrasp):
  // then the carried parts alone may touch it.
  const int table = static_cast<int>(ws.objects.size());
  auto carried_body = [&](int b) {
    return std::find(sc.carried.begin(), sc.carried.end(), ws.ObjectIndex(exact.BodyName(b))) != sc.carried.end();
  };
  const Pose moving_T_world = sc.world_T_moving_pick.inverse();
  double lift_height = sc.pre_distance;
  for (int o : sc.carried) lift_height = std::max(lift_height, ws.objects[static_cast<std::size_t>(o)].size.maxCoeff());
  lift_height += robot.gripper.finger[2] * 0.5 + margin;
  const std::string where = "step " + std::to_string(sc.step + 1) + " (task " + std::to_string(sc.task + 1) + ": " +
                            ws.tasks[static_cast<std::size_t>(sc.task)].text + ")";

  // The grasps: the commands' one, turned about the closing axis, each also flipped.
  const int turns = std::max(1, options.grasp_turns);
  std::vector<std::pair<double, bool>> tries;
  for (int k = 0; k < turns; ++k) {
    const int m = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, 1, -1, 2, -2, ...
    const double angle = 2 * kPi * m / turns;
    if (k > 0 && std::abs(std::abs(angle) - kPi) < 1e-9 && m < 0) continue;  // 180 once
    tries.push_back({angle, false});
    tries.push_back({angle, true});
  }
  // The table: the turn whose approach points down the most at both poses
  // is tried too, after the others; those approaching from below at either
  // pose come last (stably: the order above otherwise).
  double best_angle = 0;
  if (BestDownward(sc, &best_angle) > 0 &&
      std::none_of(tries.begin(), tries.end(), [&](const auto& t) { return std::abs(t.first - best_angle) < 1e-9; })) {
    tries.push_back({best_angle, false});
    tries.push_back({best_angle, true});
  }
  std::stable_partition(tries.begin(), tries.end(), [&](const auto& t) { return Downward(sc, t.first) >= -1e-9; });
  std::optional<Reached> reached;
  std::vector<int> pose_obstacles;
  for (const auto& [angle, flip] : tries) {
    GraspTry t;
    t.world_T_gripper = sc.world_T_gripper * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) *
                        Eigen::AngleAxisd(flip ? kPi : 0, Eigen::Vector3d::UnitZ());
    t.label = std::string(angle == 0 ? "the commands' grasp" : "turned " + Degrees(angle) + " deg about the closing axis") +
              (flip ? ", flipped" : "");
    exact.SetGrasp(t.world_T_gripper);
    plan.SetGrasp(t.world_T_gripper);
    const Pose final_g = sc.world_T_moving_final * moving_T_world * t.world_T_gripper;
    Pose pre_g = final_g;
    pre_g.translation() -= sc.insert_direction * sc.pre_distance;

    kinematics::IkOptions io;
    io.reference = JointVector::Zero(n);
    const kinematics::IkResult picks = kinematics::SolveIk(arm, t.world_T_gripper, io);
    if (picks.status != kinematics::IkStatus::kSolved) {
      t.reason = std::string("the pick is ") + kinematics::IkStatusName(picks.status) + (picks.reason.empty() ? "" : ": " + picks.reason);
      out.grasps.push_back(t);
      continue;
    }
    std::string failure;  // the furthest any IK branch got
    int stage = -1;
    auto fail = [&](int s, const std::string& why, std::optional<Contact> c) {
      if (c && !IsSelf(c->obstacle)) AddObstacle(t.obstacles, c->obstacle);
      if (s > stage) {
        stage = s;
        failure = why;
      }
    };
    // The pick's branches, those nearest a pre-insertion solution of their
    // own first (one IK branch along the step where possible).
    std::vector<std::pair<double, JointVector>> ordered;
    for (const JointVector& qp : picks.solutions) {
      kinematics::IkOptions near;
      near.reference = qp;
      const kinematics::IkResult pre = kinematics::SolveIk(arm, pre_g, near);
      ordered.push_back({pre.solutions.empty() ? 1e9 : (pre.solutions.front() - qp).norm(), qp});
    }
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [distance, qp] : ordered) {
      Reached r;
      r.pick = qp;
      // At the pick the carried part may rest on anything; nothing else may touch.
      bool clear = true;
      for (const Contact& c : exact.Collisions(qp)) {
        const bool held = !IsSelf(c.obstacle) && c.body >= 0 && std::find(sc.carried.begin(), sc.carried.end(), ws.ObjectIndex(exact.BodyName(c.body))) != sc.carried.end();
        if (held) {
          r.allowed_lift_exact.push_back(c);
          continue;
        }
        fail(0, "at the pick, " + Meets(exact, c), c);
        clear = false;
        break;
      }
      if (!clear) continue;
      r.allowed_lift_plan = plan.Collisions(qp);
      std::string why;
      std::optional<Contact> hit;
      if (!Chain(robot, plan_check, qp, Eigen::Vector3d::UnitZ() * lift_height, r.allowed_lift_plan, r.lift, why, hit)) {
        fail(1, "lifting " + std::string(hit ? Meets(plan, *hit) : why), hit);
        continue;
      }
      if (auto c = plan_check.Hit(r.lift.back(), {})) {
        fail(1, "after the lift, " + Meets(plan, *c) + " (within the planning margin)", c);
        continue;
      }
      kinematics::IkOptions po;
      po.reference = r.lift.back();
      const kinematics::IkResult pres = kinematics::SolveIk(arm, pre_g, po);
      if (pres.status != kinematics::IkStatus::kSolved) {
        fail(2, std::string("the pre-insertion pose is ") + kinematics::IkStatusName(pres.status), std::nullopt);
        continue;
      }
      for (const JointVector& qq : pres.solutions) {
        if (auto c = exact_check.Hit(qq, {})) {
          fail(3, "at the pre-insertion pose, " + Meets(exact, *c), c);
          continue;
        }
        if (auto c = plan_check.Hit(qq, {})) {
          fail(3, "at the pre-insertion pose, " + Meets(plan, *c) + " (within the planning margin)", c);
          continue;
        }
        kinematics::IkOptions fo;
        fo.reference = qq;
        const kinematics::IkResult fins = kinematics::SolveIk(arm, final_g, fo);
        if (fins.status != kinematics::IkStatus::kSolved) {
          fail(4, std::string("the final pose is ") + kinematics::IkStatusName(fins.status), std::nullopt);
          continue;
        }
        const JointVector& qf = fins.solutions.front();
        Reached::Goal goal;
        goal.pre = qq;
        // The carried parts enter the stationary ones (their holes are solid here).
        for (int b = 0; b < exact.Bodies(); ++b)
          if (std::find(sc.carried.begin(), sc.carried.end(), ws.ObjectIndex(exact.BodyName(b))) != sc.carried.end())
            for (int o : sc.stationary) {
              goal.allowed_exact.push_back({b, o});
              goal.allowed_plan.push_back({b, o});
            }
        bool ok = true;
        for (const Contact& c : exact.Collisions(qf, goal.allowed_exact)) {
          if (stationary(c.obstacle) && exact.BodyName(c.body).rfind("arm link", 0) != 0 &&
              (c.obstacle < table || carried_body(c.body))) {
            goal.allowed_exact.push_back(c);
            continue;
          }
          fail(5, "at the final pose, " + Meets(exact, c), c);
          ok = false;
          break;
        }
        if (!ok) continue;
        for (const Contact& c : plan.Collisions(qf, goal.allowed_plan))
          if (stationary(c.obstacle) && (c.obstacle < table || carried_body(c.body))) goal.allowed_plan.push_back(c);
        if (!Chain(robot, plan_check, qq, sc.insert_direction * sc.pre_distance, goal.allowed_plan, goal.approach, why, hit)) {
          fail(6, "on the approach along the insertion axis, " + std::string(hit ? Meets(plan, *hit) : why), hit);
          continue;
        }
        r.goals.push_back(std::move(goal));
      }
      if (!r.goals.empty()) {
        reached = std::move(r);
        break;
      }
    }
    if (reached) {
      t.reachable = true;
      out.grasps.push_back(t);
      out.grasp = static_cast<int>(out.grasps.size()) - 1;
      break;
    }
    t.reason = failure.empty() ? "no joint solution passes" : failure;
    for (int o : t.obstacles) AddObstacle(pose_obstacles, o);
    out.grasps.push_back(t);
  }
  if (!reached) {
    out.reason = where + ": no reachable grasp of " + ws.objects[static_cast<std::size_t>(sc.carried[0])].name + " (" +
                 std::to_string(out.grasps.size()) + " tried; " + out.grasps.front().label + ": " + out.grasps.front().reason + ")";
    out.obstacles = pose_obstacles;
    std::sort(out.obstacles.begin(), out.obstacles.end());
    out.obstacles_found_by = "pose";
    if (!out.obstacles.empty()) out.reason += "; in the way: " + ObstacleNames(ws, out.obstacles);
    return out;
  }

  // The search between the lift and the pre-insertion poses.
  const Pose grasp = out.grasps[static_cast<std::size_t>(out.grasp)].world_T_gripper;
  exact.SetGrasp(grasp);
  plan.SetGrasp(grasp);
  std::vector<JointVector> goals;
  for (const Reached::Goal& g : reached->goals) goals.push_back(g.pre);
  std::map<int, int> hits;
  plan_check.hits = &hits;
  int iterations = 0;
  // The nearest pre-insertion branch alone first, with half the budget; then any.
  PathOptions half = options;
  half.max_iterations = std::max(1, options.max_iterations / 2);
  std::optional<std::vector<JointVector>> raw =
      Search(robot, plan_check, reached->lift.back(), {goals.front()}, goals.size() > 1 ? half : options, iterations);
  if (!raw && goals.size() > 1) {
    int more = 0;
    raw = Search(robot, plan_check, reached->lift.back(), goals, half, more);
    iterations += more;
  }
  plan_check.hits = nullptr;
  out.iterations = iterations;
  if (!raw) {
    // Which parts block it: those whose removal lets a path through.
    std::vector<std::pair<int, int>> ranked;
    for (const auto& [o, count] : hits)
      if (!IsSelf(o) && o < static_cast<int>(ws.objects.size())) ranked.push_back({-count, o});
    std::sort(ranked.begin(), ranked.end());
    std::vector<int> candidates;
    for (const auto& [c, o] : ranked)
      if (static_cast<int>(candidates.size()) < options.removal_candidates) candidates.push_back(o);
    if (options.name_obstacles) {
      for (int o : candidates) {
        plan.SetEnabled(o, false);
        int it = 0;
        if (Search(robot, plan_check, reached->lift.back(), goals, options, it)) AddObstacle(out.obstacles, o);
        plan.SetEnabled(o, true);
      }
      if (out.obstacles.empty() && candidates.size() > 1) {
        for (int o : candidates) plan.SetEnabled(o, false);
        int it = 0;
        if (Search(robot, plan_check, reached->lift.back(), goals, options, it)) out.obstacles = candidates;
        for (int o : candidates) plan.SetEnabled(o, true);
      }
    }
    out.obstacles_found_by = "removal";
    if (out.obstacles.empty()) {
      out.obstacles = candidates;
      out.obstacles_found_by = "collisions";
    }
    std::sort(out.obstacles.begin(), out.obstacles.end());
    out.reason = where + ": no collision-free path for " + ws.objects[static_cast<std::size_t>(sc.carried[0])].name +
                 " from the pick to the pre-insertion pose in " + std::to_string(iterations) + " iterations";
    if (!out.obstacles.empty())
      out.reason += std::string("; blocked by ") + ObstacleNames(ws, out.obstacles) +
                    (out.obstacles_found_by == "removal" ? " (a path exists without it)" : " (most collisions on the search)");
    return out;
  }
  out.raw_waypoints = static_cast<int>(raw->size());
  std::vector<JointVector> middle = Smooth(robot, plan_check, Shortcut(plan_check, *raw));
  // Which goal was reached.
  std::size_t gi = 0;
  for (std::size_t i = 0; i < reached->goals.size(); ++i)
    if ((reached->goals[i].pre - middle.back()).norm() < (reached->goals[gi].pre - middle.back()).norm()) gi = i;
  const Reached::Goal& goal = reached->goals[gi];
  out.path.push_back(reached->pick);
  for (const JointVector& q : reached->lift) out.path.push_back(q);
  out.lift = static_cast<int>(reached->lift.size());
  for (std::size_t i = 1; i < middle.size(); ++i) out.path.push_back(middle[i]);
  out.pick = reached->pick;
  out.pre_insert = goal.pre;
  out.final_q = goal.approach.back();
  out.approach.push_back(goal.pre);
  for (const JointVector& q : goal.approach) out.approach.push_back(q);
  for (const JointVector& q : out.path) out.held.push_back(exact.MovingAt(q));
  for (const JointVector& q : out.approach) out.approach_held.push_back(exact.MovingAt(q));
  out.allowed_lift = reached->allowed_lift_exact;
  out.allowed_approach = goal.allowed_exact;
  out.length = Length(out.path);
  double turn = 0;
  for (int j = 1; j < n; ++j)
    turn = std::max({turn, std::abs(out.pre_insert[j] - out.pick[j]), std::abs(out.final_q[j] - out.pre_insert[j])});
  out.same_branch = gi == 0 && turn < kPi / 2;
  out.ok = true;
  return out;
}

}  // namespace

StepPath PlanStep(const Workspace& ws, const RobotModel& robot, const StepScene& sc, const PathOptions& options) {
  StepPath direct = PlanDirect(ws, robot, sc, options);
  if (direct.ok || direct.grasp >= 0 || !options.regrasp) return direct;
  // No grasp reaches the step. A regrasp only when the part's turn is what
  // defeats them: no turn of the grasp approaches both poses from above.
  if (BestDownward(sc) >= options.regrasp_min_down) return direct;
  PathOptions once = options;
  once.regrasp = false;
  const Scene scene(ws, robot, sc, 0);
  const std::vector<Pose> placements = Placements(ws, scene, sc, options.regrasp_min_down);
  for (const Pose& placement : placements) {
    ++direct.placements_tried;
    const std::vector<StepScene> two = RegraspScenes(ws, sc, placement);
    StepPath first = PlanDirect(ws, robot, two[0], once);
    if (!first.ok) continue;
    StepPath second = PlanDirect(ws, robot, two[1], once);
    if (!second.ok) continue;
    second.regrasp.push_back(std::move(first));
    second.placement = placement;
    second.placements_tried = direct.placements_tried;
    return second;
  }
  direct.reason += placements.empty()
                       ? "; no regrasp: no placement on the table lets a grasp approach from above in both transfers"
                       : "; no regrasp: " + std::to_string(placements.size()) + " placements on the table tried";
  return direct;
}

std::vector<StepScene> TransferScenes(const Workspace& ws, const StepScene& sc, const StepPath& path) {
  if (path.regrasp.empty()) return {sc};
  return RegraspScenes(ws, sc, path.placement);
}

}  // namespace tenon::motion
