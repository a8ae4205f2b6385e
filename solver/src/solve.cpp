#include "tenon/solver/solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <cstdint>
#include <string>

#include "compiled_problem.hpp"
#include "diagnosis.hpp"
#include "tenon/solver/invalid_argument.hpp"

namespace tenon::solver {
namespace {

using internal::CompiledProblem;
using internal::PoseParameters;
using internal::PoseState;

// Lengths are divided by the size of the entities in their body frames (and
// of the offsets, values and widths), so that residuals and tolerances do not
// depend on the unit; the layout of the starting guesses does not enter,
// except as a fallback when every entity sits at its body origin.
// Numbers beyond internal::kMaxMagnitude are left out: their relations can
// never be judged satisfied, and they would shrink every other residual to
// nothing.
double Representable(double x) { return std::abs(x) <= internal::kMaxMagnitude ? std::abs(x) : 0.0; }

// The size of one relation: its entity points (body frames), widths, offset
// and value; 0 when all are 0.
double RelationSize(const Relation& r) {
  double size = 0.0;
  for (const Entity& e : r.arguments) {
    size = std::max({size, Representable(e.point.stableNorm()), Representable(e.width)});
  }
  return std::max({size, Representable(r.offset.value_or(0.0)), Representable(r.value.value_or(0.0))});
}

double CharacteristicLength(const Problem& problem) {
  double length = 0.0;
  for (const Relation& r : problem.relations()) length = std::max(length, RelationSize(r));
  if (length > 0.0) return length;
  Eigen::AlignedBox3d box;
  for (const Relation& r : problem.relations()) {
    for (const Entity& e : r.arguments) {
      box.extend(problem.bodies()[static_cast<std::size_t>(e.body)].world_T_body * e.point);
    }
  }
  if (!box.isEmpty() && std::isfinite(box.diagonal().norm()) && box.diagonal().norm() > 0.0 &&
      box.diagonal().norm() <= internal::kMaxMagnitude) {
    return box.diagonal().norm();
  }
  return 1.0;
}

// The size each relation is judged at (see `RelationSolution::satisfied`):
// its own size, at least 1% of the median size of the problem's relations
// (so that a relation between points at body origins is not held to a
// tolerance of nothing), the characteristic length when both are 0.
std::vector<double> JudgeScales(const Problem& problem, double length) {
  std::vector<double> sizes;
  for (const Relation& r : problem.relations()) sizes.push_back(RelationSize(r));
  std::vector<double> nonzero;
  for (double x : sizes) {
    if (x > 0.0) nonzero.push_back(x);
  }
  double typical = length;
  if (!nonzero.empty()) {
    std::nth_element(nonzero.begin(), nonzero.begin() + static_cast<std::ptrdiff_t>(nonzero.size() / 2), nonzero.end());
    typical = nonzero[nonzero.size() / 2];
  }
  for (double& x : sizes) {
    x = std::max(x, 0.01 * typical);
    if (!(x > 0.0)) x = length;
  }
  return sizes;
}

// A connected component of the graph whose nodes are the moving bodies and
// whose edges are relations; fixed bodies do not connect anything.
struct Component {
  std::vector<int> bodies;
  std::vector<int> relations;
};

int Find(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

std::vector<int> MovingBodiesOf(const Problem& problem, int relation) {
  std::vector<int> out;
  for (const Entity& e : problem.relations()[static_cast<std::size_t>(relation)].arguments) {
    if (!problem.bodies()[static_cast<std::size_t>(e.body)].fixed &&
        std::find(out.begin(), out.end(), e.body) == out.end()) {
      out.push_back(e.body);
    }
  }
  return out;
}

// Components of `relations` in order of their smallest relation index;
// relations touching no moving body go to `constant`.
std::vector<Component> Components(const Problem& problem, const std::vector<int>& relations,
                                  std::vector<int>* constant) {
  const std::size_t nb = problem.bodies().size();
  std::vector<int> parent(nb);
  std::iota(parent.begin(), parent.end(), 0);
  for (int r : relations) {
    const std::vector<int> moving = MovingBodiesOf(problem, r);
    for (std::size_t i = 1; i < moving.size(); ++i) {
      parent[static_cast<std::size_t>(Find(parent, moving[i]))] = Find(parent, moving[0]);
    }
  }
  std::vector<int> component_of_root(nb, -1);
  std::vector<Component> components;
  std::vector<bool> body_seen(nb, false);
  for (int r : relations) {
    const std::vector<int> moving = MovingBodiesOf(problem, r);
    if (moving.empty()) {
      if (constant != nullptr) constant->push_back(r);
      continue;
    }
    const int root = Find(parent, moving[0]);
    int& c = component_of_root[static_cast<std::size_t>(root)];
    if (c < 0) {
      c = static_cast<int>(components.size());
      components.emplace_back();
    }
    Component& comp = components[static_cast<std::size_t>(c)];
    comp.relations.push_back(r);
    for (int b : moving) {
      if (!body_seen[static_cast<std::size_t>(b)]) {
        body_seen[static_cast<std::size_t>(b)] = true;
        comp.bodies.push_back(b);
      }
    }
  }
  for (Component& comp : components) std::sort(comp.bodies.begin(), comp.bodies.end());
  return components;
}

double SumOfSquares(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return s;
}

// Poses of some bodies, in the order of a component's body list.
using Snapshot = std::vector<PoseParameters>;

Snapshot Take(const PoseState& state, const std::vector<int>& bodies) {
  Snapshot s;
  for (int b : bodies) s.push_back(state[static_cast<std::size_t>(b)]);
  return s;
}

void Put(PoseState* state, const std::vector<int>& bodies, const Snapshot& s) {
  for (std::size_t i = 0; i < bodies.size(); ++i) (*state)[static_cast<std::size_t>(bodies[i])] = s[i];
}

double RotationAngle(const PoseParameters& a, const PoseParameters& b) {
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, dot));
}

double ScaledTranslation(const PoseParameters& a, const PoseParameters& b, double inv_length) {
  return std::hypot(a[4] - b[4], a[5] - b[5], a[6] - b[6]) * inv_length;
}

bool SameSolution(const Snapshot& a, const Snapshot& b, double inv_length) {
  constexpr double kSame = 1e-4;  // radians, and fractions of the characteristic length
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (RotationAngle(a[i], b[i]) > kSame || ScaledTranslation(a[i], b[i], inv_length) > kSame) return false;
  }
  return true;
}

