// Solve: known answers for degrees of freedom, redundancy, conflicts,
// robustness to bad starting poses, alternatives and determinism.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tenon/solver/solve.hpp"

namespace tenon::solver {
namespace {

using kinematics::Axis;
using kinematics::Plane;
using kinematics::Pose;
using Eigen::Vector3d;

const Vector3d kX = Vector3d::UnitX();
const Vector3d kY = Vector3d::UnitY();
const Vector3d kZ = Vector3d::UnitZ();

Pose MakePose(const Vector3d& t, double angle = 0.0, const Vector3d& axis = kZ) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  p.translation() = t;
  return p;
}

// Small problem builder: each call adds one relation and returns its index.
struct Builder {
  Problem p;
  int Add(Predicate kind, std::vector<Entity> args, const std::string& label, std::optional<double> offset = {},
          std::optional<double> value = {}) {
    Relation r;
    r.kind = kind;
    r.arguments = std::move(args);
    r.label = label;
    r.offset = offset;
    r.value = value;
    return p.AddRelation(r);
  }
  // Part's bottom face (origin, -z) against the plane `top` of `base`.
  int Against(int part, int base, const Plane& top = {}, std::optional<double> offset = {},
              const std::string& label = "against") {
    return Add(Predicate::kAgainst, {Entity::MakePlane(part, {Vector3d::Zero(), -kZ}), Entity::MakePlane(base, top)},
               label, offset);
  }
  // Part's axis (origin, -z) opposed to `hole` of `base`.
  int Opposed(int part, int base, const Axis& hole = {}, const std::string& label = "opposed") {
    return Add(Predicate::kOpposed, {Entity::MakeAxis(part, {Vector3d::Zero(), -kZ}), Entity::MakeAxis(base, hole)},
               label);
  }
};

// The free motions of a body, by kind.
int CountKind(const BodySolution& b, MotionKind kind) {
  int n = 0;
  for (const FreeMotion& m : b.free_motions) n += m.kind == kind ? 1 : 0;
  return n;
}

void ExpectAllSatisfied(const Summary& s) {
  ASSERT_EQ(s.status, SolveStatus::kSolved) << s.message;
  for (std::size_t r = 0; r < s.relations.size(); ++r) {
    EXPECT_TRUE(s.relations[r].satisfied) << "relation " << r << " residual " << s.relations[r].residual;
  }
  // Every degree of freedom is named.
  for (const BodySolution& b : s.bodies) {
    if (b.dof >= 0) {
      EXPECT_EQ(b.free_motions.size(), static_cast<std::size_t>(b.dof)) << b.name;
    }
  }
}

TEST(Solve, AgainstAloneLeavesThree) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", MakePose({0.3, 0.2, 1.0}, 0.2, Vector3d(1, 1, 0)));
  b.Against(part, base);
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  const BodySolution& ps = s.bodies[static_cast<std::size_t>(part)];
  EXPECT_EQ(ps.dof, 3);
  EXPECT_EQ(CountKind(ps, MotionKind::kTranslation), 2);
  EXPECT_EQ(CountKind(ps, MotionKind::kRotation), 1);
  for (const FreeMotion& m : ps.free_motions) {
    if (m.kind == MotionKind::kTranslation) {
      EXPECT_NEAR(m.direction.dot(kZ), 0.0, 1e-6) << m.description;
    } else {
      EXPECT_EQ(m.kind, MotionKind::kRotation) << m.description;
      EXPECT_NEAR(std::abs(m.direction.dot(kZ)), 1.0, 1e-6) << m.description;
    }
  }
  // The bottom face lies on z = 0 facing down.
  EXPECT_NEAR(ps.world_T_body.translation().z(), 0.0, 1e-6);
  EXPECT_NEAR((ps.world_T_body.linear() * -kZ).dot(-kZ), 1.0, 1e-9);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(base)].dof, 0);
  EXPECT_TRUE(s.redundant.empty());
}

TEST(Solve, OpposedAxesAloneLeaveTwo) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", MakePose({0.5, -0.4, 2.0}, 0.3, kX));
  b.Opposed(part, base, Axis{Vector3d(1, 1, 0), kZ});
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  const BodySolution& ps = s.bodies[static_cast<std::size_t>(part)];
  EXPECT_EQ(ps.dof, 2);
  EXPECT_EQ(CountKind(ps, MotionKind::kTranslation), 1);
  EXPECT_EQ(CountKind(ps, MotionKind::kRotation), 1);
  EXPECT_NEAR(ps.world_T_body.translation().x(), 1.0, 1e-6);
  EXPECT_NEAR(ps.world_T_body.translation().y(), 1.0, 1e-6);
}

TEST(Solve, AgainstPlusOpposedLeavesRotationAboutTheAxis) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", MakePose({0.9, 1.3, 0.5}, 0.4, kY));
  b.Against(part, base, Plane{Vector3d(0, 0, 0.25), kZ});
  b.Opposed(part, base, Axis{Vector3d(1, 1, 0), kZ});
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  const BodySolution& ps = s.bodies[static_cast<std::size_t>(part)];
  ASSERT_EQ(ps.dof, 1);
  ASSERT_EQ(ps.free_motions.size(), 1u);
  const FreeMotion& m = ps.free_motions[0];
  EXPECT_EQ(m.kind, MotionKind::kRotation) << m.description;
  EXPECT_NEAR(std::abs(m.direction.dot(kZ)), 1.0, 1e-9);
  EXPECT_NEAR(m.point.x(), 1.0, 1e-6) << m.description;
  EXPECT_NEAR(m.point.y(), 1.0, 1e-6) << m.description;
  EXPECT_NEAR(ps.world_T_body.translation().z(), 0.25, 1e-6);
  EXPECT_TRUE(s.redundant.empty());
}

