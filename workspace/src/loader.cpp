#include "tenon/core/text.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/operation.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "tenon/workspace/task_language.hpp"

namespace tenon {

namespace {

namespace fs = std::filesystem;

/// Raised inside the reader when going on would be pointless (the document
/// is too large, or cannot be parsed at all); the diagnostics collected so far
/// are reported.
struct Abort {};

bool IsName(std::string_view s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string Echo(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 60)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  if (s.size() > 60) out += "...";
  return out;
}

/// The dimension keys each feature type requires (the feature-type table).
std::vector<std::string> DimensionKeys(FeatureType type) {
  const FeatureTypeTraits& t = Traits(type);
  std::vector<std::string> keys;
  for (int i = 0; i < t.dimension_count; ++i) keys.emplace_back(ToString(t.dimensions[static_cast<std::size_t>(i)]));
  return keys;
}

std::string JoinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

/// A value looked up through an object, its class and the class's ancestors:
/// the first layer that has the key wins.
struct Layers {
  std::vector<YAML::Node> maps;
  YAML::Node Get(const std::string& key) const {
    for (const YAML::Node& m : maps)
      if (m.IsMap() && m[key]) return m[key];
    return YAML::Node(YAML::NodeType::Undefined);
  }
};

class Reader {
 public:
  Reader(std::string file, std::string base_dir, const LoadLimits& limits)
      : file_(std::move(file)), base_dir_(std::move(base_dir)), limits_(limits) {}

  Workspace Read(std::string_view text);

 private:
  SourceLocation Loc(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null()) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }
  SourceLocation Loc(int line, int column) const { return {file_, line, column}; }
  void Error(const SourceLocation& where, std::string message) {
    diagnostics_.push_back({where, std::move(message)});
    if (diagnostics_.size() >= 200) {
      diagnostics_.push_back({{file_, 0, 0}, "too many errors; stopping"});
      throw Abort{};
    }
  }
  void Error(const YAML::Node& n, std::string message) { Error(Loc(n), std::move(message)); }

  void CheckBytes(std::string_view text);
  void CheckSize(const YAML::Node& n, int depth);

  // Typed readers: each reports a located error and returns nothing on bad input.
  std::optional<double> Number(const YAML::Node& n, const std::string& what);
  std::optional<double> Positive(const YAML::Node& n, const std::string& what);
  std::optional<bool> Bool(const YAML::Node& n, const std::string& what);
  std::optional<std::string> String(const YAML::Node& n, const std::string& what);
  std::optional<std::string> Name(const YAML::Node& n, const std::string& what);
  std::optional<Eigen::Vector3d> Vector(const YAML::Node& n, const std::string& what,
                                        bool allow_axis_word);
  std::vector<std::string> NameList(const YAML::Node& n, const std::string& what);

  /// Reports duplicate and unknown keys of a map; false if `n` is no map.
  bool CheckMap(const YAML::Node& n, const std::string& what,
                const std::set<std::string>& allowed);

  void ReadTolerances(const YAML::Node& n, Tolerances& t);
  void ReadClasses(const YAML::Node& n);
  std::optional<Layers> ClassLayers(const std::string& class_name, const YAML::Node& where);
  void ReadObject(const std::string& name, const YAML::Node& key, const YAML::Node& n,
                  Object& object);
  void ReadPose(const YAML::Node& n, const std::string& what, kinematics::Pose& pose);
  std::optional<Feature> ReadFeature(const std::string& object, const std::string& name,
                                     const YAML::Node& key, const Layers& layers);
  void FlattenDetails(const YAML::Node& n, const std::string& prefix,
                      std::map<std::string, std::string>& out);
  void CompleteGraph(Object& object);
  // The keys of docs/workspace-format.md.
  void ReadObjectExtras(const Layers& layers, const std::string& what, Object& object);
  bool ReadFeatureExtras(const Layers& layers, const std::string& what, Feature& f);
  void ReadRobot(const YAML::Node& n, Robot& robot);
  std::optional<Range> ReadRange(const YAML::Node& n, const std::string& what, bool positive);
  void DeriveSize(Object& object);
  void ReadTasks(const YAML::Node& n, Workspace& ws);
  void ReadOrder(const YAML::Node& n, Workspace& ws);
  void ReadRelations(const YAML::Node& n, Workspace& ws);
  std::optional<EntityRef> ReadEntityRef(const YAML::Node& n, const Workspace& ws, bool& named,
                                         const std::string& what);

  std::string file_;
  std::string base_dir_;
  LoadLimits limits_;
  std::vector<Diagnostic> diagnostics_;
  std::size_t nodes_seen_ = 0;
  std::map<std::string, YAML::Node> classes_;
  std::map<std::string, YAML::Node> class_keys_;
};

void Reader::CheckBytes(std::string_view text) {
  // Binary garbage and invalid UTF-8 are reported at their place before the
  // YAML parser sees them.
  int line = 1, column = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t len = 1;
    bool ok = true;
    if (c == 0) {
      ok = false;
    } else if (c < 0x80) {
      ok = (c >= 0x20 && c != 0x7f) || c == '\n' || c == '\r' || c == '\t';
    } else if ((c & 0xE0) == 0xC0) {
      len = 2;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
    } else {
      ok = false;
    }
    if (ok && len > 1) {
      if (i + len > text.size()) ok = false;
      for (std::size_t k = 1; ok && k < len; ++k)
        ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    }
    if (!ok) {
      Error(Loc(line, column), "the file is not UTF-8 text (byte 0x" +
                                   std::string(1, "0123456789abcdef"[c >> 4]) +
                                   std::string(1, "0123456789abcdef"[c & 15]) + ")");
      throw Abort{};
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
}

void Reader::CheckSize(const YAML::Node& n, int depth) {
  // Aliases are counted every time they are reached, so an alias bomb is
  // stopped here, before any other walk over the document.
  if (++nodes_seen_ > limits_.max_nodes) {
    Error(n, "the document expands to more than " + std::to_string(limits_.max_nodes) +
                 " nodes (aliases counted each time they are used)");
    throw Abort{};
  }
  if (depth > limits_.max_depth) {
    Error(n, "nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
    throw Abort{};
  }
  if (n.IsSequence() || n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (n.IsMap()) {
        CheckSize(it->first, depth + 1);
        CheckSize(it->second, depth + 1);
      } else {
        CheckSize(*it, depth + 1);
      }
    }
  }
}

std::optional<double> Reader::Number(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    Error(n, what + ": expected a number, found " + (n.IsSequence() ? "a list" : n.IsMap() ? "a map" : "nothing"));
    return std::nullopt;
  }
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") {
    Error(n, what + ": expected a number, found the quoted string \"" + Echo(s) + "\"");
    return std::nullopt;
  }
  const std::string lower = Lower(s);
  if (lower == ".nan" || lower == "nan" || lower == ".inf" || lower == "+.inf" ||
      lower == "-.inf" || lower == "inf" || lower == "-inf" || lower == "infinity") {
    Error(n, what + ": must be a finite number, found " + Echo(s));
    return std::nullopt;
  }
  double value = 0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (begin == end || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    Error(n, what + ": expected a number, found \"" + Echo(s) + "\"");
    return std::nullopt;
  }
  if (ec == std::errc::result_out_of_range || !std::isfinite(value)) {
    Error(n, what + ": must be a finite number, found " + Echo(s));
    return std::nullopt;
  }
  return value;
}

