#pragma once
// The task language of the workspace format: instructions and order
// constraints, parsed word by word, case-insensitively.

#include <string_view>

#include "tenon/workspace/workspace.hpp"

namespace tenon {

/// Parses `fit X into Y`, `fit X in Y`, `thread U with V`,
/// `double-insert A into B` or `double-insert A in B`. Object names are kept
/// as written; the caller resolves them. Throws InvalidInput at `where`.
Task ParseInstruction(std::string_view text, const SourceLocation& where);

/// Parses `I precedes J` into 1-based task numbers. Throws InvalidInput.
std::pair<int, int> ParseOrderConstraint(std::string_view text, const SourceLocation& where);

}  // namespace tenon
