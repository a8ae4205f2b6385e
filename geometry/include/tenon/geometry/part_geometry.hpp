#pragma once
// The solid model of one part in its own frame: closed triangle meshes read
// from a file or built from the part's box (or cylinder) and its features,
// plus the cavities its holes leave.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tenon/core/error.hpp"
#include "tenon/geometry/feature_geometry.hpp"
#include "tenon/geometry/triangle_mesh.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::geometry {

namespace detail {
class CollisionModel;  // AABB trees over the solids; defined in src/geometry.
struct SampleCache;    // the material samples, computed on first use
}  // namespace detail

/// Limits on a mesh file, checked before and after parsing so that a hostile
/// or broken file fails fast with a `MeshError` instead of exhausting memory.
struct MeshLimits {
  std::uintmax_t max_bytes = std::uintmax_t{64} << 20;
  std::size_t max_vertices = 1'000'000;
  std::size_t max_faces = 2'000'000;
  /// Reject self-intersecting meshes (costs O(n log n) at load time).
  bool check_self_intersections = true;
};

/// The general shape a part's `size` box is filled with.
enum class BaseShape { kBox, kCylinder };

/// `kCylinder` when the workspace's free-text `shape` names a round part
/// (contains "cylind", "circular", "disc", "disk" or "rod"), else `kBox`.
BaseShape BaseShapeFromName(std::string_view shape);

/// The cylinder inscribed in a box of `extents` along x, y, z (any order of
/// size): a plate (its two largest extents the closer pair) has its axis
/// along the smallest extent and the largest as its diameter, a rod its axis
/// along the largest and the middle one as its diameter. Of equal extents,
/// the later axis is the smaller (so [l, w, h] sorted largest first gives z
/// for a plate, x for a rod).
struct InscribedCylinder {
  int axis = 2;  ///< 0, 1, 2: x, y, z of the part frame
  double length = 0.0;
  double diameter = 0.0;
};
InscribedCylinder CylinderInBox(const Eigen::Vector3d& extents);

/// A hole of a primitive-built part, kept as a negative volume instead of
/// being cut out of the mesh (no corefinement): the accessibility test treats
/// the part's material inside a cavity as absent wherever the swept profile
/// lies within the cavity's cross-section. All in the part frame.
struct Cavity {
  /// Name of the feature that makes the cavity.
  std::string feature;
  /// Centre of the opening.
  Eigen::Vector3d opening_center = Eigen::Vector3d::Zero();
  /// Unit normal out of the opening; the cavity runs `depth` against it.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Unit direction of `length` for a rectangular cavity.
  Eigen::Vector3d length_direction = Eigen::Vector3d::UnitX();
  bool rectangular = false;
  double diameter = 0.0;
  double length = 0.0;
  double width = 0.0;
  double depth = 0.0;

  /// Whether `p` (same frame) lies in the cavity: within its cross-section
  /// and between its opening and its bottom, `slack` (a length) included.
  bool Contains(const Eigen::Vector3d& p, double slack) const;
};

/// Points that fill a part's material, for the interference check: the
/// centres of the cells of a regular grid over its bounding box (about
/// `kCells` of them, near-cubic) that are material (`PartGeometry::IsMaterial`),
/// each standing for `cell_volume`. Part frame.
struct MaterialSamples {
  static constexpr int kCells = 32768;
  std::vector<Eigen::Vector3d> points;
  double cell_volume = 0.0;
  /// The material's volume as the samples estimate it.
  double volume() const { return cell_volume * static_cast<double>(points.size()); }
};

