// lidarscope-cli as a user runs it: exit codes, one-line errors, the JSON contract of cli.md.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/classify/ForestModel.h"
#include "core/io/CloudIo.h"
#include "tests/app/CliRun.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace {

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

TEST(Cli, FeaturesAtSeveralRadiiAreEachRadiussOwnRun) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::PointCloud cloud = lidarscope::test::flatGround(20000, 6, 6, 0.01, 45);
  const lidarscope::core::PointCloud pole = lidarscope::test::noisySegment(2000, 3.0, 0.01, 46);
  for (std::size_t i = 0; i < pole.size(); ++i) {
    cloud.x().push_back(3.0F + pole.y()[i]);
    cloud.y().push_back(3.0F + pole.z()[i]);
    cloud.z().push_back(pole.x()[i] + 1.5F);
  }
  lidarscope::core::io::writeCloud(dir + "/in.ply", cloud);
  const CliRun multi =
      runCli("features --json " + dir + "/in.ply " + dir + "/multi.ply --radii 0.2,0.8");
  ASSERT_EQ(multi.exitCode, 0) << multi.err;
  const nlohmann::json summary = nlohmann::json::parse(multi.out);
  ASSERT_EQ(summary["radii"].size(), 2U);
  EXPECT_EQ(summary["radii"][1]["radius"], 0.8);
  const auto several = lidarscope::core::io::readCloud(dir + "/multi.ply").cloud;
  EXPECT_EQ(several.findField("linearity"), nullptr) << "every feature field names its radius";
  for (const auto& [radius, suffix] : {std::pair<const char*, const char*>{"0.2", "_r20cm"},
                                       std::pair<const char*, const char*>{"0.8", "_r80cm"}}) {
    const CliRun single = runCli("features " + dir + "/in.ply " + dir + "/single.ply --radius " +
                                 std::string(radius));
    ASSERT_EQ(single.exitCode, 0) << single.err;
    const auto one = lidarscope::core::io::readCloud(dir + "/single.ply").cloud;
    for (const char* feature : {"linearity", "planarity", "verticality", "support_points"}) {
      const auto* expected = one.findField(feature);
      const auto* actual = several.findField(std::string(feature) + suffix);
      ASSERT_NE(expected, nullptr) << feature;
      ASSERT_NE(actual, nullptr) << feature << suffix;
      ASSERT_EQ(actual->type(), expected->type());
      std::size_t differ = 0;
      for (std::size_t p = 0; p < one.size(); ++p) {
        const double a = actual->valueAsDouble(p);
        const double e = expected->valueAsDouble(p);
        differ += a == e || (std::isnan(a) && std::isnan(e)) ? 0 : 1;
      }
      EXPECT_EQ(differ, 0U) << feature << " at " << radius << " m";
    }
  }
  EXPECT_NE(
      runCli("features " + dir + "/in.ply " + dir + "/x.ply --radii 0.2,0.2").err.find("twice"),
      std::string::npos);
  EXPECT_NE(runCli("features " + dir + "/in.ply " + dir + "/x.ply --radii 0.2 --radius 0.4")
                .err.find("not both"),
            std::string::npos);
}

TEST(Cli, EvalCrossValidatesOverTheBlocksGiven) {
  const std::string map = lidarscope::test::sharedFile("oakland/classes.csv");
  const std::string aj = lidarscope::test::sharedFile("oakland/oakland_part3_aj.xyz_label_conf");
  const std::string ap = lidarscope::test::sharedFile("oakland/oakland_part3_ap.xyz_label_conf");
  if (map.empty() || aj.empty() || ap.empty()) {
    GTEST_SKIP() << "the Oakland blocks are not in ../shared/data/oakland";
  }
  const CliRun run = runCli("eval --cv --json --components 2 " + aj + " " + ap + " --map " + map);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  ASSERT_EQ(summary["folds"].size(), 2U);
  EXPECT_EQ(summary["folds"][1]["held_out"], ap);
  const std::size_t points = summary["folds"][0]["points"].get<std::size_t>() +
                             summary["folds"][1]["points"].get<std::size_t>();
  EXPECT_EQ(summary["overall"]["points"].get<std::size_t>(), points);
  EXPECT_GT(summary["overall"]["macro_f1"].get<double>(), 0.5);
  EXPECT_NE(runCli("eval --cv " + aj + " " + ap + " --map " + map + " --model x.json")
                .err.find("--cv trains its own model"),
            std::string::npos);
  EXPECT_NE(runCli("eval " + aj + " --map " + map + " --components 2").err.find("give --cv"),
            std::string::npos);
  const CliRun one = runCli("eval --cv --json " + aj + " --map " + map);
  EXPECT_EQ(one.exitCode, 1);
  EXPECT_NE(one.err.find("at least two labelled blocks, got 1"), std::string::npos) << one.err;
  EXPECT_EQ(one.out, "") << "no scores for one block";
  // A fixed protocol: trained on aj once, ap scored; the same points as aj's fold above.
  const CliRun fixed =
      runCli("eval --cv --json --components 2 --train " + aj + " " + ap + " --map " + map);
  ASSERT_EQ(fixed.exitCode, 0) << fixed.err;
  const nlohmann::json once = nlohmann::json::parse(fixed.out);
  EXPECT_EQ(once["cv"], "trained on " + aj);
  ASSERT_EQ(once["folds"].size(), 1U);
  EXPECT_EQ(once["folds"][0]["points"], summary["folds"][1]["points"]);
  EXPECT_EQ(once["folds"][0]["macro_f1"], summary["folds"][1]["macro_f1"])
      << "holding ap out of {aj, ap} is training on aj";
}

