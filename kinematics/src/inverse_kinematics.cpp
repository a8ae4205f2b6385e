#include "tenon/core/error.hpp"
#include "tenon/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "pose_error.hpp"
#include "vector_math.hpp"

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

// At most 8 branches (2 shoulders x 2 elbows x 2 wrists), in fixed storage.
// Early rejection by the joint limits: a branch computed without clamping
// (exact, so it would count as reproducing the target) whose joint computed
// so far has no admissible value is not finished; it is only counted in
// `skipped` (as a solution ignoring the limits). Off when every solution is
// to be checked by forward kinematics.
struct Candidates {
  std::array<Candidate, 8> at;
  int count = 0;
  bool may_skip = false;
  int skipped = 0;
  void Add(const Thetas& theta, bool clamped) {
    if (count < static_cast<int>(at.size())) at[static_cast<std::size_t>(count++)] = {theta, clamped};
  }
};

// A clamped cosine c (or sine) and the non-negative sine (cosine) of the same
// angle, sqrt(1 - c^2): the closed forms need the angle for the answer and
// its cosine and sine for the next step, and take the latter from here rather
// than calling cos and sin again (the cost the profile showed). False if the
// argument is out of range (beyond the edge slack).
bool ClampUnit(double c, double& clamped_value, double& other, bool& clamped) {
  if (!(std::abs(c) <= 1.0 + kEdgeSlack)) return false;
  clamped = clamped || std::abs(c) > 1.0;
  clamped_value = std::clamp(c, -1.0, 1.0);
  other = std::sqrt(std::max(0.0, 1.0 - clamped_value * clamped_value));
  return true;
}

// The base joint's angles theta with  x sin(theta) - y cos(theta) = offset,
// which put a point (x, y) on the plane `offset` away from the base axis, and
// their cosines and sines (by the angle-sum formulas from the point's
// direction phi = atan2(y, x), the caller's, and the asin; no cos or sin
// call). One angle when the point is on the offset circle's edge; the
// reference when the point is on the axis and the offset is zero (the base
// joint is free; phi is then not used).
int BaseAngles(double x, double y, double phi, double offset, double reference, double theta[2], double cos_theta[2],
               double sin_theta[2], bool& clamped) {
  const double r = std::sqrt(x * x + y * y);
  if (r <= kEdgeSlack * (1.0 + std::abs(offset))) {
    if (std::abs(offset) > kEdgeSlack) return 0;
    theta[0] = reference;
    cos_theta[0] = std::cos(reference);
    sin_theta[0] = std::sin(reference);
    clamped = true;  // near the axis: check by forward kinematics
    return 1;
  }
  double ss = 0.0;
  double cs = 0.0;
  if (!ClampUnit(offset / r, ss, cs, clamped)) return 0;
  const double s = std::asin(ss);
  const double cp = x / r;
  const double sp = y / r;
  theta[0] = phi + s;  // cos(phi + s), sin(phi + s)
  cos_theta[0] = cp * cs - sp * ss;
  sin_theta[0] = sp * cs + cp * ss;
  theta[1] = phi + kPi - s;  // -cos(phi - s), -sin(phi - s)
  cos_theta[1] = -(cp * cs + sp * ss);
  sin_theta[1] = -(sp * cs - cp * ss);
  return 2;
}

// Whether DH theta `theta` of joint `index` (0-based) has a value within the
// joint's limits (as WrapIntoLimits would find it).
bool Admits(const SerialArm& arm, int index, double theta) {
  const DhRow& row = arm.Rows()[static_cast<std::size_t>(index)];
  const double q = theta - row.offset;
  // The common case inline (within the limits, hence finite), as Admissible decides it.
  return (q >= row.lower && q <= row.upper) || arm.Admissible(index, q);
}

// (c, s) scaled onto the unit circle (rounding only: the callers' pairs are
// a cosine and a sine up to a common factor).
void Normalise(double& c, double& s) {
  const double n = std::sqrt(c * c + s * s);
  c /= n;
  s /= n;
}

