#pragma once
// The random problems of the solver's benchmarks, shared with the tests so
// that both draw the same instances from the same seeds: chains, trees,
// rings and grids of rigid bodies, consistent by construction (every joint
// read off true poses), their starts perturbed from the truth, and the
// harness's own check of the relations at returned poses. The encoding is
// described at the top of slvs_compare.cpp.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "tenon/solver/solve.hpp"

namespace tenon::bench {

using Eigen::Vector2d;
using Eigen::Vector3d;
using kinematics::Pose;
using solver::Entity;
using solver::Predicate;
using solver::Problem;
using solver::Relation;

enum class Variant { kFull, kUnder, kRedundant, kConflict };
inline const char* VariantName(Variant v) {
  switch (v) {
    case Variant::kFull: return "full";
    case Variant::kUnder: return "under";
    case Variant::kRedundant: return "redundant";
    case Variant::kConflict: return "conflict";
  }
  return "?";
}

struct Noise {
  const char* name;
  double angle;
  double length;
};
// "xlarge" is the loop families' worst case: a radian and a link length.
inline const Noise kNoises[] = {{"small", 0.01, 0.01}, {"medium", 0.3, 0.1}, {"large", 1.0, 0.3}, {"xlarge", 1.0, 1.0}};
constexpr int kNumNoises = 4;

// One relation of the shared problem, in body-frame 2D coordinates (z = 0).
struct Rel {
  enum Kind { kCoincident, kParallel, kPlaneDist, kDistance } kind;
  int child = 0;   // body of the first argument
  int parent = 0;  // body of the second argument
  Vector2d p = Vector2d::Zero();   // coincident/distance/plane: on child
  Vector2d q = Vector2d::Zero();   // coincident/distance: on parent
  Vector2d p2 = Vector2d::Zero();  // parallel: segment p -> p2 on child
  Vector2d q2 = Vector2d::Zero();  // parallel: segment q -> q2 on parent
  double value = 0.0;  // plane: height above parent z = 0 plane; distance: distance
};

struct Chain {
  int n = 0;
  std::vector<Pose> truth, start;
  std::vector<Rel> rels;
  std::vector<int> known_dof;      // per body
  int known_total_dof = 0;
  std::vector<int> planted_conflict;   // sorted relation indices
  std::vector<int> planted_redundant;  // sorted relation indices
  bool check_dof = true;               // known_dof is known (not for hinged loops)
  bool check_redundant = true;         // planted_redundant is the whole redundant set (not for loops)
};

inline Vector3d P3(const Vector2d& v) { return Vector3d(v.x(), v.y(), 0.0); }

// Starting poses: the true world poses of bodies 1 to n - 1, each turned
// by an angle uniform in [0, noise.angle] about a random axis and moved by
// up to noise.length (uniform in the ball).
inline void PerturbStarts(Chain* c, const Noise& noise, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  c->start = c->truth;
  for (int k = 1; k < c->n; ++k) {
    Pose& s = c->start[static_cast<std::size_t>(k)];
    Vector3d w(g(rng), g(rng), g(rng));
    s.linear() = Eigen::AngleAxisd(noise.angle * u01(rng), w.normalized()).toRotationMatrix() * s.linear();
    Vector3d t(g(rng), g(rng), g(rng));
    s.translation() += noise.length * std::cbrt(u01(rng)) * t.normalized();
  }
}

inline Chain MakeChain(int n, Variant variant, const Noise& noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(n));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Chain c;
  c.n = n;
  c.truth.assign(static_cast<std::size_t>(n), Pose::Identity());
  const int mid = std::max(1, n / 2);
  int par_mid = -1, coinc_mid = -1;
  for (int k = 1; k < n; ++k) {
    const Vector2d a(0.3 * u(rng), 0.3 * u(rng));
    Vector2d b;
    do { b = Vector2d(u(rng), u(rng)); } while (b.norm() < 0.5);
    const double alpha = M_PI * u(rng), beta = M_PI * u(rng);
    const Vector2d L(std::cos(alpha), std::sin(alpha)), M(std::cos(beta), std::sin(beta));
    const double psi = (0.2 + 0.6 * u01(rng)) * (u(rng) < 0 ? -1.0 : 1.0);
    Pose parent_T_child = Pose::Identity();
    parent_T_child.linear() = (Eigen::AngleAxisd(psi, P3(M)) * Eigen::AngleAxisd(beta - alpha, Vector3d::UnitZ()))
                                  .toRotationMatrix();
    parent_T_child.translation() = P3(b) - parent_T_child.linear() * P3(a);
    c.truth[static_cast<std::size_t>(k)] = c.truth[static_cast<std::size_t>(k - 1)] * parent_T_child;
    // Key point: away from the line L through a (so the tilt lifts it) and
    // from a, so the key is well conditioned.
    Vector2d r;
    do { r = Vector2d(0.6 * u(rng), 0.6 * u(rng)); } while (std::abs((r - a).x() * L.y() - (r - a).y() * L.x()) < 0.25);
    const Vector3d r_in_parent = parent_T_child * P3(r);

    Rel coinc{Rel::kCoincident, k, k - 1, a, b, Vector2d::Zero(), Vector2d::Zero(), 0.0};
    Rel par{Rel::kParallel, k, k - 1, a, b, a + L, b + M, 0.0};
    Rel key{Rel::kPlaneDist, k, k - 1, r, Vector2d::Zero(), Vector2d::Zero(), Vector2d::Zero(), r_in_parent.z()};
    if (k == mid) coinc_mid = static_cast<int>(c.rels.size());
    c.rels.push_back(coinc);
    if (k == mid) par_mid = static_cast<int>(c.rels.size());
    c.rels.push_back(par);
    if (!(variant == Variant::kUnder && k == mid)) c.rels.push_back(key);
    if (k == mid && variant == Variant::kRedundant) {
      c.planted_redundant = {par_mid, static_cast<int>(c.rels.size())};
      c.rels.push_back(par);
    }
    if (k == mid && variant == Variant::kConflict) {
      const double d = (r_in_parent - P3(b)).norm();
      c.planted_conflict = {coinc_mid, static_cast<int>(c.rels.size())};
      c.rels.push_back(Rel{Rel::kDistance, k, k - 1, r, b, Vector2d::Zero(), Vector2d::Zero(), d + 0.3});
    }
  }
  c.known_dof.assign(static_cast<std::size_t>(n), 0);
  if (variant == Variant::kUnder) {
    for (int k = mid; k < n; ++k) c.known_dof[static_cast<std::size_t>(k)] = 1;
    c.known_total_dof = 1;
  }
  PerturbStarts(&c, noise, rng);
  return c;
}

