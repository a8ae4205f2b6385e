#include "tenon/core/text.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace tenon {

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string FormatRoundedNumber(double value) { return FormatNumber(std::abs(value) < 1e-9 ? 0.0 : value); }

std::string Lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace tenon
