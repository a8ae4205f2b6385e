#include "compiled_problem.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include <Eigen/Geometry>

namespace tenon::solver::internal {
namespace {

ceres::Solver::Options LevenbergMarquardtOptions(int max_iterations) {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    o.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else {
    o.linear_solver_type = ceres::DENSE_QR;
  }
  o.max_num_iterations = max_iterations;
  // Relations leave whole families of poses free, so J^T J is singular and
  // LM's damping is the only thing bounding steps along the free motions.
  // Ceres' default floor on the damping diagonal (1e-6) lets those steps
  // grow huge and noisy on long chains (a 200-body chain then needs over
  // 200 iterations); 1e-2 keeps them tame without slowing the rest.
  o.min_lm_diagonal = 1e-2;
  o.function_tolerance = 1e-14;
  o.gradient_tolerance = 1e-16;
  o.parameter_tolerance = 1e-14;
  o.num_threads = 1;  // determinism and the shared machine
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

}  // namespace

CompiledProblem::CompiledProblem(const Problem& problem, std::vector<int> relations, double inv_length,
                                 PoseState* state, const std::vector<int>& direction_signs)
    : problem_(problem), relations_(std::move(relations)), inv_length_(inv_length), state_(state) {
  manifold_.reset(NewPoseManifold());
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.enable_fast_removal = false;
  ceres_ = std::make_unique<ceres::Problem>(po);
  const auto& bodies = problem_.bodies();
  column_of_body_.assign(bodies.size(), -1);
  std::vector<bool> added(bodies.size(), false);
  auto add_block = [&](int body) {
    const auto b = static_cast<std::size_t>(body);
    if (added[b]) return;
    added[b] = true;
    double* x = (*state_)[b].data();
    ceres_->AddParameterBlock(x, kPoseSize, manifold_.get());
    if (bodies[b].fixed) {
      ceres_->SetParameterBlockConstant(x);
    } else {
      moving_.push_back(body);
    }
  };
  for (std::size_t k = 0; k < relations_.size(); ++k) {
    const int r = relations_[k];
    for (Piece piece : CompilePieces(problem_.relations()[static_cast<std::size_t>(r)], r, inv_length_)) {
      if (!direction_signs.empty() && piece.kind == Predicate::kParallel) piece.direction_sign = direction_signs[k];
      pieces_.push_back(piece);
      piece_relation_.push_back(static_cast<int>(k));
      costs_.emplace_back(NewPieceCost(piece));
      const bool a_fixed = bodies[static_cast<std::size_t>(piece.a.body)].fixed;
      const bool b_fixed = bodies[static_cast<std::size_t>(piece.b.body)].fixed;
      if (a_fixed && b_fixed) continue;  // constant: evaluated, never minimised
      add_block(piece.a.body);
      add_block(piece.b.body);
      ceres_->AddResidualBlock(costs_.back().get(), nullptr, (*state_)[static_cast<std::size_t>(piece.a.body)].data(),
                               (*state_)[static_cast<std::size_t>(piece.b.body)].data());
    }
  }
  std::sort(moving_.begin(), moving_.end());
  for (std::size_t i = 0; i < moving_.size(); ++i) {
    column_of_body_[static_cast<std::size_t>(moving_[i])] = static_cast<int>(i) * kTangentSize;
  }
}

namespace {

// Starts of one body's placement: its pose, its three half turns, then
// random orientations.
constexpr int kPlacementStarts = 12;

PoseParameters PlacementStart(const PoseParameters& given, int k, std::uint64_t seed, int body) {
  if (k == 0) return given;
  const Eigen::Quaterniond q0(given[3], given[0], given[1], given[2]);
  Eigen::Quaterniond q;
  if (k <= 3) {
    q = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::Unit(k - 1)));
  } else {
    // One integer seed (a seed_seq costs more than the descent it starts).
    std::mt19937_64 rng(seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(body + 1)) ^
                        (0xC2B2AE3D27D4EB4FULL * static_cast<std::uint64_t>(k)));
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::Vector4d v;
    for (int i = 0; i < 4; ++i) v[i] = normal(rng);
    q = Eigen::Quaterniond(v[0], v[1], v[2], v[3]);
  }
  q.normalize();
  PoseParameters x = given;
  x[0] = q.x();
  x[1] = q.y();
  x[2] = q.z();
  x[3] = q.w();
  return x;
}

// Squared distance of two poses: rotation angle (radians) and translation in
// characteristic lengths.
double PoseDistance2(const PoseParameters& a, const PoseParameters& b, double inv_length) {
  const double dot = std::min(1.0, std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]));
  const double angle = 2.0 * std::acos(dot);
  const double dx = (a[4] - b[4]) * inv_length, dy = (a[5] - b[5]) * inv_length, dz = (a[6] - b[6]) * inv_length;
  return angle * angle + dx * dx + dy * dy + dz * dz;
}

}  // namespace

