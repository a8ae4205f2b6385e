// The grasp, chosen by NLopt: candidates on the moving part, each one's
// position and turn optimised for the grasp quality under the opening, the
// fingers' clearance on the solid model and the forbidden features.

#include "tenon/commands/grasp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <nlopt.hpp>

#include "tenon/core/text.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/workspace/gripper.hpp"

namespace tenon::commands {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

bool Round(FeatureType t) { return t == FeatureType::kCylindricalSurface || t == FeatureType::kCylindricalShaft; }
bool Face(FeatureType t) { return t == FeatureType::kRectangularFace || t == FeatureType::kCircularFace; }

/// The in-plane length direction of a face, as the solid model takes it.
Eigen::Vector3d LengthDirection(const Eigen::Vector3d& n) {
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(Eigen::Vector3d::UnitX()), Eigen::Vector3d(Eigen::Vector3d::UnitY())}) {
    const Eigen::Vector3d p = c - n * n.dot(c);
    if (p.norm() > 1e-6) return p.normalized();
  }
  return n.unitOrthogonal();
}

/// One way to hold the part, with its two parameters' meaning.
struct Candidate {
  enum class Kind { kRound, kFaces } kind = Kind::kRound;
  std::vector<int> features;  // the features touched; empty: the body
  std::string name;
  // kRound: axis `axis`, contacts span [lo, hi] along it from `origin`, radius.
  // kFaces: closing along -n_a from face a at `origin` + n_a gap / 2; the
  // contact slides along `u` over [lo, hi].
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ(), u = Eigen::Vector3d::UnitX();
  double lo = 0, hi = 0, radius = 0, gap = 0;
  double opening = 0;
};

struct Placement {
  Eigen::Vector3d a, b;     // contacts, object frame
  Eigen::Vector3d x;        // closing direction, a to b
  Eigen::Vector3d fingers;  // finger length direction (toward the palm), object frame
};

Placement Place(const Candidate& c, double s, double phi) {
  Placement p;
  const double along = c.lo + s * (c.hi - c.lo);
  const double t = 2 * kPi * phi;
  if (c.kind == Candidate::Kind::kRound) {
    const Eigen::Vector3d e1 = c.axis.unitOrthogonal(), e2 = c.axis.cross(e1);
    p.x = std::cos(t) * e1 + std::sin(t) * e2;
    const Eigen::Vector3d mid = c.origin + c.axis * along;
    p.a = mid - p.x * c.radius;
    p.b = mid + p.x * c.radius;
    p.fingers = c.axis.cross(p.x);
  } else {
    p.x = -c.axis;  // axis: face a's outward normal
    const Eigen::Vector3d v = c.axis.cross(c.u);
    const Eigen::Vector3d mid = c.origin + c.u * along;
    p.a = mid + c.axis * c.gap / 2;
    p.b = mid - c.axis * c.gap / 2;
    p.fingers = std::cos(t) * c.u + std::sin(t) * v;
  }
  return p;
}

/// The two finger boxes in the object frame: thickness outward from each
/// contact, width across, length from the fingertip (at the contact) toward
/// the palm.
std::array<Box, 2> Fingers(const Placement& p, const Robot::Gripper& g, double lift) {
  const double width = g.finger[0], thick = g.finger[1], length = g.finger[2];
  std::array<Box, 2> out;
  Eigen::Matrix3d r;
  r.col(0) = p.x;
  r.col(1) = p.fingers;
  r.col(2) = p.x.cross(p.fingers);
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d contact = k == 0 ? p.a : p.b;
    const double side = k == 0 ? -1 : 1;
    Box& b = out[static_cast<std::size_t>(k)];
    b.world_T_box = kinematics::Pose::Identity();
    b.world_T_box.linear() = r;
    b.world_T_box.translation() = contact + side * p.x * (thick / 2 + lift) + p.fingers * (length / 2);
    b.half = Eigen::Vector3d(thick / 2, length / 2, width / 2);
  }
  return out;
}

}  // namespace

Robot::Gripper EffectiveGripper(const Workspace& workspace) { return WorkspaceGripper(workspace); }

