// The mixture classifier: model files (round trip, bad files), the bundled model on the
// validation block, the posterior and its batched form.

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

TEST(MixtureModel, ASmallClassGetsTenSamplesAComponentAndTooSmallAClassIsNamed) {
  const LabelMap map = LabelMap::fromPairs({{1, "linear"}, {2, "surface"}});
  const auto labelled = [](PointCloud cloud, std::int32_t code) {
    auto* label = cloud.fieldOrAdd("label", ScalarType::Int32).data<std::int32_t>();
    std::fill(label, label + cloud.size(), code);
    return cloud;
  };
  AnalysisSettings settings;
  settings.supportRadius = 0.3;
  const auto train = [&](std::size_t linearPoints) {
    TrainingSet training(map, TrainingOptions{});
    FeatureRun run;
    for (const PointCloud& cloud : {labelled(test::noisySegment(linearPoints, 0.5, 0.01, 88), 1),
                                    labelled(test::noisySquare(5000, 0.005, 89), 2)}) {
      run.run(cloud, settings);
      training.add(cloud, run.features(), run.grid().pointVoxel());
    }
    if (linearPoints >= 9) {  // fewer points than the minimum support leave some without one
      EXPECT_EQ(training.counts()[0], linearPoints) << "every point of the short segment counts";
    }
    return training.fit(settings);
  };
  EXPECT_EQ(train(9).mixtures[0].components().size(), 1U) << "nine samples: one Gaussian";
  const MixtureModel model = train(33);
  EXPECT_EQ(model.mixtures[0].components().size(), 3U) << "33 samples: 3 components, not 5";
  EXPECT_EQ(model.mixtures[1].components().size(), static_cast<std::size_t>(kTrainedComponents));
  try {
    train(5);  // five features: a Gaussian needs six samples
    ADD_FAILURE() << "five samples trained a mixture";
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("needs at least 6"), std::string::npos)
        << error.what();
  }
}

/// A valid feature of a planar-ish support of `points` points.
EigenFeature supportOf(std::uint32_t points) {
  EigenFeature feature;
  feature.valid = true;
  feature.supportPoints = points;
  feature.lambda[0] = 1.0F;
  feature.lambda[1] = 0.5F;
  feature.lambda[2] = 0.1F;
  return feature;
}

TEST(ModelFeatures, TheSupportsPointCountIsAFeatureToo) {
  const ModelFeatures features({"support_points", "log_support_points", "verticality"});
  const EigenFeature feature = supportOf(100);
  Eigen::VectorXd out;
  features.evaluate(feature, out);
  ASSERT_EQ(out.size(), 3);
  EXPECT_EQ(out[0], 100.0);
  EXPECT_NEAR(out[1], std::log(100.0), 1e-9);
  EXPECT_THROW(ModelFeatures({"log_support_point"}), ParameterError);
}

TEST(ModelFeatures, TheSupportRatioComparesTheCountWithTheReferenceRadiusOnes) {
  const ModelFeatures features({"verticality", "support_ratio", "log_support_ratio"});
  EXPECT_TRUE(features.needsReference());
  EXPECT_FALSE(ModelFeatures({"log_support_points"}).needsReference());
  const EigenFeature small = supportOf(19);
  const EigenFeature large = supportOf(79);
  float out[3];
  features.evaluate(small, out, &large);
  EXPECT_FLOAT_EQ(out[1], 0.25F);  // (19 + 1) / (79 + 1)
  EXPECT_FLOAT_EQ(out[2], std::log(0.25F));
  // A one-radius model has no reference: refused, not a constant column.
  Eigen::VectorXd vector;
  EXPECT_THROW(features.evaluate(small, vector), ParameterError);
  TrainingOptions options;
  options.features = {"log_support_ratio"};
  const LabelMap map = LabelMap::fromPairs({{1, "linear"}, {2, "surface"}});
  EXPECT_THROW(TrainingSet(map, options), ParameterError);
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
