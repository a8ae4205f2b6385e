#pragma once
// Private: the inside of Subassembly, shared with the FCL cross-check.

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sweep.hpp"
#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry {

namespace detail {

/// A bounding-volume tree over boxes (the broad phase): median splits along
/// the longest axis, leaves of a few boxes.
class BoxTree {
 public:
  void Build(const std::vector<Eigen::AlignedBox3d>& boxes);
  /// Calls `visit(i)` for every box i that the capsule (segment a-b, radius r)
  /// may touch: the segment against each box grown by r, a conservative test.
  template <typename Visit>
  void Query(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, Visit&& visit) const;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf: range in order_
  };
  int BuildNode(const std::vector<Eigen::AlignedBox3d>& boxes, int first, int count);
  std::vector<Node> nodes_;
  std::vector<int> order_;
  std::vector<Eigen::AlignedBox3d> boxes_;
};

bool SegmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::AlignedBox3d& box);

template <typename Visit>
void BoxTree::Query(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, Visit&& visit) const {
  if (nodes_.empty()) return;
  std::vector<int> stack = {0};
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(r);
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    const Eigen::AlignedBox3d grown(node.box.min() - grow, node.box.max() + grow);
    if (!SegmentHitsBox(a, b, grown)) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int id = order_[static_cast<std::size_t>(i)];
        const Eigen::AlignedBox3d& box = boxes_[static_cast<std::size_t>(id)];
        if (SegmentHitsBox(a, b, Eigen::AlignedBox3d(box.min() - grow, box.max() + grow))) visit(id);
      }
    } else {
      stack.push_back(node.left);
      stack.push_back(node.right);
    }
  }
}

}  // namespace detail

struct Subassembly::Impl {
  std::vector<PlacedPart> parts;
  std::unordered_map<std::string, PartId> index;

  mutable bool built = false;
  mutable std::vector<Eigen::AlignedBox3d> world_boxes;
  mutable Eigen::AlignedBox3d scene_box;
  mutable detail::BoxTree broad_phase;

  /// A query resolved to its part, feature and sweep (none when undecided,
  /// with `reason` set).
  struct Query {
    PartId part = 0;
    const FeatureGeometry* feature = nullptr;
    std::optional<detail::Sweep> sweep;
    std::string reason;
  };

  PartId Require(std::string_view part) const;
  const FeatureGeometry& RequireFeature(PartId part, std::string_view feature) const;
  void EnsureBuilt() const;
  Query Prepare(std::string_view part, std::string_view feature, const AccessOptions& options) const;
  /// The result for `query` given the names of the parts found in the way.
  AccessResult Conclude(const Query& query, std::vector<std::string> blockers) const;
};

}  // namespace tenon::geometry
