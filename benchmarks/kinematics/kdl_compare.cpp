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
// return code is reported too. CPU time of the thread and wall time per pose;
// the closed form's is the mean of 5 passes.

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
  double us_per_pose = 0.0;       // CPU
  double wall_us_per_pose = 0.0;
};

void SetTimes(Row& row, const Stamp& start, std::size_t poses) {
  const Stamp stop = Now();
  row.us_per_pose = (stop.cpu_us - start.cpu_us) / static_cast<double>(poses);
  row.wall_us_per_pose = (stop.wall_us - start.wall_us) / static_cast<double>(poses);
}

void Compare(const SerialArm& arm, int count) {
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
  std::vector<Row> rows;

  // Closed form, every solution, in fixed storage (SolveIkClosedForm, no
  // heap allocation); the mean of 5 passes.
  {
    Row row{"tenon closed form (all solutions)", "-", 0, 0, 0.0, 0.0};
    std::size_t solutions = 0;
    double cpu_sum = 0.0;
    double wall_sum = 0.0;
    constexpr int kPasses = 5;
    const tenon::kinematics::IkOptions options;
    tenon::kinematics::ClosedFormSolutions found;
    for (int pass = 0; pass < kPasses; ++pass) {
      int success = 0;
      solutions = 0;
      const Stamp start = Now();
      for (std::size_t i = 0; i < n; ++i) {
        tenon::kinematics::SolveIkClosedForm(arm, targets[i], options, found);
        solutions += static_cast<std::size_t>(found.count);
        if (found.count > 0) ++success;
      }
      Row pass_row;
      SetTimes(pass_row, start, n);
      cpu_sum += pass_row.us_per_pose;
      wall_sum += pass_row.wall_us_per_pose;
      row.reported = success;
    }
    row.us_per_pose = cpu_sum / kPasses;
    row.wall_us_per_pose = wall_sum / kPasses;
    for (std::size_t i = 0; i < n; ++i) {
      tenon::kinematics::SolveIkClosedForm(arm, targets[i], options, found);
      bool all = found.count > 0;
      for (int k = 0; k < found.count; ++k) {
        const JointVector q = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(found.q[static_cast<std::size_t>(k)].data());
        all = all && Reproduces(arm, q, targets[i]);
      }
      row.success += all ? 1 : 0;
    }
    rows.push_back(row);
    std::printf("%s: %zu poses, %.2f closed-form solutions a pose within the limits\n", arm.Name().c_str(), n,
                static_cast<double>(solutions) / static_cast<double>(n));
  }  // The same through SolveIk (its vectors allocated a solution); the mean of 5 passes.
  {
    Row row{"tenon SolveIk (all solutions, vectors)", "-", 0, 0, 0.0, 0.0};
    double cpu_sum = 0.0;
    double wall_sum = 0.0;
    constexpr int kPasses = 5;
    for (int pass = 0; pass < kPasses; ++pass) {
      int success = 0;
      const Stamp start = Now();
      for (std::size_t i = 0; i < n; ++i) {
        const tenon::kinematics::IkResult result = tenon::kinematics::SolveIk(arm, targets[i]);
        if (!result.solutions.empty()) ++success;
      }
      Row pass_row;
      SetTimes(pass_row, start, n);
      cpu_sum += pass_row.us_per_pose;
      wall_sum += pass_row.wall_us_per_pose;
      row.reported = success;
    }
    row.us_per_pose = cpu_sum / kPasses;
    row.wall_us_per_pose = wall_sum / kPasses;
    for (std::size_t i = 0; i < n; ++i) {
      const tenon::kinematics::IkResult result = tenon::kinematics::SolveIk(arm, targets[i]);
      bool all = !result.solutions.empty();
      for (const JointVector& q : result.solutions) all = all && Reproduces(arm, q, targets[i]);
      row.success += all ? 1 : 0;
    }
    rows.push_back(row);
  }


  const KDL::Chain chain = ToKdl(arm);
  const KDL::JntArray q_min = ToKdl(arm.LowerLimits());
  const KDL::JntArray q_max = ToKdl(arm.UpperLimits());
  for (const auto& [name, seeds] : {std::pair<const char*, const std::vector<JointVector>*>{"near", &near},
                                    std::pair<const char*, const std::vector<JointVector>*>{"random", &far}}) {
    {
      KDL::ChainIkSolverPos_LMA lma(chain);  // its defaults: eps 1e-5, 500 iterations
      Row row{"KDL ChainIkSolverPos_LMA", name};
      std::vector<JointVector> out(n);
      KDL::JntArray q_out(chain.getNrOfJoints());
      const Stamp start = Now();
      for (std::size_t i = 0; i < n; ++i) {
        const int rc = lma.CartToJnt(ToKdl((*seeds)[i]), ToKdl(targets[i]), q_out);
        row.reported += rc >= 0 ? 1 : 0;
        out[i] = q_out.data;
      }
      SetTimes(row, start, n);
      for (std::size_t i = 0; i < n; ++i) row.success += Reproduces(arm, out[i], targets[i]) ? 1 : 0;
      rows.push_back(row);
    }
    {
      KDL::ChainFkSolverPos_recursive fk(chain);
      KDL::ChainIkSolverVel_pinv velocity(chain);
      KDL::ChainIkSolverPos_NR_JL nr(chain, q_min, q_max, fk, velocity, 100, 1e-6);
      Row row{"KDL ChainIkSolverPos_NR_JL", name};
      std::vector<JointVector> out(n);
      KDL::JntArray q_out(chain.getNrOfJoints());
      const Stamp start = Now();
      for (std::size_t i = 0; i < n; ++i) {
        const int rc = nr.CartToJnt(ToKdl((*seeds)[i]), ToKdl(targets[i]), q_out);
        row.reported += rc >= 0 ? 1 : 0;
        out[i] = q_out.data;
      }
      SetTimes(row, start, n);
      for (std::size_t i = 0; i < n; ++i) row.success += Reproduces(arm, out[i], targets[i]) ? 1 : 0;
      rows.push_back(row);
    }
    {
      tenon::kinematics::DlsOptions options;
      options.restarts = 0;  // the seed alone, as KDL
      Row row{"tenon damped least squares", name};
      std::vector<JointVector> out(n);
      const Stamp start = Now();
      for (std::size_t i = 0; i < n; ++i) {
        const auto result = tenon::kinematics::SolveDampedLeastSquares(arm, targets[i], (*seeds)[i], options);
        row.reported += result.converged ? 1 : 0;
        out[i] = result.q;
      }
      SetTimes(row, start, n);
      for (std::size_t i = 0; i < n; ++i) row.success += Reproduces(arm, out[i], targets[i]) ? 1 : 0;
      rows.push_back(row);
    }
  }

  const double closed = rows.front().us_per_pose;
  const double closed_wall = rows.front().wall_us_per_pose;
  std::printf("| %s solver | seeds | success | solver says success | CPU us / pose | x closed form | wall us / pose | x closed form |\n",
              arm.Name().c_str());
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    std::printf("| %s | %s | %.2f%% | %.2f%% | %.2f | %.1f | %.2f | %.1f |\n", row.solver.c_str(), row.seeds.c_str(),
                100.0 * row.success / static_cast<double>(n), 100.0 * row.reported / static_cast<double>(n),
                row.us_per_pose, row.us_per_pose / closed, row.wall_us_per_pose, row.wall_us_per_pose / closed_wall);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10000;
  Compare(tenon::kinematics::Ur5e(), count);
  Compare(tenon::kinematics::Puma560(), count);
  return 0;
}
