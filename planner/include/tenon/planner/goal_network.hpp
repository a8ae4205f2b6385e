#pragma once
// The goal network of section 4.2 of the paper and the operator structures of
// its figure 5.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tenon/planner/compact_list.hpp"
#include "tenon/planner/small_list.hpp"
#include "tenon/workspace/operation.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::planner {

/// A condition on a feature: ACCESSIBLE f (pre- and postconditions), or an
/// effect: f occupied by the operation, or consumed (gone from the subassembly:
/// a close fit or a threading).
struct Condition {
  enum class Kind { kAccessible, kOccupied, kConsumed };
  Kind kind = Kind::kAccessible;
  FeatureId feature;
  int from_goal = -1;  ///< for propagated postconditions: the later goal it came from
};

/// A node of the goal network (section 4.2), at the object or feature level.
/// The network holds one feature-level node per admitted pairing (110,040
/// on the 892-task benchmark of benchmarks/README.md), so a node holds only
/// what a feature-level node needs: the candidate's mating pairs and rule
/// name in place (`SmallList`, no allocation), its operator structure once
/// per distinct value in the network (`GoalNetwork::Structure`), and its
/// text made when asked for (`Describe`, tenon/planner/rulebase.hpp). What
/// only an object-level goal has, its text and its lists, is its
/// `ObjectGoal` (`GoalNetwork::Goal`), one per task.
struct GoalNode {
  enum class Level : std::uint8_t { kObject, kFeature, kSpatialRelation, kPrimitiveAction };
  enum class NodeType : std::uint8_t { kAnd, kOr };

  Level level = Level::kObject;
  NodeType node_type = NodeType::kOr;
  int parent = -1;  ///< index in GoalNetwork::nodes
  SmallList<std::string_view, 1> rules_applied;

  // Feature-level nodes: the candidate mating features (one pair, or two
  // for an operation of two pairs, in place).
  SmallList<MatingPair, 2> mating;
  double confidence = 0;
  int enumeration_index = -1;  ///< order of enumeration within the goal (ties go to the last)
  int task = -1;               ///< 0-based task of the goal (the node's own, or its parent's)
  Operation operation = Operation::kFit;
  /// Feature-level nodes: the index of the operator structure (figure 5) in
  /// `GoalNetwork::structures`, set once the sensor has told what it could;
  /// read it with `GoalNetwork::Structure`.
  std::uint32_t structure = 0;
  double size_difference = 0;  ///< sum over pairs of receiver size minus insertion size
};

/// What an object-level goal has beyond its node: its text and its lists
/// (slots of section 4.2), one per task (`GoalNetwork::Goal`).
struct ObjectGoal {
  std::string description;              ///< `(fit part-b in part-a)`
  CompactList<int> preceding;           ///< object-level goals that must come first
  CompactList<int> successors;          ///< object-level goals that must come after
  CompactList<int> subgoals;            ///< feature-level nodes still under consideration
  CompactList<Condition> preconditions;
  CompactList<Condition> postconditions;
  CompactList<Condition> effects;
  CompactList<int> choice_points;       ///< deferred feature-level nodes, best first
  CompactList<std::string_view> heuristics_applied;  ///< rule names (static strings)
};

/// The network: object-level goals and their feature-level subgoals. A
/// task's goal node is found through `object_goals` (`GoalNodeOf(t)`), never
/// by taking the task's index for a node index: the planner happens to put
/// the goals first, in task order, but no reader may rely on it.
struct GoalNetwork {
  std::vector<GoalNode> nodes;
  std::vector<int> object_goals;  ///< node index of each task's goal
  std::vector<ObjectGoal> goals;  ///< each task's object-level goal: its text and lists
  /// The distinct operator structures of the feature-level nodes, in order
  /// of first use (a network of many candidates has few distinct ones).
  std::vector<OperatorStructure> structures;

  /// The operator structure of a feature-level node (figure 5).
  const OperatorStructure& Structure(const GoalNode& node) const { return structures[node.structure]; }
  const OperatorStructure& Structure(int node) const { return Structure(nodes[static_cast<std::size_t>(node)]); }

  /// The object-level goal of task `t` (0-based): its text and lists.
  const ObjectGoal& Goal(int t) const { return goals[static_cast<std::size_t>(t)]; }
  ObjectGoal& Goal(int t) { return goals[static_cast<std::size_t>(t)]; }
  /// The node of task `t`'s object-level goal.
  const GoalNode& GoalNodeOf(int t) const { return nodes[static_cast<std::size_t>(object_goals[static_cast<std::size_t>(t)])]; }
  GoalNode& GoalNodeOf(int t) { return nodes[static_cast<std::size_t>(object_goals[static_cast<std::size_t>(t)])]; }

  /// The feature-level nodes of task `t`, in enumeration order, deferred or not.
  std::vector<int> Candidates(int t) const;
};

}  // namespace tenon::planner
