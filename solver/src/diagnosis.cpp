#include "diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

namespace tenon::solver::internal {
namespace {

// A null-space component below this (in the column-scaled, orthonormal
// basis) is noise, not a motion of the body.
constexpr double kMotionThreshold = 1e-6;
// A relation is redundant only if no direction depends on it for more than
// 1 - kLeverageGap of its constraint (its rows' leverage stays below that):
// without it, every direction keeps at least 1% of its strength. A needed
// relation has leverage 1, so the sparse test's estimates need only be
// good to about this gap to decide; a relation repeated has 1/2, and one of
// the k relations around a loop that closes redundantly about 1 - 1/k.
constexpr double kLeverageGap = 1e-4;
// A Jacobian column this much smaller than the largest is rounding noise.
constexpr double kNegligibleColumn = 1e-12;

std::string Format(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", v.x(), v.y(), v.z());
  return buffer;
}

// Snaps numerical noise to zero and picks the sign with the largest
// component positive, so that equal motions print equally.
Eigen::Vector3d CleanDirection(Eigen::Vector3d d) {
  d.normalize();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-9) d[i] = 0.0;
  }
  Eigen::Index arg = 0;
  d.cwiseAbs().maxCoeff(&arg);
  if (d[arg] < 0) d = -d;
  return d.normalized();
}

Eigen::Vector3d CleanPoint(Eigen::Vector3d p, double length) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(p[i]) < 1e-9 * length) p[i] = 0.0;
  }
  return p;
}

FreeMotion Translation(const Eigen::Vector3d& direction) {
  FreeMotion m;
  m.kind = MotionKind::kTranslation;
  m.direction = CleanDirection(direction);
  m.description = "translation along " + Format(m.direction);
  return m;
}

// A twist (omega, v) of a body whose origin is at `origin`: the velocity of a
// world point x is omega x (x - origin) + v. Its axis passes through
// origin + omega x v / |omega|^2 with pitch omega.v / |omega|^2.
FreeMotion Rotation(const Eigen::Vector3d& omega, const Eigen::Vector3d& v, const Eigen::Vector3d& origin,
                    double length) {
  FreeMotion m;
  const double w2 = omega.squaredNorm();
  m.direction = CleanDirection(omega);
  m.point = CleanPoint(origin + omega.cross(v) / w2, length);
  m.pitch = omega.dot(v) / w2;
  if (std::abs(m.pitch) < 1e-7 * length) m.pitch = 0.0;
  if (omega.dot(m.direction) < 0) m.pitch = -m.pitch;
  m.kind = m.pitch == 0.0 ? MotionKind::kRotation : MotionKind::kScrew;
  m.description = (m.kind == MotionKind::kRotation ? "rotation about " : "screw about ") + Format(m.direction) +
                  " through " + Format(m.point);
  if (m.kind == MotionKind::kScrew) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, ", pitch %.6g per radian", m.pitch);
    m.description += buffer;
  }
  return m;
}

