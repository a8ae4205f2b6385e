// `tenon export`: the solids of the subassembly after N steps of the plan,
// at their poses, for CAD tools (docs/cli.md): binary glTF 2.0 (.glb, one
// mesh and node a part, named), ASCII STL (.stl, one solid a part) or OFF
// (.off, every part in one mesh). Coordinates are the workspace's, in its
// unit; glTF's root node turns the workspace's z-up into glTF's y-up.
//
// glTF 2.0: https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html
// (GLB container: section 4.4; accessors: 3.6). STL: the ASCII form of
// 3D Systems' format. OFF: the Geomview object file format.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "scene.hpp"
#include "tenon/core/text.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::cli {

namespace {

/// One part's triangles in the workspace frame.
struct Placed {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

std::string Number(double v) {
  if (v == 0) v = 0;  // no -0
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

std::string Stl(const std::vector<Placed>& parts) {
  std::ostringstream os;
  for (const Placed& p : parts) {
    os << "solid " << p.name << "\n";
    for (const auto& t : p.triangles) {
      const Eigen::Vector3d& a = p.vertices[static_cast<std::size_t>(t[0])];
      const Eigen::Vector3d& b = p.vertices[static_cast<std::size_t>(t[1])];
      const Eigen::Vector3d& c = p.vertices[static_cast<std::size_t>(t[2])];
      Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.norm() > 0) n.normalize();
      os << "  facet normal " << Number(n.x()) << " " << Number(n.y()) << " " << Number(n.z()) << "\n    outer loop\n";
      for (const Eigen::Vector3d* v : {&a, &b, &c})
        os << "      vertex " << Number(v->x()) << " " << Number(v->y()) << " " << Number(v->z()) << "\n";
      os << "    endloop\n  endfacet\n";
    }
    os << "endsolid " << p.name << "\n";
  }
  return os.str();
}

std::string Off(const std::vector<Placed>& parts) {
  std::size_t nv = 0, nf = 0;
  for (const Placed& p : parts) {
    nv += p.vertices.size();
    nf += p.triangles.size();
  }
  std::ostringstream os;
  os << "OFF\n" << nv << " " << nf << " 0\n";
  for (const Placed& p : parts)
    for (const Eigen::Vector3d& v : p.vertices) os << Number(v.x()) << " " << Number(v.y()) << " " << Number(v.z()) << "\n";
  std::size_t base = 0;
  for (const Placed& p : parts) {
    for (const auto& t : p.triangles) os << "3 " << base + static_cast<std::size_t>(t[0]) << " " << base + static_cast<std::size_t>(t[1]) << " " << base + static_cast<std::size_t>(t[2]) << "\n";
    base += p.vertices.size();
  }
  return os.str();
}

template <typename T>
void Append(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // glTF is little-endian, as is x86-64 and arm64
  bytes.append(raw, sizeof(T));
}

std::string Glb(const std::vector<Placed>& parts) {
  using Json = nlohmann::ordered_json;
  std::string bin;
  Json meshes = Json::array(), nodes = Json::array(), accessors = Json::array(), views = Json::array();
  Json children = Json::array();
  for (const Placed& p : parts) {
    // Positions as float32, then indices as uint32, each view 4-aligned.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(0), hi = lo;
    if (!p.vertices.empty()) lo = hi = p.vertices.front();
    const std::size_t positions_at = bin.size();
    for (const Eigen::Vector3d& v : p.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
      for (int i = 0; i < 3; ++i) Append(bin, static_cast<float>(v[i]));
    }
    const std::size_t indices_at = bin.size();
    for (const auto& t : p.triangles)
      for (int i : t) Append(bin, static_cast<std::uint32_t>(i));
    const int view = static_cast<int>(views.size());
    views.push_back({{"buffer", 0}, {"byteOffset", positions_at}, {"byteLength", indices_at - positions_at}, {"target", 34962}});
    views.push_back({{"buffer", 0}, {"byteOffset", indices_at}, {"byteLength", bin.size() - indices_at}, {"target", 34963}});
    const int accessor = static_cast<int>(accessors.size());
    // min and max in float, as the accessor's data are.
    Json mn = Json::array(), mx = Json::array();
    for (int i = 0; i < 3; ++i) {
      mn.push_back(static_cast<double>(static_cast<float>(lo[i])));
      mx.push_back(static_cast<double>(static_cast<float>(hi[i])));
    }
    accessors.push_back({{"bufferView", view}, {"componentType", 5126}, {"count", p.vertices.size()}, {"type", "VEC3"},
                         {"min", mn}, {"max", mx}});
    accessors.push_back({{"bufferView", view + 1}, {"componentType", 5125}, {"count", 3 * p.triangles.size()}, {"type", "SCALAR"}});
    meshes.push_back({{"name", p.name},
                      {"primitives", Json::array({{{"attributes", {{"POSITION", accessor}}}, {"indices", accessor + 1}, {"mode", 4}}})}});
    children.push_back(static_cast<int>(nodes.size()) + 1);
    nodes.push_back({{"name", p.name}, {"mesh", static_cast<int>(meshes.size()) - 1}});
  }
  // The root: z-up to y-up, a -90 degree turn about x.
  nodes.insert(nodes.begin(), Json{{"name", "workspace"}, {"rotation", {-0.70710678118654752, 0.0, 0.0, 0.70710678118654752}},
                                  {"children", children}});
  Json gltf = {{"asset", {{"version", "2.0"}, {"generator", "tenon export"}}},
               {"scene", 0},
               {"scenes", Json::array({{{"nodes", Json::array({0})}}})},
               {"nodes", nodes},
               {"meshes", meshes},
               {"accessors", accessors},
               {"bufferViews", views},
               {"buffers", Json::array({{{"byteLength", bin.size()}}})}};
  if (parts.empty()) {
    gltf.erase("meshes");
    gltf.erase("accessors");
    gltf.erase("bufferViews");
    gltf.erase("buffers");
  }
  std::string json = gltf.dump();
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out;
  const std::uint32_t total = static_cast<std::uint32_t>(12 + 8 + json.size() + (parts.empty() ? 0 : 8 + bin.size()));
  Append(out, std::uint32_t{0x46546C67});  // "glTF"
  Append(out, std::uint32_t{2});
  Append(out, total);
  Append(out, static_cast<std::uint32_t>(json.size()));
  Append(out, std::uint32_t{0x4E4F534A});  // "JSON"
  out += json;
  if (!parts.empty()) {
    Append(out, static_cast<std::uint32_t>(bin.size()));
    Append(out, std::uint32_t{0x004E4942});  // "BIN\0"
    out += bin;
  }
  return out;
}

}  // namespace

int Export(const Options& options) {
  const std::string& out_path = options.output;
  const auto dot = out_path.rfind('.');
  std::string format = dot == std::string::npos ? "" : Lower(out_path.substr(dot + 1));
  if (format != "glb" && format != "stl" && format != "off")
    throw InvalidInput(SourceLocation{}, "-o " + out_path + ": unknown export format `" + format +
                                             "` (expected a name ending in .glb, .stl or .off)");
  const Workspace ws = LoadInput(options);
  if (options.after > static_cast<int>(ws.tasks.size()))
    throw InvalidInput(SourceLocation{}, "--after " + std::to_string(options.after) + ": the workspace has only " +
                                             std::to_string(ws.tasks.size()) + " tasks");
  const assembly::GeometricModel model(ws);
  const PlanScene scene = BuildScene(ws, model, options);
  if (scene.plan.status != planner::PlanStatus::kPlanned && options.after > 0) {
    std::cerr << planner::ToString(scene.plan.status) << ": " << scene.plan.explanation << "\n";
    return ExitStatus(scene.plan.status);
  }
  const assembly::AssemblyState& state = scene.states[static_cast<std::size_t>(options.after)];
  // The subassembly the first N steps built: what is now one rigid group
  // with the receiver of step N; after 0 steps, every part on the bench.
  int group = -1;
  if (options.after > 0) {
    const int t = scene.plan.sequence[static_cast<std::size_t>(options.after - 1)];
    const int receiver = scene.plan.goals[static_cast<std::size_t>(t)].mating.front().second.object;
    group = state.group[static_cast<std::size_t>(receiver)];
  }
  std::vector<Placed> parts;
  for (std::size_t o = 0; o < ws.objects.size(); ++o) {
    if (group >= 0 && state.group[o] != group) continue;
    Placed p{ws.objects[o].name, {}, {}};
    for (const geometry::TriangleMesh& mesh : scene.solids[o]) {
      const int base = static_cast<int>(p.vertices.size());
      for (const Eigen::Vector3d& v : mesh.vertices) p.vertices.push_back(state.world_T_object[o] * v);
      for (const auto& t : mesh.triangles) p.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    }
    parts.push_back(std::move(p));
  }
  const std::string bytes = format == "glb" ? Glb(parts) : format == "stl" ? Stl(parts) : Off(parts);
  WriteFileAtomically(out_path, bytes);
  Diagnose(options, "wrote " + out_path + ": " + std::to_string(parts.size()) + " parts");
  return 0;
}

}  // namespace tenon::cli
