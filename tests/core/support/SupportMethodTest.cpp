// One list of support methods for the batch grid and the stream, one parser for every front end.

#include <gtest/gtest.h>

#include "core/common/Error.h"
#include "core/support/SupportMethod.h"
#include "core/support/SupportSums.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

TEST(SupportMethod, EveryNameParsesBackAndTheEarlierNamesStillDo) {
  for (const auto method : supportMethods(true)) {
    EXPECT_EQ(parseSupportMethod(methodName(method), true), method) << methodName(method);
  }
  EXPECT_EQ(methodName(SupportMethod::DefaultScan), "default-scan");
  EXPECT_EQ(methodName(SupportMethod::OptimizedScan), "optimized-scan");
  EXPECT_EQ(parseSupportMethod("default", false), SupportMethod::DefaultScan);
  EXPECT_EQ(parseSupportMethod("optimized", false), SupportMethod::OptimizedScan);
  EXPECT_EQ(supportMethods(false).size() + 1, supportMethods(true).size());
  EXPECT_EQ(supportMethodNames(false), "fast, direct, default-scan, optimized-scan");
}

TEST(SupportMethod, UnknownNamesAndIncrementalOnAGridAreRefusedWithTheChoices) {
  try {
    parseSupportMethod("quick", true);
    ADD_FAILURE() << "'quick' accepted";
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("incremental, fast, direct"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(parseSupportMethod("incremental", false), ParameterError);
  // The batch computation itself refuses it too, whoever builds the parameters.
  const PointCloud cloud = test::flatGround(500, 2, 2, 0.01, 7);
  VoxelGrid grid(0.1);
  grid.build(cloud);
  SupportParameters parameters;
  parameters.method = SupportMethod::Incremental;
  parameters.radius = 0.3;
  SupportResult out;
  EXPECT_THROW(computeSupportSums(grid, parameters, out), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
