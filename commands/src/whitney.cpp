// Whitney (1982), the relations in closed form. Notation: D hole diameter,
// d peg diameter, c = (D - d) / D, mu friction, theta angular error.

#include "tenon/commands/whitney.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <nlopt.hpp>

#include "tenon/core/text.hpp"

namespace tenon::commands {

double ClearanceRatio(double hole_diameter, double peg_diameter) {
  if (hole_diameter <= 0 || peg_diameter >= hole_diameter) return 0;
  return (hole_diameter - peg_diameter) / hole_diameter;
}

bool WedgingImpossible(double angle, double clearance_ratio, double friction) {
  // Whitney, section on wedging: the two contact forces can point at each
  // other inside their friction cones only if theta0 > c / mu. Frictionless
  // contacts never wedge.
  if (friction <= 0) return true;
  return std::abs(angle) < clearance_ratio / friction;
}

bool CrossesChamfer(double lateral_error, double chamfer, double hole_diameter, double peg_diameter) {
  const double radial_clearance = std::max(0.0, (hole_diameter - peg_diameter) / 2);
  return std::abs(lateral_error) < chamfer + radial_clearance;
}

double TwoPointDepth(double angle, double clearance_ratio, double hole_diameter) {
  // Two-point contact: the peg, tilted by theta in a hole, touches both walls
  // once l theta ~ D - d = c D (small angles).
  if (std::abs(angle) <= 0) return std::numeric_limits<double>::infinity();
  return clearance_ratio * hole_diameter / std::abs(angle);
}

double TiltFromLateralForce(double force, double angular, double center) {
  return angular * force * center;
}

}  // namespace tenon::commands

// ---------------------------------------------------------------------------
// The quasi-static model (docs/commands.md, "Compliance"), after Whitney
// (1982). Planar, small angles. Frame: the hole's axis is z, x across it.
// The robot's error (e, theta) is at the fingertips; the tip is h = tip
// distance ahead of them, the compliance centre `center` ahead, so it is
// L = h - center behind the tip (above it, for a peg coming down).