TEST(Cli, AForestTrainedToAFileScoresAsTheForestTrainedInEval) {
  const std::string map = lidarscope::test::sharedFile("oakland/classes.csv");
  const std::string an = lidarscope::test::sharedFile("oakland/oakland_part3_an.xyz_label_conf");
  const std::string ap = lidarscope::test::sharedFile("oakland/oakland_part3_ap.xyz_label_conf");
  if (map.empty() || an.empty() || ap.empty()) {
    GTEST_SKIP() << "the Oakland blocks are not in ../shared/data/oakland";
  }
  const std::string dir = lidarscope::test::makeTempDir();
  const std::string fit = " --classifier forest --trees 12 --radii 0.2,0.8 --map " + map;
  const CliRun train = runCli("train --json " + an + " --out " + dir + "/forest.json" + fit);
  ASSERT_EQ(train.exitCode, 0) << train.err;
  const nlohmann::json trained = nlohmann::json::parse(train.out);
  EXPECT_EQ(trained["kind"], "forest");
  EXPECT_EQ(trained["radii"], nlohmann::json::array({0.2, 0.8}));
  EXPECT_NE(trained["features"].dump().find("height_above_ground"), std::string::npos);
  // The file's forest and the one eval grows on the same block score ap alike, point for point.
  const CliRun scored =
      runCli("eval --json " + ap + " --model " + dir + "/forest.json --map " + map);
  ASSERT_EQ(scored.exitCode, 0) << scored.err;
  const CliRun inEval = runCli("eval --cv --json --train " + an + " " + ap + fit);
  ASSERT_EQ(inEval.exitCode, 0) << inEval.err;
  const nlohmann::json fromFile = nlohmann::json::parse(scored.out);
  const nlohmann::json fold = nlohmann::json::parse(inEval.out)["folds"][0];
  EXPECT_EQ(fromFile["confusion"]["counts"],
            nlohmann::json::parse(inEval.out)["overall"]["confusion"]["counts"]);
  EXPECT_EQ(fromFile["macro_f1"], fold["macro_f1"]);
  EXPECT_GT(fromFile["macro_f1"].get<double>(), 0.6);
  EXPECT_NE(fromFile["classifier"].get<std::string>().find("random forest, 12 trees at 0.2/0.8 m"),
            std::string::npos);
  // classify writes its classes; the mixtures' flags are refused with it.
  const CliRun classified =
      runCli("classify --json " + ap + " " + dir + "/ap.pcd --model " + dir + "/forest.json");
  ASSERT_EQ(classified.exitCode, 0) << classified.err;
  EXPECT_EQ(nlohmann::json::parse(classified.out)["radius"], 0.2);
  EXPECT_NE(
      runCli("classify " + ap + " " + dir + "/x.pcd --decision ml --model " + dir + "/forest.json")
          .err.find("a forest model has none"),
      std::string::npos);
  EXPECT_NE(runCli("train " + an + " --out " + dir + "/m.json --radii 0.2,0.4 --map " + map)
                .err.find("add --classifier forest"),
            std::string::npos);
  EXPECT_NE(runCli("train " + an + " --out " + dir + "/m.json --components 2" + fit)
                .err.find("--components shapes the mixtures"),
            std::string::npos);
  EXPECT_NE(runCli("train " + an + " --out " + dir + "/m.json --max-depth 4 --map " + map)
                .err.find("--max-depth shapes the forest"),
            std::string::npos);
  // The growing options: the forest's defaults unless given, and given, what the trees obey.
  const auto defaults = lidarscope::core::ForestModel::load(dir + "/forest.json");
  EXPECT_EQ(defaults.options.maxDepth, lidarscope::core::ForestOptions{}.maxDepth);
  EXPECT_EQ(defaults.options.maxSamplesPerClass,
            lidarscope::core::ForestOptions{}.maxSamplesPerClass);
  const CliRun shallow =
      runCli("train " + an + " --out " + dir +
             "/shallow.json --max-depth 4 --min-leaf 20 --max-samples 3000" + fit);
  ASSERT_EQ(shallow.exitCode, 0) << shallow.err;
  const auto grown = lidarscope::core::ForestModel::load(dir + "/shallow.json");
  EXPECT_EQ(grown.options.maxDepth, 4);
  EXPECT_EQ(grown.options.minSamplesLeaf, 20);
  EXPECT_EQ(grown.options.maxSamplesPerClass, 3000U);
  const auto& nodes = grown.forest.nodes();
  const auto& roots = grown.forest.roots();
  std::vector<int> depth(nodes.size(), 0);
  int deepest = 0;
  for (std::size_t t = 0; t < roots.size(); ++t) {
    const std::size_t end = t + 1 < roots.size() ? roots[t + 1] : nodes.size();
    for (std::size_t n = roots[t]; n < end; ++n) {
      if (nodes[n].feature != lidarscope::core::ForestNode::kLeaf) {
        depth[n + 1] = depth[nodes[n].right] = depth[n] + 1;
      }
      deepest = std::max(deepest, depth[n]);
    }
  }
  EXPECT_EQ(deepest, 4) << "no path longer than --max-depth, and 3000 samples fill it";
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

TEST(Cli, RenderIsListedAndRunByTheRendererBesideTheCli) {
  EXPECT_NE(runCli("--help").out.find("render"), std::string::npos);
  const std::string dir = lidarscope::test::makeTempDir();
  const CliRun missing = runCli("render /nonexistent/cloud.pcd --out " + dir + "/x.png");
  EXPECT_EQ(missing.exitCode, 1);
#ifdef LIDARSCOPE_CLI_HAS_RENDER
  // lidarscope-render took over the process: the same one-line error as every command.
  EXPECT_EQ(
      missing.err,
      "lidarscope-cli render: /nonexistent/cloud.pcd: cannot open: No such file or directory\n");
#else
  EXPECT_NE(missing.err.find("cannot run"), std::string::npos) << missing.err;
#endif
  EXPECT_FALSE(std::ifstream(dir + "/x.png").good());
}

#ifdef LIDARSCOPE_CLI_HAS_RENDER
TEST(Cli, RenderWithoutADisplayFailsWithOneLineInsteadOfAborting) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/in.pcd",
                                   lidarscope::test::flatGround(500, 2, 2, 0.01, 44));
  const CliRun run = runCli("render " + dir + "/in.pcd --out " + dir + "/x.png", "env -u DISPLAY ");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_EQ(run.err,
            "lidarscope-cli render: no X display: DISPLAY is unset (VTK draws through X; on a "
            "server run under xvfb-run -a)\n");
  EXPECT_FALSE(std::ifstream(dir + "/x.png").good());
  // A colour range upside down is refused before anything is read or drawn.
  const CliRun range = runCli("render " + dir + "/in.pcd --out " + dir + "/x.png --range 5 1");
  EXPECT_EQ(range.exitCode, 1);
  EXPECT_NE(range.err.find("--range needs LOW < HIGH, got 5"), std::string::npos) << range.err;
  EXPECT_NE(runCli("render " + dir + "/in.pcd --out " + dir + "/x.png --palette jet").exitCode, 0);
}
#endif

TEST(Cli, FailuresExitNonZeroWithOneLineNamingTheFile) {
  const CliRun missing = runCli("info /nonexistent/cloud.pcd");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_EQ(
      missing.err,
      "lidarscope-cli info: /nonexistent/cloud.pcd: cannot open: No such file or directory\n");
  const std::string dir = lidarscope::test::makeTempDir();
  std::ofstream(dir + "/bad.xyz") << "1 2 3\n4 five 6\n";
  const CliRun bad = runCli("convert " + dir + "/bad.xyz " + dir + "/out.ply");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("bad.xyz: line 2, column 2: 'five' is not a number"), std::string::npos)
      << bad.err;
  std::ifstream out(dir + "/out.ply");
  EXPECT_FALSE(out.good()) << "no output after a failed read";
  EXPECT_NE(runCli("frobnicate").exitCode, 0);
  EXPECT_NE(runCli("info").exitCode, 0);
}

}  // namespace