TEST(Solve, CoincidentLeavesThreeRotations) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", MakePose({2, 0, 0}));
  b.Add(Predicate::kCoincident,
        {Entity::MakePoint(part, Vector3d(0.5, 0, 0)), Entity::MakePoint(base, Vector3d(0, 1, 0))}, "ball joint");
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  const BodySolution& ps = s.bodies[static_cast<std::size_t>(part)];
  EXPECT_EQ(ps.dof, 3);
  EXPECT_EQ(CountKind(ps, MotionKind::kRotation), 3);
  for (const FreeMotion& m : ps.free_motions) {
    EXPECT_NEAR((m.point - Vector3d(0, 1, 0)).cross(m.direction).norm(), 0.0, 1e-6) << m.description;
  }
}

// Against + opposed + a point of the part in a plane through the axis: no
// freedom left, nothing redundant.
Builder FullyConstrained(const Pose& start) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", start);
  b.Against(part, base);
  b.Opposed(part, base);
  b.Add(Predicate::kOnPlane, {Entity::MakePoint(part, Vector3d(1, 0, 0)), Entity::MakePlane(base, {Vector3d::Zero(), kY})},
        "key in slot");
  return b;
}

TEST(Solve, FullyConstrainedLeavesZero) {
  const Builder b = FullyConstrained(MakePose({0.2, 0.1, 0.3}, 0.3, kZ));
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  EXPECT_EQ(s.bodies[1].dof, 0);
  EXPECT_TRUE(s.bodies[1].free_motions.empty());
  EXPECT_TRUE(s.redundant.empty());
  EXPECT_NEAR(std::abs((s.bodies[1].world_T_body.linear() * kX).dot(kX)), 1.0, 1e-6);
}

TEST(Solve, BadInitialPoseStillSolves) {
  const Builder b = FullyConstrained(MakePose({3.0, -2.0, 4.0}, 170.0 * M_PI / 180.0, kX));
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  EXPECT_NEAR(s.bodies[1].world_T_body.translation().norm(), 0.0, 1e-6);
  EXPECT_EQ(s.bodies[1].dof, 0);
}

// Upside down exactly, the against and opposed residuals are stationary in
// the rotation (n1 + n2 = 2n, its gradient n1 x n2 = 0): Levenberg-Marquardt
// from the given pose cannot turn the part over. The half turns of the
// body-by-body placement do, within the one start; without the placement
// the perturbed starts must.
TEST(Solve, ExactlyUpsideDownStartIsRescuedByTheHalfTurnsOrTheOtherStarts) {
  const Builder b = FullyConstrained(MakePose({0.0, 0.0, 2.0}, M_PI, kX));
  SolverOptions one;
  one.num_starts = 1;
  one.place_sequentially = false;
  // No start converges, but a solution exists: undecided, not inconsistent,
  // and the message names what was left unsatisfied.
  const Summary stuck = Solve(b.p, one);
  EXPECT_EQ(stuck.status, SolveStatus::kUndecided);
  EXPECT_TRUE(stuck.conflicts.empty());
  EXPECT_FALSE(stuck.unsatisfied.empty());
  EXPECT_NE(stuck.message.find("undecided: relations #"), std::string::npos) << stuck.message;
  EXPECT_STREQ(SolveStatusName(stuck.status), "undecided");
  SolverOptions starts;
  starts.place_sequentially = false;
  for (const SolverOptions& o : {starts, SolverOptions{}}) {
    const Summary s = Solve(b.p, o);
    ExpectAllSatisfied(s);
    EXPECT_NEAR((s.bodies[1].world_T_body.linear() * kZ).dot(kZ), 1.0, 1e-6);
  }
  one.place_sequentially = true;
  const Summary placed = Solve(b.p, one);
  ExpectAllSatisfied(placed);
  EXPECT_NEAR((placed.bodies[1].world_T_body.linear() * kZ).dot(kZ), 1.0, 1e-6);
}

TEST(Solve, FlippableKeyReportsTwoAlternativesAndHonoursTheChoice) {
  const Builder b = FullyConstrained(MakePose({0.1, 0.1, 0.1}, 0.2, kZ));
  SolverOptions o;
  o.num_starts = 12;
  const Summary first = Solve(b.p, o);
  ExpectAllSatisfied(first);
  ASSERT_EQ(first.alternatives.size(), 2u);
  EXPECT_EQ(first.alternatives[0].index, 0);
  EXPECT_EQ(first.alternatives[1].index, 1);
  EXPECT_NE(first.alternatives[1].label.find("part rotated 180.0 deg"), std::string::npos)
      << first.alternatives[1].label;
  // Alternative 0 is the one reached from the given pose: key at +x.
  EXPECT_NEAR((first.bodies[1].world_T_body.linear() * kX).dot(kX), 1.0, 1e-6);
  o.alternative = 1;
  const Summary second = Solve(b.p, o);
  ExpectAllSatisfied(second);
  EXPECT_NEAR((second.bodies[1].world_T_body.linear() * kX).dot(kX), -1.0, 1e-6);
}

