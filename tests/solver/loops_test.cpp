// Closed loops (issue 15): seeded families of rings and grids, consistent
// by construction, started far from their solution. Whatever the solver
// says, it is judged from the poses it returns: a consistent problem is
// never called inconsistent, and "solved" means the relations hold there.

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "solver/loop_families.hpp"
#include "tenon/solver/solve.hpp"

namespace tenon::solver {
namespace {

using Eigen::Vector3d;
using kinematics::Pose;

// One joint between two bodies, in their body frames: a coincident point
// (a on the child, b on the parent), parallel lines through them (l, m),
// and for a welded joint a key point r on the child at height h over the
// parent's z = 0 plane. A hinged joint keeps the rotation about the line.
struct Joint {
  int child = 0, parent = 0;
  Vector3d a, b, l, m, r;
  double h = 0.0;
  bool welded = true;
};

struct Family {
  Problem problem;
  std::vector<Joint> joints;
};

// Joints read off the true relative poses of `edges` (child, parent), so the
// relations hold at `truth`; starts are the true poses turned by up to
// `angle` and moved by up to `shift`; body 0 is fixed.
Family Build(const std::vector<Pose>& truth, const std::vector<std::pair<int, int>>& edges, bool welded,
             double angle, double shift, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  Family f;
  for (const auto& [child, parent] : edges) {
    const Pose parent_T_child = truth[static_cast<std::size_t>(parent)].inverse() * truth[static_cast<std::size_t>(child)];
    Joint j;
    j.child = child;
    j.parent = parent;
    j.welded = welded;
    j.a = Vector3d(0.3 * u(rng), 0.3 * u(rng), 0.0);
    j.b = parent_T_child * j.a;
    const double alpha = M_PI * u(rng);
    j.l = Vector3d(std::cos(alpha), std::sin(alpha), 0.0);
    j.m = parent_T_child.linear() * j.l;
    do {
      j.r = j.a + Vector3d(0.6 * u(rng), 0.6 * u(rng), 0.0);
    } while ((j.r - j.a).cross(j.l).norm() < 0.25);
    j.h = (parent_T_child * j.r).z();
    f.joints.push_back(j);
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    Pose start = truth[i];
    if (i > 0) {
      start.linear() = bench::RandomTurn(rng, angle * u01(rng)).linear() * start.linear();
      start.translation() += shift * u01(rng) * Vector3d(u(rng), u(rng), u(rng)).normalized();
    }
    f.problem.AddBody("b" + std::to_string(i), start, i == 0);
  }
  for (const Joint& j : f.joints) {
    Relation c;
    c.kind = Predicate::kCoincident;
    c.arguments = {Entity::MakePoint(j.child, j.a), Entity::MakePoint(j.parent, j.b)};
    f.problem.AddRelation(c);
    Relation par;
    par.kind = Predicate::kParallel;
    par.arguments = {Entity::MakeAxis(j.child, {j.a, j.l}), Entity::MakeAxis(j.parent, {j.b, j.m})};
    f.problem.AddRelation(par);
    if (j.welded) {
      Relation key;
      key.kind = Predicate::kOnPlane;
      key.arguments = {Entity::MakePoint(j.child, j.r), Entity::MakePlane(j.parent, {Vector3d::Zero(), Vector3d::UnitZ()})};
      key.offset = j.h;
      f.problem.AddRelation(key);
    }
  }
  return f;
}

// A ring of n bodies around a circle (body k on k - 1, body 0 on n - 1).
Family Ring(int n, bool welded, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::vector<Pose> truth = bench::RingTruth(n, rng);
  return Build(truth, bench::RingEdges(n), welded, 1.0, 1.0, rng);
}

// side x side bodies, each joined to its right and lower neighbours.
Family Grid(int side, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::vector<Pose> truth = bench::GridTruth(side, rng);
  return Build(truth, bench::GridEdges(side), true, 1.0, 1.0, rng);
}

// The worst error of the joints at the returned poses, computed here from
// the joints' definition (not from the solver's residuals).
double WorstJointError(const Family& f, const Summary& s) {
  double worst = 0.0;
  for (const Joint& j : f.joints) {
    const Pose& c = s.bodies[static_cast<std::size_t>(j.child)].world_T_body;
    const Pose& p = s.bodies[static_cast<std::size_t>(j.parent)].world_T_body;
    worst = std::max(worst, (c * j.a - p * j.b).norm());
    worst = std::max(worst, (c.linear() * j.l).cross(p.linear() * j.m).norm());
    if (j.welded) {
      worst = std::max(worst, std::abs((p.linear() * Vector3d::UnitZ()).dot(c * j.r - p.translation()) - j.h));
    }
    if (!std::isfinite(worst)) return HUGE_VAL;
  }
  return worst;
}

struct Tally {
  int runs = 0, converged = 0;
  std::string open;  // the runs that did not converge
};

// Solves `f`, checks the honesty of the answer against the poses, and
// counts a run as converged when the joints hold there.
void Check(const Family& f, const SolverOptions& options, const std::string& what, Tally* tally) {
  const Summary s = Solve(f.problem, options);
  const double worst = WorstJointError(f, s);
  const bool holds = worst < 1e-6;
  ++tally->runs;
  tally->converged += holds;
  if (!holds) tally->open += " [" + what + ": " + SolveStatusName(s.status) + "]";
  EXPECT_NE(s.status, SolveStatus::kInconsistent) << what << ": a consistent problem called inconsistent: " << s.message;
  EXPECT_EQ(s.IsSolved(), holds) << what << ": status " << SolveStatusName(s.status) << ", worst joint error " << worst;
  if (!s.IsSolved()) {
    EXPECT_FALSE(s.unsatisfied.empty()) << what;
  }
}

// The benchmark's instances (benchmarks/solver/loop_families.hpp, as
// `tenon_solver_slvs_compare --family grid --joint hinged --noise xlarge`
// draws them), seed for seed, judged by the harness's own check.
void CheckHarness(const bench::Chain& c, const SolverOptions& options, const std::string& what, Tally* tally) {
  const Summary s = Solve(bench::ToTenon(c), options);
  std::vector<Pose> poses;
  for (const auto& b : s.bodies) poses.push_back(b.world_T_body);
  const bool holds = bench::MaxRelativeError(c, poses) < 1e-6;
  ++tally->runs;
  tally->converged += holds;
  if (!holds) tally->open += " [" + what + ": " + SolveStatusName(s.status) + "]";
  EXPECT_NE(s.status, SolveStatus::kInconsistent) << what << ": a consistent problem called inconsistent: " << s.message;
  EXPECT_EQ(s.IsSolved(), holds) << what << ": status " << SolveStatusName(s.status);
  if (!s.IsSolved()) {
    EXPECT_FALSE(s.unsatisfied.empty()) << what;
  }
}

bench::Chain HarnessHingedGrid(int side, std::uint64_t seed) {
  return bench::MakeFamily(bench::Family::kGrid, bench::Joint::kHinged, side, bench::Variant::kFull,
                           bench::kNoises[3], seed);
}

bench::Chain HarnessWeldedRing(int n, std::uint64_t seed) {
  return bench::MakeFamily(bench::Family::kRing, bench::Joint::kWelded, n, bench::Variant::kFull, bench::kNoises[3],
                           seed);
}

// The welded ring of 300 of the benchmark's seed 8 and its hinged 30 x 30
// grid of seed 19 (one start) are solved with a coincident point off by
// 1.15e-6 (a relation of size 1.42: 0.81 of its tolerance) and 1.47e-6
// (size 11.5: 0.13 of it). The harness held every relation to 1e-6 in
// absolute units and called both "solved but not converged"; it now judges
// each at its own size, as docs/solve-status.md defines "solved", and the
// two agree.
TEST(Loops, SolvedMeansEveryRelationHoldsAtItsOwnSize) {
  SolverOptions one;
  one.num_starts = 1;
  Tally tally;
  CheckHarness(HarnessWeldedRing(300, 8), one, "welded ring 300 seed 8", &tally);
  CheckHarness(HarnessHingedGrid(30, 19), one, "hinged grid 30 seed 19", &tally);
  EXPECT_EQ(tally.converged, tally.runs) << tally.open;
}

// The welded ring of 300 of the benchmark's seed 17 (one start) was left
// undecided: one joint's true branch (0.92 rad from the one nearest its
// start) was never reached by the eight starts of the branch search, and
// the ring's closure spread over every joint. Now a search whose joints'
// branches are discrete is made again with more starts, and it closes.
TEST(Loops, WeldedRingOfTheBenchmarkSeed17ClosesThroughItsDiscreteBranches) {
  SolverOptions one;
  one.num_starts = 1;
  const bench::Chain ring = HarnessWeldedRing(300, 17);
  const Summary s = Solve(bench::ToTenon(ring), one);
  std::vector<Pose> poses;
  for (const auto& b : s.bodies) poses.push_back(b.world_T_body);
  EXPECT_EQ(s.status, SolveStatus::kSolved) << s.message;
  EXPECT_LT(bench::MaxRelativeError(ring, poses), 1e-6);
}

// The hinged 10 x 10 grid of the benchmark's seed 11 (one start) was called
// inconsistent: a "conflict" of 7 relations on the four bodies of one square
// (three hinges and a coincident point) that the evidence search, 8 starts
// over both directions of every parallel, failed to satisfy, although a
// solution of the whole grid exists. Seed 3 was called so once each branch
// of the parallels was searched on its own (its four bodies' square again):
// now only a conflict on one relative pose is called inconsistent.
TEST(Loops, HingedGridsOfTheBenchmarkSeeds11And3AreNotCalledInconsistent) {
  SolverOptions one;
  one.num_starts = 1;
  Tally tally;
  CheckHarness(HarnessHingedGrid(10, 11), one, "hinged grid 10 seed 11", &tally);
  CheckHarness(HarnessHingedGrid(10, 3), one, "hinged grid 10 seed 3", &tally);
}

// The benchmark's hinged grids, one start. The placement used to grow along
// the first row (ties broken by index), so the first square closed only
// after a row of free hinges that its closure could not move: 19 of 20
// 5 x 5 and 12 of 20 10 x 10 grids (seeds 1 to 20) converged. Now it closes
// each cycle as soon as it can, a cycle that will not close tries the other
// branches of the bodies placed freely on it, and a placement that leaves
// a cycle open is tried again in the order by index: 20 of 20 and 19 of 20
// (seed 18 of the 10 x 10 is left undecided). Seeds 1, 5, 11, 13, 14, 16
// and 20 of the 10 x 10 and 15 of the 5 x 5 did not converge before; the
// 10 x 10 ones take about a second each, so three of them are here and the
// run of all 40 is the benchmark's (benchmarks/README.md).
// Then a square whose free hinge had to turn by more than its half turns
// reach stayed open: the 10 x 10 of seed 18 and the 17 x 17 of seed 2 were
// undecided. Now the free neighbour's angle is sampled (63 poses) and
// each square closes in the placement.
TEST(Loops, HingedGridsOfTheBenchmarkCloseFromARadianOff) {
  SolverOptions one;
  one.num_starts = 1;
  Tally tally;
  CheckHarness(HarnessHingedGrid(5, 15), one, "hinged grid 5 seed 15", &tally);
  for (std::uint64_t seed : {1, 5, 11, 18}) {
    CheckHarness(HarnessHingedGrid(10, seed), one, "hinged grid 10 seed " + std::to_string(seed), &tally);
  }
  CheckHarness(HarnessHingedGrid(17, 2), one, "hinged grid 17 seed 2", &tally);
  EXPECT_EQ(tally.converged, tally.runs) << tally.open;
}

// Default options (the convergence target is for them).
TEST(Loops, WeldedRingsFromARadianOffAreNeverCalledInconsistentAndClose) {
  Tally tally;
  for (int n : {8, 20, 40}) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      Check(Ring(n, true, seed), SolverOptions{}, "welded ring " + std::to_string(n) + " seed " + std::to_string(seed),
            &tally);
    }
  }
  // Measured: 23 of 24 (the ring of 40, seed 8, is left undecided: neither
  // the placement, the branch beam nor the joint descent closes it from any
  // of the four starts). A floor, so that convergence cannot slip; the
  // honesty checks in Check are exact.
  EXPECT_GE(tally.converged, tally.runs - 1) << tally.open;
}

