// DOUBLE-INSERT A into B (sections 4.3 and 4.7): two pairs at the same
// distance apart on both parts, inserted together to the smaller depth.

#include <algorithm>

#include "builtin.hpp"

namespace tenon::operations {
namespace {

class DoubleInsert : public OperationSpec {
 public:
  std::string_view Name() const override { return "double-insert"; }
  std::string_view Usage() const override { return "double-insert A into B"; }
  std::vector<std::string_view> Joiners() const override { return {"into", "in"}; }
  std::string_view DescriptionJoiner() const override { return "in"; }
  int Pairs() const override { return 2; }
  bool Insertion() const override { return true; }
  int ConstraintCount() const override { return 4; }
  bool Admits(int k, std::span<const PairView> pairs, const Tolerances& tolerances, std::string* why) const override {
    if (k < 3) return AdmitsInsertion(k, pairs, why);
    // The distance between the receiver's two features nearly equals the
    // distance between the insertion's.
    const double r = (pairs[0].second->center - pairs[1].second->center).norm();
    const double m = (pairs[0].first->center - pairs[1].first->center).norm();
    if (NearlyEqual(r, m, tolerances)) return true;
    if (why)
      *why = pairs[0].second.Name() + " and " + pairs[1].second.Name() + " are " + Number(r) + " apart, " +
             pairs[0].first.Name() + " and " + pairs[1].first.Name() + " " + Number(m);
    return false;
  }
  bool Consumes(const Feature& first, const Feature& second, const Tolerances& tolerances) const override {
    return CloseFit(first, second, tolerances);
  }
  OperatorStructure Structure(std::span<const PairView> pairs) const override {
    OperatorStructure s;
    s.operation = Operation::kDoubleInsert;
    s.receiver_distance = (pairs[0].second->center - pairs[1].second->center).norm();
    s.insertion_distance = (pairs[0].first->center - pairs[1].first->center).norm();
    return s;
  }
  std::vector<StructureSlot> Slots(const OperatorStructure& s) const override {
    return {{"receiver_distance", s.receiver_distance}, {"insertion_distance", s.insertion_distance}};
  }
  std::string SummaryText(const OperatorStructure&) const override { return {}; }
  double InsertionDepth(std::span<const PairView> pairs) const override {
    return std::min(ReceivingDepth(*pairs[0].second), ReceivingDepth(*pairs[1].second));
  }
};

}  // namespace

std::unique_ptr<OperationSpec> MakeDoubleInsert() { return std::make_unique<DoubleInsert>(); }

}  // namespace tenon::operations