// Families beyond chains. Truth poses first, then every joint read off the
// true relative pose of its two bodies, so the problem is consistent by
// construction: the joint point a lies on the line where the child's and the
// parent's z = 0 planes meet (so both ends are planar points, as SolveSpace's
// encoding needs), the parallel lines run along that line, and a welded joint
// adds a key point off it at its true height over the parent's plane. A hinged
// joint (coincident + parallel) leaves the rotation about that line free.
//   tree   body k on a random earlier body           welded: DOF 0; hinged: min(depth, 6)
//   ring   body k on k - 1, and body 0 on body n - 1 (n joints, one cycle)
//   grid   side x side bodies, each joined to its right and lower neighbours
// Variant conflict: + distance(key, parent's joint point) = true + 0.3 on the
// joint into body n / 2 (welded joints): the pair {coincident, distance} is
// the smallest conflict. Loop starts: noise on the true world poses as for chains.
enum class Family { kChain, kTree, kRing, kGrid };
enum class Joint { kWelded, kHinged };

inline Pose RandomTurn(std::mt19937_64& rng, double angle) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Vector3d w(g(rng), g(rng), g(rng));
  return Pose(Eigen::AngleAxisd(angle, w.normalized()));
}

// True poses of a ring of n bodies around a circle of circumference n,
// each turned and moved a little off it (body 0 exactly on it).
inline std::vector<Pose> RingTruth(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Pose> truth;
  const double radius = n / (2.0 * M_PI);
  for (int k = 0; k < n; ++k) {
    const double theta = 2.0 * M_PI * k / n;
    Pose p = Pose(Eigen::AngleAxisd(theta, Vector3d::UnitZ()));
    p.translation() = Vector3d(radius * std::cos(theta), radius * std::sin(theta), 0.0);
    if (k > 0) {
      p = p * RandomTurn(rng, 0.3 + 0.4 * u01(rng));
      p.translation() += 0.2 * Vector3d(u(rng), u(rng), u(rng));
    }
    truth.push_back(p);
  }
  return truth;
}

// The joints (child, parent) of a ring: body k on k - 1, body 0 on n - 1.
inline std::vector<std::pair<int, int>> RingEdges(int n) {
  std::vector<std::pair<int, int>> edges;
  for (int k = 1; k < n; ++k) edges.emplace_back(k, k - 1);
  edges.emplace_back(0, n - 1);
  return edges;
}

// True poses of side x side bodies on a unit grid, each turned and moved a
// little off it (body 0 exactly on it).
inline std::vector<Pose> GridTruth(int side, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Pose> truth;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      Pose p = Pose::Identity();
      if (i + j > 0) {
        p = RandomTurn(rng, 0.3 + 0.4 * u01(rng));
        p.translation() = 0.2 * Vector3d(u(rng), u(rng), u(rng));
      }
      p.translation() += Vector3d(j, i, 0.0);
      truth.push_back(p);
    }
  }
  return truth;
}

