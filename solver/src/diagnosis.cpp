#include "diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
// 1 - kLeverageGap of its constraint (its rows' leverage stays below that).
constexpr double kLeverageGap = 1e-6;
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

// B^T (H + tau I)^-1 B for B = `block_t`, from the selected inverse Z of
// P (H + tau I) P^T (P moves index c to `permuted[c]`): B_C^T Z(P C, P C) B_C
// over the columns C where B has entries. Nothing when an entry of Z is
// missing from `inverse`.
std::optional<Eigen::MatrixXd> SelectedLeverage(const SparseInverse& inverse, const Eigen::VectorXi& permuted,
                                                const Eigen::SparseMatrix<double>& block_t) {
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
  return b.transpose() * z * b;
}

// Null space of the column-scaled Jacobian `a` for large components, without
// a dense factorisation. H = A^T A; its eigenvalues below tau = (tol sigma_max)^2
// are counted by Sylvester's law of inertia on LDL^T(H - tau I), and a basis
// of their eigenvectors comes from subspace inverse iteration with H + tau I.
//
// Redundancy uses the same identity as the dense path: the rows S of A can go
// without losing rank iff the largest eigenvalue of A_S H^+ A_S^T (the squared
// largest singular value of the rows S of U_r) is below 1. H^+ is applied as
// (H + tau I)^-1 with the null space projected out; the shift biases that
// eigenvalue down by about tau / lambda, so the sparse test calls a relation
// redundant only when the eigenvalue is below 1 - kLeverageGap.

bool SparseNullSpace(const Eigen::SparseMatrix<double>& a, const std::vector<std::pair<int, int>>& rows,
                     double tolerance, std::uint64_t seed, bool want_redundancy, Eigen::MatrixXd* null_basis,
                     std::vector<bool>* redundant) {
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
    return true;
  }
  const double tau = tolerance * tolerance * lambda_max;
  Eigen::SparseMatrix<double> identity(n, n);
  identity.setIdentity();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> shifted_down(h - tau * identity);
  // Without pivoting the indefinite factorisation can break down on an exact
  // zero pivot; the caller then falls back to the dense SVD.
  if (shifted_down.info() != Eigen::Success || !shifted_down.vectorD().allFinite()) return false;
  Eigen::Index nullity = 0;
  for (Eigen::Index i = 0; i < n; ++i) nullity += shifted_down.vectorD()[i] < 0.0 ? 1 : 0;
  // Rows as many as the rank: every row is independent of the others, so no
  // relation can go without losing rank and none is redundant (the usual
  // case of a well-posed assembly, and the costly one to test row by row).
  const bool test_relations = want_redundancy && a.rows() != n - nullity;
  // The test of each relation reads the selected inverse at every two
  // columns its rows reach (below). The Jacobian stores no exact zeros, so
  // two such columns need not share a row (an axis-aligned hinge has many);
  // explicit zeros there put every such pair in the pattern of L.
  Eigen::SparseMatrix<double> shifted = h + tau * identity;
  if (test_relations) shifted += RelationCouplings(a, rows);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> shifted_up(shifted);
  if (shifted_up.info() != Eigen::Success) return false;
  Eigen::MatrixXd basis(n, nullity);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < nullity; ++j) basis(i, j) = normal(rng);
  }
  if (nullity > 0) {
    for (int it = 0; it < 8; ++it) {
      basis = shifted_up.solve(basis);
      Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
      basis = qr.householderQ() * Eigen::MatrixXd::Identity(n, nullity);
    }
  }
  *null_basis = basis;
  if (!test_relations) return true;
  // With P (H + tau I) P^T = L D L^T and B = A_S^T, which has entries only in
  // the columns C of the bodies the relation joins: B^T (H + tau I)^-1 B =
  // B_C^T Z(P C, P C) B_C with Z = (L D L^T)^-1. The couplings added above
  // put these entries of Z in the pattern of L, so its selected inverse,
  // computed once, has them all. (A triangular solve per relation walks the
  // elimination tree from the relation's columns to the root each time:
  // quadratic in a long chain.) Should an entry still be missing (that rests
  // on Eigen keeping every symbolic entry of L), the relation falls back to
  // that solve, B^T (H + tau I)^-1 B = W^T D^-1 W with W = L^-1 P B. The null
  // directions (eigenvalue ~0, so weighted 1/tau in the inverse) are taken
  // out as (N^T B)^T (N^T B) / tau; B lies in range(A^T), so N^T B is
  // rounding noise and this only removes its amplification.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> by_rows = a;
  const std::optional<SparseInverse> inverse =
      SelectedInverse(shifted_up.matrixL().nestedExpression(), shifted_up.vectorD());
  const Eigen::VectorXi& permuted = shifted_up.permutationP().indices();
  const Eigen::VectorXd inv_d = shifted_up.vectorD().cwiseInverse();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto [begin, end] = rows[k];
    if (end <= begin) {
      (*redundant)[k] = true;
      continue;
    }
    const Eigen::SparseMatrix<double> block_t = by_rows.middleRows(begin, end - begin).transpose();
    std::optional<Eigen::MatrixXd> selected;
    if (inverse) selected = SelectedLeverage(*inverse, permuted, block_t);
    Eigen::MatrixXd leverage;
    if (selected) {
      leverage = *std::move(selected);
    } else {
      Eigen::MatrixXd w = shifted_up.permutationP() * Eigen::MatrixXd(block_t);
      shifted_up.matrixL().solveInPlace(w);
      leverage = w.transpose() * inv_d.asDiagonal() * w;
    }
    Eigen::MatrixXd nb;
    if (nullity > 0) {
      nb = basis.transpose() * block_t;
      leverage -= nb.transpose() * nb / tau;
    }
    auto largest = [](const Eigen::MatrixXd& m) {
      return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
    };
    if (largest(leverage) > 1.0 - kLeverageGap) continue;  // needed: the shift only lowers the estimate
    // The shift biases each eigen-direction of H by a factor lambda / (lambda
    // + tau): for a long chain, whose small eigenvalues come near tau, enough
    // to pass a needed relation for a redundant one. Two Neumann terms,
    // H^+ ~ R + tau R^2 + tau^2 R^3 with R = (H + tau I)^-1, leave a bias of
    // (tau / (lambda + tau))^3; they cost two more solves, spent only on the
    // relations the first estimate calls redundant. Their first term is taken
    // again from the solve, as B^T y1: the selected inverse's quadratic form
    // cancels entries of Z as large as 1/tau, and on a 1000-body chain was off
    // by up to 4e-8 (the solve by 5e-9) against the gap of 1e-6, so the
    // decision near the threshold is left to the more accurate one.
    const Eigen::MatrixXd y1 = shifted_up.solve(Eigen::MatrixXd(block_t));
    const Eigen::MatrixXd y2 = shifted_up.solve(y1);
    const Eigen::MatrixXd first = block_t.transpose() * y1;
    leverage = 0.5 * (first + first.transpose()) + tau * (y1.transpose() * y1) + tau * tau * (y1.transpose() * y2);
    if (nullity > 0) leverage -= 3.0 * nb.transpose() * nb / tau;  // the null directions, once in each term
    (*redundant)[k] = largest(leverage) <= 1.0 - kLeverageGap;
  }
  return true;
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
  Eigen::MatrixXd null_basis;
  std::vector<bool> redundant;
  const bool sparse = n > options.max_dense_columns &&
                      SparseNullSpace(a, rows, options.rank_tolerance, options.seed, options.sparse_redundancy,
                                      &null_basis, &redundant);
  if (sparse) {
    out.complete = options.sparse_redundancy;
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
