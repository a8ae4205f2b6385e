// The operation registry, and what every operation shares.

#include "tenon/workspace/operation.hpp"

#include <map>

#include "operations/builtin.hpp"

namespace tenon {
namespace {

std::vector<std::unique_ptr<OperationSpec>>& Registry() {
  // The built-ins take the ids of Operation's named values, in their order.
  static std::vector<std::unique_ptr<OperationSpec>> registry = [] {
    std::vector<std::unique_ptr<OperationSpec>> r;
    r.push_back(operations::MakeFit());
    r.push_back(operations::MakeThread());
    r.push_back(operations::MakeDoubleInsert());
    return r;
  }();
  return registry;
}

}  // namespace

std::string FeatureView::Name() const { return std::string(object) + "." + feature->name; }

std::vector<Relation> OperationSpec::SpatialRelations(std::span<const PairView> pairs) const {
  // Section 4.7: every pair's normal axes opposed, and every pair's moving
  // feature centre on its receiver's axis; the first pair's moving feature
  // `InsertionDepth` into the receiver along that axis (the others follow,
  // and where the distances are only nearly equal the solver shares the
  // mismatch between the pairs).
  auto ref = [](const FeatureView& f, EntityKind entity) {
    return EntityRef{std::string(f.object), f->name, entity};
  };
  std::vector<Relation> out;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PairView& p = pairs[i];
    out.push_back({Predicate::kOpposed, {ref(p.first, EntityKind::kAxis), ref(p.second, EntityKind::kAxis)}, 0,
                   std::nullopt, {}});
    out.push_back({Predicate::kOnLine, {ref(p.first, EntityKind::kPoint), ref(p.second, EntityKind::kAxis)}, 0,
                   std::nullopt, {}});
    if (i == 0)
      out.push_back({Predicate::kOnPlane, {ref(p.first, EntityKind::kPoint), ref(p.second, EntityKind::kPlane)},
                     -InsertionDepth(pairs), std::nullopt, {}});
  }
  return out;
}

const OperationSpec& Spec(Operation operation) {
  const auto i = static_cast<std::size_t>(operation);
  if (i >= Registry().size())
    throw InvalidArgument("no operation is registered with id " + std::to_string(i));
  return *Registry()[i];
}

std::optional<Operation> FindOperation(std::string_view verb) {
  for (std::size_t i = 0; i < Registry().size(); ++i)
    if (Registry()[i]->Name() == verb) return static_cast<Operation>(i);
  return std::nullopt;
}

std::vector<Operation> AllOperations() {
  std::vector<Operation> out;
  for (std::size_t i = 0; i < Registry().size(); ++i) out.push_back(static_cast<Operation>(i));
  return out;
}

Operation RegisterOperation(std::unique_ptr<OperationSpec> spec) {
  if (!spec) throw InvalidArgument("RegisterOperation: no operation given");
  if (FindOperation(spec->Name()))
    throw InvalidArgument("RegisterOperation: an operation `" + std::string(spec->Name()) + "` is registered already");
  if (spec->Pairs() < 1 || spec->Pairs() > 2 || spec->Joiners().empty())
    throw InvalidArgument("RegisterOperation: `" + std::string(spec->Name()) +
                          "` needs one or two pairs and at least one joining word");
  Registry().push_back(std::move(spec));
  return static_cast<Operation>(Registry().size() - 1);
}

std::string_view ToString(Operation op) { return Spec(op).Name(); }

}  // namespace tenon