TEST(Solve, ChainKeepsKnownFreedom) {
  // base -> b1 hinged on the base's axis at the origin -> b2 hinged on an
  // axis of b1 one unit off b1's axis: b1 keeps 1, b2 keeps 2 (its own hinge
  // and being carried round b1's).
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int b1 = b.p.AddBody("b1", MakePose({0.1, 0.0, 0.2}));
  const int b2 = b.p.AddBody("b2", MakePose({1.0, 0.1, 1.3}));
  b.Against(b1, base);
  b.Opposed(b1, base);
  b.Against(b2, b1, Plane{Vector3d(0, 0, 1), kZ});
  b.Opposed(b2, b1, Axis{Vector3d(1, 0, 1), kZ});
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(b1)].dof, 1);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(b2)].dof, 2);
  EXPECT_EQ(s.num_components, 1);
  EXPECT_TRUE(s.redundant.empty());
}

TEST(Solve, LoopKeepsKnownFreedom) {
  // base - b1 - b2 - base: b1 hinged on the base axis; b2 sits against b1's
  // top and is also on the base axis. Each keeps its rotation about the axis.
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int b1 = b.p.AddBody("b1", MakePose({0.1, -0.1, 0.2}));
  const int b2 = b.p.AddBody("b2", MakePose({0.0, 0.2, 1.4}, 0.5, kZ));
  b.Against(b1, base);
  b.Opposed(b1, base);
  b.Against(b2, b1, Plane{Vector3d(0, 0, 1), kZ});
  b.Opposed(b2, base, Axis{Vector3d(0, 0, 0), kZ});
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(b1)].dof, 1);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(b2)].dof, 1);
  EXPECT_NEAR(s.bodies[static_cast<std::size_t>(b2)].world_T_body.translation().z(), 1.0, 1e-6);
}

TEST(Solve, RepeatedRelationIsReportedRedundant) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", MakePose({0.3, 0.3, 0.7}, 0.1, kX));
  b.Against(part, base, {}, {}, "against once");
  b.Opposed(part, base);
  b.Against(part, base, {}, {}, "against again");
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  EXPECT_EQ(s.redundant, (std::vector<int>{0, 2}));
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(part)].dof, 1);
}

TEST(Solve, IncompatibleOffsetsAreInconsistentWithExactlyTheConflictingPair) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", MakePose({0.1, 0.1, 0.5}));
  const int other = b.p.AddBody("other", MakePose({5, 0, 0}));
  b.Add(Predicate::kCoincident, {Entity::MakePoint(other, Vector3d::Zero()), Entity::MakePoint(base, Vector3d(5, 0, 0))},
        "other at 5");
  b.Against(part, base, {}, 0.0, "flush");
  b.Opposed(part, base);
  b.Against(part, base, {}, 1.0, "gap of 1");
  const Summary s = Solve(b.p);
  EXPECT_EQ(s.status, SolveStatus::kInconsistent);
  EXPECT_EQ(s.conflicts, (std::vector<int>{1, 3}));
  EXPECT_NE(s.message.find("'flush'"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("'gap of 1'"), std::string::npos) << s.message;
  EXPECT_TRUE(s.relations[0].satisfied);
  EXPECT_FALSE(s.relations[1].satisfied && s.relations[3].satisfied);
}

// A coincident point and a distance between the same two rigid sides:
// with |r - a| = 1 on one side and |s - b| = 0.5 on the other, the distance
// |r - s| can be anything from 0.5 to 1.5 while a and b coincide. Inside, it
// is solved; outside, the pair is the conflict (distances that cannot add
// up, between two moving bodies, and between a moving body and two fixed
// ones, the world's side).
TEST(Solve, ACoincidentPointAndADistanceConflictExactlyWhenTheyCannotAddUp) {
  for (bool world : {false, true}) {
    for (double d : {0.2, 0.7, 1.2, 1.8}) {
      Builder b;
      const int base = b.p.AddBody("base", Pose::Identity(), true);
      const int post = world ? b.p.AddBody("post", MakePose({3, 0, 0}), true)
                             : b.p.AddBody("post", MakePose({0.2, 0.1, 1.0}, 0.4, kX));
      const int part = b.p.AddBody("part", MakePose({1.5, 0.3, 0.2}, 0.3, kZ));
      if (!world) {
        b.Add(Predicate::kCoincident, {Entity::MakePoint(post, Vector3d::Zero()), Entity::MakePoint(base, Vector3d(0, 0, 1))},
              "post on base");
      }
      // a on the part meets b (on the base, or on the post); r on the part, s on the post.
      const int side_b = world ? base : post;
      const Vector3d b_point = world ? Vector3d(2.5, 0, 0) : Vector3d(0.5, 0, 0);
      const Vector3d s_point = world ? Vector3d(0, 0, 0) : Vector3d(0.5, 0.5, 0);  // 0.5 from b either way
      const int coincident = b.Add(Predicate::kCoincident, {Entity::MakePoint(part, Vector3d::Zero()),
                                                            Entity::MakePoint(side_b, b_point)}, "a at b");
      const int distance = b.Add(Predicate::kDistance, {Entity::MakePoint(part, Vector3d(0.6, 0.8, 0)),
                                                        Entity::MakePoint(post, s_point)}, "r from s", {}, d);
      const Summary s = Solve(b.p);
      const std::string what = std::string(world ? "two fixed bodies" : "two moving bodies") + ", d " + std::to_string(d);
      if (d > 0.5 && d < 1.5) {
        ExpectAllSatisfied(s);
      } else {
        EXPECT_EQ(s.status, SolveStatus::kInconsistent) << what << ": " << s.message;
        EXPECT_EQ(s.conflicts, (std::vector<int>{coincident, distance})) << what << ": " << s.message;
      }
    }
  }
}