std::optional<double> Reader::Positive(const YAML::Node& n, const std::string& what) {
  auto v = Number(n, what);
  if (v && *v <= 0) {
    Error(n, what + ": must be greater than 0, found " + Echo(n.Scalar()));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> Reader::Bool(const YAML::Node& n, const std::string& what) {
  if (n.IsScalar() && n.Tag() != "!") {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  Error(n, what + ": expected true or false" +
               (n.IsScalar() ? ", found \"" + Echo(n.Scalar()) + "\"" : std::string()));
  return std::nullopt;
}

std::optional<std::string> Reader::String(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    Error(n, what + ": expected a string");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::string> Reader::Name(const YAML::Node& n, const std::string& what) {
  auto s = String(n, what);
  if (s && !IsName(*s)) {
    Error(n, what + ": \"" + Echo(*s) + "\" is not a name (a letter, then letters, digits, _ or -)");
    return std::nullopt;
  }
  return s;
}

std::optional<Eigen::Vector3d> Reader::Vector(const YAML::Node& n, const std::string& what,
                                              bool allow_axis_word) {
  if (allow_axis_word && n.IsScalar()) {
    static const std::map<std::string, Eigen::Vector3d> kWords = {
        {"l-axis", Eigen::Vector3d::UnitX()},      {"w-axis", Eigen::Vector3d::UnitY()},
        {"h-axis", Eigen::Vector3d::UnitZ()},      {"neg-l-axis", -Eigen::Vector3d::UnitX()},
        {"neg-w-axis", -Eigen::Vector3d::UnitY()}, {"neg-h-axis", -Eigen::Vector3d::UnitZ()},
    };
    auto it = kWords.find(Lower(n.Scalar()));
    if (it != kWords.end()) return it->second;
    Error(n, what + ": expected [x, y, z] or an axis word (l-axis, w-axis, h-axis, neg-l-axis, "
                    "neg-w-axis, neg-h-axis), found \"" + Echo(n.Scalar()) + "\"");
    return std::nullopt;
  }
  if (!n.IsSequence() || n.size() != 3) {
    Error(n, what + ": expected a list of 3 numbers" +
                 (n.IsSequence() ? ", found " + std::to_string(n.size()) : std::string()));
    return std::nullopt;
  }
  Eigen::Vector3d v;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    auto x = Number(n[i], what + "[" + std::to_string(i) + "]");
    if (x) v[static_cast<Eigen::Index>(i)] = *x; else ok = false;
  }
  if (!ok) return std::nullopt;
  return v;
}

std::vector<std::string> Reader::NameList(const YAML::Node& n, const std::string& what) {
  std::vector<std::string> out;
  if (n.IsScalar()) {
    if (auto s = Name(n, what)) out.push_back(*s);
    return out;
  }
  if (!n.IsSequence()) {
    Error(n, what + ": expected a list of names");
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i)
    if (auto s = Name(n[i], what + "[" + std::to_string(i) + "]")) out.push_back(*s);
  return out;
}

bool Reader::CheckMap(const YAML::Node& n, const std::string& what,
                      const std::set<std::string>& allowed) {
  if (!n.IsMap()) {
    Error(n, what + ": expected a map");
    return false;
  }
  std::map<std::string, int> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      Error(key, what + ": keys must be plain strings");
      continue;
    }
    const std::string k = key.Scalar();
    if (seen.count(k)) {
      Error(key, what + ": duplicate key `" + Echo(k) + "` (first given on line " +
                     std::to_string(seen[k]) + ")");
      continue;
    }
    seen[k] = key.Mark().line + 1;
    if (!allowed.empty() && !allowed.count(k) && k.rfind("x-", 0) != 0) {
      std::vector<std::string> words(allowed.begin(), allowed.end());
      Error(key, what + ": unknown key `" + Echo(k) + "` (expected one of: " + JoinWords(words) + ")");
    }
  }
  return true;
}

void Reader::ReadTolerances(const YAML::Node& n, Tolerances& t) {
  if (!CheckMap(n, "tolerances", {"nearly_equal", "close_fit"})) return;
  for (auto [key, slot] : {std::pair{"nearly_equal", &t.nearly_equal}, std::pair{"close_fit", &t.close_fit}}) {
    if (!n[key]) continue;
    auto v = Number(n[key], std::string("tolerances.") + key);
    if (!v) continue;
    if (*v < 0 || *v >= 1)
      Error(n[key], std::string("tolerances.") + key + ": must lie in [0, 1), found " + Echo(n[key].Scalar()));
    else
      *slot = *v;
  }
}

const std::set<std::string> kObjectKeys = {"shape", "size", "volume", "area", "pose",
                                           "fixed", "mesh", "features", "class", "mass", "friction"};

void Reader::ReadClasses(const YAML::Node& n) {
  if (!CheckMap(n, "classes", {})) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    auto name = Name(it->first, "class name");
    if (!name || classes_.count(*name)) continue;
    if (!CheckMap(it->second, "class " + *name, kObjectKeys)) continue;
    classes_[*name] = it->second;
    class_keys_[*name] = it->first;
  }
}

