// The warnings of the workspace file (warnings.hpp).

#include "warnings.hpp"

namespace tenon::cli {

namespace {

std::vector<Diagnostic>& Store() {
  static std::vector<Diagnostic> warnings;
  return warnings;
}

}  // namespace

const std::vector<Diagnostic>& LoadWarnings() { return Store(); }

void SetLoadWarnings(std::vector<Diagnostic> warnings) { Store() = std::move(warnings); }

std::string FormatWarning(const Diagnostic& warning) {
  // Diagnostic::Format() writes `error: ...`; the same place, another word.
  const std::string formatted = warning.Format();
  const std::string prefix = "error: ";
  return "warning: " + (formatted.rfind(prefix, 0) == 0 ? formatted.substr(prefix.size()) : formatted);
}

void AddWarnings(nlohmann::ordered_json& out) {
  if (Store().empty() || !out.is_object()) return;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Diagnostic& w : Store())
    list.push_back({{"file", w.location.file}, {"line", w.location.line}, {"column", w.location.column},
                    {"message", w.message}});
  out["warnings"] = list;
}

}  // namespace tenon::cli
