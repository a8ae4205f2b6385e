#pragma once
// The object database of a workspace file (docs/workspace-format.md):
// objects with their frames and features, the feature graph, the tasks, the
// order constraints and the spatial relations.

#include <array>
#include <map>
#include <span>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/kinematics/spatial.hpp"
#include "tenon/kinematics/spatial_relation.hpp"

namespace tenon {

/// The feature types of Table 1 of the paper, and the shaft.
enum class FeatureType {
  kCylindricalHole,
  kRectangularHole,
  kThread,
  kRectangularFace,
  kCircularFace,
  kCylindricalSurface,
  kSemiCylindricalDepression,
  kCylindricalShaft,
};

/// A dimension of a feature (Table 1 of the paper). `internal` is the
/// thread's yes/no; the others are lengths.
enum class Dimension { kInternal, kDiameter, kLength, kWidth, kDepth, kHeight, kPitch };

/// The file's key of a dimension: `diameter`, `internal`, ...
std::string_view ToString(Dimension dimension);

/// One row of the feature-type table: everything the model, the loader, the
/// printers and the solid model need to know of a type.
struct FeatureTypeTraits {
  FeatureType type;
  std::string_view name;                ///< the file's spelling, e.g. `cylindrical-hole`
  std::array<Dimension, 4> dimensions;  ///< the keys the type requires, in the file's order
  int dimension_count;                  ///< how many of `dimensions` are used
  bool hollow;       ///< can receive a FIT (holes and depressions): a cavity `depth` deep along -normal
  bool rectangular;  ///< its profile across the normal is a length x width rectangle, not a circle
};

/// Every feature type, in the order of the enum.
std::span<const FeatureTypeTraits> AllFeatureTypes();
/// The row of `type`.
const FeatureTypeTraits& Traits(FeatureType type);
/// The file's spelling of a type, e.g. `cylindrical-hole`.
std::string_view ToString(FeatureType type);
/// The type spelled `text`, or nothing.
std::optional<FeatureType> ParseFeatureType(std::string_view text);
/// Whether a feature of this type can receive a FIT (holes and depressions).
bool IsHollow(FeatureType type);

/// Whether an object's `shape` words say it is round (a cylinder, a disc, a
/// rod, a circular plate): its volume is estimated, and its solid built, as
/// a cylinder rather than a box. The one test both use.
bool IsRoundShape(std::string_view shape);

/// The relations of the feature graph (section 3.2.1 of the paper).
enum class FeatureRelation { kAdjacent, kOverlapping, kInclusive, kEncompassing };
std::string_view ToString(FeatureRelation relation);

/// A feature of an object, in the object frame.
struct Feature {
  std::string name;
  FeatureType type = FeatureType::kCylindricalHole;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< object frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< unit, pointing away from the object
  // Dimensions, in the workspace unit; 0 where the type has no such dimension.
  double diameter = 0, depth = 0, length = 0, width = 0, height = 0, pitch = 0;
  bool internal = false;  ///< threads only
  // The feature graph, completed on load: symmetric and inverse relations hold.
  std::vector<std::string> adjacent;
  std::vector<std::string> overlapping;
  std::vector<std::string> inclusive;  ///< features lying inside this one
  std::string encompassing;            ///< the feature this one lies inside, or empty
  bool hidden = false;  ///< in the world, not in the planner's database until sensed
  /// Width of the entry chamfer of a hole, shaft or thread (length, >= 0;
  /// docs/workspace-format.md).
  double chamfer = 0;
  /// Whether the gripper may touch this feature (`grasp: false` forbids it).
  bool graspable = true;
  /// Free-form sensor data, flattened: nested keys joined by '.', list items by index.
  std::map<std::string, std::string> details;
  SourceLocation location;

  /// The value of a length dimension (0 where the type has none); for
  /// kInternal, 1 or 0.
  double Value(Dimension dimension) const;
  /// The largest extent of the feature's profile across its normal axis: the
  /// size compared when one feature is inserted into another.
  double ProfileSize() const;
  /// The `kind` entry of `details` (`groove`, `flange`, ...), or empty.
  std::string DetailKind() const;
  /// Whether `other` (a feature name of the same object) is related to this one.
  bool IsRelatedTo(std::string_view other) const;
  /// Every feature related to this one, each once, in a fixed order.
  std::vector<std::string> Related() const;
};

/// A part on the bench.
struct Object {
  std::string name;
  std::string shape;
  std::string class_name;  ///< the class it was made from, or empty
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< length >= width >= height
  /// The part's extents along the object frame's x, y, z (any order of
  /// size): the file's `box`, or the box of its features when `size` is
  /// derived; zero otherwise, and then `size` lies along x, y, z.
  Eigen::Vector3d box = Eigen::Vector3d::Zero();
  double volume = 0;
  double area = 0;
  bool size_derived = false, volume_derived = false, area_derived = false;
  kinematics::Pose world_T_object = kinematics::Pose::Identity();
  bool fixed = false;
  /// Mass in kg when the file gives `mass`; otherwise the commands derive it
  /// from the volume (steel).
  std::optional<double> mass;
  /// Coulomb friction coefficient of its surfaces, in [0, 2].
  double friction = 0.3;
  std::string mesh;  ///< path resolved against the workspace file's folder, or empty
  std::vector<Feature> features;  ///< file order
  SourceLocation location;

