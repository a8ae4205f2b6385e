#pragma once
// The rulebase (section 4.1): heuristics that change confidence rates or
// defer candidates to choice points, and constraints beyond the operations'
// own (each operation's constraints of section 4.3 are in its unit,
// tenon/workspace/operation.hpp). Adding a heuristic means adding one rule
// here; the search does not change.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tenon/planner/database.hpp"
#include "tenon/planner/goal_network.hpp"

namespace tenon::planner {

/// Collects the planner's reasoning in the manner of Appendix D.
class Trace {
 public:
  explicit Trace(bool enabled) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }
  void Line(std::string text) {
    if (enabled_) lines_.push_back(std::move(text));
  }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  bool enabled_;
  std::vector<std::string> lines_;
};

/// What a rule sees and may change.
struct RuleContext {
  Database& database;
  GoalNetwork& network;
  const Tolerances& tolerances;
  Trace& trace;
};

/// A constraint added to an operation's own (section 4.3): judges one candidate.
class ConstraintRule {
 public:
  virtual ~ConstraintRule() = default;
  virtual std::string_view Name() const = 0;
  /// Whether the rule speaks about this operation.
  virtual bool AppliesTo(Operation op) const = 0;
  /// Whether the candidate passes. When it fails and `why` is given, `*why`
  /// says why (the reason is built only then: enumeration is a hot path).
  virtual bool Admits(const std::vector<MatingPair>& mating, const Database& db,
                      const Tolerances& tol, std::string* why) const = 0;
};

/// A heuristic (section 4.5): changes the confidence rates of one goal's
/// feature-level subgoals, or defers some of them to its choice points.
class HeuristicRule {
 public:
  virtual ~HeuristicRule() = default;
  virtual std::string_view Name() const = 0;
  /// Applies to the object-level goal node `goal`; reports what it did on the trace.
  virtual void Apply(int goal, RuleContext& context) const = 0;
};

class Rulebase {
 public:
  /// The paper's heuristics: closeness of fit, distinguishing features and
  /// feature symmetry; and one constraint beyond the operations' own
  /// (which come with the operations): profile containment for the
  /// insertions (an insertion's profile must pass the receiver's).
  static Rulebase Default();

  void AddConstraint(std::unique_ptr<ConstraintRule> rule) { constraints_.push_back(std::move(rule)); }
  void AddHeuristic(std::unique_ptr<HeuristicRule> rule) { heuristics_.push_back(std::move(rule)); }
  const std::vector<std::unique_ptr<ConstraintRule>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<HeuristicRule>>& heuristics() const { return heuristics_; }

  /// Whether the operation's own constraints, then every added constraint
  /// that applies to it, admit the candidate. On failure, `failed` is set to
  /// the position of the first that rejects it (the operation's count first)
  /// and `why` to its reason, when given.
  bool Admits(Operation op, const std::vector<MatingPair>& mating, const Database& db,
              const Tolerances& tol, std::size_t* failed = nullptr, std::string* why = nullptr) const;

 private:
  std::vector<std::unique_ptr<ConstraintRule>> constraints_;
  std::vector<std::unique_ptr<HeuristicRule>> heuristics_;
};

/// Section 4.4: demoted subgoals are halved, the total taken from them is
/// shared equally by the promoted ones. A promotion of none or of all changes
/// nothing; returns whether anything changed.
bool Reweight(GoalNetwork& network, std::span<const int> subgoals, const std::vector<int>& promoted);

/// Paper-style text of a feature-level subgoal, e.g.
/// `(fit feature b1 of part-b in feature a3 of part-a)`.
std::string Describe(const GoalNode& subgoal, const Database& db);

/// Whether a pair is a close fit (or a threading): its features are consumed
/// (the operation's `OperationSpec::Consumes`).
bool Consumes(Operation op, const MatingPair& pair, const Database& db, const Tolerances& tol);

}  // namespace tenon::planner
