// Tenon's spatial-relation solver against SolveSpace's libslvs, side by side
// in one process, on the same randomized chains of rigid bodies.
//
//   tenon_solver_slvs_compare [--quick] [--seeds K] [--first-seed S] [--max-n N] [--markdown FILE]
//
// Problems. A chain of N bodies, body 0 fixed at the identity. Every body-fixed
// entity lies in its body's z = 0 plane (so SolveSpace can hold it as a 2D
// point of the body's workplane, see below). Link k (child k on parent k-1):
//   coincident  a_k (child) = b_k (parent)                         3 equations
//   parallel    in-plane line L_k (child) || in-plane line M_k     2 equations
//   on-plane    key point r_k (child) at height h_k above the
//               parent's z = 0 plane (normal +z)                   1 equation
// The true relative pose turns L_k onto M_k and tilts the child by a random
// angle about M_k (so the chain leaves the plane); h_k is then read off the
// true pose. Six independent equations per link: the chain is well constrained.
// Variants (m = N/2 is the "middle" link):
//   full       as above                                     known DOF 0
//   under      the key of link m dropped                    bodies >= m: DOF 1 (rotation about M_m); total 1
//   redundant  the parallel of link m given twice           DOF 0; redundant = the two copies
//   conflict   + distance(r_m, b_m) = true + 0.3            planted conflict {coincident_m, distance}
//              (|r_m - a_m| is rigid and a_m = b_m, so the pair is the only minimal conflict)
// Starting poses: the true world poses, each perturbed by a rotation of angle
// uniform in [0, A] about a random axis and a translation uniform in a ball of
// radius T (link lengths are ~1): small A = 0.01 rad, T = 0.01; medium A = 0.3,
// T = 0.1; large A = 1.0, T = 0.3.
//
// SolveSpace encoding (faithful and simplest): each body is a workplane --
// origin POINT_IN_3D (x, y, z) and NORMAL_IN_3D (quaternion w, x, y, z): the
// body pose itself, 7 parameters, in the solved group (body 0 in a constant
// group). A body-fixed point is a POINT_IN_2D of that workplane whose (u, v)
// parameters live in the constant group: SolveSpace evaluates it as
// origin + u U + v V, so it moves rigidly with the body and adds no unknown.
// A body-fixed in-plane direction is a LINE_SEGMENT between two such points.
// Then: coincident = POINTS_COINCIDENT (free in 3D), parallel = PERPENDICULAR
// (child line, parent normal) + PARALLEL of the two lines in the parent's
// workplane (see ToSlvs: 3D PARALLEL aborts in libslvs 3.1), key = PT_PLANE_DISTANCE of the 2D point from
// the parent's workplane, distance = PT_PT_DISTANCE. No extra unknowns and no
// auxiliary constraints tie anything to a body, so both solvers see the same
// 6 (N-1) degrees of freedom and the same equations. (Points off the z = 0
// plane would need 3D points plus tying constraints in SolveSpace: more
// unknowns, and an encoding no longer equivalent; hence the planar entities.)
//
// Verdicts are computed by this harness from the returned poses, not trusted
// from either solver: "converged" = every relation of the problem holds within
// 1e-6 of its own size at the poses the solver returned (the size as the
// solver documents it, docs/solve-status.md: its largest body-frame point
// or value; angles count times their lever; see JudgeSizes). For SolveSpace
// we also tally its result code (OKAY / INCONSISTENT / DIDNT_CONVERGE /
// TOO_MANY_UNKNOWNS).
//
// Tenon is run twice per problem: with num_starts = 1 (one Levenberg-Marquardt
// descent from the given poses, with the DOF diagnosis and conflict search on:
// the fair comparison, since Slvs_Solve makes one Newton descent from the given
// parameters and always computes the rank/DOF, and with calculateFaileds the
// failing constraints), and with default SolverOptions (4 starts).

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>  // slvs.h uses memset
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <slvs.h>

#include "loop_families.hpp"
#include "tenon/solver/solve.hpp"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using tenon::kinematics::Pose;
using tenon::solver::Entity;
using tenon::solver::Problem;
using tenon::solver::Relation;
using tenon::solver::Predicate;
using tenon::solver::SolverOptions;
using tenon::solver::Summary;
using namespace tenon::bench;  // the families: Chain, Rel, MakeChain, MakeFamily, MaxRelativeError, ToTenon