std::vector<CompiledProblem::Step> CompiledProblem::Order(bool by_index) const {
  const std::size_t nb = problem_.bodies().size();
  std::vector<std::vector<int>> pieces_of(nb);
  auto moving = [&](int body) { return column_of_body_[static_cast<std::size_t>(body)] >= 0; };
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    for (int body : {pieces_[i].a.body, pieces_[i].b.body}) {
      if (moving(body)) pieces_of[static_cast<std::size_t>(body)].push_back(static_cast<int>(i));
    }
  }
  auto other = [&](int piece, int body) {
    const Piece& p = pieces_[static_cast<std::size_t>(piece)];
    return p.a.body == body ? p.b.body : p.a.body;
  };
  std::vector<bool> placed(nb, true);
  for (int body : moving_) placed[static_cast<std::size_t>(body)] = false;
  // Unplaced bodies with rows to placed ones, most rows first, then those
  // whose placement gives the most other waiting bodies a second placed
  // neighbour (each such body then closes a cycle), then by index. The
  // second key closes the cycles of a mesh (a grid) as soon as they can
  // close, each with one body on it placed freely since the last closure,
  // instead of after a long run of free joints (a whole row) that the
  // closure cannot move. On a chain or a tree it never decides anything
  // that changes the placement (every body has one placed neighbour, in
  // any order), and on a single ring it keeps the order around the ring.
  std::vector<int> rows(nb, 0);
  std::vector<int> stamp(nb, -1);
  int stamps = 0;
  auto waiting = [&](int body) {
    return !placed[static_cast<std::size_t>(body)] && rows[static_cast<std::size_t>(body)] > 0;
  };
  auto closes = [&](int body) {
    ++stamps;
    int n = 0;
    for (int piece : pieces_of[static_cast<std::size_t>(body)]) {
      const int o = other(piece, body);
      if (o == body || stamp[static_cast<std::size_t>(o)] == stamps) continue;
      stamp[static_cast<std::size_t>(o)] = stamps;
      n += waiting(o);
    }
    return n;
  };
  std::vector<std::tuple<int, int, int>> key(nb);
  std::set<std::tuple<int, int, int>> ready;
  auto rekey = [&](int body) {
    const auto b = static_cast<std::size_t>(body);
    if (!waiting(body)) return;
    ready.erase(key[b]);
    key[b] = {-rows[b], by_index ? 0 : -closes(body), body};
    ready.insert(key[b]);
  };
  for (int body : moving_) {
    for (int piece : pieces_of[static_cast<std::size_t>(body)]) {
      if (placed[static_cast<std::size_t>(other(piece, body))]) {
        rows[static_cast<std::size_t>(body)] += NumResiduals(pieces_[static_cast<std::size_t>(piece)]);
      }
    }
  }
  for (int body : moving_) rekey(body);
  std::vector<int> touched;
  std::vector<Step> steps;
  std::size_t next_anchor = 0;
  for (std::size_t done = 0; done < moving_.size(); ++done) {
    Step step;
    if (!ready.empty()) {
      step.body = std::get<2>(*ready.begin());
      ready.erase(ready.begin());
      std::vector<int> reached;
      for (int piece : pieces_of[static_cast<std::size_t>(step.body)]) {
        const int o = other(piece, step.body);
        if (placed[static_cast<std::size_t>(o)]) {
          step.pieces.push_back(piece);
          if (std::find(reached.begin(), reached.end(), o) == reached.end()) reached.push_back(o);
        }
      }
      step.neighbours = static_cast<int>(reached.size());
    } else {
      // No body is tied to a placed one: anchor the first unplaced where it is.
      while (placed[static_cast<std::size_t>(moving_[next_anchor])]) ++next_anchor;
      step.body = moving_[next_anchor];
    }
    placed[static_cast<std::size_t>(step.body)] = true;
    // The waiting bodies whose keys change: the unplaced neighbours (more
    // rows), and the waiting neighbours of those that start waiting now.
    touched.clear();
    for (int piece : pieces_of[static_cast<std::size_t>(step.body)]) {
      const int o = other(piece, step.body);
      const auto ob = static_cast<std::size_t>(o);
      if (placed[ob]) continue;
      if (rows[ob] == 0) {
        for (int q : pieces_of[ob]) {
          if (waiting(other(q, o))) touched.push_back(other(q, o));
        }
      }
      rows[ob] += NumResiduals(pieces_[static_cast<std::size_t>(piece)]);
      touched.push_back(o);
    }
    for (int body : touched) rekey(body);
    steps.push_back(std::move(step));
  }
  return steps;
}

