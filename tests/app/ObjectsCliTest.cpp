// lidarscope-cli objects as a user runs it on the bundled Oakland excerpt: a CSV row, a GeoJSON
// feature and per-point fields for every object, the three in agreement; the obstacle map's
// files; and a bad input or a bad vehicle named, with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/io/CloudIo.h"
#include "tests/app/CliRun.h"
#include "tests/support/TestData.h"

namespace lidarscope {
namespace {

std::string sample() {
  return std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_part3_am_excerpt.xyz_label_conf";
}

TEST(ObjectsCli, CsvGeoJsonAndPointFieldsAgreeOnTheBundledExcerpt) {
  const std::string dir = test::makeTempDir();
  const CliRun run = runCli("objects " + sample() + " --out " + dir + "/objects.csv --geojson " +
                            dir + "/objects.geojson --cloud " + dir + "/objects.las --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  const std::size_t count = summary.at("objects").get<std::size_t>();
  ASSERT_GT(count, 0U);

  std::ifstream csv(dir + "/objects.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("id,kind,points,x,y,z,ground_z,height,diameter", 0), 0U) << line;
  std::set<std::string> kinds;
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    kinds.insert(
        line.substr(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1));
  }
  EXPECT_EQ(rows, count);
  for (const std::string& kind : kinds) {
    EXPECT_TRUE(kind == "pole" || kind == "trunk" || kind == "branch" || kind == "wire" ||
                kind == "facade")
        << kind;
  }

  std::ifstream geo(dir + "/objects.geojson");
  const nlohmann::json features = nlohmann::json::parse(geo).at("features");
  EXPECT_EQ(features.size(), count);
  for (const auto& feature : features) {
    const std::string type = feature.at("geometry").at("type");
    const std::string kind = feature.at("properties").at("kind");
    EXPECT_EQ(type, kind == "wire" || kind == "facade" ? "LineString" : "Point") << kind;
  }

  const core::PointCloud cloud = core::io::readCloud(dir + "/objects.las").cloud;
  const auto* object = cloud.field("object").data<std::uint32_t>();
  const auto* kind = cloud.field("object_kind").data<std::uint8_t>();
  std::set<std::uint32_t> ids;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    EXPECT_LE(object[p], count);
    EXPECT_EQ(object[p] == 0, kind[p] == 0);
    if (object[p] != 0) {
      ids.insert(object[p]);
    }
  }
  EXPECT_EQ(ids.size(), count) << "every object has its points";
}

TEST(ObjectsCli, TheObstacleMapComesOutAsImageGridsAndOctomap) {
  const std::string dir = test::makeTempDir();
  const CliRun run =
      runCli("objects " + sample() + " --obstacles " + dir + "/map.png --obstacle-grid " + dir +
             "/map.asc --octomap " + dir + "/map.bt --occupied-voxels " + dir +
             "/voxels.ply --vehicle-height 1.8 --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json map = nlohmann::json::parse(run.out).at("obstacle_map");
  // The 3-D map: every occupied voxel of the band, with a class of the classifier's.
  const core::PointCloud voxels = core::io::readCloud(dir + "/voxels.ply").cloud;
  EXPECT_EQ(voxels.size(), map.at("occupied_voxels").get<std::size_t>());
  const core::PointField* label = voxels.findField("class");
  ASSERT_NE(label, nullptr);
  std::set<int> classes;
  for (std::size_t v = 0; v < voxels.size(); ++v) {
    classes.insert(static_cast<int>(label->valueAsDouble(v)));
  }
  EXPECT_GE(classes.size(), 2U);
  EXPECT_LE(*classes.rbegin(), 2) << "scatter, linear, surface";
  EXPECT_GT(map.at("free").get<std::size_t>(), 0U);
  EXPECT_GT(map.at("obstacle").get<std::size_t>(), 0U);
  for (const char* file : {"/map.png", "/map.asc", "/map_states.asc", "/map.bt"}) {
    EXPECT_GT(std::filesystem::file_size(dir + file), 0U) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/objects.csv"));
  // Nothing asked for, or a vehicle that cannot be: refused before any work.
  EXPECT_NE(runCli("objects " + sample()).err.find("nothing to write"), std::string::npos);
  const CliRun bad = runCli("objects " + sample() + " --obstacles " + dir +
                            "/b.png --clearance 3 --vehicle-height 2");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("clearance"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/b.png"));
  // A rule that cannot be: named, before any work.
  const CliRun few = runCli("objects " + sample() + " --out " + dir + "/few.csv --min-points 1");
  EXPECT_NE(few.exitCode, 0);
  EXPECT_NE(few.err.find("fewest points"), std::string::npos) << few.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/few.csv"));
  // A voxels' file of no cloud format: refused before the compute, the map not written either.
  const CliRun unknown = runCli("objects " + sample() + " --obstacles " + dir +
                                "/c.png --occupied-voxels " + dir + "/v.shp");
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_NE(unknown.err.find("v.shp"), std::string::npos) << unknown.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/c.png"));
}

TEST(ObjectsCli, OaklandsPolesTrunksAndWiresAreFoundAgainstItsLabels) {
  const std::vector<std::string> blocks = test::oaklandBlocks();
  const std::string labels = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(labels);
  ASSERT_EQ(blocks.size(), 7U);
  // Pooled over the seven part3 blocks (docs/benchmarks.md: pillars 0.77 / 0.55, wires 0.89 /
  // 0.58): floors just under what the rules reach, so that a rule that breaks shows here.
  double pillarRefs = 0.0, pillarFound = 0.0, pillarDetected = 0.0, pillarMatched = 0.0;
  double wireRefs = 0.0, wireFound = 0.0, wireDetected = 0.0, wireMatched = 0.0;
  for (const std::string& block : blocks) {
    const CliRun run = runCli("objects " + block + " --out " + test::makeTempDir() +
                              "/o.csv --score-labels " + labels + " --json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json scores = nlohmann::json::parse(run.out).at("scores");
    const auto pool = [](const nlohmann::json& score, double& refs, double& found, double& detected,
                         double& matched) {
      const auto r = score.at("references").get<double>();
      const auto d = score.at("detections").get<double>();
      refs += r;
      detected += d;
      found += r > 0 ? score.at("recall").get<double>() * r : 0.0;
      matched += d > 0 ? score.at("precision").get<double>() * d : 0.0;
    };
    pool(scores.at("pillars"), pillarRefs, pillarFound, pillarDetected, pillarMatched);
    pool(scores.at("wires"), wireRefs, wireFound, wireDetected, wireMatched);
  }
  EXPECT_GE(pillarFound / pillarRefs, 0.5);
  EXPECT_GE(pillarMatched / pillarDetected, 0.7);
  EXPECT_GE(wireFound / wireRefs, 0.55);
  EXPECT_GE(wireMatched / wireDetected, 0.85);
}

TEST(ObjectsCli, AMissingInputIsNamedAndNothingIsWritten) {
  const std::string dir = test::makeTempDir();
  const CliRun run = runCli("objects " + dir + "/none.las --out " + dir + "/objects.csv");
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find("none.las"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/objects.csv"));
}

}  // namespace
}  // namespace lidarscope
