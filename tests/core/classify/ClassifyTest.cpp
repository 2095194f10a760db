// Classification (algorithms.md §3): EM oracles, the threshold classifier, model files, label
// maps, scores and grouping.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/classify/Evaluation.h"
#include "core/classify/GaussianMixture.h"
#include "core/classify/Grouping.h"
#include "core/classify/LabelMap.h"
#include "core/classify/MixtureClassifier.h"
#include "core/classify/ModelFeatures.h"
#include "core/classify/ThresholdClassifier.h"
#include "core/classify/Training.h"
#include "core/common/Cpu.h"
#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

// Three well separated 2-D Gaussians with known weights, means and spreads.
Eigen::MatrixXd threeBlobs(std::size_t perBlob, std::uint64_t seed) {
  test::Rng rng(seed);
  const double centres[3][2] = {{0, 0}, {10, 0}, {0, 10}};
  const double sigma[3] = {0.5, 1.0, 2.0};
  const std::size_t counts[3] = {perBlob, 2 * perBlob, 3 * perBlob};
  Eigen::MatrixXd x(2, static_cast<Eigen::Index>(6 * perBlob));
  Eigen::Index column = 0;
  for (int b = 0; b < 3; ++b) {
    for (std::size_t i = 0; i < counts[b]; ++i, ++column) {
      x(0, column) = centres[b][0] + sigma[b] * rng.normal();
      x(1, column) = centres[b][1] + sigma[b] * rng.normal();
    }
  }
  return x;
}

TEST(GaussianMixture, LogLikelihoodNeverDecreases) {
  std::vector<double> trace;
  MixtureFitOptions options;
  options.tolerance = 0.0;  // run every iteration
  options.maxIterations = 60;
  GaussianMixture::fit(threeBlobs(300, 81), options, &trace);
  ASSERT_GT(trace.size(), 5U);
  for (std::size_t i = 1; i < trace.size(); ++i) {
    EXPECT_GE(trace[i], trace[i - 1] - 1e-9) << "iteration " << i;
  }
}

TEST(GaussianMixture, RecoversSeparatedComponents) {
  const GaussianMixture mixture = GaussianMixture::fit(threeBlobs(1000, 82), MixtureFitOptions{});
  EXPECT_TRUE(mixture.converged());
  ASSERT_EQ(mixture.components().size(), 3U);
  // Match components to blobs by their means.
  const double weights[3] = {1.0 / 6, 2.0 / 6, 3.0 / 6};
  const double variance[3] = {0.25, 1.0, 4.0};
  const Eigen::Vector2d centres[3] = {{0, 0}, {10, 0}, {0, 10}};
  for (int b = 0; b < 3; ++b) {
    const MixtureComponent* match = nullptr;
    for (const MixtureComponent& c : mixture.components()) {
      if ((c.mean - centres[b]).norm() < 0.5) {
        match = &c;
      }
    }
    if (match == nullptr) {
      for (const MixtureComponent& c : mixture.components()) {
        ADD_FAILURE() << "component w " << c.weight << " mean " << c.mean.transpose();
      }
    }
    ASSERT_NE(match, nullptr) << "blob " << b;
    EXPECT_NEAR(match->weight, weights[b], 0.01);
    EXPECT_NEAR(match->covariance(0, 0), variance[b], 0.15 * variance[b]);
    EXPECT_NEAR(match->covariance(0, 1), 0.0, 0.1 * variance[b]);
  }
}

TEST(GaussianMixture, SameSeedSameFitAndClearErrors) {
  const Eigen::MatrixXd x = threeBlobs(200, 83);
  const GaussianMixture a = GaussianMixture::fit(x, MixtureFitOptions{});
  const GaussianMixture b = GaussianMixture::fit(x, MixtureFitOptions{});
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(a.components()[c].mean, b.components()[c].mean);
  }
  EXPECT_THROW(GaussianMixture::fit(x.leftCols(2), MixtureFitOptions{}), ParameterError);
  Eigen::MatrixXd bad = x;
  bad(0, 5) = std::nan("");
  EXPECT_THROW(GaussianMixture::fit(bad, MixtureFitOptions{}), ParameterError);
}