TEST(Solve, OpposedAndAlignedOnTheSameAxesConflict) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int part = b.p.AddBody("part", MakePose({0.1, 0.1, 0.5}));
  b.Opposed(part, base, {}, "opposed");
  b.Add(Predicate::kAligned, {Entity::MakeAxis(part, {Vector3d::Zero(), -kZ}), Entity::MakeAxis(base, {})},
        "aligned");
  const Summary s = Solve(b.p);
  EXPECT_EQ(s.status, SolveStatus::kInconsistent);
  EXPECT_EQ(s.conflicts, (std::vector<int>{0, 1}));
}

// `links` hinged bodies stacked on the fixed b0, all on one axis: body k
// against the top of body k - 1 and on its axis, relations 2k - 2 and
// 2k - 1. The against and the opposed both hold the axis direction, so the
// rows outnumber the rank and nothing is redundant.
Builder HingeChain(int links) {
  Builder b;
  int prev = b.p.AddBody("b0", Pose::Identity(), true);
  for (int k = 1; k <= links; ++k) {
    const int body = b.p.AddBody("b" + std::to_string(k), MakePose({0.05, 0.0, 1.0 * k + 0.1}));
    b.Against(body, prev, Plane{Vector3d(0, 0, k == 1 ? 0.0 : 1.0), kZ});
    b.Opposed(body, prev, Axis{Vector3d(0, 0, k == 1 ? 0.0 : 1.0), kZ});
    prev = body;
  }
  return b;
}

// `links` bodies after the fixed b0, each held to the last by a coincident
// point, parallel lines and a key point at a height above the last's plane
// (relations 3k - 3, 3k - 2 and 3k - 1 for body k), every link tilted so
// that the chain winds through space (the chains of
// benchmarks/solver/slvs_compare.cpp). Fully constrained, nothing redundant.
// Each body starts turned by `turn` radians about a random axis and moved by
// up to `shift` from its true pose.
Builder WindingChain(int links, std::uint64_t seed, double turn = 0.005, double shift = 0.005) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Builder b;
  std::vector<int> bodies = {b.p.AddBody("b0", Pose::Identity(), true)};
  Pose world_T_prev = Pose::Identity();
  for (int k = 1; k <= links; ++k) {
    const Vector3d a(0.3 * u(rng), 0.3 * u(rng), 0), at(u(rng), u(rng), 0);
    const double alpha = M_PI * u(rng), beta = M_PI * u(rng), psi = 0.2 + 0.6 * std::abs(u(rng));
    const Vector3d l(std::cos(alpha), std::sin(alpha), 0), m(std::cos(beta), std::sin(beta), 0);
    Pose prev_T_body = Pose::Identity();
    prev_T_body.linear() = (Eigen::AngleAxisd(psi, m) * Eigen::AngleAxisd(beta - alpha, kZ)).toRotationMatrix();
    prev_T_body.translation() = at - prev_T_body.linear() * a;
    const Pose world_T_body = world_T_prev * prev_T_body;
    const Vector3d axis(u(rng), u(rng), u(rng));
    const Vector3d offset(shift * u(rng), shift * u(rng), shift * u(rng));
    const int body = b.p.AddBody("b" + std::to_string(k), world_T_body * MakePose(offset, turn, axis));
    const int prev = bodies.back();
    // The key stands off the line of the parallel pair, or it would not
    // hold the turn about that line.
    Vector3d key;
    do key = Vector3d(0.6 * u(rng), 0.6 * u(rng), 0);
    while (std::abs((key - a).x() * l.y() - (key - a).y() * l.x()) < 0.25);
    b.Add(Predicate::kCoincident, {Entity::MakePoint(body, a), Entity::MakePoint(prev, at)}, "joint");
    b.Add(Predicate::kParallel, {Entity::MakeAxis(body, {a, l}), Entity::MakeAxis(prev, {at, m})}, "lines");
    b.Add(Predicate::kOnPlane, {Entity::MakePoint(body, key), Entity::MakePlane(prev, {Vector3d::Zero(), kZ})}, "key",
          (prev_T_body * key).z());
    bodies.push_back(body);
    world_T_prev = world_T_body;
  }
  return b;
}

TEST(Solve, ConflictDeepInALongChainIsFoundExactly) {
  // One extra against of body 31 on body 30, with a different offset, conflicts.
  Builder b = HingeChain(40);
  const int bad = b.Against(31, 30, Plane{Vector3d(0, 0, 1.0), kZ}, 0.5, "bad gap");
  const Summary s = Solve(b.p);
  EXPECT_EQ(s.status, SolveStatus::kInconsistent);
  EXPECT_EQ(s.conflicts, (std::vector<int>{60, bad}));
}

// 300 bodies, so the sparse rank test decides; the shifted inverse of the
// sparse test once called dozens of the keys redundant here.
TEST(Solve, LongFullyConstrainedChainHasNoRedundantRelation) {
  const Builder b = WindingChain(299, 20261214);
  SolverOptions options;
  options.num_starts = 1;
  const Summary s = Solve(b.p, options);
  ASSERT_EQ(s.status, SolveStatus::kSolved) << s.message;
  for (const BodySolution& body : s.bodies) EXPECT_EQ(body.dof, 0) << body.name;
  EXPECT_TRUE(s.redundant.empty()) << s.redundant.size() << " relations called redundant, the first "
                                   << (s.redundant.empty() ? -1 : s.redundant[0]);
}