// UR type (K. P. Hawkins, "Analytic inverse kinematics for the Universal
// Robots UR-5/UR-10 arms", 2013), in DH thetas. Axes 2, 3 and 4 are parallel
// to z1, so the origin of frame 5 lies at D = d2 + d3 + d4 along z1 from the
// base, giving theta1; the angle of the tool's z to z1 gives theta5; the
// direction of z1 seen from the tool gives theta6; a planar 2R problem in
// frame 1 gives theta2, theta3 and the sum of 2, 3 and 4 gives theta4.
//
// Hawkins forms T14 = T01^-1 T06 (T45 T56)^-1 as matrix products; only its
// translation's x, y and its first column are needed, and with a1 = a4 = a5
// = a6 = 0 and the twists (90, 0, 0, 90, -90, 0) deg they are written out
// here on the flange's axes x6, y6, z6 (base frame):
//   origin of frame 4 = p5 + d5 (s6 x6 + c6 y6),   p5 = p - d6 z6,
//   x4 = c5 (c6 x6 - s6 y6) - s5 z6,
// then seen from frame 1 (T01^-1: Rz(-theta1), Tz(-d1), Rx(-90 deg)),
// (x, y) -> (c1 x + s1 y, z - d1). The two wrists of a shoulder differ by
// theta5 -> -theta5, theta6 -> theta6 + pi (s5, c6, s6 change sign), which
// turns x4 over (theta234 + pi) and moves frame 4's origin: one atan2 each
// of theta6 and theta234 serves both wrists away from the singularity.
// Inverse trigonometry only: one asin and atan2 for theta1, one acos a
// shoulder, one atan2 for theta6 and one for theta2 + theta3 + theta4 a
// shoulder, one acos (theta3) a wrist and one atan2 an elbow (theta2, as one
// difference of angles); every cosine and sine comes from those arguments.
void SolveThreeParallel(const SerialArm& arm, const Pose& base_T_flange, const Thetas& reference, Candidates& out) {
  const auto& rows = arm.Rows();
  const double d1 = rows[0].d;
  const double a2 = rows[1].a;
  const double a3 = rows[2].a;
  const double offset = rows[1].d + rows[2].d + rows[3].d;
  const double d5 = rows[4].d;
  const double d6 = rows[5].d;
  const double squares23 = a2 * a2 + a3 * a3;
  const double inverse_2a2a3 = 1.0 / (2.0 * a2 * a3);
  const Eigen::Matrix3d& r = base_T_flange.linear();
  const Eigen::Vector3d x6 = r.col(0);
  const Eigen::Vector3d y6 = r.col(1);
  const Eigen::Vector3d z6 = r.col(2);
  const Eigen::Vector3d p5 = base_T_flange.translation() - d6 * z6;

  double theta1[2];
  double cos1[2];
  double sin1[2];
  bool clamped1 = false;
  const int n1 =
      BaseAngles(p5.x(), p5.y(), std::atan2(p5.y(), p5.x()), offset, reference[0], theta1, cos1, sin1, clamped1);
  for (int i1 = 0; i1 < n1; ++i1) {
    const double c1 = cos1[i1];
    const double s1 = sin1[i1];
    // z1 = (s1, -c1, 0); the tool's z makes angle theta5 with it.
    double c5 = 0.0;
    double s5_abs = 0.0;
    bool clamped5 = clamped1;
    if (!ClampUnit(z6.x() * s1 - z6.y() * c1, c5, s5_abs, clamped5)) continue;
    const double t5 = std::acos(c5);
    const bool singular = !(s5_abs > kSingularSine);
    // The first wrist's theta6 (theta5 >= 0), and its cosine and sine.
    double theta6_first = reference[5];
    double c6_first = 0.0;
    double s6_first = 0.0;
    if (!singular) {
      // z1 in the flange frame is (c6 s5, -s6 s5, c5).
      c6_first = (x6.x() * s1 - x6.y() * c1) / s5_abs;
      s6_first = (-y6.x() * s1 + y6.y() * c1) / s5_abs;
      theta6_first = std::atan2(s6_first, c6_first);
      Normalise(c6_first, s6_first);
    } else {
      c6_first = std::cos(theta6_first);
      s6_first = std::sin(theta6_first);
    }
    double theta234_first = 0.0;
    for (const double sign5 : {1.0, -1.0}) {
      const double theta5 = sign5 * t5;
      const double s5 = sign5 * s5_abs;
      // Away from the singularity the second wrist's (c6, s6) is the
      // first's negated; at it, theta6 keeps the reference.
      const double turn6 = singular ? 1.0 : sign5;
      const double c6 = turn6 * c6_first;
      const double s6 = turn6 * s6_first;
      const double theta6 = singular || sign5 > 0 ? theta6_first : theta6_first + kPi;
      // Frame 4's origin and x axis (base frame), then seen from frame 1.
      const Eigen::Vector3d o4 = p5 + d5 * (s6 * x6 + c6 * y6);
      const double px = c1 * o4.x() + s1 * o4.y();
      const double py = o4.z() - d1;
      double theta234 = theta234_first + kPi;
      if (sign5 > 0 || singular) {
        const Eigen::Vector3d x4 = c5 * (c6 * x6 - s6 * y6) - s5 * z6;
        theta234 = std::atan2(x4.z(), c1 * x4.x() + s1 * x4.y());
        if (sign5 > 0) theta234_first = theta234;
      }
      double c3 = 0.0;
      double s3_abs = 0.0;
      bool clamped = clamped5;
      if (!ClampUnit((px * px + py * py - squares23) * inverse_2a2a3, c3, s3_abs, clamped)) continue;
      // Both elbows exist; none is finished if theta1, theta5 or theta6 is
      // out of the limits.
      const bool skip = out.may_skip && !clamped;
      if (skip && !(Admits(arm, 0, theta1[i1]) && Admits(arm, 4, theta5) && Admits(arm, 5, theta6))) {
        out.skipped += 2;
        continue;
      }
      const double t3 = std::acos(c3);
      const double along = a2 + a3 * c3;
      for (const double sign : {1.0, -1.0}) {
        const double theta3 = sign * t3;
        if (skip && !Admits(arm, 2, theta3)) {
          ++out.skipped;
          continue;
        }
        // atan2(py, px) - atan2(b, along) as one atan2 of the product of the
        // two directions, one conjugated.
        const double b = sign * a3 * s3_abs;
        const double theta2 = std::atan2(py * along - px * b, px * along + py * b);
        out.Add({theta1[i1], theta2, theta3, theta234 - theta2 - theta3, theta5, theta6}, clamped);
      }
    }
  }
}