/// A part's closed solid model in the part frame (origin at the centre of
/// mass, x, y, z along length, width, height). Immutable once built; share it
/// between placed copies of a part through `std::shared_ptr<const PartGeometry>`.
class PartGeometry {
 public:
  /// Reads a closed, manifold, outward-oriented triangle mesh (OFF, OBJ, STL
  /// or PLY, chosen by extension; polygons are triangulated) in the part
  /// frame. `features` describe it. With `holes_as_cavities`, holes among
  /// them also become cavities as for primitive parts: a tessellated hole is
  /// usually an inscribed polygon, narrower than its nominal diameter, and
  /// would otherwise block its own mating profile; pass false when the mesh's
  /// holes are at least their nominal size and the mesh alone should decide.
  /// Throws `MeshError` naming the file and the problem: missing, too large,
  /// unparsable or truncated, too many vertices or faces, non-finite
  /// coordinates, bad indices, non-manifold, not closed, inward oriented,
  /// degenerate or self-intersecting.
  static PartGeometry FromMeshFile(const std::filesystem::path& file,
                                   std::vector<FeatureGeometry> features,
                                   const MeshLimits& limits = {},
                                   bool holes_as_cavities = true);

  /// Builds a part from the box of `size` = its extents along x, y, z (in
  /// any order of size) centred on the origin, or the cylinder inscribed in
  /// it (`kCylinder`, `CylinderInBox`).
  /// Shafts and external threads are added as cylinders protruding along
  /// their normal (`height` or `width` back from the centre); holes,
  /// depressions and internal threads become cavities. Round shapes use
  /// `segments` sides. Throws `tenon::InvalidArgument` for a size or feature
  /// dimension that is not finite and >= 0 (size: > 0).
  static PartGeometry FromPrimitive(BaseShape shape, const Eigen::Vector3d& size,
                                    std::vector<FeatureGeometry> features,
                                    int segments = 32);

  /// The one way a workspace object becomes a solid (the geometric model,
  /// the commands' clearance, the motion room's collision world and the
  /// viewer all call it): `object.mesh` when it has one (`FromMeshFile`),
  /// else `FromPrimitive` of `BaseShapeFromName(object.shape)` and
  /// `object.Extents()`, its extents along its own axes (the file's `box`
  /// unsorted, or `size`), with its features. Throws as those do.
  static PartGeometry FromObject(const Object& object, const MeshLimits& limits = {}, int segments = 32);

  /// The closed solids whose union is the part, part frame. They may overlap.
  const std::vector<TriangleMesh>& solids() const { return solids_; }
  const std::vector<FeatureGeometry>& features() const { return features_; }
  const std::vector<Cavity>& cavities() const { return cavities_; }
  /// The feature called `name`, or nullptr.
  const FeatureGeometry* FindFeature(std::string_view name) const;
  /// Axis-aligned bounding box of the solids, part frame.
  const Eigen::AlignedBox3d& bounding_box() const { return bounding_box_; }
  /// Total triangle count over the solids.
  std::size_t triangle_count() const;

  /// Whether `p` (part frame) is the part's material: strictly inside one of
  /// its solids and in none of its cavities (a point on a surface, or on a
  /// cavity's wall, is not material, so parts in exact contact share none).
  /// A primitive part whose shaft or external thread runs back into its box
  /// from a free end on or inside it (Torras's pegs, "a height of 2.0, more
  /// than its part's height") has a box that only holds its features: its
  /// material is then the features' solids alone (`box_is_envelope`).
  bool IsMaterial(const Eigen::Vector3d& p) const;
  /// Whether the base box (or cylinder) is only the envelope of the
  /// features, not material; see `IsMaterial`.
  bool box_is_envelope() const { return box_is_envelope_; }
  /// The part's material as sample points; computed on first use and then
  /// kept (safe to call from several threads).
  const MaterialSamples& material_samples() const;

  /// Internal: the collision model used by `Subassembly`.
  const detail::CollisionModel& collision_model() const { return *model_; }

 private:
  PartGeometry(std::vector<TriangleMesh> solids, std::vector<FeatureGeometry> features,
               bool holes_as_cavities);

  std::vector<TriangleMesh> solids_;
  std::vector<FeatureGeometry> features_;
  std::vector<Cavity> cavities_;
  Eigen::AlignedBox3d bounding_box_;
  std::shared_ptr<const detail::CollisionModel> model_;
  std::shared_ptr<detail::SampleCache> samples_;
  bool box_is_envelope_ = false;
};

}  // namespace tenon::geometry