namespace {

TEST(Cli, APointOutsideTheGridsRangeIsAnErrorNamingTheFile) {
  // 200 km apart: beyond +-2^20 voxels of 0.1 m from the cloud's origin.
  const std::string dir = lidarscope::test::makeTempDir();
  std::ofstream(dir + "/far.xyz") << "0 0 0\n0.1 0 0\n200000 0 0\n";
  const CliRun run = runCli("features " + dir + "/far.xyz " + dir + "/out.ply");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("features: " + dir + "/far.xyz: point at"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("outside the voxel grid's range"), std::string::npos) << run.err;
}

TEST(Cli, OutputsFollowSymlinksAndLeaveWriteProtectedFilesUnlessForced) {
  const std::string dir = lidarscope::test::makeTempDir();
  std::ofstream(dir + "/in.xyz") << "0 0 0\n1 0 0\n0 1 0\n";
  std::ofstream(dir + "/target.xyz") << "old\n";
  ASSERT_EQ(::symlink("target.xyz", (dir + "/link.xyz").c_str()), 0);
  CliRun run = runCli("convert " + dir + "/in.xyz " + dir + "/link.xyz");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  struct stat status {};
  ASSERT_EQ(::lstat((dir + "/link.xyz").c_str(), &status), 0);
  EXPECT_TRUE(S_ISLNK(status.st_mode)) << "the user's link stays a link";
  EXPECT_EQ(lidarscope::core::io::readCloud(dir + "/target.xyz").cloud.size(), 3U);

  std::ofstream(dir + "/kept.xyz") << "old\n";
  ASSERT_EQ(::chmod((dir + "/kept.xyz").c_str(), 0444), 0);
  run = runCli("convert " + dir + "/in.xyz " + dir + "/kept.xyz");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("kept.xyz: is write-protected: not replaced"), std::string::npos)
      << run.err;
  std::ifstream kept(dir + "/kept.xyz");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "old\n");
  run = runCli("convert " + dir + "/in.xyz " + dir + "/kept.xyz --force");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(lidarscope::core::io::readCloud(dir + "/kept.xyz").cloud.size(), 3U);
}

TEST(Cli, InterruptedCommandsExit130WithinASecondAndWriteNothing) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/big.las",
                                   lidarscope::test::flatGround(2000000, 60, 60, 0.02, 43));
  // SIGINT 0.3 s in (reading or computing), then SIGKILL 1 s later if the CLI has not stopped.
  const auto start = std::chrono::steady_clock::now();
  const CliRun run = runCli("features " + dir + "/big.las " + dir + "/out.las",
                            "timeout --preserve-status -s INT -k 1 0.3 ");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.exitCode, 130) << run.err;
  EXPECT_NE(run.err.find("cancelled; no output written"), std::string::npos) << run.err;
  EXPECT_LT(seconds, 1.3);
  EXPECT_FALSE(std::ifstream(dir + "/out.las").good());
}

TEST(Cli, InfoSaysWhenAFirstLineWasTakenForColumnNames) {
  const std::string dir = lidarscope::test::makeTempDir();
  std::ofstream(dir + "/named.txt") << "X Y Z amplitude\n1 2 3 4\n";
  const CliRun run = runCli("info " + dir + "/named.txt");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("note     line 1 taken as column names (x y z amplitude)"),
            std::string::npos)
      << run.out;
}

TEST(Cli, FeaturesWritesPerPointFieldsAndTimings) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/ground.pcd",
                                   lidarscope::test::flatGround(20000, 4, 4, 0.01, 44));
  const CliRun run =
      runCli("features --json --radius 0.3 " + dir + "/ground.pcd " + dir + "/out.ply");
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

TEST(Cli, DroppedNonFinitePointsAreReportedByEveryReadingCommand) {
  const std::string dir = lidarscope::test::makeTempDir();
  {
    std::ofstream text(dir + "/nan.xyz");
    text << "0 0 0\nnan 1 2\n0.05 0.02 0.01\n0.03 0.01 inf\n";
  }
  for (const std::string command : {"features", "classify --allow-mismatch", "scales"}) {
    const CliRun run = runCli(command + " " + dir + "/nan.xyz " + dir + "/out.ply");
    EXPECT_NE(run.err.find("warning: " + dir +
                           "/nan.xyz: dropped 2 points with NaN or infinite coordinates"),
              std::string::npos)
        << command << ": " << run.err;
  }
  const CliRun reject =
      runCli("features --non-finite reject " + dir + "/nan.xyz " + dir + "/reject.ply");
  EXPECT_EQ(reject.exitCode, 1);
  EXPECT_NE(reject.err.find("point 1: non-finite coordinate"), std::string::npos) << reject.err;
}

TEST(Cli, FeaturesRefusesBadParametersBeforeReading) {
  const CliRun radius = runCli("features --radius -1 /nonexistent.pcd /tmp/x.ply");
  EXPECT_EQ(radius.exitCode, 2);
  EXPECT_NE(radius.err.find("--radius: must be a number > 0"), std::string::npos) << radius.err;
  for (const char* option : {"--radius 0", "--voxel 0", "--min-support -5"}) {
    const CliRun bad = runCli(std::string("features ") + option + " /nonexistent.pcd /tmp/x.ply");
    EXPECT_EQ(bad.exitCode, 2) << option;
    EXPECT_NE(bad.err.find(std::string(option).substr(0, std::string(option).find(' '))),
              std::string::npos)
        << bad.err;
  }
  // A radius too large for the voxel grid is refused at every size (3e9 once wrapped to k = 3),
  // and one under half a voxel too, each before the input is read: a usage error (exit 2)
  // naming the option as typed, for features, classify and bench-support alike.
  for (const char* huge : {"2.2e8", "3e9", "1e10", "1e300"}) {
    const CliRun bad =
        runCli(std::string("features --radius ") + huge + " /nonexistent.pcd /tmp/x.ply");
    EXPECT_EQ(bad.exitCode, 2) << huge;
    EXPECT_NE(bad.err.find(std::string("--radius ") + huge + ": "), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("at most 127 voxels"), std::string::npos) << bad.err;
  }
  const CliRun tiny = runCli("features --radius 1e-9 /nonexistent.pcd /tmp/x.ply");
  EXPECT_EQ(tiny.exitCode, 2);
  EXPECT_NE(tiny.err.find("--radius 1e-9: "), std::string::npos) << tiny.err;
  EXPECT_NE(tiny.err.find("under half a voxel"), std::string::npos) << tiny.err;
  const CliRun classify = runCli("classify --radius 3e9 /nonexistent.pcd /tmp/x.ply");
  EXPECT_EQ(classify.exitCode, 2) << classify.err;
  for (const char* radii : {"3e9", "0.2,abc", "0.2,1e-9"}) {
    const CliRun bench =
        runCli(std::string("bench-support /nonexistent.pcd --out /tmp/x.csv --radii ") + radii);
    EXPECT_EQ(bench.exitCode, 2) << radii;
    EXPECT_NE(bench.err.find(std::string("--radii ") + radii + ": "), std::string::npos)
        << bench.err;
  }
  const CliRun minimum = runCli("features --min-support 2 /nonexistent.pcd /tmp/x.ply");
  EXPECT_EQ(minimum.exitCode, 2);
  EXPECT_NE(minimum.err.find("--min-support 2: "), std::string::npos) << minimum.err;
  const CliRun method = runCli("features --method quick a.pcd b.ply");
  EXPECT_NE(method.exitCode, 0);
  const CliRun spherical = runCli("features --spherical --method fast a.pcd b.ply");
  EXPECT_NE(spherical.err.find("direct method only"), std::string::npos) << spherical.err;
}

