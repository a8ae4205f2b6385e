#include "tenon/core/error.hpp"
#include "tenon/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "pose_error.hpp"

namespace tenon::kinematics {
namespace {

constexpr double kPi = 3.141592653589793;
// A cosine or sine this far beyond +-1 is rounding at the edge of the
// workspace (elbow stretched, shoulder at its offset circle) and is clamped;
// further beyond, the branch does not exist. The reproduction check below
// rejects whatever the clamping made wrong.
constexpr double kEdgeSlack = 1e-9;
// Below this |sin(theta5)| the wrist is singular: two axes line up and one
// joint of the pair is free.
constexpr double kSingularSine = 1e-12;
// Two solutions closer than this in every joint are one.
constexpr double kSameSolution = 1e-9;

using Thetas = std::array<double, 6>;

// DH thetas of one closed-form branch, and whether an argument was clamped
// onto +-1 on the way (the target just beyond the workspace's edge), in which
// case the branch may miss the target and is checked by forward kinematics.
struct Candidate {
  Thetas theta;
  bool clamped = false;
};

// acos / asin with the edge slack; false if the argument is out of range.
bool SafeAcos(double c, double& angle, bool& clamped) {
  if (!(std::abs(c) <= 1.0 + kEdgeSlack)) return false;
  clamped = clamped || std::abs(c) > 1.0;
  angle = std::acos(std::clamp(c, -1.0, 1.0));
  return true;
}

bool SafeAsin(double s, double& angle, bool& clamped) {
  if (!(std::abs(s) <= 1.0 + kEdgeSlack)) return false;
  clamped = clamped || std::abs(s) > 1.0;
  angle = std::asin(std::clamp(s, -1.0, 1.0));
  return true;
}

Pose Link(const SerialArm& arm, int i, double theta) {
  return arm.LinkTransform(i, theta - arm.Rows()[static_cast<std::size_t>(i - 1)].offset);
}

// The two angles theta with  x sin(theta) - y cos(theta) = offset: the base
// joint that puts a point (x, y) on the plane `offset` away from the base
// axis. One angle when the point is on the offset circle; the reference when
// the point is on the axis and the offset is zero (the base joint is free).
int BaseAngles(double x, double y, double offset, double reference, double out[2], bool& clamped) {
  const double r = std::hypot(x, y);
  if (r <= kEdgeSlack * (1.0 + std::abs(offset))) {
    if (std::abs(offset) > kEdgeSlack) return 0;
    out[0] = reference;
    clamped = true;  // near the axis: check by forward kinematics
    return 1;
  }
  double s = 0.0;
  if (!SafeAsin(offset / r, s, clamped)) return 0;
  const double phi = std::atan2(y, x);
  out[0] = phi + s;
  out[1] = phi + kPi - s;
  return 2;
}

// UR type (K. P. Hawkins, "Analytic inverse kinematics for the Universal
// Robots UR-5/UR-10 arms", 2013), in DH thetas. Axes 2, 3 and 4 are parallel
// to z1, so the origin of frame 5 lies at D = d2 + d3 + d4 along z1 from the
// base, giving theta1; the angle of the tool's z to z1 gives theta5; the
// direction of z1 seen from the tool gives theta6; a planar 2R problem in
// frame 1 gives theta2, theta3 and the sum of 2, 3 and 4 gives theta4.
void SolveThreeParallel(const SerialArm& arm, const Pose& base_T_flange, const Thetas& reference,
                        std::vector<Candidate>& out) {
  const auto& rows = arm.Rows();
  const double a2 = rows[1].a;
  const double a3 = rows[2].a;
  const double offset = rows[1].d + rows[2].d + rows[3].d;
  const double d6 = rows[5].d;
  const Eigen::Matrix3d& r = base_T_flange.linear();
  const Eigen::Vector3d x6 = r.col(0);
  const Eigen::Vector3d y6 = r.col(1);
  const Eigen::Vector3d z6 = r.col(2);
  const Eigen::Vector3d p5 = base_T_flange.translation() - d6 * z6;

  double theta1[2];
  bool clamped1 = false;
  const int n1 = BaseAngles(p5.x(), p5.y(), offset, reference[0], theta1, clamped1);
  for (int i1 = 0; i1 < n1; ++i1) {
    const double c1 = std::cos(theta1[i1]);
    const double s1 = std::sin(theta1[i1]);
    // z1 = (s1, -c1, 0); the tool's z makes angle theta5 with it.
    double t5 = 0.0;
    bool clamped5 = clamped1;
    if (!SafeAcos(z6.x() * s1 - z6.y() * c1, t5, clamped5)) continue;
    const Pose base_T_1_inverse = Link(arm, 1, theta1[i1]).inverse(Eigen::Isometry);
    const Pose one_T_flange = base_T_1_inverse * base_T_flange;
    for (const double theta5 : {t5, -t5}) {
      const double s5 = std::sin(theta5);
      double theta6 = reference[5];
      if (std::abs(s5) > kSingularSine) {
        // z1 in the flange frame is (c6 s5, -s6 s5, c5).
        theta6 = std::atan2((-y6.x() * s1 + y6.y() * c1) / s5, (x6.x() * s1 - x6.y() * c1) / s5);
      }
      const Pose four_T_flange = Link(arm, 5, theta5) * Link(arm, 6, theta6);
      const Pose one_T_4 = one_T_flange * four_T_flange.inverse(Eigen::Isometry);
      const double px = one_T_4.translation().x();
      const double py = one_T_4.translation().y();
      double t3 = 0.0;
      bool clamped = clamped5;
      const double c3 = (px * px + py * py - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
      if (!SafeAcos(c3, t3, clamped)) continue;
      const double theta234 = std::atan2(one_T_4.linear()(1, 0), one_T_4.linear()(0, 0));
      const double towards = std::atan2(py, px);
      const double s3_abs = std::sin(t3);
      const double along = a2 + a3 * std::cos(t3);
      for (const double sign : {1.0, -1.0}) {
        const double theta3 = sign * t3;
        const double theta2 = towards - std::atan2(sign * a3 * s3_abs, along);
        out.push_back({{theta1[i1], theta2, theta3, theta234 - theta2 - theta3, theta5, theta6}, clamped});
      }
    }
  }
}

// PUMA type (Paul, Shimano and Mayer 1981; Craig, ch. 4), in DH thetas. The
// wrist centre (origin of frame 4, where axes 4, 5 and 6 meet) lies d6 back
// along the tool's z and depends on theta1-3 only: theta1 from its lateral
// offset D = d2 + d3, theta2 and theta3 from a planar 2R problem with the
// forearm (a3, d4) as one link; then R36 = Rz(theta4) Ry(-theta5) Rz(theta6),
// a ZYZ decomposition.
void SolveSphericalWrist(const SerialArm& arm, const Pose& base_T_flange, const Thetas& reference,
                         std::vector<Candidate>& out) {
  const auto& rows = arm.Rows();
  const double d1 = rows[0].d;
  const double a2 = rows[1].a;
  const double offset = rows[1].d + rows[2].d;
  const double a3 = rows[2].a;
  const double d4 = rows[3].d;
  const double d6 = rows[5].d;
  const double forearm = std::hypot(a3, d4);
  const double beta = std::atan2(d4, a3);
  const Eigen::Matrix3d& r06 = base_T_flange.linear();
  const Eigen::Vector3d wrist = base_T_flange.translation() - d6 * r06.col(2);

  double theta1[2];
  bool clamped1 = false;
  const int n1 = BaseAngles(wrist.x(), wrist.y(), offset, reference[0], theta1, clamped1);
  for (int i1 = 0; i1 < n1; ++i1) {
    const double c1 = std::cos(theta1[i1]);
    const double s1 = std::sin(theta1[i1]);
    const double x = c1 * wrist.x() + s1 * wrist.y();
    const double y = wrist.z() - d1;
    double phi_abs = 0.0;
    bool clamped = clamped1;
    if (!SafeAcos((x * x + y * y - a2 * a2 - forearm * forearm) / (2.0 * a2 * forearm), phi_abs, clamped)) continue;
    const double towards = std::atan2(y, x);
    const double sin_phi_abs = std::sin(phi_abs);
    const double along = a2 + forearm * std::cos(phi_abs);
    for (const double phi : {phi_abs, -phi_abs}) {
      const double theta2 = towards - std::atan2(phi > 0 ? forearm * sin_phi_abs : -forearm * sin_phi_abs, along);
      const double theta3 = phi - beta;
      // R03 = Rz(t1) Rx(90) Rz(t2 + t3) Rx(-90) = Rz(t1) Ry(-(t2 + t3)).
      const double c23 = std::cos(theta2 + theta3);
      const double s23 = std::sin(theta2 + theta3);
      Eigen::Matrix3d r03;
      r03 << c1 * c23, -s1, -c1 * s23,  //
          s1 * c23, c1, -s1 * s23,      //
          s23, 0.0, c23;
      const Eigen::Matrix3d m = r03.transpose() * r06;
      // Third column of Rz(t4) Ry(-t5) Rz(t6) is (-c4 s5, -s4 s5, c5).
      const double s5_abs = std::hypot(m(0, 2), m(1, 2));
      for (const double sign : {1.0, -1.0}) {
        const double theta5 = std::atan2(sign * s5_abs, m(2, 2));
        const double norm5 = std::hypot(s5_abs, m(2, 2));
        const double c5 = m(2, 2) / norm5;
        const double s5 = sign * s5_abs / norm5;
        double theta4 = reference[3];
        double c4 = 0.0;
        double s4 = 0.0;
        if (s5_abs > kSingularSine) {
          c4 = -sign * m(0, 2) / s5_abs;
          s4 = -sign * m(1, 2) / s5_abs;
          theta4 = std::atan2(s4, c4);
        } else {
          c4 = std::cos(theta4);
          s4 = std::sin(theta4);
        }
        // Rz(theta6) = Ry(theta5) Rz(-theta4) M: theta6 from the whole
        // matrix, so that it stays exact as the wrist nears its singularity.
        // Only the first column of the product is needed.
        const double u0 = c4 * m(0, 0) + s4 * m(1, 0);   // Rz(-theta4) M, column 0
        const double u1 = -s4 * m(0, 0) + c4 * m(1, 0);
        const double u2 = m(2, 0);
        const double theta6 = std::atan2(u1, c5 * u0 + s5 * u2);
        out.push_back({{theta1[i1], theta2, theta3, theta4, theta5, theta6}, clamped});
      }
    }
  }
}

double SquaredDistance(const JointVector& a, const JointVector& b) { return (a - b).squaredNorm(); }

}  // namespace

const char* IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved: return "solved";
    case IkStatus::kOutsideLimits: return "outside limits";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kNotConverged: return "not converged";
  }
  return "unreachable";
}

