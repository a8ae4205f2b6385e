// FIT X into Y (sections 4.3 and 4.7): one pair, X's feature into Y's.

#include <algorithm>
#include <numeric>

#include "builtin.hpp"

namespace tenon::operations {
namespace {

class Fit : public OperationSpec {
 public:
  std::string_view Name() const override { return "fit"; }
  std::string_view Usage() const override { return "fit X into Y"; }
  std::vector<std::string_view> Joiners() const override { return {"into", "in"}; }
  std::string_view DescriptionJoiner() const override { return "in"; }
  int Pairs() const override { return 1; }
  bool Insertion() const override { return true; }
  int ConstraintCount() const override { return 3; }
  bool Admits(int k, std::span<const PairView> pairs, const Tolerances&, std::string* why) const override {
    return AdmitsInsertion(k, pairs, why);
  }
  bool Consumes(const Feature& first, const Feature& second, const Tolerances& tolerances) const override {
    return CloseFit(first, second, tolerances);
  }
  bool NeedsSymmetry() const override { return true; }
  OperatorStructure Structure(std::span<const PairView> pairs) const override {
    // The angle of rotation: a round feature on either side accepts any
    // angle; otherwise the smallest turn that maps both onto themselves.
    OperatorStructure s;
    s.operation = Operation::kFit;
    const int a = pairs[0].first.symmetry, b = pairs[0].second.symmetry;
    s.angle_of_rotation = (a == 0 || b == 0) ? 0 : std::min(std::lcm(a, b), 360);
    return s;
  }
  std::vector<StructureSlot> Slots(const OperatorStructure& s) const override {
    return {{"angle_of_rotation", s.angle_of_rotation}};
  }
  std::string SummaryText(const OperatorStructure& s) const override {
    // A round feature takes any angle: there is no turn to bound.
    if (s.angle_of_rotation == 0) return {};
    return ", rotate up to " + Number(s.angle_of_rotation) + " deg";
  }
  double InsertionDepth(std::span<const PairView> pairs) const override { return ReceivingDepth(*pairs[0].second); }
};

}  // namespace

std::unique_ptr<OperationSpec> MakeFit() { return std::make_unique<Fit>(); }

}  // namespace tenon::operations