// Names a basis of the motions spanned by the columns of `w` (6 x d, rotation
// rows then translation rows in units of the characteristic length).
std::vector<FreeMotion> NameMotions(const Eigen::MatrixXd& w, const Eigen::Vector3d& origin, double length) {
  std::vector<FreeMotion> motions;
  const Eigen::Index d = w.cols();
  if (d == 0) return motions;
  const Eigen::MatrixXd top = w.topRows<3>();
  const Eigen::MatrixXd bottom = w.bottomRows<3>() * length;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_top(top, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double top_max = std::max(svd_top.singularValues().size() > 0 ? svd_top.singularValues()[0] : 0.0, 1e-300);
  Eigen::Index rot_rank = 0;
  for (Eigen::Index i = 0; i < svd_top.singularValues().size(); ++i) {
    if (svd_top.singularValues()[i] > 1e-8 * top_max && svd_top.singularValues()[i] > 1e-12) ++rot_rank;
  }
  // Pure translations: combinations with no rotation.
  Eigen::MatrixXd translations(3, 0);
  if (d > rot_rank) {
    const Eigen::MatrixXd null_top = svd_top.matrixV().rightCols(d - rot_rank);
    const Eigen::MatrixXd t = bottom * null_top;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_t(t, Eigen::ComputeThinU);
    const double tmax = svd_t.singularValues().size() > 0 ? svd_t.singularValues()[0] : 0.0;
    Eigen::Index t_rank = 0;
    for (Eigen::Index i = 0; i < svd_t.singularValues().size(); ++i) {
      if (svd_t.singularValues()[i] > 1e-8 * std::max(tmax, 1e-300)) ++t_rank;
    }
    translations = svd_t.matrixU().leftCols(t_rank);
    if (t_rank == 3) translations = Eigen::Matrix3d::Identity();
    for (Eigen::Index i = 0; i < translations.cols(); ++i) motions.push_back(Translation(translations.col(i)));
  }
  // Rotations: omega along the rotating directions (the world axes when all
  // three rotate), the accompanying v with free translations removed.
  Eigen::MatrixXd omegas = svd_top.matrixU().leftCols(rot_rank);
  if (rot_rank == 3) omegas = Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd pinv_top = svd_top.solve(Eigen::MatrixXd::Identity(3, 3));
  for (Eigen::Index i = 0; i < omegas.cols(); ++i) {
    const Eigen::VectorXd y = pinv_top * omegas.col(i);
    const Eigen::Vector3d omega = top * y;
    Eigen::Vector3d v = bottom * y;
    for (Eigen::Index k = 0; k < translations.cols(); ++k) {
      const Eigen::Vector3d t = translations.col(k);
      v -= t * t.dot(v);
    }
    motions.push_back(Rotation(omega, v, origin, length));
  }
  return motions;
}

// Orthonormal basis of the null space of the column-scaled Jacobian `a`
// (dense SVD), with rank-redundancy of each relation.
void DenseNullSpace(const Eigen::MatrixXd& a, const std::vector<std::pair<int, int>>& rows, double tolerance,
                    Eigen::MatrixXd* null_basis, std::vector<bool>* redundant) {
  const Eigen::Index n = a.cols();
  // A tall Jacobian is first reduced to its triangular factor (same singular
  // values and right vectors), which makes the SVD several times cheaper.
  Eigen::MatrixXd reduced;
  if (a.rows() > n) {
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
    reduced = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
  } else {
    reduced = a;
  }
  Eigen::BDCSVD<Eigen::MatrixXd> svd(reduced, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double smax = s.size() > 0 ? s[0] : 0.0;
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s[i] > tolerance * smax && s[i] > 0.0) ++rank;
  }
  *null_basis = svd.matrixV().rightCols(n - rank);
  // Rows S of J = U S V^T can be removed without losing rank iff the rows S of
  // U_r (orthonormal columns) do not reach norm 1 in any direction: the
  // smallest singular value of the remaining rows of U_r is sqrt(1 - s_max^2),
  // so the remaining Jacobian keeps roughly that times sigma_r, which must stay
  // above the rank threshold. The leverage gap 1 - s_max^2 must also reach
  // kLeverageGap, the test the sparse path can make, so that both agree.
  redundant->assign(rows.size(), false);
  // U_r = A V_r / sigma_r: the left singular vectors of the rank part.
  const Eigen::MatrixXd ur =
      (a * svd.matrixV().leftCols(rank)) * s.head(rank).cwiseInverse().asDiagonal();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto [begin, end] = rows[k];
    if (end <= begin || rank == 0) {
      (*redundant)[k] = true;
      continue;
    }
    // Largest singular value of the rows, from their small Gram matrix.
    const Eigen::MatrixXd block = ur.middleRows(begin, end - begin);
    const Eigen::MatrixXd gram = block * block.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram, Eigen::EigenvaluesOnly);
    const double top = std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
    const double gap = std::max(0.0, 1.0 - top * top);
    (*redundant)[k] = gap >= kLeverageGap && std::sqrt(gap) * s[rank - 1] > tolerance * smax;
  }
}

// Explicit zeros, for an n x n matrix like A^T A, at every two columns of
// `a` that the rows of one relation reach.
Eigen::SparseMatrix<double> RelationCouplings(const Eigen::SparseMatrix<double>& a,
                                              const std::vector<std::pair<int, int>>& rows) {
  std::vector<int> relation_of_row(static_cast<std::size_t>(a.rows()), -1);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (int r = rows[k].first; r < rows[k].second; ++r) {
      relation_of_row[static_cast<std::size_t>(r)] = static_cast<int>(k);
    }
  }
  std::vector<Eigen::Triplet<double>> reaches;
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      const int k = relation_of_row[static_cast<std::size_t>(it.row())];
      if (k >= 0) reaches.emplace_back(k, static_cast<int>(c), 1.0);
    }
  }
  Eigen::SparseMatrix<double> incidence(static_cast<Eigen::Index>(rows.size()), a.cols());
  incidence.setFromTriplets(reaches.begin(), reaches.end());
  Eigen::SparseMatrix<double> couplings = Eigen::SparseMatrix<double>(incidence.transpose()) * incidence;
  couplings.coeffs().setZero();
  return couplings;
}