namespace tenon::commands {

namespace {

constexpr int kGrid = 5;       // error box samples per axis
constexpr int kDepthSamples = 16;  // two-point phase samples

double Sign(double v) { return v < 0 ? -1.0 : 1.0; }

}  // namespace

InsertionForces Insertion(const InsertionTask& t, const Compliance& k, double e, double theta) {
  InsertionForces out;
  const double D = t.hole_diameter, d = t.peg_diameter, mu = std::max(t.friction, 0.0);
  const double s = std::max(0.0, (D - d) / 2);  // radial clearance
  const double cD = std::max(0.0, D - d);       // c D
  const double r = d / 2;
  const double L = t.tip_distance - k.center;
  const double e_tip = e;  // Whitney's errors are the tip's: lateral e, angular theta
  out.two_point_depth = std::numeric_limits<double>::infinity();
  out.phase = "free";
  // Chamfer crossing: the tip must land on the chamfer or in the hole.
  out.crosses_chamfer = std::abs(e_tip) <= s + t.chamfer + 1e-12;
  // The tip's lateral compliance with the centre L behind it: a force F at
  // the tip moves the centre by F C_x and turns the peg by F L C_theta.
  const double c_tip = k.lateral + L * L * k.angular;
  const double delta = std::max(0.0, std::abs(e_tip) - s);  // how far the wall pushes the tip over
  const double n = c_tip > 0 ? delta / c_tip : 0;           // lateral contact force, N
  if (delta > 0) {
    out.slides_on_chamfer = mu < 1;  // 45 degrees: sliding needs mu < cot 45
    // End of the chamfer: the tip pushed over by delta; the push that slides
    // it down a 45-degree chamfer is N (1 + mu) / (1 - mu).
    const double chamfer_push = out.slides_on_chamfer ? n * (1 + mu) / (1 - mu) : std::numeric_limits<double>::infinity();
    if (t.chamfer > 0 && chamfer_push > out.peak_force) {
      out.peak_force = chamfer_push;
      out.phase = "chamfer";
    }
    // One-point contact: the tip slides on the wall, friction mu N.
    if (mu * n > out.peak_force) {
      out.peak_force = mu * n;
      out.phase = "one-point";
    }
  }
  // The tilt entering the hole: the contact force at the tip, L ahead of
  // the centre, turns the peg by L N C_theta, the way that adds to the
  // error when the tip is pushed back toward the axis (sign of e_tip).
  const double tilt = theta + (delta > 0 ? Sign(e_tip) * L * n * k.angular : 0.0);
  out.tilt = std::abs(tilt);
  out.jam_margin = std::numeric_limits<double>::infinity();
  if (out.tilt > 0 && cD > 0) {
    const double l2 = cD / out.tilt;  // l theta = c D
    out.two_point_depth = l2;
    if (l2 < t.depth) {
      out.two_point = true;
      // Wedging: two-point contact with l2 / D < mu (Whitney), i.e. the
      // tilt exceeds c / mu: the friction cones of the two contacts overlap.
      out.wedging = l2 < mu * D;
      const double sigma = Sign(tilt);
      for (int i = 0; i <= kDepthSamples; ++i) {
        const double l = l2 + (t.depth - l2) * i / kDepthSamples;
        const double th = sigma * cD / l;       // the tilt the two walls allow
        const double x_tip = -sigma * s;        // tip on the wall opposite the lean
        const double x_cc = x_tip + L * th;     // the centre, L above the tip
        const double x_cc_rest = e + L * theta;  // where the support holds the centre
        const double fx = k.lateral > 0 ? (x_cc_rest - x_cc) / k.lateral : 0;
        const double m = k.angular > 0 ? (theta - th) / k.angular : 0;
        // Sliding equilibrium of the two contacts (tip at (-r, 0), mouth at
        // (r, l), friction up), moments about the tip: P (l / 2 mu - L |th|)
        // = sigma (M + Fx (L - l / 2 - mu r)).
        const double den = mu > 0 ? l / (2 * mu) - L * std::abs(th) : std::numeric_limits<double>::infinity();
        out.jam_margin = std::min(out.jam_margin, den);
        if (den <= 0) {
          out.jamming = true;
          continue;
        }
        const double num = sigma * (m + fx * (L - l / 2 - mu * r));
        const double push = std::max(std::isinf(den) ? 0.0 : num / den, mu * std::abs(fx));
        if (push > out.peak_force) {
          out.peak_force = push;
          out.phase = "two-point";
        }
      }
    }
  }
  return out;
}

InsertionForces WorstCase(const InsertionTask& t, const Compliance& k) {
  InsertionForces worst;
  worst.two_point_depth = std::numeric_limits<double>::infinity();
  worst.jam_margin = std::numeric_limits<double>::infinity();
  bool first = true;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const double e = t.lateral_error * (2.0 * i / (kGrid - 1) - 1);
      const double th = t.angular_error * (2.0 * j / (kGrid - 1) - 1);
      const InsertionForces f = Insertion(t, k, e, th);
      worst.crosses_chamfer = worst.crosses_chamfer && f.crosses_chamfer;
      worst.slides_on_chamfer = worst.slides_on_chamfer && f.slides_on_chamfer;
      worst.two_point = worst.two_point || f.two_point;
      worst.wedging = worst.wedging || f.wedging;
      worst.jamming = worst.jamming || f.jamming;
      worst.two_point_depth = std::min(worst.two_point_depth, f.two_point_depth);
      worst.jam_margin = std::min(worst.jam_margin, f.jam_margin);
      worst.tilt = std::max(worst.tilt, f.tilt);
      if (first || f.peak_force > worst.peak_force) {
        worst.peak_force = f.peak_force;
        worst.phase = f.phase;
      }
      first = false;
    }
  return worst;
}

double ComplianceMeasure(double required_lateral, const ComplianceRanges& ranges) {
  if (!(required_lateral > 0)) return 0;
  const double lo = std::max(ranges.lateral_min, 1e-300), hi = std::max(ranges.lateral_max, lo);
  if (hi <= lo) return required_lateral > lo ? 10 : 0;
  const double s = std::log(required_lateral / lo) / std::log(hi / lo);
  return 10 * std::clamp(s, 0.0, 1.0);
}

