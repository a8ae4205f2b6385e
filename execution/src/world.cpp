// The world state of an execution and its invariant.

#include "tenon/execution/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <optional>

#include <Eigen/Geometry>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/core/text.hpp"

namespace tenon::execution {

std::string ToString(Place place) {
  switch (place) {
    case Place::kBench: return "bench";
    case Place::kHeld: return "held";
    case Place::kEngaged: return "engaged";
    case Place::kMated: return "mated";
    case Place::kTable: return "table";
    case Place::kFixture: return "fixture";
  }
  return "?";
}

namespace {

/// The corners of an object's box, workspace frame.
std::vector<Eigen::Vector3d> Corners(const Object& object, const kinematics::Pose& world_T_object) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector3d h = object.Extents() / 2;
  for (int i = 0; i < 8; ++i)
    out.push_back(world_T_object * Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  return out;
}

}  // namespace

WorldState InitialWorld(const Workspace& ws) {
  WorldState w;
  const std::size_t n = ws.objects.size();
  w.world_T_object.resize(n);
  w.group.resize(n);
  w.place.assign(n, Place::kBench);
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t o = 0; o < n; ++o) {
    w.world_T_object[o] = ws.objects[o].world_T_object;
    w.group[o] = static_cast<int>(o);
    for (const Eigen::Vector3d& c : Corners(ws.objects[o], w.world_T_object[o])) lowest = std::min(lowest, c.z());
  }
  w.table_height = std::isfinite(lowest) ? lowest : 0;
  return w;
}

std::vector<int> Members(const WorldState& world, int group) {
  std::vector<int> m;
  for (std::size_t o = 0; o < world.group.size(); ++o)
    if (world.group[o] == group) m.push_back(static_cast<int>(o));
  return m;
}

