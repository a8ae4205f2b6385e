// Time to build a subassembly model and time per accessibility query against
// the number of parts: N plates with a hole in a square grid, every other one
// with a peg in its hole. Run:
//   geometry_accessibility_benchmark --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "tenon/geometry/fcl_cross_check.hpp"
#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry {
namespace {

std::shared_ptr<const PartGeometry> GridPlate() {
  FeatureGeometry hole;
  hole.name = "hole";
  hole.type = FeatureType::kCylindricalHole;
  hole.center = {0, 0, 1};
  hole.normal = {0, 0, 1};
  hole.diameter = 2;
  hole.depth = 2;
  FeatureGeometry top = hole;
  top.name = "top";
  top.type = FeatureType::kRectangularFace;
  top.length = top.width = 10;
  return std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {10, 10, 2}, {hole, top}));
}

std::shared_ptr<const PartGeometry> GridPeg() {
  return std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kCylinder, {4, 1.95, 1.95}, {}));
}

// `parts` parts in total: plates on a 12-unit grid, pegs in every other hole.
Subassembly MakeGrid(int parts, const std::shared_ptr<const PartGeometry>& plate,
                     const std::shared_ptr<const PartGeometry>& peg) {
  Subassembly s;
  const int side = static_cast<int>(std::ceil(std::sqrt(parts)));
  int added = 0;
  for (int i = 0; added < parts; ++i) {
    kinematics::Pose pose = kinematics::Pose::Identity();
    pose.translation() = Eigen::Vector3d(12.0 * (i % side), 12.0 * (i / side), 0.0);
    s.AddPart("plate" + std::to_string(i), plate, pose);
    ++added;
    if (i % 2 == 1 && added < parts) {
      kinematics::Pose down = pose;
      down.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      down.translation().z() = 1.0;
      s.AddPart("peg" + std::to_string(i), peg, down);
      ++added;
    }
  }
  return s;
}

void BM_BuildModel(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  for (auto _ : state) {
    // Per-part geometry (meshes and AABB trees) is built once per distinct
    // part and shared; the subassembly then places it and builds the broad phase.
    auto plate = GridPlate();
    auto peg = GridPeg();
    Subassembly s = MakeGrid(parts, plate, peg);
    s.Build();
    benchmark::DoNotOptimize(s);
  }
  state.counters["parts"] = parts;
}

void BM_BuildModelDistinctGeometry(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  for (auto _ : state) {
    // Worst case: every part's geometry and trees built anew.
    Subassembly s;
    const int side = static_cast<int>(std::ceil(std::sqrt(parts)));
    for (int i = 0; i < parts; ++i) {
      kinematics::Pose pose = kinematics::Pose::Identity();
      pose.translation() = Eigen::Vector3d(12.0 * (i % side), 12.0 * (i / side), 0.0);
      s.AddPart("plate" + std::to_string(i), GridPlate(), pose);
    }
    s.Build();
    benchmark::DoNotOptimize(s);
  }
  state.counters["parts"] = parts;
}

void BM_Query(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  const bool face = state.range(1) != 0;
  Subassembly s = MakeGrid(parts, GridPlate(), GridPeg());
  s.Build();
  // Query the plates in turn: half have a peg in the hole (blocked).
  std::vector<std::string> plates;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.part(i).name.rfind("plate", 0) == 0) plates.push_back(s.part(i).name);
  }
  std::size_t next = 0, blocked = 0, queries = 0;
  for (auto _ : state) {
    const AccessResult r = s.Accessibility(plates[next], face ? "top" : "hole");
    blocked += r.status == AccessStatus::kBlocked ? 1 : 0;
    ++queries;
    next = (next + 1) % plates.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["parts"] = parts;
  state.counters["blocked_fraction"] = queries ? static_cast<double>(blocked) / static_cast<double>(queries) : 0.0;
}

// The same grid with plates read from tests/data/meshes/plate_with_hole.off
// (512 triangles, the hole really cut) instead of 12-triangle boxes.
void BM_QueryMeshPlates(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  const auto path = std::string(TENON_SOURCE_DIR) + "/tests/data/meshes/plate_with_hole.off";
  auto plate = std::make_shared<const PartGeometry>(
      PartGeometry::FromMeshFile(path, GridPlate()->features(), {}, /*holes_as_cavities=*/false));
  Subassembly s = MakeGrid(parts, plate, GridPeg());
  s.Build();
  std::vector<std::string> plates;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.part(i).name.rfind("plate", 0) == 0) plates.push_back(s.part(i).name);
  }
  std::size_t next = 0;
  for (auto _ : state) {
    const AccessResult r = s.Accessibility(plates[next], "hole");
    next = (next + 1) % plates.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["parts"] = parts;
}

// Reference run in the same process: the FCL cross-check answers the same
// queries with no broad phase and BVHs built per call; compare BM_Query to it.
void BM_QueryFclReference(benchmark::State& state) {
  const int parts = static_cast<int>(state.range(0));
  Subassembly s = MakeGrid(parts, GridPlate(), GridPeg());
  s.Build();
  std::vector<std::string> plates;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.part(i).name.rfind("plate", 0) == 0) plates.push_back(s.part(i).name);
  }
  std::size_t next = 0;
  for (auto _ : state) {
    const AccessResult r = AccessibilityFcl(s, plates[next], "hole");
    next = (next + 1) % plates.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["parts"] = parts;
}

BENCHMARK(BM_BuildModel)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildModelDistinctGeometry)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QueryMeshPlates)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QueryFclReference)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Query)->ArgsProduct({{10, 100, 1000}, {0, 1}})->ArgNames({"parts", "face"})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tenon::geometry

BENCHMARK_MAIN();
