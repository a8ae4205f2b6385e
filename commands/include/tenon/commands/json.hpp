#pragma once
// The `steps` array of `tenon plan --commands --json`, and the text form.

#include <string>
#include <vector>

#include "tenon/commands/step.hpp"

namespace tenon::commands {

/// The JSON text of the spec's `steps` array (docs/commands.md).
std::string StepsJson(const std::vector<Step>& steps);
/// The steps in text, one command a line, for `tenon plan --commands`.
std::string StepsText(const std::vector<Step>& steps);

}  // namespace tenon::commands
