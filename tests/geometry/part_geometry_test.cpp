#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tenon/core/error.hpp"
#include "scenes.hpp"
#include "tenon/geometry/mesh_error.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry {
namespace {

std::filesystem::path MeshPath(const std::string& name) {
  return std::filesystem::path(TENON_SOURCE_DIR) / "tests" / "data" / "meshes" / name;
}

// Loads `name` and returns the MeshError's message; fails the test if the
// file loads or anything else is thrown.
std::string LoadError(const std::string& name, const MeshLimits& limits = {}) {
  try {
    PartGeometry::FromMeshFile(MeshPath(name), {}, limits);
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << "message should name the file: " << e.what();
    EXPECT_NE(e.file().find(name), std::string::npos);
    std::printf("%s\n", e.what());
    return e.problem();
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": expected MeshError, got " << e.what();
    return {};
  }
  ADD_FAILURE() << name << ": loaded, expected MeshError";
  return {};
}

TEST(PartGeometry, ReadsClosedMeshesInEveryFormat) {
  for (const char* name : {"tetra.off", "tetra.ply", "tetra.stl"}) {
    const PartGeometry part = PartGeometry::FromMeshFile(MeshPath(name), {});
    ASSERT_EQ(part.solids().size(), 1u) << name;
    EXPECT_EQ(part.solids()[0].vertices.size(), 4u) << name;
    EXPECT_EQ(part.triangle_count(), 4u) << name;
    EXPECT_TRUE(part.bounding_box().isApprox(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())))
        << name;
  }
  const PartGeometry cube = PartGeometry::FromMeshFile(MeshPath("cube.obj"), {});
  EXPECT_EQ(cube.triangle_count(), 12u);  // quads triangulated
}

TEST(PartGeometry, RejectsMalformedMeshesWithClearErrors) {
  EXPECT_NE(LoadError("not_closed.off").find("not closed"), std::string::npos);
  EXPECT_NE(LoadError("non_manifold.off").find("manifold"), std::string::npos);
  EXPECT_NE(LoadError("truncated.off").find("OFF face 2 claims 3 vertices but lists 2 indices"), std::string::npos)
      << LoadError("truncated.off");
  // Found by the mesh fuzzer: CGAL reserved a billion indices for this face.
  EXPECT_NE(LoadError("huge_face.off").find("OFF face 4 claims 1000000000 vertices"), std::string::npos)
      << LoadError("huge_face.off");
  // With no vertices, CGAL reads the first face from the header's own line.
  EXPECT_NE(LoadError("face_on_header_line.off").find("OFF face 1 claims 3344444444444444 vertices"), std::string::npos)
      << LoadError("face_on_header_line.off");
  EXPECT_FALSE(LoadError("garbage.obj").empty());
  EXPECT_NE(LoadError("too_many_vertices.off").find("limit"), std::string::npos);
  EXPECT_NE(LoadError("inward.off").find("inward"), std::string::npos);
  EXPECT_NE(LoadError("bad_index.off").find("OFF face 4 has '7' where a vertex index below 4 was expected"),
            std::string::npos)
      << LoadError("bad_index.off");
  // CGAL casts a negative index, read as a double, to an unsigned integer
  // (undefined behaviour, which UBSan reports): it never gets that far.
  EXPECT_NE(LoadError("negative_index.off").find("OFF face 1 has '-1' where a vertex index below 4 was expected"),
            std::string::npos)
      << LoadError("negative_index.off");
  EXPECT_NE(LoadError("self_intersecting.off").find("intersects itself"), std::string::npos);
  EXPECT_NE(LoadError("truncated_binary.stl").find("truncated"), std::string::npos);
  EXPECT_NE(LoadError("missing.off").find("no such file"), std::string::npos);
  EXPECT_NE(LoadError("empty.off").find("empty"), std::string::npos);
  EXPECT_NE(LoadError("no_faces.off").find("no faces"), std::string::npos);
  EXPECT_NE(LoadError("tetra.xyz").find("extension"), std::string::npos);
  EXPECT_NE(LoadError("repeated_vertex.off").find("repeats a vertex"), std::string::npos);
}

TEST(PartGeometry, FilesThatCrashedCgalAreRejected) {
  // CGAL's PLY reader crashed on a header without a vertex element, and
  // PMP::triangulate_faces on this folded polygon.
  EXPECT_NE(LoadError("no_vertex_element.ply").find("unknown keyword 'e6ement'"), std::string::npos);
  EXPECT_FALSE(LoadError("folded_polygon.obj").empty());
}