TEST(Cli, AnOptionOutOfRangeIsOneLineNamingTheOptionAndTheRule) {
  // CLI11's own range checks printed the range up to the largest double, over two lines, with
  // exit code 105.
  for (const auto& [arguments, expected] :
       {std::pair{"playback a.pcd --rate -1", "--rate: must be a number >= 0, got '-1'"},
        std::pair{"playback a.pcd --chunk 0", "--chunk: must be a number > 0, got '0'"},
        std::pair{"features a.pcd b.ply --threads x",
                  "--threads: must be a number >= 0, got 'x'"}}) {
    const CliRun run = runCli(arguments);
    EXPECT_EQ(run.exitCode, 2) << arguments;
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_LT(run.err.size(), 200U) << run.err;
  }
  const CliRun help = runCli("playback --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--rate"), std::string::npos);
}

TEST(Cli, BenchSupportWritesTheContractCsv) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/g.pcd",
                                   lidarscope::test::flatGround(5000, 3, 3, 0.01, 45));
  const CliRun run = runCli("bench-support " + dir +
                            "/g.pcd --radii 0.1,0.2 --methods direct,default,fast --out " + dir +
                            "/t.csv --histograms " + dir + "/h.csv --json");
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

// Writes ball (code 1), segment (2), square (3) clouds with labels, and a map naming them.
std::string writeLabelledScene(const std::string& dir) {
  using lidarscope::core::ScalarType;
  const auto write = [&dir](lidarscope::core::PointCloud cloud, std::int32_t code,
                            const std::string& name) {
    auto* label = cloud.fieldOrAdd("label", ScalarType::Int32).data<std::int32_t>();
    std::fill(label, label + cloud.size(), code);
    lidarscope::core::io::writeCloud(dir + "/" + name, cloud);
  };
  write(lidarscope::test::uniformBall(30000, 1.0, 46), 1, "ball.ply");
  write(lidarscope::test::noisySegment(20000, 4.0, 0.01, 47), 2, "segment.ply");
  write(lidarscope::test::noisySquare(20000, 0.005, 48), 3, "square.ply");
  std::ofstream(dir + "/map.csv") << "code,geometric\n1,scatter\n2,linear\n3,surface\n";
  return dir + "/ball.ply " + dir + "/segment.ply " + dir + "/square.ply";
}

TEST(Cli, TrainClassifyEvalRoundTrip) {
  const std::string dir = lidarscope::test::makeTempDir();
  const std::string scene = writeLabelledScene(dir);
  const CliRun train = runCli("train --json --radius 0.3 --map " + dir + "/map.csv --out " + dir +
                              "/m.json " + scene);
  ASSERT_EQ(train.exitCode, 0) << train.err;
  const auto trained = nlohmann::json::parse(train.out);
  EXPECT_EQ(trained["classes"].size(), 3U);
  EXPECT_GT(trained["samples"].get<int>(), 1000);

  const CliRun classify =
      runCli("classify --json --group --components-out " + dir + "/c.csv --model " + dir +
             "/m.json " + dir + "/segment.ply " + dir + "/out.pcd");
  ASSERT_EQ(classify.exitCode, 0) << classify.err;
  const auto classified = nlohmann::json::parse(classify.out);
  EXPECT_EQ(classified["radius"], 0.3) << "the model's radius applies when none is given";
  EXPECT_GT(classified["classes"]["linear"].get<int>(), 15000);
  const auto cloud = lidarscope::core::io::readCloud(dir + "/out.pcd").cloud;
  for (const char* field : {"class", "confidence", "component", "linearity", "label"}) {
    EXPECT_NE(cloud.findField(field), nullptr) << field;
  }
  // The segment is one linear component along x, about 4 m long.
  std::ifstream components(dir + "/c.csv");
  std::string header;
  std::string first;
  std::getline(components, header);
  std::getline(components, first);
  EXPECT_EQ(header, "id,class,voxels,points,min_x,min_y,min_z,max_x,max_y,max_z,dir_x,dir_y,dir_z");
  std::vector<std::string> cells;
  std::stringstream row(first);
  for (std::string cell; std::getline(row, cell, ',');) {
    cells.push_back(cell);
  }
  ASSERT_EQ(cells.size(), 13U) << first;
  EXPECT_EQ(cells[1], "linear");
  EXPECT_NEAR(std::stod(cells[7]) - std::stod(cells[4]), 4.0, 0.3);
  EXPECT_GT(std::fabs(std::stod(cells[10])), 0.99);

  const CliRun eval =
      runCli("eval --json --model " + dir + "/m.json --map " + dir + "/map.csv " + scene);
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const auto scores = nlohmann::json::parse(eval.out);
  EXPECT_GT(scores["macro_f1"].get<double>(), 0.8);
  EXPECT_EQ(scores["points"], 70000);
  for (const char* name : {"scatter", "linear", "surface"}) {
    EXPECT_TRUE(scores["per_class"][name].contains("f1")) << name;
  }
  EXPECT_EQ(scores["confusion"]["columns"].back(), "unknown");
}

