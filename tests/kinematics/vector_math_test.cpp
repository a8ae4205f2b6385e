// The closed form's batched atan2 and acos (kinematics/src/vector_math.hpp):
// within 2 ulp of the exact value (long double atan2l / acosl as the
// reference), on the axes and signed zeros as libm, and each result the same
// whatever else is in its batch and wherever it sits there (the closed form
// fills batches of 1 to 12 and pads the odd last one).

#include "vector_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace tenon::kinematics {
namespace {

// Distance in units in the last place between two finite doubles.
std::int64_t UlpDistance(double a, double b) {
  auto ordered = [](double v) {
    std::int64_t i = 0;
    std::memcpy(&i, &v, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

// Arguments uniform in [-1, 1], scaled by powers of ten from 1e-6 to 1e3
// (the closed form's atan2 takes lengths in mm and their products).
std::vector<double> Arguments(int count, std::uint64_t seed, bool scaled) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> power(-6, 3);
  std::vector<double> v(static_cast<std::size_t>(count));
  for (double& x : v) x = unit(random) * (scaled ? std::pow(10.0, power(random)) : 1.0);
  return v;
}

TEST(VectorMath, Atan2IsWithinTwoUlpWhenTakenInBatches) {
  constexpr int kCount = 100001;  // odd: the last one is padded
  const std::vector<double> y = Arguments(kCount, 1, true);
  const std::vector<double> x = Arguments(kCount, 2, true);
  std::vector<double> out(kCount);
  detail::Atan2Many(y.data(), x.data(), out.data(), kCount);
  std::int64_t worst = 0;
  for (int i = 0; i < kCount; ++i) {
    const double exact = static_cast<double>(std::atan2(static_cast<long double>(y[i]), static_cast<long double>(x[i])));
    worst = std::max(worst, UlpDistance(out[i], exact));
  }
  EXPECT_LE(worst, 2) << "ulp from atan2l";
}

TEST(VectorMath, AcosIsWithinTwoUlpWhenTakenInBatches) {
  constexpr int kCount = 100001;
  std::vector<double> c = Arguments(kCount, 3, false);
  c[0] = 1.0;  // the edges, as the clamped arguments are
  c[1] = -1.0;
  c[2] = 0.0;
  std::vector<double> out(kCount);
  detail::AcosMany(c.data(), out.data(), kCount);
  std::int64_t worst = 0;
  for (int i = 0; i < kCount; ++i) {
    worst = std::max(worst, UlpDistance(out[i], static_cast<double>(std::acos(static_cast<long double>(c[i])))));
  }
  EXPECT_LE(worst, 2) << "ulp from acosl";
  EXPECT_EQ(out[0], 0.0);
}

TEST(VectorMath, Atan2GivesLibmsAnglesOnTheAxes) {
  const double y[] = {0.0, 0.0, 1.0, -1.0, -0.0, -0.0, 2.5, -2.5, 0.0};
  const double x[] = {1.0, -1.0, 0.0, 0.0, 1.0, -1.0, 2.5, -2.5, 0.0};
  constexpr int kCount = 9;
  double out[kCount];
  detail::Atan2Many(y, x, out, kCount);
  for (int i = 0; i < kCount; ++i) {
    EXPECT_LE(UlpDistance(out[i], std::atan2(y[i], x[i])), 1) << "atan2(" << y[i] << ", " << x[i] << ")";
    EXPECT_EQ(std::signbit(out[i]), std::signbit(std::atan2(y[i], x[i]))) << "atan2(" << y[i] << ", " << x[i] << ")";
  }
}

TEST(VectorMath, GivesEachResultWhateverElseIsInItsBatch) {
  constexpr int kCount = 13;
  const std::vector<double> y = Arguments(kCount, 4, true);
  const std::vector<double> x = Arguments(kCount, 5, true);
  const std::vector<double> c = Arguments(kCount, 6, false);
  std::vector<double> batch(kCount);
  std::vector<double> acos_batch(kCount);
  detail::Atan2Many(y.data(), x.data(), batch.data(), kCount);
  detail::AcosMany(c.data(), acos_batch.data(), kCount);
  for (int i = 0; i < kCount; ++i) {
    double alone = 0.0;
    detail::Atan2Many(&y[static_cast<std::size_t>(i)], &x[static_cast<std::size_t>(i)], &alone, 1);
    EXPECT_EQ(alone, batch[static_cast<std::size_t>(i)]) << "atan2 argument " << i;
    detail::AcosMany(&c[static_cast<std::size_t>(i)], &alone, 1);
    EXPECT_EQ(alone, acos_batch[static_cast<std::size_t>(i)]) << "acos argument " << i;
  }
  // Shifted by one: every argument in the other lane.
  std::vector<double> shifted(kCount - 1);
  detail::Atan2Many(y.data() + 1, x.data() + 1, shifted.data(), kCount - 1);
  for (int i = 1; i < kCount; ++i) {
    EXPECT_EQ(shifted[static_cast<std::size_t>(i - 1)], batch[static_cast<std::size_t>(i)]) << "atan2 argument " << i;
  }
}

}  // namespace
}  // namespace tenon::kinematics
