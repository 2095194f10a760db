// Computed feature fields (FieldStorage::Computed) write the same bytes as feature columns, in
// every format, and stay valid after the run computes something else.

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/CloudIo.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

TEST(FeatureExport, ComputedFieldsWriteTheBytesOfColumnsInEveryFormat) {
  const std::string block = test::sharedFile("oakland/oakland_part3_am.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(block);
  const PointCloud input = io::readCloud(block).cloud;
  AnalysisSettings settings;
  FeatureRun run;
  run.run(input, settings);
  PointCloud columns = input;
  run.attachToPoints(columns, FieldStorage::Columns);
  PointCloud computed = input;
  run.attachToPoints(computed, FieldStorage::Computed);
  ASSERT_TRUE(computed.field("planarity").isComputed());
  ASSERT_FALSE(columns.field("planarity").isComputed());
  // A new radius on the same run: the computed fields keep the features they were made from.
  settings.supportRadius = 0.8;
  run.rerunSupport(settings);
  EXPECT_TRUE(columns.sameContent(computed));
  const std::string dir = test::makeTempDir();
  for (const char* extension : {".las", ".laz", ".pcd", ".ply", ".txt"}) {
    const std::string a = dir + "/columns" + extension;
    const std::string b = dir + "/computed" + extension;
    io::writeCloud(a, columns);
    io::writeCloud(b, computed);
    EXPECT_EQ(test::readFileBytes(a), test::readFileBytes(b)) << extension;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lidarscope::core