IkResult SolveIk(const SerialArm& arm, const Pose& world_T_tool, const IkOptions& options) {
  if (!IsRigid(world_T_tool.matrix(), 1e-9)) {
    throw tenon::InvalidArgument("inverse kinematics: the target world_T_tool is not a rigid transform");
  }
  const JointVector reference = options.reference.value_or(JointVector::Zero(arm.Dof()));
  if (reference.size() != arm.Dof() || !reference.allFinite()) {
    std::ostringstream out;
    out << "inverse kinematics: the reference joint vector must have " << arm.Dof() << " finite values, found "
        << reference.size() << (reference.allFinite() ? "" : " (not all finite)");
    throw tenon::InvalidArgument(out.str());
  }

  IkResult result;
  if (arm.Structure() == ArmStructure::kGeneral || options.force_numerical) {
    DlsOptions dls = options.numerical;
    dls.position_tolerance = options.position_tolerance;
    dls.orientation_tolerance = options.orientation_tolerance;
    const DlsResult found = SolveDampedLeastSquares(arm, world_T_tool, reference, dls);
    if (found.converged) {
      result.status = IkStatus::kSolved;
      result.solutions.push_back(found.q);
    } else {
      result.status = IkStatus::kNotConverged;
      std::ostringstream out;
      out << "the numerical solver found no joint vector within the limits from the reference and "
          << found.starts - 1 << " random restarts; best: " << found.position_error << " from the target position, "
          << found.orientation_error << " rad from its orientation";
      result.reason = out.str();
    }
    return result;
  }

  result.closed_form = true;
  const Pose base_T_flange =
      arm.WorldTBase().inverse(Eigen::Isometry) * world_T_tool * arm.FlangeTTool().inverse(Eigen::Isometry);
  Thetas reference_theta;
  for (std::size_t i = 0; i < 6; ++i) reference_theta[i] = reference[static_cast<Eigen::Index>(i)] + arm.Rows()[i].offset;
  std::vector<Candidate> candidates;
  candidates.reserve(8);
  if (arm.Structure() == ArmStructure::kThreeParallel) {
    SolveThreeParallel(arm, base_T_flange, reference_theta, candidates);
  } else {
    SolveSphericalWrist(arm, base_T_flange, reference_theta, candidates);
  }

  result.solutions.reserve(candidates.size());
  int reproduced = 0;
  int outside_limits = 0;
  JointVector q(6);
  for (const Candidate& candidate : candidates) {
    for (std::size_t i = 0; i < 6; ++i) {
      q[static_cast<Eigen::Index>(i)] = candidate.theta[i] - arm.Rows()[i].offset;
    }
    if (!q.allFinite()) continue;
    // A branch computed without clamping is exact up to rounding (also near
    // the singularities: there the free joint's error is compensated by its
    // partner's); one whose acos or asin argument was clamped onto +-1 may
    // miss a target just out of reach, and is kept only if it reproduces it.
    if (candidate.clamped || options.check_every_solution) {
      const Pose reached = arm.BaseTFlange(q);
      if ((reached.translation() - base_T_flange.translation()).norm() > options.position_tolerance ||
          detail::RotationAngle(reached.linear(), base_T_flange.linear()) > options.orientation_tolerance) {
        continue;
      }
    }
    ++reproduced;
    if (!arm.WrapIntoLimits(q, reference)) {
      ++outside_limits;
      continue;
    }
    const bool known = std::any_of(result.solutions.begin(), result.solutions.end(), [&](const JointVector& s) {
      return (s - q).cwiseAbs().maxCoeff() <= kSameSolution;
    });
    if (!known) result.solutions.push_back(q);
  }
  result.solutions_ignoring_limits = reproduced;
  if (result.solutions.size() > 1) {
    std::array<std::pair<double, std::size_t>, 8> order;
    const std::size_t n = std::min<std::size_t>(result.solutions.size(), order.size());
    for (std::size_t i = 0; i < n; ++i) order[i] = {SquaredDistance(result.solutions[i], reference), i};
    std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n));
    std::vector<JointVector> sorted;
    sorted.reserve(n);
    for (std::size_t i = 0; i < n; ++i) sorted.push_back(std::move(result.solutions[order[i].second]));
    result.solutions = std::move(sorted);
  }
  if (!result.solutions.empty()) {
    result.status = IkStatus::kSolved;
  } else if (reproduced > 0) {
    result.status = IkStatus::kOutsideLimits;
    std::ostringstream out;
    out << "the pose is reachable (" << reproduced << " closed-form solutions) but none within the joint limits";
    result.reason = out.str();
  } else {
    result.status = IkStatus::kUnreachable;
    result.reason = "the pose is outside the workspace of arm '" + arm.Name() + "' (no closed-form solution)";
  }
  return result;
}

}  // namespace tenon::kinematics
