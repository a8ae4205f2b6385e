// CGAL translation unit 2 of 2: reading mesh files and checking that they are
// closed, manifold, outward-oriented triangle meshes.
//
// The header of each format is read by hand first so that a file claiming a
// billion vertices is rejected before CGAL reserves memory for them; CGAL then
// parses the polygon soup, which is checked for indices and finite
// coordinates before it is turned into a Surface_mesh (a soup that is not a
// manifold, consistently oriented polygon mesh cannot be) and checked with
// is_closed, is_outward_oriented and does_self_intersect. Nothing is repaired
// except merging STL's duplicated corner points, which that format requires,
// and fanning polygons into triangles.

#include "mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>

#include "tenon/planner/geometry/mesh_error.hpp"

namespace tenon::planner::geometry::detail {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  return s.substr(begin, s.find_last_not_of(" \t\r\n") - begin + 1);
}

struct Checker {
  std::string file;
  const MeshLimits& limits;

  [[noreturn]] void Fail(const std::string& problem) const { throw MeshError(file, problem); }

  void CheckCounts(std::uintmax_t vertices, std::uintmax_t faces, const char* where) const {
    if (vertices > limits.max_vertices) {
      Fail(std::string(where) + " " + std::to_string(vertices) + " vertices, more than the limit of " +
           std::to_string(limits.max_vertices));
    }
    if (faces > limits.max_faces) {
      Fail(std::string(where) + " " + std::to_string(faces) + " faces, more than the limit of " +
           std::to_string(limits.max_faces));
    }
  }

