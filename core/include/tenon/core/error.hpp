#pragma once
// Errors raised on bad user input. A file with several problems raises one
// InvalidInput that carries all of them.

#include <stdexcept>
#include <string>
#include <vector>

namespace tenon {

/// Where in a file something was written. Line and column are 1-based; 0 means
/// the place has no line (a whole file, or a value built by the program).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// One problem found in the input: where, and what is wrong.
struct Diagnostic {
  SourceLocation location;
  std::string message;

  /// `error: FILE:LINE:COL: message` (line and column left out when unknown).
  std::string Format() const;
};

/// Bad input from a user: a file, a command-line argument or an API call.
/// `what()` is every diagnostic formatted, one per line.
class InvalidInput : public std::runtime_error {
 public:
  explicit InvalidInput(std::vector<Diagnostic> diagnostics);
  InvalidInput(SourceLocation location, std::string message);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace tenon
