// Solve time for randomized, fully constrained chains of N bodies.
//
// Body 0 is fixed; body k sits on body k-1: its bottom face against k-1's top
// face, its axis opposed to an axis of k-1, and a key point on a plane of k-1
// through that axis (which stops the rotation). The true relative poses are
// random (seeded), the starting poses are the truth perturbed by up to ~0.15
// rad and ~0.1 length units per body.
//
// The side-by-side comparison with SolveSpace's libslvs, on chains of
// another family (coincident points, parallel lines, keys), is
// slvs_compare.cpp.

#include <cmath>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "tenon/solver/solve.hpp"

namespace {

using tenon::kinematics::Pose;
using tenon::solver::Entity;
using tenon::solver::Problem;
using tenon::solver::Relation;
using tenon::solver::Predicate;
using Eigen::Vector3d;

Problem RandomChain(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  Problem p;
  Pose world_T_prev = Pose::Identity();
  int prev = p.AddBody("b0", world_T_prev, true);
  for (int k = 1; k < n; ++k) {
    const Vector3d axis_point(0.5 * u(rng), 0.5 * u(rng), 1.0 + 0.2 * u(rng));  // in prev's frame
    const double phi = M_PI * u(rng);
    Pose prev_T_body = Pose::Identity();
    prev_T_body.translation() = axis_point;
    prev_T_body.linear() = Eigen::AngleAxisd(phi, Vector3d::UnitZ()).toRotationMatrix();
    const Pose world_T_body = world_T_prev * prev_T_body;
    Pose start = world_T_body;
    const Vector3d w(noise(rng), noise(rng), noise(rng));
    start.linear() = Eigen::AngleAxisd(0.15 * u(rng), w.normalized()).toRotationMatrix() * start.linear();
    start.translation() += 0.1 * Vector3d(u(rng), u(rng), u(rng));
    const int body = p.AddBody("b" + std::to_string(k), start);

    Relation against;
    against.kind = Predicate::kAgainst;
    against.arguments = {Entity::MakePlane(body, {Vector3d::Zero(), -Vector3d::UnitZ()}),
                         Entity::MakePlane(prev, {axis_point, Vector3d::UnitZ()})};
    p.AddRelation(against);
    Relation opposed;
    opposed.kind = Predicate::kOpposed;
    opposed.arguments = {Entity::MakeAxis(body, {Vector3d::Zero(), -Vector3d::UnitZ()}),
                         Entity::MakeAxis(prev, {axis_point, Vector3d::UnitZ()})};
    p.AddRelation(opposed);
    Relation key;
    key.kind = Predicate::kOnPlane;
    key.arguments = {Entity::MakePoint(body, Vector3d(0.3, 0, 0)),
                     Entity::MakePlane(prev, {axis_point, prev_T_body.linear() * Vector3d::UnitY()})};
    p.AddRelation(key);
    world_T_prev = world_T_body;
    prev = body;
  }
  return p;
}

void Run(benchmark::State& state, const tenon::solver::SolverOptions& options) {
  const int n = static_cast<int>(state.range(0));
  const Problem problem = RandomChain(n, 42);
  int solved = 0;
  for (auto _ : state) {
    const tenon::solver::Summary s = tenon::solver::Solve(problem, options);
    solved += s.IsSolved() ? 1 : 0;
    benchmark::DoNotOptimize(s.bodies.data());
    if (!s.IsSolved()) state.SkipWithError("chain did not solve");
  }
  state.counters["bodies"] = n;
  state.SetComplexityN(n);
}

// Default options: 4 starts per component (for alternatives), full diagnosis.
void BM_SolveChain(benchmark::State& state) { Run(state, tenon::solver::SolverOptions{}); }

// One start, no diagnosis: the cost of the Levenberg-Marquardt solve alone.
void BM_SolveChainOneStartNoDiagnosis(benchmark::State& state) {
  tenon::solver::SolverOptions o;
  o.num_starts = 1;
  o.diagnose = false;
  Run(state, o);
}

// One start with diagnosis: adds the rank test (dense SVD up to 100 bodies,
// sparse inertia count above).
void BM_SolveChainOneStart(benchmark::State& state) {
  tenon::solver::SolverOptions o;
  o.num_starts = 1;
  Run(state, o);
}

// The same chain plus one against with an incompatible offset half way
// along: the cost of finding the conflicting pair.
void BM_ConflictInChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Problem problem = RandomChain(n, 42);
  const int mid = n / 2;
  Relation bad = problem.relations()[static_cast<std::size_t>(3 * (mid - 1))];  // against joining mid to mid-1
  bad.offset = 0.5;
  bad.label = "bad gap";
  problem.AddRelation(bad);
  tenon::solver::SolverOptions o;
  o.num_starts = 1;
  for (auto _ : state) {
    const tenon::solver::Summary s = tenon::solver::Solve(problem, o);
    if (s.IsSolved() || s.conflicts.size() != 2) state.SkipWithError("conflict not found");
    benchmark::DoNotOptimize(s.conflicts.data());
  }
  state.counters["bodies"] = n;
}

BENCHMARK(BM_ConflictInChain)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveChainOneStartNoDiagnosis)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveChainOneStart)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveChain)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
