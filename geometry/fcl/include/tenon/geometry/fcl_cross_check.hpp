#pragma once
// An independent accessibility test with FCL, to cross-check the CGAL one.

#include <string_view>

#include "tenon/geometry/accessibility.hpp"
#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry {

/// The same question as `Subassembly::Accessibility`, answered with FCL: the
/// swept profile as an exact `fcl::Cylinder` (or `fcl::Box`) against every
/// part's solids as `fcl::BVHModel`s, with no broad phase, plus a ray-parity
/// test for a sweep lying wholly inside a solid. The sweep pieces (profile,
/// extent, cavities removed) are the same as the CGAL query's; the collision
/// test is independent. Slow: for tests.
AccessResult AccessibilityFcl(const Subassembly& subassembly, std::string_view part,
                              std::string_view feature, const AccessOptions& options = {});

}  // namespace tenon::geometry