TEST(Cli, ModelUsedAtOtherSettingsIsRefusedOrWarned) {
  const std::string dir = lidarscope::test::makeTempDir();
  const std::string scene = writeLabelledScene(dir);
  ASSERT_EQ(runCli("train --radius 0.3 --map " + dir + "/map.csv --out " + dir + "/m.json " + scene)
                .exitCode,
            0);
  const CliRun refused = runCli("classify --radius 0.5 --model " + dir + "/m.json " + dir +
                                "/ball.ply " + dir + "/o.ply");
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.err.find("radius 0.5 m, model trained at 0.3 m"), std::string::npos)
      << refused.err;
  std::ifstream none(dir + "/o.ply");
  EXPECT_FALSE(none.good()) << "nothing written";
  const CliRun warned = runCli("classify --allow-mismatch --radius 0.5 --model " + dir +
                               "/m.json " + dir + "/ball.ply " + dir + "/o.ply");
  EXPECT_EQ(warned.exitCode, 0) << warned.err;
  EXPECT_NE(warned.err.find("warning"), std::string::npos);
}

TEST(Cli, ClassifyWorksOutOfTheBoxWithTheBundledModel) {
  const std::string dir = lidarscope::test::makeTempDir();
  writeLabelledScene(dir);
  const CliRun run = runCli("classify --json " + dir + "/square.ply " + dir + "/o.ply");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_NE(json["classifier"].get<std::string>().find("oakland_geometric_forest.json"),
            std::string::npos);
  EXPECT_GT(json["classes"]["surface"].get<int>(), 15000) << "a flat square is surface";
  const CliRun thresholds =
      runCli("classify --thresholds 0.6,2 " + dir + "/square.ply " + dir + "/p.ply");
  EXPECT_NE(thresholds.exitCode, 0);
  EXPECT_NE(thresholds.err.find("surface threshold must be in [0, 1]"), std::string::npos)
      << thresholds.err;
}

TEST(Cli, ComputedFieldsNeverShadowTheFilesOwn) {
  // Oakland's files carry their labelling's own `confidence`: classify keeps it and writes the
  // classifier's beside it, in the text, PLY and LAS writers alike.
  const std::string sample =
      lidarscope::test::sharedFile("oakland/oakland_part3_am.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(sample);
  const std::string dir = lidarscope::test::makeTempDir();
  const lidarscope::core::PointCloud input = lidarscope::core::io::readCloud(sample).cloud;
  for (const char* extension : {"ply", "las", "xyz"}) {
    const std::string out = dir + "/classified." + extension;
    ASSERT_EQ(runCli("classify " + sample + " " + out).exitCode, 0) << extension;
    const lidarscope::core::PointCloud written = lidarscope::core::io::readCloud(out).cloud;
    ASSERT_NE(written.findField("lidarscope_confidence"), nullptr) << extension;
    ASSERT_NE(written.findField("confidence"), nullptr) << extension;
    EXPECT_EQ(written.field("confidence"), input.field("confidence"))
        << extension << ": the file's confidence was overwritten";
    EXPECT_NE(written.field("lidarscope_confidence"), input.field("confidence"));
    EXPECT_NE(written.findField("class"), nullptr) << "no collision, no rename";
  }
}

TEST(Cli, ScoringACloudWithoutLabelsNamesTheFile) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/plain.ply",
                                   lidarscope::test::flatGround(2000, 2, 2, 0.01, 49));
  writeLabelledScene(dir);
  const CliRun run = runCli("eval --map " + dir + "/map.csv " + dir + "/plain.ply");
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find(dir + "/plain.ply: no 'label' field"), std::string::npos) << run.err;
}

}  // namespace

namespace {

TEST(Cli, SyntheticScalesAndScaleEvalFollowTheContract) {
  const std::string dir = lidarscope::test::makeTempDir();
  const CliRun made =
      runCli("synthetic crease " + dir + "/crease.ply --points 2000 --noise 0.02 --json");
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_EQ(nlohmann::json::parse(made.out)["points"], 2000);

  const CliRun scales = runCli("scales --json --noise 0.02 --trace 0,7 --trace-out " + dir +
                               "/trace.csv " + dir + "/crease.ply " + dir + "/scales.ply");
  ASSERT_EQ(scales.exitCode, 0) << scales.err;
  const auto summary = nlohmann::json::parse(scales.out);
  EXPECT_EQ(summary["points"], 2000);
  EXPECT_TRUE(summary.contains("total_s"));
  EXPECT_GT(summary["converged_fraction"].get<double>(), 0.99);
  const auto cloud = lidarscope::core::io::readCloud(dir + "/scales.ply").cloud;
  for (const char* field :
       {"scale_radius", "scale_k", "scale_iterations", "curvature", "density", "planarity"}) {
    EXPECT_NE(cloud.findField(field), nullptr) << field;
  }
  std::ifstream trace(dir + "/trace.csv");
  std::string header;
  std::getline(trace, header);
  EXPECT_EQ(header, "point,iteration,k,curvature,density,optimal_radius,target_k");
  std::string first;
  std::getline(trace, first);
  EXPECT_EQ(first.rfind("0,1,15,", 0), 0U) << first;  // point 0, iteration 1 starts at k0 = 15

  const CliRun eval =
      runCli("scale-eval --json --noise 0.02 --select mitra,eigenentropy --fixed 0.3 " + dir +
             "/crease.ply");
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const auto results = nlohmann::json::parse(eval.out)["results"];
  for (const char* method : {"mitra", "eigenentropy", "fixed:0.3"}) {
    ASSERT_TRUE(results.contains(method)) << method;
    const double mean = results[method]["mean_deg"];
    EXPECT_GT(mean, 0.0);
    EXPECT_LT(mean, 30.0) << method;
    EXPECT_TRUE(results[method].contains("median_deg"));
  }
}

TEST(Cli, ScaleCommandsNameWhatIsWrong) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/ground.pcd",
                                   lidarscope::test::flatGround(500, 2, 2, 0.01, 45));
  const CliRun noTruth = runCli("scale-eval " + dir + "/ground.pcd");
  EXPECT_EQ(noTruth.exitCode, 1);
  EXPECT_NE(noTruth.err.find("ground-truth normals"), std::string::npos) << noTruth.err;
  const CliRun gamma = runCli("scales --gamma 0 /nonexistent.pcd " + dir + "/out.ply");
  EXPECT_EQ(gamma.exitCode, 1);
  EXPECT_NE(gamma.err.find("gamma"), std::string::npos) << gamma.err;
  const CliRun origin = runCli("scales --origin 1,2 " + dir + "/ground.pcd " + dir + "/out.ply");
  EXPECT_NE(origin.err.find("--origin '1,2' is not X,Y,Z"), std::string::npos) << origin.err;
  const CliRun traceOnly = runCli("scales --trace 3 " + dir + "/ground.pcd " + dir + "/out.ply");
  EXPECT_NE(traceOnly.err.find("--trace needs --trace-out"), std::string::npos) << traceOnly.err;
  std::ifstream written(dir + "/out.ply");
  EXPECT_FALSE(written.good()) << "no output after an error";
}

}  // namespace

