#pragma once
// Text helpers every room shares: one way to print a number, one way to fold
// case, one way to match a name a user wrote.

#include <cstddef>
#include <string>
#include <string_view>

namespace tenon {

/// A number with six significant digits (`%g`): the same value prints the
/// same text in every output.
std::string FormatNumber(double value);
/// The same, with |value| < 1e-9 printed as 0: for results of a numerical
/// solve, whose round-off (and "-0") should not show.
std::string FormatRoundedNumber(double value);
/// `text` in ASCII lower case.
std::string Lower(std::string_view text);

/// The index of `wanted` among `count` names (`name_of(i)` the i-th), matched
/// as a user's words are (task instructions, `--feature`, pinned features):
/// exactly, else the one name equal to it case-insensitively. -1 when none
/// matches; -2 when several match case-insensitively and none exactly.
template <class NameOf>
int MatchName(std::size_t count, NameOf name_of, std::string_view wanted) {
  for (std::size_t i = 0; i < count; ++i)
    if (std::string_view(name_of(i)) == wanted) return static_cast<int>(i);
  const std::string lower = Lower(wanted);
  int found = -1;
  for (std::size_t i = 0; i < count; ++i) {
    if (Lower(name_of(i)) != lower) continue;
    if (found >= 0) return -2;
    found = static_cast<int>(i);
  }
  return found;
}

}  // namespace tenon
