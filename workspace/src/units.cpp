#include "tenon/workspace/units.hpp"

#include <array>
#include <string>

namespace tenon {

std::optional<double> UnitInMm(std::string_view units) {
  std::string word;
  for (char c : units) word += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  if (word.empty()) return 1;
  if (word == "inches") return 25.4;
  if (word.size() > 4 && word.back() == 's') word.pop_back();  // the long forms' plural
  struct Unit {
    std::string_view word;
    double mm;
  };
  static constexpr std::array<Unit, 11> kUnits{{{"mm", 1},
                                                {"millimetre", 1},
                                                {"millimeter", 1},
                                                {"cm", 10},
                                                {"centimetre", 10},
                                                {"centimeter", 10},
                                                {"m", 1000},
                                                {"metre", 1000},
                                                {"meter", 1000},
                                                {"in", 25.4},
                                                {"inch", 25.4}}};
  for (const Unit& u : kUnits)
    if (word == u.word) return u.mm;
  return std::nullopt;
}

}  // namespace tenon