// The seed sequence of start k of the component whose first body is
// `first_body`, so that every run is reproducible.
std::seed_seq StartSequence(std::uint64_t seed, int first_body, int k) {
  return std::seed_seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                       static_cast<std::uint32_t>(first_body), static_cast<std::uint32_t>(k)};
}

// One 64-bit seed drawn from `seq`.
std::uint64_t SeedFrom(std::seed_seq& seq) {
  std::uint32_t out[2];
  seq.generate(out, out + 2);
  return (static_cast<std::uint64_t>(out[0]) << 32) | out[1];
}

// Start k > 0: every body of the component turned to a uniformly random
// orientation and shifted by a quarter of the characteristic length.
void Perturb(Snapshot* s, std::seed_seq& seq, double length) {
  std::mt19937_64 rng(seq);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (PoseParameters& p : *s) {
    Eigen::Vector4d q;
    for (int i = 0; i < 4; ++i) q[i] = normal(rng);
    q.normalize();
    for (int i = 0; i < 4; ++i) p[static_cast<std::size_t>(i)] = q[i];
    for (int i = 4; i < 7; ++i) p[static_cast<std::size_t>(i)] += 0.25 * length * normal(rng);
  }
}

struct Context {
  const Problem& problem;
  const SolverOptions& options;
  double length;
  std::vector<double> scales;  // per relation of the problem: the size it is judged at
};

// Whether every relation of `compiled` holds at the current poses, judged in
// length units at each relation's size.
bool AllSatisfied(const CompiledProblem& compiled, const Context& ctx) {
  const std::vector<double> errors = compiled.LengthErrors(ctx.scales);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double scale = ctx.scales[static_cast<std::size_t>(compiled.relations()[k])];
    if (!(errors[k] <= ctx.options.residual_tolerance * scale)) return false;
  }
  return true;
}

struct StartsOutcome {
  bool solved = false;
  std::vector<Snapshot> solutions;  // distinct solved snapshots, in start order
  Snapshot best;                    // lowest residual (the first solution when solved)
};

// Starts per body of the second branch search, where the first found a
// joint's branches discrete and left a cycle open (see RunStarts): with 24
// the welded rings of 300 and 1,000 of the benchmark's seeds 17 and 1, 4, 5
// close (benchmarks/README.md, eighth pass).
constexpr int kDiscreteBranchStarts = 24;

