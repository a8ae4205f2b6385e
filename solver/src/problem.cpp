#include "tenon/solver/problem.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "tenon/solver/invalid_argument.hpp"

namespace tenon::solver {
namespace {

// What a predicate accepts at each argument position: the one table.
using Expect = kinematics::ArgumentKind;

std::vector<Expect> Signature(Predicate kind) {
  const kinematics::PredicateTraits& t = kinematics::Traits(kind);
  return {t.arguments.begin(), t.arguments.begin() + t.arity};
}

using kinematics::Accepts;

bool UsesDirection(Expect e, EntityKind k) { return e != Expect::kPoint && k != EntityKind::kPoint; }

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

int Problem::AddBody(std::string name, const kinematics::Pose& world_T_body, bool fixed) {
  const std::string where = "body '" + name + "'";
  if (name.empty()) throw InvalidArgument("body #" + std::to_string(bodies_.size()) + ": name is empty");
  if (FindBody(name) >= 0) throw InvalidArgument(where + ": a body of that name already exists");
  if (!world_T_body.matrix().allFinite()) throw InvalidArgument(where + ": pose has a non-finite entry");
  if (!kinematics::IsRigid(world_T_body.matrix(), 1e-6)) {
    throw InvalidArgument(where + ": pose is not rigid (rotation must be orthonormal with determinant +1)");
  }
  bodies_.push_back({std::move(name), world_T_body, fixed});
  return static_cast<int>(bodies_.size()) - 1;
}

int Problem::FindBody(std::string_view name) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Problem::AddRelation(Relation relation) {
  const int index = static_cast<int>(relations_.size());
  const std::string kind_name(kinematics::ToString(relation.kind));
  if (relation.label.empty()) relation.label = "relation #" + std::to_string(index) + " (" + kind_name + ")";
  const std::string where = "relation '" + relation.label + "'";
  auto fail = [&where](const std::string& what) { throw InvalidArgument(where + ": " + what); };

  const std::vector<Expect> signature = Signature(relation.kind);
  if (signature.empty()) fail("unknown predicate");
  if (relation.arguments.size() != signature.size()) {
    fail(kind_name + " takes " + std::to_string(signature.size()) + " arguments, found " +
         std::to_string(relation.arguments.size()));
  }
  for (std::size_t i = 0; i < signature.size(); ++i) {
    Entity& e = relation.arguments[i];
    const std::string arg = "argument " + std::to_string(i + 1) + " (" + std::string(kinematics::ToString(e.kind)) + ")";
    if (e.body < 0 || e.body >= static_cast<int>(bodies_.size())) {
      fail(arg + ": unknown body index " + std::to_string(e.body));
    }
    if (!Accepts(signature[i], e.kind)) {
      fail(arg + ": " + kind_name + " expects " + std::string(kinematics::ToString(signature[i])) + " here, found " +
           std::string(kinematics::ToString(e.kind)));
    }
    if (!Finite(e.point)) fail(arg + ": point has a non-finite coordinate");
    if (UsesDirection(signature[i], e.kind)) {
      if (!Finite(e.direction)) fail(arg + ": direction has a non-finite coordinate");
      const double n = e.direction.norm();
      if (!(n > 1e-12)) fail(arg + ": direction is zero");
      e.direction /= n;
    }
    if (e.kind == EntityKind::kThread && !(std::isfinite(e.width) && e.width > 0.0)) {
      std::ostringstream found;
      found << e.width;
      fail(arg + ": thread width must be a finite number > 0, found " + found.str());
    }
    // Only the entity the predicate takes is kept: a point where a point is
    // expected, whatever was given.
    if (signature[i] == Expect::kPoint && e.kind != EntityKind::kPoint) {
      e = Entity::MakePoint(e.body, e.point);
    }
  }

  const auto& args = relation.arguments;
  if (relation.kind == Predicate::kColinear) {
    for (int i = 0; i < 2; ++i) {
      if (args[static_cast<std::size_t>(i)].body == args[2].body) {
        fail("point " + std::to_string(i + 1) + " and the axis are on the same body '" +
             bodies_[static_cast<std::size_t>(args[2].body)].name + "'");
      }
    }
  } else if (args[0].body == args[1].body) {
    fail("both arguments are on the same body '" + bodies_[static_cast<std::size_t>(args[0].body)].name +
         "': a relation must join two bodies");
  }

  const bool takes_offset = kinematics::Traits(relation.kind).parameter == kinematics::PredicateParameter::kOffset;
  if (relation.offset) {
    if (!takes_offset) fail(kind_name + " takes no offset (only against, coplanar and on-plane do)");
    if (!std::isfinite(*relation.offset)) fail("offset must be finite");
  }
  if (relation.kind == Predicate::kDistance) {
    if (!relation.value) fail("distance needs a value");
    if (!std::isfinite(*relation.value) || *relation.value < 0.0) {
      std::ostringstream found;
      found << *relation.value;
      fail("distance value must be a finite number >= 0, found " + found.str());
    }
  } else if (relation.value) {
    fail(kind_name + " takes no value (only distance does)");
  }
  relations_.push_back(std::move(relation));
  return index;
}

}  // namespace tenon::solver
