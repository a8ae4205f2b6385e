// Fuzzes the task language: instructions and order constraints.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tenon/workspace/task_language.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const tenon::SourceLocation where{"fuzz", 1, 1};
  try {
    tenon::ParseInstruction(text, where);
  } catch (const tenon::InvalidInput&) {
  }
  try {
    tenon::ParseOrderConstraint(text, where);
  } catch (const tenon::InvalidInput&) {
  }
  return 0;
}
