#pragma once
// Number formatting shared by the text reports: shortest form that reads back
// to the value printed with 6 significant digits, so output is stable.

#include <cmath>
#include <cstdio>
#include <string>

namespace tenon::cli {

inline std::string Num(double v) {
  if (std::abs(v) < 1e-9) v = 0;  // solver round-off and "-0" read as 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace tenon::cli