std::optional<Layers> Reader::ClassLayers(const std::string& class_name, const YAML::Node& where) {
  Layers layers;
  std::vector<std::string> chain;
  std::string current = class_name;
  YAML::Node at = where;
  while (!current.empty()) {
    if (std::find(chain.begin(), chain.end(), current) != chain.end()) {
      chain.push_back(current);
      std::string cycle;
      for (const auto& c : chain) cycle += (cycle.empty() ? "" : " -> ") + c;
      Error(at, "class inheritance forms a cycle: " + cycle);
      return std::nullopt;
    }
    auto it = classes_.find(current);
    if (it == classes_.end()) {
      Error(at, "unknown class `" + Echo(current) + "`");
      return std::nullopt;
    }
    chain.push_back(current);
    layers.maps.push_back(it->second);
    const YAML::Node parent = it->second["class"];
    if (!parent) break;
    auto pname = Name(parent, "class " + current + ": class");
    if (!pname) return std::nullopt;
    at = parent;
    current = *pname;
  }
  return layers;
}

void Reader::ReadPose(const YAML::Node& n, const std::string& what, kinematics::Pose& pose) {
  if (!CheckMap(n, what, {"position", "rotation", "matrix"})) return;
  if (n["matrix"] && (n["position"] || n["rotation"])) {
    Error(n, what + ": give either `matrix` or `position`/`rotation`, not both");
    return;
  }
  if (n["matrix"]) {
    const YAML::Node m = n["matrix"];
    if (!m.IsSequence() || m.size() != 4) {
      Error(m, what + ".matrix: expected 4 rows of 4 numbers");
      return;
    }
    Eigen::Matrix4d mat;
    bool ok = true;
    for (std::size_t r = 0; r < 4; ++r) {
      if (!m[r].IsSequence() || m[r].size() != 4) {
        Error(m[r], what + ".matrix row " + std::to_string(r + 1) + ": expected 4 numbers");
        ok = false;
        continue;
      }
      for (std::size_t c = 0; c < 4; ++c) {
        auto v = Number(m[r][c], what + ".matrix[" + std::to_string(r) + "][" + std::to_string(c) + "]");
        if (v) mat(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = *v; else ok = false;
      }
    }
    if (!ok) return;
    // Typed-in matrices carry rounding (0.7071...), so the rotation block is
    // accepted within 1e-4 and then made exactly orthonormal.
    if (!kinematics::IsRigid(mat, 1e-4)) {
      Error(m, what + ".matrix: not a rigid transform (the rotation block must be orthonormal "
                      "with determinant +1 and the last row 0 0 0 1)");
      return;
    }
    const Eigen::Quaterniond q(Eigen::Matrix3d(mat.topLeftCorner<3, 3>()));
    pose = kinematics::PoseFromPositionQuaternion(mat.topRightCorner<3, 1>(),
                                                  Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
    return;
  }
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d wxyz(1, 0, 0, 0);
  if (n["position"]) {
    auto p = Vector(n["position"], what + ".position", false);
    if (!p) return;
    position = *p;
  }
  if (n["rotation"]) {
    const YAML::Node r = n["rotation"];
    if (!r.IsSequence() || r.size() != 4) {
      Error(r, what + ".rotation: expected a unit quaternion [w, x, y, z]");
      return;
    }
    for (std::size_t i = 0; i < 4; ++i) {
      auto v = Number(r[i], what + ".rotation[" + std::to_string(i) + "]");
      if (!v) return;
      wxyz[static_cast<Eigen::Index>(i)] = *v;
    }
    const double norm = wxyz.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      std::ostringstream os;
      os << what << ".rotation: not a unit quaternion (its norm is " << norm << ")";
      Error(r, os.str());
      return;
    }
  }
  pose = kinematics::PoseFromPositionQuaternion(position, wxyz);
}

void Reader::FlattenDetails(const YAML::Node& n, const std::string& prefix,
                            std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
      FlattenDetails(it->second, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      FlattenDetails(n[i], prefix + "." + std::to_string(i), out);
  } else if (n.IsScalar()) {
    out[prefix.empty() ? "value" : prefix] = n.Scalar();
  }
}

std::optional<Feature> Reader::ReadFeature(const std::string& object, const std::string& name,
                                           const YAML::Node& key, const Layers& layers) {
  const std::string what = "feature " + object + "." + name;
  Feature f;
  f.name = name;
  f.location = Loc(key);
  const YAML::Node type_node = layers.Get("type");
  if (!type_node) {
    Error(key, what + ": missing `type`");
    return std::nullopt;
  }
  auto type_text = String(type_node, what + ".type");
  if (!type_text) return std::nullopt;
  auto type = ParseFeatureType(Lower(*type_text));
  if (!type) {
    std::vector<std::string> names;
    for (const FeatureTypeTraits& t : AllFeatureTypes()) names.emplace_back(t.name);
    Error(type_node, what + ": unknown feature type `" + Echo(*type_text) + "` (expected one of: " +
                         JoinWords(names) + ")");
    return std::nullopt;
  }
  f.type = *type;
  const std::vector<std::string> dims = DimensionKeys(f.type);
  std::set<std::string> allowed = {"type", "center", "normal", "adjacent", "overlapping",
                                   "inclusive", "encompassing", "hidden", "details",
                                   "chamfer", "grasp"};
  allowed.insert(dims.begin(), dims.end());
  bool ok = true;
  for (const YAML::Node& layer : layers.maps) {
    if (!layer.IsMap()) continue;
    for (auto it = layer.begin(); it != layer.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string k = it->first.Scalar();
      if (allowed.count(k) || k.rfind("x-", 0) == 0) continue;
      bool a_dimension = false;
      for (Dimension d : {Dimension::kInternal, Dimension::kDiameter, Dimension::kLength, Dimension::kWidth,
                          Dimension::kDepth, Dimension::kHeight, Dimension::kPitch})
        a_dimension |= k == ToString(d);
      if (a_dimension)
        Error(it->first, what + ": `" + k + "` is not a dimension of a " +
                             std::string(ToString(f.type)) + " (its dimensions are " + JoinWords(dims) + ")");
      else
        Error(it->first, what + ": unknown key `" + Echo(k) + "`");
      ok = false;
    }
  }
  for (const std::string& d : dims) {
    const YAML::Node v = layers.Get(d);
    if (!v) {
      Error(key, what + ": a " + std::string(ToString(f.type)) + " needs `" + d + "`");
      ok = false;
      continue;
    }
    if (d == "internal") {
      if (auto b = Bool(v, what + ".internal")) f.internal = *b; else ok = false;
      continue;
    }
    auto x = Positive(v, what + "." + d);
    if (!x) {
      ok = false;
      continue;
    }
    if (d == "diameter") f.diameter = *x;
    else if (d == "depth") f.depth = *x;
    else if (d == "length") f.length = *x;
    else if (d == "width") f.width = *x;
    else if (d == "height") f.height = *x;
    else if (d == "pitch") f.pitch = *x;
  }
  if (const YAML::Node c = layers.Get("center")) {
    if (auto v = Vector(c, what + ".center", false)) f.center = *v; else ok = false;
  }
  if (const YAML::Node nn = layers.Get("normal")) {
    if (auto v = Vector(nn, what + ".normal", true)) {
      if (v->norm() < 1e-9) {
        Error(nn, what + ".normal: the normal axis must not be zero");
        ok = false;
      } else {
        f.normal = v->normalized();
      }
    } else {
      ok = false;
    }
  }
  if (const YAML::Node v = layers.Get("adjacent")) f.adjacent = NameList(v, what + ".adjacent");
  if (const YAML::Node v = layers.Get("overlapping")) f.overlapping = NameList(v, what + ".overlapping");
  if (const YAML::Node v = layers.Get("inclusive")) f.inclusive = NameList(v, what + ".inclusive");
  if (const YAML::Node v = layers.Get("encompassing")) {
    if (auto s = Name(v, what + ".encompassing")) f.encompassing = *s;
  }
  if (const YAML::Node v = layers.Get("hidden")) {
    if (auto b = Bool(v, what + ".hidden")) f.hidden = *b;
  }
  if (const YAML::Node v = layers.Get("details")) FlattenDetails(v, "", f.details);
  if (!ReadFeatureExtras(layers, what, f)) ok = false;
  if (!ok) return std::nullopt;
  return f;
}

void Reader::CompleteGraph(Object& object) {
  // The loader completes symmetric relations (adjacent, overlapping) and the
  // inverse pair inclusive/encompassing, and rejects what cannot hold.
  auto index = [&](const std::string& n) { return object.FeatureIndex(n); };
  auto add_unique = [](std::vector<std::string>& list, const std::string& n) {
    if (std::find(list.begin(), list.end(), n) == list.end()) list.push_back(n);
  };
  const std::size_t count = object.features.size();
  std::vector<std::vector<std::string>> adjacent(count), overlapping(count), inclusive(count);
  std::vector<std::string> encompassing(count);
  std::vector<SourceLocation> encompassing_from(count);
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {
    const Feature& f = object.features[i];
    const std::string what = "feature " + object.name + "." + f.name;
    auto check = [&](const std::string& other, const char* relation) {
      if (other == f.name) {
        Error(f.location, what + ": a feature cannot be " + std::string(relation) + " to itself");
        return -1;
      }
      const int j = index(other);
      if (j < 0)
        Error(f.location, what + ": `" + std::string(relation) + "` names `" + other +
                              "`, which is no feature of " + object.name);
      return j;
    };
    for (const auto& o : f.adjacent)
      if (int j = check(o, "adjacent"); j >= 0) {
        add_unique(adjacent[i], o);
        add_unique(adjacent[static_cast<std::size_t>(j)], f.name);
      } else ok = false;
    for (const auto& o : f.overlapping)
      if (int j = check(o, "overlapping"); j >= 0) {
        add_unique(overlapping[i], o);
        add_unique(overlapping[static_cast<std::size_t>(j)], f.name);
      } else ok = false;
    auto set_encompassing = [&](std::size_t inner, const std::string& outer, const SourceLocation& from) {
      if (!encompassing[inner].empty() && encompassing[inner] != outer) {
        Error(from, "feature " + object.name + "." + object.features[inner].name +
                        " cannot lie inside both " + encompassing[inner] + " and " + outer);
        ok = false;
        return;
      }
      encompassing[inner] = outer;
      encompassing_from[inner] = from;
    };
    for (const auto& o : f.inclusive)
      if (int j = check(o, "inclusive"); j >= 0) {
        add_unique(inclusive[i], o);
        set_encompassing(static_cast<std::size_t>(j), f.name, f.location);
      } else ok = false;
    if (!f.encompassing.empty()) {
      if (int j = check(f.encompassing, "encompassing"); j >= 0) {
        set_encompassing(i, f.encompassing, f.location);
        add_unique(inclusive[static_cast<std::size_t>(j)], f.name);
      } else ok = false;
    }
  }
  if (!ok) return;
  // Containment must not loop: a feature cannot lie inside itself.
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t steps = 0;
    std::string at = encompassing[i];
    while (!at.empty() && steps <= count) {
      if (at == object.features[i].name) {
        Error(encompassing_from[i], "feature " + object.name + "." + object.features[i].name +
                                        " lies inside itself through `inclusive`/`encompassing`");
        return;
      }
      at = encompassing[static_cast<std::size_t>(index(at))];
      ++steps;
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    object.features[i].adjacent = adjacent[i];
    object.features[i].overlapping = overlapping[i];
    object.features[i].inclusive = inclusive[i];
    object.features[i].encompassing = encompassing[i];
  }
}

void Reader::DeriveSize(Object& object) {
  // Without a `size`, the part's box is the box of its features: each feature
  // is a disc (or rectangle) at its centre across its normal, swept along the
  // normal by its depth or height. A disc of radius r with unit normal n
  // extends r * sqrt(1 - n_i^2) along axis i.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Feature& f : object.features) {
    const double radius = f.ProfileSize() / 2;
    double run = 0;
    if (f.type == FeatureType::kCylindricalHole || f.type == FeatureType::kRectangularHole ||
        f.type == FeatureType::kSemiCylindricalDepression)
      run = -f.depth;
    else if (f.type == FeatureType::kCylindricalShaft)
      run = -f.height;
    else if (f.type == FeatureType::kThread)
      run = -f.width;
    for (double t : {0.0, run}) {
      const Eigen::Vector3d c = f.center + t * f.normal;
      for (int i = 0; i < 3; ++i) {
        const double e = radius * std::sqrt(std::max(0.0, 1 - f.normal[i] * f.normal[i]));
        lo[i] = std::min(lo[i], c[i] - e);
        hi[i] = std::max(hi[i], c[i] + e);
      }
    }
  }
  Eigen::Vector3d extent = hi - lo;
  if (object.features.empty() || !extent.allFinite() || extent.minCoeff() <= 0) {
    Error(object.location, "object " + object.name +
                               ": `size` is missing and cannot be derived from its features "
                               "(they span no volume); give `size` or `mesh`");
    return;
  }
  std::sort(extent.data(), extent.data() + 3, std::greater<>());
  object.size = extent;
  object.size_derived = true;
}

