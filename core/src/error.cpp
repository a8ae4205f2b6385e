#include "tenon/core/error.hpp"

#include <numeric>

namespace tenon {

std::string Diagnostic::Format() const {
  std::string out = "error: ";
  if (!location.file.empty()) {
    out += location.file;
    if (location.line > 0) {
      out += ':' + std::to_string(location.line);
      if (location.column > 0) out += ':' + std::to_string(location.column);
    }
    out += ": ";
  }
  return out + message;
}

namespace {
std::string JoinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    if (!out.empty()) out += '\n';
    out += d.Format();
  }
  return out;
}
}  // namespace

InvalidInput::InvalidInput(std::vector<Diagnostic> diagnostics)
    : Error(JoinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InvalidInput::InvalidInput(SourceLocation location, std::string message)
    : InvalidInput(std::vector<Diagnostic>{{std::move(location), std::move(message)}}) {}

}  // namespace tenon
