#pragma once
// The robot's motions (issue 11; shared spec robot-and-commands.md): the arm
// of the workspace's `robot` section with its hand, the reachability of a
// step's grasp at the pick, pre-insertion and final poses, a collision-free
// joint-space path from the pick to the pre-insertion pose (OMPL's
// RRT-Connect, seeded, ended by an iteration count, never by the clock),
// the straight Cartesian approach along the insertion axis, and, when no path
// is found, the parts that block it (docs/motion.md). Collisions are FCL's;
// neither OMPL nor FCL appears here.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "tenon/commands/step.hpp"
#include "tenon/kinematics/serial_arm.hpp"
#include "tenon/kinematics/spatial.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::motion {

using kinematics::JointVector;
using kinematics::Pose;

/// The arm and its parallel-jaw hand. The arm's tool frame is the gripper
/// frame of the commands (origin between the finger pads, x closing the
/// jaws, z the approach into the part).
struct RobotModel {
  kinematics::SerialArm arm{{kinematics::DhRow{}}};
  /// Radius of the capsule around each link segment (length unit).
  double link_radius = 40;
  Robot::Gripper gripper;
  /// How far the fingertips reach past the pads, along the approach.
  double tip = 6;
  /// Depth of the palm box behind the fingers; the flange is behind it.
  double palm = 16;
  /// Length unit of the workspace in millimetres (1 for mm, 10 for cm, ...).
  double unit_mm = 1;
};

/// The robot of `workspace.robot`, or nothing when it names no arm. A
/// built-in arm (millimetres) is scaled to the file's unit. Throws
/// tenon::InvalidInput naming the file when the arm cannot be built.
std::optional<RobotModel> MakeRobot(const Workspace& workspace);

/// One step as the robot sees it: where every part is before the step (after
/// the stationary side was turned, if the commands turn it), what it
/// carries, and the poses the commands ask for.
struct StepScene {
  int step = 0;   ///< 0-based position in the plan
  int task = 0;   ///< 0-based task
  std::vector<Pose> world_T_object;  ///< every workspace object, before the step
  std::vector<int> carried;          ///< the moving part first, then what is mated to it
  std::vector<int> stationary;       ///< the stationary part and what is mated to it
  Pose world_T_moving_pick = Pose::Identity();
  Pose world_T_moving_final = Pose::Identity();
  /// Unit direction of the insertion (workspace), and how far before the
  /// final pose the straight approach starts (approach distance plus depth).
  Eigen::Vector3d insert_direction = -Eigen::Vector3d::UnitZ();
  double pre_distance = 0;
  /// The commands' grasp at the pick.
  Pose world_T_gripper = Pose::Identity();
  double opening = 0;
};

/// The scenes of a refined plan's steps, in order, the parts' poses carried
/// from step to step as the commands move them.
std::vector<StepScene> StepScenes(const Workspace& workspace, const std::vector<commands::Step>& steps);

/// A robot body (link segment, palm, finger, held part) touching an obstacle
/// (a workspace object, or the table: index = number of objects), or
/// another of the robot's bodies (self-collision: obstacle = SelfObstacle(
/// that body), negative).
struct Contact {
  int body = 0;
  int obstacle = 0;
  friend bool operator==(const Contact&, const Contact&) = default;
  friend auto operator<=>(const Contact&, const Contact&) = default;
};

/// The obstacle id of robot body `body` in a self-collision contact.
constexpr int SelfObstacle(int body) { return -1 - body; }
/// Whether an obstacle id is one of the robot's own bodies.
constexpr bool IsSelf(int obstacle) { return obstacle < 0; }
/// The robot body of a self-collision obstacle id.
constexpr int SelfBody(int obstacle) { return -1 - obstacle; }