TEST(GaussianMixture, FourSamplesAtATimeGiveTheSameBitsAsOne) {
  // The four-lane path (AVX2 here when the CPU has it) against the one-sample path, for the
  // unrolled dimensions and the generic one: the same operations in the same order, so equal bits.
  if (!cpuHasAvx2()) {
    std::cout << "note: no AVX2 on this CPU, so this compares the lane-by-lane fallback\n";
  }
  for (const int d : {2, 4, 6, 7}) {
    test::Rng rng(static_cast<std::uint64_t>(90 + d));
    Eigen::MatrixXd samples(d, 400);
    for (Eigen::Index i = 0; i < samples.cols(); ++i) {
      for (int r = 0; r < d; ++r) {
        samples(r, i) = static_cast<double>(i % 3) * 4.0 + (r + 1) * rng.normal();
      }
    }
    MixtureFitOptions options;
    options.restarts = 1;
    const GaussianMixture mixture = GaussianMixture::fit(samples, options);
    const std::size_t k = mixture.components().size();
    for (Eigen::Index first = 0; first + 4 <= samples.cols(); first += 4) {
      std::vector<double> x4(4 * static_cast<std::size_t>(d));
      for (int s = 0; s < 4; ++s) {
        for (int r = 0; r < d; ++r) {
          x4[static_cast<std::size_t>(4 * r + s)] = samples(r, first + s);
        }
      }
      std::vector<double> terms4(4 * k);
      mixture.componentLogDensities4(x4.data(), terms4.data());
      for (int s = 0; s < 4; ++s) {
        std::vector<double> terms(k);
        mixture.componentLogDensities(samples.col(first + s).data(), terms.data());
        for (std::size_t c = 0; c < k; ++c) {
          ASSERT_EQ(terms4[4 * c + static_cast<std::size_t>(s)], terms[c])
              << "dimension " << d << ", sample " << first + s << ", component " << c;
        }
      }
    }
  }
}

TEST(GaussianMixture, DuplicatedSamplesStayFiniteThanksToTheFloor) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(3, 500);
  x.rightCols(250).setConstant(2.0);
  const GaussianMixture mixture = GaussianMixture::fit(x, MixtureFitOptions{});
  EXPECT_TRUE(std::isfinite(mixture.logLikelihood(Eigen::Vector3d(1, 1, 1))));
}

std::vector<EigenFeature> featuresOfVoxels(const PointCloud& cloud, FeatureRun& run,
                                           double radius) {
  AnalysisSettings settings;
  settings.supportRadius = radius;
  run.run(cloud, settings);
  return run.features();
}

TEST(ThresholdClassifier, SegmentSquareBallAndLiveThresholds) {
  FeatureRun run;
  VoxelClasses classes;
  const auto majority = [&classes]() {
    std::size_t counts[3] = {0, 0, 0};
    for (std::uint8_t label : classes.label) {
      if (label < 3) {
        ++counts[label];
      }
    }
    return static_cast<int>(std::max_element(counts, counts + 3) - counts);
  };
  classifyByThresholds(featuresOfVoxels(test::noisySegment(20000, 4.0, 0.01, 84), run, 0.3), {}, 1,
                       classes);
  EXPECT_EQ(majority(), 1) << "segment -> linear";
  classifyByThresholds(featuresOfVoxels(test::noisySquare(20000, 0.005, 85), run, 0.3), {}, 1,
                       classes);
  EXPECT_EQ(majority(), 2) << "square -> surface";
  // A big ball, so that most voxels are inside it (near its boundary the support is a half-cube).
  classifyByThresholds(featuresOfVoxels(test::uniformBall(60000, 2.0, 86), run, 0.2), {}, 1,
                       classes);
  EXPECT_EQ(majority(), 0) << "ball -> scatter";
  // Moving a threshold reclassifies from the same features: a planarity threshold above 1 is
  // refused, one at 0 makes every non-linear voxel a surface.
  EXPECT_THROW(classifyByThresholds(run.features(), {0.6, 1.5}, 1, classes), ParameterError);
  classifyByThresholds(run.features(), {1.0, 0.0}, 1, classes);
  EXPECT_EQ(majority(), 2);
}