// Two and a half radians off at every one of 200 links, in one start.
TEST(Solve, LongChainFarFromItsSolutionSolvesInOneStart) {
  const Builder b = WindingChain(199, 20261214, 2.5, 0.5);
  SolverOptions options;
  options.num_starts = 1;
  const Summary s = Solve(b.p, options);
  ExpectAllSatisfied(s);
  for (const BodySolution& body : s.bodies) EXPECT_EQ(body.dof, 0) << body.name;
  EXPECT_TRUE(s.redundant.empty());
}

// Thirty parts stacked, each held like `FullyConstrained` on the one below,
// and each given exactly upside down: a stationary point of the descent over
// the whole stack. Placed one at a time, each part is turned over by its
// half turns.
TEST(Solve, StackOfUpsideDownPartsIsTurnedOverBodyByBody) {
  Builder b;
  int prev = b.p.AddBody("p0", Pose::Identity(), true);
  for (int k = 1; k <= 30; ++k) {
    const int part = b.p.AddBody("p" + std::to_string(k), MakePose({0.0, 0.0, 1.0 * k}, M_PI, kX));
    const Vector3d top(0, 0, k == 1 ? 0.0 : 1.0);
    b.Against(part, prev, Plane{top, kZ});
    b.Opposed(part, prev, Axis{top, kZ});
    b.Add(Predicate::kOnPlane, {Entity::MakePoint(part, Vector3d(1, 0, 0)), Entity::MakePlane(prev, {top, kY})},
          "key in slot");
    prev = part;
  }
  SolverOptions options;
  options.num_starts = 1;
  options.place_sequentially = false;
  EXPECT_EQ(Solve(b.p, options).status, SolveStatus::kUndecided);  // stuck, yet consistent
  options.place_sequentially = true;
  const Summary s = Solve(b.p, options);
  ExpectAllSatisfied(s);
  for (std::size_t k = 1; k < s.bodies.size(); ++k) {
    EXPECT_EQ(s.bodies[k].dof, 0);
    EXPECT_NEAR((s.bodies[k].world_T_body.linear() * kZ).dot(kZ), 1.0, 1e-6) << s.bodies[k].name;
  }
}

// A loop the placement cannot close by itself: b1 is placed first, turned
// far round its hinge, and b2 must then meet both b1 and the base; the
// descent over both bodies closes it.
TEST(Solve, LoopFarFromItsSolutionIsClosedByTheJointDescent) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int b1 = b.p.AddBody("b1", MakePose({0.4, -0.3, 0.6}, 2.0, Vector3d(0.2, 0.3, 1)));
  const int b2 = b.p.AddBody("b2", MakePose({-0.5, 0.7, 2.0}, 1.5, Vector3d(0, 1, 1)));
  b.Against(b1, base);
  b.Opposed(b1, base);
  b.Against(b2, b1, Plane{Vector3d(0, 0, 1), kZ});
  b.Opposed(b2, b1, Axis{Vector3d(1, 0, 1), kZ});
  b.Add(Predicate::kOnPlane, {Entity::MakePoint(b2, Vector3d(0, 0, 0)), Entity::MakePlane(base, {Vector3d::Zero(), kY})},
        "b2 on the base's xz plane");
  SolverOptions options;
  options.num_starts = 1;
  const Summary s = Solve(b.p, options);
  ExpectAllSatisfied(s);
  EXPECT_NEAR(std::abs(s.bodies[static_cast<std::size_t>(b2)].world_T_body.translation().y()), 0.0, 1e-6);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(b1)].dof, 0);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(b2)].dof, 1);
}

TEST(Solve, EngagedThreadsKeepRotationAndTravel) {
  Builder b;
  const int nut = b.p.AddBody("nut", Pose::Identity(), true);
  const int bolt = b.p.AddBody("bolt", MakePose({0.1, 0.0, 0.5}, 0.1, kX));
  b.Add(Predicate::kEngaged,
        {Entity::MakeThread(bolt, {Vector3d::Zero(), -kZ}, 2.0), Entity::MakeThread(nut, {Vector3d::Zero(), kZ}, 1.0)},
        "bolt in nut");
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(bolt)].dof, 2);
}

TEST(Solve, DisjointThreadsAreBroughtTogether) {
  Builder b;
  const int nut = b.p.AddBody("nut", Pose::Identity(), true);
  const int bolt = b.p.AddBody("bolt", MakePose({0.0, 0.0, 5.0}));
  b.Add(Predicate::kEngaged,
        {Entity::MakeThread(bolt, {Vector3d::Zero(), -kZ}, 1.0), Entity::MakeThread(nut, {Vector3d::Zero(), kZ}, 1.0)},
        "bolt in nut");
  const Summary s = Solve(b.p);
  ExpectAllSatisfied(s);
  // The bolt band [z, z + 1] meets the nut band [-1, 0].
  const double z = s.bodies[static_cast<std::size_t>(bolt)].world_T_body.translation().z();
  EXPECT_LE(z, 1e-6);
  EXPECT_GE(z, -2.0 - 1e-6);
}

