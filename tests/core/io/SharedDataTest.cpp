// Every cloud in ../shared/data loads with the right count (counts from shared/data/README.md and
// the files' own headers).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/CloudIo.h"
#include "tests/support/TestData.h"

namespace lidarscope::core::io {
namespace {

/// POINTS from a PCD header, parsed independently of the reader under test.
std::uint64_t headerPoints(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("POINTS ", 0) == 0) {
      return std::stoull(line.substr(7));
    }
  }
  return 0;
}

TEST(SharedData, OaklandBlocksTotal614627Points) {
  const auto blocks = test::oaklandBlocks();
  LIDARSCOPE_REQUIRE_SHARED(blocks.empty() ? std::string() : blocks.front());
  std::size_t total = 0;
  for (const auto& block : blocks) {
    const ReadResult result = readCloud(block);
    EXPECT_EQ(result.report.droppedNonFinite, 0U);
    ASSERT_NE(result.cloud.findField("label"), nullptr);
    ASSERT_NE(result.cloud.findField("confidence"), nullptr);
    total += result.cloud.size();
  }
  EXPECT_EQ(total, 614627U);
  const ReadResult am = readCloud(blocks[3]);
  EXPECT_EQ(am.cloud.size(), 99976U);
  EXPECT_EQ(am.cloud.field("label").data<std::int32_t>()[0], 1001);  // first line "... 1001 2"
  EXPECT_FLOAT_EQ(am.cloud.x()[0], 223.58F);
}

TEST(SharedData, KittiFramesMatchTheirHeaderPointsDespitePadding) {
  const std::string dir = test::sharedFile("kitti_seq");
  LIDARSCOPE_REQUIRE_SHARED(dir);
  std::size_t frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    const ReadResult result = readCloud(path);
    EXPECT_EQ(result.cloud.size(), headerPoints(path)) << path;
    EXPECT_GT(result.cloud.size(), 100000U);
    ASSERT_TRUE(result.cloud.sensorOrigin.has_value());
    ++frames;
  }
  EXPECT_EQ(frames, 22U);
}

TEST(SharedData, NuScenesSweepHas34688Points) {
  const std::string path = test::sharedFile(
      "nuscenes/n015-2018-07-24-11-22-45+0800__LIDAR_TOP__1532402927647951.pcd.bin");
  LIDARSCOPE_REQUIRE_SHARED(path);
  const ReadResult result = readCloud(path);
  EXPECT_EQ(result.cloud.size(), 34688U);
  const PointField& ring = result.cloud.field("ring");
  std::uint16_t maxRing = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    maxRing = std::max(maxRing, ring.data<std::uint16_t>()[i]);
  }
  EXPECT_EQ(maxRing, 31);  // a 32-beam sensor
}

TEST(SharedData, LasFilesFromTheSpecificationFamilies) {
  const std::string simple = test::sharedFile("las/simple.las");
  LIDARSCOPE_REQUIRE_SHARED(simple);
  const PointCloud legacy = readCloud(simple).cloud;
  ASSERT_EQ(legacy.size(), 1065U);
  // First point of laspy's simple.las (LAS 1.2, format 3).
  EXPECT_NEAR(legacy.worldPoint(0).x(), 637012.24, 1e-6);
  EXPECT_NEAR(legacy.worldPoint(0).y(), 849028.31, 1e-6);
  EXPECT_NEAR(legacy.worldPoint(0).z(), 431.66, 1e-6);
  EXPECT_EQ(legacy.field("intensity").data<std::uint16_t>()[0], 143);
  EXPECT_EQ(legacy.field("classification").data<std::uint8_t>()[0], 1);
  EXPECT_DOUBLE_EQ(legacy.field("time").data<double>()[0], 245380.78254962614);
  EXPECT_EQ(legacy.field("rgb").data<std::uint32_t>()[0], (68U << 16) | (77U << 8) | 88U);

  const PointCloud v14 = readCloud(test::sharedFile("las/simple1_4.las")).cloud;
  EXPECT_EQ(v14.size(), 22600U);
  EXPECT_NE(v14.findField("rgb"), nullptr);  // format 7

  const PointCloud extra = readCloud(test::sharedFile("las/extrabytes.las")).cloud;
  EXPECT_EQ(extra.size(), 1065U);
  // Extra-bytes descriptors: Colors (3 x u16), Reserved (7 undocumented bytes), Flags (2 x i8),
  // Intensity (u32), Time (u64); laspy's fixture copies the standard values into them.
  EXPECT_EQ(extra.field("Colors_0").type(), ScalarType::UInt16);
  EXPECT_EQ(extra.field("Flags_1").type(), ScalarType::Int8);
  EXPECT_EQ(extra.field("Time").type(), ScalarType::UInt64);
  EXPECT_NE(extra.findField("Reserved_6"), nullptr);
  for (std::size_t i = 0; i < extra.size(); ++i) {
    ASSERT_EQ(extra.field("Intensity").data<std::uint32_t>()[i],
              extra.field("intensity").data<std::uint16_t>()[i]);
    ASSERT_EQ(extra.field("Colors_0").data<std::uint16_t>()[i] >> 0,
              (extra.field("rgb").data<std::uint32_t>()[i] >> 16) & 0xFF);
  }
}

TEST(SharedData, PclTutorialCloudsIncludingCompressedAndOrganised) {
  const struct {
    const char* file;
    std::size_t records;
  } expected[] = {
      {"pcl_tutorials/lamppost.pcd", 1771},
      {"pcl_tutorials/milk.pcd", 12575},
      {"pcl_tutorials/room_scan1.pcd", 112586},
      {"pcl_tutorials/room_scan2.pcd", 112624},
      {"pcl_tutorials/min_cut_segmentation_tutorial.pcd", 9311},
      {"pcl_tutorials/table_scene_mug_stereo_textured.pcd", 307200},
  };
  for (const auto& item : expected) {
    const std::string path = test::sharedFile(item.file);
    LIDARSCOPE_REQUIRE_SHARED(path);
    const ReadResult result = readCloud(path);
    EXPECT_EQ(result.report.recordsInFile, item.records) << item.file;
    EXPECT_EQ(result.cloud.size() + result.report.droppedNonFinite, item.records);
  }
  // The organised table scene (640 x 480) has NaN where the stereo camera saw nothing.
  const ReadResult table =
      readCloud(test::sharedFile("pcl_tutorials/table_scene_mug_stereo_textured.pcd"));
  EXPECT_GT(table.report.droppedNonFinite, 0U);
  EXPECT_EQ(table.cloud.size(), 307200U - table.report.droppedNonFinite);
}

TEST(SharedData, OctomapScanXyz) {
  const std::string path = test::sharedFile("octomap/scan.xyz");
  LIDARSCOPE_REQUIRE_SHARED(path);
  std::ifstream in(path);
  std::size_t lines = 0;
  std::string line;
  while (std::getline(in, line)) {
    lines += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(readCloud(path).cloud.size(), lines);
}

}  // namespace
}  // namespace lidarscope::core::io
