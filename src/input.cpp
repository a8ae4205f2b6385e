// Reading the workspace for a subcommand (a file, or `-` for standard
// input) and the command's own diagnostics behind -v.

#include <chrono>
#include <iostream>
#include <iterator>
#include <string>

#include "commands.hpp"
#include "tenon/workspace/loader.hpp"
#include "warnings.hpp"

namespace tenon::cli {

namespace {

const auto kStart = std::chrono::steady_clock::now();

}  // namespace

double ElapsedMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - kStart).count();
}

void Diagnose(const Options& options, const std::string& text) {
  if (options.verbose) std::cerr << "tenon: " << text << "\n";
}

namespace {

/// The file's warnings: on stderr, and kept for a --json document; with
/// --strict, errors.
Workspace Warned(LoadResult loaded, const Options& options) {
  if (options.strict && !loaded.warnings.empty()) throw InvalidInput(std::move(loaded.warnings));
  for (const Diagnostic& w : loaded.warnings) std::cerr << FormatWarning(w) << "\n";
  SetLoadWarnings(std::move(loaded.warnings));
  return std::move(loaded.workspace);
}

}  // namespace

Workspace LoadInput(const Options& options) {
  if (options.file != "-") {
    Workspace ws = Warned(LoadWorkspaceWithWarnings(options.file), options);
    Diagnose(options, "read " + options.file + " at " + std::to_string(static_cast<long>(ElapsedMs())) + " ms");
    return ws;
  }
  // The same size limit as a file; one byte more than the limit is enough
  // to know the input is too large.
  const LoadLimits limits;
  std::string text;
  char buffer[1 << 16];
  while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
    if (text.size() > limits.max_bytes)
      throw InvalidInput(SourceLocation{"<stdin>", 0, 0},
                         "input too large: more than " + std::to_string(limits.max_bytes) + " bytes (the limit)");
  }
  Workspace ws = Warned(ParseWorkspaceWithWarnings(text, "<stdin>", ".", limits), options);
  Diagnose(options, "read <stdin> (" + std::to_string(text.size()) + " bytes) at " +
                        std::to_string(static_cast<long>(ElapsedMs())) + " ms");
  return ws;
}

}  // namespace tenon::cli
