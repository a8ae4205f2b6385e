// The interference check: what a mated pair legitimately shares (a peg in
// its hole, however close the fit; parts in exact contact) is no overlap;
// a body larger than the hole it sits in is, and the estimate of the shared
// volume agrees with the exact one.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenes.hpp"
#include "tenon/core/error.hpp"
#include "tenon/geometry/interference.hpp"

namespace tenon::geometry {
namespace {

using testing::At;
using testing::Hole;
using testing::Peg;
using testing::Plate;
using testing::PointingDown;

PlacedPart Placed(std::string name, std::shared_ptr<const PartGeometry> g, const kinematics::Pose& pose) {
  return PlacedPart{std::move(name), std::move(g), pose};
}

std::shared_ptr<const PartGeometry> Box(const Eigen::Vector3d& size) {
  return std::make_shared<const PartGeometry>(PartGeometry::FromPrimitive(BaseShape::kBox, size, {}));
}

TEST(Interference, PegInItsHoleSharesNothingHoweverCloseTheFit) {
  // Diameter 2 in a hole of 2 (exact), 1.95 (close): no overlap at all.
  for (const double d : {2.0, 1.95}) {
    const InterferenceResult r =
        Interference(Placed("plate", Plate(), At({0, 0, 0})), Placed("peg", Peg(d, 4.0), PointingDown({0, 0, 1})));
    EXPECT_FALSE(r.interferes) << d;
    EXPECT_EQ(r.fraction, 0.0) << d;
  }
}

TEST(Interference, PegWiderThanItsHoleIsFoundAndNamed) {
  // A peg of 2.4 in the hole of 2 through the plate: the ring between
  // radii 1 and 1.2 over the plate's thickness 2. The peg's solid is a
  // 32-gon inscribed in its circle, so the exact overlap is that polygon's
  // area less the hole's disc, times 2.
  const double d = 2.4;
  const InterferenceResult r =
      Interference(Placed("plate", Plate(), At({0, 0, 0})), Placed("peg", Peg(d, 4.0), PointingDown({0, 0, 1})));
  EXPECT_TRUE(r.interferes);
  EXPECT_EQ(r.smaller, "peg");
  EXPECT_EQ(r.larger, "plate");
  const double polygon = 32.0 / 2.0 * (d / 2) * (d / 2) * std::sin(2 * std::numbers::pi / 32);
  const double exact = (polygon - std::numbers::pi * 1.0) * 2.0;
  EXPECT_NEAR(r.overlap_volume, exact, 0.1 * exact);
  EXPECT_NEAR(r.fraction, exact / (polygon * 4.0), 0.1 * exact / (polygon * 4.0));
}

TEST(Interference, PartsInExactContactShareNothing) {
  // A cube resting on the plate, face on face; another beside it, side on side.
  const auto plate = Plate();
  const auto cube = Box({2, 2, 2});
  EXPECT_EQ(Interference(Placed("plate", plate, At({0, 0, 0})), Placed("cube", cube, At({2, 2, 2}))).fraction, 0.0);
  EXPECT_EQ(Interference(Placed("plate", plate, At({0, 0, 0})), Placed("cube", cube, At({6, 0, 0}))).fraction, 0.0);
  // Apart: nothing, and no sampling needed.
  EXPECT_EQ(Interference(Placed("plate", plate, At({0, 0, 0})), Placed("cube", cube, At({20, 0, 0}))).fraction, 0.0);
}

TEST(Interference, OverlappingBoxesShareTheExactVolume) {
  // Two 2 x 2 x 2 cubes offset by 0.5 along x and 0.25 along y share
  // 1.5 x 1.75 x 2 = 5.25 of their 8: 65.6%; a turned one is tested in its frame.
  const auto cube = Box({2, 2, 2});
  const InterferenceResult r = Interference(Placed("a", cube, At({0, 0, 0})), Placed("b", cube, At({0.5, 0.25, 0})));
  EXPECT_TRUE(r.interferes);
  EXPECT_NEAR(r.overlap_volume, 5.25, 0.02 * 5.25);
  EXPECT_NEAR(r.fraction, 5.25 / 8, 0.01);
  // One turned 90 degrees about z at the same offset: the same overlap.
  kinematics::Pose turned = At({0.5, 0.25, 0});
  turned.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(Interference(Placed("a", cube, At({0, 0, 0})), Placed("b", cube, turned)).overlap_volume, 5.25,
              0.02 * 5.25);
}

TEST(Interference, ToleranceDecides) {
  // Cubes overlapping by 0.1 of their 2 along x: 5% of either.
  const auto cube = Box({2, 2, 2});
  const PlacedPart a = Placed("a", cube, At({0, 0, 0})), b = Placed("b", cube, At({1.9, 0, 0}));
  EXPECT_TRUE(Interference(a, b).interferes);
  EXPECT_NEAR(Interference(a, b).fraction, 0.05, 0.015);
  InterferenceOptions loose;
  loose.tolerance = 0.1;
  EXPECT_FALSE(Interference(a, b, loose).interferes);
  InterferenceOptions bad;
  bad.tolerance = 1.0;
  EXPECT_THROW(Interference(a, b, bad), tenon::InvalidArgument);
  EXPECT_THROW(Interference(a, PlacedPart{"none", nullptr, At({0, 0, 0})}), tenon::InvalidArgument);
}

TEST(Interference, BoxThatWouldBuryItsShaftIsOnlyAnEnvelope) {
  // A 3 x 2 x 2 part whose shaft's free end lies on its bottom face and runs
  // back 2 into it (Torras's part I): its box cannot be its shape, so only
  // the shaft is material. The same shaft standing 2 out of the bottom: the
  // box is the body.
  using testing::Shaft;
  const auto buried = std::make_shared<const PartGeometry>(
      PartGeometry::FromPrimitive(BaseShape::kBox, {3, 2, 2}, {Shaft("peg", {-0.5, 0, -1}, {0, 0, -1}, 2.0, 2.0)}));
  EXPECT_TRUE(buried->box_is_envelope());
  EXPECT_FALSE(buried->IsMaterial({1.2, 0, 0}));
  EXPECT_TRUE(buried->IsMaterial({-0.5, 0, 0}));
  const auto standing = std::make_shared<const PartGeometry>(
      PartGeometry::FromPrimitive(BaseShape::kBox, {3, 2, 2}, {Shaft("peg", {-0.5, 0, -3}, {0, 0, -1}, 1.0, 2.0)}));
  EXPECT_FALSE(standing->box_is_envelope());
  EXPECT_TRUE(standing->IsMaterial({1.2, 0, 0}));
  EXPECT_TRUE(standing->IsMaterial({-0.5, 0, -2}));
  // The standing part's body lowered onto the plate, its shaft down the
  // hole... is 1.0 wide in a hole of 2: nothing shared. Lowered 1 further,
  // the body is in the plate.
  EXPECT_FALSE(Interference(Placed("plate", Plate(), At({0, 0, 0})), Placed("part", standing, At({0.5, 0, 2}))).interferes);
  EXPECT_TRUE(Interference(Placed("plate", Plate(), At({0, 0, 0})), Placed("part", standing, At({0.5, 0, 1}))).interferes);
}

TEST(Interference, MaterialLeavesOutTheCavities) {
  // The plate's material is its box less the hole: 10 x 10 x 2 - pi x 2.
  const auto plate = Plate();  // keeps the part (and its samples) alive
  const MaterialSamples& m = plate->material_samples();
  EXPECT_NEAR(m.volume(), 200.0 - 2.0 * std::numbers::pi, 0.01 * 200.0);
  EXPECT_FALSE(Plate()->IsMaterial({0, 0, 0}));
  EXPECT_TRUE(Plate()->IsMaterial({3, 0, 0}));
  EXPECT_FALSE(Plate()->IsMaterial({3, 0, 1}));  // on the top face
}

}  // namespace
}  // namespace tenon::geometry
