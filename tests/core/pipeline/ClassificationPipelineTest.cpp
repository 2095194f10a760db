// The shared use case (classify, group, attach) against the steps it stands for.

#include <gtest/gtest.h>

#include <cstring>

#include "core/common/Error.h"
#include "core/common/Resources.h"
#include "core/pipeline/ClassificationPipeline.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

/// A wall, a pole and a ball: every class and several components.
PointCloud scene() {
  PointCloud cloud = test::flatGround(20000, 6, 6, 0.01, 71);
  const PointCloud pole = test::noisySegment(3000, 3.0, 0.01, 72);
  const PointCloud ball = test::uniformBall(3000, 0.6, 73);
  const std::size_t ground = cloud.size();
  cloud.resize(ground + pole.size() + ball.size());
  for (std::size_t i = 0; i < pole.size(); ++i) {
    const Eigen::Vector3d p = pole.worldPoint(i);
    cloud.setWorldPoint(ground + i, {10.0 + p.y(), 2.0 + p.z(), 1.5 + p.x()});
  }
  for (std::size_t i = 0; i < ball.size(); ++i) {
    cloud.setWorldPoint(ground + pole.size() + i,
                        ball.worldPoint(i) + Eigen::Vector3d(-5.0, 3.0, 1.0));
  }
  return cloud;
}

bool sameColumn(const PointCloud& a, const PointCloud& b, const std::string& name) {
  const PointField& x = a.field(name);
  const PointField& y = b.field(name);
  return x.type() == y.type() && x.size() == y.size() &&
         std::memcmp(x.bytes(), y.bytes(), x.size() * x.elementSize()) == 0;
}

TEST(ClassificationPipeline, GivesTheFieldsOfTheStepsItStandsFor) {
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  const PointCloud cloud = scene();
  FeatureRun run;
  run.run(cloud, model.trainedSettings());
  GroupingOptions grouping;
  for (const bool useModel : {true, false}) {
    SCOPED_TRACE(useModel ? "mixtures" : "thresholds");
    VoxelClassifier classifier;
    classifier.mixtures = useModel ? &model : nullptr;
    PointCloud together = cloud;
    const ClassifiedVoxels out = *classifyGroupAndAttach(run, classifier, &grouping, 2, together);

    PointCloud stepwise = cloud;
    VoxelClasses classes;
    if (useModel) {
      classifyByMixtures(model, run.features(), true, 2, classes);
    } else {
      classifyByThresholds(run.features(), classifier.thresholds, 2, classes);
    }
    VoxelGrouping components;
    groupVoxels(run.grid(), run.features(), classes, grouping, components);
    attachClassesToPoints(run.grid(), classes, stepwise);
    attachComponentsToPoints(run.grid(), components, stepwise);

    EXPECT_EQ(out.classes.label, classes.label);
    EXPECT_EQ(out.grouping.components.size(), components.components.size());
    EXPECT_GT(out.grouping.components.size(), 2U);
    for (const char* name : {"class", "confidence", "component"}) {
      EXPECT_TRUE(sameColumn(together, stepwise, name)) << name;
    }
    // As computed fields (the window): the same values, no column; the fields read the returned
    // results (no copy) and keep them alive after the caller lets go.
    PointCloud computed = cloud;
    auto computedOut = classifyGroupAndAttach(run, classifier, &grouping, 2, computed,
                                              TaskContext::none(), FieldStorage::Computed);
    const std::weak_ptr<const ClassifiedVoxels> held = computedOut;
    computedOut.reset();
    EXPECT_FALSE(held.expired()) << "the fields hold the results";
    for (const char* name : {"class", "confidence", "component"}) {
      EXPECT_TRUE(computed.field(name).isComputed()) << name;
      EXPECT_EQ(computed.field(name), stepwise.field(name)) << name;
    }
    computed = PointCloud{};
    EXPECT_TRUE(held.expired()) << "nothing else holds them";
    // Without grouping: the same classes, no component field, no components.
    PointCloud ungrouped = cloud;
    const ClassifiedVoxels plain = *classifyGroupAndAttach(run, classifier, nullptr, 2, ungrouped);
    EXPECT_EQ(plain.classes.label, classes.label);
    EXPECT_TRUE(plain.grouping.components.empty());
    EXPECT_EQ(ungrouped.findField("component"), nullptr);
  }
  // Another cloud than the run's is refused before anything is attached.
  PointCloud other = test::flatGround(100, 1, 1, 0.01, 74);
  EXPECT_THROW(classifyGroupAndAttach(run, VoxelClassifier{}, nullptr, 2, other), ParameterError);
  EXPECT_EQ(other.findField("class"), nullptr);
}

}  // namespace
}  // namespace lidarscope::core