bool BoxesInterpenetrate(const Workspace& ws, const WorldState& world, int a, int b, double tolerance) {
  // Separating-axis test of two oriented boxes (Gottschalk, Lin and Manocha,
  // "OBBTree", SIGGRAPH 1996): the boxes, each shrunk by half the tolerance,
  // are disjoint when their projections on one of the 15 candidate axes
  // (3 + 3 face normals, 9 edge cross products) do not overlap.
  const Object& oa = ws.objects[static_cast<std::size_t>(a)];
  const Object& ob = ws.objects[static_cast<std::size_t>(b)];
  const kinematics::Pose& ta = world.world_T_object[static_cast<std::size_t>(a)];
  const kinematics::Pose& tb = world.world_T_object[static_cast<std::size_t>(b)];
  const Eigen::Vector3d ha = (oa.Extents() / 2).array() - tolerance / 2, hb = (ob.Extents() / 2).array() - tolerance / 2;
  if ((ha.array() <= 0).any() || (hb.array() <= 0).any()) return false;
  const Eigen::Matrix3d ra = ta.linear(), rb = tb.linear();
  const Eigen::Vector3d d = tb.translation() - ta.translation();
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(ra.col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(rb.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = ra.col(i).cross(rb.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  for (const Eigen::Vector3d& axis : axes) {
    double pa = 0, pb = 0;
    for (int i = 0; i < 3; ++i) {
      pa += ha[i] * std::abs(ra.col(i).dot(axis));
      pb += hb[i] * std::abs(rb.col(i).dot(axis));
    }
    if (std::abs(d.dot(axis)) >= pa + pb) return false;
  }
  return true;
}

std::vector<std::string> CheckWorld(const Workspace& ws, const WorldState& w, const WorldState& initial) {
  return CheckWorld(ws, w, initial, nullptr);
}

std::vector<std::string> CheckWorld(const Workspace& ws, const WorldState& w, const WorldState& initial,
                                    const assembly::GeometricModel* model) {
  std::vector<std::string> problems;
  const std::size_t n = ws.objects.size();
  if (w.world_T_object.size() != n || w.group.size() != n || w.place.size() != n) {
    problems.push_back("the world does not have one pose, group and place per object");
    return problems;
  }
  const int held_group = w.held >= 0 ? w.group[static_cast<std::size_t>(w.held)] : -1;
  for (std::size_t o = 0; o < n; ++o) {
    const std::string& name = ws.objects[o].name;
    const bool in_hand = w.place[o] == Place::kHeld || w.place[o] == Place::kEngaged;
    if (in_hand != (held_group >= 0 && w.group[o] == held_group))
      problems.push_back(name + " is " + ToString(w.place[o]) + " but the gripper holds " +
                         (w.held >= 0 ? ws.objects[static_cast<std::size_t>(w.held)].name + "'s group" : "nothing"));
    if (in_hand && ws.objects[o].fixed) problems.push_back(name + " is fixed but in the gripper");
    if ((w.place[o] == Place::kEngaged) != (in_hand && w.engaged_with >= 0))
      problems.push_back(name + " is " + ToString(w.place[o]) + " while the gripper's part is " +
                         (w.engaged_with >= 0 ? "engaged" : "free"));
    const auto members = Members(w, w.group[o]);
    if (members.size() > 1 && !in_hand && w.place[o] != Place::kMated)
      problems.push_back(name + " is mated to other parts but its place is " + ToString(w.place[o]));
    if (members.size() == 1 && w.place[o] == Place::kMated) problems.push_back(name + " is mated to nothing");
    if (w.place[o] == Place::kBench && !w.world_T_object[o].isApprox(initial.world_T_object[o], 1e-9))
      problems.push_back(name + " is on the bench but not where the workspace put it");
    if (w.engaged_with >= 0 && w.mating_with != w.engaged_with) problems.push_back("the held part is engaged with a part it is not being mated to");
    if (!w.world_T_object[o].matrix().allFinite()) problems.push_back(name + "'s pose is not finite");
  }
  if (model) {
    // On the solid model: the material two parts share.
    auto state_of = [&](const WorldState& world) {
      assembly::AssemblyState state;
      state.world_T_object = world.world_T_object;
      state.group = world.group;
      state.placed_by.resize(n);
      return state;
    };
    const assembly::AssemblyState now = state_of(w);
    std::optional<assembly::AssemblyState> bench;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        if (w.group[a] == w.group[b]) continue;
        const int ia = static_cast<int>(a), ib = static_cast<int>(b);
        const auto clash = model->FindInterference(now, {ia}, {ib});
        if (!clash) continue;
        if (held_group >= 0 && w.mating_with >= 0 && !w.seat_backoff.isZero() &&
            ((w.group[a] == held_group && w.group[b] == w.group[static_cast<std::size_t>(w.mating_with)]) ||
             (w.group[b] == held_group && w.group[a] == w.group[static_cast<std::size_t>(w.mating_with)]))) {
          // Seated short against a shoulder: clear once backed off as the
          // validator allows.
          assembly::AssemblyState backed = now;
          for (std::size_t o = 0; o < n; ++o)
            if (w.group[o] == held_group) backed.world_T_object[o].pretranslate(w.seat_backoff);
          if (!model->FindInterference(backed, {ia}, {ib})) continue;
        }
        if (!bench) bench = state_of(initial);
        if (model->FindInterference(*bench, {ia}, {ib})) continue;  // so on the bench already
        problems.push_back(ws.objects[a].name + " and " + ws.objects[b].name + " interpenetrate: " +
                           FormatNumber(100 * clash->overlap.fraction) + "% of " + clash->overlap.smaller + "'s volume shared");
      }
  } else {
    // Interpenetration, beyond a tolerance of 1e-6 of the largest part.
    double scale = 0;
    for (const Object& o : ws.objects) scale = std::max(scale, o.size.maxCoeff());
    const double tolerance = 1e-6 * std::max(scale, 1.0);
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) {
        if (w.group[a] == w.group[b]) continue;
        const int ia = static_cast<int>(a), ib = static_cast<int>(b);
        if (held_group >= 0 && w.mating_with >= 0 &&
            ((w.group[a] == held_group && w.group[b] == w.group[static_cast<std::size_t>(w.mating_with)]) ||
             (w.group[b] == held_group && w.group[a] == w.group[static_cast<std::size_t>(w.mating_with)])))
          continue;
        if (BoxesInterpenetrate(ws, initial, ia, ib, tolerance)) continue;  // so on the bench already
        if (BoxesInterpenetrate(ws, w, ia, ib, tolerance))
          problems.push_back(ws.objects[a].name + " and " + ws.objects[b].name + " interpenetrate");
      }
  }
  for (std::size_t i = 0; i < w.consumed.size(); ++i) {
    const FeatureId f = w.consumed[i].first;
    const std::string name = ws.objects[static_cast<std::size_t>(f.object)].name + "." +
                             ws.objects[static_cast<std::size_t>(f.object)].features[static_cast<std::size_t>(f.feature)].name;
    for (std::size_t j = i + 1; j < w.consumed.size(); ++j)
      if (w.consumed[j].first == f) problems.push_back(name + " consumed twice (steps " + std::to_string(w.consumed[i].second) + " and " + std::to_string(w.consumed[j].second) + ")");
    if (std::find(w.occupied.begin(), w.occupied.end(), f) == w.occupied.end())
      problems.push_back(name + " consumed without being used by a step");
  }
  return problems;
}

}  // namespace tenon::execution