void Reader::ReadObject(const std::string& name, const YAML::Node& key, const YAML::Node& n,
                        Object& object) {
  const std::string what = "object " + name;
  object.name = name;
  object.location = Loc(key);
  if (!CheckMap(n, what, kObjectKeys)) return;
  Layers layers;
  layers.maps.push_back(n);
  if (n["class"]) {
    auto cname = Name(n["class"], what + ".class");
    if (!cname) return;
    auto cl = ClassLayers(*cname, n["class"]);
    if (!cl) return;
    object.class_name = *cname;
    layers.maps.insert(layers.maps.end(), cl->maps.begin(), cl->maps.end());
  }
  if (const YAML::Node v = layers.Get("shape")) {
    if (auto s = String(v, what + ".shape")) object.shape = *s;
  }
  bool has_size = false;
  const bool size_given = static_cast<bool>(layers.Get("size"));
  if (const YAML::Node v = layers.Get("size")) {
    if (auto s = Vector(v, what + ".size", false)) {
      if ((*s).minCoeff() <= 0)
        Error(v, what + ".size: every extent must be greater than 0");
      else if ((*s)[0] < (*s)[1] || (*s)[1] < (*s)[2])
        Error(v, what + ".size: list [length, width, height], largest first");
      else
        object.size = *s, has_size = true;
    }
  }
  for (auto [k, slot] : {std::pair{"volume", &object.volume}, std::pair{"area", &object.area}}) {
    if (const YAML::Node v = layers.Get(k)) {
      if (auto x = Positive(v, what + "." + k)) *slot = *x;
    }
  }
  if (const YAML::Node v = layers.Get("pose")) ReadPose(v, what + ".pose", object.world_T_object);
  if (const YAML::Node v = layers.Get("fixed")) {
    if (auto b = Bool(v, what + ".fixed")) object.fixed = *b;
  }
  ReadObjectExtras(layers, what, object);
  if (const YAML::Node v = layers.Get("mesh")) {
    if (auto s = String(v, what + ".mesh")) {
      const fs::path p = fs::path(base_dir_) / *s;
      std::error_code ec;
      if (!fs::is_regular_file(p, ec))
        Error(v, what + ".mesh: no such file: " + Echo(p.string()));
      else
        object.mesh = p.lexically_normal().string();
    }
  }
  // Features: those of the most distant ancestor first, in their file order,
  // then each nearer layer's new ones; a feature's own keys win over the class's.
  std::vector<std::string> names;
  std::map<std::string, Layers> feature_layers;
  std::map<std::string, YAML::Node> feature_keys;
  for (auto layer = layers.maps.rbegin(); layer != layers.maps.rend(); ++layer) {
    const YAML::Node fs_node = (*layer)["features"];
    if (!fs_node) continue;
    if (!CheckMap(fs_node, what + ".features", {})) continue;
    for (auto it = fs_node.begin(); it != fs_node.end(); ++it) {
      auto fname = Name(it->first, what + " feature name");
      if (!fname) continue;
      if (!feature_layers.count(*fname)) names.push_back(*fname);
      feature_layers[*fname].maps.insert(feature_layers[*fname].maps.begin(), it->second);
      feature_keys[*fname] = it->first;
    }
  }
  for (const std::string& fname : names) {
    const Layers& fl = feature_layers[fname];
    bool maps_ok = true;
    for (const YAML::Node& m : fl.maps)
      if (!CheckMap(m, "feature " + name + "." + fname, {})) maps_ok = false;
    if (!maps_ok) continue;
    if (auto f = ReadFeature(name, fname, feature_keys[fname], fl)) object.features.push_back(*f);
  }
  CompleteGraph(object);
  if (!size_given) DeriveSize(object);
  if (!has_size && !object.size_derived) return;
  // Volume and area, when not given, come from the box (a cylinder when the
  // shape says so) less the cavities of its holes: an estimate until the solid
  // model of the part is built.
  const double l = object.size[0], w = object.size[1], h = object.size[2];
  const bool round = IsRoundShape(object.shape);
  if (object.volume <= 0 && l > 0) {
    double v = round ? M_PI / 4 * l * w * h : l * w * h;
    for (const Feature& f : object.features) {
      if (f.type == FeatureType::kCylindricalHole) v -= M_PI / 4 * f.diameter * f.diameter * f.depth;
      if (f.type == FeatureType::kRectangularHole) v -= f.length * f.width * f.depth;
    }
    object.volume = std::max(v, 0.05 * l * w * h);
    object.volume_derived = true;
  }
  if (object.area <= 0 && l > 0) {
    object.area = round ? M_PI * l * h + M_PI / 2 * l * w : 2 * (l * w + l * h + w * h);
    object.area_derived = true;
  }
}