TEST(MixtureModel, ClassifiesAndSurvivesAFileRoundTrip) {
  // Train on a segment, a square and a ball; classify each.
  const LabelMap map =
      LabelMap::fromPairs({{1, "scatter"}, {2, "linear"}, {3, "surface"}, {9, "ignore"}});
  TrainingOptions options;
  TrainingSet training(map, options);
  FeatureRun run;
  const auto labelled = [](PointCloud cloud, std::int32_t code) {
    auto* label = cloud.fieldOrAdd("label", ScalarType::Int32).data<std::int32_t>();
    std::fill(label, label + cloud.size(), code);
    return cloud;
  };
  const PointCloud clouds[3] = {labelled(test::uniformBall(30000, 1.0, 87), 1),
                                labelled(test::noisySegment(20000, 4.0, 0.01, 88), 2),
                                labelled(test::noisySquare(20000, 0.005, 89), 3)};
  AnalysisSettings settings;
  settings.supportRadius = 0.3;
  for (const PointCloud& cloud : clouds) {
    run.run(cloud, settings);
    training.add(cloud, run.features(), run.grid().pointVoxel());
  }
  const MixtureModel model = training.fit(settings);
  const std::string path = test::makeTempDir() + "/model.json";
  model.save(path);
  const MixtureModel loaded = MixtureModel::load(path);
  EXPECT_EQ(loaded.classNames, model.classNames);
  EXPECT_EQ(loaded.features, model.features);
  EXPECT_TRUE(loaded.mismatches(settings).empty());
  AnalysisSettings other = settings;
  other.supportRadius = 0.5;
  EXPECT_EQ(loaded.mismatches(other).size(), 1U);

  // A per-point scale model keeps its selection, noise, refinement and k_max; a file from before
  // those were recorded means the iteration's k and k_max 100.
  MixtureModel scaled = model;
  scaled.scaleSelection = "mitra";
  scaled.sensorNoise = 0.03;
  scaled.refineScales = true;
  scaled.scaleKMax = 150;
  scaled.save(path);
  const MixtureModel scaledLoaded = MixtureModel::load(path);
  EXPECT_EQ(scaledLoaded.scaleSelection, "mitra");
  EXPECT_EQ(scaledLoaded.sensorNoise, 0.03);
  EXPECT_TRUE(scaledLoaded.refineScales);
  EXPECT_EQ(scaledLoaded.scaleKMax, 150);
  {
    std::ifstream in(path);
    auto json = nlohmann::json::parse(in);
    json["scale_selection"].erase("refine");
    json["scale_selection"].erase("k_max");
    std::ofstream(path) << json.dump();
  }
  EXPECT_FALSE(MixtureModel::load(path).refineScales);
  EXPECT_EQ(MixtureModel::load(path).scaleKMax, 100);

  for (int c = 0; c < 3; ++c) {
    run.run(clouds[c], settings);
    VoxelClasses fromModel;
    VoxelClasses fromFile;
    classifyByMixtures(model, run.features(), false, 1, fromModel);
    classifyByMixtures(loaded, run.features(), false, 2, fromFile);
    EXPECT_EQ(fromModel.label, fromFile.label) << "the file holds the model exactly";
    Evaluation evaluation(map.classes());
    evaluation.add(clouds[c], run.grid(), fromModel, map);
    EXPECT_GT(evaluation.score(static_cast<std::size_t>(c)).recall, 0.9)
        << map.classes()[static_cast<std::size_t>(c)];
  }
}