// Multi-start Levenberg-Marquardt on one compiled component. Leaves `state`
// at the first solution, or at the best point when none solves. Once a start
// solves, `keep_searching` (called with `state` at that solution) decides
// whether the remaining starts run, to look for discrete alternatives.
// Starts before `first_start` are not run (one already made and failed).
StartsOutcome RunStarts(CompiledProblem& compiled, PoseState* state, const Context& ctx,
                        const std::function<bool()>& keep_searching,
                        const std::function<bool()>* placement_failed = nullptr, int first_start = 0) {
  const SolverOptions& options = ctx.options;
  const double length = ctx.length;
  StartsOutcome out;
  const bool cycles = options.place_sequentially && options.branch_width > 0 && compiled.HasCycles();
  const std::vector<int>& bodies = compiled.moving_bodies();
  const Snapshot base = Take(*state, bodies);
  double best_score = HUGE_VAL;
  const double inv_length = 1.0 / length;
  for (int k = first_start; k < options.num_starts; ++k) {
    Snapshot start = base;
    std::seed_seq seq = StartSequence(options.seed, bodies.empty() ? 0 : bodies.front(), k);
    if (k > 0) Perturb(&start, seq, length);
    Put(state, bodies, start);
    bool solved = false;
    const std::uint64_t placement_seed = SeedFrom(seq);
    if (options.place_sequentially) {
      // Once a start has solved, the others look for alternatives only:
      // their placement gives up at the first cycle it cannot close.
      compiled.Place(options, placement_seed, out.solved);
      solved = AllSatisfied(compiled, ctx);
      // The first placement failed: a conflict among a few relations near
      // its worst misfit, shown as such, ends the search before the joint
      // descent and the branch search spend many solves on a component
      // that cannot close.
      if (!solved && k == 0 && placement_failed != nullptr && (*placement_failed)()) {
        out.best = Take(*state, bodies);
        break;
      }
    }
    // What the placement left open, the joint descent closes when it is a
    // continuous misfit (shortened where a branch search can follow).
    // A start looking for alternatives on a component with cycles is only
    // placed: a joint descent from a random turn of a large loop costs
    // seconds and rarely finds another solution.
    if (!solved && !(cycles && out.solved)) {
      SolverOptions first = options;
      if (cycles && !out.solved) first.max_iterations = std::max(1, options.max_iterations / 4);
      compiled.Minimize(first);
      solved = AllSatisfied(compiled, ctx);
    }
    // A cycle still open: place again choosing every joint's branch by the
    // cycles, from the same start as a prior, then the joint descent. Once a
    // start has solved, the others only look for alternatives and are not
    // worth the search.
    if (!solved && cycles && !out.solved) {
      PoseState prior = *state;
      Put(&prior, bodies, start);
      bool discrete = false;
      compiled.PlaceBranches(options, placement_seed, prior, options.branch_width, 0, &discrete);
      solved = AllSatisfied(compiled, ctx);
      if (!solved) {
        compiled.Minimize(options);
        solved = AllSatisfied(compiled, ctx);
      }
      // Some joints' branches were discrete (welded): their eight starts
      // may have missed the true one of some joint (on the welded ring of
      // 300 of the benchmark's seed 17, one 0.92 rad from the branch nearest
      // its start). The search again with more starts for those, the
      // better of the two kept.
      if (!solved && discrete) {
        const Snapshot first_try = Take(*state, bodies);
        const double first_misfit = SumOfSquares(compiled.RelationResiduals());
        compiled.PlaceBranches(options, placement_seed, prior, options.branch_width, kDiscreteBranchStarts);
        solved = AllSatisfied(compiled, ctx);
        if (!solved) {
          compiled.Minimize(options);
          solved = AllSatisfied(compiled, ctx);
        }
        if (!solved && !(SumOfSquares(compiled.RelationResiduals()) < first_misfit)) Put(state, bodies, first_try);
      }
    }
    const std::vector<double> residuals = compiled.RelationResiduals();
    Snapshot result = Take(*state, bodies);
    const double score = SumOfSquares(residuals);
    if (solved) {
      bool is_new = true;
      for (const Snapshot& s : out.solutions) is_new = is_new && !SameSolution(s, result, inv_length);
      if (is_new) out.solutions.push_back(result);
      if (!out.solved) {
        out.solved = true;
        out.best = result;
        if (!keep_searching()) break;
      }
    } else if (!out.solved && (out.best.empty() || score < best_score)) {  // a NaN score still leaves a best
      best_score = score;
      out.best = result;
    }
  }
  if (out.best.empty()) out.best = base;  // no start made
  Put(state, bodies, out.best);
  return out;
}

// The relations of the first part of `subset` that cannot be satisfied from
// `start` (nor from the perturbed starts), or nothing if all of it solves.
// `held`, if given, receives for each of them whether it holds at the best
// point the search reached (the least-squares point of a failed descent).
std::optional<std::vector<int>> FirstInconsistent(const Context& ctx, const std::vector<int>& subset,
                                                  const PoseState& start, std::vector<bool>* held = nullptr) {
  std::vector<int> constant;
  const std::vector<Component> comps = Components(ctx.problem, subset, &constant);
  for (int r : constant) {
    PoseState s = start;
    CompiledProblem compiled(ctx.problem, {r}, 1.0 / ctx.length, &s);
    if (!AllSatisfied(compiled, ctx)) {
      if (held != nullptr) held->assign(1, false);
      return std::vector<int>{r};
    }
  }
  for (const Component& comp : comps) {
    PoseState s = start;
    CompiledProblem compiled(ctx.problem, comp.relations, 1.0 / ctx.length, &s);
    if (!RunStarts(compiled, &s, ctx, [] { return false; }).solved) {
      if (held != nullptr) {
        const std::vector<double> errors = compiled.LengthErrors(ctx.scales);
        held->clear();
        for (std::size_t k = 0; k < errors.size(); ++k) {
          held->push_back(errors[k] <= ctx.options.residual_tolerance *
                                           ctx.scales[static_cast<std::size_t>(comp.relations[k])]);
        }
      }
      return comp.relations;
    }
  }
  return std::nullopt;
}