// B^T H^-1 B for B = `block_t`, from the selected inverse Z of P H P^T (P
// moves index c to `permuted[c]`): B_C^T Z(P C, P C) B_C over the columns C
// where B has entries. `*rounding` receives a bound on the error of that
// form's eigenvalues, from |B_C|^T |Z| |B_C|: Z's entries can be far larger
// than the result and cancel in the sum. Nothing when an entry of Z is
// missing from `inverse`.
std::optional<Eigen::MatrixXd> SelectedLeverage(const SparseInverse& inverse, const Eigen::VectorXi& permuted,
                                                const Eigen::SparseMatrix<double>& block_t, double* rounding) {
  std::vector<Eigen::Index> columns;
  for (Eigen::Index r = 0; r < block_t.cols(); ++r) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(block_t, r); it; ++it) columns.push_back(it.index());
  }
  std::sort(columns.begin(), columns.end());
  columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  const auto size = static_cast<Eigen::Index>(columns.size());
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(size, block_t.cols());
  for (Eigen::Index r = 0; r < block_t.cols(); ++r) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(block_t, r); it; ++it) {
      b(std::lower_bound(columns.begin(), columns.end(), it.index()) - columns.begin(), r) = it.value();
    }
  }
  Eigen::MatrixXd z(size, size);
  for (Eigen::Index i = 0; i < size; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      const std::optional<double> entry = inverse.Entry(permuted[columns[i]], permuted[columns[j]]);
      if (!entry) return std::nullopt;
      z(i, j) = z(j, i) = *entry;
    }
  }
  // The largest row sum of the (symmetric) absolute form bounds its 2-norm.
  // The factor covers the products and sums of the form and the rounding of
  // the recurrence that made Z, both growing with the magnitude of Z.
  const Eigen::MatrixXd magnitude = b.cwiseAbs().transpose() * z.cwiseAbs() * b.cwiseAbs();
  *rounding = 64.0 * static_cast<double>(size + 1) * std::numeric_limits<double>::epsilon() *
              magnitude.rowwise().sum().maxCoeff();
  return b.transpose() * z * b;
}

using SparseLdlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

// Redundancy for the sparse path, by the identity of the dense one: the rows
// S of A can go without losing rank iff the largest eigenvalue of
// A_S H^+ A_S^T (the squared largest singular value of the rows S of U_r) is
// below 1, and the test calls a relation redundant below 1 - kLeverageGap.
//
// The null directions N (n x d) are first taken out by dropping the d
// columns J where N is best conditioned (pivoted QR of N^T). That keeps the
// rank of A, and of A without any rows: N lies in the null space of both, so
// with N_J invertible the columns J are combinations of the others. A' = A
// without J then has full column rank, H' = A'^T A' is nonsingular, and the
// leverage is A'_S H'^-1 A'_S^T exactly, with no shift to bias it.
//
// Its entries come from the selected inverse Z of H' (one pass over L): a
// relation's rows reach only the columns C of its two bodies, so the form is
// B_C^T Z(C, C) B_C. Explicit zeros at every two columns of one relation put
// all of Z(C, C) in the pattern of L (the Jacobian stores no exact zeros, so
// two such columns need not share a row; an axis-aligned hinge has many).
// Where the rounding bound of that form leaves the decision open, a
// triangular solve decides: W = L^-1 P B, the form W^T D^-1 W is a sum of
// squares with no cancellation. (A solve for every relation walks the
// elimination tree from the relation's columns to the root each time:
// quadratic in a long chain.) Nothing is called redundant, and the test
// reports false, if H' is not positive definite in floating point.
//
// TestRelations makes the test given the factorisation of H' for A' =
// `reduced`, with the couplings of `RelationCouplings`.
bool TestRelations(const SparseLdlt& ldlt, const Eigen::SparseMatrix<double>& reduced,
                   const std::vector<std::pair<int, int>>& rows, std::vector<bool>* redundant) {
  redundant->assign(rows.size(), false);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0.0).all()) return false;
  const std::optional<SparseInverse> inverse = SelectedInverse(ldlt.matrixL().nestedExpression(), ldlt.vectorD());
  const Eigen::VectorXi& permuted = ldlt.permutationP().indices();
  const Eigen::VectorXd inv_d = ldlt.vectorD().cwiseInverse();
  const Eigen::SparseMatrix<double, Eigen::RowMajor> by_rows = reduced;
  auto largest = [](const Eigen::MatrixXd& m) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  };
  constexpr double kThreshold = 1.0 - kLeverageGap;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto [begin, end] = rows[k];
    if (end <= begin) {
      (*redundant)[k] = true;
      continue;
    }
    const Eigen::SparseMatrix<double> block_t = by_rows.middleRows(begin, end - begin).transpose();
    std::optional<double> leverage;
    double rounding = 0.0;
    if (inverse) {
      if (const auto form = SelectedLeverage(*inverse, permuted, block_t, &rounding)) {
        const double estimate = largest(*form);
        if (std::abs(estimate - kThreshold) > rounding) leverage = estimate;
      }
    }
    if (!leverage) {
      Eigen::MatrixXd w = ldlt.permutationP() * Eigen::MatrixXd(block_t);
      ldlt.matrixL().solveInPlace(w);
      leverage = largest(w.transpose() * inv_d.asDiagonal() * w);
    }
    (*redundant)[k] = *leverage <= kThreshold;
  }
  return true;
}