TEST(MixtureModel, BadModelFilesNameTheProblem) {
  const std::string dir = test::makeTempDir();
  const auto write = [&dir](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  const auto message = [](const std::string& path) {
    try {
      MixtureModel::load(path);
    } catch (const IoError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(write("a.json", "{not json")).find("not a JSON model"), std::string::npos);
  EXPECT_NE(message(write("b.json", R"({"format":"other"})")).find("format"), std::string::npos);
  EXPECT_NE(
      message(write("c.json", R"({"format":"lidarscope-gmm","version":99})")).find("version 99"),
      std::string::npos);
  EXPECT_NE(
      message(write("d.json", R"({"format":"lidarscope-gmm","version":1,"features":["nope"]})"))
          .find("nope"),
      std::string::npos);
  EXPECT_NE(message(dir + "/missing.json").find("cannot open"), std::string::npos);

  // The bundled model, each time with one thing an edit or corruption could do to it.
  std::ifstream in(std::string(LIDARSCOPE_RESOURCE_DIR) + "/models/oakland_geometric.json");
  const nlohmann::json good = nlohmann::json::parse(in);
  ASSERT_EQ(message(write("good.json", good.dump())), "no error");
  const auto mutated = [&](const std::string& name,
                           const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json json = good;
    edit(json);
    return message(write(name, json.dump()));
  };
  const auto expectIn = [](const std::string& text, const std::string& part) {
    EXPECT_NE(text.find(part), std::string::npos) << text;
  };
  expectIn(mutated("dup.json",
                   [](nlohmann::json& j) { j["classes"][1]["name"] = j["classes"][0]["name"]; }),
           "appears twice");
  expectIn(mutated("prior.json", [](nlohmann::json& j) { j["classes"][0]["prior"] = -0.5; }),
           "prior -0.500000 must be a number >= 0");
  expectIn(mutated("weight.json",
                   [](nlohmann::json& j) { j["classes"][0]["components"][0]["weight"] = -0.5; }),
           "weight -0.500000 must be a number > 0");
  expectIn(mutated("asym.json",
                   [](nlohmann::json& j) {
                     j["classes"][0]["components"][0]["covariance"][0][1] = 0.5;
                     j["classes"][0]["components"][0]["covariance"][1][0] = -0.5;
                   }),
           "not symmetric");
  expectIn(mutated("feat.json", [](nlohmann::json& j) { j["features"][1] = j["features"][0]; }),
           "listed twice");
  expectIn(mutated("voxel.json", [](nlohmann::json& j) { j["voxel"] = 0; }), "must be positive");
  std::string huge = good.dump();
  huge.replace(huge.find("\"voxel\":") + 8, 0, "1e999,\"unused\":");
  const std::string overflow = message(write("huge.json", huge));
  expectIn(overflow, dir + "/huge.json");
  expectIn(overflow, "out of range");
}

TEST(LabelMap, ReadsTheOaklandMapAndRejectsBadLines) {
  const std::string dir = test::makeTempDir();
  std::ofstream(dir + "/map.csv") << "code,name,geometric\n1,a,linear\n2,b,ignore\n3,c,surface\n";
  const LabelMap map = LabelMap::read(dir + "/map.csv");
  EXPECT_EQ(map.classes(), (std::vector<std::string>{"linear", "surface"}));
  EXPECT_EQ(map.classOf(3), 1);
  // The geometric classes come first in palette order whatever the file's order.
  std::ofstream(dir + "/order.csv") << "code,geometric\n1,surface\n2,other\n3,scatter\n4,linear\n";
  EXPECT_EQ(LabelMap::read(dir + "/order.csv").classes(),
            (std::vector<std::string>{"scatter", "linear", "surface", "other"}));
  EXPECT_EQ(LabelMap::read(dir + "/order.csv").classOf(1), 2);
  EXPECT_FALSE(map.classOf(2).has_value()) << "ignore";
  EXPECT_FALSE(map.classOf(7).has_value()) << "unlisted";
  EXPECT_EQ(LabelMap::read(dir + "/map.csv", "name").classes().size(), 3U);
  std::ofstream(dir + "/bad.csv") << "code,class\n1,a\nx,b\n";
  try {
    LabelMap::read(dir + "/bad.csv");
    FAIL() << "a non-integer code must be refused";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("line 3"), std::string::npos) << error.what();
  }
  EXPECT_THROW(LabelMap::read(dir + "/map.csv", "missing"), IoError);
}

TEST(Evaluation, ScoresFromAHandCountedConfusion) {
  Evaluation e({"a", "b"});
  e.count(0, 0, 8);  // a as a
  e.count(0, 1, 2);  // a as b
  e.count(1, 1, 5);  // b as b
  e.count(1, 2, 5);  // b unknown
  EXPECT_EQ(e.scored(), 20U);
  EXPECT_DOUBLE_EQ(e.accuracy(), 13.0 / 20.0);
  EXPECT_DOUBLE_EQ(e.score(0).precision, 1.0);
  EXPECT_DOUBLE_EQ(e.score(0).recall, 0.8);
  EXPECT_DOUBLE_EQ(e.score(1).precision, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(e.score(1).recall, 0.5);
  const double f1b = 2 * (5.0 / 7.0) * 0.5 / (5.0 / 7.0 + 0.5);
  EXPECT_NEAR(e.macroF1(), (2 * 0.8 / 1.8 + f1b) / 2, 1e-12);
}

TEST(Grouping, CrossingWiresSplitOnlyWithTheDirectionTest) {
  PointCloud wires = test::noisySegment(8000, 4.0, 0.005, 90);
  const PointCloud across = test::noisySegment(8000, 4.0, 0.005, 91);
  // The second wire along y: swap its x and y.
  for (std::size_t i = 0; i < across.size(); ++i) {
    wires.x().push_back(across.y()[i]);
    wires.y().push_back(across.x()[i]);
    wires.z().push_back(across.z()[i]);
  }
  FeatureRun run;
  AnalysisSettings settings;
  // r = 0.1 m: only the 3 voxels of each wire nearest the crossing see both wires (their e0 is
  // off-axis); a gap of 4 voxels lets each wire bridge them.
  settings.supportRadius = 0.1;
  run.run(wires, settings);
  VoxelClasses classes;
  classes.names = {"scatter", "linear", "surface"};
  classes.label.assign(run.grid().voxelCount(), 1);  // every voxel linear
  classes.confidence.assign(run.grid().voxelCount(), 1.0F);
  VoxelGrouping grouping;
  GroupingOptions options;
  options.maxGapVoxels = 4;
  options.angleDegrees = 90.0;
  groupVoxels(run.grid(), run.features(), classes, options, grouping);
  EXPECT_EQ(grouping.components.size(), 1U) << "without the direction test the cross is one piece";
  ASSERT_EQ(grouping.components[0].voxels, run.grid().voxelCount());
  options.angleDegrees = 20.0;
  groupVoxels(run.grid(), run.features(), classes, options, grouping);
  const auto componentAt = [&](float x, float y) {
    return grouping.voxelComponent[*run.grid().find(run.grid().keyOf({x, y, 0.0F}))];
  };
  EXPECT_NE(componentAt(1.5F, 0.0F), componentAt(0.0F, 1.5F)) << "with it, the wires part";
  EXPECT_EQ(componentAt(1.5F, 0.0F), componentAt(-1.5F, 0.0F)) << "each wire stays whole";
  EXPECT_EQ(componentAt(0.0F, 1.5F), componentAt(0.0F, -1.5F));
  const VoxelComponent& alongX = grouping.components[componentAt(1.5F, 0.0F) - 1];
  EXPECT_GT(std::fabs(alongX.direction.x()), 0.99F);
  EXPECT_NEAR(alongX.max.x() - alongX.min.x(), 4.0, 0.25);
  EXPECT_THROW(
      groupVoxels(run.grid(), run.features(), classes, GroupingOptions{120.0, 1, 5}, grouping),
      ParameterError);
}

TEST(DefaultModel, RetrainingOnOaklandAnReproducesTheBundledModel) {
  const std::string train = test::sharedFile("oakland/oakland_part3_an.xyz_label_conf");
  const std::string mapPath = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(train);
  LIDARSCOPE_REQUIRE_SHARED(mapPath);
  const MixtureModel bundled =
      MixtureModel::load(std::string(LIDARSCOPE_RESOURCE_DIR) + "/models/oakland_geometric.json");
  const LabelMap map = LabelMap::read(mapPath);
  TrainingOptions options;
  options.features = bundled.features;
  TrainingSet training(map, options);
  const auto read = io::readCloud(train);
  FeatureRun run;
  const AnalysisSettings settings = bundled.trainedSettings();
  run.run(read.cloud, settings);
  training.add(read.cloud, run.features(), run.grid().pointVoxel());
  const MixtureModel retrained = training.fit(settings);
  ASSERT_EQ(retrained.classNames, bundled.classNames);
  EXPECT_TRUE(bundled.usePriors) << "the bundled model recommends MAP";
  EXPECT_EQ(retrained.trainingSamples, bundled.trainingSamples);
  for (std::size_t c = 0; c < bundled.classNames.size(); ++c) {
    EXPECT_NEAR(retrained.priors[c], bundled.priors[c], 1e-12);
    const auto& a = retrained.mixtures[c].components();
    const auto& b = bundled.mixtures[c].components();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(a[k].weight, b[k].weight, 1e-9);
      EXPECT_LT((a[k].mean - b[k].mean).norm(), 1e-7 * (1.0 + b[k].mean.norm()));
      EXPECT_LT((a[k].covariance - b[k].covariance).norm(), 1e-7 * (1.0 + b[k].covariance.norm()));
    }
  }
}

}  // namespace
}  // namespace lidarscope::core

