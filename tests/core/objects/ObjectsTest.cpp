// Objects from components: PCL's cylinder fit measures a pole's diameter within 10 % at 1 cm of
// noise, the least-squares curve a hanging wire's sag within 10 %, and the rules tell, on a street
// where a wire runs beside a tree's branches, the wire from the branches, the poles from the
// trunk, and the facade, each scored against the scene's truth (docs/algorithms.md, "Objects").

#include <gtest/gtest.h>

#include <cmath>

#include "core/objects/ModelFitting.h"
#include "core/objects/ObjectScoring.h"
#include "core/objects/Objects.h"
#include "core/objects/WireCurve.h"
#include "core/pipeline/FeaturePipeline.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

std::vector<Eigen::Vector3f> cylinderPoints(double radius, double height, double noise,
                                            test::Rng& rng, const Eigen::Vector3d& lean) {
  std::vector<Eigen::Vector3f> points;
  for (int p = 0; p < 3000; ++p) {
    const double angle = rng.uniform(0.0, 2.0 * M_PI);
    const double z = rng.uniform(0.0, height);
    const double r = radius + noise * rng.normal();
    points.push_back(
        (Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), z) + z * lean).cast<float>());
  }
  return points;
}

TEST(ObjectModels, CylinderDiameterWithinTenPercentAtOneCentimetreOfNoise) {
  test::Rng rng(1);
  for (const double radius : {0.1, 0.15, 0.3}) {
    const auto points = cylinderPoints(radius, 5.0, 0.01, rng, {0.05, 0.0, 0.0});
    const std::optional<CylinderModel> fit = fitCylinder(points, estimateNormals(points));
    ASSERT_TRUE(fit) << radius;
    EXPECT_NEAR(2.0 * fit->radius, 2.0 * radius, 0.1 * 2.0 * radius) << radius;
    // Leaning 0.05 m per metre: 2.9 degrees from vertical.
    EXPECT_NEAR(std::acos(fit->axis.z()) * 180.0 / M_PI, 2.86, 1.0) << radius;
    EXPECT_GT(fit->inliers.size(), points.size() * 8 / 10);
  }
}

TEST(ObjectModels, LinesAndPlanesKeepTheirInliersAmongStrayPoints) {
  test::Rng rng(3);
  const Eigen::Vector3d along = Eigen::Vector3d(2.0, 1.0, 0.0).normalized();
  std::vector<Eigen::Vector3f> line;
  std::vector<Eigen::Vector3f> plane;
  for (int p = 0; p < 600; ++p) {
    const double s = rng.uniform(-10.0, 10.0);
    line.push_back((Eigen::Vector3d(3.0, 4.0, 0.0) + s * along +
                    Eigen::Vector3d(0.01 * rng.normal(), 0.01 * rng.normal(), 0.0))
                       .cast<float>());
    plane.push_back(
        Eigen::Vector3d(rng.uniform(0.0, 8.0), 5.0 + 0.01 * rng.normal(), rng.uniform(0.0, 4.0))
            .cast<float>());
  }
  for (int p = 0; p < 200; ++p) {  // leaves, a branch: a quarter of stray points
    const Eigen::Vector3f stray(static_cast<float>(rng.uniform(-5.0, 15.0)),
                                static_cast<float>(rng.uniform(-5.0, 15.0)),
                                static_cast<float>(rng.uniform(-1.0, 1.0)));
    line.push_back({stray.x(), stray.y(), 0.0F});
    plane.push_back(stray);
  }
  const std::optional<LineModel> fittedLine = fitLine(line);
  ASSERT_TRUE(fittedLine);
  EXPECT_GT(std::fabs(fittedLine->direction.dot(along)), std::cos(1.0 * M_PI / 180.0));
  EXPECT_GE(fittedLine->inliers.size(), 590U);
  EXPECT_LT(fittedLine->inliers.size(), 640U) << "few strays within 5 cm of the line";
  const std::optional<PlaneModel> fittedPlane = fitPlane(plane);
  ASSERT_TRUE(fittedPlane);
  EXPECT_GT(std::fabs(fittedPlane->normal.y()), std::cos(1.0 * M_PI / 180.0));
  EXPECT_GE(fittedPlane->inliers.size(), 590U);
  EXPECT_FALSE(fitLine({Eigen::Vector3f(1, 1, 1)}));
}

