#include "tenon/core/error.hpp"
#include "tenon/kinematics/serial_arm.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tenon::kinematics {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kHalfPi = 0.5 * kPi;
// Twists this close to a multiple of 90 degrees are exact: 90 * pi / 180 in
// doubles is not pi / 2 to the last bit, and exact zeros keep the closed-form
// structures exact.
constexpr double kTwistSnap = 1e-12;
// Values this far outside a joint limit are rounding, clamped onto it.
constexpr double kLimitSlack = 1e-10;

std::string RowName(std::size_t i) {
  std::ostringstream out;
  out << "DH row " << i << " (joint " << i + 1 << ")";
  return out.str();
}

void CheckFinite(std::size_t i, const char* field, double value) {
  if (std::isfinite(value)) return;
  std::ostringstream out;
  out << RowName(i) << ": " << field << " must be a finite number, found " << value;
  throw tenon::InvalidArgument(out.str());
}

void CheckRigid(const Pose& pose, const char* what) {
  if (!IsRigid(pose.matrix(), 1e-9)) {
    throw tenon::InvalidArgument(std::string(what) +
                                " must be a rigid transform (orthonormal rotation, determinant +1, finite)");
  }
}

// cos and sin of a twist, exact for multiples of 90 degrees.
std::pair<double, double> CosSin(double alpha) {
  const double quarter = std::round(alpha / kHalfPi);
  if (std::abs(alpha - quarter * kHalfPi) <= kTwistSnap) {
    switch (((static_cast<long long>(quarter) % 4) + 4) % 4) {
      case 0: return {1.0, 0.0};
      case 1: return {0.0, 1.0};
      case 2: return {-1.0, 0.0};
      default: return {0.0, -1.0};
    }
  }
  return {std::cos(alpha), std::sin(alpha)};
}

bool Near(double value, double target) { return std::abs(value - target) <= kTwistSnap; }

ArmStructure Classify(const std::vector<DhRow>& rows, double reach) {
  if (rows.size() != 6) return ArmStructure::kGeneral;
  const double zero = 1e-12 * reach;
  auto is_zero = [&](double v) { return std::abs(v) <= zero; };
  auto alphas_are = [&](double a1, double a2, double a3, double a4, double a5, double a6) {
    return Near(rows[0].alpha, a1) && Near(rows[1].alpha, a2) && Near(rows[2].alpha, a3) &&
           Near(rows[3].alpha, a4) && Near(rows[4].alpha, a5) && Near(rows[5].alpha, a6);
  };
  // UR type (Hawkins 2013): a1 = a4 = a5 = a6 = 0, joints 2, 3, 4 parallel.
  if (alphas_are(kHalfPi, 0, 0, kHalfPi, -kHalfPi, 0) && is_zero(rows[0].a) && is_zero(rows[3].a) &&
      is_zero(rows[4].a) && is_zero(rows[5].a) && !is_zero(rows[1].a) && !is_zero(rows[2].a)) {
    return ArmStructure::kThreeParallel;
  }
  // PUMA type: a1 = a4 = a5 = a6 = 0 and d5 = 0, so axes 4, 5, 6 meet at the
  // origin of frame 4 (the wrist centre).
  if (alphas_are(kHalfPi, 0, -kHalfPi, kHalfPi, -kHalfPi, 0) && is_zero(rows[0].a) && is_zero(rows[3].a) &&
      is_zero(rows[4].a) && is_zero(rows[5].a) && is_zero(rows[4].d) && !is_zero(rows[1].a) &&
      !(is_zero(rows[2].a) && is_zero(rows[3].d))) {
    return ArmStructure::kSphericalWrist;
  }
  return ArmStructure::kGeneral;
}

// (r, p) <- (r, p) * Rz(theta) Tz(d) Tx(a) Rx(alpha), written out on the
// columns c0, c1, c2 of r: new c0 = ct c0 + st c1, u = -st c0 + ct c1,
// new c1 = ca u + sa c2, new c2 = ca c2 - sa u, p += a (new c0) + d c2. A
// third of the work of a general 4x4 product, and no expression templates to
// inline in unoptimised builds.
void AppendLink(double* r, double* p, double ct, double st, double ca, double sa, double a, double d) {
  for (int k = 0; k < 3; ++k) {
    const double c0 = r[k];
    const double c1 = r[3 + k];
    const double c2 = r[6 + k];
    const double x = ct * c0 + st * c1;
    const double u = ct * c1 - st * c0;
    p[k] += a * x + d * c2;
    r[k] = x;
    r[3 + k] = ca * u + sa * c2;
    r[6 + k] = ca * c2 - sa * u;
  }
}

}  // namespace