namespace {

/// The optimiser's variables: log compliances and the centre scaled to [0, 1].
struct Box {
  std::array<double, 4> lo, hi;
};

Box Bounds(const ComplianceRanges& r) {
  auto lg = [](double v) { return std::log(std::max(v, 1e-300)); };
  return {{lg(r.lateral_min), lg(r.axial_min), lg(r.angular_min), 0.0},
          {lg(r.lateral_max), lg(r.axial_max), lg(r.angular_max), 1.0}};
}

Compliance FromVars(const std::vector<double>& x, const ComplianceRanges& r) {
  return {std::exp(x[0]), std::exp(x[1]), std::exp(x[2]), r.center_min + x[3] * (r.center_max - r.center_min)};
}

std::vector<double> ToVars(const Compliance& k, const ComplianceRanges& r) {
  const double span = r.center_max - r.center_min;
  return {std::log(k.lateral), std::log(k.axial), std::log(k.angular), span > 0 ? (k.center - r.center_min) / span : 0.0};
}

/// Runs COBYLA from each start, keeps the best point that the exact model
/// says is feasible. `evaluate` returns the objective and fills the
/// constraints (<= 0 feasible).
struct Problem {
  std::function<double(const Compliance&, std::array<double, 4>&)> evaluate;
  int evaluations = 0;
};

bool Minimize(Problem& p, const ComplianceRanges& ranges, const std::vector<Compliance>& starts, Compliance& best,
              double& best_value) {
  const Box box = Bounds(ranges);
  bool found = false;
  for (const Compliance& start : starts) {
    nlopt::opt opt(nlopt::LN_COBYLA, 4);
    std::vector<double> lo(box.lo.begin(), box.lo.end()), hi(box.hi.begin(), box.hi.end());
    for (int i = 0; i < 4; ++i)
      if (hi[static_cast<std::size_t>(i)] < lo[static_cast<std::size_t>(i)]) hi[static_cast<std::size_t>(i)] = lo[static_cast<std::size_t>(i)];
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    struct Data {
      Problem* p;
      const ComplianceRanges* r;
    } data{&p, &ranges};
    auto objective = [](unsigned, const double* x, double*, void* raw) -> double {
      Data& dd = *static_cast<Data*>(raw);
      std::array<double, 4> g{};
      ++dd.p->evaluations;
      return dd.p->evaluate(FromVars(std::vector<double>(x, x + 4), *dd.r), g);
    };
    auto constraints = [](unsigned m, double* result, unsigned, const double* x, double*, void* raw) {
      Data& dd = *static_cast<Data*>(raw);
      std::array<double, 4> g{};
      ++dd.p->evaluations;
      dd.p->evaluate(FromVars(std::vector<double>(x, x + 4), *dd.r), g);
      for (unsigned i = 0; i < m; ++i) result[i] = g[i];
    };
    opt.set_min_objective(objective, &data);
    opt.add_inequality_mconstraint(constraints, &data, std::vector<double>(4, 1e-9));
    opt.set_xtol_rel(1e-6);
    opt.set_maxeval(300);
    std::vector<double> x = ToVars(start, ranges);
    for (std::size_t i = 0; i < 4; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const std::exception&) {
      // nlopt::roundoff_limited and friends: x holds the last point; judge it below.
    }
    const Compliance k = FromVars(x, ranges);
    std::array<double, 4> g{};
    ++p.evaluations;
    const double v = p.evaluate(k, g);
    const bool ok = std::all_of(g.begin(), g.end(), [](double c) { return c <= 1e-9; });
    if (ok && (!found || v < best_value - 1e-12)) {
      best = k;
      best_value = v;
      found = true;
    }
  }
  return found;
}

}  // namespace