TEST(ObjectModels, CatenarySagWithinTenPercent) {
  test::Rng rng(2);
  for (const double c : {80.0, 150.0, 400.0}) {  // catenary parameter: the larger, the tauter
    const double span = 40.0;
    const double sag = c * (std::cosh(span / 2.0 / c) - 1.0);
    std::vector<Eigen::Vector3f> points;
    const Eigen::Vector2d direction = Eigen::Vector2d(3.0, 1.0).normalized();
    for (int p = 0; p < 2000; ++p) {
      const double s = rng.uniform(-span / 2.0, span / 2.0);
      const double z = 9.0 + c * (std::cosh(s / c) - 1.0) + 0.01 * rng.normal();
      const Eigen::Vector2d xy = Eigen::Vector2d(5.0, 7.0) + s * direction;
      points.push_back(Eigen::Vector3f(static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                                       static_cast<float>(z)));
    }
    const std::optional<WireCurve> curve = fitWireCurve(points);
    ASSERT_TRUE(curve);
    EXPECT_NEAR(curve->sag(), sag, 0.1 * sag) << c;
    EXPECT_NEAR(curve->span(), span, 0.2);
    EXPECT_NEAR(curve->lowestPoint().z(), 9.0, 0.05);
    EXPECT_LT(curve->rmsResidual, 0.02);
  }
  EXPECT_FALSE(fitWireCurve({Eigen::Vector3f(1, 1, 1), Eigen::Vector3f(1, 1, 2)}));
}

using namespace test::street;

