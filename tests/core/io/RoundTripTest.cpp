// read(write(cloud)) == cloud for every writer, with every field type the format can hold.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "core/io/CloudIo.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core::io {
namespace {

PointCloud richCloud(const Eigen::Vector3d& translation) {
  PointCloud cloud = test::uniformBall(2500, 20.0, 21);
  PointCloud moved;
  moved.resize(cloud.size());
  moved.setOrigin(PointCloud::chooseOrigin(cloud.worldPoint(0) + translation));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    moved.setWorldPoint(i, cloud.worldPoint(i) + translation);
  }
  test::addEveryFieldType(moved, 22);
  PointField& rgb = moved.addField("rgb", ScalarType::UInt32);
  for (std::size_t i = 0; i < moved.size(); ++i) {
    rgb.data<std::uint32_t>()[i] = static_cast<std::uint32_t>(i * 2654435761U) & 0x00FFFFFFU;
  }
  return moved;
}

class RoundTrip : public ::testing::TestWithParam<std::tuple<std::string, bool>> {};

TEST_P(RoundTrip, ReadOfWriteIsTheSameCloud) {
  const auto& [extension, utm] = GetParam();
  const PointCloud cloud =
      richCloud(utm ? Eigen::Vector3d(500000.0, 4000000.0, 100.0) : Eigen::Vector3d::Zero());
  const std::string path = test::makeTempDir() + "/cloud" + extension;
  writeCloud(path, cloud);
  const ReadResult back = readCloud(path);
  ASSERT_EQ(back.cloud.size(), cloud.size());
  EXPECT_EQ(back.cloud.origin(), cloud.origin());
  if (extension == ".ply") {
    // PLY has no 64-bit integers: they come back as double, with the same values.
    for (const auto& field : cloud.fields()) {
      const PointField& read = back.cloud.field(field.name());
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        ASSERT_EQ(read.valueAsDouble(i), field.valueAsDouble(i)) << field.name();
      }
    }
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      ASSERT_EQ(back.cloud.worldPoint(i), cloud.worldPoint(i));
    }
    return;
  }
  EXPECT_TRUE(back.cloud.sameContent(cloud));
  for (std::size_t f = 0; f < cloud.fields().size(); ++f) {
    EXPECT_EQ(back.cloud.fields()[f], cloud.fields()[f]) << cloud.fields()[f].name();
  }
}

INSTANTIATE_TEST_SUITE_P(Writers, RoundTrip,
                         ::testing::Combine(::testing::Values(".pcd", ".ply", ".xyz", ".txt"),
                                            ::testing::Bool()));

TEST(RoundTripLas, FieldsExactPositionsWithinHalfAStep) {
  const PointCloud cloud = richCloud(Eigen::Vector3d(500000.0, 4000000.0, 100.0));
  const std::string path = test::makeTempDir() + "/cloud.las";
  writeCloud(path, cloud);
  const ReadResult back = readCloud(path);
  ASSERT_EQ(back.cloud.size(), cloud.size());
  ASSERT_EQ(back.cloud.fields().size(), cloud.fields().size());
  for (const auto& field : cloud.fields()) {  // LAS puts its standard attributes first
    EXPECT_EQ(back.cloud.field(field.name()), field) << field.name();
  }
  // Half a 0.1 mm LAS step, plus half a float ulp of the ~20 m local coordinates read back.
  const double tolerance = 0.5e-4 + 2e-6;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_LE((back.cloud.worldPoint(i) - cloud.worldPoint(i)).cwiseAbs().maxCoeff(), tolerance);
  }
  // Once quantised, the cloud is LAS-exact: a second trip changes nothing.
  const std::string again = test::makeTempDir() + "/again.las";
  writeCloud(again, back.cloud);
  EXPECT_TRUE(readCloud(again).cloud.sameContent(back.cloud));
}

TEST(RoundTripLas, StandardLasFieldsBothFormatFamilies) {
  for (const bool legacy : {true, false}) {
    PointCloud cloud = test::flatGround(500, 10, 10, 0.1, 23);
    cloud.addField("intensity", ScalarType::UInt16);
    cloud.addField("classification", ScalarType::UInt8);
    cloud.addField("scan_angle", ScalarType::Float32);
    cloud.addField("time", ScalarType::Float64);
    test::Rng rng(24);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      cloud.field("intensity").data<std::uint16_t>()[i] = static_cast<std::uint16_t>(rng.next());
      // Class 40 and fractional angles need LAS 1.4's format 6; 0-31 and whole degrees fit 0-3.
      cloud.field("classification").data<std::uint8_t>()[i] =
          static_cast<std::uint8_t>(legacy ? rng.next() % 32 : 32 + rng.next() % 200);
      cloud.field("scan_angle").data<float>()[i] =
          legacy ? static_cast<float>(static_cast<int>(rng.next() % 60) - 30)
                 : static_cast<float>(0.006 * static_cast<int>(rng.next() % 5000));
      cloud.field("time").data<double>()[i] = 1e5 + rng.uniform();
    }
    const std::string path = test::makeTempDir() + "/standard.las";
    writeCloud(path, cloud);
    const PointCloud back = readCloud(path).cloud;
    ASSERT_EQ(back.fields().size(), 4U) << "no invented zero columns";
    for (const char* name : {"intensity", "classification", "time"}) {
      EXPECT_EQ(back.field(name), cloud.field(name)) << name;
    }
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      ASSERT_NEAR(back.field("scan_angle").data<float>()[i],
                  cloud.field("scan_angle").data<float>()[i], legacy ? 0.0 : 1e-4);
    }
  }
}

