// Tenon's closed-form inverse kinematics side by side with Orocos KDL's
// numerical solvers (ChainIkSolverPos_LMA, and ChainIkSolverPos_NR_JL over
// ChainIkSolverVel_pinv, the pair MoveIt's KDL plugin descends from) on the
// same poses of the same arm, and Tenon's damped least squares from the same
// seeds as KDL.
//
//   tenon_kinematics_kdl_compare [POSES]      (default 10000)
//
// Poses: x = FK(q), q uniform within the limits (seed 2024). Seeds of the
// numerical solvers: "near" = q + N(0, 0.1 rad) on each joint, clamped into
// the limits (seed 7); "random" = uniform within the limits (seed 8). A
// solver succeeds on a pose when it returns a joint vector that, brought into
// the limits by 2 pi turns, reproduces the target within 0.01 mm and 1e-3 rad
// (KDL LMA's default accuracy, eps = 1e-5 on m and 0.01 x rad); KDL's own
// return code is reported too. CPU time of the thread and wall time per pose.
//
//   tenon_kinematics_kdl_compare [POSES [PASSES [RANDOM_PASSES]]]   (10000 5 1)
//
// Every solver runs PASSES times over the poses, the passes interleaved (one
// pass of each solver in turn, then again), and each figure is the fastest
// pass: on a shared machine the minimum is the least disturbed one, and
// interleaving spreads a burst of load over all solvers alike. The rows with
// random seeds (KDL's NR_JL takes ~9 s a pass there) run RANDOM_PASSES times.

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>

#include "kinematics/arm_samples.hpp"
#include "tenon/kinematics/builtin_arms.hpp"
#include "tenon/kinematics/damped_least_squares.hpp"
#include "tenon/kinematics/inverse_kinematics.hpp"

namespace {

using tenon::kinematics::JointVector;
using tenon::kinematics::Pose;
using tenon::kinematics::SerialArm;
// Time of this thread on a CPU, and wall time: the machine is shared, and
// CPU time is the steadier of the two while other work runs.
struct Stamp {
  double cpu_us;
  double wall_us;
};

Stamp Now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  const double wall =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return {static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3, wall};
}

constexpr double kMmPerM = 1000.0;
constexpr double kPositionTolerance = 0.01;    // mm
constexpr double kOrientationTolerance = 1e-3;  // rad

// The arm as a KDL chain in metres (KDL's solvers are tuned for SI lengths):
// each segment turns about z by q, then Frame::DH(a, alpha, d, offset), which
// is the standard DH link transform.
KDL::Chain ToKdl(const SerialArm& arm) {
  KDL::Chain chain;
  for (const auto& row : arm.Rows()) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH(row.a / kMmPerM, row.alpha, row.d / kMmPerM, row.offset)));
  }
  return chain;
}

