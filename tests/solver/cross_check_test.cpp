// Property test over random consistent problems: the dense-SVD and the
// sparse (inertia + inverse iteration) rank tests must agree on every body's
// degrees of freedom, and the relations built to hold at random true poses
// must be found consistent.

#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tenon/solver/solve.hpp"

namespace tenon::solver {
namespace {

using kinematics::Pose;
using Eigen::Vector3d;

Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Pose RandomPose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(3.0 * u(rng), RandomUnit(rng)).toRotationMatrix();
  p.translation() = spread * Vector3d(u(rng), u(rng), u(rng));
  return p;
}

Pose Perturbed(const Pose& p, std::mt19937_64& rng) {
  Pose q = p;
  q.linear() = Eigen::AngleAxisd(0.05, RandomUnit(rng)).toRotationMatrix() * q.linear();
  q.translation() += 0.05 * RandomUnit(rng);
  return q;
}

// A relation of a random kind between bodies a and b that holds at the true
// poses `truth`, with entities expressed in the body frames.
Relation RandomHoldingRelation(int a, int b, const std::vector<Pose>& truth, std::mt19937_64& rng, int index) {
  std::uniform_int_distribution<int> pick(0, 8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Pose& ta = truth[static_cast<std::size_t>(a)];
  const Pose& tb = truth[static_cast<std::size_t>(b)];
  const Vector3d x = ta.translation() + Vector3d(u(rng), u(rng), u(rng));  // world point near a
  const Vector3d d = RandomUnit(rng);
  const Vector3d perp = d.cross(RandomUnit(rng)).normalized();
  auto axis = [](int body, const Pose& t, const Vector3d& p, const Vector3d& dir) {
    return Entity::MakeAxis(body, {t.inverse() * p, t.linear().transpose() * dir});
  };
  auto plane = [](int body, const Pose& t, const Vector3d& p, const Vector3d& n) {
    return Entity::MakePlane(body, {t.inverse() * p, t.linear().transpose() * n});
  };
  auto point = [](int body, const Pose& t, const Vector3d& p) { return Entity::MakePoint(body, t.inverse() * p); };
  Relation r;
  r.label = "random #" + std::to_string(index);
  switch (pick(rng)) {
    case 0:
      r.kind = Predicate::kOpposed;
      r.arguments = {axis(a, ta, x, d), axis(b, tb, x + u(rng) * d, -d)};
      break;
    case 1:
      r.kind = Predicate::kAligned;
      r.arguments = {axis(a, ta, x, d), axis(b, tb, x + u(rng) * d, d)};
      break;
    case 2:
      r.kind = Predicate::kParallel;
      r.arguments = {axis(a, ta, x, d), axis(b, tb, x + perp, -d)};
      break;
    case 3:
      r.kind = Predicate::kPerpendicular;
      r.arguments = {axis(a, ta, x, d), axis(b, tb, x + d, perp)};
      break;
    case 4:
      r.kind = Predicate::kCoincident;
      r.arguments = {point(a, ta, x), point(b, tb, x)};
      break;
    case 5:
      r.kind = Predicate::kOnLine;
      r.arguments = {point(a, ta, x + u(rng) * d), axis(b, tb, x, d)};
      break;
    case 6:
      r.kind = Predicate::kAgainst;
      r.offset = 0.1;
      r.arguments = {plane(a, ta, x + 0.1 * d, -d), plane(b, tb, x + perp, d)};
      break;
    case 7:
      r.kind = Predicate::kCoplanar;
      r.arguments = {plane(a, ta, x, d), plane(b, tb, x + perp, d)};
      break;
    default:
      r.kind = Predicate::kDistance;
      r.value = 0.8;
      r.arguments = {point(a, ta, x), point(b, tb, x + 0.8 * d)};
      break;
  }
  return r;
}

/// A random consistent problem: 2 to `max_bodies` bodies, body 0 fixed, the
/// others started near their true poses, and between `min_relations` (0:
/// one a body) and three a body relations that hold at the truth. Each
/// relation joins body 1 + k % (n - 1) to another, so the graph is connected.
std::pair<Problem, std::vector<Pose>> RandomConsistentProblem(std::mt19937_64& rng, int max_bodies, int min_relations) {
  std::uniform_int_distribution<int> bodies_count(2, max_bodies);
  const int nb = bodies_count(rng);
  std::vector<Pose> truth;
  Problem p;
  for (int i = 0; i < nb; ++i) {
    truth.push_back(i == 0 ? Pose::Identity() : RandomPose(rng, 2.0));
    p.AddBody("b" + std::to_string(i), i == 0 ? truth.back() : Perturbed(truth.back(), rng), i == 0);
  }
  std::uniform_int_distribution<int> relations_count(min_relations > 0 ? min_relations : nb, 3 * nb);
  const int nr = relations_count(rng);
  for (int k = 0; k < nr; ++k) {
    std::uniform_int_distribution<int> other(0, nb - 1);
    const int a = 1 + k % (nb - 1);
    int b = other(rng);
    if (b == a) b = (a + 1) % nb;
    p.AddRelation(RandomHoldingRelation(a, b, truth, rng, k));
  }
  return {std::move(p), std::move(truth)};
}

TEST(CrossCheck, DenseAndSparseRankTestsAgreeOnRandomConsistentProblems) {
  std::mt19937_64 rng(2024);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto [p, truth] = RandomConsistentProblem(rng, 6, 1);
    const int nb = static_cast<int>(truth.size());
    SolverOptions dense;
    dense.num_starts = 1;  // start at the perturbed truth: a generic point of the solution set
    SolverOptions sparse = dense;
    sparse.max_dense_columns = 1;
    const Summary sd = Solve(p, dense);
    const Summary ss = Solve(p, sparse);
    ASSERT_EQ(sd.status, SolveStatus::kSolved) << "trial " << trial << ": " << sd.message;
    ASSERT_EQ(ss.status, SolveStatus::kSolved) << "trial " << trial << ": " << ss.message;
    for (int i = 0; i < nb; ++i) {
      const auto& bd = sd.bodies[static_cast<std::size_t>(i)];
      const auto& bs = ss.bodies[static_cast<std::size_t>(i)];
      // Both runs start from the same poses, so they land on the same point.
      EXPECT_TRUE(bd.world_T_body.isApprox(bs.world_T_body, 1e-9)) << "trial " << trial;
      EXPECT_EQ(bd.dof, bs.dof) << "trial " << trial << " body " << i;
      EXPECT_EQ(bd.free_motions.size(), static_cast<std::size_t>(bd.dof)) << "trial " << trial << " body " << i;
      EXPECT_EQ(bs.free_motions.size(), static_cast<std::size_t>(bs.dof)) << "trial " << trial << " body " << i;
      ++compared;
    }
    EXPECT_EQ(sd.redundant, ss.redundant) << "trial " << trial;
  }
  EXPECT_GT(compared, 100);
}

// A copy of `problem` with only the relations `keep`.
Problem Restricted(const Problem& problem, const std::vector<int>& keep) {
  Problem out;
  for (const Body& b : problem.bodies()) out.AddBody(b.name, b.world_T_body, b.fixed);
  for (int r : keep) out.AddRelation(problem.relations()[static_cast<std::size_t>(r)]);
  return out;
}

// Random consistent problems plus one relation contradicting an existing
// one: the reported conflict must contain the intruder, be inconsistent by
// itself, and become consistent when any one of its relations is dropped.
TEST(CrossCheck, ConflictsAreIrreducibleOnRandomProblems) {
  std::mt19937_64 rng(99);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    auto [p, truth] = RandomConsistentProblem(rng, 5, 0);
    const int nb = static_cast<int>(truth.size());
    // The intruder: two points that the truth keeps 0.5 apart asked to be 0.3
    // apart, next to a relation pinning them at 0.5.
    std::uniform_int_distribution<int> body(1, nb - 1);
    const int a = body(rng);
    const int b = (a + 1) % nb;
    const Vector3d x = truth[static_cast<std::size_t>(a)].translation();
    Relation intruder;
    intruder.kind = Predicate::kDistance;
    intruder.label = "intruder";
    intruder.value = 0.3;
    intruder.arguments = {Entity::MakePoint(a, truth[static_cast<std::size_t>(a)].inverse() * x),
                          Entity::MakePoint(b, truth[static_cast<std::size_t>(b)].inverse() * (x + 0.5 * RandomUnit(rng)))};
    Relation pinned = intruder;  // the same two points pinned at their true distance
    pinned.value = 0.5;
    pinned.label = "pinned";
    p.AddRelation(pinned);
    const int intruder_index = p.AddRelation(intruder);
    const Summary s = Solve(p);
    ASSERT_EQ(s.status, SolveStatus::kInconsistent) << "trial " << trial;
    const std::vector<int>& conflict = s.conflicts;
    EXPECT_NE(std::find(conflict.begin(), conflict.end(), intruder_index), conflict.end()) << "trial " << trial;
    EXPECT_TRUE(std::is_sorted(conflict.begin(), conflict.end()));
    EXPECT_GE(conflict.size(), 2u);
    EXPECT_EQ(Solve(Restricted(p, conflict)).status, SolveStatus::kInconsistent) << "trial " << trial;
    for (std::size_t drop = 0; drop < conflict.size(); ++drop) {
      std::vector<int> rest;
      for (std::size_t i = 0; i < conflict.size(); ++i) {
        if (i != drop) rest.push_back(conflict[i]);
      }
      EXPECT_EQ(Solve(Restricted(p, rest)).status, SolveStatus::kSolved)
          << "trial " << trial << ": conflict minus relation " << conflict[drop] << " is still inconsistent";
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace tenon::solver