bool CompiledProblem::HasCycles() const {
  for (const Step& step : Order()) {
    if (step.neighbours > 1) return true;
  }
  return false;
}

void CompiledProblem::Place(const SolverOptions& options, std::uint64_t seed, bool give_up_when_open) {
  const PoseState start = *state_;
  const std::vector<Step> order = Order();
  if (PlaceAlong(order, options, seed, give_up_when_open) || give_up_when_open) return;
  // A cycle left open can be closed later by another body's local closure
  // (its window moves the bodies of the open cycle too).
  if (PiecesHold(options)) return;
  // A cycle left open: the placement in the order by index alone, from the
  // same start, kept when it leaves less misfit (each order closes grids
  // that the other leaves open). Where that order is the same (a ring, a
  // chain), the placement would be the same: not done again.
  const std::vector<Step> by_index = Order(true);
  const bool same = std::equal(order.begin(), order.end(), by_index.begin(), by_index.end(),
                               [](const Step& x, const Step& y) { return x.body == y.body && x.pieces == y.pieces; });
  if (same) return;
  auto misfit = [&] {
    double sum = 0.0;
    for (double r : RelationResiduals()) sum += r * r;
    return sum;
  };
  const double first_misfit = misfit();
  const PoseState first = *state_;
  *state_ = start;
  PlaceAlong(by_index, options, seed, false);
  if (!(misfit() < first_misfit)) *state_ = first;
}

double CompiledProblem::PieceSquare(std::size_t i, std::vector<double>* r) const {
  const Piece& p = pieces_[i];
  const double* params[2] = {(*state_)[static_cast<std::size_t>(p.a.body)].data(),
                             (*state_)[static_cast<std::size_t>(p.b.body)].data()};
  r->assign(static_cast<std::size_t>(NumResiduals(p)), 0.0);
  if (!costs_[i]->Evaluate(params, r->data(), nullptr)) return HUGE_VAL;
  double sq = 0.0;
  for (double v : *r) sq += v * v;
  return sq;
}

bool CompiledProblem::PiecesHold(const SolverOptions& options) const {
  const double enough = options.residual_tolerance * options.residual_tolerance;
  std::vector<double> r;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (!(PieceSquare(i, &r) <= enough)) return false;
  }
  return true;
}