/// The collision world of one step (FCL, its dynamic AABB tree as the broad
/// phase): the arm's link capsules, the palm and fingers, the carried parts
/// at their grasp, against every other part at its pose and the table plane
/// (just below the lowest part on the bench), and the robot against itself
/// (link capsules not adjacent along the chain, the hand and the carried
/// parts against the links; see the constructor's pairs in scene.cpp).
/// With `margin` > 0 the robot's bodies are inflated by it and a carried
/// part is its bounding box inflated by it (the planner's conservative
/// model); with 0, the exact solids.
class Scene {
 public:
  Scene(const Workspace& workspace, const RobotModel& robot, const StepScene& step, double margin = 0);
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  /// The contacts at joint vector q (gripper_T_carried from the grasp),
  /// leaving out `allowed`; with `first_only`, at most one.
  std::vector<Contact> Collisions(const JointVector& q, const std::vector<Contact>& allowed = {},
                                  bool first_only = false) const;
  bool Free(const JointVector& q, const std::vector<Contact>& allowed = {}) const {
    return Collisions(q, allowed, true).empty();
  }
  /// Holds the carried parts at another grasp: `world_T_gripper` at the pick.
  void SetGrasp(const Pose& world_T_gripper);
  /// Leaves obstacle `obstacle` out of every check (or puts it back).
  void SetEnabled(int obstacle, bool enabled);
  /// The carried parts' pose at q: world_T_object of the moving part.
  Pose MovingAt(const JointVector& q) const;
  /// "link 3", "palm", "finger 1", "part-b" (carried).
  std::string BodyName(int body) const;
  /// An object's name, "table", or for a self-collision the other body's
  /// name followed by " (the arm itself)".
  std::string ObstacleName(int obstacle) const;
  int Obstacles() const;
  /// Number of robot bodies (link segments, palm, fingers, carried parts).
  int Bodies() const;
  /// Number of pairs of robot bodies checked against each other.
  int SelfPairs() const;
  /// Checks those pairs (the default) or leaves them all out (only to
  /// measure their cost: PathOptions::self_collision).
  void SetSelfCollision(bool enabled);
  /// Number of collision checks (narrow-phase queries) so far.
  long Checks() const;
  /// Height of the bench top: the lowest point of the parts where the file
  /// puts them (the table plane lies half a millimetre below it).
  double BenchTop() const;
  /// Bounding box of an object's solid, in the object's frame.
  const Eigen::AlignedBox3d& SolidBox(int object) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The options of `PlanStep`. Every budget counts iterations, never time, so
/// the same input gives the same path on any machine.
struct PathOptions {
  /// RRT-Connect iterations (termination-condition evaluations) per search.
  int max_iterations = 1500;
  /// Seed of the planner's sampler (one per search, set locally).
  std::uint32_t seed = 1;
  /// RRT-Connect's extension, rad (joint space, Euclidean).
  double range = 0.3;
  /// Largest motion of any point of the robot between two collision checks
  /// (length unit); <= 0: 1% of the arm's reach. The planner's bodies are
  /// inflated by half of it, so the checks cover what lies between.
  double check_step = 0;
  /// Grasp turns about the closing axis tried (the commands' grasp first),
  /// each also flipped (the jaws swapped): 2 x turns candidates.
  int grasp_turns = 12;
  /// Name the blocking parts when no path is found (replanning without each
  /// of the most collided-with parts).
  bool name_obstacles = true;
  /// How many of the most collided-with parts are tried for removal.
  int removal_candidates = 3;
  /// Check the robot against itself (Scene::SelfPairs). Off only to measure
  /// what the self-collision checks cost (benchmarks/motion); a path
  /// planned without them may pass the arm through itself.
  bool self_collision = true;
  /// When no grasp reaches both the pick and the final pose, and the part
  /// turns so far between them that no grasp approaches both from above
  /// (`regrasp_min_down`), put the part down on the table turned and grasp
  /// it again (docs/motion.md, "Regrasp").
  bool regrasp = true;
  /// The least downward component (sine of the angle below the horizontal)
  /// of a grasp's approach, at both poses of a transfer, for the grasp to
  /// count as one from above.
  double regrasp_min_down = 0.5;
};

/// One grasp tried at a step.
struct GraspTry {
  Pose world_T_gripper = Pose::Identity();  ///< at the pick
  std::string label;    ///< "turned 30 deg about the closing axis, flipped"
  bool reachable = false;
  std::string reason;   ///< when not: what failed and where
  std::vector<int> obstacles;  ///< obstacles it met
};

/// The path of one step, or why there is none.
struct StepPath {
  bool ok = false;
  std::string reason;              ///< when !ok: what failed, naming the parts
  /// When no path: the obstacles that block it (object indices, or the table).
  std::vector<int> obstacles;
  /// How they were found: "removal" (replanned without each; the path
  /// exists without it), "collisions" (most met on the search's trees), or
  /// "pose" (met at a pick, pre-insertion or final pose).
  std::string obstacles_found_by;
  std::vector<GraspTry> grasps;    ///< tried, in order
  int grasp = -1;                  ///< the one used, index into grasps
  JointVector pick, pre_insert, final_q;
  /// Whether pick, pre-insertion and final lie on one IK branch (no joint
  /// turns by more than 90 deg between them).
  bool same_branch = false;
  /// Joint waypoints from the pick to the pre-insertion pose: the lift
  /// (first `lift` + 1 of them, straight up), then the planned motion,
  /// shortcut and smoothed.
  std::vector<JointVector> path;
  int lift = 0;
  /// The moving part's pose at each waypoint of `path`.
  std::vector<Pose> held;
  /// The straight approach along the insertion axis, pre-insertion to final.
  std::vector<JointVector> approach;
  std::vector<Pose> approach_held;
  /// Contacts tolerated on the lift (the carried part leaving its support,
  /// as at the pick) and on the approach (as at the final pose), in the
  /// exact model.
  std::vector<Contact> allowed_lift, allowed_approach;
  double length = 0;               ///< joint-space length of `path`, rad
  int iterations = 0;              ///< planner iterations used
  int raw_waypoints = 0;           ///< before shortcutting
  /// A regrasp: empty, or the one transfer before this path, from the pick
  /// to `placement` (the moving part's pose put down on the table), where
  /// the part is released and grasped again; this path (`pick`, `grasps`)
  /// then starts from the second grasp at the placement.
  std::vector<StepPath> regrasp;
  Pose placement = Pose::Identity();
  /// How many placements were tried for a regrasp (0: none was needed or
  /// none was tried).
  int placements_tried = 0;
};

/// Checks the step's grasps (the commands' one, then its turns) for
/// reachability, plans the path of the first reachable one, and, when there
/// is none, names the obstacles. Deterministic.
StepPath PlanStep(const Workspace& workspace, const RobotModel& robot, const StepScene& step,
                  const PathOptions& options = {});

/// The scenes of a step's transfers as `PlanStep` planned them: the step's
/// own scene, or, after a regrasp, the scene of the transfer to the
/// placement (its final pose the placement, the approach straight down, the
/// table its stationary side) and that of the transfer from the placement
/// (the carried parts at the placement, the commands' grasp moved with
/// them), matching {path.regrasp[0], path}.
std::vector<StepScene> TransferScenes(const Workspace& workspace, const StepScene& step, const StepPath& path);

/// Object names of `obstacles` ("table" for the table), joined by ", ".
std::string ObstacleNames(const Workspace& workspace, const std::vector<int>& obstacles);

}  // namespace tenon::motion