// `SparseRedundancy` where A has null directions N: drops their columns J
// and tests the relations on the rest.
bool SparseRedundancy(const Eigen::SparseMatrix<double>& a, const std::vector<std::pair<int, int>>& rows,
                      const Eigen::MatrixXd& null_basis, std::vector<bool>* redundant) {
  const Eigen::Index n = a.cols();
  std::vector<bool> dropped(static_cast<std::size_t>(n), false);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(null_basis.transpose());
  for (Eigen::Index i = 0; i < null_basis.cols(); ++i) {
    dropped[static_cast<std::size_t>(qr.colsPermutation().indices()[i])] = true;
  }
  std::vector<Eigen::Triplet<double>> kept;
  for (Eigen::Index c = 0; c < n; ++c) {
    if (!dropped[static_cast<std::size_t>(c)]) kept.emplace_back(c, static_cast<int>(kept.size()), 1.0);
  }
  Eigen::SparseMatrix<double> select(n, static_cast<Eigen::Index>(kept.size()));
  select.setFromTriplets(kept.begin(), kept.end());
  const Eigen::SparseMatrix<double> reduced = a * select;
  const SparseLdlt ldlt(Eigen::SparseMatrix<double>(reduced.transpose()) * reduced + RelationCouplings(reduced, rows));
  return TestRelations(ldlt, reduced, rows, redundant);
}