bool CompiledProblem::PlaceAlong(const std::vector<Step>& steps, const SolverOptions& options, std::uint64_t seed,
                                 bool give_up_when_open) {
  const double length = 1.0 / inv_length_;
  std::vector<const Piece*> local, tree;
  bool closed = true;
  bool edge_open = false;
  const bool cycles = std::any_of(steps.begin(), steps.end(), [](const Step& s) { return s.neighbours > 1; });
  const double enough = options.residual_tolerance * options.residual_tolerance;
  // Of the fits to `pieces` from the given pose and its three half turns,
  // the one nearest the given pose, if any fits.
  auto nearest_fit = [&](const std::vector<const Piece*>& pieces, int body, const PoseParameters& given,
                         PoseParameters* out) {
    double best_distance = HUGE_VAL;
    for (int k = 0; k < 4; ++k) {
      PoseParameters x = PlacementStart(given, k, seed, body);
      const double cost = PlaceBody(pieces, body, *state_, length, options.residual_tolerance, &x);
      const double distance = PoseDistance2(x, given, inv_length_);
      if (cost <= enough && distance < best_distance) {
        best_distance = distance;
        *out = x;
      }
    }
    return best_distance < HUGE_VAL;
  };
  std::vector<bool> placed(problem_.bodies().size(), true);
  for (int body : moving_) placed[static_cast<std::size_t>(body)] = false;
  for (const Step& step : steps) {
    placed[static_cast<std::size_t>(step.body)] = true;
    if (step.pieces.empty()) continue;
    local.clear();
    for (int piece : step.pieces) local.push_back(&pieces_[static_cast<std::size_t>(piece)]);
    PoseParameters& pose = (*state_)[static_cast<std::size_t>(step.body)];
    const PoseParameters given = pose;
    PoseParameters best = given;
    double best_cost = HUGE_VAL;
    int first = 0;
    // On a component with cycles the placement is a spanning tree's
    // (Carlone et al., "Initialization techniques for 3D SLAM", ICRA 2015,
    // on pose-graph initialisation): a body tied to one placed body takes,
    // of the branches of that joint, the one nearest its given pose (a
    // chain takes any branch, a cycle closes only through the right ones).
    // A body closing a cycle takes the first fit to all its placed
    // neighbours; when none of its starts fits (a branch upstream is
    // wrong, or the loop needs the joint descent), the placed bodies near
    // it are moved with it to close the cycle (CloseLocally); when that
    // fails too, it is placed on its tree edge alone, the neighbour with the most rows, so that the misfit
    // stays on the relations that close the cycle instead of spreading to
    // every body placed after it.
    if (cycles && step.neighbours == 1) {
      if (nearest_fit(local, step.body, given, &pose)) continue;
    } else if (cycles) {
      // Every start before the window moves: a body fitted to two placed
      // neighbours (ten equations on six unknowns for two hinges) often
      // misses from the first four when its start is a radian off.
      for (; first < kPlacementStarts && best_cost > enough; ++first) {
        PoseParameters x = PlacementStart(given, first, seed, step.body);
        const double cost = PlaceBody(local, step.body, *state_, length, options.residual_tolerance, &x);
        if (cost < best_cost) {
          best_cost = cost;
          best = x;
        }
      }
      if (best_cost > enough) {
        pose = best;
        if (!edge_open && CloseLocally(step.body, placed, options.residual_tolerance)) continue;
        if (!give_up_when_open && !edge_open && CloseByBranches(step.body, placed, options, seed)) continue;
        closed = false;
        if (give_up_when_open) return false;
        pose = given;
        std::vector<std::pair<int, int>> rows;  // (rows, neighbour)
        for (const Piece* p : local) {
          const int o = p->a.body == step.body ? p->b.body : p->a.body;
          auto it = std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.second == o; });
          if (it == rows.end()) it = rows.insert(rows.end(), {0, o});
          it->first += NumResiduals(*p);
        }
        const int parent = std::max_element(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
                             return x.first < y.first || (x.first == y.first && x.second > y.second);
                           })->second;
        tree.clear();
        for (const Piece* p : local) {
          if (p->a.body == parent || p->b.body == parent) tree.push_back(p);
        }
        if (nearest_fit(tree, step.body, given, &pose)) continue;
      }
    }
    for (int k = first; k < kPlacementStarts && best_cost > enough; ++k) {
      PoseParameters x = PlacementStart(given, k, seed, step.body);
      const double cost = PlaceBody(local, step.body, *state_, length, options.residual_tolerance, &x);
      if (cost < best_cost) {
        best_cost = cost;
        best = x;
      }
    }
    pose = best;
    // A body tied to one placed body that none of its starts fits: the
    // relations of that one joint fail (a conflict on one relative pose, or
    // a fit the descent missed). A cycle through it cannot close, and the
    // local closures after it are not attempted at all (on a ring every
    // cycle runs through it): the placement has failed, and what follows it
    // (the conflict probe, the joint descent) takes over. No consistent
    // ring or grid of the benchmarks had such a body (rings of 10 to 100,
    // grids of 5 x 5 and 10 x 10, welded and hinged, 20 seeds each:
    // benchmarks/README.md, seventh pass); chains and trees close no cycle.
    if (best_cost > enough && step.neighbours == 1) edge_open = true;
  }
  return closed;
}

bool CompiledProblem::ShortCycle(int from, int body, const std::vector<int>& targets, const std::vector<bool>& placed,
                                 int max_joints) const {
  const std::size_t nb = problem_.bodies().size();
  std::vector<int> depth(nb, -1);
  std::vector<int> queue = {from};
  depth[static_cast<std::size_t>(from)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int b = queue[head];
    const int d = depth[static_cast<std::size_t>(b)];
    if (b != from && std::find(targets.begin(), targets.end(), b) != targets.end()) return true;
    if (d >= max_joints) continue;
    for (const Piece& p : pieces_) {
      if (p.a.body != b && p.b.body != b) continue;
      const int o = p.a.body == b ? p.b.body : p.a.body;
      const auto ob = static_cast<std::size_t>(o);
      if (o == body || !placed[ob] || depth[ob] >= 0) continue;
      depth[ob] = d + 1;
      queue.push_back(o);
    }
  }
  return false;
}

