#pragma once
// The task language of the workspace format: instructions and order
// constraints, parsed word by word, case-insensitively.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tenon/workspace/workspace.hpp"

namespace tenon {

/// Parses `fit X into Y`, `fit X in Y`, `thread U with V`,
/// `double-insert A into B` or `double-insert A in B`. Either operand may be
/// `OBJECT.FEATURE`, which pins that feature (Task::first_feature,
/// Task::second_feature). Object and feature names are kept as written; the
/// caller resolves them (`PinnedFeature`). Throws InvalidInput at `where`.
Task ParseInstruction(std::string_view text, const SourceLocation& where);

/// The instruction as the planner and its outputs print it:
/// `fit part-b into part-a`, `fit refill.rear into barrel.bore` (verb,
/// operands with their pinned features, the operation's first joiner).
std::string InstructionText(const Task& task);

/// The index in `object.features` of the pinned feature `name`, matched as
/// task words are: exactly, else the one feature whose name matches
/// case-insensitively. -1 when `name` is empty; -2 when no feature (or more
/// than one) matches.
int PinnedFeature(const Object& object, std::string_view name);

/// The feature `OBJECT.FEATURE` of the workspace, both names matched as task
/// words are; none, with `why` saying what is wrong (no dot, no such object
/// or feature, a name that matches several), when it names no feature.
std::optional<FeatureId> FeatureNamed(const Workspace& workspace, std::string_view text, std::string* why);

/// Located errors for the pinned features of the workspace's tasks that name
/// no feature of their object (empty when every pin resolves).
std::vector<Diagnostic> CheckPinnedFeatures(const Workspace& workspace);

/// Parses `I precedes J` into 1-based task numbers. Throws InvalidInput.
std::pair<int, int> ParseOrderConstraint(std::string_view text, const SourceLocation& where);

}  // namespace tenon