double GraspQuality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Robot::Gripper& gripper,
                    const GraspProblem& problem, const Eigen::Vector3d& gravity) {
  const Eigen::Vector3d g = (a + b) / 2;
  const double opening = (b - a).norm();
  const Eigen::Vector3d x = opening > 0 ? Eigen::Vector3d((b - a) / opening) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d weight = problem.mass * kG * gravity;
  const Eigen::Vector3d push = -problem.push * problem.load_axis.normalized();
  const Eigen::Vector3d force = weight + push;
  const Eigen::Vector3d torque = (Eigen::Vector3d::Zero() - g).cross(weight) + (problem.load_point - g).cross(push) +
                                 problem.torque * problem.load_axis.normalized();
  const double mu = gripper.friction, f = gripper.force.max;
  const double rho = gripper.finger[0] / 3;  // soft finger: (2/3) mu F R on a pad of radius R = width / 2
  const double tangential = (force - x * x.dot(force)).norm();
  const double about_x = std::abs(torque.dot(x));
  const double across = (torque - x * x.dot(torque)).norm();
  double worst = 0;  // the load's share of each capacity
  worst = std::max(worst, tangential / std::max(2 * mu * f, 1e-12));
  worst = std::max(worst, about_x / std::max(2 * mu * f * rho, 1e-12));
  worst = std::max(worst, across / std::max(mu * f * opening, 1e-12));
  return worst > 0 ? std::min(1.0 / worst, 1e6) : 1e6;
}

std::vector<int> ObstaclesMeeting(const Solids& solids, const std::vector<GraspProblem::Obstacle>& obstacles,
                                  const Eigen::AlignedBox3d& region) {
  std::vector<int> near;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const GraspProblem::Obstacle& ob = obstacles[i];
    if (ob.carried) continue;  // they move with the part: not the stationary subassembly
    const Eigen::AlignedBox3d& local = solids.part(ob.object).bounding_box();
    Eigen::AlignedBox3d world;
    if (!local.isEmpty())
      for (int k = 0; k < 8; ++k) world.extend(ob.world_T_object * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
    if (!world.isEmpty() && world.intersects(region)) near.push_back(static_cast<int>(i));
  }
  return near;
}