void Reader::ReadObjectExtras(const Layers& layers, const std::string& what, Object& object) {
  if (const YAML::Node v = layers.Get("mass")) {
    if (auto x = Positive(v, what + ".mass")) object.mass = *x;
  }
  if (const YAML::Node v = layers.Get("friction")) {
    if (auto x = Number(v, what + ".friction")) {
      if (*x < 0 || *x > 2)
        Error(v, what + ".friction: must lie in [0, 2], found " + Echo(v.Scalar()));
      else
        object.friction = *x;
    }
  }
}

bool Reader::ReadFeatureExtras(const Layers& layers, const std::string& what, Feature& f) {
  bool ok = true;
  if (const YAML::Node v = layers.Get("chamfer")) {
    if (auto x = Number(v, what + ".chamfer")) {
      if (*x < 0) {
        Error(v, what + ".chamfer: must be 0 or more, found " + Echo(v.Scalar()));
        ok = false;
      } else {
        f.chamfer = *x;
      }
    } else {
      ok = false;
    }
  }
  if (const YAML::Node v = layers.Get("grasp")) {
    if (auto b = Bool(v, what + ".grasp")) f.graspable = *b; else ok = false;
  }
  return ok;
}

std::optional<Range> Reader::ReadRange(const YAML::Node& n, const std::string& what, bool positive) {
  if (!n.IsSequence() || n.size() != 2) {
    Error(n, what + ": expected a list [min, max]");
    return std::nullopt;
  }
  auto lo = positive ? Positive(n[0], what + " min") : Number(n[0], what + " min");
  auto hi = positive ? Positive(n[1], what + " max") : Number(n[1], what + " max");
  if (!lo || !hi) return std::nullopt;
  if (*lo > *hi) {
    Error(n, what + ": the range is empty, min " + Echo(n[0].Scalar()) + " > max " + Echo(n[1].Scalar()));
    return std::nullopt;
  }
  if (!positive && *lo < 0) {
    Error(n, what + ": must be 0 or more, found " + Echo(n[0].Scalar()));
    return std::nullopt;
  }
  return Range{*lo, *hi};
}

