#pragma once
// Numbers in the planner's trace and explanations (private to the planner):
// six significant digits, so the same plan prints the same text.

#include <sstream>
#include <string>

namespace tenon::planner {

inline std::string Num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace tenon::planner