TEST(Solve, UnrelatedBodyKeepsSixAndFixedRelationMismatchIsAConflict) {
  Builder b;
  const int a = b.p.AddBody("a", Pose::Identity(), true);
  const int c = b.p.AddBody("c", MakePose({1, 0, 0}), true);
  const int free_body = b.p.AddBody("free", MakePose({0, 3, 0}));
  b.Add(Predicate::kCoincident, {Entity::MakePoint(a, Vector3d::Zero()), Entity::MakePoint(c, Vector3d::Zero())},
        "fixed apart");
  const Summary s = Solve(b.p);
  EXPECT_EQ(s.status, SolveStatus::kInconsistent);
  EXPECT_EQ(s.conflicts, (std::vector<int>{0}));
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(free_body)].dof, 6);
  EXPECT_EQ(s.bodies[static_cast<std::size_t>(free_body)].free_motions.size(), 6u);
}

TEST(Solve, IsDeterministic) {
  const Builder b = FullyConstrained(MakePose({3.0, -2.0, 4.0}, 2.0, Vector3d(1, 2, 3)));
  const Summary s1 = Solve(b.p);
  const Summary s2 = Solve(b.p);
  ASSERT_EQ(s1.bodies.size(), s2.bodies.size());
  for (std::size_t i = 0; i < s1.bodies.size(); ++i) {
    EXPECT_EQ(s1.bodies[i].world_T_body.matrix(), s2.bodies[i].world_T_body.matrix());
  }
  for (std::size_t r = 0; r < s1.relations.size(); ++r) EXPECT_EQ(s1.relations[r].residual, s2.relations[r].residual);
}

TEST(Solve, DofDoesNotDependOnTheUnitOfLength) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    Builder b;
    const int base = b.p.AddBody("base", Pose::Identity(), true);
    const int part = b.p.AddBody("part", MakePose(scale * Vector3d(0.9, 1.3, 0.5), 0.4, kY));
    b.Against(part, base, Plane{scale * Vector3d(0, 0, 0.25), kZ});
    b.Opposed(part, base, Axis{scale * Vector3d(1, 1, 0), kZ});
    b.Add(Predicate::kDistance,
          {Entity::MakePoint(part, scale * Vector3d(2, 0, 0)), Entity::MakePoint(base, scale * Vector3d(3, 3, 0.25))},
          "reach", {}, scale * std::sqrt(5.0));
    const Summary s = Solve(b.p);
    ExpectAllSatisfied(s);
    EXPECT_EQ(s.bodies[static_cast<std::size_t>(part)].dof, 0) << "scale " << scale;
    EXPECT_NEAR(s.characteristic_length, scale * Vector3d(3, 3, 0.25).norm(), 1e-9 * scale);  // largest entity point
  }
}

TEST(Solve, SparseRankTestAgreesWithDense) {
  // A chain of hinges whose every second body also floats (against only):
  // the sparse null-space path must count what the dense one counts.
  Builder b;
  int prev = b.p.AddBody("b0", Pose::Identity(), true);
  for (int k = 1; k <= 12; ++k) {
    const int body = b.p.AddBody("b" + std::to_string(k), MakePose({0.02 * k, 0.0, 1.0 * k}, 0.05, kX));
    b.Against(body, prev, Plane{Vector3d(0, 0, k == 1 ? 0.0 : 1.0), kZ});
    if (k % 2 == 0) b.Opposed(body, prev, Axis{Vector3d(0.5, 0, k == 1 ? 0.0 : 1.0), kZ});
    prev = body;
  }
  // A repeated against (redundant with relation 0) and a perpendicular that
  // only restates what the two against relations of body 2 already imply.
  const int again = b.Against(1, 0, Plane{Vector3d(0, 0, 0), kZ}, {}, "again");
  const int implied = b.Add(Predicate::kParallel,
                            {Entity::MakeAxis(2, {Vector3d::Zero(), kZ}), Entity::MakeAxis(0, {Vector3d::Zero(), kZ})},
                            "implied parallel");
  SolverOptions dense;
  SolverOptions sparse;
  sparse.max_dense_columns = 6;
  SolverOptions sparse_no_redundancy = sparse;
  sparse_no_redundancy.sparse_redundancy = false;
  const Summary sd = Solve(b.p, dense);
  const Summary ss = Solve(b.p, sparse);
  const Summary sn = Solve(b.p, sparse_no_redundancy);
  ExpectAllSatisfied(sd);
  ExpectAllSatisfied(ss);
  EXPECT_TRUE(sd.diagnosis_complete);
  EXPECT_TRUE(ss.diagnosis_complete);
  EXPECT_FALSE(sn.diagnosis_complete);
  EXPECT_TRUE(sn.redundant.empty());
  for (std::size_t i = 0; i < sd.bodies.size(); ++i) {
    EXPECT_EQ(sd.bodies[i].dof, ss.bodies[i].dof) << sd.bodies[i].name;
    EXPECT_EQ(sd.bodies[i].free_motions.size(), ss.bodies[i].free_motions.size()) << sd.bodies[i].name;
  }
  EXPECT_EQ(sd.bodies[1].dof, 3);
  EXPECT_GE(sd.bodies[12].dof, 3);
  EXPECT_EQ(sd.redundant, (std::vector<int>{0, again, implied}));
  EXPECT_EQ(ss.redundant, sd.redundant);
}