// The joints (child, parent) of a grid: each body on its left and upper
// neighbours.
inline std::vector<std::pair<int, int>> GridEdges(int side) {
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      if (j > 0) edges.emplace_back(i * side + j, i * side + j - 1);
      if (i > 0) edges.emplace_back(i * side + j, (i - 1) * side + j);
    }
  }
  return edges;
}

inline Chain MakeFamily(Family family, Joint joint, int n, Variant variant, const Noise& noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(n) * 7919ULL + static_cast<std::uint64_t>(family));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Chain c;
  std::vector<std::pair<int, int>> edges;  // (child, parent)
  std::vector<int> depth;
  if (family == Family::kTree) {
    c.n = n;
    c.truth.assign(static_cast<std::size_t>(n), Pose::Identity());
    depth.assign(static_cast<std::size_t>(n), 0);
    for (int k = 1; k < n; ++k) {
      const int parent = std::uniform_int_distribution<int>(0, k - 1)(rng);
      Pose step = RandomTurn(rng, 0.3 + 0.5 * u01(rng));
      step.translation() = Vector3d(u(rng), u(rng), u(rng)).normalized();
      c.truth[static_cast<std::size_t>(k)] = c.truth[static_cast<std::size_t>(parent)] * step;
      depth[static_cast<std::size_t>(k)] = depth[static_cast<std::size_t>(parent)] + 1;
      edges.emplace_back(k, parent);
    }
  } else if (family == Family::kRing) {
    c.n = n;
    c.truth = RingTruth(n, rng);
    edges = RingEdges(n);
  } else {  // grid, n = side
    c.n = n * n;
    c.truth = GridTruth(n, rng);
    edges = GridEdges(n);
  }
  const int conflict_child = std::max(1, c.n / 2);
  for (const auto& [child, parent] : edges) {
    const Pose parent_T_child =
        c.truth[static_cast<std::size_t>(parent)].inverse() * c.truth[static_cast<std::size_t>(child)];
    // The line where the child's z = 0 plane meets the parent's, in the child frame.
    const Vector3d n_parent = parent_T_child.linear().transpose() * Vector3d::UnitZ();
    Vector3d dir = Vector3d::UnitZ().cross(n_parent).normalized();
    // A point on it: z = 0 and n_parent . (x - x0) = 0 where x0 maps to the parent's origin.
    const Vector3d x0 = parent_T_child.inverse().translation();
    const Vector3d in_plane = Vector3d::UnitZ().cross(dir);  // in z = 0, normal to dir
    const double t = n_parent.dot(x0) / n_parent.dot(in_plane);
    Vector3d a = t * in_plane + 0.3 * u(rng) * dir;
    a.z() = 0.0;
    const Vector3d b3 = parent_T_child * a;
    const Vector3d m3 = parent_T_child.linear() * dir;
    const Vector2d a2(a.x(), a.y()), b2(b3.x(), b3.y()), l2(dir.x(), dir.y()), m2(m3.x(), m3.y());
    const int coinc = static_cast<int>(c.rels.size());
    c.rels.push_back(Rel{Rel::kCoincident, child, parent, a2, b2, Vector2d::Zero(), Vector2d::Zero(), 0.0});
    c.rels.push_back(Rel{Rel::kParallel, child, parent, a2, b2, a2 + l2, b2 + m2, 0.0});
    if (joint == Joint::kWelded) {
      Vector2d r;
      do { r = a2 + Vector2d(0.6 * u(rng), 0.6 * u(rng)); } while (std::abs((r - a2).x() * l2.y() - (r - a2).y() * l2.x()) < 0.25);
      const Vector3d r_in_parent = parent_T_child * P3(r);
      c.rels.push_back(Rel{Rel::kPlaneDist, child, parent, r, Vector2d::Zero(), Vector2d::Zero(), Vector2d::Zero(),
                           r_in_parent.z()});
      if (variant == Variant::kConflict && child == conflict_child && c.planted_conflict.empty()) {
        const double d = (r_in_parent - P3(b2)).norm();
        c.planted_conflict = {coinc, static_cast<int>(c.rels.size())};
        c.rels.push_back(Rel{Rel::kDistance, child, parent, r, b2, Vector2d::Zero(), Vector2d::Zero(), d + 0.3});
      }
    }
  }
  c.known_dof.assign(static_cast<std::size_t>(c.n), 0);
  c.check_redundant = false;
  if (joint == Joint::kHinged) {
    if (family == Family::kTree) {
      for (int k = 0; k < c.n; ++k) c.known_dof[static_cast<std::size_t>(k)] = std::min(6, depth[static_cast<std::size_t>(k)]);
    } else {
      c.check_dof = false;
    }
  }
  PerturbStarts(&c, noise, rng);
  return c;
}