// An irreducible conflicting subset of an inconsistent component, by the
// deletion filter. To keep it cheap on large components the filter does not
// start from the whole component: relations are taken in breadth-first order
// from the one with the largest residual at the least-squares point, in
// growing prefixes (1, 2, 4, ...) until a prefix is itself inconsistent, and
// every test solves only the inconsistent component of what is left.
std::vector<int> FindConflict(const Context& ctx, const std::vector<int>& relations,
                              const std::vector<double>& residuals, const PoseState& best,
                              std::size_t max_prefix = SIZE_MAX, int from = -1) {
  const std::size_t n = relations.size();
  std::size_t seed = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (residuals[i] > residuals[seed]) seed = i;
  }
  if (from >= 0) seed = static_cast<std::size_t>(from);
  // Breadth-first order over relations sharing a moving body.
  std::vector<std::vector<int>> by_body(ctx.problem.bodies().size());
  for (std::size_t i = 0; i < n; ++i) {
    for (int b : MovingBodiesOf(ctx.problem, relations[i])) by_body[static_cast<std::size_t>(b)].push_back(static_cast<int>(i));
  }
  std::vector<int> order;
  std::vector<bool> seen(n, false);
  order.push_back(static_cast<int>(seed));
  seen[seed] = true;
  for (std::size_t head = 0; head < order.size(); ++head) {
    for (int b : MovingBodiesOf(ctx.problem, relations[static_cast<std::size_t>(order[head])])) {
      for (int j : by_body[static_cast<std::size_t>(b)]) {
        if (!seen[static_cast<std::size_t>(j)]) {
          seen[static_cast<std::size_t>(j)] = true;
          order.push_back(j);
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!seen[i]) order.push_back(static_cast<int>(i));
  }
  std::vector<int> conflict;
  std::vector<bool> held;
  for (std::size_t k = 1;; k = std::min(2 * k, n)) {
    if (k > max_prefix) return {};  // no small conflict around the worst relation
    std::vector<int> prefix;
    for (std::size_t i = 0; i < k; ++i) prefix.push_back(relations[static_cast<std::size_t>(order[i])]);
    std::sort(prefix.begin(), prefix.end());
    if (auto failing = FirstInconsistent(ctx, prefix, best, &held)) {
      conflict = *failing;
      break;
    }
    if (k == n) {
      conflict = relations;  // the re-solves all failed to reproduce it: report the component
      return conflict;
    }
  }
  // The conflict read from the failed descent first: at its least-squares
  // point the misfit sits on the relations that fight each other, and those
  // that hold there are most often outside the conflict. One test drops
  // them all at once (a failing test costs a failed search, as much as a
  // whole solve of the set); the deletion filter below then only runs over
  // what is left. Where the relations left open are consistent on their
  // own (a conflict with a member that held), nothing is dropped.
  if (conflict.size() > 2) {
    std::vector<int> open;
    for (std::size_t k = 0; k < conflict.size(); ++k) {
      if (!held[k]) open.push_back(conflict[k]);
    }
    if (!open.empty() && open.size() < conflict.size()) {
      if (auto failing = FirstInconsistent(ctx, open, best)) conflict = *failing;
    }
  }
  // Deletion filter, last-added relations first: they are the least likely to
  // be part of the conflict, and dropping them shrinks the tests fastest.
  std::vector<int> candidates = conflict;
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
    auto pos = [&](int r) {
      return std::find(relations.begin(), relations.end(), r) - relations.begin();
    };
    const auto ra = std::find(order.begin(), order.end(), static_cast<int>(pos(a))) - order.begin();
    const auto rb = std::find(order.begin(), order.end(), static_cast<int>(pos(b))) - order.begin();
    return ra > rb;
  });
  for (int r : candidates) {
    if (std::find(conflict.begin(), conflict.end(), r) == conflict.end()) continue;
    std::vector<int> rest;
    for (int x : conflict) {
      if (x != r) rest.push_back(x);
    }
    if (rest.empty()) break;
    if (auto failing = FirstInconsistent(ctx, rest, best)) conflict = *failing;
  }
  std::sort(conflict.begin(), conflict.end());
  return conflict;
}

// Conflict sets are searched thoroughly enough to be called inconsistent
// only where the search is over one rigid relative pose, six numbers: at
// most this many bodies in all (fixed ones counted), or one moving body
// against any number of fixed ones. Larger sets are left undecided: on four
// bodies (a hinged square of a grid, 18 equations on 18 unknowns whose
// solutions are isolated points) 8 and then 64 starts over every branch
// missed solutions that exist (benchmark seeds 11 and 3 of the hinged
// 10 x 10 grid were called inconsistent so).
constexpr int kEvidenceBodies = 2;
// The early conflict probe (see SolveValidated): components of more than
// kProbeMinRelations relations, prefixes of at most kProbeRelations.
constexpr std::size_t kProbeMinRelations = 16;
constexpr std::size_t kProbeRelations = 16;
constexpr int kProbeSeeds = 4;  // open relations the probe starts from
// After every start has failed on a component of more than
// kProbeMinRelations relations, the conflict search grows its prefixes to at
// most this many relations. A conflict shown inconsistent lies on at most
// kEvidenceBodies bodies, so a larger prefix can only end in "undecided";
// growing it to the whole component re-solves the component a dozen times
// (a welded ring of 1,000 that did not close ran past 200 s in that search).
constexpr std::size_t kFinalPrefixRelations = 64;

// Parallel relations a conflict set may hold and still be shown
// inconsistent: each has two discrete branches (directions equal or
// opposite) that no descent crosses, and every combination of them is
// searched, so at most 2^kEvidenceParallels searches.
constexpr int kEvidenceParallels = 4;

