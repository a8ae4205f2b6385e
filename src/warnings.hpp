#pragma once
// The warnings of the workspace file (tenon::LoadResult::warnings): printed
// on stderr as the file is read, and added to a --json document.

#include <nlohmann/json.hpp>

#include <vector>

#include "tenon/core/error.hpp"

namespace tenon::cli {

/// The warnings of the workspace LoadInput read last.
const std::vector<Diagnostic>& LoadWarnings();
/// Records them (LoadInput does).
void SetLoadWarnings(std::vector<Diagnostic> warnings);
/// `warning: FILE:LINE:COL: message` (line and column left out when unknown).
std::string FormatWarning(const Diagnostic& warning);
/// Adds `warnings`: [{file, line, column, message}] to a --json document,
/// only when there are any (documents without warnings are unchanged).
void AddWarnings(nlohmann::ordered_json& out);

}  // namespace tenon::cli