// The sparse redundancy test (the free motions' columns dropped, then a
// selected inverse of the rest) against the dense SVD on long chains, with
// and without a relation repeated half way along (the copy and the original
// are then the redundant pair). The hinge chain keeps a free turn per body;
// both have more rows than rank (an axis's cross product is three rows for
// two constraints), so the per-relation test runs.
TEST(Solve, SparseRedundancyAgreesWithDenseOnLongChains) {
  struct Chain {
    std::string name;
    Builder builder;
    int repeated;  // a relation of body 40
  };
  const std::vector<Chain> chains = {{"hinges", HingeChain(80), 2 * 39},
                                     {"winding", WindingChain(80, 20261215), 3 * 39 + 2}};
  for (const Chain& chain : chains) {
    for (bool repeat : {false, true}) {
      Builder b = chain.builder;
      std::vector<int> expected;
      if (repeat) {
        Relation copy = b.p.relations()[static_cast<std::size_t>(chain.repeated)];
        copy.label = "repeated";
        expected = {chain.repeated, b.p.AddRelation(copy)};
      }
      SolverOptions dense;
      dense.num_starts = 1;
      dense.max_dense_columns = 100000;
      SolverOptions sparse = dense;
      sparse.max_dense_columns = 12;
      const Summary sd = Solve(b.p, dense);
      const Summary ss = Solve(b.p, sparse);
      const std::string what = chain.name + (repeat ? " with a repeat" : "");
      ASSERT_EQ(sd.status, SolveStatus::kSolved) << what << ": " << sd.message;
      ASSERT_EQ(ss.status, SolveStatus::kSolved) << what << ": " << ss.message;
      EXPECT_TRUE(ss.diagnosis_complete) << what;
      EXPECT_EQ(sd.redundant, expected) << what;
      EXPECT_EQ(ss.redundant, sd.redundant) << what;
      for (std::size_t i = 0; i < sd.bodies.size(); ++i) {
        EXPECT_EQ(ss.bodies[i].dof, sd.bodies[i].dof) << what << ", " << sd.bodies[i].name;
      }
    }
  }
}

// Regression: in a stack of bodies each merely against the one below, the
// Jacobian columns of the free motions are rounding noise (1e-19), which
// column scaling once blew up into spurious freedom.
TEST(Solve, StackOfAgainstKeepsThreeEachDenseAndSparse) {
  for (int n : {3, 30}) {
    Builder b;
    int prev = b.p.AddBody("b0", Pose::Identity(), true);
    for (int k = 1; k < n; ++k) {
      const int body = b.p.AddBody("b" + std::to_string(k), MakePose({0.01 * k, 0.0, k + 0.1}));
      b.Against(body, prev, Plane{Vector3d(0, 0, k == 1 ? 0.0 : 1.0), kZ});
      prev = body;
    }
    for (int columns : {100000, 6}) {
      SolverOptions o;
      o.max_dense_columns = columns;
      const Summary s = Solve(b.p, o);
      ExpectAllSatisfied(s);
      for (int k = 1; k < n; ++k) {
        const BodySolution& bs = s.bodies[static_cast<std::size_t>(k)];
        EXPECT_EQ(bs.dof, 3) << bs.name << " of " << n << ", max_dense_columns " << columns;
        EXPECT_EQ(CountKind(bs, MotionKind::kTranslation), 2) << bs.name;
        EXPECT_NEAR(bs.world_T_body.translation().z(), k - 1.0, 1e-6) << bs.name;
      }
    }
  }
}

TEST(Solve, EmptyProblemIsSolved) {
  Problem p;
  const Summary s = Solve(p);
  EXPECT_EQ(s.status, SolveStatus::kSolved);
  EXPECT_TRUE(s.relations.empty());
  EXPECT_STREQ(SolveStatusName(s.status), "solved");
}

// A closed loop of welded bodies, consistent by construction: body 0 fixed,
// link k joins body k to body k + 1 (mod n) by a coincident point, parallel
// lines in the bodies' z = 0 planes and a key point at its true height over
// the parent's plane. `parallel` admits both directions and the key two
// tilts, so every link has four branches, and only the true ones (or other
// combinations that happen to close) close the loop. Starts are the true
// poses turned by up to `angle` and moved by up to `shift`.
struct Loop {
  Problem p;
  std::vector<Pose> truth;
};