// ---------------------------------------------------------------- Tenon side

// Time of one solve in ms: CPU time of this thread by default (both solvers
// are single-threaded, and on a shared machine wall time counts the other
// jobs), wall time with --wall.
bool g_wall_time = false;
double NowMs() {
  if (g_wall_time) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

struct Outcome {
  double ms = 0.0;
  bool converged = false;   // harness check: all relations hold at the returned poses
  bool says_ok = false;     // the solver's own verdict: solved / OKAY
  bool dof_ok = false;      // DOF reported == known (per body for Tenon, total for Slvs)
  bool conflict_ok = false; // reported conflict set == planted
  bool conflict_contains = false;  // reported set contains the planted one
  bool redundant_ok = false;       // Tenon: redundant == planted pair
  int result = -1;          // Slvs result code
  int dof = -99;            // total dof (Slvs) or sum of per-body (Tenon)
  int failed_size = 0;      // Slvs: number of relations named in failed[]
  std::string status;       // Tenon's status
  std::string note;
};

Outcome RunTenon(const Chain& c, const SolverOptions& options) {
  Outcome o;
  const Problem p = ToTenon(c);
  Summary s;
  try {
    const double t0 = NowMs();
    s = tenon::solver::Solve(p, options);
    o.ms = NowMs() - t0;
  } catch (const std::exception& e) {
    o.note = std::string("exception: ") + e.what();
    return o;
  }
  std::vector<Pose> poses;
  for (const auto& b : s.bodies) poses.push_back(b.world_T_body);
  o.says_ok = s.IsSolved();
  o.converged = MaxRelativeError(c, poses) < 1e-6;
  o.dof_ok = c.check_dof;
  o.dof = 0;
  for (int i = 0; i < c.n; ++i) {
    const int d = s.bodies[static_cast<std::size_t>(i)].dof;
    o.dof += d;
    if (d != c.known_dof[static_cast<std::size_t>(i)]) o.dof_ok = false;
  }
  o.status = tenon::solver::SolveStatusName(s.status);
  o.conflict_ok = !s.IsSolved() && s.conflicts == c.planted_conflict;
  o.conflict_contains = !s.IsSolved() && std::includes(s.conflicts.begin(), s.conflicts.end(),
                                                       c.planted_conflict.begin(), c.planted_conflict.end());
  o.redundant_ok = !c.check_redundant || s.redundant == c.planted_redundant;
  if (c.planted_conflict.empty() && !o.redundant_ok) {
    std::ostringstream m;
    m << "redundant {";
    for (std::size_t i = 0; i < s.redundant.size() && i < 8; ++i) m << ' ' << s.redundant[i];
    if (s.redundant.size() > 8) m << " ... (" << s.redundant.size() << ")";
    m << " } planted {";
    for (int r : c.planted_redundant) m << ' ' << r;
    m << " }" << (s.diagnosis_complete ? "" : " diagnosis_complete=false");
    o.note = m.str();
  }
  if (c.planted_conflict.empty() && !o.converged) o.note += " status " + std::string(tenon::solver::SolveStatusName(s.status)) + ", conflicts " + std::to_string(s.conflicts.size());
  if (!c.planted_conflict.empty() && !o.conflict_ok) {
    std::ostringstream m;
    m << "conflicts {";
    for (int r : s.conflicts) m << ' ' << r;
    m << " } planted {" << c.planted_conflict[0] << ' ' << c.planted_conflict[1] << "}";
    o.note = m.str();
  }
  return o;
}

// ------------------------------------------------------------ SolveSpace side

struct SlvsModel {
  std::vector<Slvs_Param> params;
  std::vector<Slvs_Entity> entities;
  std::vector<Slvs_Constraint> constraints;
  std::vector<int> workplane;          // per body
  std::vector<Slvs_hParam> pose_param;  // per body: first of x y z qw qx qy qz
  std::map<Slvs_hConstraint, int> relation_of;
};

constexpr Slvs_hGroup kConstGroup = 1, kSolveGroup = 2;

SlvsModel ToSlvs(const Chain& c) {
  SlvsModel m;
  auto param = [&](Slvs_hGroup g, double v) {
    const Slvs_hParam h = static_cast<Slvs_hParam>(m.params.size() + 1);
    m.params.push_back(Slvs_MakeParam(h, g, v));
    return h;
  };
  auto entity = [&](Slvs_Entity e) {
    e.h = static_cast<Slvs_hEntity>(m.entities.size() + 1);
    m.entities.push_back(e);
    return e.h;
  };
  for (int i = 0; i < c.n; ++i) {
    const Slvs_hGroup g = i == 0 ? kConstGroup : kSolveGroup;
    const Pose& s = c.start[static_cast<std::size_t>(i)];
    const Eigen::Quaterniond q(s.linear());
    const Slvs_hParam x = param(g, s.translation().x());
    param(g, s.translation().y());
    param(g, s.translation().z());
    param(g, q.w());
    param(g, q.x());
    param(g, q.y());
    param(g, q.z());
    m.pose_param.push_back(x);
    const Slvs_hEntity origin = entity(Slvs_MakePoint3d(0, g, x, x + 1, x + 2));
    const Slvs_hEntity normal = entity(Slvs_MakeNormal3d(0, g, x + 3, x + 4, x + 5, x + 6));
    m.workplane.push_back(static_cast<int>(entity(Slvs_MakeWorkplane(0, g, origin, normal))));
  }
  // A body-fixed point: 2D point in the body's workplane, (u, v) constant.
  auto point = [&](int body, const Vector2d& uv) {
    const Slvs_hGroup g = body == 0 ? kConstGroup : kSolveGroup;
    const Slvs_hParam pu = param(kConstGroup, uv.x());
    const Slvs_hParam pv = param(kConstGroup, uv.y());
    return entity(Slvs_MakePoint2d(0, g, static_cast<Slvs_hEntity>(m.workplane[static_cast<std::size_t>(body)]), pu, pv));
  };
  auto line = [&](int body, const Vector2d& a, const Vector2d& b) {
    const Slvs_hGroup g = body == 0 ? kConstGroup : kSolveGroup;
    const Slvs_hEntity wp = static_cast<Slvs_hEntity>(m.workplane[static_cast<std::size_t>(body)]);
    return entity(Slvs_MakeLineSegment(0, g, wp, point(body, a), point(body, b)));
  };
  for (std::size_t k = 0; k < c.rels.size(); ++k) {
    const Rel& r = c.rels[k];
    const Slvs_hConstraint h = static_cast<Slvs_hConstraint>(m.constraints.size() + 1);
    Slvs_Constraint con{};
    switch (r.kind) {
      case Rel::kCoincident:
        con = Slvs_MakeConstraint(h, kSolveGroup, SLVS_C_POINTS_COINCIDENT, SLVS_FREE_IN_3D, 0.0, point(r.child, r.p),
                                  point(r.parent, r.q), 0, 0);
        break;
      case Rel::kParallel: {
        // PARALLEL free in 3D aborts inside libslvs 3.1 (it adds a scale
        // parameter and then asserts "Expected constraint to generate a single
        // equation" in ModifyToSatisfy). The same condition as two one-equation
        // constraints: L perpendicular to the parent's normal (3D), and L
        // parallel to M projected into the parent's workplane. Since L then has
        // no component along the normal, its projection is L itself, so the
        // pair holds exactly when L is parallel to M in 3D.
        const Slvs_hEntity wp = static_cast<Slvs_hEntity>(m.workplane[static_cast<std::size_t>(r.parent)]);
        const Slvs_hEntity lc = line(r.child, r.p, r.p2);
        const Slvs_hEntity lp = line(r.parent, r.q, r.q2);
        m.constraints.push_back(Slvs_MakeConstraint(h, kSolveGroup, SLVS_C_PERPENDICULAR, SLVS_FREE_IN_3D, 0.0, 0, 0, lc,
                                                    m.entities[wp - 1].normal));
        m.relation_of[h] = static_cast<int>(k);
        con = Slvs_MakeConstraint(h + 1, kSolveGroup, SLVS_C_PARALLEL, wp, 0.0, 0, 0, lc, lp);
        break;
      }
      case Rel::kPlaneDist:
        con = Slvs_MakeConstraint(h, kSolveGroup, SLVS_C_PT_PLANE_DISTANCE, SLVS_FREE_IN_3D, r.value,
                                  point(r.child, r.p), 0,
                                  static_cast<Slvs_hEntity>(m.workplane[static_cast<std::size_t>(r.parent)]), 0);
        break;
      case Rel::kDistance:
        con = Slvs_MakeConstraint(h, kSolveGroup, SLVS_C_PT_PT_DISTANCE, SLVS_FREE_IN_3D, r.value, point(r.child, r.p),
                                  point(r.parent, r.q), 0, 0);
        break;
    }
    m.relation_of[con.h] = static_cast<int>(k);
    m.constraints.push_back(con);
  }
  return m;
}

Outcome RunSlvs(const Chain& c, std::vector<int>* failed_relations = nullptr) {
  Outcome o;
  SlvsModel m = ToSlvs(c);
  std::vector<Slvs_hConstraint> failed(m.constraints.size() + 1);
  Slvs_System sys{};
  sys.param = m.params.data();
  sys.params = static_cast<int>(m.params.size());
  sys.entity = m.entities.data();
  sys.entities = static_cast<int>(m.entities.size());
  sys.constraint = m.constraints.data();
  sys.constraints = static_cast<int>(m.constraints.size());
  sys.failed = failed.data();
  sys.faileds = static_cast<int>(failed.size());
  sys.calculateFaileds = 1;
  const double t0 = NowMs();
  Slvs_Solve(&sys, kSolveGroup);
  o.ms = NowMs() - t0;
  o.result = sys.result;
  o.dof = sys.dof;
  o.says_ok = sys.result == SLVS_RESULT_OKAY;
  std::vector<Pose> poses;
  for (int i = 0; i < c.n; ++i) {
    const Slvs_hParam x = m.pose_param[static_cast<std::size_t>(i)];
    auto val = [&](Slvs_hParam h) { return m.params[h - 1].val; };
    poses.push_back(tenon::kinematics::PoseFromPositionQuaternion(
        Vector3d(val(x), val(x + 1), val(x + 2)), Eigen::Vector4d(val(x + 3), val(x + 4), val(x + 5), val(x + 6))));
  }
  o.converged = sys.result != SLVS_RESULT_TOO_MANY_UNKNOWNS && MaxRelativeError(c, poses) < 1e-6;
  o.dof_ok = sys.result == SLVS_RESULT_OKAY && sys.dof == c.known_total_dof;
  std::vector<int> rels;
  for (int i = 0; i < sys.faileds; ++i) rels.push_back(m.relation_of[failed[static_cast<std::size_t>(i)]]);
  std::sort(rels.begin(), rels.end());
  rels.erase(std::unique(rels.begin(), rels.end()), rels.end());
  o.conflict_ok = sys.result != SLVS_RESULT_OKAY && rels == c.planted_conflict;
  o.conflict_contains = sys.result != SLVS_RESULT_OKAY && !rels.empty() &&
                        std::includes(rels.begin(), rels.end(), c.planted_conflict.begin(), c.planted_conflict.end());
  o.redundant_ok = c.planted_redundant.empty() ? (sys.result == SLVS_RESULT_OKAY)
                                               : (sys.result == SLVS_RESULT_INCONSISTENT &&
                                                  std::includes(rels.begin(), rels.end(), c.planted_redundant.begin(),
                                                                c.planted_redundant.end()));
  o.note = "failed {";
  for (std::size_t i = 0; i < rels.size() && i < 8; ++i) o.note += " " + std::to_string(rels[i]);
  if (rels.size() > 8) o.note += " ... (" + std::to_string(rels.size()) + " of " + std::to_string(c.rels.size()) + ")";
  o.note += " }";
  o.failed_size = static_cast<int>(rels.size());
  if (failed_relations) *failed_relations = rels;
  return o;
}

const char* SlvsResultName(int r) {
  switch (r) {
    case SLVS_RESULT_OKAY: return "OKAY";
    case SLVS_RESULT_INCONSISTENT: return "INCONSISTENT";
    case SLVS_RESULT_DIDNT_CONVERGE: return "DIDNT_CONVERGE";
    case SLVS_RESULT_TOO_MANY_UNKNOWNS: return "TOO_MANY_UNKNOWNS";
  }
  return "?";
}

// ------------------------------------------------------------------ report

struct Cell {
  std::vector<double> ms;
  int runs = 0, converged = 0, says_ok = 0, dof_ok = 0, conflict_ok = 0, conflict_contains = 0, redundant_ok = 0;
  std::map<std::string, int> results;
  void Add(const Outcome& o, bool slvs) {
    ms.push_back(o.ms);
    ++runs;
    converged += o.converged;
    says_ok += o.says_ok;
    dof_ok += o.dof_ok;
    conflict_ok += o.conflict_ok;
    conflict_contains += o.conflict_contains;
    redundant_ok += o.redundant_ok;
    if (slvs) ++results[SlvsResultName(o.result)];
  }
  bool AllTooMany() const {
    auto it = results.find("TOO_MANY_UNKNOWNS");
    return it != results.end() && it->second == runs;
  }
  double Median() const {
    if (ms.empty()) return NAN;
    std::vector<double> v = ms;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  }
};

std::string Frac(int a, int b) { return b == 0 ? "-" : std::to_string(a) + "/" + std::to_string(b); }
std::string Ms(double v) {
  char buf[32];
  if (!std::isfinite(v)) return "-";
  std::snprintf(buf, sizeof buf, v < 10 ? "%.3f" : (v < 1000 ? "%.1f" : "%.0f"), v);
  return buf;
}
std::string Ratio(double a, double b) {
  char buf[32];
  if (!std::isfinite(a) || !std::isfinite(b) || b <= 0) return "-";
  std::snprintf(buf, sizeof buf, "%.1fx", a / b);
  return buf;
}
std::string Pct(int a, int b) {
  char buf[32];
  if (b == 0) return "-";
  std::snprintf(buf, sizeof buf, "%.0f%%", 100.0 * a / b);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {10, 30, 100, 300, 1000};
  int seeds_override = -1;
  int first_seed = 1;
  int max_n = 1000000;
  std::string markdown;
  bool verbose = false;
  bool with_defaults = true;
  bool with_slvs = true;
  std::string only_variant, only_noise;
  Family family = Family::kChain;
  Joint joint = Joint::kWelded;
  int branch_width = -1;
  bool find_conflicts = true;
  bool placement = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--family" && i + 1 < argc) {
      const std::string f = argv[++i];
      family = f == "tree" ? Family::kTree : f == "ring" ? Family::kRing : f == "grid" ? Family::kGrid : Family::kChain;
      if (family == Family::kGrid) sizes = {5, 10, 17, 30};
      continue;
    }
    if (a == "--joint" && i + 1 < argc) {
      joint = std::string(argv[++i]) == "hinged" ? Joint::kHinged : Joint::kWelded;
      continue;
    }
    if (a == "--branch-width" && i + 1 < argc) {
      branch_width = std::stoi(argv[++i]);
      continue;
    }
    if (a == "--no-conflicts") {
      find_conflicts = false;
      continue;
    }
    if (a == "--no-placement") {
      placement = false;
      continue;
    }
    if (a == "--seeds" && i + 1 < argc) seeds_override = std::stoi(argv[++i]);
    else if (a == "--first-seed" && i + 1 < argc) first_seed = std::stoi(argv[++i]);
    else if (a == "--max-n" && i + 1 < argc) max_n = std::stoi(argv[++i]);
    else if (a == "--n" && i + 1 < argc) sizes = {std::stoi(argv[++i])};
    else if (a == "--variant" && i + 1 < argc) only_variant = argv[++i];
    else if (a == "--noise" && i + 1 < argc) only_noise = argv[++i];
    else if (a == "--markdown" && i + 1 < argc) markdown = argv[++i];
    else if (a == "--quick") max_n = 100, seeds_override = 2;
    else if (a == "--verbose") verbose = true;
    else if (a == "--t1-only") with_defaults = false;
    else if (a == "--no-slvs") with_slvs = false;
    else if (a == "--wall") g_wall_time = true;  // Tenon only (quick iteration; no side-by-side figures)
    else {
      std::cerr << "usage: " << argv[0] << " [--quick] [--seeds K] [--max-n N] [--n N] [--variant full|under|redundant|conflict] [--noise small|medium|large] [--markdown FILE] [--verbose] [--t1-only] [--family chain|tree|ring|grid] [--joint welded|hinged] [--branch-width W] [--no-conflicts] [--no-placement] [--no-slvs] [--wall]\n";
      return 2;
    }
  }
  // Seeds per size: capped so the whole run stays well under 5 minutes on 2 cores.
  auto seeds_for = [&](int n) {
    if (seeds_override > 0) return seeds_override;
    if (family == Family::kGrid) n *= n;
    return n <= 10 ? 6 : (n <= 30 ? 4 : (n <= 300 ? 2 : 1));
  };
  const Variant variants[] = {Variant::kFull, Variant::kUnder, Variant::kRedundant, Variant::kConflict};

  SolverOptions one;
  one.num_starts = 1;
  SolverOptions defaults;
  if (branch_width >= 0) one.branch_width = defaults.branch_width = branch_width;
  one.find_conflicts = defaults.find_conflicts = find_conflicts;
  one.place_sequentially = defaults.place_sequentially = placement;
  auto skip_variant = [&](int vi) {
    if (family == Family::kChain) return false;
    return !(variants[vi] == Variant::kFull || (variants[vi] == Variant::kConflict && joint == Joint::kWelded));
  };
  auto skip_noise = [&](int ni) { return family == Family::kChain ? ni > 2 : (ni != 1 && ni != 3); };

  struct Key {
    int n;
    int variant;
    int noise;
    bool operator<(const Key& o) const {
      return std::tie(n, variant, noise) < std::tie(o.n, o.variant, o.noise);
    }
  };
  std::map<Key, Cell> slvs, t1, td;
  std::vector<std::string> anomalies;
  const auto run_start = std::chrono::steady_clock::now();
  for (int n : sizes) {
    if (n > max_n) continue;
    for (int vi = 0; vi < 4; ++vi) {
      for (int ni = 0; ni < kNumNoises; ++ni) {
        if (skip_variant(vi) || skip_noise(ni)) continue;
        if (!only_variant.empty() && only_variant != VariantName(variants[vi])) continue;
        if (!only_noise.empty() && only_noise != kNoises[ni].name) continue;
        for (int seed = first_seed; seed < first_seed + seeds_for(n); ++seed) {
          if (verbose) std::fprintf(stderr, "N=%d %s %s seed=%d ...\n", n, VariantName(variants[vi]), kNoises[ni].name, seed);
          const Chain c = family == Family::kChain
                              ? MakeChain(n, variants[vi], kNoises[ni], static_cast<std::uint64_t>(seed))
                              : MakeFamily(family, joint, n, variants[vi], kNoises[ni], static_cast<std::uint64_t>(seed));
          auto stage = [&](const char* what) {
            if (verbose) std::fprintf(stderr, "  %s\n", what);
          };
          stage("solvespace");
          const Outcome os = with_slvs ? RunSlvs(c) : Outcome{};
          stage("tenon num_starts=1");
          const Outcome o1 = RunTenon(c, one);
          stage("tenon default");
          const Outcome od = with_defaults ? RunTenon(c, defaults) : Outcome{};
          slvs[{n, vi, ni}].Add(os, true);
          t1[{n, vi, ni}].Add(o1, false);
          if (with_defaults) td[{n, vi, ni}].Add(od, false);
          const bool consistent = variants[vi] != Variant::kConflict;
          auto flag = [&](const char* who, const Outcome& o) {
            std::ostringstream m;
            m << who << " N=" << n << " " << VariantName(variants[vi]) << " " << kNoises[ni].name << " seed=" << seed
              << ": ";
            bool bad = false;
            if (!o.note.empty() && o.note.rfind("exception", 0) == 0) m << o.note << "; ", bad = true;
            if (consistent && o.converged && !o.says_ok) m << "converged but reported unsolved; ", bad = true;
            if (consistent && !o.converged && o.says_ok) m << "reported solved but a relation off by more than 1e-6 of its size; ", bad = true;
            if (consistent && o.converged && c.check_dof && !o.dof_ok) m << "DOF wrong (sum " << o.dof << "); ", bad = true;
            if (consistent && !o.converged) m << "consistent problem not solved:" << o.note << "; ", bad = true;
            if (consistent && o.status == "inconsistent") m << "CONSISTENT PROBLEM CALLED INCONSISTENT; ", bad = true;
            if (consistent && o.converged && !o.redundant_ok) m << "redundant set wrong: " << o.note << "; ", bad = true;
            if (!consistent && !o.conflict_ok) m << "conflict wrong: " << o.note << "; ", bad = true;
            if (bad) anomalies.push_back(m.str());
          };
          flag("tenon(1 start)", o1);
          if (with_defaults) flag("tenon(default)", od);
          if (verbose) {
            std::printf("N=%d %s %s seed=%d  slvs %s %.3f ms conv=%d dof=%d | t1 %.3f ms conv=%d dof=%d dofok=%d conf=%d | td %.3f ms conv=%d\n", n,
                        VariantName(variants[vi]), kNoises[ni].name, seed, SlvsResultName(os.result), os.ms,
                        os.converged, os.dof, o1.ms, o1.converged, o1.dof, o1.dof_ok, o1.conflict_ok, od.ms,
                        od.converged);
            if (variants[vi] == Variant::kConflict || variants[vi] == Variant::kRedundant)
              std::printf("    slvs %s; tenon(1) %s\n", os.note.c_str(), o1.note.c_str());
            std::fflush(stdout);
          }
        }
      }
    }
    std::fprintf(stderr, "N=%d done at %.1f s\n", n,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count());
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();

  std::ostringstream out;
  const char* family_name[] = {"chain", "tree", "ring", "grid"};
  out << "## Family: " << family_name[static_cast<int>(family)]
      << (family == Family::kChain ? "" : joint == Joint::kWelded ? ", welded joints" : ", hinged joints")
      << (family == Family::kGrid ? " (N = side; side x side bodies)" : "") << "\n\n";
  out << "### Per problem class (median wall time per solve; conv = every relation within 1e-6 of its size at the returned poses)\n\n";
  out << "T1 = Tenon num_starts=1 (diagnose + conflict search on: the fair comparison); TD = Tenon default options (4 starts).\n";
  out << "DOF: SolveSpace sys->dof == known total with result OKAY; Tenon every body's dof == known.\n";
  out << "Check: full/under: DOF; redundant: Tenon redundant == planted pair, SolveSpace failed[] contains it; "
         "conflict: reported conflict set == planted pair (SolveSpace: exact / contains).\n\n";
  out << "| N | variant | noise | runs | SLVS ms | T1 ms | TD ms | SLVS/T1 | SLVS conv | T1 conv | TD conv | SLVS DOF | T1 DOF | "
         "SLVS check | T1 check | TD check | SLVS results |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [key, s] : slvs) {
    const Cell& a = t1[key];
    const Cell& d = td[key];
    const Variant v = variants[key.variant];
    std::string sc, ac, dc;
    if (v == Variant::kConflict) {
      sc = Frac(s.conflict_ok, s.runs) + " (" + Frac(s.conflict_contains, s.runs) + ")";
      ac = Frac(a.conflict_ok, a.runs);
      dc = Frac(d.conflict_ok, d.runs);
    } else if (v == Variant::kRedundant) {
      sc = Frac(s.redundant_ok, s.runs);
      ac = Frac(a.redundant_ok, a.runs);
      dc = Frac(d.redundant_ok, d.runs);
    } else {
      sc = Frac(s.dof_ok, s.runs);
      ac = Frac(a.dof_ok, a.runs);
      dc = Frac(d.dof_ok, d.runs);
    }
    std::string res;
    for (const auto& [name, count] : s.results) res += (res.empty() ? "" : ", ") + name + " " + std::to_string(count);
    const bool consistent = v != Variant::kConflict;
    out << "| " << key.n << " | " << VariantName(v) << " | " << kNoises[key.noise].name << " | " << s.runs << " | "
        << Ms(s.Median()) << " | " << Ms(a.Median()) << " | " << Ms(d.Median()) << " | "
        << (s.AllTooMany() ? std::string("n/a") : Ratio(s.Median(), a.Median()))
        << " | " << (consistent ? Frac(s.converged, s.runs) : "-") << " | " << (consistent ? Frac(a.converged, a.runs) : "-")
        << " | " << (consistent ? Frac(d.converged, d.runs) : "-") << " | "
        << (consistent ? Frac(s.dof_ok, s.runs) : "-") << " | " << (consistent ? Frac(a.dof_ok, a.runs) : "-") << " | "
        << sc << " | " << ac << " | " << dc << " | " << res << " |\n";
  }

  out << "\n### Per N (all variants and noise levels pooled)\n\n";
  out << "Time ratio = median SolveSpace time / median Tenon time over the consistent well-constrained ('full') runs; "
         "n/a where SolveSpace refused the system (TOO_MANY_UNKNOWNS: its time is then only the refusal).\n\n";
  out << "| N | runs | SLVS full ms | T1 full ms | TD full ms | SLVS/T1 | SLVS/TD | SLVS conv | T1 conv | TD conv | "
         "SLVS DOF ok | T1 DOF ok | SLVS conflict exact (contains) | T1 conflict | TD conflict | SLVS TOO_MANY |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int n : sizes) {
    if (n > max_n) continue;
    Cell sf, af, df;
    int runs = 0, sconv = 0, aconv = 0, dconv = 0, cruns = 0, sce = 0, scc = 0, ace = 0, dce = 0, druns = 0, sdof = 0,
        adof = 0, too_many = 0;
    for (int vi = 0; vi < 4; ++vi) {
      for (int ni = 0; ni < kNumNoises; ++ni) {
        if (skip_variant(vi) || skip_noise(ni)) continue;
        const Cell& s = slvs[{n, vi, ni}];
        const Cell& a = t1[{n, vi, ni}];
        const Cell& d = td[{n, vi, ni}];
        auto it = s.results.find("TOO_MANY_UNKNOWNS");
        if (it != s.results.end()) too_many += it->second;
        if (variants[vi] == Variant::kFull) {
          sf.ms.insert(sf.ms.end(), s.ms.begin(), s.ms.end());
          af.ms.insert(af.ms.end(), a.ms.begin(), a.ms.end());
          df.ms.insert(df.ms.end(), d.ms.begin(), d.ms.end());
        }
        if (variants[vi] == Variant::kConflict) {
          cruns += s.runs, sce += s.conflict_ok, scc += s.conflict_contains, ace += a.conflict_ok, dce += d.conflict_ok;
        } else {
          runs += s.runs, sconv += s.converged, aconv += a.converged, dconv += d.converged;
        }
        if (variants[vi] == Variant::kFull || variants[vi] == Variant::kUnder) {
          druns += s.runs, sdof += s.dof_ok, adof += a.dof_ok;
        }
      }
    }
    out << "| " << n << " | " << runs + cruns << " | " << Ms(sf.Median()) << " | " << Ms(af.Median()) << " | "
        << Ms(df.Median()) << " | " << (too_many ? std::string("n/a") : Ratio(sf.Median(), af.Median())) << " | "
        << (too_many ? std::string("n/a") : Ratio(sf.Median(), df.Median()))
        << " | " << Pct(sconv, runs) << " | " << Pct(aconv, runs) << " | " << (with_defaults ? Pct(dconv, runs) : "-")
        << " | " << Frac(sdof, druns) << " | " << Frac(adof, druns) << " | " << Frac(sce, cruns) << " ("
        << Frac(scc, cruns) << ") | " << Frac(ace, cruns) << " | " << (with_defaults ? Frac(dce, cruns) : "-") << " | "
        << too_many << " |\n";
  }
  out << "\nConvergence pooled over full, under and redundant runs; DOF over full and under runs.\n";
  out << "\n### Tenon anomalies (" << anomalies.size() << ")\n\n";
  for (std::size_t i = 0; i < anomalies.size() && i < 200; ++i) out << "- " << anomalies[i] << "\n";
  if (anomalies.size() > 200) out << "- ... " << anomalies.size() - 200 << " more\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", total_s);
  out << "\nTotal run time: " << buf << " s\n";

  std::cout << out.str();
  if (!markdown.empty()) std::ofstream(markdown) << out.str();
  return 0;
}
