#pragma once
// Keying details: the features beside a mating feature (a flange, a groove,
// a key, ...) that fix the turn of a FIT about its axis. One list, read by
// the planner's symmetry (the angle of rotation) and by the commands (the
// turn that lines the keys up).

#include <string_view>

namespace tenon {

/// Whether a feature whose `details.kind` is `kind` is a keying detail:
/// flange, groove, key, keyway, slot, tab, notch, rib, tongue.
bool IsKeyingDetail(std::string_view kind);

}  // namespace tenon