const char* ArmStructureName(ArmStructure structure) {
  switch (structure) {
    case ArmStructure::kGeneral: return "general";
    case ArmStructure::kThreeParallel: return "three-parallel";
    case ArmStructure::kSphericalWrist: return "spherical-wrist";
  }
  return "general";
}

SerialArm::SerialArm(std::vector<DhRow> rows, const Pose& world_T_base, const Pose& flange_T_tool,
                     std::string name)
    : rows_(std::move(rows)), world_T_base_(world_T_base), flange_T_tool_(flange_T_tool), name_(std::move(name)) {
  if (rows_.empty()) {
    throw tenon::InvalidArgument("DH rows: an arm needs at least one row, found none");
  }
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const DhRow& row = rows_[i];
    CheckFinite(i, "a", row.a);
    CheckFinite(i, "alpha", row.alpha);
    CheckFinite(i, "d", row.d);
    CheckFinite(i, "offset", row.offset);
    CheckFinite(i, "lower limit", row.lower);
    CheckFinite(i, "upper limit", row.upper);
    if (row.lower > row.upper) {
      std::ostringstream out;
      out << RowName(i) << ": limits must have lower <= upper, found lower " << row.lower << " > upper "
          << row.upper << " (rad)";
      throw tenon::InvalidArgument(out.str());
    }
  }
  CheckRigid(world_T_base_, "world_T_base");
  CheckRigid(flange_T_tool_, "flange_T_tool");
  double reach = 0.0;
  for (const DhRow& row : rows_) {
    const auto [c, s] = CosSin(row.alpha);
    cos_alpha_.push_back(c);
    sin_alpha_.push_back(s);
    reach += std::abs(row.a) + std::abs(row.d);
  }
  reach_ = std::max(1.0, reach);
  structure_ = Classify(rows_, reach_);
}

void SerialArm::SetWorldTBase(const Pose& world_T_base) {
  CheckRigid(world_T_base, "world_T_base");
  world_T_base_ = world_T_base;
}

void SerialArm::SetFlangeTTool(const Pose& flange_T_tool) {
  CheckRigid(flange_T_tool, "flange_T_tool");
  flange_T_tool_ = flange_T_tool;
}

JointVector SerialArm::LowerLimits() const {
  JointVector v(Dof());
  for (int i = 0; i < Dof(); ++i) v[i] = rows_[static_cast<std::size_t>(i)].lower;
  return v;
}

JointVector SerialArm::UpperLimits() const {
  JointVector v(Dof());
  for (int i = 0; i < Dof(); ++i) v[i] = rows_[static_cast<std::size_t>(i)].upper;
  return v;
}

void SerialArm::CheckSize(const JointVector& q, const char* what) const {
  if (q.size() == Dof()) return;
  std::ostringstream out;
  out << what << ": the joint vector has " << q.size() << " values, the arm '" << name_ << "' has " << Dof()
      << " joints";
  throw tenon::InvalidArgument(out.str());
}

bool SerialArm::WithinLimits(const JointVector& q, double tolerance) const {
  CheckSize(q, "WithinLimits");
  for (int i = 0; i < Dof(); ++i) {
    const DhRow& row = rows_[static_cast<std::size_t>(i)];
    if (!(q[i] >= row.lower - tolerance && q[i] <= row.upper + tolerance)) return false;
  }
  return true;
}

bool SerialArm::WrapIntoLimits(JointVector& q, const JointVector& reference) const {
  CheckSize(q, "WrapIntoLimits");
  CheckSize(reference, "WrapIntoLimits (reference)");
  return WrapIntoLimits(q.data(), reference.data());
}

