// THREAD U with V (sections 4.3 and 4.7): U's internal thread on V's
// external one, run in over the band.

#include <algorithm>

#include "builtin.hpp"

namespace tenon::operations {
namespace {

class Thread : public OperationSpec {
 public:
  std::string_view Name() const override { return "thread"; }
  std::string_view Usage() const override { return "thread U with V"; }
  std::vector<std::string_view> Joiners() const override { return {"with"}; }
  std::string_view DescriptionJoiner() const override { return "with"; }
  int Pairs() const override { return 1; }
  bool Insertion() const override { return false; }
  int ConstraintCount() const override { return 2; }
  bool Admits(int k, std::span<const PairView> pairs, const Tolerances& tolerances, std::string* why) const override {
    const PairView& p = pairs[0];
    auto fail = [&](auto reason) {
      if (why) *why = reason();
      return false;
    };
    if (k == 0) {  // an internal thread on the enclosing part, an external one on the other
      if (p.first->type != FeatureType::kThread) return fail([&] { return p.first.Name() + " is not a thread"; });
      if (p.second->type != FeatureType::kThread) return fail([&] { return p.second.Name() + " is not a thread"; });
      if (!p.first->internal)
        return fail([&] { return p.first.Name() + " is an external thread; the enclosing part needs an internal one"; });
      if (p.second->internal)
        return fail([&] { return p.second.Name() + " is an internal thread; the enclosed part needs an external one"; });
      return true;
    }
    // Diameters, pitches and widths nearly equal.
    auto names = [&] { return p.first.Name() + " and " + p.second.Name(); };
    const Feature& u = *p.first;
    const Feature& v = *p.second;
    if (!NearlyEqual(u.diameter, v.diameter, tolerances))
      return fail([&] {
        return "diameters of " + names() + " differ (" + Number(u.diameter) + " vs " + Number(v.diameter) + ")";
      });
    if (!NearlyEqual(u.pitch, v.pitch, tolerances))
      return fail([&] { return "pitches of " + names() + " differ (" + Number(u.pitch) + " vs " + Number(v.pitch) + ")"; });
    if (!NearlyEqual(u.width, v.width, tolerances))
      return fail([&] { return "widths of " + names() + " differ (" + Number(u.width) + " vs " + Number(v.width) + ")"; });
    return true;
  }
  bool Consumes(const Feature&, const Feature&, const Tolerances&) const override { return true; }
  OperatorStructure Structure(std::span<const PairView> pairs) const override {
    OperatorStructure s;
    s.operation = Operation::kThread;
    const Feature& u = *pairs[0].first;
    const Feature& v = *pairs[0].second;
    s.threading_rotation = 360.0 * std::min(u.width, v.width) / std::max(u.pitch, v.pitch);
    return s;
  }
  std::vector<StructureSlot> Slots(const OperatorStructure& s) const override {
    return {{"threading_rotation", s.threading_rotation}};
  }
  std::string SummaryText(const OperatorStructure& s) const override {
    return ", turn " + Number(s.threading_rotation) + " deg";
  }
  double InsertionDepth(std::span<const PairView> pairs) const override {
    return std::min(pairs[0].first->width, pairs[0].second->width);
  }
};

}  // namespace

std::unique_ptr<OperationSpec> MakeThread() { return std::make_unique<Thread>(); }

}  // namespace tenon::operations
