#pragma once
// Refinement of the object-level goals to feature-level subgoals under the
// operation constraints (sections 4.2 and 4.3; private to the planner).

#include <string>
#include <vector>

#include "tenon/planner/database.hpp"
#include "tenon/planner/goal_network.hpp"
#include "tenon/planner/rulebase.hpp"

namespace tenon::planner {

/// What the trace says about a pairing beyond the candidates' list: a
/// rejection by a constraint added to the operation's own, or a candidate
/// admitted only within a tolerance.
struct Remark {
  std::string description;  ///< paper-style text of the pairing
  std::string rule;         ///< the rule's name
  std::string text;         ///< its reason
  bool rejected = true;
};

class Refiner {
 public:
  /// `explain`: keep the remarks (for the trace).
  Refiner(const Workspace& ws, const Rulebase& rules, Database& db, GoalNetwork& net, bool explain)
      : ws_(ws), rules_(rules), db_(db), net_(net), explain_(explain) {}

  /// Builds the object-level goals, one per task, with their ordering
  /// constraints (`preceding[t]`: the tasks that come before task t).
  void BuildGoals(const std::vector<std::vector<int>>& preceding);
  /// Enumerates every goal's feature-level subgoals, each at the same
  /// confidence. Returns an explanation when some goal has no candidate.
  std::string Enumerate();
  /// Per task: how many pairings of features there were.
  const std::vector<std::size_t>& possibilities() const { return possibilities_; }
  /// Per task: the remarks, in enumeration order (kept when `explain`).
  const std::vector<std::vector<Remark>>& remarks() const { return remarks_; }

 private:
  /// Judges task t's pairings in enumeration order, appending to `admits`
  /// whether the rules admit each; counts the possibilities, keeps the
  /// remarks, and returns how many were admitted.
  std::size_t Admit(int t, std::vector<bool>& admits);
  /// Adds task t's feature-level subgoals, one per admitted pairing
  /// (`admits` from `first`, `count` of them), each at the same confidence.
  void AddCandidates(int t, const std::vector<bool>& admits, std::size_t first, std::size_t count);
  void Remember(int t, const std::vector<MatingPair>& mating, bool admitted);
  /// Why no pairing of task t passes, from the pairings that came furthest
  /// through the rules (reasons are built here only).
  std::string NoCandidate(int t) const;
  /// Calls `visit` on every pairing of the task's features, in the
  /// enumeration order of the traces; returns how many there were.
  template <typename Visit>
  std::size_t Pairings(const Task& task, Visit visit) const;

  const Workspace& ws_;
  const Rulebase& rules_;
  Database& db_;
  GoalNetwork& net_;
  bool explain_;
  std::vector<std::size_t> possibilities_;
  std::vector<std::vector<Remark>> remarks_;
};

}  // namespace tenon::planner
