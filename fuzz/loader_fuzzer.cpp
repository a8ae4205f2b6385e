// Fuzzes the workspace loader: any input must either load or raise
// tenon::InvalidInput; anything else (a crash, another exception, a
// sanitizer report, a hang) is a bug. Both readers are reached: an input
// starting with `{` goes to the JSON reader (simdjson) first, anything else
// to the YAML reader (libfyaml); the corpus seeds both.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tenon/workspace/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    tenon::ParseWorkspaceWithWarnings(text, "fuzz.yaml", "/nonexistent-fuzz-dir");
  } catch (const tenon::InvalidInput&) {
  }
  return 0;
}