// Up to N atan2 arguments gathered for one batched call (detail::Atan2Many).
template <int N>
struct Atan2Batch {
  double y[N];
  double x[N];
  int count = 0;
  // Adds atan2(y, x); returns where its angle will be.
  int Add(double y_value, double x_value) {
    y[count] = y_value;
    x[count] = x_value;
    return count++;
  }
  void Evaluate(double* angles) const { detail::Atan2Many(y, x, angles, count); }
};

// PUMA type (Paul, Shimano and Mayer 1981; Craig, ch. 4), in DH thetas. The
// wrist centre (origin of frame 4, where axes 4, 5 and 6 meet) lies d6 back
// along the tool's z and depends on theta1-3 only: theta1 from its lateral
// offset D = d2 + d3, theta2 and theta3 from a planar 2R problem with the
// forearm (a3, d4) as one link; then R36 = Rz(theta4) Ry(-theta5) Rz(theta6),
// a ZYZ decomposition. The two wrists of an arm differ by theta5 -> -theta5,
// theta4 -> theta4 + pi, theta6 -> theta6 + pi (the third column's and the
// product's signs flip), so one atan2 each serves both away from the wrist
// singularity.
//
// No angle is an argument of a later step: each step goes on from the
// cosines and sines it has at hand, and the inverse functions only give the
// answer's angles. So they are taken together, in batches (detail::Atan2Many,
// AcosMany: two a call where the vector library is there): the wrist point's
// direction with the forearm's angle beta; the two shoulders' elbow acos;
// the elbows' theta2; the wrists' theta5, theta4 and theta6. Each batch is
// after the early rejection its angles allow (theta1 and theta3 before
// theta2, theta2 before the wrist), so the same branches are finished and
// counted as before, in the same order.
void SolveSphericalWrist(const SerialArm& arm, const Pose& base_T_flange, const Thetas& reference,
                         Candidates& out) {
  const auto& rows = arm.Rows();
  const double d1 = rows[0].d;
  const double a2 = rows[1].a;
  const double offset = rows[1].d + rows[2].d;
  const double a3 = rows[2].a;
  const double d4 = rows[3].d;
  const double d6 = rows[5].d;
  const double forearm = std::sqrt(a3 * a3 + d4 * d4);
  const double cos_beta = a3 / forearm;
  const double sin_beta = d4 / forearm;
  const Eigen::Matrix3d& r06 = base_T_flange.linear();
  const Eigen::Vector3d wrist = base_T_flange.translation() - d6 * r06.col(2);

  // The wrist point's direction phi and the forearm's beta.
  Atan2Batch<2> direction_batch;
  direction_batch.Add(wrist.y(), wrist.x());
  direction_batch.Add(d4, a3);
  double directions[2];
  direction_batch.Evaluate(directions);
  const double beta = directions[1];
  double theta1[2];
  double cos1[2];
  double sin1[2];
  bool clamped1 = false;
  const int n1 = BaseAngles(wrist.x(), wrist.y(), directions[0], offset, reference[0], theta1, cos1, sin1, clamped1);

  // Each shoulder's planar 2R problem: the elbow's cosine, then both acos.
  struct Shoulder {
    double x = 0.0;
    double y = 0.0;
    double cos_phi = 1.0;  // the acos argument (1 where the shoulder has no elbow: unused)
    double sin_phi_abs = 0.0;
    bool clamped = false;
    bool exists = false;
  };
  Shoulder shoulders[2];
  double cos_phi[2] = {1.0, 1.0};
  for (int i1 = 0; i1 < n1; ++i1) {
    Shoulder& sh = shoulders[i1];
    sh.x = cos1[i1] * wrist.x() + sin1[i1] * wrist.y();
    sh.y = wrist.z() - d1;
    sh.clamped = clamped1;
    sh.exists = ClampUnit((sh.x * sh.x + sh.y * sh.y - a2 * a2 - forearm * forearm) / (2.0 * a2 * forearm),
                          sh.cos_phi, sh.sin_phi_abs, sh.clamped);
    cos_phi[i1] = sh.exists ? sh.cos_phi : 1.0;
  }
  double phi_abs[2];
  detail::AcosMany(cos_phi, phi_abs, n1);

  // The elbows (two a shoulder), theta3 and theta2's atan2 arguments; none
  // is finished if theta1 or theta3 is out of the limits.
  struct Elbow {
    int shoulder = 0;
    double sin_phi = 0.0;
    double theta3 = 0.0;
    double c2 = 0.0;  // cos and sin of theta2 up to a common factor
    double s2 = 0.0;
    bool skip = false;
  };
  Elbow elbows[4];
  Atan2Batch<4> theta2_batch;  // one a elbow, in the same order
  for (int i1 = 0; i1 < n1; ++i1) {
    const Shoulder& sh = shoulders[i1];
    if (!sh.exists) continue;
    const double along = a2 + forearm * sh.cos_phi;
    // Every elbow of this shoulder exists, and each has two wrists.
    const bool skip = out.may_skip && !sh.clamped;
    const bool admits1 = !skip || Admits(arm, 0, theta1[i1]);
    for (const double sign_phi : {1.0, -1.0}) {
      const double sin_phi = sign_phi * sh.sin_phi_abs;
      const double theta3 = sign_phi * phi_abs[i1] - beta;
      if (skip && !(admits1 && Admits(arm, 2, theta3))) {
        out.skipped += 2;
        continue;
      }
      // theta2 = atan2(y, x) - atan2(forearm sin(phi), along), as one atan2.
      const double b = forearm * sin_phi;
      const double c2 = sh.x * along + sh.y * b;
      const double s2 = sh.y * along - sh.x * b;
      elbows[theta2_batch.Add(s2, c2)] = {i1, sin_phi, theta3, c2, s2, skip};
    }
  }
  const int n_elbows = theta2_batch.count;
  double theta2[4];
  theta2_batch.Evaluate(theta2);

  // Each elbow's wrist (none if theta2 is out of the limits): the atan2
  // arguments of theta5, theta4 and theta6, or, at the wrist singularity,
  // the two solutions themselves.
  struct Wrist {
    bool finished = false;
    bool singular = false;
    int first = 0;  // of its three angles in the batch
    Thetas singular_theta[2];
  };
  Wrist wrists[4];
  Atan2Batch<12> wrist_batch;
  for (int e = 0; e < n_elbows; ++e) {
    const Elbow& elbow = elbows[e];
    const int i1 = elbow.shoulder;
    if (elbow.skip && !Admits(arm, 1, theta2[e])) {
      out.skipped += 2;
      continue;
    }
    Wrist& w = wrists[e];
    w.finished = true;
    double c2 = elbow.c2;
    double s2 = elbow.s2;
    Normalise(c2, s2);
    const double cos_phi_e = shoulders[i1].cos_phi;
    const double c3 = cos_phi_e * cos_beta + elbow.sin_phi * sin_beta;
    const double s3 = elbow.sin_phi * cos_beta - cos_phi_e * sin_beta;
    const double c1 = cos1[i1];
    const double s1 = sin1[i1];
    // R03 = Rz(t1) Rx(90) Rz(t2 + t3) Rx(-90) = Rz(t1) Ry(-(t2 + t3)).
    const double c23 = c2 * c3 - s2 * s3;
    const double s23 = s2 * c3 + c2 * s3;
    Eigen::Matrix3d r03;
    r03 << c1 * c23, -s1, -c1 * s23,  //
        s1 * c23, c1, -s1 * s23,      //
        s23, 0.0, c23;
    const Eigen::Matrix3d m = r03.transpose() * r06;
    // Third column of Rz(t4) Ry(-t5) Rz(t6) is (-c4 s5, -s4 s5, c5).
    const double s5_abs = std::sqrt(m(0, 2) * m(0, 2) + m(1, 2) * m(1, 2));
    const double norm5 = std::sqrt(s5_abs * s5_abs + m(2, 2) * m(2, 2));
    const double c5 = m(2, 2) / norm5;
    if (s5_abs > kSingularSine) {
      const double s5 = s5_abs / norm5;
      const double c4 = -m(0, 2) / s5_abs;
      const double s4 = -m(1, 2) / s5_abs;
      // Rz(theta6) = Ry(theta5) Rz(-theta4) M: theta6 from the whole
      // matrix, so that it stays exact as the wrist nears its singularity.
      // Only the first column of the product is needed.
      const double u0 = c4 * m(0, 0) + s4 * m(1, 0);  // Rz(-theta4) M, column 0
      const double u1 = -s4 * m(0, 0) + c4 * m(1, 0);
      w.first = wrist_batch.Add(s5_abs, m(2, 2));  // theta5
      wrist_batch.Add(s4, c4);                      // theta4
      wrist_batch.Add(u1, c5 * u0 + s5 * m(2, 0));  // theta6
    } else {
      // Singular wrist: theta4 is free and takes the reference; theta6
      // makes up the sum (both signs of the vanishing theta5 kept).
      w.singular = true;
      const double theta4 = reference[3];
      const double c4 = std::cos(theta4);
      const double s4 = std::sin(theta4);
      const double u0 = c4 * m(0, 0) + s4 * m(1, 0);
      const double u1 = -s4 * m(0, 0) + c4 * m(1, 0);
      for (int k = 0; k < 2; ++k) {
        const double sign = k == 0 ? 1.0 : -1.0;
        const double theta5 = std::atan2(sign * s5_abs, m(2, 2));
        const double s5 = sign * s5_abs / norm5;
        const double theta6 = std::atan2(u1, c5 * u0 + s5 * m(2, 0));
        w.singular_theta[k] = {theta1[i1], theta2[e], elbow.theta3, theta4, theta5, theta6};
      }
    }
  }
  double wrist_angles[12];
  wrist_batch.Evaluate(wrist_angles);

  for (int e = 0; e < n_elbows; ++e) {
    const Wrist& w = wrists[e];
    if (!w.finished) continue;
    const Elbow& elbow = elbows[e];
    const bool clamped = shoulders[elbow.shoulder].clamped;
    if (w.singular) {
      out.Add(w.singular_theta[0], clamped);
      out.Add(w.singular_theta[1], clamped);
      continue;
    }
    const double theta5 = wrist_angles[w.first];
    const double theta4 = wrist_angles[w.first + 1];
    const double theta6 = wrist_angles[w.first + 2];
    const double t1 = theta1[elbow.shoulder];
    out.Add({t1, theta2[e], elbow.theta3, theta4, theta5, theta6}, clamped);
    out.Add({t1, theta2[e], elbow.theta3, theta4 + kPi, -theta5, theta6 + kPi}, clamped);
  }
}