TEST(RoundTripLas, SharedLasFilesSurviveAWriteUnchanged) {
  for (const char* name : {"las/simple.las", "las/simple1_4.las", "las/extrabytes.las"}) {
    const std::string path = test::sharedFile(name);
    LIDARSCOPE_REQUIRE_SHARED(path);
    const PointCloud original = readCloud(path).cloud;
    const std::string out = test::makeTempDir() + "/copy.las";
    writeCloud(out, original);
    EXPECT_TRUE(readCloud(out).cloud.sameContent(original)) << name;
  }
}

TEST(RoundTripLas, ACloudSharingAnothersFieldsWritesTheSameBytes) {
  // The window's shown cloud reads the loaded cloud's fields (computed fields): LAS, LAZ, PLY and
  // PCD files of it are the files of the loaded cloud, byte for byte.
  const std::string path = test::sharedFile("las/simple1_4.las");
  LIDARSCOPE_REQUIRE_SHARED(path);
  auto loaded = std::make_shared<const PointCloud>(readCloud(path).cloud);
  const PointCloud shared = PointCloud::sharingFields(loaded);
  const std::string dir = test::makeTempDir();
  const auto bytesOf = [](const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const char* extension : {".las", ".laz", ".ply", ".pcd"}) {
    writeCloud(dir + "/loaded" + extension, *loaded);
    writeCloud(dir + "/shared" + extension, shared);
    EXPECT_EQ(bytesOf(dir + "/shared" + extension), bytesOf(dir + "/loaded" + extension))
        << extension;
  }
}

TEST(TextWriter, UtmCoordinatesComeBackAsTheUserWroteThemAndReadBackTheSame) {
  // Positions are floats relative to the origin: the text gives the shortest decimal that reads
  // back to the stored float, so a surveyor's millimetres survive a convert digit for digit.
  const std::string dir = test::makeTempDir();
  const std::string in = dir + "/utm.xyz";
  std::ofstream(in) << "600000.0012 4000000.0034 12.0056\n600010.0012 4000005.0034 13.0056\n";
  const ReadResult read = readCloud(in);
  writeCloud(dir + "/out.xyz", read.cloud);
  std::ifstream out(dir + "/out.xyz");
  std::string header;
  std::string first;
  std::string second;
  std::getline(out, header);
  std::getline(out, first);
  std::getline(out, second);
  EXPECT_EQ(first, "600000.0012 4000000.0034 12.0056");
  EXPECT_EQ(second, "600010.0012 4000005.0034 13.0056");
  EXPECT_TRUE(readCloud(dir + "/out.xyz").cloud.sameContent(read.cloud));
}

}  // namespace
}  // namespace lidarscope::core::io

namespace lidarscope::core {
namespace {

// Every reader takes an asked-for local frame (a batch's tiles read in their manifest's), and
// the world coordinates stay those of the file.
TEST(ReadOrigin, EveryFormatReadsInTheFrameAskedFor) {
  const std::string dir = test::makeTempDir();
  PointCloud cloud;
  cloud.setOrigin({500000.0, 4100000.0, 0.0});
  cloud.resize(3);
  cloud.setWorldPoint(0, {500010.25, 4100020.5, 3.0});
  cloud.setWorldPoint(1, {500011.5, 4100021.75, 4.5});
  cloud.setWorldPoint(2, {500012.0, 4100022.0, 5.25});
  const Eigen::Vector3d asked(499000.0, 4099000.0, -10.0);
  for (const char* extension : {"pcd", "ply", "las", "xyz"}) {
    const std::string path = dir + "/far." + extension;
    io::writeCloud(path, cloud);
    const PointCloud natural = io::readCloud(path).cloud;
    EXPECT_EQ(natural.origin(), Eigen::Vector3d(500010.0, 4100020.0, 3.0)) << extension;
    io::ReadOptions options;
    options.origin = asked;
    const PointCloud framed = io::readCloud(path, options).cloud;
    EXPECT_EQ(framed.origin(), asked) << extension;
    for (std::size_t p = 0; p < cloud.size(); ++p) {
      EXPECT_LT((framed.worldPoint(p) - cloud.worldPoint(p)).norm(), 2e-3) << extension;
    }
  }
}

}  // namespace
}  // namespace lidarscope::core
