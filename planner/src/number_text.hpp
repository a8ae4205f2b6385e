#pragma once
// Numbers in the planner's trace and explanations: the project's one format.

#include <string>

#include "tenon/core/text.hpp"

namespace tenon::planner {

inline std::string Num(double v) { return FormatNumber(v); }

}  // namespace tenon::planner
