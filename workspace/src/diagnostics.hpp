#pragma once
// The loader's collector of located errors and warnings, shared by the
// readers of the document tree and the builder of the model.

#include <string>
#include <utility>
#include <vector>

#include "tenon/core/error.hpp"

namespace tenon::loader {

/// Raised inside the loader when going on would be pointless (the document
/// is too large, or cannot be parsed at all); the diagnostics collected so
/// far are reported.
struct Abort {};

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  SourceLocation Loc(int line, int column) const { return {file_, line, column}; }

  /// Records an error; after 200, stops the load.
  void Error(const SourceLocation& where, std::string message) {
    errors_.push_back({where, std::move(message)});
    if (errors_.size() >= 200) {
      errors_.push_back({{file_, 0, 0}, "too many errors; stopping"});
      throw Abort{};
    }
  }
  /// Records a warning: legal input that is probably not what was meant.
  void Warn(const SourceLocation& where, std::string message) {
    if (warnings_.size() < 200) warnings_.push_back({where, std::move(message)});
  }

  bool HasErrors() const { return !errors_.empty(); }
  std::size_t ErrorCount() const { return errors_.size(); }
  std::vector<Diagnostic>& errors() { return errors_; }
  std::vector<Diagnostic>& warnings() { return warnings_; }

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
  std::vector<Diagnostic> warnings_;
};

}  // namespace tenon::loader
