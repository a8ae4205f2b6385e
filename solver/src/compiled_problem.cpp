#include "compiled_problem.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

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
                                 PoseState* state)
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
    for (const Piece& piece : CompilePieces(problem_.relations()[static_cast<std::size_t>(r)], r, inv_length_)) {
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

}  // namespace

void CompiledProblem::Place(const SolverOptions& options, std::uint64_t seed) {
  const auto& bodies = problem_.bodies();
  const std::size_t nb = bodies.size();
  const double length = 1.0 / inv_length_;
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
  // Unplaced bodies with rows to placed ones, most rows first, then by index.
  std::vector<int> rows(nb, 0);
  std::set<std::pair<int, int>> ready;
  auto count = [&](int body, int piece) {
    const auto b = static_cast<std::size_t>(body);
    if (rows[b] > 0) ready.erase({-rows[b], body});
    rows[b] += NumResiduals(pieces_[static_cast<std::size_t>(piece)]);
    ready.insert({-rows[b], body});
  };
  for (int body : moving_) {
    for (int piece : pieces_of[static_cast<std::size_t>(body)]) {
      if (placed[static_cast<std::size_t>(other(piece, body))]) count(body, piece);
    }
  }
  std::vector<const Piece*> local;
  std::size_t next_anchor = 0;
  for (std::size_t done = 0; done < moving_.size(); ++done) {
    int body = -1;
    if (!ready.empty()) {
      body = ready.begin()->second;
      ready.erase(ready.begin());
      local.clear();
      for (int piece : pieces_of[static_cast<std::size_t>(body)]) {
        if (placed[static_cast<std::size_t>(other(piece, body))]) local.push_back(&pieces_[static_cast<std::size_t>(piece)]);
      }
      PoseParameters& pose = (*state_)[static_cast<std::size_t>(body)];
      const PoseParameters given = pose;
      PoseParameters best = given;
      double best_cost = HUGE_VAL;
      const double enough = options.residual_tolerance * options.residual_tolerance;
      for (int k = 0; k < kPlacementStarts && best_cost > enough; ++k) {
        PoseParameters x = PlacementStart(given, k, seed, body);
        const double cost = PlaceBody(local, body, *state_, length, options.residual_tolerance, &x);
        if (cost < best_cost) {
          best_cost = cost;
          best = x;
        }
      }
      pose = best;
    } else {
      // No body is tied to a placed one: anchor the first unplaced where it is.
      while (placed[static_cast<std::size_t>(moving_[next_anchor])]) ++next_anchor;
      body = moving_[next_anchor];
    }
    placed[static_cast<std::size_t>(body)] = true;
    for (int piece : pieces_of[static_cast<std::size_t>(body)]) {
      const int o = other(piece, body);
      if (!placed[static_cast<std::size_t>(o)]) count(o, piece);
    }
  }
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
    const Piece& p = pieces_[i];
    const double* params[2] = {(*state_)[static_cast<std::size_t>(p.a.body)].data(),
                               (*state_)[static_cast<std::size_t>(p.b.body)].data()};
    r.assign(static_cast<std::size_t>(NumResiduals(p)), 0.0);
    double sq = 0.0;
    if (costs_[i]->Evaluate(params, r.data(), nullptr)) {
      for (double v : r) sq += v * v;
    } else {
      sq = HUGE_VAL;
    }
    squares[static_cast<std::size_t>(piece_relation_[i])] += sq;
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
