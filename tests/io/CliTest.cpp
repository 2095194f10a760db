// lidarscope-cli as a user runs it: exit codes, one-line errors, the JSON contract of cli.md.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/io/CloudIo.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace {

struct CliRun {
  int exitCode = -1;
  std::string out;
  std::string err;
};

CliRun runCli(const std::string& arguments) {
  const std::string dir = lidarscope::test::makeTempDir();
  const std::string command = std::string(LIDARSCOPE_CLI_PATH) + " " + arguments + " >" + dir +
                              "/out 2>" + dir + "/err";
  CliRun run;
  const int status = std::system(command.c_str());
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  run.out = slurp(dir + "/out");
  run.err = slurp(dir + "/err");
  return run;
}

TEST(Cli, InfoJsonReportsPointsFieldsAndBounds) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::PointCloud cloud = lidarscope::test::flatGround(1000, 4, 2, 0.01, 41);
  cloud.addField("label", lidarscope::core::ScalarType::Int32);
  lidarscope::core::io::writeCloud(dir + "/a.ply", cloud);
  const CliRun run = runCli("info --json " + dir + "/a.ply");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json["files"].size(), 1U);
  const auto& file = json["files"][0];
  EXPECT_EQ(file["file"], dir + "/a.ply");
  EXPECT_EQ(file["points"], 1000);
  EXPECT_EQ(file["fields"][0]["name"], "label");
  EXPECT_NEAR(file["bounds"]["max"][0].get<double>(), 4.0, 0.01);
  EXPECT_NEAR(file["density_xy_per_m2"].get<double>(), 125.0, 2.0);
}

TEST(Cli, ConvertKeepsEveryField) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::PointCloud cloud = lidarscope::test::uniformBall(300, 1, 42);
  lidarscope::test::addEveryFieldType(cloud, 43);
  lidarscope::core::io::writeCloud(dir + "/in.pcd", cloud);
  const CliRun run = runCli("convert --json " + dir + "/in.pcd " + dir + "/out.xyz");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(nlohmann::json::parse(run.out)["points"], 300);
  EXPECT_TRUE(lidarscope::core::io::readCloud(dir + "/out.xyz").cloud.sameContent(cloud));
}

TEST(Cli, FailuresExitNonZeroWithOneLineNamingTheFile) {
  const CliRun missing = runCli("info /nonexistent/cloud.pcd");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_EQ(missing.err, "lidarscope-cli info: /nonexistent/cloud.pcd: cannot open: No such file or directory\n");
  const std::string dir = lidarscope::test::makeTempDir();
  std::ofstream(dir + "/bad.xyz") << "1 2 3\n4 five 6\n";
  const CliRun bad = runCli("convert " + dir + "/bad.xyz " + dir + "/out.ply");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("bad.xyz: line 2, column 2: 'five' is not a number"), std::string::npos) << bad.err;
  std::ifstream out(dir + "/out.ply");
  EXPECT_FALSE(out.good()) << "no output after a failed read";
  EXPECT_NE(runCli("frobnicate").exitCode, 0);
  EXPECT_NE(runCli("info").exitCode, 0);
}

}  // namespace

namespace {

TEST(Cli, FeaturesWritesPerPointFieldsAndTimings) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/ground.pcd", lidarscope::test::flatGround(20000, 4, 4, 0.01, 44));
  const CliRun run = runCli("features --json --radius 0.3 " + dir + "/ground.pcd " + dir + "/out.ply");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"points", "voxels", "voxelize_s", "support_s", "features_s", "total_s"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["points"], 20000);
  EXPECT_EQ(json["k"], 7);
  const auto cloud = lidarscope::core::io::readCloud(dir + "/out.ply").cloud;
  const auto& normalZ = cloud.field("normal_z");
  EXPECT_GT(normalZ.data<float>()[0], 0.99F) << "flat ground: vertical normals";
  EXPECT_NE(cloud.findField("planarity"), nullptr);
}

TEST(Cli, FeaturesRefusesBadParametersBeforeReading) {
  const CliRun radius = runCli("features --radius -1 /nonexistent.pcd /tmp/x.ply");
  EXPECT_EQ(radius.exitCode, 1);
  EXPECT_NE(radius.err.find("support radius must be a positive number"), std::string::npos) << radius.err;
  const CliRun method = runCli("features --method quick a.pcd b.ply");
  EXPECT_NE(method.exitCode, 0);
  const CliRun spherical = runCli("features --spherical --method fast a.pcd b.ply");
  EXPECT_NE(spherical.err.find("direct method only"), std::string::npos) << spherical.err;
}

TEST(Cli, BenchSupportWritesTheContractCsv) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/g.pcd", lidarscope::test::flatGround(5000, 3, 3, 0.01, 45));
  const CliRun run = runCli("bench-support " + dir + "/g.pcd --radii 0.1,0.2 --methods direct,default,fast --out " +
                            dir + "/t.csv --histograms " + dir + "/h.csv --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::ifstream csv(dir + "/t.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "method,radius,k,voxels,seconds,us_per_voxel,reads_per_voxel,reuse_fraction");
  int rows = 0;
  std::string line;
  while (std::getline(csv, line)) {
    ++rows;
  }
  EXPECT_EQ(rows, 6);
  EXPECT_EQ(nlohmann::json::parse(run.out)["runs"].size(), 6U);
  std::ifstream histograms(dir + "/h.csv");
  std::getline(histograms, header);
  EXPECT_EQ(header, "method,radius,axis,gap,count");
}

}  // namespace