namespace {

TEST(Cli, VariableScaleModelsAndTheBaselineComparison) {
  const std::string dir = lidarscope::test::makeTempDir();
  const std::string scene = writeLabelledScene(dir);
  ASSERT_EQ(
      runCli("train --radius 0.3 --map " + dir + "/map.csv --out " + dir + "/voxel.json " + scene)
          .exitCode,
      0);
  const CliRun train = runCli("train --scales mitra --noise 0.01 --map " + dir + "/map.csv --out " +
                              dir + "/mitra.json " + scene);
  ASSERT_EQ(train.exitCode, 0) << train.err;
  std::ifstream model(dir + "/mitra.json");
  const auto saved = nlohmann::json::parse(model);
  EXPECT_EQ(saved["scale_selection"]["method"], "mitra");
  EXPECT_EQ(saved["scale_selection"]["sensor_noise"], 0.01);
  EXPECT_EQ(saved["scale_selection"]["refine"],
            false);  // classes: the iteration's k unless --refine
  ASSERT_EQ(runCli("train --scales mitra --refine --noise 0.01 --map " + dir + "/map.csv --out " +
                   dir + "/refined.json " + scene)
                .exitCode,
            0);
  std::ifstream refinedModel(dir + "/refined.json");
  EXPECT_EQ(nlohmann::json::parse(refinedModel)["scale_selection"]["refine"], true);
  const CliRun stray =
      runCli("train --refine --map " + dir + "/map.csv --out " + dir + "/stray.json " + scene);
  EXPECT_NE(stray.exitCode, 0);
  EXPECT_NE(stray.err.find("--refine refines the mitra scale selection"), std::string::npos)
      << stray.err;

  const CliRun eval = runCli("eval --json --model " + dir + "/mitra.json --baseline " + dir +
                             "/voxel.json --map " + dir + "/map.csv " + scene);
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const auto scores = nlohmann::json::parse(eval.out);
  EXPECT_GT(scores["macro_f1"].get<double>(), 0.7);
  const auto& baseline = scores["baseline"];
  const double wrong = baseline["baseline_wrong"];
  const double thisWrong =
      (1.0 - scores["accuracy"].get<double>()) * scores["points"].get<double>();
  EXPECT_LE(baseline["fixed"].get<double>(), wrong);
  // Errors move between the two: this one's = the baseline's - fixed + broken.
  EXPECT_NEAR(thisWrong, wrong - baseline["fixed"].get<double>() + baseline["broken"].get<double>(),
              1e-6);
  if (wrong > 0) {
    EXPECT_NEAR(baseline["fixed_fraction"].get<double>(), baseline["fixed"].get<double>() / wrong,
                1e-12);
  }
  EXPECT_NEAR(1.0 - baseline["accuracy"].get<double>(), wrong / scores["points"].get<double>(),
              1e-9);

  // classify uses the model's per-point scales; grouping (a voxel notion) is refused.
  const CliRun classify = runCli("classify --json --model " + dir + "/mitra.json " + dir +
                                 "/segment.ply " + dir + "/segment_classes.ply");
  ASSERT_EQ(classify.exitCode, 0) << classify.err;
  EXPECT_GT(nlohmann::json::parse(classify.out)["classes"]["linear"].get<int>(), 15000);
  const auto classified = lidarscope::core::io::readCloud(dir + "/segment_classes.ply").cloud;
  EXPECT_NE(classified.findField("scale_radius"), nullptr);
  EXPECT_NE(classified.findField("class"), nullptr);
  const CliRun grouped = runCli("classify --group --model " + dir + "/mitra.json " + dir +
                                "/segment.ply " + dir + "/g.ply");
  EXPECT_NE(grouped.err.find("--group needs voxel features"), std::string::npos) << grouped.err;

  // Against itself nothing is fixed or broken.
  const CliRun self = runCli("eval --json --model " + dir + "/mitra.json --baseline " + dir +
                             "/mitra.json --map " + dir + "/map.csv " + scene);
  ASSERT_EQ(self.exitCode, 0) << self.err;
  const auto same = nlohmann::json::parse(self.out)["baseline"];
  EXPECT_EQ(same["fixed"], 0);
  EXPECT_EQ(same["broken"], 0);
}

}  // namespace

namespace {

TEST(Cli, NdtCellsAndTheEvaluationFollowTheContract) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/ground.pcd",
                                   lidarscope::test::flatGround(8000, 10, 10, 0.01, 51));
  const CliRun cells =
      runCli("ndt --json --variant octree --cell 0.5 " + dir + "/ground.pcd " + dir + "/cells.csv");
  ASSERT_EQ(cells.exitCode, 0) << cells.err;
  const auto summary = nlohmann::json::parse(cells.out);
  EXPECT_GT(summary["cells"].get<int>(), 100);
  EXPECT_EQ(summary["classes"]["horizontal"], summary["cells"]) << "flat ground: every cell green";
  std::ifstream csv(dir + "/cells.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("x,y,z,points,class,cell_size,l0,l1,l2,", 0), 0U) << header;

  const CliRun eval = runCli("ndt-eval --json --origin 0,0,2 --cells 0.5,1 --folds 3 --out " + dir +
                             "/curves " + dir + "/ground.pcd");
  ASSERT_EQ(eval.exitCode, 0) << eval.err;
  const auto models = nlohmann::json::parse(eval.out)["models"];
  for (const char* model : {"ndt-grid", "ndt-octree", "ndt-interp", "octomap"}) {
    for (const char* cell : {"0.5", "1"}) {
      ASSERT_TRUE(models[model].contains(cell)) << model << " " << cell;
      for (const char* key : {"auc", "accuracy", "precision", "build_s"}) {
        EXPECT_TRUE(models[model][cell].contains(key)) << key;
      }
    }
  }
  for (const char* file : {"roc.csv", "accuracy.csv", "precision.csv"}) {
    std::ifstream in(dir + "/curves/" + file);
    EXPECT_TRUE(in.good()) << file;
  }
  const CliRun noOrigin = runCli("ndt-eval " + dir + "/ground.xyz");
  EXPECT_NE(noOrigin.exitCode, 0);
  lidarscope::core::io::writeCloud(dir + "/ground.ply",
                                   lidarscope::test::flatGround(100, 2, 2, 0.01, 52));
  const CliRun unknownOrigin = runCli("ndt-eval " + dir + "/ground.ply");
  EXPECT_NE(unknownOrigin.err.find("give --origin"), std::string::npos) << unknownOrigin.err;
}

}  // namespace