Loop WeldedRing(int n, std::uint64_t seed, double angle, double shift) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Loop loop;
  loop.truth.push_back(Pose::Identity());
  struct Link {
    Vector3d a, b, l, m, r;
    double h;
  };
  std::vector<Link> links;
  auto make_link = [&](const Pose& parent_T_child) {
    Link k;
    k.a = Vector3d(0.3 * u(rng), 0.3 * u(rng), 0);
    k.b = parent_T_child * k.a;
    const double alpha = M_PI * u(rng);
    k.l = Vector3d(std::cos(alpha), std::sin(alpha), 0);
    k.m = parent_T_child.linear() * k.l;
    do {
      k.r = Vector3d(0.6 * u(rng), 0.6 * u(rng), 0);
    } while ((k.r - k.a).cross(k.l).norm() < 0.25);
    k.h = (parent_T_child * k.r).z();
    return k;
  };
  for (int i = 1; i < n; ++i) {
    // A ring: body i turned 2 pi / n about z from body i - 1 and tilted a little.
    Pose step = MakePose(Vector3d(1.0, 0.2 * u(rng), 0.2 * u(rng)), 2 * M_PI / n + 0.1 * u(rng), kZ);
    step.linear() = step.linear() * Eigen::AngleAxisd(0.3 * u(rng), kX).toRotationMatrix();
    loop.truth.push_back(loop.truth.back() * step);
  }
  for (int i = 0; i < n; ++i) {
    const int parent = i, child = (i + 1) % n;
    links.push_back(make_link(loop.truth[static_cast<std::size_t>(parent)].inverse() *
                              loop.truth[static_cast<std::size_t>(child)]));
  }
  for (int i = 0; i < n; ++i) {
    Pose start = loop.truth[static_cast<std::size_t>(i)];
    if (i > 0) {
      const Vector3d axis(u(rng), u(rng), u(rng));
      start.linear() = Eigen::AngleAxisd(angle * u01(rng), axis.normalized()).toRotationMatrix() * start.linear();
      const Vector3d t(u(rng), u(rng), u(rng));
      start.translation() += shift * u01(rng) * t.normalized();
    }
    loop.p.AddBody("b" + std::to_string(i), start, i == 0);
  }
  for (int i = 0; i < n; ++i) {
    const int parent = i, child = (i + 1) % n;
    const Link& k = links[static_cast<std::size_t>(i)];
    Relation c;
    c.kind = Predicate::kCoincident;
    c.arguments = {Entity::MakePoint(child, k.a), Entity::MakePoint(parent, k.b)};
    loop.p.AddRelation(c);
    Relation par;
    par.kind = Predicate::kParallel;
    par.arguments = {Entity::MakeAxis(child, {k.a, k.l}), Entity::MakeAxis(parent, {k.b, k.m})};
    loop.p.AddRelation(par);
    Relation key;
    key.kind = Predicate::kOnPlane;
    key.arguments = {Entity::MakePoint(child, k.r), Entity::MakePlane(parent, {Vector3d::Zero(), kZ})};
    key.offset = k.h;
    loop.p.AddRelation(key);
  }
  return loop;
}

// The old body-by-body placement ignored the loop-closing relations and kept
// whichever branch each joint reached, so from starts a radian off a ring
// was left open and reported inconsistent. The branch search closes it.
TEST(Solve, WeldedRingFromPoorStartsCloses) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Loop loop = WeldedRing(16, seed, 1.0, 1.0);
    SolverOptions one;
    one.num_starts = 1;
    const Summary s = Solve(loop.p, one);
    EXPECT_NE(s.status, SolveStatus::kInconsistent) << "seed " << seed << ": " << s.message;
    if (s.IsSolved()) {
      ++solved;
      for (const RelationSolution& r : s.relations) EXPECT_TRUE(r.satisfied);
    }
  }
  EXPECT_EQ(solved, 6);
}

// Two 5 mm plates stacked between fixed faces 12 mm apart cannot fit; a
// tilt of 1e-7 rad over a slide of millions of millimetres makes every
// residual tiny, which used to read as solved. Judged in length units at
// the returned poses, the slide does not pass.
TEST(Solve, PlatesThatCannotFitAreNotSolvedBySliding) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int lower = b.p.AddBody("lower", MakePose({0, 1, 0}));
  const int upper = b.p.AddBody("upper", MakePose({0, 7, 0}));
  auto plane = [](int body, double y, const Vector3d& n) { return Entity::MakePlane(body, {Vector3d(0, y, 0), n}); };
  b.Add(Predicate::kAgainst, {plane(lower, 0, -kY), plane(base, 0, kY)}, "lower on floor");
  b.Add(Predicate::kAgainst, {plane(upper, 0, -kY), plane(lower, 5, kY)}, "upper on lower");
  b.Add(Predicate::kAgainst, {plane(base, 12, -kY), plane(upper, 5, kY)}, "ceiling on upper");
  const Summary s = Solve(b.p);
  EXPECT_FALSE(s.IsSolved()) << s.bodies[1].world_T_body.translation().transpose();
  EXPECT_FALSE(s.unsatisfied.empty() && s.conflicts.empty());
  double worst = 0.0;
  for (const RelationSolution& r : s.relations) worst = std::max(worst, r.length_error);
  EXPECT_GT(worst, 1e-3);  // the 2 mm shows, in millimetres
}

// A hole centre at 1e308: its squares overflow, which used to make the
// characteristic length infinite and every residual zero, so a relation
// 1 apart read as satisfied and redundant.
TEST(Solve, HoleAtTheEndOfTheDoublesIsNeverSatisfied) {
  Builder b;
  const int base = b.p.AddBody("base", Pose::Identity(), true);
  const int wall = b.p.AddBody("wall", Pose::Identity(), true);
  const int peg = b.p.AddBody("peg", MakePose({0, 0, 1}));
  b.Add(Predicate::kCoincident, {Entity::MakePoint(peg, Vector3d::Zero()), Entity::MakePoint(base, Vector3d(1e308, 0, 0))},
        "to the far hole");
  b.Add(Predicate::kCoincident, {Entity::MakePoint(peg, Vector3d::Zero()), Entity::MakePoint(base, Vector3d::Zero())},
        "to the near hole");
  const int apart = b.Add(Predicate::kCoincident, {Entity::MakePoint(base, Vector3d(1, 0, 0)),
                                                      Entity::MakePoint(wall, Vector3d::Zero())}, "fixed, 1 apart");
  const Summary s = Solve(b.p);
  EXPECT_FALSE(s.IsSolved());
  EXPECT_FALSE(s.relations[0].satisfied);
  EXPECT_FALSE(s.relations[static_cast<std::size_t>(apart)].satisfied);
  EXPECT_TRUE(s.redundant.empty());
  EXPECT_EQ(s.status, SolveStatus::kInconsistent);  // the fixed pair can never move: evidence enough
}

}  // namespace
}  // namespace tenon::solver