namespace lidarscope::core {
namespace {

// The bundled model on the validation block must stay clearly above the Open3D + scikit-learn
// peer measured on it (macro-F1 0.563, linear F1 0.182; docs/benchmarks.md).
TEST(DefaultModel, BeatsThePeerOnOaklandAm) {
  const std::string block = test::sharedFile("oakland/oakland_part3_am.xyz_label_conf");
  const std::string mapPath = test::sharedFile("oakland/classes.csv");
  LIDARSCOPE_REQUIRE_SHARED(block);
  LIDARSCOPE_REQUIRE_SHARED(mapPath);
  const MixtureModel model =
      MixtureModel::load(std::string(LIDARSCOPE_RESOURCE_DIR) + "/models/oakland_geometric.json");
  const LabelMap map = LabelMap::read(mapPath);
  const auto read = io::readCloud(block);
  FeatureRun run;
  run.run(read.cloud, model.trainedSettings());
  for (bool priors : {false, true}) {
    VoxelClasses classes;
    classifyByMixtures(model, run.features(), priors, 0, classes);
    Evaluation evaluation(map.classes());
    evaluation.add(read.cloud, run.grid(), classes, map);
    EXPECT_GT(evaluation.macroF1(), 0.62) << (priors ? "MAP" : "ML");
    const auto linear = static_cast<std::size_t>(
        std::find(map.classes().begin(), map.classes().end(), "linear") - map.classes().begin());
    EXPECT_GT(evaluation.score(linear).f1, 0.22) << (priors ? "MAP" : "ML");
  }
}

}  // namespace
}  // namespace lidarscope::core

