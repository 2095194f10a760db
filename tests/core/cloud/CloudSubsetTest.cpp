// Subsets and strips of a cloud: the points and fields asked for, strips that partition the cloud
// across its longer side.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/cloud/CloudSubset.h"
#include "core/common/Error.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

TEST(CloudSubset, StripsPartitionTheCloudAcrossItsLongerSide) {
  PointCloud cloud = test::flatGround(9000, 12, 3, 0.01, 5);  // 12 m along x, 3 m along y
  float* label = cloud.addField("label", ScalarType::Float32).data<float>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    label[p] = static_cast<float>(p);  // each point's own index, to follow it
  }
  const std::vector<PointCloud> strips = stripsOf(cloud, 4, {"label"});
  ASSERT_EQ(strips.size(), 4U);
  std::vector<bool> seen(cloud.size(), false);
  float lastHigh = -1e9F;
  for (const PointCloud& strip : strips) {
    EXPECT_NEAR(static_cast<double>(strip.size()), 2250.0, 1.0);
    const PointField& own = strip.field("label");
    for (std::size_t s = 0; s < strip.size(); ++s) {
      const auto p = static_cast<std::size_t>(own.valueAsDouble(s));
      ASSERT_FALSE(seen[p]) << "point " << p << " in two strips";
      seen[p] = true;
      ASSERT_EQ(strip.x()[s], cloud.x()[p]);
      ASSERT_EQ(strip.z()[s], cloud.z()[p]);
    }
    const auto [low, high] = std::minmax_element(strip.x().begin(), strip.x().end());
    EXPECT_GE(*low, lastHigh) << "strips follow each other along x";
    lastHigh = *high;
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](bool s) { return s; }));
  EXPECT_THROW(stripsOf(cloud, 1, {}), ParameterError);
  EXPECT_THROW(stripsOf(cloud, 2, {"intensity"}), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
