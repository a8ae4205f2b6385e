#pragma once
// The loader's internal interface: the jobs of reading a workspace file,
// one file each.
//
//   document*.cpp     the text -> the located document tree (document.hpp)
//   loader_values.cpp typed values of the tree (numbers, names, vectors,
//                     poses, ranges), each with a located message when bad
//   loader_model.cpp  the tree -> the model: objects, classes, features,
//                     tasks, order, relations
//   loader_graph.cpp  the feature graph completed (symmetric and inverse
//                     relations) and checked
//   loader_sizes.cpp  sizes, volumes and areas given, derived or estimated
//   loader_checks.cpp checks of the bytes, of number bounds, and the warnings
//   loader_robot.cpp  the robot section and the robot keys of objects and
//                     features (robot-and-commands)
//   loader.cpp        the public entry points

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics.hpp"
#include "document.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::loader {

/// A name of the format: `[A-Za-z][A-Za-z0-9_-]*`.
bool IsName(std::string_view s);
/// `s` for a message: at most 60 characters, control characters as '?'.
std::string Echo(std::string_view s);
std::string JoinWords(const std::vector<std::string>& words);

/// The longest name (of an object, feature or class) the loader accepts.
constexpr std::size_t kMaxNameLength = 256;

/// The largest coordinate (of a position, centre or size) the loader
/// accepts, in the file's unit (docs/format-extensions.md).
constexpr double kMaxCoordinate = 1e9;

/// A value looked up through an object, its class and the class's
/// ancestors: the first layer that has the key wins.
struct Layers {
  std::vector<Node> maps;
  Node Get(std::string_view key) const {
    for (const Node& m : maps)
      if (m.IsMap())
        if (Node v = m[key]) return v;
    return {};
  }
};

/// Typed readers of the tree: each reports a located error and returns
/// nothing on bad input.
class Values {
 public:
  explicit Values(Diagnostics& diag) : diag_(diag) {}

  Diagnostics& diag() { return diag_; }
  SourceLocation Loc(const Node& n) const { return diag_.Loc(n.Line(), n.Column()); }
  SourceLocation Loc(int line, int column) const { return diag_.Loc(line, column); }
  void Error(const SourceLocation& where, std::string message) { diag_.Error(where, std::move(message)); }
  void Error(const Node& n, std::string message) { diag_.Error(Loc(n), std::move(message)); }
  void Warn(const SourceLocation& where, std::string message) { diag_.Warn(where, std::move(message)); }

  std::optional<double> Number(const Node& n, const std::string& what);
  std::optional<double> Positive(const Node& n, const std::string& what);
  /// A length > 0 and at most kMaxCoordinate.
  std::optional<double> Length(const Node& n, const std::string& what);
  /// A point [x, y, z], each |coordinate| at most kMaxCoordinate.
  std::optional<Eigen::Vector3d> Point(const Node& n, const std::string& what);
  std::optional<bool> Bool(const Node& n, const std::string& what);
  std::optional<std::string> String(const Node& n, const std::string& what);
  std::optional<std::string> Name(const Node& n, const std::string& what);
  std::optional<Eigen::Vector3d> Vector(const Node& n, const std::string& what, bool allow_axis_word);
  std::vector<std::string> NameList(const Node& n, const std::string& what);
  /// Reports duplicate and unknown keys of a map; false if `n` is no map.
  bool CheckMap(const Node& n, const std::string& what, const std::set<std::string>& allowed);
  /// What a range's ends may be.
  enum class Ends { kAny, kNonNegative, kPositive };
  /// `[min, max]`: two numbers as `ends` says, min <= max.
  std::optional<Range> ReadRange(const Node& n, const std::string& what, Ends ends);
  void ReadPose(const Node& n, const std::string& what, kinematics::Pose& pose);

 private:
  Diagnostics& diag_;
};

// --- the feature graph (loader_graph.cpp) -------------------------------

/// Completes symmetric relations (adjacent, overlapping) and the inverse
/// pair inclusive/encompassing of one object's features, and reports what
/// cannot hold (unknown names, a feature inside two, containment cycles).
/// Names in `rejected` (features already reported as bad) are not reported
/// again.
void CompleteGraph(Object& object, const std::set<std::string>& rejected, Values& values);

// --- sizes (loader_sizes.cpp) --------------------------------------------

/// Reads `size` and `box`, which must agree; true when the object has a size.
bool ReadSize(const Layers& layers, const std::string& what, Object& object, Values& values);
/// The part's box derived from its features, when the file gives no size.
void DeriveSize(Object& object, Values& values);
/// Volume and area, when not given, estimated from the box.
void EstimateVolumeAndArea(Object& object);

// --- checks (loader_checks.cpp) ------------------------------------------

/// Binary garbage and invalid UTF-8 reported at their place; raises Abort.
void CheckBytes(std::string_view text, Diagnostics& diag);
/// Warnings of legal but suspicious input (docs/format-extensions.md).
void WarnSuspicious(const Workspace& ws, Values& values);

// --- the robot keys (loader_robot.cpp) -----------------------------------

void ReadObjectExtras(const Layers& layers, const std::string& what, Object& object, Values& values);
bool ReadFeatureExtras(const Layers& layers, const std::string& what, Feature& f, Values& values);
void ReadRobot(const Node& n, Robot& robot, Values& values);

// --- the model (loader_model.cpp) ----------------------------------------

/// Builds the workspace from the tree, reporting into `values`.
void BuildModel(const Document& doc, const std::string& base_dir, Workspace& ws, Values& values);

}  // namespace tenon::loader