  // OFF: optional "OFF"-like keyword, then "nv nf ne", '#' comments allowed.
  void PrecheckOff(std::istream& in) const {
    std::string token;
    std::vector<std::string> tokens;
    std::string line;
    while (tokens.size() < 4 && std::getline(in, line)) {
      line = line.substr(0, line.find('#'));
      std::istringstream words(line);
      while (words >> token) tokens.push_back(token);
    }
    std::size_t first = 0;
    if (!tokens.empty() && tokens[0].size() >= 3 &&
        tokens[0].compare(tokens[0].size() - 3, 3, "OFF") == 0) {
      first = 1;
    }
    if (tokens.size() < first + 2) Fail("OFF header is missing its vertex and face counts");
    std::uintmax_t counts[2];
    for (int i = 0; i < 2; ++i) {
      const std::string& t = tokens[first + static_cast<std::size_t>(i)];
      if (t.empty() || !std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); }) ||
          t.size() > 18) {
        Fail("OFF header has '" + t + "' where a vertex or face count was expected");
      }
      counts[i] = std::stoull(t);
    }
    CheckCounts(counts[0], counts[1], "OFF header declares");
    // A face line gives its vertex count first; CGAL's reader reserves that
    // many indices before reading them, so a count larger than the line's
    // indices (or than the mesh's vertices) is refused here. Vertex lines
    // come first, one a line; the header line may have carried more tokens.
    const std::size_t header_tokens = first + 3;
    std::uintmax_t skip = counts[0];
    std::uintmax_t face = 0;
    if (tokens.size() > header_tokens) skip = skip > 0 ? skip - 1 : 0;  // a vertex on the header's line
    while (face < counts[1] && std::getline(in, line)) {
      line = line.substr(0, line.find('#'));
      std::istringstream words(line);
      std::vector<std::string> w;
      while (words >> token) w.push_back(token);
      if (w.empty()) continue;
      if (skip > 0) {
        --skip;
        continue;
      }
      ++face;
      const std::string& k = w[0];
      if (k.size() > 18 || !std::all_of(k.begin(), k.end(), [](unsigned char c) { return std::isdigit(c); }))
        Fail("OFF face " + std::to_string(face) + " does not start with its vertex count");
      const std::uintmax_t n = std::stoull(k);
      if (n + 1 > w.size() || n > counts[0])
        Fail("OFF face " + std::to_string(face) + " claims " + k + " vertices but lists " +
             std::to_string(w.size() - 1) + " indices");
    }
  }

  // PLY: CGAL's reader trusts the header (a header without a vertex element
  // crashes it), so the header is checked strictly here: "ply", a known
  // format, elements with known property types, a vertex element with x, y,
  // z and a face element with a vertex-index list, "end_header".
  void PrecheckPly(std::istream& in) const {
    static const std::vector<std::string> kScalars = {"char",  "uchar",  "short",  "ushort", "int",
                                                      "uint",  "float",  "double", "int8",   "uint8",
                                                      "int16", "uint16", "int32",  "uint32", "float32",
                                                      "float64"};
    auto scalar = [&](const std::string& t) { return std::find(kScalars.begin(), kScalars.end(), t) != kScalars.end(); };
    std::string line;
    if (!std::getline(in, line) || Trim(line) != "ply") Fail("does not start with the PLY magic line 'ply'");
    std::uintmax_t vertices = 0, faces = 0;
    bool format = false, ended = false, has_vertex = false, has_face = false;
    std::string element;
    int xyz = 0;
    bool face_list = false;
    for (int number = 2; number < 1000 && std::getline(in, line); ++number) {
      std::istringstream words(Trim(line));
      std::vector<std::string> w;
      for (std::string word; words >> word;) w.push_back(word);
      const std::string where = "PLY header line " + std::to_string(number) + " '" + Trim(line) + "'";
      if (w.empty()) Fail(where + " is empty");
      if (w[0] == "comment" || w[0] == "obj_info") continue;
      if (w[0] == "end_header") {
        ended = true;
        break;
      }
      if (w[0] == "format") {
        if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
          Fail(where + ": unknown format");
        }
        format = true;
      } else if (w[0] == "element") {
        if (w.size() != 3 || w[2].empty() || w[2].size() > 18 ||
            !std::all_of(w[2].begin(), w[2].end(), [](unsigned char c) { return std::isdigit(c); })) {
          Fail(where + ": expected 'element NAME COUNT'");
        }
        element = w[1];
        const std::uintmax_t count = std::stoull(w[2]);
        if (element == "vertex") vertices = count, has_vertex = true;
        if (element == "face") faces = count, has_face = true;
      } else if (w[0] == "property") {
        if (element.empty()) Fail(where + ": a property before any element");
        if (w.size() == 5 && w[1] == "list" && scalar(w[2]) && scalar(w[3])) {
          if (element == "face" && (w[4] == "vertex_indices" || w[4] == "vertex_index")) face_list = true;
        } else if (w.size() == 3 && scalar(w[1])) {
          if (element == "vertex" && (w[2] == "x" || w[2] == "y" || w[2] == "z")) ++xyz;
        } else {
          Fail(where + ": expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
        }
      } else {
        Fail(where + ": unknown keyword '" + w[0] + "'");
      }
    }
    if (!ended) Fail("PLY header has no end_header line");
    if (!format) Fail("PLY header has no format line");
    if (!has_vertex || xyz != 3) Fail("PLY header has no vertex element with x, y and z");
    if (!has_face || !face_list) Fail("PLY header has no face element with a vertex_indices list");
    CheckCounts(vertices, faces, "PLY header declares");
  }

  // Binary STL: 80-byte header, a 32-bit triangle count, 50 bytes a triangle.
  void PrecheckStl(std::istream& in, std::uintmax_t bytes) const {
    char head[84] = {};
    in.read(head, 84);
    if (in.gcount() < 5) Fail("is too short to be an STL file");
    const bool ascii = std::string(head, 5) == "solid";
    if (in.gcount() == 84) {
      std::uint32_t count = 0;
      for (int i = 0; i < 4; ++i) count |= static_cast<std::uint32_t>(static_cast<unsigned char>(head[80 + i])) << (8 * i);
      const bool binary_size_matches = bytes == 84 + 50ull * count;
      if (binary_size_matches) {
        CheckCounts(3ull * count, count, "binary STL header declares");
        return;
      }
      if (!ascii) {
        Fail("binary STL header declares " + std::to_string(count) + " triangles but the file has " +
             std::to_string(bytes) + " bytes (truncated?)");
      }
    } else if (!ascii) {
      Fail("is too short to be a binary STL file");
    }
  }

  // OBJ has no header: count the vertex and face lines.
  void PrecheckObj(std::istream& in) const {
    std::string line;
    std::uintmax_t vertices = 0, faces = 0;
    while (std::getline(in, line)) {
      if (line.rfind("v ", 0) == 0) ++vertices;
      if (line.rfind("f ", 0) == 0) ++faces;
    }
    CheckCounts(vertices, faces, "has");
  }
};

}  // namespace