// Null space of the column-scaled Jacobian `a` for large components, without
// a dense factorisation. H = A^T A; its eigenvalues below tau = (tol sigma_max)^2
// are counted by Sylvester's law of inertia on LDL^T(H - tau I), and a basis
// of their eigenvectors comes from subspace inverse iteration with H + tau I.
// Redundancy, if wanted, by `SparseRedundancy`; `*tested` says whether it
// was decided. Returns false, for the dense path to take over, if a
// factorisation breaks down.
bool SparseNullSpace(const Eigen::SparseMatrix<double>& a, const std::vector<std::pair<int, int>>& rows,
                     double tolerance, std::uint64_t seed, bool want_redundancy, Eigen::MatrixXd* null_basis,
                     std::vector<bool>* redundant, bool* tested) {
  const Eigen::Index n = a.cols();
  const Eigen::SparseMatrix<double> h = Eigen::SparseMatrix<double>(a.transpose()) * a;
  // Largest eigenvalue by power iteration (a few steps suffice for a threshold).
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = normal(rng);
  x.normalize();
  double lambda_max = 0.0;
  for (int it = 0; it < 50; ++it) {
    Eigen::VectorXd y = h * x;
    const double norm = y.norm();
    if (norm == 0.0) break;
    lambda_max = norm;
    x = y / norm;
  }
  redundant->assign(rows.size(), false);
  if (lambda_max == 0.0) {
    *null_basis = Eigen::MatrixXd::Identity(n, n);
    redundant->assign(rows.size(), true);
    *tested = want_redundancy;
    return true;
  }
  const double tau = tolerance * tolerance * lambda_max;
  Eigen::SparseMatrix<double> identity(n, n);
  identity.setIdentity();
  // Every factorisation below has the pattern of H, with the couplings the
  // redundancy test needs and the whole diagonal: one symbolic analysis.
  Eigen::SparseMatrix<double> pattern = h + 0.0 * identity;
  if (want_redundancy) pattern += RelationCouplings(a, rows);
  SparseLdlt ldlt;
  ldlt.analyzePattern(pattern);
  ldlt.factorize(pattern - tau * identity);
  // Without pivoting the indefinite factorisation can break down on an exact
  // zero pivot; the caller then falls back to the dense SVD.
  if (ldlt.info() != Eigen::Success || !ldlt.vectorD().allFinite()) return false;
  Eigen::Index nullity = 0;
  for (Eigen::Index i = 0; i < n; ++i) nullity += ldlt.vectorD()[i] < 0.0 ? 1 : 0;
  Eigen::MatrixXd basis(n, nullity);
  if (nullity > 0) {
    ldlt.factorize(pattern + tau * identity);
    if (ldlt.info() != Eigen::Success) return false;
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < nullity; ++j) basis(i, j) = normal(rng);
    }
    // Each step scales an eigenvector of eigenvalue lambda > tau by at most
    // tau / (lambda + tau) <= 1/2 against the null ones, so, with every
    // column kept at unit norm, the Rayleigh trace ||A B||_F^2 = sum over
    // columns of sum lambda c^2 (which bounds tau times the squared weight
    // of each column outside the null space) falls to a quarter or less per
    // step, until it reaches the rounding of A B. Where a step takes less
    // than that off, the basis has converged as far as floating point lets
    // it, and the steps stop (at most kSubspaceSteps). The null directions
    // keep their weights (a factor tau / (lambda + tau) near 1), so the
    // columns stay independent without orthonormalising every step: one QR
    // at the end, the costly part (O(n nullity^2)) of a step.
    constexpr int kSubspaceSteps = 8;
    double trace = HUGE_VAL;
    for (int it = 0; it < kSubspaceSteps; ++it) {
      basis = ldlt.solve(basis);
      basis.colwise().normalize();
      const double next = (a * basis).squaredNorm();
      if (!(next < 0.25 * trace)) break;
      trace = next;
    }
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
    basis = qr.householderQ() * Eigen::MatrixXd::Identity(n, nullity);
  }
  *null_basis = basis;
  *tested = want_redundancy;
  if (!want_redundancy) return true;
  // Rows as many as the rank: every row is independent of the others, so no
  // relation can go without losing rank and none is redundant (the usual
  // case of a well-posed assembly, and the costly one to test row by row).
  if (a.rows() == n - nullity) return true;
  if (nullity > 0) {
    *tested = SparseRedundancy(a, rows, basis, redundant);
  } else {
    ldlt.factorize(pattern);  // H itself is positive definite: A' = A
    *tested = TestRelations(ldlt, a, rows, redundant);
  }
  return true;
}

