// The accessibility query of section 4.6: "verify that there is enough
// clearance to reach the object along the normal axis of the feature".
//
// The mating part is modelled by its profile (the feature's disc or
// rectangle, shrunk by the contact tolerance) swept along the feature's
// normal axis from beyond the subassembly's bounding box down to the
// feature's centre, and for a cavity on to its depth (section 4.7, step 4:
// the peg ends `depth` below the opening). The feature is accessible iff that
// convex prism shares no point with any part's solid. Holes of primitive-built
// parts are not cut out of their meshes; instead, for each part, the stretch
// of the sweep that runs inside one of the part's cavities (coaxial, profile
// within the cavity's cross-section) is not tested against that part
// (sweep.cpp). That also lets a peg reach through another part's hole.
//
// Broad phase: a box tree over the parts' world bounding boxes, queried with
// the capsule around the sweep's axis. Narrow phase: the prism taken into the
// part's frame and tested exactly against the part's AABB trees
// (collision_model.cpp), so placed copies of one part share their trees.

#include "tenon/core/error.hpp"
#include "tenon/geometry/subassembly.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "collision_model.hpp"
#include "subassembly_impl.hpp"

namespace tenon::geometry {
namespace detail {

// Slab test: the parameter range of the segment inside each pair of planes.
bool SegmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::AlignedBox3d& box) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-300) {
      if (a[i] < box.min()[i] || a[i] > box.max()[i]) return false;
      continue;
    }
    double lo = (box.min()[i] - a[i]) / d[i];
    double hi = (box.max()[i] - a[i]) / d[i];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

void BoxTree::Build(const std::vector<Eigen::AlignedBox3d>& boxes) {
  boxes_ = boxes;
  nodes_.clear();
  order_.resize(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) order_[i] = static_cast<int>(i);
  if (!boxes.empty()) BuildNode(boxes_, 0, static_cast<int>(boxes.size()));
}

