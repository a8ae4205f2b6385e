#pragma once
// The error raised when a part's mesh file cannot be used.

#include <stdexcept>
#include <string>

#include "tenon/core/error.hpp"

namespace tenon::geometry {

/// A mesh file that is unreadable, too large or not a closed, manifold,
/// outward-oriented triangle mesh. `what()` is "FILE: PROBLEM"; `file()` and
/// `problem()` give the two parts, for glue that reformats them as a
/// `tenon::InvalidInput` diagnostic.
class MeshError : public Error {
 public:
  MeshError(std::string file, std::string problem)
      : Error(file + ": " + problem),
        file_(std::move(file)),
        problem_(std::move(problem)) {}

  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string problem_;
};

}  // namespace tenon::geometry