ComplianceSolution OptimizeCompliance(const InsertionTask& t, const ComplianceRanges& ranges) {
  ComplianceSolution out;
  const double mu = t.friction, D = t.hole_diameter, d = t.peg_diameter;
  const double s = std::max(0.0, (D - d) / 2);
  const double e_tip = t.lateral_error;  // worst tip error
  const double c = ClearanceRatio(D, d);
  out.required_lateral = 0;
  // Compliance cannot help a tip that lands on the rim.
  if (e_tip > s + t.chamfer + 1e-12) {
    out.why = "the tip's worst lateral error " + FormatNumber(e_tip) + " exceeds chamfer + radial clearance " +
              FormatNumber(s + t.chamfer) + ": the peg lands on the rim whatever the compliance";
    return out;
  }
  if (e_tip > s && mu >= 1) {
    out.why = "friction " + FormatNumber(mu) + " >= 1 stops the peg on the 45-degree chamfer";
    return out;
  }
  // Wedging bound on the tilt: two-point contact no shallower than min(mu D, depth).
  const double wedge_depth = std::min(mu * D, t.depth);
  const double tilt_bound = wedge_depth > 0 ? (D - d) / wedge_depth : std::numeric_limits<double>::infinity();
  Problem p;
  p.evaluate = [&](const Compliance& k, std::array<double, 4>& g) {
    const InsertionForces w = WorstCase(t, k);
    const double axial_push = k.axial > 0 ? t.lateral_error / k.axial : 0;  // the robot's axial error on the spring
    // Kept a hair inside the bounds, so that the exact flags agree at the optimum.
    g[0] = std::isfinite(tilt_bound) && D > d ? (w.tilt - (1 - 1e-6) * tilt_bound) / std::max(tilt_bound, 1e-12) : (w.wedging ? 1.0 : -1.0);
    g[1] = std::isfinite(w.jam_margin) ? 1e-6 - w.jam_margin / std::max(t.depth, 1e-12) : -1.0;
    const double peak = std::max(w.peak_force, axial_push);
    g[2] = std::isfinite(t.hold_force) && t.hold_force < 1e299 ? peak / std::max(t.hold_force, 1e-12) - 1 : -1.0;
    // The axial spring carries the push within the depth's stroke.
    g[3] = t.depth > 0 ? w.peak_force * k.axial / t.depth - 1 : -1.0;
    if (c <= 0 && !w.wedging) g[0] = -1.0;
    return peak;
  };
  // Starts: the remote centre at the tip with the range's middle, and the
  // most compliant corner with the centre at the tip.
  const double tip_center = std::clamp(t.tip_distance, ranges.center_min, ranges.center_max);
  auto mid = [](double a, double b) { return std::sqrt(a * b); };
  std::vector<Compliance> starts = {
      {mid(ranges.lateral_min, ranges.lateral_max), mid(ranges.axial_min, ranges.axial_max),
       mid(ranges.angular_min, ranges.angular_max), tip_center},
      {ranges.lateral_max, ranges.axial_max, ranges.angular_max, tip_center},
      {ranges.lateral_min, ranges.axial_min, ranges.angular_min, ranges.center_min}};
  double value = 0;
  bool found = Minimize(p, ranges, starts, out.compliance, value);
  out.evaluations = p.evaluations;
  if (found) {
    // The exact model has the last word.
    const InsertionForces w = WorstCase(t, out.compliance);
    found = !w.wedging && !w.jamming && w.crosses_chamfer;
  }
  // The measure: the tip compliance the errors need so that the lateral
  // contact force stays within the reference force.
  const double delta = std::max(0.0, e_tip - s);
  const double reference = std::max(t.reference_force, 1e-12);
  out.required_lateral = delta / reference;
  out.measure = ComplianceMeasure(out.required_lateral, ranges);
  if (!found) {
    // Say what fails at the most forgiving point tried.
    const Compliance k = starts[1];
    const InsertionForces w = WorstCase(t, k);
    out.worst = w;
    if (w.wedging || w.tilt > tilt_bound)
      out.why = "no compliance in range avoids wedging: tilt " + FormatNumber(w.tilt) + " rad > c / mu bound " + FormatNumber(tilt_bound);
    else if (w.jamming)
      out.why = "no compliance in range avoids jamming in two-point contact";
    else
      out.why = "no compliance in range keeps the peak insertion force " + FormatNumber(w.peak_force) + " N within the grip's hold " +
                FormatNumber(t.hold_force) + " N";
    return out;
  }
  out.feasible = true;
  out.worst = WorstCase(t, out.compliance);
  if (value > out.worst.peak_force) {
    out.worst.peak_force = value;
    out.worst.phase = "seating";  // the robot's axial error on the axial spring
  }
  out.why = "NLopt COBYLA (" + std::to_string(out.evaluations) + " evaluations): peak insertion force " + FormatNumber(value) +
            " N (" + out.worst.phase + "), " + (out.worst.two_point ? "two-point contact from depth " + FormatNumber(out.worst.two_point_depth) : std::string("no two-point contact")) +
            ", no wedging (tilt " + FormatNumber(out.worst.tilt) + " rad, c / mu = " + FormatNumber(mu > 0 ? c / mu : 0) +
            "), no jamming; compliance centre " + FormatNumber(out.compliance.center) + " ahead of the fingertips (tip at " +
            FormatNumber(t.tip_distance) + ")";
  return out;
}