namespace {

TEST(Cli, PlaybackReportsLatencyPerVoxel) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/ground.pcd",
                                   lidarscope::test::flatGround(5000, 6, 6, 0.01, 71));
  const CliRun run = runCli("playback --json --rate 50000 --chunk 500 --out " + dir +
                            "/times.csv " + dir + "/ground.pcd");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  for (const char* key : {"points", "voxels", "t50_ms", "t90_ms", "wall_s", "sustainable_rate"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["points"], 5000);
  EXPECT_LE(summary["t50_ms"].get<double>(), summary["t90_ms"].get<double>());
  std::ifstream csv(dir + "/times.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "voxel,created_s,first_classified_s,last_classified_s,latency_ms");
  const CliRun bad = runCli("playback --rate -5 " + dir + "/ground.pcd");
  EXPECT_NE(bad.exitCode, 0);
  const CliRun two = runCli("playback " + dir + "/ground.pcd " + dir + "/ground.pcd");
  EXPECT_NE(two.exitCode, 0) << "several clouds need --frame-rate";
  EXPECT_NE(two.err.find("--frame-rate"), std::string::npos) << two.err;
  // --method names the streaming method on a cloud (issue 8's `playback IN --rate R --method M`).
  const CliRun direct =
      runCli("playback --json --rate 50000 --method direct " + dir + "/ground.pcd");
  ASSERT_EQ(direct.exitCode, 0) << direct.err;
  EXPECT_EQ(nlohmann::json::parse(direct.out)["streaming"], "direct");
  const CliRun both = runCli("playback --method direct --streaming fast " + dir + "/ground.pcd");
  EXPECT_NE(both.exitCode, 0);
  EXPECT_NE(both.err.find("disagree"), std::string::npos) << both.err;
}

TEST(Cli, PlaybackRepeatsWarmInTheSameEngine) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/ground.pcd",
                                   lidarscope::test::flatGround(4000, 6, 6, 0.01, 74));
  const CliRun run =
      runCli("playback --json --rate 0 --chunk 500 --repeat 3 " + dir + "/ground.pcd");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  ASSERT_TRUE(summary.contains("warm"));
  EXPECT_EQ(summary["warm"]["runs"], 2);
  EXPECT_GT(summary["warm"]["compute_s"].get<double>(), 0.0);
  EXPECT_EQ(summary["voxels"],
            nlohmann::json::parse(
                runCli("playback --json --rate 0 " + dir + "/ground.pcd").out)["voxels"]);
  const CliRun cold = runCli("playback --cold " + dir + "/ground.pcd");
  EXPECT_NE(cold.exitCode, 0);
  EXPECT_NE(cold.err.find("--cold"), std::string::npos) << cold.err;
  const CliRun searchRepeat = runCli("playback --find-rate --repeat 2 " + dir + "/ground.pcd");
  EXPECT_NE(searchRepeat.exitCode, 0);
  EXPECT_NE(searchRepeat.err.find("--repeat"), std::string::npos) << searchRepeat.err;
  const CliRun coldSearch =
      runCli("playback --json --find-rate --cold --chunk 200 " + dir + "/ground.pcd");
  ASSERT_EQ(coldSearch.exitCode, 0) << coldSearch.err;
  EXPECT_EQ(nlohmann::json::parse(coldSearch.out)["engine"], "cold");
}

TEST(Cli, PlaybackFindsTheHighestSustainableRate) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/ground.pcd",
                                   lidarscope::test::flatGround(3000, 5, 5, 0.01, 73));
  const CliRun run = runCli("playback --json --find-rate --chunk 200 " + dir + "/ground.pcd");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  const double rate = summary["sustainable_rate"].get<double>();
  // How fast this machine is at the moment is not for a test to say; what the command reports is:
  // the probes start at 100,000 points/s, and the rate is a bounded probe's (0 when none was).
  ASSERT_FALSE(summary["probes"].empty());
  EXPECT_EQ(summary["probes"][0]["rate"].get<double>(), 100000.0);
  bool found = rate == 0.0;
  for (const auto& probe : summary["probes"]) {
    EXPECT_TRUE(probe.contains("t90_last_quarter_ms"));
    found = found || (probe["rate"].get<double>() == rate && probe["bounded"].get<bool>());
  }
  EXPECT_TRUE(found) << "the rate reported is a bounded probe's";
  EXPECT_LT(rate, 1e9) << "at such rates the stream arrives in a few chunks: not evidence";
  const CliRun adaptive =
      runCli("playback --json --adaptive --rate 1e9 --chunk 200 " + dir + "/ground.pcd");
  ASSERT_EQ(adaptive.exitCode, 0) << adaptive.err;
  EXPECT_EQ(nlohmann::json::parse(adaptive.out)["chunks"], 2)
      << "the second chunk takes the backlog";
  const CliRun noRate = runCli("playback --adaptive --rate 0 " + dir + "/ground.pcd");
  EXPECT_NE(noRate.exitCode, 0);
  EXPECT_NE(noRate.err.find("rate"), std::string::npos) << noRate.err;
  const CliRun withOut =
      runCli("playback --find-rate --out " + dir + "/t.csv " + dir + "/ground.pcd");
  EXPECT_NE(withOut.exitCode, 0);
  EXPECT_NE(withOut.err.find("--out"), std::string::npos) << withOut.err;
}

TEST(Cli, PlaybackFrameByFrameTimesEachFrame) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::io::writeCloud(dir + "/a.pcd",
                                   lidarscope::test::flatGround(4000, 6, 6, 0.01, 72));
  lidarscope::core::io::writeCloud(dir + "/b.pcd",
                                   lidarscope::test::flatGround(6000, 6, 6, 0.01, 73));
  const CliRun run = runCli("playback --json --frame-rate 10 " + dir + "/a.pcd " + dir + "/b.pcd");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["frames"], 2);
  EXPECT_EQ(summary["points"], 10000);
  EXPECT_EQ(summary["frame_ms"].size(), 2U);
  EXPECT_GT(summary["voxels"].get<int>(), 0);
  EXPECT_LE(summary["frame_ms_median"].get<double>(), summary["frame_ms_max"].get<double>());
  EXPECT_LE(summary["late_frames"].get<int>(), 2);
}