void Reader::ReadRobot(const YAML::Node& n, Robot& robot) {
  if (!CheckMap(n, "robot", {"arm", "base", "gripper", "accuracy", "compliance"})) return;
  robot.given = true;
  if (const YAML::Node arm = n["arm"]) {
    if (arm.IsScalar()) {
      if (auto s = String(arm, "robot.arm")) {
        if (*s == "ur5e" || *s == "puma560")
          robot.arm = *s;
        else
          Error(arm, "robot.arm: unknown arm `" + Echo(*s) + "` (expected ur5e, puma560 or {dh: [...]})");
      }
    } else if (CheckMap(arm, "robot.arm", {"dh"}) && arm["dh"]) {
      const YAML::Node rows = arm["dh"];
      if (!rows.IsSequence() || rows.size() == 0) {
        Error(rows, "robot.arm.dh: expected a list of joints");
      } else {
        robot.arm = "dh";
        for (std::size_t i = 0; i < rows.size(); ++i) {
          const std::string w = "robot.arm.dh[" + std::to_string(i) + "]";
          if (!CheckMap(rows[i], w, {"a", "alpha", "d", "offset", "limits"})) continue;
          Robot::DhRow row;
          for (auto [k, slot] : {std::pair{"a", &row.a}, std::pair{"alpha", &row.alpha}, std::pair{"d", &row.d},
                                 std::pair{"offset", &row.offset}})
            if (rows[i][k]) {
              if (auto x = Number(rows[i][k], w + "." + k)) *slot = *x;
            }
          if (rows[i]["limits"]) {
            if (auto r = ReadRange(rows[i]["limits"], w + ".limits", false); r) row.limits = *r;
          }
          robot.dh.push_back(row);
        }
      }
    }
  }
  if (n["base"]) ReadPose(n["base"], "robot.base", robot.world_T_base);
  if (const YAML::Node g = n["gripper"]; g && CheckMap(g, "robot.gripper", {"opening", "finger", "force", "friction"})) {
    robot.gripper.given = true;
    if (g["opening"]) {
      if (auto r = ReadRange(g["opening"], "robot.gripper.opening", false)) robot.gripper.opening = *r;
    }
    if (g["force"]) {
      if (auto r = ReadRange(g["force"], "robot.gripper.force", false)) robot.gripper.force = *r;
    }
    if (g["finger"]) {
      if (auto v = Vector(g["finger"], "robot.gripper.finger", false)) {
        if (v->minCoeff() <= 0)
          Error(g["finger"], "robot.gripper.finger: width, thickness and length must be greater than 0");
        else
          robot.gripper.finger = *v;
      }
    }
    if (g["friction"]) {
      if (auto x = Number(g["friction"], "robot.gripper.friction")) {
        if (*x < 0 || *x > 2)
          Error(g["friction"], "robot.gripper.friction: must lie in [0, 2], found " + Echo(g["friction"].Scalar()));
        else
          robot.gripper.friction = *x;
      }
    }
  }
  if (const YAML::Node a = n["accuracy"]; a && CheckMap(a, "robot.accuracy", {"position", "angle"})) {
    for (auto [k, slot] : {std::pair{"position", &robot.accuracy_position}, std::pair{"angle", &robot.accuracy_angle}})
      if (a[k]) {
        if (auto x = Number(a[k], std::string("robot.accuracy.") + k)) {
          if (*x < 0)
            Error(a[k], std::string("robot.accuracy.") + k + ": must be 0 or more, found " + Echo(a[k].Scalar()));
          else
            *slot = *x;
        }
      }
  }
  if (const YAML::Node c = n["compliance"];
      c && CheckMap(c, "robot.compliance", {"lateral", "axial", "angular", "center"})) {
    for (auto [k, slot] : {std::pair{"lateral", &robot.lateral}, std::pair{"axial", &robot.axial},
                           std::pair{"angular", &robot.angular}, std::pair{"center", &robot.center}})
      if (c[k]) {
        if (auto r = ReadRange(c[k], std::string("robot.compliance.") + k, std::string(k) != "center")) *slot = *r;
      }
  }
}

void Reader::ReadTasks(const YAML::Node& n, Workspace& ws) {
  if (!n.IsSequence()) {
    Error(n, "tasks: expected a list of instructions");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node t = n[i];
    const std::string what = "task " + std::to_string(i + 1);
    if (!t.IsScalar()) {
      Error(t, what + ": expected an instruction string such as `fit X into Y`");
      continue;
    }
    try {
      Task task = ParseInstruction(t.Scalar(), Loc(t));
      bool ok = true;
      for (std::string* operand : {&task.first, &task.second}) {
        if (ws.FindObject(*operand)) continue;
        // Instructions are case-insensitive: a unique case-insensitive match is the object.
        std::vector<std::string> matches;
        for (const Object& o : ws.objects)
          if (Lower(o.name) == Lower(*operand)) matches.push_back(o.name);
        if (matches.size() == 1) {
          *operand = matches[0];
        } else {
          Error(t, what + " \"" + Echo(t.Scalar()) + "\": " +
                       (matches.empty() ? "no object named `" + Echo(*operand) + "`"
                                        : "`" + Echo(*operand) + "` matches several objects"));
          ok = false;
        }
      }
      if (ok && task.first == task.second) {
        Error(t, what + " \"" + Echo(t.Scalar()) + "\": an operation needs two different objects");
        ok = false;
      }
      if (!ok) continue;
      task.text = std::string(ToString(task.operation)) + " " + task.first + " " +
                  std::string(Spec(task.operation).Joiners().front()) + " " + task.second;
      ws.tasks.push_back(std::move(task));
    } catch (const InvalidInput& e) {
      for (const Diagnostic& d : e.diagnostics()) Error(d.location, d.message);
    }
  }
}

