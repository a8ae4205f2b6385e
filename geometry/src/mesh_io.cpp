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

#include "tenon/core/text.hpp"
#include "mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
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

#include "tenon/geometry/mesh_error.hpp"

namespace tenon::geometry::detail {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Polygon = std::vector<std::size_t>;

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  return s.substr(begin, s.find_last_not_of(" \t\r\n") - begin + 1);
}

// Whether `t` is a whole number of at most 18 digits (no sign): what fits
// std::stoull, and an unsigned 64-bit count, without overflow.
bool WholeNumber(const std::string& t) {
  return !t.empty() && t.size() <= 18 && std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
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
    // CGAL also reads 4OFF (homogeneous), nOFF (n-dimensional), SKEL,
    // binary OFF and the colour, normal and texture variants; a dimension of
    // a billion makes it read a billion coordinates a vertex, and its colour
    // scanner reads past the line's numbers when a colour is short (the mesh
    // fuzzer's heap overflow in File_scanner_OFF::scan_color on a COFF
    // file). A solid needs none of them: only the plain keyword is accepted.
    static const std::vector<std::string> kKeywords = {"OFF"};
    std::size_t first = 0;
    if (!tokens.empty() && !tokens[0].empty() && !std::isdigit(static_cast<unsigned char>(tokens[0][0]))) {
      if (std::find(kKeywords.begin(), kKeywords.end(), tokens[0]) == kKeywords.end()) {
        Fail("OFF header keyword '" + tokens[0] +
             "' is not one Tenon reads (only plain OFF: no colours, normals, textures or other dimensions)");
      }
      first = 1;
    }
    // The three counts, vertices, faces and edges. Tenon ignores the edges,
    // but CGAL reads each count into an int and doubles the edges' (an edge
    // count of 1.9e9 overflowed there: UBSan under the mesh fuzzer), and
    // without the third count it would read the first coordinate as it.
    if (tokens.size() < first + 3) Fail("OFF header is missing its vertex, face and edge counts");
    std::uintmax_t counts[3];
    static const char* kCounts[] = {"vertex", "face", "edge"};
    for (int i = 0; i < 3; ++i) {
      const std::string& t = tokens[first + static_cast<std::size_t>(i)];
      if (!WholeNumber(t)) {
        Fail("OFF header has '" + t.substr(0, 40) + "' where its " + kCounts[i] + " count was expected");
      }
      counts[i] = std::stoull(t);
    }
    if (counts[2] >= (std::uintmax_t{1} << 30)) {
      Fail("OFF header declares " + std::to_string(counts[2]) + " edges, more than the format's readers take (2^30)");
    }
    CheckCounts(counts[0], counts[1], "OFF header declares");
    // A face line gives its vertex count first; CGAL's reader reserves that
    // many indices before reading them, so a count larger than the line's
    // indices (or than the mesh's vertices) is refused here. Vertex lines
    // come first, one a line; the header line may have carried more tokens.
    // CGAL reads on from the header's counts without a line break: what
    // follows them on their line is the first vertex, or with no vertices
    // the first face (a face count of 3e15 there made CGAL reserve that
    // many indices: the mesh fuzzer's allocation-size-too-big).
    const std::size_t header_tokens = first + 3;
    std::uintmax_t skip = counts[0];
    std::uintmax_t face = 0;
    auto check_face = [&](const std::vector<std::string>& w) {
      ++face;
      const std::string& k = w[0];
      if (!WholeNumber(k))
        Fail("OFF face " + std::to_string(face) + " does not start with its vertex count");
      const std::uintmax_t n = std::stoull(k);
      if (n + 1 > w.size() || n > counts[0])
        Fail("OFF face " + std::to_string(face) + " claims " + k + " vertices but lists " +
             std::to_string(w.size() - 1) + " indices");
      // CGAL reads each index as a double and casts it to an unsigned
      // integer: a negative or fractional index is undefined behaviour there.
      for (std::size_t i = 1; i <= n; ++i) {
        const std::string& index = w[i];
        if (!WholeNumber(index) || std::stoull(index) >= counts[0]) {
          Fail("OFF face " + std::to_string(face) + " has '" + index.substr(0, 40) + "' where a vertex index below " +
               std::to_string(counts[0]) + " was expected");
        }
      }
    };
    if (tokens.size() > header_tokens) {
      if (skip > 0) {
        --skip;  // a vertex on the header's line
      } else if (counts[1] > 0) {
        check_face(std::vector<std::string>(tokens.begin() + static_cast<std::ptrdiff_t>(header_tokens), tokens.end()));
      }
    }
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
      check_face(w);
    }
  }

  // PLY. CGAL 5.5's reader trusts the file: it casts each property it reads
  // to the type it expects without checking (an integer coordinate crashed
  // it, and a `halfedge` element with a float `source` would too), and it
  // resizes a face's index list to whatever count the body gives. So the
  // header is checked strictly against what CGAL reads safely, and the body
  // is walked once, ascii or binary, to check every list count, before CGAL
  // sees the file:
  //   - elements: `vertex` and `face` only, each once;
  //   - vertex: x, y and z once each, float or double; other scalars allowed
  //     (normals, colours), which CGAL reads and ignores;
  //   - face: one list `vertex_indices` (or `vertex_index`) with an integer
  //     count type and an int or uint index type; other scalars allowed;
  //   - body: every count within the mesh's vertices and the file's data.
  struct PlyProperty {
    std::string name;
    bool list = false;
    std::string count_type;  // lists only
    std::string type;        // the scalar's type, or a list's element type
  };
  struct PlyElement {
    std::string name;
    std::uintmax_t count = 0;
    std::vector<PlyProperty> properties;
  };

  // Bytes of a PLY scalar type, 0 for a name that is none.
  static std::size_t PlyTypeSize(const std::string& t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
  }
  static bool PlyIsFloat(const std::string& t) {
    return t == "float" || t == "float32" || t == "double" || t == "float64";
  }
  static bool PlyIsSigned(const std::string& t) {
    return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
  }

  void PrecheckPly(std::istream& in) const {
    std::string line;
    if (!std::getline(in, line) || Trim(line) != "ply") Fail("does not start with the PLY magic line 'ply'");
    std::string format;
    bool ended = false;
    std::vector<PlyElement> elements;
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
        if (!format.empty()) Fail(where + ": a second format line");
        if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
          Fail(where + ": unknown format");
        }
        format = w[1];
      } else if (w[0] == "element") {
        if (w.size() != 3 || !WholeNumber(w[2])) {
          Fail(where + ": expected 'element NAME COUNT'");
        }
        std::string name = w[1] == "vertices" ? "vertex" : w[1] == "faces" ? "face" : w[1];
        if (name != "vertex" && name != "face") {
          Fail(where + ": element '" + w[1] + "' is not one Tenon reads (only vertex and face)");
        }
        for (const PlyElement& e : elements) {
          if (e.name == name) Fail(where + ": a second " + name + " element");
        }
        elements.push_back({name, std::stoull(w[2]), {}});
      } else if (w[0] == "property") {
        if (elements.empty()) Fail(where + ": a property before any element");
        PlyElement& element = elements.back();
        PlyProperty property;
        if (w.size() == 5 && w[1] == "list" && PlyTypeSize(w[2]) > 0 && PlyTypeSize(w[3]) > 0) {
          property = {w[4], true, w[2], w[3]};
        } else if (w.size() == 3 && PlyTypeSize(w[1]) > 0) {
          property = {w[2], false, "", w[1]};
        } else {
          Fail(where + ": expected 'property TYPE NAME' or 'property list TYPE TYPE NAME' with PLY types");
        }
        for (const PlyProperty& p : element.properties) {
          if (p.name == property.name) Fail(where + ": a second property '" + property.name + "'");
        }
        const bool coordinate = property.name == "x" || property.name == "y" || property.name == "z";
        const bool indices = property.name == "vertex_indices" || property.name == "vertex_index";
        if (element.name == "vertex" && coordinate && (property.list || !PlyIsFloat(property.type))) {
          Fail(where + ": vertex coordinate '" + property.name + "' must be a float or double");
        }
        if (property.list && !(element.name == "face" && indices)) {
          Fail(where + ": list property '" + property.name + "' of element " + element.name +
               " is not one Tenon reads (only the face's vertex_indices)");
        }
        if (property.list && PlyIsFloat(property.count_type)) {
          Fail(where + ": the count type of a list must be an integer type");
        }
        if (property.list && property.type != "int" && property.type != "int32" && property.type != "uint" &&
            property.type != "uint32") {
          Fail(where + ": vertex indices must be int or uint");
        }
        if (element.name == "face" && indices && !property.list) Fail(where + ": " + property.name + " must be a list");
        element.properties.push_back(property);
      } else {
        Fail(where + ": unknown keyword '" + w[0] + "'");
      }
    }
    if (!ended) Fail("PLY header has no end_header line");
    if (format.empty()) Fail("PLY header has no format line");
    const PlyElement* vertex = nullptr;
    const PlyElement* face = nullptr;
    for (const PlyElement& e : elements) (e.name == "vertex" ? vertex : face) = &e;
    auto has = [](const PlyElement* e, const char* name) {
      return e && std::any_of(e->properties.begin(), e->properties.end(),
                              [&](const PlyProperty& p) { return p.name == name; });
    };
    if (!vertex || !has(vertex, "x") || !has(vertex, "y") || !has(vertex, "z")) {
      Fail("PLY header has no vertex element with x, y and z");
    }
    if (!face || !(has(face, "vertex_indices") || has(face, "vertex_index"))) {
      Fail("PLY header has no face element with a vertex_indices list");
    }
    CheckCounts(vertex->count, face->count, "PLY header declares");
    WalkPlyBody(in, format, elements, vertex->count);
  }

  // Whether an ascii token is one whole number of the PLY type: what CGAL's
  // `stream >> value` reads as that one value and nothing else. CGAL reads
  // the body value by value, not token by token, so a token such as
  // `1-4000000000` is two values to it (an index, then a list count that
  // wraps to four billion) and a token check alone would see one.
  static bool PlyAsciiNumber(const std::string& token, const std::string& type) {
    if (token.empty()) return false;
    if (PlyIsFloat(type)) {
      if (token.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(value)) return false;
      return PlyTypeSize(type) == 8 || std::fabs(value) <= static_cast<double>(std::numeric_limits<float>::max());
    }
    std::size_t digits = 0;
    const bool negative = token[0] == '-';
    if (token[0] == '-' || token[0] == '+') digits = 1;
    if (digits == token.size() || token.find_first_not_of("0123456789", digits) != std::string::npos) return false;
    if (negative && !PlyIsSigned(type)) return false;
    if (token.size() - digits > 19) return false;
    const std::uintmax_t magnitude = std::stoull(token.substr(digits));
    const std::size_t bits = 8 * PlyTypeSize(type);
    if (PlyIsSigned(type)) {
      const std::uintmax_t limit = std::uintmax_t{1} << (bits - 1);
      return negative ? magnitude <= limit : magnitude < limit;
    }
    return bits >= 64 || magnitude <= (std::uintmax_t{1} << bits) - 1;
  }

  // Reads the body as the header declares it and fails on the first value
  // that is not one whole number of its type (ascii), or on the first list
  // whose count is negative, larger than the mesh's vertices, or runs past
  // the data: what CGAL would otherwise allocate without a bound.
  void WalkPlyBody(std::istream& in, const std::string& format, const std::vector<PlyElement>& elements,
                   std::uintmax_t vertices) const {
    const bool ascii = format == "ascii";
    const bool big_endian = format == "binary_big_endian";
    std::string token;
    std::string where;
    auto ascii_value = [&](const std::string& type, const std::string& property) {
      if (!(in >> token)) Fail(where + ": the body ends early (truncated?)");
      if (!PlyAsciiNumber(token, type)) {
        Fail(where + ", property " + property + ": '" + token.substr(0, 40) + (token.size() > 40 ? "..." : "") +
             "' is not one " + type + " value");
      }
    };
    auto binary_integer = [&](const std::string& type, std::intmax_t& value) {
      const std::size_t size = PlyTypeSize(type);
      unsigned char bytes[8] = {};
      if (!in.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(size))) return false;
      std::uintmax_t u = 0;
      for (std::size_t i = 0; i < size; ++i) {
        const std::size_t shift = 8 * (big_endian ? size - 1 - i : i);
        u |= static_cast<std::uintmax_t>(bytes[i]) << shift;
      }
      if (PlyIsSigned(type) && size < 8 && (u >> (8 * size - 1)) != 0) u |= ~std::uintmax_t{0} << (8 * size);
      value = static_cast<std::intmax_t>(u);
      return true;
    };
    auto skip = [&](const std::string& type, const std::string& property, std::uintmax_t n) {
      if (ascii) {
        for (std::uintmax_t i = 0; i < n; ++i) ascii_value(type, property);
        return true;
      }
      in.ignore(static_cast<std::streamsize>(n * PlyTypeSize(type)));
      return static_cast<std::uintmax_t>(in.gcount()) == n * PlyTypeSize(type);
    };
    for (const PlyElement& element : elements) {
      for (std::uintmax_t item = 0; item < element.count; ++item) {
        where = "PLY " + element.name + " " + std::to_string(item);
        for (const PlyProperty& property : element.properties) {
          if (!property.list) {
            if (!skip(property.type, property.name, 1)) Fail(where + ": the body ends early (truncated?)");
            continue;
          }
          std::intmax_t count = 0;
          if (ascii) {
            ascii_value(property.count_type, property.name + " (its count)");
            count = std::stoll(token);
          } else if (!binary_integer(property.count_type, count)) {
            Fail(where + ": expected the count of its " + property.name + " list");
          }
          if (count < 0 || static_cast<std::uintmax_t>(count) > vertices) {
            Fail(where + " claims " + std::to_string(count) + " vertices of the mesh's " + std::to_string(vertices));
          }
          if (!skip(property.type, property.name, static_cast<std::uintmax_t>(count))) {
            Fail(where + ": the body ends early (truncated?)");
          }
        }
      }
    }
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

}  // namespace tenon::geometry::detail
