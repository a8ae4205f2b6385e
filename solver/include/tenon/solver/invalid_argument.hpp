#pragma once
// The one exception type of the solver library: bad input to its API.

#include "tenon/core/error.hpp"

namespace tenon::solver {

/// Raised when a body, a relation or the solver options passed to this library
/// are malformed: the project's tenon::InvalidArgument. The message names the
/// relation (by its label) or the option, says what was expected and what was
/// found. No other exception type (in particular none from Ceres or Eigen)
/// leaves this library's functions.
using InvalidArgument = tenon::InvalidArgument;

}  // namespace tenon::solver