// Whether two point relations (coincident, distance) on one relative pose
// are proven unable to hold together, with no search: they tie two points
// X1, X2 of one rigid side to two points Y1, Y2 of the other (a moving body,
// or every fixed body together, the world) at distances d1, d2 (0 for
// coincident), and the sides are rigid, so a = |X1 - X2| and b = |Y1 - Y2|
// are fixed. Both relations hold iff the points close a quadrilateral
// X1 Y1 Y2 X2 with sides d1, b, d2, a (with one side held, the other can be
// moved to put Y1, Y2 at any two points b apart), and one exists, in a
// plane, iff no side exceeds the sum of the other three. When one does by
// more than the relations' tolerances allow (each distance may be off by
// its tolerance in length units; four times that is asked), no pose
// satisfies both. This is the
// "distances that cannot add up" of issue 15: a proof for the pair, where
// the thorough search below is evidence.
bool DistancesCannotAddUp(const Context& ctx, int r1, int r2) {
  const auto& bodies = ctx.problem.bodies();
  struct Fact {
    int near_body = -1, far_body = -1;  // far: -1 for the world
    Eigen::Vector3d near_point, far_point;  // near: its body's frame; far: its body's frame, or the world's
    double distance = 0.0;
  };
  auto side = [&](int body) { return bodies[static_cast<std::size_t>(body)].fixed ? -1 : body; };
  auto fact = [&](int r) -> std::optional<Fact> {
    const Relation& rel = ctx.problem.relations()[static_cast<std::size_t>(r)];
    if (rel.kind != Predicate::kCoincident && rel.kind != Predicate::kDistance) return std::nullopt;
    Fact f;
    const Entity& e0 = rel.arguments[0];
    const Entity& e1 = rel.arguments[1];
    const bool first_near = side(e0.body) >= 0;
    const Entity& n = first_near ? e0 : e1;
    const Entity& o = first_near ? e1 : e0;
    f.near_body = side(n.body);
    f.far_body = side(o.body);
    if (f.near_body < 0 || f.near_body == f.far_body) return std::nullopt;  // constant, or one body with itself
    f.near_point = n.point;
    f.far_point = f.far_body < 0 ? Eigen::Vector3d(bodies[static_cast<std::size_t>(o.body)].world_T_body * o.point)
                                 : o.point;
    f.distance = rel.kind == Predicate::kDistance ? rel.value.value_or(0.0) : 0.0;
    return f;
  };
  const std::optional<Fact> f1 = fact(r1);
  std::optional<Fact> f2 = fact(r2);
  if (!f1 || !f2) return false;
  if (f2->near_body != f1->near_body) {  // the same two sides, named the other way round
    if (f2->far_body != f1->near_body || f1->far_body != f2->near_body) return false;
    std::swap(f2->near_body, f2->far_body);
    std::swap(f2->near_point, f2->far_point);
  } else if (f2->far_body != f1->far_body) {
    return false;
  }
  const double sides[4] = {f1->distance, (f1->far_point - f2->far_point).norm(), f2->distance,
                           (f1->near_point - f2->near_point).norm()};
  double sum = 0.0, longest = 0.0;
  for (double x : sides) {
    if (!std::isfinite(x) || !(x <= internal::kMaxMagnitude)) return false;
    sum += x;
    longest = std::max(longest, x);
  }
  const double slack = 2.0 * ctx.options.residual_tolerance *
                       (ctx.scales[static_cast<std::size_t>(r1)] + ctx.scales[static_cast<std::size_t>(r2)]);
  const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * sum;
  return longest - (sum - longest) > 2.0 * slack + rounding;
}

// A pair of `relations` whose distances cannot add up (DistancesCannotAddUp),
// looked for from the relations at positions `open` (in that order, the
// worst misfit first) against every relation sharing a moving body with
// each: the conflict read off the failed placement with no search. Each
// relation of such a pair holds on its own (two points of different sides
// at a distance >= 0), so the pair is an irreducible conflict, and none
// smaller exists unless a relation on its own cannot hold, which needs its
// entities on one rigid side (`relations` must have none such).
std::optional<std::vector<int>> ProvenPair(const Context& ctx, const std::vector<int>& relations,
                                           const std::vector<int>& open) {
  std::vector<std::vector<int>> by_body(ctx.problem.bodies().size());
  auto side = [&](const Entity& e) { return ctx.problem.bodies()[static_cast<std::size_t>(e.body)].fixed ? -1 : e.body; };
  for (int r : relations) {
    const Relation& rel = ctx.problem.relations()[static_cast<std::size_t>(r)];
    bool one_side = true;
    for (const Entity& e : rel.arguments) one_side = one_side && side(e) == side(rel.arguments.front());
    if (one_side) return std::nullopt;  // a relation within one rigid side: it may fail on its own
    for (int b : MovingBodiesOf(ctx.problem, r)) by_body[static_cast<std::size_t>(b)].push_back(r);
  }
  for (int k : open) {
    const int r = relations[static_cast<std::size_t>(k)];
    const Relation& rel = ctx.problem.relations()[static_cast<std::size_t>(r)];
    if (rel.kind != Predicate::kCoincident && rel.kind != Predicate::kDistance) continue;
    for (int b : MovingBodiesOf(ctx.problem, r)) {
      for (int other : by_body[static_cast<std::size_t>(b)]) {
        if (other != r && DistancesCannotAddUp(ctx, r, other)) return std::vector<int>{std::min(r, other), std::max(r, other)};
      }
    }
  }
  return std::nullopt;
}