TEST(Loops, HingedRingsFromARadianOffAreNeverCalledInconsistentAndClose) {
  Tally tally;
  SolverOptions one;
  one.num_starts = 1;
  for (int n : {8, 20, 40}) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      Check(Ring(n, false, seed), one, "hinged ring " + std::to_string(n) + " seed " + std::to_string(seed), &tally);
    }
  }
  EXPECT_EQ(tally.converged, tally.runs) << tally.open;
}

TEST(Loops, WeldedGridsFromARadianOffAreNeverCalledInconsistentAndClose) {
  Tally tally;
  SolverOptions one;
  one.num_starts = 1;
  for (int side : {3, 5}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      Check(Grid(side, seed), one, "grid " + std::to_string(side) + " seed " + std::to_string(seed), &tally);
    }
  }
  EXPECT_EQ(tally.converged, tally.runs) << tally.open;
}

// A distance on one joint of a ring that contradicts its coincident point:
// the pair, exactly, and nothing else is the conflict (the ring is large
// enough for the early probe at the failed placement to find it).
TEST(Loops, PlantedConflictOnARingIsExactlyThePair) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Family f = Ring(20, true, seed);
    const Joint& j = f.joints[9];
    // True distance from the key point to the parent's joint point is
    // |r - a| (a and b coincide at the solution); 0.3 more cannot hold.
    Relation d;
    d.kind = Predicate::kDistance;
    d.arguments = {Entity::MakePoint(j.child, j.r), Entity::MakePoint(j.parent, j.b)};
    d.value = (j.r - j.a).norm() + 0.3;
    const int distance = f.problem.AddRelation(d);
    const int coincident = 3 * 9;
    SolverOptions one;
    one.num_starts = 1;
    const Summary s = Solve(f.problem, one);
    EXPECT_EQ(s.status, SolveStatus::kInconsistent) << "seed " << seed << ": " << s.message;
    EXPECT_EQ(s.conflicts, (std::vector<int>{coincident, distance})) << "seed " << seed << ": " << s.message;
  }
}

