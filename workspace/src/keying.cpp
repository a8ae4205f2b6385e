#include "tenon/workspace/keying.hpp"

#include <algorithm>
#include <array>

namespace tenon {

bool IsKeyingDetail(std::string_view kind) {
  static constexpr std::array<std::string_view, 9> kKeying = {"flange", "groove", "key",   "keyway", "slot",
                                                              "tab",    "notch",  "rib",   "tongue"};
  return std::find(kKeying.begin(), kKeying.end(), kind) != kKeying.end();
}

}  // namespace tenon
