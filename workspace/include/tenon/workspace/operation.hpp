#pragma once
// An assembly operation as one unit (section 4.3 of the paper and its
// figure 5, and section 4.7): its words in the task language, how its mating
// pairs are enumerated, its constraints, what it consumes, its operator
// structure and the spatial relations that its refinement must make hold.
// Each operation is one file in workspace/src/operations/ and one line of
// the registry; the task language, the planner, the geometric model and the
// command read everything from here.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tenon/workspace/workspace.hpp"

namespace tenon {

/// One feature of a candidate, with the name messages print (`part-b.b1`)
/// and, where the caller computed it, its symmetry about its normal axis
/// (the smallest turn, in degrees, that maps it onto itself; 0 for round).
struct FeatureView {
  const Feature* feature = nullptr;
  std::string_view object;
  int symmetry = 0;

  const Feature& operator*() const { return *feature; }
  const Feature* operator->() const { return feature; }
  /// `object.feature`.
  std::string Name() const;
};

/// One mating pair of a candidate: the first operand's feature (the part
/// inserted, or the enclosing part of a thread) and the second's.
struct PairView {
  FeatureView first;
  FeatureView second;
};

/// The slots of figure 5. Angles in degrees, distances in the workspace unit.
struct OperatorStructure {
  Operation operation = Operation::kFit;
  /// FIT: the largest rotation about the insertion axis that may be needed to
  /// line the features up, from their symmetry (0 when a round feature
  /// accepts any angle).
  double angle_of_rotation = 0;
  /// DOUBLE-INSERT: distance between the two receiving and the two inserted features.
  double receiver_distance = 0;
  double insertion_distance = 0;
  /// THREAD: rotation needed to run the threads in, 360 * width / pitch.
  double threading_rotation = 0;
};

/// One named slot of an operator structure, for printing: `angle_of_rotation`.
struct StructureSlot {
  std::string_view key;
  double value;
};

/// The behaviour of one operation. Implementations are stateless.
class OperationSpec {
 public:
  virtual ~OperationSpec() = default;

  /// The verb of the task language and of the output: `fit`.
  virtual std::string_view Name() const = 0;
  /// The instruction's form for messages: `fit X into Y`.
  virtual std::string_view Usage() const = 0;
  /// The words that may join the two parts in the task language (`into`,
  /// `in`), the first being the one of the normalised task text.
  virtual std::vector<std::string_view> Joiners() const = 0;
  /// The word between the parts in the paper's goal descriptions: `in`, `with`.
  virtual std::string_view DescriptionJoiner() const = 0;
  /// How many mating pairs a candidate has (1, or 2 for a double insert).
  /// Pairs are enumerated as the paper's traces do: for one pair, the first
  /// part's features outer and the second's inner, in file order; for two,
  /// the second part's feature pairs outer, then each pair of the first
  /// part's features in both assignments.
  virtual int Pairs() const = 0;
  /// Whether the first part goes into the second (closeness of fit applies
  /// and compares the pairs' sizes): FIT and DOUBLE-INSERT, not THREAD.
  virtual bool Insertion() const = 0;
  /// The number of constraints of section 4.3.
  virtual int ConstraintCount() const = 0;
  /// Whether constraint `k` admits the candidate; when it does not and `why`
  /// is given, `*why` names the features and the reason.
  virtual bool Admits(int k, std::span<const PairView> pairs, const Tolerances& tolerances,
                      std::string* why) const = 0;
  /// Whether the pair's features disappear from the subassembly: a close fit
  /// or a threading (section 4.6).
  virtual bool Consumes(const Feature& first, const Feature& second, const Tolerances& tolerances) const = 0;
  /// Whether `Structure` reads the features' symmetry angles (computing
  /// them costs the planner a look at each feature's neighbours).
  virtual bool NeedsSymmetry() const { return false; }
  /// The operator structure of a candidate (figure 5).
  virtual OperatorStructure Structure(std::span<const PairView> pairs) const = 0;
  /// Its slots, in the order printed in the plan's JSON.
  virtual std::vector<StructureSlot> Slots(const OperatorStructure& structure) const = 0;
  /// The text the plan's summary line adds, e.g. `, turn 1800 deg` (may be empty).
  virtual std::string SummaryText(const OperatorStructure& structure) const = 0;
  /// How far along the first pair's receiving axis, from its centre into the
  /// part, the first pair's moving feature ends up (section 4.7, step 4).
  virtual double InsertionDepth(std::span<const PairView> pairs) const = 0;
  /// The spatial relations (section 4.7, in the predicates of the workspace
  /// format) that hold once the step is done, between the features of
  /// `pairs` named as `object.feature`; the first operand's part moves.
  virtual std::vector<Relation> SpatialRelations(std::span<const PairView> pairs) const;
};

/// The operation registered under `operation`. Throws InvalidArgument for an
/// id that was never registered.
const OperationSpec& Spec(Operation operation);
/// The operation whose verb is `verb` (lower case), or nothing.
std::optional<Operation> FindOperation(std::string_view verb);
/// Every registered operation, built-ins first, in registration order.
std::vector<Operation> AllOperations();
/// Registers a new operation and returns its id. Throws InvalidArgument when
/// its verb is taken. Not thread-safe: register before planning.
Operation RegisterOperation(std::unique_ptr<OperationSpec> spec);

}  // namespace tenon
