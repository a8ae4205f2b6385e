#pragma once
// The file's `units`: free text for people (workspace-format.md), which the
// robot commands read where a length must meet a physical constant (a
// volume's mass, a built-in arm's published dimensions in mm).

#include <optional>
#include <string_view>

namespace tenon {

/// One of the file's length units in millimetres, for the words Tenon
/// reads, in any case: `mm`, `cm`, `m` and `in`, and their long forms
/// (millimetre, millimeter, centimetre, centimeter, metre, meter, inch,
/// with a plural s; `inches`). Empty text (no `units`) is mm. Nothing for
/// any other text, which the commands then read as mm, and which the loader
/// warns about.
std::optional<double> UnitInMm(std::string_view units);

}  // namespace tenon