TEST(PartGeometry, PlyThatCgalWouldMisreadIsRejectedBeforeCgalReadsIt) {
  // The mesh fuzzer's crash: CGAL 5.5 casts an integer coordinate to a float
  // property without a check and dereferences null.
  EXPECT_NE(LoadError("integer_coordinate.ply").find("vertex coordinate 'z' must be a float or double"),
            std::string::npos);
  EXPECT_NE(LoadError("short_coordinate.ply").find("vertex coordinate 'y' must be a float or double"),
            std::string::npos);
  // An element CGAL reads with unchecked casts of its own.
  EXPECT_NE(LoadError("halfedge_element.ply").find("element 'halfedge' is not one Tenon reads"), std::string::npos);
  // Face lists that would make CGAL allocate billions of indices.
  EXPECT_NE(LoadError("huge_list.ply").find("PLY face 1 claims 4000000000 vertices of the mesh's 4"),
            std::string::npos);
  EXPECT_NE(LoadError("huge_list_binary.ply").find("PLY face 1 claims 2147483647 vertices of the mesh's 4"),
            std::string::npos);
  // The mesh fuzzer's timeout: CGAL reads ascii values one by one, not token
  // by token, so `1-4000000000` is an index and then the next face's uint
  // count, which wraps to four billion. Each token must be one whole value.
  EXPECT_NE(LoadError("glued_values.ply")
                .find("PLY face 0, property vertex_indices: '1-4000000000' is not one int value"),
            std::string::npos)
      << LoadError("glued_values.ply");
  // CGAL doubles the OFF edge count in an int (UBSan under the mesh
  // fuzzer), and without it reads the first coordinate as the edge count.
  EXPECT_NE(LoadError("huge_edge_count.off").find("declares 1888888888 edges"), std::string::npos)
      << LoadError("huge_edge_count.off");
  EXPECT_NE(LoadError("two_counts.off").find("OFF header has '0.5' where its edge count was expected"),
            std::string::npos)
      << LoadError("two_counts.off");
  // The same class in OFF: an n-dimensional OFF with a dimension of a billion.
  EXPECT_NE(LoadError("four_dimensional.off").find("keyword 'nOFF' is not one Tenon reads"), std::string::npos);
  // The mesh fuzzer's heap overflow in CGAL's OFF colour scanner (a COFF
  // file whose colour is short): colour variants are not read.
  EXPECT_NE(LoadError("coff_short_colour.off").find("keyword 'COFF' is not one Tenon reads"), std::string::npos);
}

TEST(PartGeometry, BinaryPlyWithColoursLoads) {
  const PartGeometry part = PartGeometry::FromMeshFile(MeshPath("tetra_binary.ply"), {});
  EXPECT_EQ(part.triangle_count(), 4u);
  EXPECT_TRUE(part.bounding_box().isApprox(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())));
}

TEST(PartGeometry, NanCoordinateIsRejected) {
  const std::string problem = LoadError("nan.off");
  EXPECT_TRUE(problem.find("non-finite") != std::string::npos || problem.find("parsed") != std::string::npos)
      << problem;
}

TEST(PartGeometry, LimitsAreEnforced) {
  MeshLimits tiny;
  tiny.max_vertices = 3;
  EXPECT_NE(LoadError("tetra.off", tiny).find("4 vertices"), std::string::npos);
  tiny = {};
  tiny.max_faces = 3;
  EXPECT_NE(LoadError("cube.obj", tiny).find("6 faces"), std::string::npos);
  tiny = {};
  tiny.max_bytes = 10;
  EXPECT_NE(LoadError("tetra.ply", tiny).find("bytes"), std::string::npos);
}

TEST(PartGeometry, SelfIntersectionCheckCanBeSkipped) {
  MeshLimits lax;
  lax.check_self_intersections = false;
  EXPECT_NO_THROW(PartGeometry::FromMeshFile(MeshPath("self_intersecting.off"), {}, lax));
}

TEST(PartGeometry, RandomBytesNeverCrash) {
  // Prefixes of valid files in each format, some with a byte flipped: each
  // loads or raises MeshError, never crashes or throws anything else.
  int errors = 0, loaded = 0;
  for (const char* name : {"tetra.off", "tetra.ply", "tetra.stl", "cube.obj", "tetra_binary.ply", "huge_list_binary.ply"}) {
    std::ifstream in(MeshPath(name), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto scratch = std::filesystem::temp_directory_path() /
                         ("tenon_geometry_fuzz" + MeshPath(name).extension().string());
    for (std::size_t cut = 1; cut <= text.size(); cut += 3) {
      std::string mutated = text.substr(0, cut);
      if (cut % 2 == 0 && cut + 1 < text.size()) {
        mutated += static_cast<char>(text[cut] ^ 0x5a);
        mutated += text.substr(cut + 1);
      }
      std::ofstream(scratch, std::ios::binary) << mutated;
      try {
        PartGeometry::FromMeshFile(scratch, {});
        ++loaded;
      } catch (const MeshError&) {
        ++errors;
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << " cut at " << cut << ": " << e.what();
      }
    }
    std::filesystem::remove(scratch);
  }
  EXPECT_GT(errors, 50);
  std::printf("mutated files: %d rejected, %d loaded\n", errors, loaded);
}

TEST(PartGeometry, MeshFilePartAnswersQueries) {
  // The unit cube with its top face as a feature, and a plate on top of it.
  FeatureGeometry top;
  top.name = "top";
  top.type = FeatureType::kRectangularFace;
  top.center = {0, 0, 0.5};
  top.normal = {0, 0, 1};
  top.length = top.width = 1.0;
  auto cube = std::make_shared<const PartGeometry>(PartGeometry::FromMeshFile(MeshPath("cube.obj"), {top}));
  Subassembly s;
  s.AddPart("cube", cube, testing::At({0, 0, 0}));
  EXPECT_TRUE(s.Accessibility("cube", "top").accessible());
  // A plate whose through hole is over the face leaves it accessible; a
  // solid lid does not.
  s.AddPart("plate", testing::Plate(), testing::At({0, 0, 1.5}));
  EXPECT_TRUE(s.Accessibility("cube", "top").accessible());
  s.AddPart("lid", std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, {3, 3, 1}, {})),
            testing::At({0, 0, 3}));
  EXPECT_EQ(s.Accessibility("cube", "top").blocked_by, std::vector<std::string>{"lid"});
}

