#include "pair_views.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "tenon/workspace/keying.hpp"

namespace tenon::planner {

PairView View(const MatingPair& pair, const Database& db) {
  return {{&db.feature(pair.first), db.object(pair.first.object).name, 0},
          {&db.feature(pair.second), db.object(pair.second.object).name, 0}};
}

std::vector<PairView> Views(std::span<const MatingPair> mating, const Database& db, bool symmetry) {
  std::vector<PairView> out;
  Views(mating, db, symmetry, out);
  return out;
}

void Views(std::span<const MatingPair> mating, const Database& db, bool symmetry, std::vector<PairView>& out) {
  out.clear();
  out.reserve(mating.size());
  for (const MatingPair& p : mating) {
    PairView v = View(p, db);
    if (symmetry) {
      v.first.symmetry = SymmetryAngle(p.first, db);
      v.second.symmetry = SymmetryAngle(p.second, db);
    }
    out.push_back(v);
  }
}

int SymmetryAngle(FeatureId id, const Database& db) {
  const Feature& f = db.feature(id);
  int angle = 0;
  switch (f.type) {
    case FeatureType::kRectangularFace:
    case FeatureType::kRectangularHole:
      angle = std::abs(f.length - f.width) <= 1e-9 * std::max(f.length, f.width) ? 90 : 180;
      break;
    case FeatureType::kSemiCylindricalDepression: angle = 360; break;
    default: angle = 0;
  }
  int keys = 0;
  for (FeatureId r : db.Related(id))
    if (IsKeyingDetail(db.feature(r).DetailKind())) ++keys;
  if (keys > 0) {
    const int by_keys = 360 / keys;
    angle = angle == 0 ? by_keys : std::lcm(angle, by_keys);
  }
  return std::min(angle, 360);
}

}  // namespace tenon::planner
