#pragma once
// A candidate's mating pairs as the operation unit sees them (private to
// the planner).

#include <span>
#include <vector>

#include "tenon/planner/database.hpp"
#include "tenon/workspace/operation.hpp"

namespace tenon::planner {

/// One pair's features, named, without symmetry angles.
PairView View(const MatingPair& pair, const Database& db);

/// The features of `mating`, named and, with `symmetry`, with their
/// symmetry angles about their normals as the database now knows them.
std::vector<PairView> Views(std::span<const MatingPair> mating, const Database& db, bool symmetry = false);
/// The same into `out` (its room kept from call to call).
void Views(std::span<const MatingPair> mating, const Database& db, bool symmetry, std::vector<PairView>& out);

/// Symmetry of a feature about its normal axis, as the smallest rotation
/// (degrees) that maps it onto itself; 0 for a round feature. Keying details
/// beside it (a pair of flanges in a round hole) break a round symmetry.
int SymmetryAngle(FeatureId id, const Database& db);

}  // namespace tenon::planner