KDL::Frame ToKdl(const Pose& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const Eigen::Vector3d p = pose.translation() / kMmPerM;
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

KDL::JntArray ToKdl(const JointVector& q) {
  KDL::JntArray a(static_cast<unsigned int>(q.size()));
  a.data = q;
  return a;
}

bool Reproduces(const SerialArm& arm, JointVector q, const Pose& target) {
  if (!q.allFinite() || !arm.WrapIntoLimits(q, q)) return false;
  const Pose reached = arm.WorldTTool(q);
  return (reached.translation() - target.translation()).norm() <= kPositionTolerance &&
         Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle() <= kOrientationTolerance;
}

struct Row {
  std::string solver;
  std::string seeds;
  int success = 0;
  int reported = 0;  // the solver's own success code
  double us_per_pose = 0.0;       // CPU, the fastest pass
  double wall_us_per_pose = 0.0;  // wall, the fastest pass
  int passes = 0;
};

// One timed pass of `solve` over poses 0 to n - 1: solve(i) returns the
// solver's own success code for pose i. The fastest pass is kept; after the
// first (untimed) check(i) says whether pose i succeeded (every solver here
// is deterministic, so one check serves every pass).
template <class Solve, class Check>
void TimePass(Row& row, std::size_t n, Solve&& solve, Check&& check) {
  int reported = 0;
  const Stamp start = Now();
  for (std::size_t i = 0; i < n; ++i) reported += solve(i) ? 1 : 0;
  const Stamp stop = Now();
  const double cpu = (stop.cpu_us - start.cpu_us) / static_cast<double>(n);
  const double wall = (stop.wall_us - start.wall_us) / static_cast<double>(n);
  if (row.passes == 0 || cpu < row.us_per_pose) row.us_per_pose = cpu;
  if (row.passes == 0 || wall < row.wall_us_per_pose) row.wall_us_per_pose = wall;
  if (row.passes++ == 0) {
    row.reported = reported;
    for (std::size_t i = 0; i < n; ++i) row.success += check(i) ? 1 : 0;
  }
}

// A numerical solver from the given seeds, one pass: solve(i, q) answers
// pose i into q and returns its own success code; q is kept (inside the
// timing, as a caller keeps the answer) and checked after.
template <class Solve>
void SeededPass(Row& row, const SerialArm& arm, const std::vector<Pose>& targets, Solve&& solve) {
  std::vector<JointVector> out(targets.size());
  TimePass(
      row, targets.size(), [&](std::size_t i) { return solve(i, out[i]); },
      [&](std::size_t i) { return Reproduces(arm, out[i], targets[i]); });
}

// A KDL position solver (ChainIkSolverPos_LMA, ChainIkSolverPos_NR_JL: the
// same CartToJnt) over every pose from the given seeds: one pass.
void KdlPass(Row& row, const SerialArm& arm, const std::vector<Pose>& targets, const std::vector<JointVector>& seeds,
             KDL::ChainIkSolverPos& solver, unsigned joints) {
  KDL::JntArray q_out(joints);
  SeededPass(row, arm, targets, [&](std::size_t i, JointVector& q) {
    const int rc = solver.CartToJnt(ToKdl(seeds[i]), ToKdl(targets[i]), q_out);
    q = q_out.data;
    return rc >= 0;
  });
}

void Compare(const SerialArm& arm, int count, int passes, int random_passes) {
  const std::vector<JointVector> samples = tenon::bench::RandomJointSamples(arm, count, 2024);
  std::vector<Pose> targets;
  for (const JointVector& q : samples) targets.push_back(arm.WorldTTool(q));
  std::mt19937_64 random(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<JointVector> near;
  for (const JointVector& q : samples) {
    JointVector seed = q;
    for (int j = 0; j < seed.size(); ++j) seed[j] += noise(random);
    near.push_back(seed.cwiseMax(arm.LowerLimits()).cwiseMin(arm.UpperLimits()));
  }
  const std::vector<JointVector> far = tenon::bench::RandomJointSamples(arm, count, 8);
  const std::size_t n = targets.size();

  const KDL::Chain chain = ToKdl(arm);
  const unsigned joints = chain.getNrOfJoints();
  const KDL::JntArray q_min = ToKdl(arm.LowerLimits());
  const KDL::JntArray q_max = ToKdl(arm.UpperLimits());
  KDL::ChainIkSolverPos_LMA lma(chain);  // its defaults: eps 1e-5, 500 iterations
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv velocity(chain);
  KDL::ChainIkSolverPos_NR_JL nr(chain, q_min, q_max, fk, velocity, 100, 1e-6);
  tenon::kinematics::DlsOptions dls;
  dls.restarts = 0;  // the seed alone, as KDL

  // Closed form, every solution, in fixed storage (SolveIkClosedForm, no
  // heap allocation); a pose succeeds when every solution reproduces it.
  Row closed{"tenon closed form (all solutions)", "-"};
  const tenon::kinematics::IkOptions options;
  tenon::kinematics::ClosedFormSolutions found;
  std::size_t solutions = 0;
  auto closed_pass = [&] {
    solutions = 0;
    TimePass(
        closed, n,
        [&](std::size_t i) {
          tenon::kinematics::SolveIkClosedForm(arm, targets[i], options, found);
          solutions += static_cast<std::size_t>(found.count);
          return found.count > 0;
        },
        [&](std::size_t i) {
          tenon::kinematics::SolveIkClosedForm(arm, targets[i], options, found);
          bool all = found.count > 0;
          for (int k = 0; k < found.count; ++k) {
            const JointVector q = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(found.q[static_cast<std::size_t>(k)].data());
            all = all && Reproduces(arm, q, targets[i]);
          }
          return all;
        });
  };
  // The same through SolveIk (its vectors allocated a solution).
  Row vectors{"tenon SolveIk (all solutions, vectors)", "-"};
  auto vectors_pass = [&] {
    TimePass(
        vectors, n, [&](std::size_t i) { return !tenon::kinematics::SolveIk(arm, targets[i]).solutions.empty(); },
        [&](std::size_t i) {
          const tenon::kinematics::IkResult result = tenon::kinematics::SolveIk(arm, targets[i]);
          bool all = !result.solutions.empty();
          for (const JointVector& q : result.solutions) all = all && Reproduces(arm, q, targets[i]);
          return all;
        });
  };
  struct SeededRows {
    const char* name;
    const std::vector<JointVector>* seeds;
    int passes;
    Row lma, nr, dls;
  };
  std::vector<SeededRows> seeded;
  seeded.push_back({"near", &near, passes, {"KDL ChainIkSolverPos_LMA", "near"}, {"KDL ChainIkSolverPos_NR_JL", "near"},
                    {"tenon damped least squares", "near"}});
  seeded.push_back({"random", &far, random_passes, {"KDL ChainIkSolverPos_LMA", "random"},
                    {"KDL ChainIkSolverPos_NR_JL", "random"}, {"tenon damped least squares", "random"}});

  for (int pass = 0; pass < std::max(passes, random_passes); ++pass) {
    if (pass < passes) {
      closed_pass();
      vectors_pass();
    }
    for (SeededRows& s : seeded) {
      if (pass >= s.passes) continue;
      KdlPass(s.lma, arm, targets, *s.seeds, lma, joints);
      KdlPass(s.nr, arm, targets, *s.seeds, nr, joints);
      SeededPass(s.dls, arm, targets, [&](std::size_t i, JointVector& q) {
        const auto result = tenon::kinematics::SolveDampedLeastSquares(arm, targets[i], (*s.seeds)[i], dls);
        q = result.q;
        return result.converged;
      });
    }
  }
  std::printf("%s: %zu poses, %.2f closed-form solutions a pose within the limits\n", arm.Name().c_str(), n,
              static_cast<double>(solutions) / static_cast<double>(n));

  std::vector<Row> rows = {closed, vectors};
  for (const SeededRows& s : seeded) {
    if (s.passes <= 0) continue;
    rows.push_back(s.lma);
    rows.push_back(s.nr);
    rows.push_back(s.dls);
  }
  const double closed_cpu = rows.front().us_per_pose;
  const double closed_wall = rows.front().wall_us_per_pose;
  std::printf("| %s solver | seeds | passes | success | solver says success | CPU us / pose | x closed form | wall us / pose | x closed form |\n",
              arm.Name().c_str());
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    std::printf("| %s | %s | %d | %.2f%% | %.2f%% | %.2f | %.1f | %.2f | %.1f |\n", row.solver.c_str(), row.seeds.c_str(),
                row.passes, 100.0 * row.success / static_cast<double>(n), 100.0 * row.reported / static_cast<double>(n),
                row.us_per_pose, row.us_per_pose / closed_cpu, row.wall_us_per_pose, row.wall_us_per_pose / closed_wall);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10000;
  const int passes = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const int random_passes = argc > 3 ? std::max(0, std::atoi(argv[3])) : 1;
  Compare(tenon::kinematics::Ur5e(), count, passes, random_passes);
  Compare(tenon::kinematics::Puma560(), count, passes, random_passes);
  return 0;
}