TriangleMesh ReadClosedMesh(const std::filesystem::path& path, const MeshLimits& limits) {
  const Checker check{path.string(), limits};
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) check.Fail("no such file");
  if (!std::filesystem::is_regular_file(path, ec)) check.Fail("is not a regular file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) check.Fail("cannot read its size: " + ec.message());
  if (bytes == 0) check.Fail("is empty");
  if (bytes > limits.max_bytes) {
    check.Fail("has " + std::to_string(bytes) + " bytes, more than the limit of " + std::to_string(limits.max_bytes));
  }
  const std::string ext = Lower(path.extension().string());
  if (ext != ".off" && ext != ".obj" && ext != ".stl" && ext != ".ply") {
    check.Fail("has extension '" + path.extension().string() + "'; expected .off, .obj, .stl or .ply");
  }
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) check.Fail("cannot be opened");
    if (ext == ".off") check.PrecheckOff(in);
    if (ext == ".ply") check.PrecheckPly(in);
    if (ext == ".stl") check.PrecheckStl(in, bytes);
    if (ext == ".obj") check.PrecheckObj(in);
  }

  std::vector<Point> points;
  std::vector<Polygon> polygons;
  bool parsed = false;
  try {
    const std::string name = path.string();
    if (ext == ".off") parsed = CGAL::IO::read_OFF(name, points, polygons);
    if (ext == ".obj") parsed = CGAL::IO::read_OBJ(name, points, polygons);
    if (ext == ".ply") parsed = CGAL::IO::read_PLY(name, points, polygons);
    if (ext == ".stl") parsed = CGAL::IO::read_STL(name, points, polygons);
  } catch (const std::exception& e) {
    check.Fail(std::string("cannot be parsed: ") + e.what());
  }
  if (!parsed) check.Fail("cannot be parsed as " + ext.substr(1) + " (malformed or truncated)");
  check.CheckCounts(points.size(), polygons.size(), "has");
  if (polygons.empty()) check.Fail("has no faces");

  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      check.Fail("vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() < 3) check.Fail("face " + std::to_string(f) + " has fewer than 3 vertices");
    for (std::size_t index : polygons[f]) {
      if (index >= points.size()) {
        check.Fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(index) + " of " +
                   std::to_string(points.size()));
      }
    }
  }
  if (ext == ".stl") PMP::merge_duplicate_points_in_polygon_soup(points, polygons);

  // Polygons are fanned into triangles here rather than by
  // PMP::triangulate_faces, which crashes on some non-planar polygons; a fan
  // that folds over itself is caught below as degenerate or self-intersecting.
  std::vector<Polygon> triangles;
  triangles.reserve(polygons.size());
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const Polygon& p = polygons[f];
    Polygon sorted = p;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      check.Fail("face " + std::to_string(f) + " repeats a vertex");
    }
    for (std::size_t i = 1; i + 1 < p.size(); ++i) triangles.push_back({p[0], p[i], p[i + 1]});
  }
  check.CheckCounts(points.size(), triangles.size(), "has, once triangulated,");

  if (!PMP::is_polygon_soup_a_polygon_mesh(triangles)) {
    check.Fail(
        "is not a manifold, consistently oriented mesh: an edge is shared by more than two faces, faces "
        "meet only at a vertex, or neighbouring faces disagree in orientation");
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  std::size_t border = 0;
  for (auto h : mesh.halfedges()) border += mesh.is_border(h) ? 1 : 0;
  if (border > 0) check.Fail("is not closed: " + std::to_string(border) + " edges lie on a hole's border");
  std::size_t degenerate = 0;
  for (auto f : mesh.faces()) degenerate += PMP::is_degenerate_triangle_face(f, mesh) ? 1 : 0;
  if (degenerate > 0) check.Fail("has " + std::to_string(degenerate) + " degenerate (zero-area) triangles");
  if (!PMP::is_outward_oriented(mesh)) check.Fail("is oriented inward (its faces' normals point into the solid)");
  if (limits.check_self_intersections && PMP::does_self_intersect(mesh)) check.Fail("intersects itself");

  TriangleMesh out;
  out.vertices.reserve(mesh.number_of_vertices());
  std::vector<int> index(mesh.num_vertices(), -1);
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    index[v.idx()] = static_cast<int>(out.vertices.size());
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) t[static_cast<std::size_t>(k++)] = index[v.idx()];
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace tenon::planner::geometry::detail
