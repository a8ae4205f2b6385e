#pragma once
// Text helpers every room shares: one way to print a number, one way to fold
// case.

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

}  // namespace tenon