// The size a relation is judged at, as docs/solve-status.md and
// `RelationSolution::satisfied` define it: the largest of its entity points
// (body frames) and its value, at least 1% of the median of the problem's
// relation sizes. The relations of the loop families reach 11.5 (a joint
// point far along the line where two nearly parallel planes meet), so a
// tolerance of 1e-6 in absolute units would hold them to a tenth of what
// the solver documents, and the smallest ones to more than it.
inline std::vector<double> JudgeSizes(const Chain& c) {
  std::vector<double> sizes;
  for (const Rel& r : c.rels) sizes.push_back(std::max({r.p.norm(), r.q.norm(), std::abs(r.value)}));
  std::vector<double> nonzero;
  for (double x : sizes) {
    if (x > 0.0) nonzero.push_back(x);
  }
  if (nonzero.empty()) return std::vector<double>(sizes.size(), 1.0);
  std::nth_element(nonzero.begin(), nonzero.begin() + static_cast<std::ptrdiff_t>(nonzero.size() / 2), nonzero.end());
  const double floor = 0.01 * nonzero[nonzero.size() / 2];
  for (double& x : sizes) x = std::max(x, floor);
  return sizes;
}

// The harness's own check of the shared relations at given poses: the worst
// relation's error in length units (an angle times the lever it acts over,
// the larger of the relation's size and the distance between its points)
// divided by the size it is judged at. "Converged" is this below 1e-6, the
// solver's documented tolerance.
inline double MaxRelativeError(const Chain& c, const std::vector<Pose>& pose) {
  const std::vector<double> sizes = JudgeSizes(c);
  double worst = 0.0;
  for (std::size_t i = 0; i < c.rels.size(); ++i) {
    const Rel& r = c.rels[i];
    const Pose& C = pose[static_cast<std::size_t>(r.child)];
    const Pose& P = pose[static_cast<std::size_t>(r.parent)];
    double error = 0.0;
    switch (r.kind) {
      case Rel::kCoincident: error = (C * P3(r.p) - P * P3(r.q)).norm(); break;
      case Rel::kParallel: {
        const Vector3d dl = (C.linear() * P3(r.p2 - r.p)).normalized();
        const Vector3d dm = (P.linear() * P3(r.q2 - r.q)).normalized();
        const double lever = std::max(sizes[i], (C * P3(r.p) - P * P3(r.q)).norm());
        error = dl.cross(dm).norm() * lever;
        break;
      }
      case Rel::kPlaneDist:
        error = std::abs((P.linear() * Vector3d::UnitZ()).dot(C * P3(r.p) - P.translation()) - r.value);
        break;
      case Rel::kDistance: error = std::abs((C * P3(r.p) - P * P3(r.q)).norm() - r.value); break;
    }
    if (!std::isfinite(error)) return INFINITY;
    worst = std::max(worst, error / sizes[i]);
  }
  return worst;
}

inline Problem ToTenon(const Chain& c) {
  Problem p;
  for (int i = 0; i < c.n; ++i) p.AddBody("b" + std::to_string(i), c.start[static_cast<std::size_t>(i)], i == 0);
  for (const Rel& r : c.rels) {
    Relation t;
    switch (r.kind) {
      case Rel::kCoincident:
        t.kind = Predicate::kCoincident;
        t.arguments = {Entity::MakePoint(r.child, P3(r.p)), Entity::MakePoint(r.parent, P3(r.q))};
        break;
      case Rel::kParallel:
        t.kind = Predicate::kParallel;
        t.arguments = {Entity::MakeAxis(r.child, {P3(r.p), P3(r.p2 - r.p)}),
                       Entity::MakeAxis(r.parent, {P3(r.q), P3(r.q2 - r.q)})};
        break;
      case Rel::kPlaneDist:
        t.kind = Predicate::kOnPlane;
        t.arguments = {Entity::MakePoint(r.child, P3(r.p)),
                       Entity::MakePlane(r.parent, {Vector3d::Zero(), Vector3d::UnitZ()})};
        t.offset = r.value;
        break;
      case Rel::kDistance:
        t.kind = Predicate::kDistance;
        t.arguments = {Entity::MakePoint(r.child, P3(r.p)), Entity::MakePoint(r.parent, P3(r.q))};
        t.value = r.value;
        break;
    }
    p.AddRelation(t);
  }
  return p;
}

}  // namespace tenon::bench