TEST(Objects, RulesTellWiresFromBranchesAndPolesFromTrunksOnAStreet) {
  const Scene scene = withTree();
  FeatureRun run;
  AnalysisSettings settings;
  run.run(scene.cloud, settings);
  const VoxelGrid& grid = run.grid();
  // Classes from the truth (the majority per voxel), so the test is of the objects, not of a
  // classifier: poles, wire, trunk and branches linear, leaves scatter, ground and facade surface.
  VoxelClasses classes;
  classes.names = {"scatter", "linear", "surface"};
  std::vector<std::array<int, 3>> votes(grid.voxelCount(), {0, 0, 0});
  for (std::size_t p = 0; p < scene.cloud.size(); ++p) {
    const int label = scene.truth[p] == Leaves                                   ? 0
                      : scene.truth[p] == Ground || scene.truth[p] == FacadeWall ? 2
                                                                                 : 1;
    ++votes[grid.pointVoxel()[p]][label];
  }
  classes.label.resize(grid.voxelCount());
  classes.confidence.assign(grid.voxelCount(), 1.0F);
  for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
    classes.label[v] = static_cast<std::uint8_t>(
        std::max_element(votes[v].begin(), votes[v].end()) - votes[v].begin());
  }
  VoxelGrouping grouping;
  groupVoxels(grid, run.features(), classes, GroupingOptions{}, grouping);
  const ObjectExtraction objects =
      extractObjects({&scene.cloud, &grid, &run.features(), &classes, &grouping});

  // Per kind, the objects and the truth of their points.
  std::map<ObjectKind, std::vector<const MeasuredObject*>> byKind;
  for (const MeasuredObject& object : objects.objects) {
    byKind[object.kind].push_back(&object);
  }
  std::map<std::uint32_t, std::array<std::size_t, 7>> truthOf;
  for (std::size_t p = 0; p < scene.cloud.size(); ++p) {
    if (objects.pointObject[p] != 0) {
      ++truthOf[objects.pointObject[p]][scene.truth[p]];
    }
  }
  ASSERT_EQ(byKind[ObjectKind::Wire].size(), 1U) << "one wire";
  const MeasuredObject& wire = *byKind[ObjectKind::Wire][0];
  EXPECT_GT(truthOf[wire.id][Wire], 9 * wire.points / 10) << "the wire is the wire's points";
  EXPECT_NEAR(wire.span, 24.0, 2.0);
  EXPECT_NEAR(wire.sag, 0.5, 0.1);
  EXPECT_NEAR(wire.clearance, 6.5, 0.2);
  ASSERT_EQ(byKind[ObjectKind::Pole].size(), 2U) << "two poles";
  for (const MeasuredObject* pole : byKind[ObjectKind::Pole]) {
    EXPECT_GT(truthOf[pole->id][Pole], 9 * pole->points / 10);
    EXPECT_NEAR(pole->diameter, 0.3, 0.03);
    EXPECT_NEAR(pole->height, 7.0, 0.3);
    EXPECT_LT(pole->leanDegrees, 3.0);
    EXPECT_NEAR(pole->base.y(), 6.0, 0.1);
  }
  ASSERT_EQ(byKind[ObjectKind::Trunk].size(), 1U) << "one trunk";
  const MeasuredObject& trunk = *byKind[ObjectKind::Trunk][0];
  EXPECT_GT(truthOf[trunk.id][Trunk], 8 * trunk.points / 10);
  EXPECT_NEAR(trunk.diameter, 0.4, 0.04);
  for (const MeasuredObject* branch : byKind[ObjectKind::Branch]) {
    EXPECT_LT(truthOf[branch->id][Wire], branch->points / 2) << "no wire taken for a branch";
  }
  ASSERT_EQ(byKind[ObjectKind::Facade].size(), 1U);
  EXPECT_NEAR(byKind[ObjectKind::Facade][0]->width, 20.0, 0.5);
  EXPECT_NEAR(std::fabs(byKind[ObjectKind::Facade][0]->normal.y()), 1.0, 0.01);
  // Scored against the scene's own truth: every pole, trunk and wire found, nothing else.
  std::vector<std::int64_t> labels(scene.cloud.size(), -1);
  std::vector<ObjectKind> kinds(scene.cloud.size(), ObjectKind::None);
  for (std::size_t p = 0; p < scene.cloud.size(); ++p) {
    const Truth truth = static_cast<Truth>(scene.truth[p]);
    kinds[p] = truth == Pole    ? ObjectKind::Pole
               : truth == Trunk ? ObjectKind::Trunk
               : truth == Wire  ? ObjectKind::Wire
                                : ObjectKind::None;
    labels[p] = kinds[p] == ObjectKind::None ? -1 : truth;
  }
  const ObjectScores scores = scoreObjects(scene.cloud, objects, labels, kinds);
  EXPECT_EQ(scores.pillars.references, 3U);
  EXPECT_EQ(scores.pillars.detections, 3U);
  EXPECT_DOUBLE_EQ(scores.pillars.precision(), 1.0);
  EXPECT_DOUBLE_EQ(scores.pillars.recall(), 1.0);
  EXPECT_EQ(scores.wires.references, 1U);
  EXPECT_DOUBLE_EQ(scores.wires.recall(), 1.0);
  for (const double error : scores.pillars.heightErrors) {
    EXPECT_LT(std::fabs(error), 0.2);
  }
  EXPECT_EQ(referenceKindOf("utility_pole"), ObjectKind::Pole);
  EXPECT_EQ(referenceKindOf("traffic_lights_support"), ObjectKind::Pole);
  EXPECT_EQ(referenceKindOf("small_trunk"), ObjectKind::Trunk);
  EXPECT_EQ(referenceKindOf("wire_bundle"), ObjectKind::Wire);
  EXPECT_EQ(referenceKindOf("crossarm"), ObjectKind::None);
  // Per-point fields.
  PointCloud labelled = scene.cloud;
  attachObjectsToPoints(objects, labelled);
  const auto* kind = labelled.field("object_kind").data<std::uint8_t>();
  std::size_t wirePoints = 0;
  for (std::size_t p = 0; p < labelled.size(); ++p) {
    wirePoints += kind[p] == static_cast<std::uint8_t>(ObjectKind::Wire) ? 1 : 0;
  }
  EXPECT_EQ(wirePoints, wire.points);
}

}  // namespace
}  // namespace lidarscope::core
