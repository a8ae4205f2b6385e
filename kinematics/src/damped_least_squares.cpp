#include "tenon/core/error.hpp"
#include "tenon/kinematics/damped_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "pose_error.hpp"

namespace tenon::kinematics {
namespace {

// Damping beyond which a start is taken as stalled (a local minimum of the
// error, or a target out of reach): steps are then far below the tolerances.
constexpr double kMaxDamping = 1e10;
constexpr double kMinDamping = 1e-12;

struct Evaluation {
  Eigen::Matrix<double, 6, 1> error;  // position (length), rotation x reach (length)
  double position = 0.0;
  double orientation = 0.0;
  double cost = 0.0;
};

class Problem {
 public:
  Problem(const SerialArm& arm, const Pose& world_T_tool, const DlsOptions& options)
      : arm_(arm), target_(world_T_tool), options_(options), scale_(arm.Reach()),
        lower_(arm.LowerLimits()), upper_(arm.UpperLimits()) {}

  Evaluation Evaluate(const JointVector& q) const {
    const Pose tool = arm_.WorldTTool(q);
    Evaluation e;
    e.error.head<3>() = target_.translation() - tool.translation();
    const Eigen::Vector3d rotation = detail::RotationError(target_.linear(), tool.linear());
    e.error.tail<3>() = scale_ * rotation;
    e.position = e.error.head<3>().norm();
    e.orientation = rotation.norm();
    e.cost = e.error.squaredNorm();
    return e;
  }

  bool Converged(const Evaluation& e) const {
    return e.position <= options_.position_tolerance && e.orientation <= options_.orientation_tolerance;
  }

  JointVector Clamp(const JointVector& q) const { return q.cwiseMax(lower_).cwiseMin(upper_); }

  // One start: Levenberg-Marquardt on the 6 x n Jacobian, the damping on
  // J J^T (the damped least-squares form, which stays well posed for n > 6
  // and at singularities). Steps that leave the limits are clamped back.
  Evaluation Run(JointVector& q, int& iterations) const {
    Evaluation current = Evaluate(q);
    double damping = options_.initial_damping;
    for (int it = 0; it < options_.max_iterations && !Converged(current); ++it) {
      ++iterations;
      kinematics::Jacobian j = arm_.ToolJacobian(q);
      j.bottomRows<3>() *= scale_;
      const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose();
      bool accepted = false;
      while (!accepted && damping <= kMaxDamping) {
        Eigen::Matrix<double, 6, 6> a = jjt;
        a.diagonal().array() += damping * scale_ * scale_;
        const JointVector step = j.transpose() * a.ldlt().solve(current.error);
        const JointVector trial = Clamp(q + step);
        const Evaluation next = Evaluate(trial);
        if (next.cost < current.cost) {
          q = trial;
          current = next;
          damping = std::max(kMinDamping, damping * 0.1);
          accepted = true;
        } else {
          damping *= 10.0;
        }
      }
      if (!accepted) break;  // stalled: no damping gives a descent step
    }
    return current;
  }

 private:
  const SerialArm& arm_;
  const Pose& target_;
  const DlsOptions& options_;
  double scale_;
  JointVector lower_;
  JointVector upper_;
};

}  // namespace

std::string DlsOptions::Validate() const {
  std::ostringstream out;
  if (max_iterations <= 0) out << "max_iterations must be > 0, found " << max_iterations << "; ";
  if (restarts < 0) out << "restarts must be >= 0, found " << restarts << "; ";
  if (!(position_tolerance > 0.0) || !std::isfinite(position_tolerance)) {
    out << "position_tolerance must be a finite number > 0, found " << position_tolerance << "; ";
  }
  if (!(orientation_tolerance > 0.0) || !std::isfinite(orientation_tolerance)) {
    out << "orientation_tolerance must be a finite number > 0, found " << orientation_tolerance << "; ";
  }
  if (!(initial_damping > 0.0) || !std::isfinite(initial_damping)) {
    out << "initial_damping must be a finite number > 0, found " << initial_damping << "; ";
  }
  std::string text = out.str();
  if (!text.empty()) text.resize(text.size() - 2);
  return text;
}

DlsResult SolveDampedLeastSquares(const SerialArm& arm, const Pose& world_T_tool, const JointVector& seed,
                                  const DlsOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty()) {
    throw tenon::InvalidArgument("damped least-squares options: " + problem);
  }
  if (seed.size() != arm.Dof()) {
    std::ostringstream out;
    out << "damped least squares: the seed has " << seed.size() << " values, the arm '" << arm.Name() << "' has "
        << arm.Dof() << " joints";
    throw tenon::InvalidArgument(out.str());
  }
  if (!seed.allFinite()) throw tenon::InvalidArgument("damped least squares: the seed is not finite");
  if (!IsRigid(world_T_tool.matrix(), 1e-9)) {
    throw tenon::InvalidArgument("damped least squares: the target world_T_tool is not a rigid transform");
  }

  const Problem problem(arm, world_T_tool, options);
  JointVector start = seed;
  if (!arm.WrapIntoLimits(start, seed)) start = problem.Clamp(seed);

  std::mt19937_64 random(options.random_seed);
  const JointVector lower = arm.LowerLimits();
  const JointVector upper = arm.UpperLimits();
  DlsResult result;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= options.restarts; ++s) {
    if (s > 0) {
      for (int i = 0; i < arm.Dof(); ++i) {
        start[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(random);
      }
    }
    ++result.starts;
    const Evaluation e = problem.Run(start, result.iterations);
    if (e.cost < best_cost || problem.Converged(e)) {
      best_cost = e.cost;
      result.q = start;
      result.position_error = e.position;
      result.orientation_error = e.orientation;
      result.converged = problem.Converged(e);
    }
    if (result.converged) break;
  }
  return result;
}

}  // namespace tenon::kinematics