bool CompiledProblem::CloseByBranches(int body, const std::vector<bool>& placed, const SolverOptions& options,
                                      std::uint64_t seed) {
  // Poses of a free neighbour sampled: its three half turns, then random
  // orientations, each fitted to its one holder. A hinge's angle is a
  // continuous branch that a few half turns do not reach: with 3 samples
  // the hinged 10 x 10 grid of the benchmark's seed 18 and the 17 x 17 of
  // seed 2 left a square open; with 63 every square of seeds 1 to 20
  // closed (benchmarks/README.md, sixth pass).
  constexpr int kSamples = 63;
  // Only a cycle of at most this many joints besides the two at `body` is
  // closed so (a square of a grid: 2); the samples' depth-1 closure moves
  // three bodies, which cannot take up the misfit of a long cycle (a ring),
  // where the scan would only cost time.
  constexpr int kShortCycleJoints = 4;
  const double length = 1.0 / inv_length_;
  const double enough = options.residual_tolerance * options.residual_tolerance;
  const std::size_t nb = problem_.bodies().size();
  auto is_placed = [&](int b) { return placed[static_cast<std::size_t>(b)]; };
  auto moving = [&](int b) { return column_of_body_[static_cast<std::size_t>(b)] >= 0; };
  // The pieces among placed bodies at `b`, those to `body` apart.
  auto pieces_at = [&](int b, std::vector<const Piece*>* to_others, std::vector<int>* others) {
    to_others->clear();
    others->clear();
    for (const Piece& p : pieces_) {
      if (p.a.body != b && p.b.body != b) continue;
      const int o = p.a.body == b ? p.b.body : p.a.body;
      if (o == b || !is_placed(o)) continue;
      if (o == body) continue;
      to_others->push_back(&p);
      if (std::find(others->begin(), others->end(), o) == others->end()) others->push_back(o);
    }
  };
  std::vector<const Piece*> local;
  std::vector<int> neighbours;
  pieces_at(body, &local, &neighbours);
  const PoseParameters given = (*state_)[static_cast<std::size_t>(body)];
  std::vector<const Piece*> held;
  std::vector<int> holders;
  std::vector<bool> seen(nb, false);
  struct Sample {
    double misfit;  // of `body`'s best fit to its placed neighbours
    PoseParameters free_pose, body_pose;
  };
  std::vector<Sample> samples;
  for (int free : neighbours) {
    if (!moving(free) || seen[static_cast<std::size_t>(free)]) continue;
    seen[static_cast<std::size_t>(free)] = true;
    pieces_at(free, &held, &holders);
    if (holders.size() != 1) continue;  // held by several: its pose is not a free branch
    if (!ShortCycle(free, body, neighbours, placed, kShortCycleJoints)) continue;
    const PoseParameters before = (*state_)[static_cast<std::size_t>(free)];
    samples.clear();
    for (int k = 1; k <= kSamples; ++k) {
      PoseParameters x = PlacementStart(before, k, seed, free);
      if (!(PlaceBody(held, free, *state_, length, options.residual_tolerance, &x) <= enough)) continue;
      if (PoseDistance2(x, before, inv_length_) < 1e-6) continue;  // the same branch
      if (std::any_of(samples.begin(), samples.end(),
                      [&](const Sample& s) { return PoseDistance2(s.free_pose, x, inv_length_) < 1e-6; })) {
        continue;
      }
      (*state_)[static_cast<std::size_t>(free)] = x;
      PoseParameters best = given;
      double best_cost = HUGE_VAL;
      for (int j = 0; j < 4 && best_cost > enough; ++j) {
        PoseParameters y = PlacementStart(given, j, seed, body);
        const double cost = PlaceBody(local, body, *state_, length, options.residual_tolerance, &y);
        if (cost < best_cost) {
          best_cost = cost;
          best = y;
        }
      }
      if (best_cost <= enough) {
        (*state_)[static_cast<std::size_t>(body)] = best;
        return true;
      }
      samples.push_back({best_cost, x, best});
    }
    // None fits outright: the pair closed by a local descent from each
    // sample, the least misfit first (measured: the first closes in most
    // squares, the 25th in the worst seen).
    std::stable_sort(samples.begin(), samples.end(),
                     [](const Sample& a, const Sample& b) { return a.misfit < b.misfit; });
    for (const Sample& sample : samples) {
      (*state_)[static_cast<std::size_t>(free)] = sample.free_pose;
      (*state_)[static_cast<std::size_t>(body)] = sample.body_pose;
      if (CloseLocally(body, placed, options.residual_tolerance, 1, 16)) return true;
    }
    (*state_)[static_cast<std::size_t>(body)] = given;
    (*state_)[static_cast<std::size_t>(free)] = before;
  }
  return false;
}

