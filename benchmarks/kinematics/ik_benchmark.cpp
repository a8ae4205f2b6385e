// Google Benchmark programs of the arm kinematics: forward kinematics, the
// Jacobian, the closed-form inverse kinematics with every solution, and the
// damped least-squares solver from a nearby seed, over the same 10,000 poses
// (x = FK(q), q uniform within the limits, seed 2024) the KDL comparison uses.

#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "kinematics/arm_samples.hpp"
#include "tenon/kinematics/builtin_arms.hpp"
#include "tenon/kinematics/damped_least_squares.hpp"
#include "tenon/kinematics/inverse_kinematics.hpp"

namespace {

using tenon::kinematics::JointVector;
using tenon::kinematics::Pose;
using tenon::kinematics::SerialArm;

constexpr int kPoses = 10000;

SerialArm ArmOf(const benchmark::State& state) {
  return state.range(0) == 0 ? tenon::kinematics::Ur5e() : tenon::kinematics::Puma560();
}

std::vector<Pose> Targets(const SerialArm& arm) {
  std::vector<Pose> targets;
  for (const JointVector& q : tenon::bench::RandomJointSamples(arm, kPoses, 2024)) targets.push_back(arm.WorldTTool(q));
  return targets;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const SerialArm arm = ArmOf(state);
  const std::vector<JointVector> samples = tenon::bench::RandomJointSamples(arm, kPoses, 2024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(arm.WorldTTool(samples[i]));
    i = (i + 1) % samples.size();
  }
  state.SetLabel(arm.Name());
}
BENCHMARK(BM_ForwardKinematics)->Arg(0)->Arg(1);

void BM_ToolJacobian(benchmark::State& state) {
  const SerialArm arm = ArmOf(state);
  const std::vector<JointVector> samples = tenon::bench::RandomJointSamples(arm, kPoses, 2024);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(arm.ToolJacobian(samples[i]));
    i = (i + 1) % samples.size();
  }
  state.SetLabel(arm.Name());
}
BENCHMARK(BM_ToolJacobian)->Arg(0)->Arg(1);

// Every closed-form solution of one pose, checked against the target and
// brought into the limits, as SolveIk returns them.
void ClosedForm(benchmark::State& state, const tenon::kinematics::IkOptions& options) {
  const SerialArm arm = ArmOf(state);
  const std::vector<Pose> targets = Targets(arm);
  std::size_t i = 0;
  std::size_t solutions = 0;
  for (auto _ : state) {
    const tenon::kinematics::IkResult result = tenon::kinematics::SolveIk(arm, targets[i], options);
    solutions += result.solutions.size();
    benchmark::DoNotOptimize(result);
    i = (i + 1) % targets.size();
  }
  state.counters["solutions/pose"] =
      benchmark::Counter(static_cast<double>(solutions) / static_cast<double>(state.iterations()));
  state.SetLabel(arm.Name());
}

void BM_ClosedFormIkAllSolutions(benchmark::State& state) { ClosedForm(state, {}); }
BENCHMARK(BM_ClosedFormIkAllSolutions)->Arg(0)->Arg(1);

// The same closed form into fixed storage (SolveIkClosedForm: no heap allocation).
void BM_ClosedFormIkFixedStorage(benchmark::State& state) {
  const SerialArm arm = ArmOf(state);
  const std::vector<Pose> targets = Targets(arm);
  const tenon::kinematics::IkOptions options;
  tenon::kinematics::ClosedFormSolutions found;
  std::size_t i = 0;
  std::size_t solutions = 0;
  for (auto _ : state) {
    tenon::kinematics::SolveIkClosedForm(arm, targets[i], options, found);
    solutions += static_cast<std::size_t>(found.count);
    benchmark::DoNotOptimize(found);
    i = (i + 1) % targets.size();
  }
  state.counters["solutions/pose"] =
      benchmark::Counter(static_cast<double>(solutions) / static_cast<double>(state.iterations()));
  state.SetLabel(arm.Name());
}
BENCHMARK(BM_ClosedFormIkFixedStorage)->Arg(0)->Arg(1);

// The same, every solution checked by forward kinematics.
void BM_ClosedFormIkCheckEverySolution(benchmark::State& state) {
  tenon::kinematics::IkOptions options;
  options.check_every_solution = true;
  ClosedForm(state, options);
}
BENCHMARK(BM_ClosedFormIkCheckEverySolution)->Arg(0)->Arg(1);

// The numerical solver from the generating q plus N(0, 0.1 rad) on each joint.
void BM_DampedLeastSquaresNearbySeed(benchmark::State& state) {
  const SerialArm arm = ArmOf(state);
  const std::vector<JointVector> samples = tenon::bench::RandomJointSamples(arm, kPoses, 2024);
  std::mt19937_64 random(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<JointVector> seeds;
  for (const JointVector& q : samples) {
    JointVector seed = q;
    for (int j = 0; j < seed.size(); ++j) seed[j] += noise(random);
    seeds.push_back(seed.cwiseMax(arm.LowerLimits()).cwiseMin(arm.UpperLimits()));
  }
  tenon::kinematics::DlsOptions options;
  options.restarts = 0;
  std::size_t i = 0;
  std::size_t converged = 0;
  for (auto _ : state) {
    const auto result = tenon::kinematics::SolveDampedLeastSquares(arm, arm.WorldTTool(samples[i]), seeds[i], options);
    converged += result.converged ? 1 : 0;
    i = (i + 1) % samples.size();
  }
  state.counters["converged"] =
      benchmark::Counter(static_cast<double>(converged) / static_cast<double>(state.iterations()));
  state.SetLabel(arm.Name());
}
BENCHMARK(BM_DampedLeastSquaresNearbySeed)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