int BoxTree::BuildNode(const std::vector<Eigen::AlignedBox3d>& boxes, int first, int count) {
  constexpr int kLeafSize = 4;
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d centers;
  for (int i = first; i < first + count; ++i) {
    const auto& b = boxes[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    box.extend(b);
    centers.extend(b.center());
  }
  nodes_[static_cast<std::size_t>(id)].box = box;
  if (count <= kLeafSize) {
    nodes_[static_cast<std::size_t>(id)].first = first;
    nodes_[static_cast<std::size_t>(id)].count = count;
    return id;
  }
  int axis = 0;
  centers.sizes().maxCoeff(&axis);
  const auto begin = order_.begin() + first;
  std::nth_element(begin, begin + count / 2, begin + count, [&](int x, int y) {
    return boxes[static_cast<std::size_t>(x)].center()[axis] < boxes[static_cast<std::size_t>(y)].center()[axis];
  });
  const int left = BuildNode(boxes, first, count / 2);
  const int right = BuildNode(boxes, first + count / 2, count - count / 2);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

}  // namespace detail

namespace {

void CheckPose(const kinematics::Pose& pose, std::string_view part) {
  if (!kinematics::IsRigid(pose.matrix())) {
    throw tenon::InvalidArgument("part '" + std::string(part) + "': world_T_part is not a rigid transform");
  }
}

Eigen::AlignedBox3d WorldBox(const PlacedPart& part) {
  Eigen::AlignedBox3d box;
  const Eigen::AlignedBox3d& local = part.geometry->bounding_box();
  if (local.isEmpty()) return box;
  for (int i = 0; i < 8; ++i) {
    box.extend(part.world_T_part * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  }
  return box;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

}  // namespace

PartId Subassembly::Impl::Require(std::string_view part) const {
  const auto it = index.find(std::string(part));
  if (it == index.end()) throw tenon::InvalidArgument("no part named '" + std::string(part) + "' in the subassembly");
  return it->second;
}

const FeatureGeometry& Subassembly::Impl::RequireFeature(PartId part, std::string_view feature) const {
  const FeatureGeometry* f = parts[part].geometry->FindFeature(feature);
  if (f == nullptr) {
    throw tenon::InvalidArgument("part '" + parts[part].name + "' has no feature named '" + std::string(feature) + "'");
  }
  return *f;
}

void Subassembly::Impl::EnsureBuilt() const {
  if (built) return;
  world_boxes.clear();
  scene_box.setEmpty();
  for (const PlacedPart& p : parts) {
    world_boxes.push_back(WorldBox(p));
    scene_box.extend(world_boxes.back());
  }
  broad_phase.Build(world_boxes);
  built = true;
}

Subassembly::Impl::Query Subassembly::Impl::Prepare(std::string_view part, std::string_view feature,
                                                    const AccessOptions& options) const {
  if (!(options.contact_tolerance >= 0.0 && options.contact_tolerance < 0.5)) {
    throw tenon::InvalidArgument("AccessOptions::contact_tolerance must be in [0, 0.5)");
  }
  if (!(options.sleeve_wall > 0.0 && std::isfinite(options.sleeve_wall))) {
    throw tenon::InvalidArgument("AccessOptions::sleeve_wall must be a finite number > 0");
  }
  if (!(options.approach_length > 0.0)) {
    throw tenon::InvalidArgument("AccessOptions::approach_length must be > 0 (infinity: the whole scene)");
  }
  Query q;
  q.part = Require(part);
  q.feature = &RequireFeature(q.part, feature);
  EnsureBuilt();
  q.sweep = detail::MakeSweep(*q.feature, parts[q.part].world_T_part, scene_box, options, q.reason);
  return q;
}

AccessResult Subassembly::Impl::Conclude(const Query& q, std::vector<std::string> blockers) const {
  AccessResult result;
  const std::string name = parts[q.part].name + "." + q.feature->name;
  if (!q.sweep) {
    result.status = AccessStatus::kUndecided;
    result.reason = "accessibility of " + name + " is undecided: " + q.reason;
    return result;
  }
  std::sort(blockers.begin(), blockers.end());
  blockers.erase(std::unique(blockers.begin(), blockers.end()), blockers.end());
  if (blockers.empty()) {
    result.status = AccessStatus::kAccessible;
    result.reason = name + " is accessible along its normal axis";
  } else {
    result.status = AccessStatus::kBlocked;
    result.reason = name + " is blocked along its normal axis by " + JoinNames(blockers);
  }
  result.blocked_by = std::move(blockers);
  return result;
}

Subassembly::Subassembly() : impl_(std::make_unique<Impl>()) {}
Subassembly::~Subassembly() = default;
Subassembly::Subassembly(Subassembly&&) noexcept = default;
Subassembly& Subassembly::operator=(Subassembly&&) noexcept = default;

PartId Subassembly::AddPart(std::string name, std::shared_ptr<const PartGeometry> geometry,
                            const kinematics::Pose& world_T_part) {
  if (name.empty()) throw tenon::InvalidArgument("a part needs a name");
  if (impl_->index.count(name) != 0) throw tenon::InvalidArgument("part '" + name + "' is already in the subassembly");
  if (!geometry) throw tenon::InvalidArgument("part '" + name + "' has no geometry");
  CheckPose(world_T_part, name);
  const PartId id = impl_->parts.size();
  impl_->index.emplace(name, id);
  impl_->parts.push_back({std::move(name), std::move(geometry), world_T_part});
  impl_->built = false;
  return id;
}

void Subassembly::SetPose(std::string_view part, const kinematics::Pose& world_T_part) {
  const PartId id = impl_->Require(part);
  CheckPose(world_T_part, part);
  impl_->parts[id].world_T_part = world_T_part;
  impl_->built = false;
}

std::size_t Subassembly::size() const { return impl_->parts.size(); }

const PlacedPart& Subassembly::part(PartId id) const {
  if (id >= impl_->parts.size()) throw tenon::InvalidArgument("part id " + std::to_string(id) + " is out of range");
  return impl_->parts[id];
}

std::optional<PartId> Subassembly::FindPart(std::string_view name) const {
  const auto it = impl_->index.find(std::string(name));
  if (it == impl_->index.end()) return std::nullopt;
  return it->second;
}

Eigen::AlignedBox3d Subassembly::bounding_box() const {
  impl_->EnsureBuilt();
  return impl_->scene_box;
}

void Subassembly::Build() const { impl_->EnsureBuilt(); }

AccessResult Subassembly::Accessibility(std::string_view part, std::string_view feature,
                                        const AccessOptions& options) const {
  const Impl::Query q = impl_->Prepare(part, feature, options);
  std::vector<std::string> blockers;
  if (q.sweep) {
    const detail::Sweep& sweep = *q.sweep;
    // Broad phase: parts whose world box the capsule around the sweep meets.
    std::vector<int> candidates;
    impl_->broad_phase.Query(sweep.PointAt(sweep.extent.begin), sweep.PointAt(sweep.extent.end),
                             sweep.BoundingRadius(), [&](int id) { candidates.push_back(id); });
    std::sort(candidates.begin(), candidates.end());
    // Narrow phase: each piece of the sweep outside the part's cavities, as a
    // prism in the part's frame, against the part's AABB trees.
    for (int id : candidates) {
      const PlacedPart& placed = impl_->parts[static_cast<std::size_t>(id)];
      const kinematics::Pose part_T_world = placed.world_T_part.inverse(Eigen::Isometry);
      for (const detail::Interval& piece : detail::PiecesOutsideCavities(sweep, *placed.geometry, placed.world_T_part)) {
        const detail::ConvexPrism prism = detail::Transform(part_T_world, detail::MakePrism(sweep, piece));
        if (placed.geometry->collision_model().Intersects(prism)) {
          blockers.push_back(placed.name);
          break;
        }
      }
    }
  }
  return impl_->Conclude(q, std::move(blockers));
}

}  // namespace tenon::geometry
