#pragma once
// Checks a workspace that did not come from the loader (one built in C++):
// the invariants every library relies on, reported together.

#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon {

/// Every problem that makes `workspace` unusable by the planner or the
/// solver: a task naming an unknown object or an unregistered operation,
/// an `order` entry out of range, a feature with a non-finite or zero
/// normal, a non-finite centre or a dimension its type needs that is not a
/// finite positive number, a feature-graph name that is no feature of the
/// object, a relation naming an unknown object or feature. Each diagnostic
/// names the object, feature, task or relation (0-based indices where there
/// is no name) and, where the workspace came from a file, its location. The
/// loader's output always passes.
std::vector<Diagnostic> CheckWorkspace(const Workspace& workspace);

}  // namespace tenon