bool SerialArm::WrapIntoLimits(double* q, const double* reference) const {
  for (int i = 0; i < Dof(); ++i) {
    const DhRow& row = rows_[static_cast<std::size_t>(i)];
    const double v = q[i];
    if (!std::isfinite(v)) return false;
    // Within the limits and within half a turn of the reference: no other
    // admissible turn is nearer.
    if (v >= row.lower && v <= row.upper && std::abs(v - reference[i]) <= kPi) continue;
    // The admissible turns k put v + 2 pi k in [lower, upper] (with slack);
    // of those, the one nearest the reference.
    constexpr double kTurnsPerRad = 1.0 / kTwoPi;
    const double k_min = std::ceil((row.lower - kLimitSlack - v) * kTurnsPerRad);
    const double k_max = std::floor((row.upper + kLimitSlack - v) * kTurnsPerRad);
    if (k_min > k_max) return false;
    const double k_near = std::round((reference[i] - v) * kTurnsPerRad);
    const double k = std::clamp(k_near, k_min, k_max);
    q[i] = std::clamp(v + kTwoPi * k, row.lower, row.upper);
  }
  return true;
}

bool SerialArm::Admissible(int index, double v) const {
  const DhRow& row = rows_[static_cast<std::size_t>(index)];
  if (!std::isfinite(v)) return false;
  // A range of a full turn or more admits every value (the UR5e's +-360 deg).
  if ((v >= row.lower && v <= row.upper) || row.upper - row.lower >= kTwoPi) return true;
  // As WrapIntoLimits: some turn k puts v + 2 pi k in [lower, upper] (with slack).
  constexpr double kTurnsPerRad = 1.0 / kTwoPi;
  return std::ceil((row.lower - kLimitSlack - v) * kTurnsPerRad) <=
         std::floor((row.upper + kLimitSlack - v) * kTurnsPerRad);
}

Pose SerialArm::LinkTransform(int i, double q_i) const {
  const double theta = q_i + rows_[static_cast<std::size_t>(i - 1)].offset;
  return LinkTransformCosSin(i, std::cos(theta), std::sin(theta));
}

Pose SerialArm::LinkTransformCosSin(int i, double ct, double st) const {
  const std::size_t r = static_cast<std::size_t>(i - 1);
  const DhRow& row = rows_[r];
  const double ca = cos_alpha_[r];
  const double sa = sin_alpha_[r];
  Pose t;
  t.matrix() << ct, -st * ca, st * sa, row.a * ct,  //
      st, ct * ca, -ct * sa, row.a * st,            //
      0.0, sa, ca, row.d,                           //
      0.0, 0.0, 0.0, 1.0;
  return t;
}

Pose SerialArm::Chain(const double* q, const Pose& start) const {
  Eigen::Matrix3d r = start.linear();  // column-major, as AppendLink reads it
  Eigen::Vector3d p = start.translation();
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const double theta = q[i] + rows_[i].offset;
    AppendLink(r.data(), p.data(), std::cos(theta), std::sin(theta), cos_alpha_[i], sin_alpha_[i], rows_[i].a,
               rows_[i].d);
  }
  Pose t = Pose::Identity();
  t.linear() = r;
  t.translation() = p;
  return t;
}

Pose SerialArm::BaseTFlange(const JointVector& q) const {
  CheckSize(q, "BaseTFlange");
  return Chain(q.data(), Pose::Identity());
}

Pose SerialArm::BaseTFlange(const double* q) const { return Chain(q, Pose::Identity()); }

Pose SerialArm::WorldTTool(const JointVector& q) const {
  CheckSize(q, "WorldTTool");
  return Chain(q.data(), world_T_base_) * flange_T_tool_;
}

std::vector<Pose> SerialArm::WorldTFrames(const JointVector& q) const {
  CheckSize(q, "WorldTFrames");
  std::vector<Pose> frames;
  frames.reserve(static_cast<std::size_t>(Dof()) + 2);
  frames.push_back(world_T_base_);
  for (int i = 1; i <= Dof(); ++i) frames.push_back(frames.back() * LinkTransform(i, q[i - 1]));
  frames.push_back(frames.back() * flange_T_tool_);
  return frames;
}

kinematics::Jacobian SerialArm::ToolJacobian(const JointVector& q) const {
  CheckSize(q, "ToolJacobian");
  const std::vector<Pose> frames = WorldTFrames(q);
  const Eigen::Vector3d tool = frames.back().translation();
  kinematics::Jacobian jacobian(6, Dof());
  // Joint i turns about z of DH frame i-1, through that frame's origin.
  for (int i = 0; i < Dof(); ++i) {
    const Pose& frame = frames[static_cast<std::size_t>(i)];
    const Eigen::Vector3d z = frame.linear().col(2);
    jacobian.block<3, 1>(0, i) = z.cross(tool - frame.translation());
    jacobian.block<3, 1>(3, i) = z;
  }
  return jacobian;
}

}  // namespace tenon::kinematics