// The closed form on a checked target and reference (6 joints, a closed-form
// structure): every branch, checked where clamped, brought into the limits,
// no two alike, nearest the reference first. No heap allocation.
void ClosedFormChecked(const SerialArm& arm, const Pose& world_T_tool, const double* reference,
                       const IkOptions& options, ClosedFormSolutions& out) {
  // Only the first `count` entries of out.q are meaningful: the rest is
  // left as it was (no clearing of the 384 bytes; the profile showed it).
  out.count = 0;
  const Pose base_T_flange =
      arm.WorldTBase().inverse(Eigen::Isometry) * world_T_tool * arm.FlangeTTool().inverse(Eigen::Isometry);
  const auto& rows = arm.Rows();
  Thetas reference_theta;
  for (std::size_t i = 0; i < 6; ++i) reference_theta[i] = reference[i] + rows[i].offset;
  Candidates candidates;
  candidates.may_skip = !options.check_every_solution;
  if (arm.Structure() == ArmStructure::kThreeParallel) {
    SolveThreeParallel(arm, base_T_flange, reference_theta, candidates);
  } else {
    SolveSphericalWrist(arm, base_T_flange, reference_theta, candidates);
  }

  int reproduced = candidates.skipped;
  for (int c = 0; c < candidates.count; ++c) {
    const Candidate& candidate = candidates.at[static_cast<std::size_t>(c)];
    Thetas q;
    bool finite = true;
    for (std::size_t i = 0; i < 6; ++i) {
      q[i] = candidate.theta[i] - rows[i].offset;
      finite = finite && std::isfinite(q[i]);
    }
    if (!finite) continue;
    // A branch computed without clamping is exact up to rounding (also near
    // the singularities: there the free joint's error is compensated by its
    // partner's); one whose acos or asin argument was clamped onto +-1 may
    // miss a target just out of reach, and is kept only if it reproduces it.
    if (candidate.clamped || options.check_every_solution) {
      const Pose reached = arm.BaseTFlange(q.data());
      if ((reached.translation() - base_T_flange.translation()).norm() > options.position_tolerance ||
          detail::RotationAngle(reached.linear(), base_T_flange.linear()) > options.orientation_tolerance) {
        continue;
      }
    }
    ++reproduced;
    if (!arm.WrapIntoLimits(q.data(), reference)) continue;
    bool known = false;
    for (int k = 0; k < out.count && !known; ++k) {
      const Thetas& s = out.q[static_cast<std::size_t>(k)];
      bool same = true;
      for (std::size_t i = 0; i < 6 && same; ++i) same = std::abs(s[i] - q[i]) <= kSameSolution;
      known = same;
    }
    if (!known) out.q[static_cast<std::size_t>(out.count++)] = q;
  }
  out.solutions_ignoring_limits = reproduced;
  if (out.count > 1) {
    // Nearest the reference first, ties in the order found: an insertion
    // sort of (distance, index) over at most 8, then one pass moving the
    // solutions into place through a copy of those that move.
    std::array<std::pair<double, int>, 8> order;
    for (int i = 0; i < out.count; ++i) {
      double sum = 0.0;
      const Thetas& s = out.q[static_cast<std::size_t>(i)];
      for (std::size_t j = 0; j < 6; ++j) sum += (s[j] - reference[j]) * (s[j] - reference[j]);
      std::pair<double, int> entry{sum, i};
      int k = i;
      for (; k > 0 && entry < order[static_cast<std::size_t>(k - 1)]; --k) {
        order[static_cast<std::size_t>(k)] = order[static_cast<std::size_t>(k - 1)];
      }
      order[static_cast<std::size_t>(k)] = entry;
    }
    int first_moved = 0;
    while (first_moved < out.count && order[static_cast<std::size_t>(first_moved)].second == first_moved) ++first_moved;
    if (first_moved < out.count) {
      std::array<Thetas, 8> moved;
      for (int i = first_moved; i < out.count; ++i) moved[static_cast<std::size_t>(i)] = out.q[static_cast<std::size_t>(i)];
      for (int i = first_moved; i < out.count; ++i) {
        out.q[static_cast<std::size_t>(i)] = moved[static_cast<std::size_t>(order[static_cast<std::size_t>(i)].second)];
      }
    }
  }
  if (out.count > 0) {
    out.status = IkStatus::kSolved;
  } else if (reproduced > 0) {
    out.status = IkStatus::kOutsideLimits;
  } else {
    out.status = IkStatus::kUnreachable;
  }
}