// The diagnosis of a component whose relations join its bodies as a tree
// (each relation between two of its moving bodies, or one and the fixed
// world, and no cycle among them), read joint by joint: the columns of a
// child body c are written as its parent's motion carried rigidly, plus c's
// motion relative to its parent, d_c. A relation depends on the relative
// pose of its two bodies alone, so the rows of c's joint then see d_c alone,
// through the block of the Jacobian at c's columns: the Jacobian becomes block
// diagonal (a unit block triangular change of columns, which keeps the rank
// and the leverage of every row), and each joint is a six-column dense
// problem. The nullity is the sum of the joints' nullities (six for a root
// that no fixed body holds); a relation is redundant exactly when it is
// within its joint (DenseNullSpace on the block); and the motions a body can
// make are its own joint's free motions plus its parent's, carried rigidly:
// [w_p; v_p] carried to c is [w_p; v_p + w_p x (t_c - t_p) / L]. Nothing
// when the relations are not a tree. The rank of each joint is judged
// against that joint's largest singular value.
std::optional<Diagnosis> TreeDiagnosis(const CompiledProblem& compiled, const PoseState& state,
                                       const Eigen::SparseMatrix<double>& a,
                                       const std::vector<std::pair<int, int>>& rows, const Eigen::VectorXd& norms,
                                       double length, const SolverOptions& options) {
  const Problem& problem = compiled.problem();
  const auto& moving = compiled.moving_bodies();
  const std::size_t nb = problem.bodies().size();
  const int world = static_cast<int>(nb);  // every fixed body, one rigid side
  std::vector<int> position(nb + 1, -1);   // in `moving`
  for (std::size_t i = 0; i < moving.size(); ++i) position[static_cast<std::size_t>(moving[i])] = static_cast<int>(i);
  auto side = [&](int body) { return problem.bodies()[static_cast<std::size_t>(body)].fixed ? world : body; };
  // Each relation's two sides, and the joints (distinct pairs of sides).
  const std::vector<int>& relations = compiled.relations();
  std::vector<std::pair<int, int>> sides_of(relations.size());
  std::vector<std::vector<std::pair<int, int>>> adjacent(nb + 1);  // (other side, relation position)
  bool uses_world = false;
  for (std::size_t k = 0; k < relations.size(); ++k) {
    std::vector<int> sides;
    for (const Entity& e : problem.relations()[static_cast<std::size_t>(relations[k])].arguments) {
      const int s = side(e.body);
      if (std::find(sides.begin(), sides.end(), s) == sides.end()) sides.push_back(s);
    }
    if (sides.size() != 2) return std::nullopt;  // within one side, or over three
    sides_of[k] = {sides[0], sides[1]};
    uses_world = uses_world || sides[0] == world || sides[1] == world;
    adjacent[static_cast<std::size_t>(sides[0])].emplace_back(sides[1], static_cast<int>(k));
    adjacent[static_cast<std::size_t>(sides[1])].emplace_back(sides[0], static_cast<int>(k));
  }
  // Breadth first from the world (or the first body): a tree reaches every
  // body once, by one joint (relations to one parent may be several).
  const int root = uses_world ? world : moving.front();
  std::vector<int> parent(nb + 1, -2), order = {root};
  parent[static_cast<std::size_t>(root)] = -1;
  std::vector<std::vector<int>> joint(nb + 1);  // per child: its joint's relation positions
  for (std::size_t head = 0; head < order.size(); ++head) {
    const int b = order[head];
    for (const auto& [o, k] : adjacent[static_cast<std::size_t>(b)]) {
      if (o == parent[static_cast<std::size_t>(b)]) continue;  // the joint to the parent, seen from the child
      if (parent[static_cast<std::size_t>(o)] != -2) {
        if (parent[static_cast<std::size_t>(o)] != b) return std::nullopt;  // reached twice: a cycle
      } else {
        parent[static_cast<std::size_t>(o)] = b;
        order.push_back(o);
      }
      joint[static_cast<std::size_t>(o)].push_back(k);
    }
  }
  if (order.size() != moving.size() + (uses_world ? 1 : 0)) return std::nullopt;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> by_rows = a;
  Diagnosis out;
  out.dof.assign(moving.size(), 0);
  out.free_motions.assign(moving.size(), {});
  out.complete = options.sparse_redundancy;
  std::vector<Eigen::MatrixXd> image(moving.size());  // per body: its motions, tangent coordinates
  for (int body : order) {
    if (body == world) continue;
    const int i = position[static_cast<std::size_t>(body)];
    const Eigen::Index c0 = static_cast<Eigen::Index>(i) * kTangentSize;
    // The joint's rows at this body's columns.
    std::vector<int>& ks = joint[static_cast<std::size_t>(body)];
    std::sort(ks.begin(), ks.end());
    Eigen::Index count = 0;
    for (int k : ks) count += rows[static_cast<std::size_t>(k)].second - rows[static_cast<std::size_t>(k)].first;
    Eigen::MatrixXd block = Eigen::MatrixXd::Zero(count, kTangentSize);
    std::vector<std::pair<int, int>> local;
    Eigen::Index at = 0;
    for (int k : ks) {
      const auto [begin, end] = rows[static_cast<std::size_t>(k)];
      local.emplace_back(static_cast<int>(at), static_cast<int>(at + end - begin));
      for (int r = begin; r < end; ++r, ++at) {
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(by_rows, r); it; ++it) {
          if (it.col() >= c0 && it.col() < c0 + kTangentSize) block(at, it.col() - c0) = it.value();
        }
      }
    }
    Eigen::MatrixXd null_scaled;
    std::vector<bool> redundant;
    if (count > 0) {
      DenseNullSpace(block, local, options.rank_tolerance, &null_scaled, &redundant);
    } else {
      null_scaled = Eigen::MatrixXd::Identity(kTangentSize, kTangentSize);  // a root no fixed body holds
    }
    if (options.sparse_redundancy) {
      for (std::size_t j = 0; j < ks.size(); ++j) {
        if (redundant[j]) out.rank_redundant.push_back(relations[static_cast<std::size_t>(ks[j])]);
      }
    }
    out.nullity += static_cast<int>(null_scaled.cols());
    const Eigen::VectorXd inv_norms = norms.segment(c0, kTangentSize).cwiseInverse();
    Eigen::MatrixXd own = inv_norms.asDiagonal() * null_scaled;
    // The parent's motions carried to this body, then its own.
    const int p = parent[static_cast<std::size_t>(body)];
    Eigen::MatrixXd motions = own;
    if (p != world && p >= 0) {
      const Eigen::MatrixXd& up = image[static_cast<std::size_t>(position[static_cast<std::size_t>(p)])];
      const PoseParameters& xc = state[static_cast<std::size_t>(body)];
      const PoseParameters& xp = state[static_cast<std::size_t>(p)];
      const Eigen::Vector3d d = Eigen::Vector3d(xc[4] - xp[4], xc[5] - xp[5], xc[6] - xp[6]) / length;
      Eigen::MatrixXd carried = up;
      for (Eigen::Index j = 0; j < up.cols(); ++j) {
        carried.col(j).tail<3>() += Eigen::Vector3d(up.col(j).head<3>()).cross(d);
      }
      motions.resize(kTangentSize, own.cols() + carried.cols());
      motions << carried, own;
    }
    // An orthonormal basis of them in the scaled coordinates, as the other
    // paths name them (the left singular vectors of the body's block).
    int dof = 0;
    Eigen::MatrixXd basis(kTangentSize, 0);
    if (motions.cols() > 0) {
      const Eigen::MatrixXd scaled = norms.segment(c0, kTangentSize).asDiagonal() * motions;
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinU);
      const double top = svd.singularValues().size() > 0 ? svd.singularValues()[0] : 0.0;
      for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) {
        if (svd.singularValues()[k] > kMotionThreshold * top && svd.singularValues()[k] > 0.0) ++dof;
      }
      basis = inv_norms.asDiagonal() * svd.matrixU().leftCols(dof);
    }
    image[static_cast<std::size_t>(i)] = basis;
    out.dof[static_cast<std::size_t>(i)] = dof;
    const kinematics::Pose pose = FromParameters(state[static_cast<std::size_t>(body)].data());
    out.free_motions[static_cast<std::size_t>(i)] = NameMotions(basis, pose.translation(), length);
  }
  std::sort(out.rank_redundant.begin(), out.rank_redundant.end());
  return out;
}

}  // namespace

