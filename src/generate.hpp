#pragma once
// The workspace families of `tenon generate` and `tenon bench` (docs/cli.md).

#include <cstdint>
#include <string>
#include <vector>

namespace tenon::cli {

/// plates-and-pegs, staples, bolts, mixed, symmetric, pigeonholes, clutter.
const std::vector<std::string>& GeneratorFamilies();

/// The workspace text of `family` for `seed` with `size` moving parts
/// (1..200). Throws InvalidInput for an unknown family or a size out of range.
std::string GenerateWorkspace(const std::string& family, std::uint64_t seed, int size);

}  // namespace tenon::cli