void Reader::ReadOrder(const YAML::Node& n, Workspace& ws) {
  ws.has_order = true;
  if (!n.IsSequence()) {
    Error(n, "order: expected a list of `I precedes J`");
    return;
  }
  const int count = static_cast<int>(ws.tasks.size());
  std::vector<std::vector<int>> after(static_cast<std::size_t>(count) + 1);
  std::vector<YAML::Node> nodes;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node c = n[i];
    if (!c.IsScalar()) {
      Error(c, "order: expected a string `I precedes J`");
      continue;
    }
    try {
      auto [a, b] = ParseOrderConstraint(c.Scalar(), Loc(c));
      if (a > count || b > count) {
        Error(c, "order \"" + Echo(c.Scalar()) + "\": there " + (count == 1 ? "is only 1 task" : "are only " + std::to_string(count) + " tasks"));
        continue;
      }
      if (a == b) {
        Error(c, "order \"" + Echo(c.Scalar()) + "\": a task cannot precede itself");
        continue;
      }
      ws.order.emplace_back(a - 1, b - 1);
      nodes.push_back(c);
      after[static_cast<std::size_t>(a)].push_back(b);
    } catch (const InvalidInput& e) {
      for (const Diagnostic& d : e.diagnostics()) Error(d.location, d.message);
    }
  }
  // A cycle makes the order impossible to follow; name it.
  std::vector<int> state(static_cast<std::size_t>(count) + 1, 0), stack;
  std::function<bool(int)> visit = [&](int v) {
    state[static_cast<std::size_t>(v)] = 1;
    stack.push_back(v);
    for (int w : after[static_cast<std::size_t>(v)]) {
      if (state[static_cast<std::size_t>(w)] == 1) {
        std::string cycle;
        auto from = std::find(stack.begin(), stack.end(), w);
        for (auto it = from; it != stack.end(); ++it) cycle += std::to_string(*it) + " precedes ";
        cycle += std::to_string(w);
        Error(nodes.empty() ? n : nodes.back(), "order: the constraints form a cycle: " + cycle);
        return true;
      }
      if (state[static_cast<std::size_t>(w)] == 0 && visit(w)) return true;
    }
    stack.pop_back();
    state[static_cast<std::size_t>(v)] = 2;
    return false;
  };
  for (int v = 1; v <= count; ++v)
    if (state[static_cast<std::size_t>(v)] == 0 && visit(v)) break;
}

std::optional<EntityRef> Reader::ReadEntityRef(const YAML::Node& n, const Workspace& ws, bool& named,
                                               const std::string& what) {
  auto s = String(n, what);
  if (!s) return std::nullopt;
  std::vector<std::string> parts;
  std::string cur;
  for (char c : *s) {
    if (c == '.') parts.push_back(cur), cur.clear(); else cur += c;
  }
  parts.push_back(cur);
  if (parts.size() < 2 || parts.size() > 3) {
    Error(n, what + ": expected OBJECT.FEATURE or OBJECT.FEATURE.ENTITY, found \"" + Echo(*s) + "\"");
    return std::nullopt;
  }
  EntityRef ref{parts[0], parts[1], EntityKind::kPoint};
  named = parts.size() == 3;
  const Object* o = ws.FindObject(ref.object);
  if (!o) {
    Error(n, what + ": no object named `" + Echo(ref.object) + "`");
    return std::nullopt;
  }
  if (!o->FindFeature(ref.feature)) {
    Error(n, what + ": object " + o->name + " has no feature `" + Echo(ref.feature) + "`");
    return std::nullopt;
  }
  if (parts.size() == 3) {
    if (parts[2] == "center") ref.entity = EntityKind::kPoint;
    else if (parts[2] == "axis") ref.entity = EntityKind::kAxis;
    else if (parts[2] == "plane") ref.entity = EntityKind::kPlane;
    else {
      Error(n, what + ": unknown entity `" + Echo(parts[2]) + "` (expected center, axis or plane)");
      return std::nullopt;
    }
  }
  return ref;
}

