#include "tenon/assembly/relation_compiler.hpp"

#include "tenon/solver/invalid_argument.hpp"

namespace tenon::assembly {

int RelationCompiler::Body(int object, const kinematics::Pose& world_T_object, bool fixed) {
  int& body = body_of_[static_cast<std::size_t>(object)];
  if (body < 0) body = problem_.AddBody(workspace_->objects[static_cast<std::size_t>(object)].name, world_T_object, fixed);
  return body;
}

int RelationCompiler::Body(int object) {
  const Object& o = workspace_->objects[static_cast<std::size_t>(object)];
  return Body(object, o.world_T_object, o.fixed);
}

void RelationCompiler::Add(const Relation& r, std::string label) {
  solver::Relation rel;
  rel.kind = r.predicate;
  rel.label = std::move(label);
  if (kinematics::Traits(r.predicate).parameter == kinematics::PredicateParameter::kOffset) rel.offset = r.offset;
  rel.value = r.value;
  for (const EntityRef& a : r.args) {
    const int object = workspace_->ObjectIndex(a.object);
    const Feature& f = *workspace_->objects[static_cast<std::size_t>(object)].FindFeature(a.feature);
    const int b = Body(object);
    const kinematics::Axis axis{f.center, f.normal};
    switch (a.entity) {
      case EntityKind::kThread: rel.arguments.push_back(solver::Entity::MakeThread(b, axis, f.width)); break;
      case EntityKind::kPoint: rel.arguments.push_back(solver::Entity::MakePoint(b, f.center)); break;
      case EntityKind::kAxis: rel.arguments.push_back(solver::Entity::MakeAxis(b, axis)); break;
      case EntityKind::kPlane:
        rel.arguments.push_back(solver::Entity::MakePlane(b, kinematics::Plane{f.center, f.normal}));
        break;
    }
  }
  try {
    problem_.AddRelation(std::move(rel));
  } catch (const solver::InvalidArgument& e) {
    throw InvalidInput(r.location, e.what());
  }
}

}  // namespace tenon::assembly
