#pragma once
// Numbers in the command's reports: solver round-off reads as 0.

#include <string>

#include "tenon/core/text.hpp"

namespace tenon::cli {

inline std::string Num(double v) { return FormatRoundedNumber(v); }

}  // namespace tenon::cli