ThreadSolution OptimizeThreadCompliance(const ThreadTask& t, const ComplianceRanges& ranges) {
  ThreadSolution out;
  const double e_tip = t.lateral_error;
  const double lateral_budget = t.chamfer + t.pitch / 2;
  if (e_tip > lateral_budget + 1e-12) {
    out.why = "the tip's worst lateral error " + FormatNumber(e_tip) + " exceeds chamfer + half a pitch " +
              FormatNumber(lateral_budget) + ": the threads cannot start";
    return out;
  }
  const double tilt_bound = t.diameter > 0 ? t.pitch / (2 * t.diameter) : std::numeric_limits<double>::infinity();
  Problem p;
  p.evaluate = [&](const Compliance& k, std::array<double, 4>& g) {
    // The lateral contact on the chamfer turns the peg as in the peg model.
    const double L = t.tip_distance - k.center;
    const double c_tip = k.lateral + L * L * k.angular;
    const double delta = e_tip;  // threads: no diametral clearance to spend
    const double n = c_tip > 0 ? delta / c_tip : 0;
    const double tilt = t.angular_error + std::abs(L) * n * k.angular;
    // Following a pitch while the start is found: the axial spring's push varies by p / C_a.
    const double push = k.axial > 0 ? (t.pitch + t.lateral_error) / k.axial : 0;
    g[0] = std::isfinite(tilt_bound) ? (tilt - tilt_bound) / std::max(tilt_bound, 1e-12) : -1.0;
    g[1] = push / std::max(t.start_force, 1e-12) - 1;
    g[2] = -1.0;
    g[3] = -1.0;
    return push + t.friction * n;
  };
  const double tip_center = std::clamp(t.tip_distance, ranges.center_min, ranges.center_max);
  std::vector<Compliance> starts = {{ranges.lateral_max, ranges.axial_max, ranges.angular_max, tip_center},
                                    {std::sqrt(ranges.lateral_min * ranges.lateral_max), std::sqrt(ranges.axial_min * ranges.axial_max),
                                     std::sqrt(ranges.angular_min * ranges.angular_max), tip_center}};
  double value = 0;
  const bool found = Minimize(p, ranges, starts, out.compliance, value);
  out.evaluations = p.evaluations;
  out.measure = ComplianceMeasure(t.start_force > 0 ? e_tip / t.start_force : 0, ranges);
  if (!found) {
    out.why = "no compliance in range starts the thread without cross-threading (tilt bound p / 2D = " + FormatNumber(tilt_bound) +
              " rad) and within the start push " + FormatNumber(t.start_force) + " N";
    return out;
  }
  out.feasible = true;
  out.axial_force = (t.pitch + t.lateral_error) / out.compliance.axial;
  out.why = "NLopt COBYLA (" + std::to_string(out.evaluations) + " evaluations): axial push while finding the start " +
            FormatNumber(out.axial_force) + " N (a pitch " + FormatNumber(t.pitch) + " of travel on the axial spring), tilt below p / 2D = " +
            FormatNumber(tilt_bound) + " rad; compliance centre " + FormatNumber(out.compliance.center) + " ahead of the fingertips";
  return out;
}

}  // namespace tenon::commands
