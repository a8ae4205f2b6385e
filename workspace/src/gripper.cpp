#include "tenon/workspace/gripper.hpp"

#include <algorithm>

namespace tenon {

Robot::Gripper WorkspaceGripper(const Workspace& workspace) {
  if (workspace.robot.gripper.given) return workspace.robot.gripper;
  double largest = 0;
  for (const Object& o : workspace.objects) largest = std::max(largest, o.size.maxCoeff());
  if (largest <= 0) largest = 100;
  Robot::Gripper g;
  g.opening = {0, 1.25 * largest};
  g.finger = Eigen::Vector3d(0.15, 0.05, 0.5) * largest;
  return g;
}

}  // namespace tenon