bool CompiledProblem::CloseLocally(int body, const std::vector<bool>& placed, double tolerance, int max_depth,
                                   std::size_t max_bodies) {
  // A window of three joints closed no square of a hinged 10 x 10 grid
  // after the first had failed; eight closed most (measured in
  // benchmarks/README.md).
  const int kDepth = max_depth;
  const std::size_t kMaxBodies = max_bodies;
  constexpr int kCloseIterations = 50;
  const std::size_t nb = problem_.bodies().size();
  std::vector<int> depth(nb, -1);
  std::vector<int> window = {body};
  depth[static_cast<std::size_t>(body)] = 0;
  std::vector<std::vector<int>> pieces_of(nb);
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Piece& p = pieces_[i];
    if (!placed[static_cast<std::size_t>(p.a.body)] || !placed[static_cast<std::size_t>(p.b.body)]) continue;
    pieces_of[static_cast<std::size_t>(p.a.body)].push_back(static_cast<int>(i));
    pieces_of[static_cast<std::size_t>(p.b.body)].push_back(static_cast<int>(i));
  }
  for (std::size_t head = 0; head < window.size() && window.size() < kMaxBodies; ++head) {
    const int b = window[head];
    if (depth[static_cast<std::size_t>(b)] >= kDepth) continue;
    for (int i : pieces_of[static_cast<std::size_t>(b)]) {
      const Piece& p = pieces_[static_cast<std::size_t>(i)];
      const int o = p.a.body == b ? p.b.body : p.a.body;
      if (column_of_body_[static_cast<std::size_t>(o)] < 0 || depth[static_cast<std::size_t>(o)] >= 0) continue;
      depth[static_cast<std::size_t>(o)] = depth[static_cast<std::size_t>(b)] + 1;
      window.push_back(o);
      if (window.size() >= kMaxBodies) break;
    }
  }
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem sub(po);
  std::vector<int> used;
  std::vector<bool> added(nb, false);
  for (int b : window) {
    for (int i : pieces_of[static_cast<std::size_t>(b)]) {
      if (std::find(used.begin(), used.end(), i) != used.end()) continue;
      used.push_back(i);
      const Piece& p = pieces_[static_cast<std::size_t>(i)];
      for (int e : {p.a.body, p.b.body}) {
        if (added[static_cast<std::size_t>(e)]) continue;
        added[static_cast<std::size_t>(e)] = true;
        double* x = (*state_)[static_cast<std::size_t>(e)].data();
        sub.AddParameterBlock(x, kPoseSize, manifold_.get());
        if (depth[static_cast<std::size_t>(e)] < 0) sub.SetParameterBlockConstant(x);
      }
      sub.AddResidualBlock(costs_[static_cast<std::size_t>(i)].get(), nullptr,
                           (*state_)[static_cast<std::size_t>(p.a.body)].data(),
                           (*state_)[static_cast<std::size_t>(p.b.body)].data());
    }
  }
  PoseState saved;
  for (int b : window) saved.push_back((*state_)[static_cast<std::size_t>(b)]);
  ceres::Solver::Summary summary;
  ceres::Solve(LevenbergMarquardtOptions(kCloseIterations), &sub, &summary);
  const double enough = tolerance * tolerance;
  bool closed = true;
  std::vector<double> r;
  for (int i : used) {
    if (!(PieceSquare(static_cast<std::size_t>(i), &r) <= enough)) {
      closed = false;
      break;
    }
  }
  if (!closed) {
    for (std::size_t k = 0; k < window.size(); ++k) (*state_)[static_cast<std::size_t>(window[k])] = saved[k];
  }
  return closed;
}

namespace {

// world_T_b * (world_T_a)^-1 * x: the pose x carried along with a body that
// moves from pose `from` to pose `to` (so the relative pose to it is kept).
PoseParameters Carry(const PoseParameters& from, const PoseParameters& to, const PoseParameters& x) {
  const Eigen::Quaterniond qf(from[3], from[0], from[1], from[2]), qt(to[3], to[0], to[1], to[2]),
      qx(x[3], x[0], x[1], x[2]);
  const Eigen::Vector3d tf(from[4], from[5], from[6]), tt(to[4], to[5], to[6]), tx(x[4], x[5], x[6]);
  const Eigen::Quaterniond d = (qt * qf.conjugate()).normalized();
  const Eigen::Quaterniond q = (d * qx).normalized();
  const Eigen::Vector3d t = d * (tx - tf) + tt;
  return {q.x(), q.y(), q.z(), q.w(), t.x(), t.y(), t.z()};
}

}  // namespace

