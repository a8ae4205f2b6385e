// The selected inverse of the sparse rank test against a dense inverse, on
// random sparse symmetric positive definite matrices of several patterns.

#include <cmath>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "../../solver/src/diagnosis.hpp"

namespace tenon::solver::internal {
namespace {

// A symmetric matrix with random off-diagonal entries at `couplings` (i > j)
// and a diagonal that dominates each row, so it is positive definite with a
// condition number of a few tens.
Eigen::SparseMatrix<double> RandomSpd(int n, const std::vector<std::pair<int, int>>& couplings, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd row_sums = Eigen::VectorXd::Zero(n);
  for (const auto& [i, j] : couplings) {
    const double v = u(rng);
    entries.emplace_back(i, j, v);
    entries.emplace_back(j, i, v);
    row_sums[i] += std::abs(v);
    row_sums[j] += std::abs(v);
  }
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, row_sums[i] + 0.5 + std::abs(u(rng)));
  Eigen::SparseMatrix<double> h(n, n);
  h.setFromTriplets(entries.begin(), entries.end());
  return h;
}

// Factors `h` as Eigen's SimplicialLDLT does for the rank test, takes the
// selected inverse of the factor and checks every entry it holds, and every
// entry of Z = P H^-1 P^T at a stored entry of H (the ones the rank test
// looks up, at the permuted indices `permutationP().indices()` gives),
// against the dense inverse of H.
void ExpectSelectedInverseMatchesDense(const Eigen::SparseMatrix<double>& h, const std::string& name) {
  const Eigen::Index n = h.rows();
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(h);
  ASSERT_EQ(ldlt.info(), Eigen::Success) << name;
  const Eigen::SparseMatrix<double>& l = ldlt.matrixL().nestedExpression();
  const std::optional<SparseInverse> z = SelectedInverse(l, ldlt.vectorD());
  ASSERT_TRUE(z.has_value()) << name;
  const Eigen::MatrixXd h_inv = Eigen::MatrixXd(h).llt().solve(Eigen::MatrixXd::Identity(n, n));
  const Eigen::VectorXi& permuted = ldlt.permutationP().indices();
  std::vector<Eigen::Index> original(static_cast<std::size_t>(n));
  for (Eigen::Index c = 0; c < n; ++c) original[static_cast<std::size_t>(permuted[c])] = c;
  auto expect_entry = [&](Eigen::Index i, Eigen::Index j) {
    const double exact = h_inv(original[static_cast<std::size_t>(i)], original[static_cast<std::size_t>(j)]);
    const std::optional<double> entry = z->Entry(i, j);
    ASSERT_TRUE(entry.has_value()) << name << ": Z(" << i << ", " << j << ") missing";
    EXPECT_EQ(*entry, *z->Entry(j, i)) << name;
    EXPECT_LE(std::abs(*entry - exact), 1e-10 * std::abs(exact))
        << name << ": Z(" << i << ", " << j << ") = " << *entry << ", dense " << exact;
  };
  int checked = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    expect_entry(j, j);
    ++checked;
    for (Eigen::SparseMatrix<double>::InnerIterator it(l, j); it; ++it) {
      expect_entry(it.index(), j);
      ++checked;
    }
  }
  EXPECT_EQ(checked, n + l.nonZeros()) << name;
  for (Eigen::Index c = 0; c < n; ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(h, c); it; ++it) {
      const std::optional<double> entry = z->Entry(permuted[it.index()], permuted[c]);
      ASSERT_TRUE(entry.has_value()) << name << ": H(" << it.index() << ", " << c << ") has no entry in Z";
      EXPECT_LE(std::abs(*entry - h_inv(it.index(), c)), 1e-10 * std::abs(h_inv(it.index(), c))) << name;
    }
  }
}

TEST(SelectedInverse, MatchesDenseInverseOnChains) {
  // Bodies of six columns, each coupled densely in itself and to the next
  // one: the Gauss-Newton matrix of a chain of joints.
  std::mt19937_64 rng(7);
  for (int bodies : {1, 2, 10, 60}) {
    std::vector<std::pair<int, int>> couplings;
    for (int b = 0; b < bodies; ++b) {
      for (int i = 6 * b; i < 6 * b + 6; ++i) {
        for (int j = 6 * b; j < i; ++j) couplings.emplace_back(i, j);
        if (b + 1 < bodies) {
          for (int j = 6 * b + 6; j < 6 * b + 12; ++j) couplings.emplace_back(j, i);
        }
      }
    }
    ExpectSelectedInverseMatchesDense(RandomSpd(6 * bodies, couplings, rng), "chain of " + std::to_string(bodies));
  }
}

TEST(SelectedInverse, MatchesDenseInverseOnArrowheadsAndTridiagonals) {
  std::mt19937_64 rng(11);
  for (int n : {2, 5, 40, 150}) {
    for (int hub : {0, n - 1, n / 2}) {
      std::vector<std::pair<int, int>> couplings;
      for (int i = 0; i < n; ++i) {
        if (i != hub) couplings.emplace_back(std::max(i, hub), std::min(i, hub));
      }
      ExpectSelectedInverseMatchesDense(RandomSpd(n, couplings, rng),
                                        "arrowhead " + std::to_string(n) + " hub " + std::to_string(hub));
    }
    std::vector<std::pair<int, int>> couplings;
    for (int i = 1; i < n; ++i) couplings.emplace_back(i, i - 1);
    ExpectSelectedInverseMatchesDense(RandomSpd(n, couplings, rng), "tridiagonal " + std::to_string(n));
  }
}

TEST(SelectedInverse, MatchesDenseInverseOnRandomPatterns) {
  // From a few couplings a row (little fill) to dense.
  std::mt19937_64 rng(13);
  for (int n : {3, 20, 80, 200}) {
    for (double density : {0.01, 0.05, 0.3, 1.0}) {
      std::bernoulli_distribution coupled(density);
      std::vector<std::pair<int, int>> couplings;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < i; ++j) {
          if (coupled(rng)) couplings.emplace_back(i, j);
        }
      }
      ExpectSelectedInverseMatchesDense(RandomSpd(n, couplings, rng),
                                        "random " + std::to_string(n) + " density " + std::to_string(density));
    }
  }
}

TEST(SelectedInverse, DiagonalHasNoOffDiagonalEntries) {
  std::mt19937_64 rng(17);
  const Eigen::SparseMatrix<double> h = RandomSpd(4, {}, rng);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(h);
  const std::optional<SparseInverse> z = SelectedInverse(ldlt.matrixL().nestedExpression(), ldlt.vectorD());
  ASSERT_TRUE(z.has_value());
  const Eigen::VectorXi& permuted = ldlt.permutationP().indices();
  for (Eigen::Index c = 0; c < 4; ++c) EXPECT_NEAR(*z->Entry(permuted[c], permuted[c]), 1.0 / h.coeff(c, c), 1e-15);
  EXPECT_FALSE(z->Entry(0, 1).has_value());
  EXPECT_FALSE(z->Entry(3, 2).has_value());
}

// A strictly lower L whose pattern is not closed (rows 1 and 2 of column 0
// without the entry (2, 1) that eliminating column 0 fills in): nothing.
TEST(SelectedInverse, RefusesAPatternThatIsNotClosed) {
  Eigen::SparseMatrix<double> l(3, 3);
  l.insert(1, 0) = 0.5;
  l.insert(2, 0) = 0.25;
  l.makeCompressed();
  EXPECT_FALSE(SelectedInverse(l, Eigen::Vector3d(1.0, 2.0, 3.0)).has_value());
}

}  // namespace
}  // namespace tenon::solver::internal