Grasp ChooseGrasp(const Workspace& ws, const GraspProblem& pr, bool& ok, const GraspOptions& options, ClearanceScope* scope) {
  const Object& o = ws.objects[static_cast<std::size_t>(pr.object)];
  Robot::Gripper gripper = EffectiveGripper(ws);
  if (!ws.robot.gripper.given) {
    // The default fingers are sized to the part they hold: width, thickness
    // and length 0.25, 0.1 and 1 of its smallest extent.
    const double small = o.size.minCoeff() > 0 ? o.size.minCoeff() : o.size.maxCoeff();
    if (small > 0) gripper.finger = Eigen::Vector3d(0.25, 0.1, 1.0) * small;
  }
  const double width = gripper.finger[0], thick = gripper.finger[1];
  const double scale = std::max(o.size.maxCoeff(), 1e-9);
  Grasp grasp;
  ok = false;
  // Forbidden features: excluded (mating, used), hidden, grasp: false.
  std::vector<int> forbidden;
  for (int i = 0; i < static_cast<int>(o.features.size()); ++i) {
    const Feature& f = o.features[static_cast<std::size_t>(i)];
    const bool excluded = std::find(pr.excluded.begin(), pr.excluded.end(), i) != pr.excluded.end();
    if (excluded || !f.graspable) forbidden.push_back(i);
    if (Round(f.type) || Face(f.type)) {
      if (excluded) grasp.rejected.push_back(o.name + "." + f.name + ": a mating feature of this or an earlier step");
      else if (!f.graspable) grasp.rejected.push_back(o.name + "." + f.name + ": marked grasp: false");
    }
  }
  auto allowed = [&](int i) { return std::find(forbidden.begin(), forbidden.end(), i) == forbidden.end(); };
  // The length of each forbidden feature the pads may not touch, from its
  // free end (a round one's or an external thread's; unused otherwise): all
  // of it, but of a graspable mating shaft only what enters the receiver.
  std::vector<double> forbidden_span;
  for (int i : forbidden) {
    const Feature& f = o.features[static_cast<std::size_t>(i)];
    double span = f.type == FeatureType::kThread ? f.width : f.height;
    for (const GraspProblem::Entering& in : pr.entering)
      if (in.feature == i && f.type == FeatureType::kCylindricalShaft && f.graspable) span = std::min(span, in.length);
    forbidden_span.push_back(span);
  }

  // The candidates.
  std::vector<Candidate> features, body;
  auto round = [&](std::vector<int> fs, std::string name, const Eigen::Vector3d& centre_of_span, const Eigen::Vector3d& axis,
                   double span, double diameter) {
    Candidate c;
    c.kind = Candidate::Kind::kRound;
    c.features = std::move(fs);
    c.name = std::move(name);
    c.axis = axis.normalized();
    c.origin = centre_of_span;
    const double free = std::max(0.0, span - width) / 2;
    c.lo = -free;
    c.hi = free;
    c.radius = diameter / 2;
    c.opening = diameter;
    return c;
  };
  auto faces = [&](std::vector<int> fs, std::string name, const Eigen::Vector3d& mid, const Eigen::Vector3d& n, double gap,
                   const Eigen::Vector3d& u, double extent) {
    Candidate c;
    c.kind = Candidate::Kind::kFaces;
    c.features = std::move(fs);
    c.name = std::move(name);
    c.axis = n.normalized();
    c.u = u.normalized();
    c.origin = mid;
    c.gap = gap;
    const double free = std::max(0.0, extent - width) / 2;
    c.lo = -free;
    c.hi = free;
    c.opening = gap;
    return c;
  };
  for (int i = 0; i < static_cast<int>(o.features.size()); ++i) {
    const Feature& f = o.features[static_cast<std::size_t>(i)];
    if (!Round(f.type) || !allowed(i)) continue;
    const Eigen::Vector3d n = f.normal.normalized();
    const Eigen::Vector3d mid = f.type == FeatureType::kCylindricalShaft ? Eigen::Vector3d(f.center - n * f.height / 2) : f.center;
    features.push_back(round({i}, o.name + "." + f.name, mid, n, f.height, f.diameter));
  }
  for (int i = 0; i < static_cast<int>(o.features.size()); ++i) {
    const Feature& fi = o.features[static_cast<std::size_t>(i)];
    if (!Face(fi.type) || !allowed(i)) continue;
    for (int j = i + 1; j < static_cast<int>(o.features.size()); ++j) {
      const Feature& fj = o.features[static_cast<std::size_t>(j)];
      if (!Face(fj.type) || !allowed(j)) continue;
      const Eigen::Vector3d ni = fi.normal.normalized();
      if (ni.dot(fj.normal.normalized()) > -0.999) continue;  // not opposite
      const double gap = (fi.center - fj.center).dot(ni);
      if (gap <= 0) continue;  // facing each other: a slot, not an outside grasp
      const Eigen::Vector3d u = LengthDirection(ni);
      const double extent = std::min(fi.type == FeatureType::kCircularFace ? fi.diameter : fi.length,
                                     fj.type == FeatureType::kCircularFace ? fj.diameter : fj.length);
      const Eigen::Vector3d mid = (fi.center + fj.center) / 2;
      features.push_back(faces({i, j}, o.name + "." + fi.name + " and " + o.name + "." + fj.name, mid, ni, gap, u, extent));
    }
  }
  {
    // The body: across a round part's diameter, or across a box's sides.
    const Eigen::Vector3d sz = o.Extents();  // along the part's axes, as its solid
    if (geometry::BaseShapeFromName(o.shape) == geometry::BaseShape::kCylinder) {
      const geometry::InscribedCylinder c = geometry::CylinderInBox(sz);
      body.push_back(round({}, o.name + ".body", Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(c.axis), c.length, c.diameter));
    } else {
      for (int k = 2; k >= 0; --k) {
        const Eigen::Vector3d n = Eigen::Vector3d::Unit(k), u = Eigen::Vector3d::Unit((k + 1) % 3);
        body.push_back(faces({}, o.name + ".body", Eigen::Vector3d::Zero(), n, sz[k], u, sz[(k + 1) % 3]));
      }
    }
  }

  // The obstacles a finger can come near: every point of a finger's box,
  // and of that box's bounding box in any frame (what the clearance's broad
  // phase compares), lies within `reach` of the part's origin less a
  // finger's thickness: the farthest contact of any candidate, plus half the
  // thickness and length to the box's centre, plus sqrt(3) / 2 of the sum of
  // its extents; `reach` takes 3 times the extents' sum for all that. The
  // origin moves from the final pose back along the approach by the
  // standoff. An obstacle whose solid's world box is farther is more than a
  // finger's thickness from every finger, so, the clearance counting no
  // farther than that, leaving it out changes nothing.
  std::vector<const GraspProblem::Obstacle*> near;
  if (pr.solids) {
    double reach = 0;
    for (const std::vector<Candidate>* cs : {&features, &body})
      for (const Candidate& c : *cs)
        reach = std::max(reach, c.origin.norm() + std::max(std::abs(c.lo), std::abs(c.hi)) + std::max(c.radius, c.gap / 2));
    reach += 3 * (thick + gripper.finger[2] + width);
    const Eigen::Vector3d p0 = pr.world_T_final.translation();
    const Eigen::Vector3d p1 = p0 - pr.approach.normalized() * pr.standoff;
    const Eigen::AlignedBox3d swept(p0.cwiseMin(p1) - Eigen::Vector3d::Constant(reach),
                                    p0.cwiseMax(p1) + Eigen::Vector3d::Constant(reach));
    const std::vector<int> meeting = ObstaclesMeeting(*pr.solids, pr.obstacles, swept);
    for (int i : meeting) near.push_back(&pr.obstacles[static_cast<std::size_t>(i)]);
    if (scope) *scope = {swept, meeting};
  } else if (scope) {
    *scope = {};
  }

  // What every evaluation's clearance uses: the part's pose at the final
  // pose (k = 4) and at the four points back along the last approach, and
  // each near obstacle's inverse pose.
  std::array<kinematics::Pose, 5> world_T_parts;
  for (int k = 4; k >= 0; --k) {
    kinematics::Pose shift = kinematics::Pose::Identity();
    shift.translation() = -pr.approach.normalized() * pr.standoff * (4 - k) / 4.0;
    world_T_parts[static_cast<std::size_t>(k)] = shift * pr.world_T_final;
  }
  std::vector<kinematics::Pose> near_inverse;
  for (const GraspProblem::Obstacle* ob : near) near_inverse.push_back(ob->world_T_object.inverse(Eigen::Isometry));
  std::vector<double> bounds;  // an evaluation's ClearanceBound per near obstacle, NaN until needed

  const Eigen::Vector3d gravity = pr.world_T_final.linear().transpose() * -Eigen::Vector3d::UnitZ();
  // With an arm, the contacts lie in the upper half of the part where it is
  // picked (docs/commands.md, "Upper half"), unless no candidate can.
  bool upper = !ws.robot.arm.empty();
  double pick_middle = 0;
  {
    // The part's own box (its `size`, about its origin), not what stands
    // out of it: a peg's shaft does not move its grip up.
    const Eigen::Vector3d half = o.Extents() / 2;
    const Eigen::AlignedBox3d own(-half, half);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int k = 0; k < 8; ++k) {
      const double z = (pr.world_T_pick * own.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k))).z();
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
    pick_middle = (lo + hi) / 2;
  }
  struct Eval {
    double quality = 0;
    double clear = 0;   // <= 0 feasible
    double forbid = 0;  // <= 0 feasible
    std::string blocked;  // why, when not
  };
  int evaluations = 0;
  auto evaluate = [&](const Candidate& c, double s, double phi) {
    ++evaluations;
    Eval e;
    const Placement p = Place(c, s, phi);
    e.quality = GraspQuality(p.a, p.b, gripper, pr, gravity);
    // Forbidden contact: a pad (radius width / 2) on a forbidden feature's footprint.
    e.forbid = -1;
    for (std::size_t j = 0; j < forbidden.size(); ++j) {
      const Feature& f = o.features[static_cast<std::size_t>(forbidden[j])];
      const Eigen::Vector3d n = f.normal.normalized();
      for (const Eigen::Vector3d& q : {p.a, p.b}) {
        double overlap = -1;
        if (Round(f.type) || (f.type == FeatureType::kThread && !f.internal)) {
          const double span = forbidden_span[j];
          const Eigen::Vector3d start = f.type == FeatureType::kCylindricalSurface ? Eigen::Vector3d(f.center + n * span / 2) : f.center;
          const double t = (start - q).dot(n);  // how far back from the end
          const double radial = ((q - start) - n * n.dot(q - start)).norm();
          if (std::abs(radial - f.diameter / 2) < 1e-6 * scale + 1e-9)
            overlap = std::min(t + width / 2, span - t + width / 2) / scale;
        } else {
          const double off = std::abs((q - f.center).dot(n));
          const double lateral = ((q - f.center) - n * n.dot(q - f.center)).norm();
          if (off < 1e-6 * scale + 1e-9) overlap = (f.ProfileSize() / 2 + width / 2 - lateral) / scale;
        }
        if (overlap > e.forbid) {
          e.forbid = overlap;
          if (overlap > 0) e.blocked = "a finger touches " + o.name + "." + f.name;
        }
      }
    }
    if (upper) {
      const double below = (pick_middle - std::min((pr.world_T_pick * p.a).z(), (pr.world_T_pick * p.b).z())) / scale - 1e-9;
      if (below > e.forbid) {
        e.forbid = below;
        if (below > 0) e.blocked = "a contact below the middle of " + o.name + "'s height where it is picked";
      }
    }
    // Clearance on the solid model.
    e.clear = -1;
    if (pr.solids) {
      double least = std::numeric_limits<double>::infinity();
      const GraspProblem::Obstacle* where = nullptr;  // the least's obstacle, and whether at the final pose
      bool where_final = false;
      const auto fingers = Fingers(p, gripper, 0);
      // The finger boxes at the five points (k = 4, the final pose, first)
      // and a ball holding them all: an obstacle whose bound from that ball
      // is no less than the least clearance found cannot lower it, and is
      // not tested again in this evaluation (the least, and the part it
      // names, are the same).
      std::array<std::array<Box, 2>, 5> w;
      Eigen::Vector3d ball = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < 5; ++k)
        for (std::size_t f = 0; f < 2; ++f) {
          w[k][f] = fingers[f];
          w[k][f].world_T_box = world_T_parts[k] * fingers[f].world_T_box;
          ball += w[k][f].world_T_box.translation() / 10.0;
        }
      double radius = 0;
      for (const auto& at : w)
        for (const Box& f : at) radius = std::max(radius, (f.world_T_box.translation() - ball).norm() + f.half.norm());
      bounds.assign(near.size(), std::numeric_limits<double>::quiet_NaN());
      for (int k = 4; k >= 0; --k) {
        for (std::size_t i = 0; i < near.size(); ++i) {
          const GraspProblem::Obstacle& ob = *near[i];
          if (std::isfinite(least)) {
            if (std::isnan(bounds[i])) bounds[i] = pr.solids->ClearanceBound(ball, radius, ob.object, ob.world_T_object);
            if (std::min(thick, bounds[i]) >= least) continue;
          }
          for (const Box& f : w[static_cast<std::size_t>(k)]) {
            // Beyond thick: thick; only a result below `least` is kept.
            const double cl = pr.solids->Clearance(f, ob.object, ob.world_T_object, near_inverse[i], thick, least);
            if (cl < least) {
              least = cl;
              where = &ob;
              where_final = k == 4;
            }
          }
        }
      }
      // Exact contact is not a collision (as in the accessibility query): a
      // finger may rest flush on a part, not cut into it. Clearance beyond a
      // finger's thickness counts as that much (the obstacles beyond it are
      // not tested, above).
      least = std::min(least, thick);
      e.clear = (-1e-3 * thick - least) / std::max(thick, 1e-12);
      if (e.clear > 0 && e.blocked.empty() && where)
        e.blocked = "fingers hit " + ws.objects[static_cast<std::size_t>(where->object)].name +
                    (where_final ? " at the final pose" : " on the last approach");
    }
    return e;
  };

  struct Best {
    bool found = false;
    double quality = 0, s = 0, phi = 0;
    const Candidate* c = nullptr;
  } best;
  auto optimise = [&](const Candidate& c, std::string& reason) -> std::optional<std::pair<double, double>> {
    double bq = -1, bs = 0, bp = 0;
    Eval least_bad;
    double least_violation = std::numeric_limits<double>::infinity();
    auto consider = [&](double s, double phi, const Eval& e) {
      const double violation = std::max(e.clear, e.forbid);
      if (violation <= 0 && e.quality > bq) bq = e.quality, bs = s, bp = phi;
      if (violation > 0 && violation < least_violation) least_violation = violation, least_bad = e;
    };
    if (options.search == GraspSearch::kGrid) {
      const int n = std::max(options.grid, 2);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double s = static_cast<double>(i) / (n - 1), phi = static_cast<double>(j) / n;
          consider(s, phi, evaluate(c, s, phi));
        }
    } else {
      // COBYLA asks for the objective and each constraint at one point in
      // turn: one evaluation serves the three.
      struct Data {
        decltype(evaluate)* f;
        const Candidate* c;
        decltype(consider)* keep;
        double x0 = -1, x1 = -1;
        Eval last;
        const Eval& At(const double* x) {
          if (x[0] != x0 || x[1] != x1) {
            last = (*f)(*c, x[0], x[1]);
            (*keep)(x[0], x[1], last);
            x0 = x[0];
            x1 = x[1];
          }
          return last;
        }
      } data{&evaluate, &c, &consider};
      // Starts: both ends and the middle of the feature, four turns each
      // (the fingers' clearance makes the landscape patchy); a short COBYLA
      // run from each.
      std::vector<std::array<double, 2>> starts;
      for (double s0 : {0.0, 0.5, 1.0})
        for (double p0 : {0.0, 0.25, 0.5, 0.75}) starts.push_back({s0, p0});
      for (const auto& st : starts) {
        nlopt::opt opt(nlopt::LN_COBYLA, 2);
        opt.set_lower_bounds({0.0, 0.0});
        opt.set_upper_bounds({1.0, 1.0});
        opt.set_min_objective(
            [](unsigned, const double* x, double*, void* raw) -> double {
              const Eval& e = static_cast<Data*>(raw)->At(x);
              return -std::log(std::max(e.quality, 1e-300));
            },
            &data);
        opt.add_inequality_constraint(
            [](unsigned, const double* x, double*, void* raw) -> double {
              return static_cast<Data*>(raw)->At(x).clear;
            },
            &data, 1e-9);
        opt.add_inequality_constraint(
            [](unsigned, const double* x, double*, void* raw) -> double {
              return static_cast<Data*>(raw)->At(x).forbid;
            },
            &data, 1e-9);
        opt.set_xtol_rel(1e-4);
        opt.set_maxeval(15);
        opt.set_initial_step(std::vector<double>{0.2, 0.1});
        std::vector<double> x = {st[0], st[1]};
        double v = 0;
        try {
          opt.optimize(x, v);
        } catch (const std::exception&) {
          // roundoff or the like: the points seen are kept by `consider`.
        }
      }
    }
    if (bq < 0) {
      reason = least_bad.blocked.empty() ? "no position clear of the other parts" : least_bad.blocked;
      return std::nullopt;
    }
    return std::pair{bs, bp};
  };

  auto try_all = [&](const std::vector<Candidate>& cs) {
    for (const Candidate& c : cs) {
      if (c.opening > gripper.opening.max) {
        grasp.rejected.push_back(c.name + ": opening " + FormatNumber(c.opening) + " > " + FormatNumber(gripper.opening.max));
        continue;
      }
      if (c.opening < gripper.opening.min) {
        grasp.rejected.push_back(c.name + ": opening " + FormatNumber(c.opening) + " < " + FormatNumber(gripper.opening.min));
        continue;
      }
      std::string reason;
      const auto at = optimise(c, reason);
      if (!at) {
        grasp.rejected.push_back(c.name + ": " + reason);
        continue;
      }
      const Placement p = Place(c, at->first, at->second);
      const double q = GraspQuality(p.a, p.b, gripper, pr, gravity);
      // The least force that holds the loads with the safety factor.
      const double force = gripper.force.max * pr.safety / q;
      if (force > gripper.force.max) {
        grasp.rejected.push_back(c.name + ": holding the loads with safety " + FormatNumber(pr.safety) + " needs " +
                                 FormatNumber(force) + " N > " + FormatNumber(gripper.force.max) + " N");
        continue;
      }
      if (!best.found || q > best.quality * (1 + 1e-9)) best = {true, q, at->first, at->second, &c};
    }
  };
  const std::vector<std::string> rejected_before = grasp.rejected;
  try_all(features);
  if (!best.found) try_all(body);
  std::string upper_why;
  if (!best.found && upper) {
    // No grasp in the upper half: the same search without the rule.
    upper_why = "no grasp holds " + o.name + " in its upper half where it is picked (";
    for (std::size_t i = rejected_before.size(); i < grasp.rejected.size(); ++i)
      upper_why += (i > rejected_before.size() ? "; " : "") + grasp.rejected[i];
    upper_why += "); ";
    grasp.rejected = rejected_before;
    upper = false;
    try_all(features);
    if (!best.found) try_all(body);
  }
  grasp.evaluations = evaluations;
  if (!best.found) {
    grasp.why = "no grasp of " + o.name + " is feasible (opening " + FormatNumber(gripper.opening.min) + " to " +
                FormatNumber(gripper.opening.max) + ")";
    for (std::size_t i = 0; i < grasp.rejected.size(); ++i) grasp.why += (i ? "; " : ": ") + grasp.rejected[i];
    return grasp;
  }
  ok = true;
  const Candidate& c = *best.c;
  const Placement p = Place(c, best.s, best.phi);
  const Eigen::Vector3d pa = pr.world_T_pick * p.a, pb = pr.world_T_pick * p.b;
  if (c.features.empty()) {
    grasp.features = {{c.name, pa}, {c.name, pb}};
  } else {
    for (std::size_t k = 0; k < 2; ++k) {
      const int fi = c.features[std::min(k, c.features.size() - 1)];
      grasp.features.push_back({o.name + "." + o.features[static_cast<std::size_t>(fi)].name, k == 0 ? pa : pb});
    }
  }
  // Gripper frame at the pick: x closes the jaws, z the approach (from the
  // palm toward the part), y = z x x; at the midpoint of the contacts.
  Eigen::Matrix3d r;
  r.col(0) = (pr.world_T_pick.linear() * p.x).normalized();
  r.col(2) = (pr.world_T_pick.linear() * -p.fingers).normalized();
  r.col(1) = r.col(2).cross(r.col(0));
  grasp.world_T_gripper = kinematics::Pose::Identity();
  grasp.world_T_gripper.linear() = r;
  grasp.world_T_gripper.translation() = (pa + pb) / 2;
  grasp.opening = c.opening;
  grasp.quality = best.quality;
  grasp.force = std::max(gripper.force.min, gripper.force.max * pr.safety / best.quality);
  grasp.position = best.s;
  grasp.turn = best.phi * 360;
  grasp.candidate = c.name;
  for (const Box& f : Fingers(p, gripper, 0)) {
    Box w = f;
    w.world_T_box = pr.world_T_final * f.world_T_box;
    grasp.fingers.push_back(w);
  }
  grasp.why = upper_why + std::string(c.features.empty() ? "no allowed grasp feature fits; across the body, " : "") + c.name +
              ": NLopt COBYLA over the position along it and the turn (" + std::to_string(evaluations) +
              " evaluations), grasp quality " + FormatNumber(best.quality) + " (the loads may grow that much before the full grip slips), opening " +
              FormatNumber(c.opening) +
              (pr.solids ? ", fingers clear of the other parts at the final pose and on the last approach"
                         : ", the fingers' clearance of the other parts not checked (the check is off)") +
              (upper ? ", the contacts in the upper half of the part where it is picked (an arm)" : "");
  return grasp;
}

}  // namespace tenon::commands
