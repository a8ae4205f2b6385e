#pragma once
// The world as the simulated tactical level sees it while a plan runs: every
// part's pose, where each part is, what the gripper holds, and the features
// the steps so far occupied and consumed (docs/execution.md).

#include <string>
#include <vector>

#include "tenon/kinematics/spatial.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::assembly {
class GeometricModel;
}

namespace tenon::execution {

/// Where a part is. Exactly one of these at any time.
enum class Place {
  kBench,    ///< where the workspace put it, not yet moved
  kHeld,     ///< in the gripper (with the parts mated to it)
  kEngaged,  ///< in the gripper and partly inside the part it is mated to (a failed insertion)
  kMated,    ///< released, mated to another part by an executed step
  kTable,    ///< dropped: resting on the table
  kFixture,  ///< held in a fixture as a step's stationary part (perhaps turned)
};
std::string ToString(Place place);

struct WorldState {
  std::vector<kinematics::Pose> world_T_object;  ///< per workspace object, workspace frame
  std::vector<int> group;                        ///< per object, its rigid group (mated parts share one)
  std::vector<Place> place;                      ///< per object
  int held = -1;        ///< the object the gripper holds, -1 none
  int engaged_with = -1;  ///< when the held part is partly inserted: the object it is inside, else -1
  /// From the approach on, the object the held part is being mated to, else
  /// -1: the box bound cannot tell a peg entering its hole from a collision.
  int mating_with = -1;
  std::vector<FeatureId> occupied;   ///< mating features of the executed steps
  /// Features a close fit or a threading made disappear, with the (1-based)
  /// step position that consumed each.
  std::vector<std::pair<FeatureId, int>> consumed;
  double table_height = 0;
  /// At a manipulation's end, before the release: how far the held part may
  /// be backed out along the insertion axis to clear its mate, as the
  /// assembly room's validator allows a part seated short against a
  /// shoulder (a quarter of the insertion travel, docs/geometry.md); zero
  /// otherwise. Read by the solid invariant only.
  Eigen::Vector3d seat_backoff = Eigen::Vector3d::Zero();  ///< z of the table, workspace frame (the lowest part's bottom at the start)
};

/// The bench: every part at its workspace pose, nothing held or mated.
WorldState InitialWorld(const Workspace& workspace);

/// The objects of `group`.
std::vector<int> Members(const WorldState& world, int group);

/// Whether the bodies of objects `a` and `b` interpenetrate by more than
/// `tolerance` (length): each body is bounded by its box of `size` centred
/// on the object origin along the object axes (a simple bound, not the
/// solid model: protruding shafts are left out), and the boxes are tested
/// by the separating-axis theorem (15 axes).
bool BoxesInterpenetrate(const Workspace& workspace, const WorldState& world, int a, int b, double tolerance);

/// The invariant after every event (docs/execution.md): each part in exactly
/// one place and the gripper's contents consistent with it; no two parts of
/// different rigid groups interpenetrating beyond the tolerance (box bound
/// above; the held part and the part it is being mated to excepted, and pairs
/// that already overlapped on the bench); every consumed feature consumed
/// once, and only an occupied one. Returns each violation in words; empty
/// when it holds.
std::vector<std::string> CheckWorld(const Workspace& workspace, const WorldState& world, const WorldState& initial);

/// The same invariant on the solid model when `model` is given (else the
/// box bound above): no two parts of different rigid groups share more
/// material than the assembly room's interference check allows
/// (`GeometricModel::FindInterference`, its default tolerance: 1% of the
/// smaller part's volume; a peg in its hole shares nothing with it, so the
/// held part is compared with the part it is being mated to as well), pairs
/// that shared as much on the bench excepted.
std::vector<std::string> CheckWorld(const Workspace& workspace, const WorldState& world, const WorldState& initial,
                                    const assembly::GeometricModel* model);

}  // namespace tenon::execution