  /// The extents along the object's own x, y, z that its solid is built
  /// with: `box` when it has one, else `size`.
  Eigen::Vector3d Extents() const { return box.maxCoeff() > 0 ? box : size; }
  /// The feature named `name`, or nullptr.
  const Feature* FindFeature(std::string_view name) const;
  /// Index of the feature named `name` in `features`, or -1.
  int FeatureIndex(std::string_view name) const;
};

/// A feature of the workspace: indices into Workspace::objects and
/// Object::features.
struct FeatureId {
  int object = -1;
  int feature = -1;
  friend bool operator==(const FeatureId&, const FeatureId&) = default;
  friend auto operator<=>(const FeatureId&, const FeatureId&) = default;
};

/// One pair of mating features: for `fit X into Y` and `double-insert A into
/// B` [moving feature, receiving feature]; for `thread U with V` [U's, V's].
struct MatingPair {
  FeatureId first;
  FeatureId second;
};

/// An operation of the task language: the paper's three, and any registered
/// with `RegisterOperation` (tenon/workspace/operation.hpp), which takes the
/// next ids. What an operation does is its `OperationSpec`, never a switch
/// on this id.
enum class Operation { kFit, kThread, kDoubleInsert };
/// The operation's verb: `fit`, `thread`, `double-insert`, ...
std::string_view ToString(Operation op);

/// One instruction. For `fit X into Y` and `double-insert A into B`, `first`
/// is the part that moves and `second` the receiver; for `thread U with V`,
/// `first` is the enclosing part (internal thread) and `second` the enclosed.
struct Task {
  Operation operation = Operation::kFit;
  std::string first;
  std::string second;
  std::string text;  ///< normalised: `fit part-b into part-a`
  SourceLocation location;
  /// A feature pinned on that side (`fit refill.body into barrel.bore`), as
  /// written, or empty: the planner chooses among the candidates that use it.
  std::string first_feature;
  std::string second_feature;
};

/// The spatial-relation vocabulary is kinematics' one table.
using kinematics::EntityKind;
using kinematics::Predicate;

/// The workspace format's word for an entity of a feature: `center` (a
/// point), `axis` or `plane`; a thread is the `axis` of a thread feature.
std::string_view FileWord(EntityKind entity);

/// `OBJECT.FEATURE[.ENTITY]`, with the entity resolved to the one the
/// predicate takes when the file left it out.
struct EntityRef {
  std::string object;
  std::string feature;
  EntityKind entity = EntityKind::kPoint;
};

/// One entry of `relations`.
struct Relation {
  Predicate predicate = Predicate::kOpposed;
  std::vector<EntityRef> args;
  double offset = 0;                 ///< against, coplanar, on-plane
  std::optional<double> value;       ///< distance
  SourceLocation location;
};

/// The tolerances of the file.
struct Tolerances {
  double nearly_equal = 0.05;  ///< relative
  double close_fit = 0.05;     ///< relative clearance
};

/// A closed range [min, max] of a robot parameter.
struct Range {
  double min = 0;
  double max = 0;
};

/// The file's `robot` section (docs/workspace-format.md). Every
/// key is optional; `given` flags say which the file had.
struct Robot {
  bool given = false;  ///< the file had a `robot` section
  /// `arm`: a built-in name (`ur5e`, `puma560`), `dh` for a DH table, or
  /// empty. Read and stored only: arm kinematics is not used by the commands.
  std::string arm;
  /// The DH rows of `arm: {dh: ...}`: a, alpha (deg), d, offset (deg), limits (deg).
  struct DhRow {
    double a = 0, alpha = 0, d = 0, offset = 0;
    Range limits{-360, 360};
  };
  std::vector<DhRow> dh;
  kinematics::Pose world_T_base = kinematics::Pose::Identity();
  /// The parallel-jaw gripper; without `gripper`, a default sized to the parts.
  struct Gripper {
    bool given = false;
    Range opening{0, 85};                                ///< jaw opening, length
    Eigen::Vector3d finger = Eigen::Vector3d(20, 8, 40);  ///< width, thickness, length
    Range force{5, 140};                                 ///< grip force, N
    double friction = 0.8;                               ///< finger pad on part
  } gripper;
  /// Worst-case pose error before contact.
  double accuracy_position = 0.1;  ///< length
  double accuracy_angle = 0.5;     ///< degrees
  /// Ranges of the wrist's passive compliance.
  Range lateral{0.001, 1.0};    ///< length per N, across the insertion axis
  Range axial{0.001, 1.0};      ///< length per N, along it
  Range angular{1e-6, 1e-3};    ///< rad per (N x length)
  Range center{0, 200};         ///< compliance centre ahead of the fingertips, length
};

/// A loaded, checked workspace.
struct Workspace {
  std::string file;
  std::string units;
  Tolerances tolerances;
  std::vector<Object> objects;  ///< file order
  std::vector<Task> tasks;      ///< numbered from 1 in this order
  /// `order` constraints as (before, after) indices into `tasks` (0-based;
  /// the file's task numbers less one).
  std::vector<std::pair<int, int>> order;
  bool has_order = false;  ///< whether the file had an `order` key
  std::vector<Relation> relations;
  Robot robot;

  const Object* FindObject(std::string_view name) const;
  int ObjectIndex(std::string_view name) const;
};

/// Whether two lengths are nearly equal under the tolerances.
bool NearlyEqual(double a, double b, const Tolerances& tolerances);

}  // namespace tenon
