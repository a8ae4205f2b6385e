#pragma once
// Parts placed in the world and the accessibility query over them.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/kinematics/spatial.hpp"
#include "tenon/geometry/accessibility.hpp"
#include "tenon/geometry/part_geometry.hpp"

namespace tenon::geometry {

/// Index of a part in a `Subassembly`, in the order added.
using PartId = std::size_t;

/// One part of a subassembly.
struct PlacedPart {
  std::string name;
  std::shared_ptr<const PartGeometry> geometry;
  /// Maps part coordinates to world coordinates.
  kinematics::Pose world_T_part = kinematics::Pose::Identity();
};

/// Parts at world poses, with features marked occupied or consumed by the
/// operations performed so far, and the accessibility query of section 4.6.
///
/// Not thread-safe while parts are added or moved; once `Build()` has run,
/// concurrent `Accessibility` calls are safe.
class Subassembly {
 public:
  Subassembly();
  ~Subassembly();
  Subassembly(Subassembly&&) noexcept;
  Subassembly& operator=(Subassembly&&) noexcept;

  /// Adds a part at `world_T_part`. Throws `tenon::InvalidArgument` when the
  /// name is empty or already used, the geometry is null or the pose is not
  /// rigid.
  PartId AddPart(std::string name, std::shared_ptr<const PartGeometry> geometry,
                 const kinematics::Pose& world_T_part);

  /// Moves a part. Throws `tenon::InvalidArgument` for an unknown name or a
  /// pose that is not rigid.
  void SetPose(std::string_view part, const kinematics::Pose& world_T_part);

  std::size_t size() const;
  const PlacedPart& part(PartId id) const;
  std::optional<PartId> FindPart(std::string_view name) const;

  /// World bounding box of everything placed.
  Eigen::AlignedBox3d bounding_box() const;

  /// Builds the broad phase (a bounding-volume tree over the parts' world
  /// boxes). Queries build it when needed; call this first to time the
  /// build or to query from several threads.
  void Build() const;

  /// Whether `part.feature` is accessible: the mating part's profile (a disc
  /// of the feature's diameter, or its length x width rectangle) swept along
  /// the feature's normal axis from outside the whole subassembly (or, when
  /// `AccessOptions::approach_length` bounds it, from that far out) down to the
  /// feature's centre - and on into a hole, depression or internal thread to
  /// its depth - touches no part. Contact exactly at the mating surface is
  /// not a collision (`AccessOptions::contact_tolerance`); the part's own
  /// material blocks like any other part's except inside the feature's own
  /// cavity. A cylindrical surface is approached down to the end of its
  /// span. Undecided when the feature has a zero or non-finite size, normal
  /// or (for a cavity) depth. Throws `tenon::InvalidArgument` for an unknown
  /// part or feature or bad options.
  AccessResult Accessibility(std::string_view part, std::string_view feature,
                             const AccessOptions& options = {}) const;

  /// Internal, shared with the FCL cross-check: the sweep pieces to test
  /// against each part. See src/geometry/sweep.hpp.
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace tenon::geometry