double CompiledProblem::PlaceBranches(const SolverOptions& options, std::uint64_t seed, const PoseState& prior,
                                      int width, int discrete_starts, bool* discrete) {
  const double length = 1.0 / inv_length_;
  // A relation left unsatisfied weighs far more than any distance from the
  // prior, so a branch that closes a cycle always beats one that does not,
  // yet a cycle that closes only approximately (a hinged loop before the
  // joint descent) still ranks its placements.
  constexpr double kMisfitWeight = 1e4;
  constexpr double kDistinct = 1e-6;  // squared pose distance of two branches
  constexpr int kBranchStarts = 8;    // the prior pose, its three half turns, four random turns
  // The partial placements share their prefixes: each is a node naming the
  // body it placed, its pose and the placement it extends, so that keeping
  // `width` of them costs a node per body each, not a copy of every pose.
  struct Node {
    int parent;  // -1: the prior poses
    int body;
    PoseParameters pose;
  };
  std::vector<Node> nodes;
  struct Entry {
    double score = 0.0;
    int node = -1;
  };
  std::vector<Entry> beam(1);
  // Poses of the bodies not yet placed (and of fixed ones): the prior.
  PoseState scratch = *state_;
  for (int body : moving_) scratch[static_cast<std::size_t>(body)] = prior[static_cast<std::size_t>(body)];
  const PoseState base = scratch;
  auto pose_in = [&](int node, int body) -> const PoseParameters& {
    if (column_of_body_[static_cast<std::size_t>(body)] < 0) return base[static_cast<std::size_t>(body)];  // fixed
    for (int n = node; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent) {
      if (nodes[static_cast<std::size_t>(n)].body == body) return nodes[static_cast<std::size_t>(n)].pose;
    }
    return base[static_cast<std::size_t>(body)];
  };
  std::vector<const Piece*> local;
  std::vector<int> reached;
  struct Candidate {
    double score;
    int entry;
    PoseParameters pose;
  };
  std::vector<Candidate> candidates;
  if (discrete != nullptr) *discrete = false;
  for (const Step& step : Order()) {
    const auto b = static_cast<std::size_t>(step.body);
    if (step.pieces.empty()) continue;  // an anchor keeps its prior pose in every entry
    local.clear();
    reached.clear();
    for (int piece : step.pieces) {
      const Piece& p = pieces_[static_cast<std::size_t>(piece)];
      local.push_back(&p);
      const int o = p.a.body == step.body ? p.b.body : p.a.body;
      if (std::find(reached.begin(), reached.end(), o) == reached.end()) reached.push_back(o);
    }
    const int only_neighbour = step.neighbours == 1 ? reached.front() : -1;
    candidates.clear();
    auto propose = [&](int e, const PoseParameters& x, double misfit) {
      const double score = beam[static_cast<std::size_t>(e)].score + kMisfitWeight * misfit +
                           PoseDistance2(x, prior[b], inv_length_);
      for (const Candidate& c : candidates) {
        if (c.entry == e && PoseDistance2(c.pose, x, inv_length_) < kDistinct) return;
      }
      candidates.push_back({score, e, x});
    };
    // The branches found for the first entry. Relations depend only on the
    // relative pose of their two bodies, so when the body is tied to one
    // placed body alone, the same branches serve every other entry, carried
    // along with that neighbour.
    std::vector<std::pair<PoseParameters, double>> branches;
    for (std::size_t e = 0; e < beam.size(); ++e) {
      const int node = beam[e].node;
      const bool enumerate = e == 0 && only_neighbour >= 0;
      const bool first_fit = only_neighbour < 0;
      if (e > 0 && only_neighbour >= 0) {
        const PoseParameters& from = pose_in(beam[0].node, only_neighbour);
        const PoseParameters& to = pose_in(node, only_neighbour);
        for (const auto& [x, misfit] : branches) propose(static_cast<int>(e), Carry(from, to, x), misfit);
        continue;
      }
      for (int o : reached) scratch[static_cast<std::size_t>(o)] = pose_in(node, o);
      // A body tied to one placed body: every branch (for the first entry).
      // Tied to several: the cycles through it mostly decide it, so the
      // first start that fits them is enough.
      const double enough = options.residual_tolerance * options.residual_tolerance;
      const int starts = enumerate || first_fit ? kBranchStarts : 1;
      bool repeated = false;  // two starts reached the same fit
      for (int k = 0; k < (repeated ? std::max(starts, discrete_starts) : starts); ++k) {
        PoseParameters x = PlacementStart(prior[b], k, seed, step.body);
        const double misfit = PlaceBody(local, step.body, scratch, length, options.residual_tolerance, &x);
        if (!std::isfinite(misfit)) continue;
        if (enumerate && misfit <= enough) {
          repeated = repeated || std::any_of(branches.begin(), branches.end(), [&](const auto& f) {
                       return f.second <= enough && PoseDistance2(f.first, x, inv_length_) < kDistinct;
                     });
        }
        if (e == 0) branches.emplace_back(x, misfit);
        if (repeated && discrete != nullptr) *discrete = true;
        propose(static_cast<int>(e), x, misfit);
        if (first_fit && misfit <= enough) break;
      }
    }
    if (candidates.empty()) {
      for (std::size_t e = 0; e < beam.size(); ++e) candidates.push_back({beam[e].score + 1e300, static_cast<int>(e), prior[b]});
    }
    const std::size_t keep = std::min(candidates.size(), static_cast<std::size_t>(std::max(1, width)));
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep), candidates.end(),
                      [](const Candidate& x, const Candidate& y) { return x.score < y.score; });
    std::vector<Entry> next;
    next.reserve(keep);
    for (std::size_t i = 0; i < keep; ++i) {
      const Candidate& c = candidates[i];
      nodes.push_back({beam[static_cast<std::size_t>(c.entry)].node, step.body, c.pose});
      next.push_back({c.score, static_cast<int>(nodes.size()) - 1});
    }
    beam = std::move(next);
  }
  for (int body : moving_) (*state_)[static_cast<std::size_t>(body)] = base[static_cast<std::size_t>(body)];
  for (int n = beam[0].node; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent) {
    const Node& node = nodes[static_cast<std::size_t>(n)];
    (*state_)[static_cast<std::size_t>(node.body)] = node.pose;
  }
  return beam[0].score;
}