// Positions in `compiled.relations()` of the relations that do not hold,
// the largest of `residuals` (parallel to them) first.
std::vector<int> OpenByMisfit(const CompiledProblem& compiled, const Context& ctx, const std::vector<double>& residuals) {
  const std::vector<double> errors = compiled.LengthErrors(ctx.scales);
  std::vector<int> open;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    if (!(errors[k] <= ctx.options.residual_tolerance * ctx.scales[static_cast<std::size_t>(compiled.relations()[k])])) {
      open.push_back(static_cast<int>(k));
    }
  }
  std::stable_sort(open.begin(), open.end(), [&](int a, int b) {
    return residuals[static_cast<std::size_t>(a)] > residuals[static_cast<std::size_t>(b)];
  });
  return open;
}

// Whether `conflict` is shown inconsistent. A relation between fixed bodies
// that does not hold is certain. Otherwise the set lies on one moving body
// or on two bodies in all (kEvidenceBodies), holds at most
// kEvidenceParallels parallel relations, and a thorough search fails in
// every discrete branch of its parallel relations: each combination of
// their directions (equal or opposite) is compiled as such and searched
// from at least eight starts, each placed body by body, then the joint
// descent. A search over both directions at once can miss the one branch
// that holds in every start. That is evidence, not a proof; any other set,
// or one that a search solves, is undecided.
//
// `failed_from_start` says that `conflict`, compiled as one set, already
// failed a search with `ctx`'s options from `start` (FindConflict's tests):
// where the thorough search's first starts would repeat those exactly (the
// placement on, no cycle to branch over, no parallel to split: the same
// seeds, the same descents), they are not made again.
bool ShownInconsistent(const Context& ctx, const std::vector<int>& conflict, const PoseState& start,
                       bool failed_from_start = false) {
  if (conflict.empty()) return false;
  std::vector<int> constant;
  const std::vector<Component> comps = Components(ctx.problem, conflict, &constant);
  for (int r : constant) {
    PoseState s = start;
    CompiledProblem compiled(ctx.problem, {r}, 1.0 / ctx.length, &s);
    if (!AllSatisfied(compiled, ctx)) return true;
  }
  std::size_t moving = 0;
  for (const Component& comp : comps) moving += comp.bodies.size();
  std::vector<int> touched;
  for (int r : conflict) {
    for (const Entity& e : ctx.problem.relations()[static_cast<std::size_t>(r)].arguments) {
      if (std::find(touched.begin(), touched.end(), e.body) == touched.end()) touched.push_back(e.body);
    }
  }
  if (moving > 1 && touched.size() > static_cast<std::size_t>(kEvidenceBodies)) return false;
  // Two point relations whose distances cannot add up: proven, no search.
  for (const Component& comp : comps) {
    if (comp.relations.size() == 2 && DistancesCannotAddUp(ctx, comp.relations[0], comp.relations[1])) return true;
  }
  SolverOptions thorough = ctx.options;
  thorough.num_starts = std::max(ctx.options.num_starts, 8);
  thorough.place_sequentially = true;
  thorough.branch_width = std::max(ctx.options.branch_width, 16);
  const Context strict{ctx.problem, thorough, ctx.length, ctx.scales};
  for (const Component& comp : comps) {
    std::vector<std::size_t> parallels;
    for (std::size_t k = 0; k < comp.relations.size(); ++k) {
      if (ctx.problem.relations()[static_cast<std::size_t>(comp.relations[k])].kind == Predicate::kParallel) {
        parallels.push_back(k);
      }
    }
    if (parallels.size() > static_cast<std::size_t>(kEvidenceParallels)) return false;
    bool solves = false;
    for (unsigned mask = 0; !solves && mask < (1u << parallels.size()); ++mask) {
      std::vector<int> signs;
      if (!parallels.empty()) {
        signs.assign(comp.relations.size(), 0);
        for (std::size_t i = 0; i < parallels.size(); ++i) signs[parallels[i]] = (mask >> i) & 1u ? -1 : 1;
      }
      PoseState s = start;
      CompiledProblem compiled(ctx.problem, comp.relations, 1.0 / ctx.length, &s, signs);
      const bool repeat = failed_from_start && comps.size() == 1 && constant.empty() && parallels.empty() &&
                          ctx.options.place_sequentially && !compiled.HasCycles();
      solves = RunStarts(compiled, &s, strict, [] { return false; }, nullptr, repeat ? ctx.options.num_starts : 0).solved;
    }
    if (!solves) return true;  // this part of the set holds in no branch searched
  }
  return false;
}

std::string Labels(const Problem& problem, const std::vector<int>& relations, std::size_t at_most = SIZE_MAX) {
  std::string out;
  for (std::size_t i = 0; i < relations.size(); ++i) {
    const int r = relations[i];
    if (i == at_most) {
      out += " and " + std::to_string(relations.size() - at_most) + " more";
      break;
    }
    if (!out.empty()) out += ", ";
    out += '#';
    out += std::to_string(r);
    out += " '";
    out += problem.relations()[static_cast<std::size_t>(r)].label;
    out += '\'';
  }
  return out;
}