TEST(PartGeometry, EveryComponentOfAMeshCanBlock) {
  // The first component lies far away; the second, tiny, floats inside the
  // hole without touching the sweep's boundary.
  auto debris = std::make_shared<const PartGeometry>(PartGeometry::FromMeshFile(MeshPath("two_tetra.off"), {}));
  Subassembly s;
  s.AddPart("plate", testing::Plate(), testing::At({0, 0, 0}));
  s.AddPart("debris", debris, testing::At({0, 0, 0}));
  EXPECT_EQ(s.Accessibility("plate", "hole").blocked_by, std::vector<std::string>{"debris"});
  s.SetPose("debris", testing::At({3, 0, 0}));
  EXPECT_TRUE(s.Accessibility("plate", "hole").accessible());
}

TEST(PartGeometry, PrimitiveShapes) {
  const PartGeometry plate = PartGeometry::FromPrimitive(BaseShape::kCylinder, {10, 10, 1}, {});
  EXPECT_NEAR(plate.bounding_box().sizes().z(), 1.0, 1e-12);
  EXPECT_NEAR(plate.bounding_box().sizes().x(), 10.0, 1e-9);
  const PartGeometry rod = PartGeometry::FromPrimitive(BaseShape::kCylinder, {10, 1, 1}, {});
  EXPECT_NEAR(rod.bounding_box().sizes().x(), 10.0, 1e-12);
  EXPECT_LE(rod.bounding_box().sizes().y(), 1.0 + 1e-12);
  // A shaft protrudes; a hole becomes a cavity, not a solid.
  const PartGeometry part = PartGeometry::FromPrimitive(
      BaseShape::kBox, {4, 4, 2},
      {testing::Shaft("s", {0, 0, 4}, {0, 0, 1}, 1, 3), testing::Hole("h", {0, 0, -1}, {0, 0, -1}, 1, 1)});
  EXPECT_EQ(part.solids().size(), 2u);
  EXPECT_NEAR(part.bounding_box().max().z(), 4.0, 1e-12);
  ASSERT_EQ(part.cavities().size(), 1u);
  EXPECT_EQ(part.cavities()[0].feature, "h");
  EXPECT_EQ(BaseShapeFromName("circular-plate"), BaseShape::kCylinder);
  EXPECT_EQ(BaseShapeFromName("block"), BaseShape::kBox);
}

TEST(PartGeometry, BadPrimitiveInputThrows) {
  EXPECT_THROW(PartGeometry::FromPrimitive(BaseShape::kBox, {1, 0, 1}, {}), tenon::InvalidArgument);
  FeatureGeometry bad = testing::Hole("h", {0, 0, 0}, {0, 0, 1}, -1, 1);
  try {
    PartGeometry::FromPrimitive(BaseShape::kBox, {1, 1, 1}, {bad});
    FAIL() << "expected tenon::InvalidArgument";
  } catch (const tenon::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("diameter"), std::string::npos);
  }
}

TEST(FeatureGeometry, TypeNamesRoundTrip) {
  for (FeatureType t : {FeatureType::kCylindricalHole, FeatureType::kRectangularHole, FeatureType::kThread,
                        FeatureType::kRectangularFace, FeatureType::kCircularFace, FeatureType::kCylindricalSurface,
                        FeatureType::kSemiCylindricalDepression, FeatureType::kCylindricalShaft}) {
    EXPECT_EQ(tenon::ParseFeatureType(ToString(t)), t);
  }
  EXPECT_FALSE(tenon::ParseFeatureType("wormhole").has_value());
  FeatureGeometry nut;
  nut.type = FeatureType::kThread;
  nut.internal = true;
  nut.width = 2;
  EXPECT_TRUE(HasCavity(nut));
  EXPECT_EQ(CavityDepth(nut), 2.0);
  EXPECT_FALSE(IsHollow(FeatureType::kThread));
}

}  // namespace
}  // namespace tenon::geometry
