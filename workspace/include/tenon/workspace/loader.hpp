#pragma once
// Reading workspace files (YAML, or JSON: docs/format-extensions.md). Every
// problem in a file is collected and raised together as one
// tenon::InvalidInput; legal but suspicious input is reported as located
// warnings beside the workspace.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "tenon/workspace/workspace.hpp"

namespace tenon {

/// Limits that keep a hostile file from exhausting the machine.
struct LoadLimits {
  std::size_t max_bytes = 16u << 20;     ///< file size
  std::size_t max_nodes = 1'000'000;     ///< YAML nodes visited, aliases counted each time
  int max_depth = 64;                    ///< nesting of YAML collections
};

/// A loaded workspace and the warnings of its file: legal input that is
/// probably not what was meant (a second YAML document, a hole deeper than
/// its part, ...), each located like an error.
struct LoadResult {
  Workspace workspace;
  std::vector<Diagnostic> warnings;
};

/// Reads and checks the workspace file at `path`, with its warnings.
/// Throws InvalidInput naming every problem found.
LoadResult LoadWorkspaceWithWarnings(const std::string& path, const LoadLimits& limits = {});

/// Parses and checks workspace text, with its warnings. Throws InvalidInput.
LoadResult ParseWorkspaceWithWarnings(std::string_view text, const std::string& file,
                                      const std::string& base_dir = ".", const LoadLimits& limits = {});

/// Reads and checks the workspace file at `path`.
/// Throws InvalidInput naming every problem found.
Workspace LoadWorkspace(const std::string& path, const LoadLimits& limits = {});

/// Parses and checks workspace text. `file` names it in messages; mesh paths
/// are resolved against `base_dir`. Throws InvalidInput.
Workspace ParseWorkspace(std::string_view text, const std::string& file,
                         const std::string& base_dir = ".", const LoadLimits& limits = {});

}  // namespace tenon