void CheckTarget(const Pose& world_T_tool) {
  if (!IsRigid(world_T_tool.matrix(), 1e-9)) {
    throw tenon::InvalidArgument("inverse kinematics: the target world_T_tool is not a rigid transform");
  }
}

void CheckReference(const SerialArm& arm, const JointVector& reference) {
  if (reference.size() != arm.Dof() || !reference.allFinite()) {
    std::ostringstream out;
    out << "inverse kinematics: the reference joint vector must have " << arm.Dof() << " finite values, found "
        << reference.size() << (reference.allFinite() ? "" : " (not all finite)");
    throw tenon::InvalidArgument(out.str());
  }
}

}  // namespace

bool SolveIkClosedForm(const SerialArm& arm, const Pose& world_T_tool, const IkOptions& options,
                       ClosedFormSolutions& out) {
  if (arm.Structure() == ArmStructure::kGeneral) return false;
  CheckTarget(world_T_tool);
  std::array<double, 6> zeros{};
  const double* reference = zeros.data();
  if (options.reference) {
    CheckReference(arm, *options.reference);
    reference = options.reference->data();
  }
  ClosedFormChecked(arm, world_T_tool, reference, options, out);
  return true;
}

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
  CheckTarget(world_T_tool);
  const JointVector reference = options.reference.value_or(JointVector::Zero(arm.Dof()));
  CheckReference(arm, reference);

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
  ClosedFormSolutions found;
  ClosedFormChecked(arm, world_T_tool, reference.data(), options, found);
  result.solutions.reserve(static_cast<std::size_t>(found.count));
  for (int i = 0; i < found.count; ++i) {
    result.solutions.push_back(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(found.q[static_cast<std::size_t>(i)].data()));
  }
  const int reproduced = found.solutions_ignoring_limits;
  result.solutions_ignoring_limits = reproduced;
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