// The free motions of a body as twists at the world origin (rotation, then
// the velocity of the point at the origin), one column each.
Eigen::MatrixXd Twists(const BodySolution& body) {
  Eigen::MatrixXd t(6, static_cast<Eigen::Index>(body.free_motions.size()));
  for (std::size_t k = 0; k < body.free_motions.size(); ++k) {
    const FreeMotion& m = body.free_motions[k];
    Eigen::Matrix<double, 6, 1> c;
    if (m.kind == MotionKind::kTranslation) {
      c << Vector3d::Zero(), m.direction;
    } else {
      c << m.direction, m.direction.cross(-m.point) + m.pitch * m.direction;
    }
    t.col(static_cast<Eigen::Index>(k)) = c;
  }
  return t;
}

int Rank(const Eigen::MatrixXd& m) {
  if (m.cols() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const auto& s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) rank += s[i] > 1e-6 * s[0];
  return rank;
}

// Trees (the benchmark's, 40 bodies: 240 columns, past the dense limit) are
// diagnosed joint by joint; the dense SVD of the whole Jacobian must agree:
// every body's DOF (the known one: min(depth, 6) for hinges, 0 welded), the
// same space of free motions (named in another basis where a body has two
// to five), and no relation called redundant. With a relation given twice,
// the copy and the original are the redundant pair.
TEST(Loops, TreesAreDiagnosedJointByJointAsTheDenseSvdDoes) {
  for (bench::Joint joint : {bench::Joint::kHinged, bench::Joint::kWelded}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const bench::Chain c = bench::MakeFamily(bench::Family::kTree, joint, 40, bench::Variant::kFull,
                                               bench::kNoises[2], seed);
      for (bool repeat : {false, true}) {
        Problem p = bench::ToTenon(c);
        std::vector<int> expected;
        if (repeat) {
          Relation copy = p.relations()[30];
          copy.label = "repeated";
          expected = {30, p.AddRelation(copy)};
        }
        SolverOptions tree;
        tree.num_starts = 1;
        SolverOptions dense = tree;
        dense.max_dense_columns = 100000;
        const Summary st = Solve(p, tree);
        const Summary sd = Solve(p, dense);
        const std::string what = std::string(joint == bench::Joint::kHinged ? "hinged" : "welded") + " tree, seed " +
                                 std::to_string(seed) + (repeat ? ", a relation repeated" : "");
        ASSERT_EQ(st.status, SolveStatus::kSolved) << what << ": " << st.message;
        ASSERT_EQ(sd.status, SolveStatus::kSolved) << what << ": " << sd.message;
        EXPECT_TRUE(st.diagnosis_complete) << what;
        EXPECT_EQ(st.redundant, expected) << what;
        EXPECT_EQ(sd.redundant, expected) << what;
        for (std::size_t i = 1; i < st.bodies.size(); ++i) {
          const BodySolution& bt = st.bodies[i];
          const BodySolution& bd = sd.bodies[i];
          EXPECT_EQ(bt.dof, c.known_dof[i]) << what << ", " << bt.name;
          EXPECT_EQ(bd.dof, c.known_dof[i]) << what << ", " << bd.name;
          ASSERT_EQ(bt.free_motions.size(), static_cast<std::size_t>(bt.dof)) << what << ", " << bt.name;
          // The poses differ by rounding: both bases span one space there.
          const Eigen::MatrixXd a = Twists(bt), b = Twists(bd);
          Eigen::MatrixXd both(6, a.cols() + b.cols());
          both << a, b;
          EXPECT_EQ(Rank(a), bt.dof) << what << ", " << bt.name;
          EXPECT_EQ(Rank(both), bt.dof) << what << ", " << bt.name << ": the free motions differ";
        }
      }
    }
  }
}

}  // namespace
}  // namespace tenon::solver

namespace tenon::solver {
namespace {

// The placement alone (one start, no branch search, one iteration of the
// joint descent): a joint tied to one placed body takes the branch nearest
// its start, so a welded ring started a radian off closes in the placement.
// The placement before issue 15's second pass kept the first branch each
// joint's descent reached, and closed fewer of these rings.
TEST(Loops, CycleAwarePlacementAloneClosesWeldedRings) {
  SolverOptions placement_only;
  placement_only.num_starts = 1;
  placement_only.branch_width = 0;
  placement_only.max_iterations = 1;
  placement_only.find_conflicts = false;
  placement_only.diagnose = false;
  int closed = 0, runs = 0;
  for (int n : {8, 12, 20}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Family f = Ring(n, true, seed);
      const Summary s = Solve(f.problem, placement_only);
      ++runs;
      closed += WorstJointError(f, s) < 1e-6;
      EXPECT_NE(s.status, SolveStatus::kInconsistent);
    }
  }
  // Measured: 29 of 30 (the placement before: 26 of 30).
  EXPECT_GE(closed, runs - 1) << closed << " of " << runs << " closed by the placement";
}

}  // namespace
}  // namespace tenon::solver