void Reader::ReadRelations(const YAML::Node& n, Workspace& ws) {
  if (!n.IsSequence()) {
    Error(n, "relations: expected a list");
    return;
  }
  // The entities the file may name for each kind of argument (the first is
  // what a bare feature means): a point is a feature's center, a thread its
  // axis.
  auto file_entities = [](kinematics::ArgumentKind kind) -> std::vector<EntityKind> {
    switch (kind) {
      case kinematics::ArgumentKind::kPoint: return {EntityKind::kPoint};
      case kinematics::ArgumentKind::kPlane: return {EntityKind::kPlane};
      case kinematics::ArgumentKind::kAxisOrPoint: return {EntityKind::kAxis, EntityKind::kPoint};
      case kinematics::ArgumentKind::kAxis:
      case kinematics::ArgumentKind::kThread: return {EntityKind::kAxis};
    }
    return {};
  };
  std::string predicate_list;
  for (const kinematics::PredicateTraits& t : kinematics::AllPredicates()) {
    if (!predicate_list.empty())
      predicate_list += &t == &kinematics::AllPredicates().back() ? " or " : ", ";
    predicate_list += t.name;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node r = n[i];
    const std::string what = "relation " + std::to_string(i);
    if (!r.IsMap()) {
      Error(r, what + ": expected a map such as {against: [a.f, b.g]}");
      continue;
    }
    if (!CheckMap(r, what, {})) continue;
    Relation rel;
    rel.location = Loc(r);
    std::optional<Predicate> predicate;
    YAML::Node args;
    bool ok = true;
    for (auto it = r.begin(); it != r.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
      if (k == "offset" || k == "value") continue;
      if (auto p = kinematics::ParsePredicate(k)) {
        if (predicate) {
          Error(it->first, what + ": one predicate per relation, found a second (`" + k + "`)");
          ok = false;
        }
        predicate = p;
        args = it->second;
      } else if (k.rfind("x-", 0) != 0) {
        Error(it->first, what + ": unknown predicate `" + Echo(k) + "` (expected " + predicate_list + ")");
        ok = false;
      }
    }
    if (!ok) continue;
    if (!predicate) {
      Error(r, what + ": no predicate");
      continue;
    }
    rel.predicate = *predicate;
    const std::string pname(ToString(rel.predicate));
    const kinematics::PredicateTraits& traits = kinematics::Traits(rel.predicate);
    const std::size_t arity = static_cast<std::size_t>(traits.arity);
    if (!args.IsSequence() || args.size() != arity) {
      Error(args, what + " (" + pname + "): takes " + std::to_string(arity) + " arguments" +
                      (args.IsSequence() ? ", found " + std::to_string(args.size()) : std::string()));
      continue;
    }
    for (std::size_t a = 0; a < arity; ++a) {
      bool named = false;
      auto ref = ReadEntityRef(args[a], ws, named, what + " (" + pname + ") argument " + std::to_string(a + 1));
      if (!ref) {
        ok = false;
        continue;
      }
      const kinematics::ArgumentKind kind = traits.arguments[a];
      const std::vector<EntityKind> allowed = file_entities(kind);
      if (!named) {
        ref->entity = allowed[0];
      } else if (std::find(allowed.begin(), allowed.end(), ref->entity) == allowed.end()) {
        std::string expected;
        for (EntityKind e : allowed)
          expected += (expected.empty() ? "" : " or ") +
                      std::string(e == EntityKind::kPoint ? "a point (center)" : e == EntityKind::kAxis ? "an axis" : "a plane");
        Error(args[a], what + " (" + pname + "): argument " + std::to_string(a + 1) + " must be " +
                           expected + ", found ." + std::string(FileWord(ref->entity)));
        ok = false;
        continue;
      }
      if (kind == kinematics::ArgumentKind::kThread) {
        ref->entity = EntityKind::kThread;
        if (ws.FindObject(ref->object)->FindFeature(ref->feature)->type != FeatureType::kThread) {
          Error(args[a], what + " (" + pname + "): " + ref->object + "." + ref->feature + " is not a thread");
          ok = false;
          continue;
        }
      }
      rel.args.push_back(*ref);
    }
    if (!ok) continue;
    bool two_objects = false;
    for (const EntityRef& a : rel.args) two_objects |= a.object != rel.args[0].object;
    if (!two_objects) {
      Error(r, what + " (" + pname + "): relates " + rel.args[0].object +
                   " to itself; a relation must join two objects");
      continue;
    }
    const bool takes_offset = traits.parameter == kinematics::PredicateParameter::kOffset;
    if (r["offset"]) {
      if (!takes_offset)
        Error(r["offset"], what + " (" + pname + "): `offset` applies only to against, coplanar and on-plane");
      else if (auto v = Number(r["offset"], what + ".offset"))
        rel.offset = *v;
    }
    if (traits.parameter == kinematics::PredicateParameter::kValue) {
      if (!r["value"]) {
        Error(r, what + " (distance): needs `value`");
        continue;
      }
      auto v = Number(r["value"], what + ".value");
      if (!v) continue;
      if (*v < 0) {
        Error(r["value"], what + " (distance): `value` must not be negative");
        continue;
      }
      rel.value = *v;
    } else if (r["value"]) {
      Error(r["value"], what + " (" + pname + "): `value` applies only to distance");
      continue;
    }
    ws.relations.push_back(std::move(rel));
  }
}

Workspace Reader::Read(std::string_view text) {
  Workspace ws;
  ws.file = file_;
  try {
    if (text.size() > limits_.max_bytes) {
      Error(Loc(0, 0), "file too large: " + std::to_string(text.size()) + " bytes (the limit is " +
                           std::to_string(limits_.max_bytes) + ")");
      throw Abort{};
    }
    CheckBytes(text);
    YAML::Node root;
    try {
      root = YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
      const int column = e.mark.is_null() ? 0 : e.mark.column + 1;
      Error(Loc(line, column), "not valid YAML: " + e.msg);
      throw Abort{};
    }
    if (!root || root.IsNull()) {
      Error(Loc(0, 0), "the file is empty; a workspace needs `tenon: 1` and `objects`");
      throw Abort{};
    }
    CheckSize(root, 0);
    if (!CheckMap(root, "workspace", {"tenon", "units", "tolerances", "classes", "objects",
                                      "tasks", "order", "relations", "robot"}))
      throw Abort{};
    if (!root["tenon"]) {
      Error(Loc(1, 1), "missing `tenon: 1` (the format version)");
    } else if (auto v = Number(root["tenon"], "tenon"); v && *v != 1) {
      Error(root["tenon"], "unsupported format version " + Echo(root["tenon"].Scalar()) +
                               " (this program reads version 1)");
    }
    if (root["units"]) {
      if (auto s = String(root["units"], "units")) ws.units = *s;
    }
    if (root["tolerances"]) ReadTolerances(root["tolerances"], ws.tolerances);
    if (root["classes"]) ReadClasses(root["classes"]);
    const YAML::Node objects = root["objects"];
    if (!objects) {
      Error(Loc(1, 1), "missing `objects` (the parts on the bench)");
    } else if (CheckMap(objects, "objects", {})) {
      if (objects.size() == 0) Error(objects, "objects: the workspace has no objects");
      std::set<std::string> names;
      for (auto it = objects.begin(); it != objects.end(); ++it) {
        auto name = Name(it->first, "object name");
        if (!name || names.count(*name)) continue;
        names.insert(*name);
        Object object;
        ReadObject(*name, it->first, it->second, object);
        ws.objects.push_back(std::move(object));
      }
    }
    if (root["tasks"]) ReadTasks(root["tasks"], ws);
    if (root["order"]) ReadOrder(root["order"], ws);
    if (root["relations"]) ReadRelations(root["relations"], ws);
    if (root["robot"]) ReadRobot(root["robot"], ws.robot);
  } catch (const Abort&) {
  }
  if (!diagnostics_.empty()) throw InvalidInput(std::move(diagnostics_));
  return ws;
}

}  // namespace

Workspace ParseWorkspace(std::string_view text, const std::string& file,
                         const std::string& base_dir, const LoadLimits& limits) {
  return Reader(file, base_dir, limits).Read(text);
}

Workspace LoadWorkspace(const std::string& path, const LoadLimits& limits) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InvalidInput(SourceLocation{path, 0, 0}, "cannot read the file (no such file, or not a regular file)");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InvalidInput(SourceLocation{path, 0, 0}, "cannot read the file: " + ec.message());
  if (size > limits.max_bytes)
    throw InvalidInput(SourceLocation{path, 0, 0},
                       "file too large: " + std::to_string(size) + " bytes (the limit is " +
                           std::to_string(limits.max_bytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(SourceLocation{path, 0, 0}, "cannot open the file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string base = fs::path(path).parent_path().string();
  return ParseWorkspace(text, path, base.empty() ? "." : base, limits);
}

}  // namespace tenon
