#pragma once
// Faults injected into a simulated execution: from a file (a YAML list, each
// entry naming the step, the command and the fault) or at random with a rate
// and a seed (docs/execution.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/kinematics/spatial.hpp"

namespace tenon::execution {

enum class FaultKind {
  kSlip,            ///< grasp: the part slips in the fingers (grip phase: unstable)
  kDrop,            ///< a motion: the part falls and comes to rest on the table
  kObstacle,        ///< grasp (preshape phase) or a motion: something is in the way
  kJam,             ///< insert, double-insert: the peg jams part way in
  kCrossThread,     ///< thread: the threads cross
  kBlockedFeature,  ///< a feature the model said free is found blocked
};
std::string ToString(FaultKind kind);
/// The kind named `name` (`slip`, `drop`, `obstacle`, `jam`, `cross-thread`,
/// `blocked-feature`), or nothing.
std::optional<FaultKind> FindFaultKind(const std::string& name);

/// One fault: at step `step` (1-based position in the plan's sequence),
/// command `command` (a command name of that step; `move` or `path`: any
/// motion between them; empty for a blocked feature).
struct Fault {
  int step = 0;
  std::string command;
  FaultKind kind = FaultKind::kJam;
  /// Every try at this step with the feature pairs it first hit fails the
  /// same way; otherwise the fault happens once.
  bool persistent = false;
  std::string object;   ///< obstacle: its name (optional)
  std::optional<kinematics::Pose> pose;  ///< obstacle: where it is (optional)
  std::string feature;  ///< blocked-feature: `object.feature`; jam: optionally the hole that jams
  SourceLocation location;
};

/// What a fault file may name: for each step (in plan order), its command
/// names and its features (`object.feature`), so that entries are checked.
struct FaultScope {
  std::vector<std::vector<std::string>> commands;  ///< per step
  std::vector<std::string> features;               ///< every feature of the workspace
};

/// Parses a faults file's text (YAML, libfyaml). Every problem, located by
/// file, line and column, is collected and raised together as
/// tenon::InvalidInput: a YAML error, an entry that is not a mapping, an
/// unknown key or fault, a step outside the plan, a command the step does
/// not have, a fault that does not fit its command, a missing or unknown
/// feature.
std::vector<Fault> ParseFaults(const std::string& text, const std::string& file, const FaultScope& scope);
/// Reads and parses `path` (InvalidInput when it cannot be read).
std::vector<Fault> LoadFaults(const std::string& path, const FaultScope& scope);

}  // namespace tenon::execution