std::string AlternativeLabel(const Problem& problem, int component, int index, int count,
                             const std::vector<int>& bodies, const Snapshot& first, const Snapshot& mine) {
  std::string label = "component " + std::to_string(component) + ", alternative " + std::to_string(index) +
                      " of " + std::to_string(count);
  if (index == 0) return label;
  std::size_t most = 0;
  double angle = -1.0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const double a = RotationAngle(first[i], mine[i]);
    if (a > angle) {
      angle = a;
      most = i;
    }
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " rotated %.1f deg from alternative 0", angle * 180.0 / M_PI);
  return label + ": " + problem.bodies()[static_cast<std::size_t>(bodies[most])].name + buffer;
}

// What was tried on a component left undecided, for the message.
std::string TriedText(const SolverOptions& options, const Component& comp, const std::vector<int>& suspect) {
  std::string text = "component of " + std::to_string(comp.bodies.size()) + " bodies: " +
                     std::to_string(options.num_starts) + (options.num_starts == 1 ? " start" : " starts");
  if (options.place_sequentially) {
    text += ", each placed body by body";
    if (options.branch_width > 0) text += " and through the branches of its cycles (" +
                                          std::to_string(options.branch_width) + " kept)";
  }
  text += ", then the joint descent";
  if (!suspect.empty()) {
    text += "; the " + std::to_string(suspect.size()) + " relations that failed together were not shown to conflict";
  }
  return text;
}

