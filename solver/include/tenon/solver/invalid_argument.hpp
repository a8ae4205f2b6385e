#pragma once
// The one exception type of the solver library: bad input to its API.

#include <stdexcept>
#include <string>

namespace tenon::solver {

/// Raised when a body, a relation or the solver options passed to this library
/// are malformed. The message names the relation (by its label) or the option,
/// says what was expected and what was found. No other exception type (in
/// particular none from Ceres or Eigen) leaves this library's functions.
class InvalidArgument : public std::invalid_argument {
 public:
  /// Wraps a finished, human-readable message.
  explicit InvalidArgument(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace tenon::solver
