#pragma once
// The one family of exceptions that crosses Tenon's public headers:
// `Error`, and under it `InvalidInput` (bad user data: a file, a command-line
// argument, values passed to an API, with every problem located) and
// `InvalidArgument` (a library used against its contract). A file with
// several problems raises one InvalidInput that carries all of them. No
// third-party exception leaves a Tenon library.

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

/// The base of every exception Tenon raises.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A library called against its contract (an unknown id, a malformed
/// argument built in code). The message says what was expected and found.
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& message) : Error(message) {}
};

/// Bad input from a user: a file, a command-line argument or an API call.
/// `what()` is every diagnostic formatted, one per line.
class InvalidInput : public Error {
 public:
  explicit InvalidInput(std::vector<Diagnostic> diagnostics);
  InvalidInput(SourceLocation location, std::string message);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace tenon