std::optional<double> SparseInverse::Entry(Eigen::Index i, Eigen::Index j) const {
  if (i == j) return diagonal[i];
  const Eigen::Index column = std::min(i, j);
  const Eigen::Index row = std::max(i, j);
  const int* first = lower.innerIndexPtr() + lower.outerIndexPtr()[column];
  const int* last = lower.innerIndexPtr() + lower.outerIndexPtr()[column + 1];
  const int* found = std::lower_bound(first, last, row);
  if (found == last || *found != row) return std::nullopt;
  return lower.valuePtr()[found - lower.innerIndexPtr()];
}

// Takahashi's recurrence. L^T Z = D^-1 L^-1, whose right side is lower
// triangular with diagonal 1 / D, so on and above the diagonal Z = D^-1 +
// (I - L^T) Z: row j of Z there (column j, by symmetry) needs only L(:, j)
// and the rows of Z below j. At the rows J of L(:, j) and on the diagonal:
//   Z(i, j) = -sum_{k in J} Z(i, k) L(k, j)  (i in J),
//   Z(j, j) = 1 / D(j) - sum_{k in J} L(k, j) Z(k, j),
// where Z(i, k), i != k, lies in column min(i, k) of the pattern. Going from
// the last column to the first, each column of L is overwritten by the same
// column of Z once it is done.
std::optional<SparseInverse> SelectedInverse(const Eigen::SparseMatrix<double>& l, const Eigen::VectorXd& d) {
  SparseInverse z;
  z.lower = l;
  z.lower.makeCompressed();
  z.diagonal.resize(d.size());
  const int* outer = z.lower.outerIndexPtr();
  const int* inner = z.lower.innerIndexPtr();
  double* values = z.lower.valuePtr();
  std::vector<double> column;  // Z(J, j) while L(J, j) is still needed
  for (Eigen::Index j = d.size() - 1; j >= 0; --j) {
    const int begin = outer[j];
    const int count = outer[j + 1] - begin;
    const int* rows_j = inner + begin;
    const double* l_j = values + begin;
    column.assign(static_cast<std::size_t>(count), 0.0);
    // Each pair p < q of J once: Z(J[q], J[p]) is in column J[p], which in
    // a closed pattern holds the rest of J, ascending like J, so one merge
    // along it finds them all.
    for (int p = 0; p < count; ++p) {
      const int k = rows_j[p];
      column[p] -= z.diagonal[k] * l_j[p];
      int at = outer[k];
      for (int q = p + 1; q < count; ++q) {
        while (at < outer[k + 1] && inner[at] < rows_j[q]) ++at;
        if (at == outer[k + 1] || inner[at] != rows_j[q]) return std::nullopt;
        column[q] -= values[at] * l_j[p];
        column[p] -= values[at] * l_j[q];
      }
    }
    double diagonal = 1.0 / d[j];
    for (int p = 0; p < count; ++p) diagonal -= l_j[p] * column[p];
    z.diagonal[j] = diagonal;
    std::copy(column.begin(), column.end(), values + begin);
  }
  return z;
}