namespace lidarscope::core {
namespace {

// The classifier's posterior is computed from the components' terms directly; it must be the
// class posterior of the mixtures' own log-likelihoods (and the priors), voxel by voxel.
TEST(MixtureClassifier, LabelAndConfidenceAreTheClassPosterior) {
  const MixtureModel model =
      MixtureModel::load(std::string(LIDARSCOPE_RESOURCE_DIR) + "/models/oakland_geometric.json");
  PointCloud cloud = test::flatGround(4000, 6.0, 6.0, 0.02, 71);
  cloud.append(test::noisySegment(1500, 3.0, 0.01, 72));
  cloud.append(test::uniformBall(2000, 0.8, 73));
  FeatureRun run;
  run.run(cloud, model.trainedSettings());
  const ModelFeatures vector(model.features);
  for (const bool priors : {false, true}) {
    VoxelClasses classes;
    classifyByMixtures(model, run.features(), priors, 2, classes);
    std::size_t valid = 0;
    std::vector<std::size_t> perClass(model.classNames.size(), 0);
    for (std::size_t v = 0; v < run.features().size(); ++v) {
      const EigenFeature& f = run.features()[v];
      if (!f.valid) {
        EXPECT_EQ(classes.label[v], kUnknownClass);
        continue;
      }
      ++valid;
      Eigen::VectorXd x;
      vector.evaluate(f, x);
      std::vector<double> score;
      for (std::size_t c = 0; c < model.classNames.size(); ++c) {
        score.push_back(model.mixtures[c].logLikelihood(x) +
                        (priors ? std::log(model.priors[c]) : 0.0));
      }
      const auto best =
          static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
      double total = 0.0;
      for (const double s : score) {
        total += std::exp(s - score[best]);
      }
      ASSERT_EQ(classes.label[v], best) << "voxel " << v;
      EXPECT_NEAR(classes.confidence[v], 1.0 / total, 1e-6) << "voxel " << v;
      ++perClass[best];
    }
    EXPECT_GT(valid, 1000U);
    for (const std::size_t n : perClass) {
      EXPECT_GT(n, 0U) << "every class is chosen somewhere, so the argmax is really tested";
    }
  }
}

TEST(MixtureClassifier, ManyAtOnceGiveTheSameBitsAsOneAtATime) {
  // The batch (four voxels per AVX2 lane) against one voxel at a time, on real features with
  // invalid voxels among them and counts that leave a remainder of 0 to 3.
  const MixtureModel model =
      MixtureModel::load(std::string(LIDARSCOPE_RESOURCE_DIR) + "/models/oakland_geometric.json");
  PointCloud cloud = test::flatGround(3000, 6.0, 6.0, 0.02, 81);
  cloud.append(test::noisySegment(1000, 3.0, 0.01, 82));
  cloud.append(test::uniformBall(1500, 0.8, 83));
  PointCloud lone;  // points 3 m apart: voxels below the minimum support, so invalid features
  lone.resize(13);
  for (std::size_t i = 0; i < lone.size(); ++i) {
    lone.setWorldPoint(i, Eigen::Vector3d(20.0 + 3.0 * static_cast<double>(i), -5.0, 1.0));
  }
  cloud.append(lone);
  FeatureRun run;
  run.run(cloud, model.trainedSettings());
  const std::vector<EigenFeature>& features = run.features();
  const auto invalid = std::count_if(features.begin(), features.end(),
                                     [](const EigenFeature& f) { return !f.valid; });
  ASSERT_GT(invalid, 0) << "the batch must meet invalid voxels too";
  for (const bool priors : {false, true}) {
    MixturePosterior one(model, priors);
    MixturePosterior many(model, priors);
    for (const std::size_t count :
         {features.size(), std::size_t{5}, std::size_t{6}, std::size_t{7}}) {
      std::vector<std::uint8_t> labels(count);
      std::vector<float> confidences(count);
      many.classify(features.data(), count, labels.data(), confidences.data());
      for (std::size_t v = 0; v < count; ++v) {
        std::uint8_t label = 0;
        float confidence = 0.0F;
        one.classify(features[v], label, confidence);
        ASSERT_EQ(labels[v], label) << "voxel " << v << " of " << count;
        ASSERT_EQ(std::memcmp(&confidences[v], &confidence, sizeof(float)), 0)
            << "voxel " << v << " of " << count;
      }
    }
  }
}

}  // namespace
}  // namespace lidarscope::core
