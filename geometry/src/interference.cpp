// The interference check: the material of the smaller part, as sample points
// filling it (part_geometry.cpp), each tested against the other part's
// material (inside one of its solids, outside its cavities). The shared
// volume is the count of samples inside times the cell volume. A regular grid
// of cell centres is deterministic and, for a smooth overlap, converges as
// the cells shrink; with kCells = 32768 the cell is about 1/32 of the part's
// size, so an overlap of 1% of its volume is some 300 samples.

#include "tenon/geometry/interference.hpp"

#include <algorithm>
#include <cmath>

#include "tenon/core/error.hpp"

namespace tenon::geometry {
namespace {

Eigen::AlignedBox3d WorldBox(const PlacedPart& part) {
  Eigen::AlignedBox3d box;
  const Eigen::AlignedBox3d& local = part.geometry->bounding_box();
  if (local.isEmpty()) return box;
  for (int i = 0; i < 8; ++i)
    box.extend(part.world_T_part * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return box;
}

}  // namespace

InterferenceResult Interference(const PlacedPart& a, const PlacedPart& b, const InterferenceOptions& options) {
  if (!a.geometry || !b.geometry) throw tenon::InvalidArgument("interference check of a part without geometry");
  if (!(options.tolerance >= 0.0 && options.tolerance < 1.0))
    throw tenon::InvalidArgument("InterferenceOptions::tolerance must be in [0, 1)");
  const MaterialSamples& sa = a.geometry->material_samples();
  const MaterialSamples& sb = b.geometry->material_samples();
  const bool a_smaller = sa.volume() <= sb.volume();
  const PlacedPart& probe = a_smaller ? a : b;
  const PlacedPart& other = a_smaller ? b : a;
  const MaterialSamples& samples = a_smaller ? sa : sb;
  InterferenceResult result;
  result.smaller = probe.name;
  result.larger = other.name;
  if (samples.points.empty() || !WorldBox(a).intersects(WorldBox(b))) return result;
  const kinematics::Pose other_T_probe = other.world_T_part.inverse(Eigen::Isometry) * probe.world_T_part;
  const Eigen::AlignedBox3d& other_box = other.geometry->bounding_box();
  std::size_t inside = 0;
  for (const Eigen::Vector3d& p : samples.points) {
    const Eigen::Vector3d q = other_T_probe * p;
    if (other_box.contains(q) && other.geometry->IsMaterial(q)) ++inside;
  }
  result.overlap_volume = samples.cell_volume * static_cast<double>(inside);
  result.fraction = static_cast<double>(inside) / static_cast<double>(samples.points.size());
  result.interferes = result.fraction > options.tolerance;
  return result;
}

}  // namespace tenon::geometry
