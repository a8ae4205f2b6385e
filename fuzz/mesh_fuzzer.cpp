// Fuzzes the mesh reader (OFF, OBJ, STL, PLY through CGAL): any input must
// load as a closed, manifold, oriented solid or raise MeshError. The first
// byte picks the format; the rest is the file.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "tenon/geometry/mesh_error.hpp"
#include "tenon/geometry/part_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kExtensions[] = {".off", ".obj", ".stl", ".ply"};
  const std::string path = "/tmp/tenon_fuzz_mesh_" + std::to_string(getpid()) + kExtensions[data[0] % 4];
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  tenon::geometry::MeshLimits limits;
  limits.max_vertices = 20000;
  limits.max_faces = 40000;
  try {
    tenon::geometry::PartGeometry::FromMeshFile(path, {}, limits);
  } catch (const tenon::geometry::MeshError&) {
  }
  std::remove(path.c_str());
  return 0;
}