std::vector<double> CompiledProblem::LengthErrors(const std::vector<double>& scale_of) const {
  const double length = 1.0 / inv_length_;
  std::vector<double> squares(relations_.size(), 0.0);
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Piece& p = pieces_[i];
    const auto k = static_cast<std::size_t>(piece_relation_[i]);
    squares[k] += PieceSquaredLengthError(p, (*state_)[static_cast<std::size_t>(p.a.body)].data(),
                                          (*state_)[static_cast<std::size_t>(p.b.body)].data(), length,
                                          scale_of[static_cast<std::size_t>(relations_[k])]);
  }
  for (double& s : squares) s = std::sqrt(s);
  return squares;
}

void CompiledProblem::Minimize(const SolverOptions& options) {
  if (moving_.empty() || ceres_->NumResidualBlocks() == 0) return;
  ceres::Solver::Summary summary;
  ceres::Solve(LevenbergMarquardtOptions(options.max_iterations), ceres_.get(), &summary);
}

std::vector<double> CompiledProblem::RelationResiduals() const {
  std::vector<double> squares(relations_.size(), 0.0);
  std::vector<double> r;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    squares[static_cast<std::size_t>(piece_relation_[i])] += PieceSquare(i, &r);
  }
  for (double& s : squares) s = std::sqrt(s);
  return squares;
}

Eigen::SparseMatrix<double> CompiledProblem::Jacobian(std::vector<std::pair<int, int>>* relation_rows,
                                                  double inactive_below) const {
  std::vector<Eigen::Triplet<double>> triplets;
  if (relation_rows != nullptr) relation_rows->assign(relations_.size(), {0, 0});
  int row = 0;
  std::vector<double> r, ja, jb;
  Eigen::Matrix<double, kPoseSize, kTangentSize, Eigen::RowMajor> plus;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const Piece& p = pieces_[i];
    const int n = NumResiduals(p);
    const int body[2] = {p.a.body, p.b.body};
    const double* params[2] = {(*state_)[static_cast<std::size_t>(body[0])].data(),
                               (*state_)[static_cast<std::size_t>(body[1])].data()};
    r.assign(static_cast<std::size_t>(n), 0.0);
    ja.assign(static_cast<std::size_t>(n * kPoseSize), 0.0);
    jb.assign(static_cast<std::size_t>(n * kPoseSize), 0.0);
    double* jacobians[2] = {ja.data(), jb.data()};
    costs_[i]->Evaluate(params, r.data(), jacobians);
    for (int k = 0; k < 2; ++k) {
      const int col = column_of_body_[static_cast<std::size_t>(body[k])];
      if (col < 0) continue;  // fixed body
      manifold_->PlusJacobian(params[k], plus.data());
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, kPoseSize, Eigen::RowMajor>> j(jacobians[k], n,
                                                                                                   kPoseSize);
      Eigen::MatrixXd jt = j * plus;
      // Ceres' quaternion tangent delta rotates by 2|delta|: halve the columns
      // so that they are per radian of rotation vector, and multiply the
      // translation columns by L so that they are per characteristic length.
      jt.leftCols<3>() *= 0.5;
      jt.rightCols<3>() /= inv_length_;
      // The band-overlap hinge of `engaged` is an inequality: while it holds
      // it constrains nothing to first order, even on its boundary.
      if (p.kind == Predicate::kEngaged && r[6] <= inactive_below) jt.row(6).setZero();
      for (int a = 0; a < n; ++a) {
        for (int c = 0; c < kTangentSize; ++c) {
          if (jt(a, c) != 0.0) triplets.emplace_back(row + a, col + c, jt(a, c));
        }
      }
    }
    if (relation_rows != nullptr) {
      auto& range = (*relation_rows)[static_cast<std::size_t>(piece_relation_[i])];
      if (range.first == range.second) range.first = row;
      range.second = row + n;
    }
    row += n;
  }
  Eigen::SparseMatrix<double> jac(row, static_cast<Eigen::Index>(moving_.size()) * kTangentSize);
  jac.setFromTriplets(triplets.begin(), triplets.end());
  return jac;
}

}  // namespace tenon::solver::internal