Summary SolveValidated(const Problem& problem, const SolverOptions& options) {
  Summary summary;
  const double length = CharacteristicLength(problem);
  const double inv_length = 1.0 / length;
  summary.characteristic_length = length;
  const Context ctx{problem, options, length, JudgeScales(problem, length)};
  const auto& bodies = problem.bodies();
  const std::size_t nr = problem.relations().size();

  PoseState state;
  for (const Body& b : bodies) state.push_back(internal::ToParameters(b.world_T_body));
  summary.bodies.resize(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodySolution& bs = summary.bodies[i];
    bs.name = bodies[i].name;
    bs.fixed = bodies[i].fixed;
    bs.dof = bodies[i].fixed ? 0 : 6;
    if (!options.diagnose && !bodies[i].fixed) bs.dof = -1;
  }
  summary.diagnosis_complete = options.diagnose;

  std::vector<int> all(nr);
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> constant;
  const std::vector<Component> comps = Components(problem, all, &constant);
  summary.num_components = static_cast<int>(comps.size());
  std::vector<int> redundant_candidates;
  std::vector<std::string> undecided_tried;

  for (std::size_t c = 0; c < comps.size(); ++c) {
    const Component& comp = comps[c];
    CompiledProblem compiled(problem, comp.relations, inv_length, &state);
    // The remaining starts only matter for alternatives, and there are
    // discrete alternatives only where the first solution is rigid.
    std::optional<internal::Diagnosis> diagnosis;
    auto keep_searching = [&] {
      if (!options.diagnose) return true;
      diagnosis = internal::Diagnose(compiled, state, length, options);
      return diagnosis->nullity == 0;
    };
    // On a large component whose first placement fails, a conflict among
    // the few relations around the worst misfit (at most kProbeRelations,
    // on one relative pose, see kEvidenceBodies) is looked for at once.
    std::optional<std::vector<int>> early_conflict;
    const std::function<bool()> probe = [&] {
      const std::vector<double> residuals = compiled.RelationResiduals();
      // From each of the worst few relations left open (a placement leaves
      // a conflict's misfit where it is met, and a cycle's where it closes).
      std::vector<int> open = OpenByMisfit(compiled, ctx, residuals);
      if (auto pair = ProvenPair(ctx, comp.relations, open)) {
        early_conflict = std::move(*pair);
        return true;
      }
      if (open.size() > static_cast<std::size_t>(kProbeSeeds)) open.resize(static_cast<std::size_t>(kProbeSeeds));
      for (int from : open) {
        std::vector<int> conflict = FindConflict(ctx, comp.relations, residuals, state, kProbeRelations, from);
        if (!conflict.empty() && ShownInconsistent(ctx, conflict, state, true)) {
          early_conflict = std::move(conflict);
          return true;
        }
      }
      return false;
    };
    const bool may_probe = options.find_conflicts && comp.relations.size() > kProbeMinRelations;
    StartsOutcome starts = RunStarts(compiled, &state, ctx, keep_searching, may_probe ? &probe : nullptr);
    for (int b : comp.bodies) summary.bodies[static_cast<std::size_t>(b)].component = static_cast<int>(c);
    // Diagnose at the returned poses (the first solution, or the best point).
    if (options.diagnose && (!diagnosis || !starts.solved)) {
      diagnosis = internal::Diagnose(compiled, state, length, options);
    }
    // Several solutions are discrete alternatives only where the relations
    // leave no continuous freedom; otherwise they are points of one family.
    if (starts.solved && starts.solutions.size() > 1 && (!diagnosis || diagnosis->nullity == 0)) {
      const int count = static_cast<int>(starts.solutions.size());
      for (int k = 0; k < count; ++k) {
        Alternative alt;
        alt.component = static_cast<int>(c);
        alt.index = k;
        alt.bodies = comp.bodies;
        alt.label = AlternativeLabel(problem, static_cast<int>(c), k, count, comp.bodies, starts.solutions[0],
                                     starts.solutions[static_cast<std::size_t>(k)]);
        for (const PoseParameters& p : starts.solutions[static_cast<std::size_t>(k)]) {
          alt.world_T_body.push_back(internal::FromParameters(p.data()));
        }
        summary.alternatives.push_back(std::move(alt));
      }
      if (options.alternative > 0 && options.alternative < count) {
        Put(&state, compiled.moving_bodies(), starts.solutions[static_cast<std::size_t>(options.alternative)]);
        if (options.diagnose) diagnosis = internal::Diagnose(compiled, state, length, options);
      }
    }
    if (diagnosis) {
      const auto& moving = compiled.moving_bodies();
      for (std::size_t i = 0; i < moving.size(); ++i) {
        BodySolution& bs = summary.bodies[static_cast<std::size_t>(moving[i])];
        bs.dof = diagnosis->dof[i];
        bs.free_motions = diagnosis->free_motions[i];
      }
      summary.diagnosis_complete = summary.diagnosis_complete && diagnosis->complete;
      redundant_candidates.insert(redundant_candidates.end(), diagnosis->rank_redundant.begin(),
                                  diagnosis->rank_redundant.end());
    }
    if (!starts.solved && options.find_conflicts) {
      const std::vector<double> residuals = compiled.RelationResiduals();
      const std::size_t max_prefix = comp.relations.size() > kProbeMinRelations ? kFinalPrefixRelations : SIZE_MAX;
      if (!early_conflict) early_conflict = ProvenPair(ctx, comp.relations, OpenByMisfit(compiled, ctx, residuals));
      std::vector<int> conflict =
          early_conflict ? *early_conflict : FindConflict(ctx, comp.relations, residuals, state, max_prefix);
      const bool tested = conflict.size() < comp.relations.size();  // not the whole-component fallback
      if (early_conflict || ShownInconsistent(ctx, conflict, state, tested)) {
        summary.conflict_sets.push_back(std::move(conflict));
      } else {
        undecided_tried.push_back(TriedText(options, comp, conflict));
      }
    } else if (!starts.solved) {
      undecided_tried.push_back(TriedText(options, comp, {}));
    }
  }

  // Relations between fixed bodies only: nothing can change them.
  for (int r : constant) {
    CompiledProblem compiled(problem, {r}, inv_length, &state);
    if (!AllSatisfied(compiled, ctx)) summary.conflict_sets.push_back({r});
  }

  CompiledProblem everything(problem, all, inv_length, &state);
  const std::vector<double> residuals = everything.RelationResiduals();
  const std::vector<double> errors = everything.LengthErrors(ctx.scales);
  summary.relations.resize(nr);
  bool all_satisfied = true;
  for (std::size_t r = 0; r < nr; ++r) {
    summary.relations[r].residual = residuals[r];
    summary.relations[r].length_error = errors[r];
    summary.relations[r].satisfied = errors[r] <= options.residual_tolerance * ctx.scales[r];
    all_satisfied = all_satisfied && summary.relations[r].satisfied;
    if (!summary.relations[r].satisfied) summary.unsatisfied.push_back(static_cast<int>(r));
  }
  for (int r : redundant_candidates) {
    if (summary.relations[static_cast<std::size_t>(r)].satisfied) summary.redundant.push_back(r);
  }
  std::sort(summary.redundant.begin(), summary.redundant.end());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodySolution& bs = summary.bodies[i];
    bs.world_T_body = internal::FromParameters(state[i].data());
    // A moving body no relation reaches keeps all six motions.
    if (!bs.fixed && bs.component < 0 && options.diagnose) bs.free_motions = internal::AllMotions(bs.world_T_body);
  }

  if (all_satisfied) {
    summary.status = SolveStatus::kSolved;
    summary.conflict_sets.clear();
    summary.unsatisfied.clear();
    summary.message = "solved: all " + std::to_string(nr) + " relations hold";
  } else if (summary.conflict_sets.empty()) {
    summary.status = SolveStatus::kUndecided;
    summary.message = "undecided: relations " + Labels(problem, summary.unsatisfied, 10) +
                      " are not satisfied, and no conflict among them was shown (";
    for (std::size_t i = 0; i < undecided_tried.size(); ++i) summary.message += (i ? "; " : "") + undecided_tried[i];
    summary.message += ")";
  } else {
    summary.status = SolveStatus::kInconsistent;
    std::sort(summary.conflict_sets.begin(), summary.conflict_sets.end(),
              [](const auto& a, const auto& b) { return !a.empty() && (b.empty() || a.front() < b.front()); });
    if (!summary.conflict_sets.empty()) summary.conflicts = summary.conflict_sets.front();
    summary.message = summary.conflicts.empty()
                          ? "inconsistent: the relations cannot all hold"
                          : "inconsistent: relations " + Labels(problem, summary.conflicts) + " cannot hold together";
  }
  return summary;
}

}  // namespace

Summary Solve(const Problem& problem, const SolverOptions& options) {
  options.Validate();
  return SolveValidated(problem, options);
}

}  // namespace tenon::solver
