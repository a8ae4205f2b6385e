#include "pair_views.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

namespace tenon::planner {

PairView View(const MatingPair& pair, const Database& db) {
  return {{&db.feature(pair.first), db.object(pair.first.object).name, 0},
          {&db.feature(pair.second), db.object(pair.second.object).name, 0}};
}

std::vector<PairView> Views(const std::vector<MatingPair>& mating, const Database& db, bool symmetry) {
  auto view = [&](FeatureId f) {
    return FeatureView{&db.feature(f), db.object(f.object).name, symmetry ? SymmetryAngle(f, db) : 0};
  };
  std::vector<PairView> out;
  out.reserve(mating.size());
  for (const MatingPair& p : mating) out.push_back({view(p.first), view(p.second)});
  return out;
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
  static const std::set<std::string> kKeying = {"flange", "groove", "key", "keyway", "slot",
                                                "tab", "notch", "rib", "tongue"};
  int keys = 0;
  for (FeatureId r : db.Related(id))
    if (kKeying.count(db.feature(r).DetailKind())) ++keys;
  if (keys > 0) {
    const int by_keys = 360 / keys;
    angle = angle == 0 ? by_keys : std::lcm(angle, by_keys);
  }
  return std::min(angle, 360);
}

}  // namespace tenon::planner