std::vector<FreeMotion> AllMotions(const kinematics::Pose& world_T_body) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Identity(6, 6);
  return NameMotions(w, world_T_body.translation(), 1.0);
}

Diagnosis Diagnose(const CompiledProblem& compiled, const PoseState& state, double length,
                   const SolverOptions& options) {
  Diagnosis out;
  std::vector<std::pair<int, int>> rows;
  const Eigen::SparseMatrix<double> jac = compiled.Jacobian(&rows, options.residual_tolerance);
  const Eigen::Index n = jac.cols();
  // Column scaling: x_scaled = C x, so the null space of A = J C^-1 maps back
  // by C^-1. A column that is rounding noise (a motion no relation sees, up
  // to 1e-17) must not be blown up to unit norm: it is zeroed instead.
  Eigen::VectorXd col_norms(n);
  for (Eigen::Index c = 0; c < n; ++c) col_norms[c] = jac.col(c).norm();
  const double largest = n > 0 ? col_norms.maxCoeff() : 0.0;
  Eigen::VectorXd scale(n);  // applied to the columns of J
  Eigen::VectorXd norms(n);  // C: scaled coordinates back to tangent coordinates divide by it
  for (Eigen::Index c = 0; c < n; ++c) {
    const bool negligible = !(col_norms[c] > kNegligibleColumn * largest);
    scale[c] = negligible ? 0.0 : 1.0 / col_norms[c];
    norms[c] = negligible ? 1.0 : col_norms[c];
  }
  const Eigen::SparseMatrix<double> a = jac * scale.asDiagonal();
  if (n > options.max_dense_columns && !compiled.moving_bodies().empty()) {
    if (std::optional<Diagnosis> tree = TreeDiagnosis(compiled, state, a, rows, norms, length, options)) return *tree;
  }
  Eigen::MatrixXd null_basis;
  std::vector<bool> redundant;
  bool tested = false;
  const bool sparse = n > options.max_dense_columns &&
                      SparseNullSpace(a, rows, options.rank_tolerance, options.seed, options.sparse_redundancy,
                                      &null_basis, &redundant, &tested);
  if (sparse) {
    out.complete = tested;
  } else {
    DenseNullSpace(Eigen::MatrixXd(a), rows, options.rank_tolerance, &null_basis, &redundant);
  }
  for (std::size_t k = 0; k < redundant.size(); ++k) {
    if (redundant[k]) out.rank_redundant.push_back(compiled.relations()[k]);
  }
  out.nullity = static_cast<int>(null_basis.cols());
  const auto& moving = compiled.moving_bodies();
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(i) * kTangentSize;
    const Eigen::MatrixXd block = null_basis.middleRows(c0, kTangentSize);
    std::vector<FreeMotion> motions;
    int dof = 0;
    if (block.cols() > 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(block, Eigen::ComputeThinU);
      for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) {
        if (svd.singularValues()[k] > kMotionThreshold) ++dof;
      }
      const Eigen::MatrixXd w = norms.segment(c0, kTangentSize).cwiseInverse().asDiagonal() *
                                svd.matrixU().leftCols(dof);
      const kinematics::Pose pose = FromParameters(state[static_cast<std::size_t>(moving[i])].data());
      motions = NameMotions(w, pose.translation(), length);
    }
    out.dof.push_back(dof);
    out.free_motions.push_back(std::move(motions));
  }
  return out;
}

}  // namespace tenon::solver::internal