TEST(Cli, CrsOfTheLaspyFilesSurvivesEveryCommandThatWritesLasOrLaz) {
  const std::string autzen = lidarscope::test::sharedFile("las/laspy_autzen_geo_proj.las");
  const std::string nebraska =
      lidarscope::test::sharedFile("las/laspy_file_with_both_wkt_and_geotiff_vlrs.las");
  LIDARSCOPE_REQUIRE_SHARED(nebraska);
  const std::string dir = lidarscope::test::makeTempDir();
  const auto crsOf = [](const std::string& path) {
    const CliRun run = runCli("info --json " + path);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return nlohmann::json::parse(run.out)["files"][0]["crs"];
  };
  EXPECT_EQ(crsOf(autzen), "EPSG:2994");     // the WKT's own authority
  EXPECT_EQ(crsOf(nebraska), "EPSG:32104");  // WKT without one: the GeoTIFF projected key
  for (const std::string& source : {autzen, nebraska}) {
    const auto expected = lidarscope::core::io::readCloud(source).cloud.las->records;
    const std::pair<std::string, std::string> commands[] = {
        {"convert " + source + " " + dir + "/c.laz", dir + "/c.laz"},
        {"convert " + dir + "/c.laz " + dir + "/c.las", dir + "/c.las"},
        {"features " + source + " " + dir + "/f.laz --radius 2 --voxel 0.5", dir + "/f.laz"},
        {"classify " + source + " " + dir + "/k.las --thresholds 0.6,0.4 --radius 2 --voxel 0.5",
         dir + "/k.las"},
    };
    for (const auto& [command, out] : commands) {
      SCOPED_TRACE(command);
      const CliRun run = runCli(command);
      ASSERT_EQ(run.exitCode, 0) << run.err;
      const auto written = lidarscope::core::io::readCloud(out).cloud;
      ASSERT_TRUE(written.las.has_value());
      for (const auto& record : expected) {
        EXPECT_NE(std::find(written.las->records.begin(), written.las->records.end(), record),
                  written.las->records.end())
            << record.userId << " " << record.recordId << " lost";
      }
    }
  }
}

TEST(Cli, ClassesGoIntoTheLasClassificationFieldByAMapping) {
  const std::string sample =
      std::string(LIDARSCOPE_SOURCE_DIR) + "/samples/oakland_part3_am_excerpt.xyz_label_conf";
  const std::string dir = lidarscope::test::makeTempDir();
  ASSERT_EQ(runCli("classify " + sample + " " + dir + "/a.laz").exitCode, 0);
  const CliRun mapped = runCli("classify " + sample + " " + dir +
                               "/b.las --las-classes scatter=3,surface=40 "
                               "--fields class");
  ASSERT_EQ(mapped.exitCode, 0) << mapped.err;
  const auto a = lidarscope::core::io::readCloud(dir + "/a.laz").cloud;
  const auto b = lidarscope::core::io::readCloud(dir + "/b.las").cloud;
  ASSERT_EQ(b.fields().size(), 2U)
      << "the field asked for and the classification it was mapped into";
  const auto* classA = a.field("class").data<std::uint8_t>();
  const auto* codeA = a.field("classification").data<std::uint8_t>();
  const auto* codeB = b.field("classification").data<std::uint8_t>();
  // The bundled model's classes: 0 scatter, 1 linear, 2 surface.
  const std::uint8_t defaults[] = {5, 14, 2};
  const std::uint8_t custom[] = {3, 14, 40};
  for (std::size_t i = 0; i < a.size(); ++i) {
    const unsigned c = classA[i];
    ASSERT_EQ(codeA[i], c < 3 ? defaults[c] : 1) << "point " << i;
    ASSERT_EQ(codeB[i], c < 3 ? custom[c] : 1) << "point " << i;
  }
  // The lookup VLR names the codes.
  const auto lookup = std::find_if(a.las->records.begin(), a.las->records.end(), [](const auto& r) {
    return r.userId == "LASF_Spec" && r.recordId == 0;
  });
  ASSERT_NE(lookup, a.las->records.end());
  const std::string names(lookup->data.begin(), lookup->data.end());
  EXPECT_NE(names.find("scatter"), std::string::npos);
  EXPECT_NE(names.find("linear"), std::string::npos);
  // Bad flags name the option before any work.
  EXPECT_NE(runCli("classify " + sample + " " + dir + "/c.las --las-classes scatter")
                .err.find("--las-classes"),
            std::string::npos);
  EXPECT_NE(runCli("convert " + sample + " " + dir + "/c.las --fields nope").err.find("--fields"),
            std::string::npos);
  EXPECT_NE(runCli("convert " + sample + " " + dir + "/c.las --crs EPSG:0").err.find("--crs"),
            std::string::npos);
  ASSERT_EQ(runCli("convert " + sample + " " + dir + "/d.laz --crs EPSG:32617").exitCode, 0);
  const CliRun info = runCli("info --json " + dir + "/d.laz");
  EXPECT_EQ(nlohmann::json::parse(info.out)["files"][0]["crs"], "EPSG:32617");
}

TEST(Cli, FeaturesAndClassesInTilesWriteTheWholeGridsFile) {
  const std::string dir = lidarscope::test::makeTempDir();
  lidarscope::core::PointCloud cloud = lidarscope::test::flatGround(60000, 12, 10, 0.02, 5);
  const lidarscope::core::PointCloud bush = lidarscope::test::uniformBall(8000, 1.0, 6);
  for (std::size_t p = 0; p < bush.size(); ++p) {  // scatter over the ground: several components
    cloud.x().push_back(bush.x()[p] + 3.0F);
    cloud.y().push_back(bush.y()[p] + 2.0F);
    cloud.z().push_back(bush.z()[p] + 1.5F);
  }
  lidarscope::core::io::writeCloud(dir + "/in.ply", cloud);
  for (const std::string command : {"features", "classify", "classify --group"}) {
    const bool grouped = command == "classify --group";
    const std::string name = grouped ? "grouped" : command;
    const std::string tiled = dir + "/tiled_" + name + ".ply";
    const std::string whole = dir + "/whole_" + name + ".ply";
    const auto components = [&](const std::string& cloudPath) {
      return grouped ? " --components-out " + cloudPath + ".csv" : std::string();
    };
    ASSERT_EQ(
        runCli(command + " " + dir + "/in.ply " + tiled + " --tile-points 4000" + components(tiled))
            .exitCode,
        0);
    ASSERT_EQ(
        runCli(command + " " + dir + "/in.ply " + whole + " --tile-points 0" + components(whole))
            .exitCode,
        0);
    const auto bytes = lidarscope::test::readFileBytes(tiled);
    EXPECT_GT(bytes.size(), 60000U * 21 * 4);
    EXPECT_EQ(bytes, lidarscope::test::readFileBytes(whole)) << command;
    if (grouped) {
      const auto csv = lidarscope::test::readFileBytes(tiled + ".csv");
      EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 2) << "components beside the header";
      EXPECT_EQ(csv, lidarscope::test::readFileBytes(whole + ".csv"));
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
