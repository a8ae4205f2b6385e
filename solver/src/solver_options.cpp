#include "tenon/solver/solver_options.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "tenon/solver/invalid_argument.hpp"

namespace tenon::solver {
namespace {

template <typename T>
[[noreturn]] void Fail(const char* option, const char* expected, T found) {
  std::ostringstream message;
  message << "solver option '" << option << "': expected " << expected << ", found " << found;
  throw InvalidArgument(message.str());
}

bool InOpenUnitInterval(double x) { return std::isfinite(x) && x > 0.0 && x < 1.0; }

}  // namespace

void SolverOptions::Validate() const {
  if (max_iterations <= 0) Fail("max_iterations", "an integer > 0", max_iterations);
  if (num_starts < 1) Fail("num_starts", "an integer >= 1", num_starts);
  if (!InOpenUnitInterval(residual_tolerance)) Fail("residual_tolerance", "a number in (0, 1)", residual_tolerance);
  if (!InOpenUnitInterval(rank_tolerance)) Fail("rank_tolerance", "a number in (0, 1)", rank_tolerance);
  if (branch_width < 0) Fail("branch_width", "an integer >= 0", branch_width);
  if (alternative < 0) Fail("alternative", "an integer >= 0", alternative);
  if (max_dense_columns <= 0) Fail("max_dense_columns", "an integer > 0", max_dense_columns);
}

}  // namespace tenon::solver
