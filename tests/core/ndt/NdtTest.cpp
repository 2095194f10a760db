// 3D-NDT maps and the occupancy evaluation (algorithms.md §5): the cell oracles, regularisation,
// classes, interpolation weights, the octree's split rule, negatives on the beam, AUC of perfect
// and random scorers, OctoMap's free and occupied space, and the paper's findings on KITTI.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/ndt/NdtCell.h"
#include "core/ndt/NdtGrid.h"
#include "core/ndt/NdtOctree.h"
#include "core/ndt/OccupancyEvaluation.h"
#include "core/ndt/OctomapOccupancy.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

Moments momentsOf(const std::vector<Eigen::Vector3d>& points) {
  Moments m;
  for (const auto& p : points) {
    m.add(p);
  }
  return m;
}

std::vector<Eigen::Vector3d> gaussianBlob(std::size_t n, const Eigen::Vector3d& sigma,
                                          std::uint64_t seed) {
  test::Rng rng(seed);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < n; ++i) {
    points.emplace_back(sigma.x() * rng.normal(), sigma.y() * rng.normal(),
                        sigma.z() * rng.normal());
  }
  return points;
}

PointCloud cloudOf(const std::vector<Eigen::Vector3d>& points) {
  PointCloud cloud;
  cloud.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cloud.x()[i] = static_cast<float>(points[i].x());
    cloud.y()[i] = static_cast<float>(points[i].y());
    cloud.z()[i] = static_cast<float>(points[i].z());
  }
  return cloud;
}

TEST(NdtCell, ScoreIsOneAtTheMeanAndExpMinusHalfAtOneSigma) {
  const auto points = gaussianBlob(2000, {0.3, 0.2, 0.1}, 5);
  const Eigen::Vector3d reference(10.0, -3.0, 2.0);
  const auto cell = makeNdtCell(momentsOf(points), reference, NdtOptions{});
  ASSERT_TRUE(cell);
  EXPECT_DOUBLE_EQ(cell->score(cell->mean), 1.0);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d x =
        cell->mean + std::sqrt(cell->eigenvalues[axis]) * cell->axes.col(axis);
    EXPECT_NEAR(cell->score(x), std::exp(-0.5), 1e-12) << "axis " << axis;
  }
  EXPECT_NEAR(cell->mean.x(), 10.0, 0.05);
  EXPECT_NEAR(std::sqrt(cell->eigenvalues[0]), 0.3, 0.03);
}

TEST(NdtCell, FlatCellsAreRegularisedAndSmallOnesRefused) {
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      flat.emplace_back(0.05 * i, 0.05 * j, 0.0);
    }
  }
  const auto cell = makeNdtCell(momentsOf(flat), Eigen::Vector3d::Zero(), NdtOptions{});
  ASSERT_TRUE(cell);
  EXPECT_NEAR(cell->eigenvalues[2], 0.01 * cell->eigenvalues[0], 1e-15);
  EXPECT_TRUE(cell->inverse.allFinite());
  EXPECT_TRUE((cell->covariance() * cell->inverse).isIdentity(1e-9));
  EXPECT_EQ(cell->cellClass, NdtCellClass::Horizontal);
  flat.resize(4);
  EXPECT_FALSE(
      makeNdtCell(momentsOf(flat), Eigen::Vector3d::Zero(), NdtOptions{}));  // below 5 points
  const std::vector<Eigen::Vector3d> same(8, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(makeNdtCell(momentsOf(same), Eigen::Vector3d::Zero(), NdtOptions{}));
}

TEST(NdtCell, FloorIsGreenWallCyanSlopeBlueBallRed) {
  const auto classOf = [](const Eigen::Vector3d& sigma, double tilt) {
    auto points = gaussianBlob(500, sigma, 9);
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
    for (auto& p : points) {
      p = rotation * p;
    }
    return makeNdtCell(momentsOf(points), Eigen::Vector3d::Zero(), NdtOptions{})->cellClass;
  };
  EXPECT_EQ(classOf({0.3, 0.3, 0.01}, 0.0), NdtCellClass::Horizontal);
  EXPECT_EQ(classOf({0.3, 0.3, 0.01}, M_PI / 2), NdtCellClass::Vertical);
  EXPECT_EQ(classOf({0.3, 0.3, 0.01}, M_PI / 4), NdtCellClass::Inclined);
  EXPECT_EQ(classOf({0.3, 0.3, 0.3}, 0.0), NdtCellClass::Rough);
}

TEST(NdtGrid, ScoresAgainstTheCellThatHoldsThePoint) {
  const PointCloud cloud = test::uniformBall(20000, 3.0, 12);
  NdtOptions options;
  options.cellSize = 1.0;
  const NdtGrid grid(cloud, options);
  ASSERT_GT(grid.cellCount(), 50U);
  for (std::size_t i = 0; i < cloud.size(); i += 997) {
    const Eigen::Vector3d p = cloud.localPoint(i).cast<double>();
    const auto index = grid.indexOf(p);
    const NdtCell* cell = grid.cellAt(index[0], index[1], index[2]);
    ASSERT_NE(cell, nullptr);
    EXPECT_DOUBLE_EQ(grid.score(p), cell->score(p));
  }
  EXPECT_EQ(grid.score(Eigen::Vector3d(50, 50, 50)), 0.0);
  EXPECT_EQ(grid.score(Eigen::Vector3d(std::nan(""), 0, 0)), 0.0);
}

TEST(NdtInterpolated, WeightsSumToOneAndCentresMatchTheGrid) {
  const PointCloud cloud = test::uniformBall(20000, 3.0, 13);
  NdtOptions options;
  options.cellSize = 0.5;
  const NdtInterpolated interpolated(cloud, options);
  test::Rng rng(14);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d p(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    double sum = 0.0;
    for (const auto& n : interpolated.neighbours(p)) {
      EXPECT_GE(n.weight, 0.0);
      sum += n.weight;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  const NdtGrid& grid = interpolated.grid();
  for (std::size_t c = 0; c < grid.cells().size(); c += 37) {
    const auto index = grid.indexOf(grid.cells()[c].mean);
    const Eigen::Vector3d centre = grid.centreOf(index[0], index[1], index[2]);
    EXPECT_NEAR(interpolated.score(centre), grid.score(centre), 1e-12);
  }
}

TEST(NdtOctree, SplitsOnlyFullLeavesDownToTheCellSize) {
  // Dense near the origin, sparse far out: the octree refines where the points are.
  auto points = gaussianBlob(20000, {0.5, 0.5, 0.5}, 15);
  const auto sparse = gaussianBlob(300, {6.0, 6.0, 6.0}, 16);
  points.insert(points.end(), sparse.begin(), sparse.end());
  const PointCloud cloud = cloudOf(points);
  NdtOptions options;
  options.cellSize = 0.25;
  const NdtOctree tree(cloud, options);
  ASSERT_GT(tree.cellCount(), 100U);
  for (std::size_t c = 0; c < tree.cells().size(); ++c) {
    const double size = tree.cellSizes()[c];
    // A leaf holds at most 10 points unless it is at the smallest size.
    if (tree.cells()[c].points > 10) {
      EXPECT_NEAR(size, 0.25, 1e-12);
    }
    const double level = std::log2(4.0 / size);
    EXPECT_NEAR(level, std::round(level), 1e-12) << "sizes are 4 m / 2^k";
  }
  const auto depths = tree.leavesPerDepth();
  EXPECT_EQ(depths.size(), 5U) << "4, 2, 1, 0.5, 0.25 m";
  EXPECT_GT(tree.score(Eigen::Vector3d(0.01, 0.02, 0.0)), 0.0);
}

TEST(OccupancyEvaluation, NegativesLieOnTheBeamShortOfTheSensor) {
  const Eigen::Vector3d sensor(1, 2, 3);
  for (double d : {1.0, 2.5, 30.0}) {
    const Eigen::Vector3d point(11, -4, 5);
    const Eigen::Vector3d negative = negativeOnBeam(point, sensor, d);
    const Eigen::Vector3d beam = point - sensor;
    const Eigen::Vector3d offset = negative - sensor;
    EXPECT_NEAR(beam.normalized().cross(offset).norm(), 0.0, 1e-9);
    EXPECT_GT(offset.dot(beam), 0.0) << "not past the sensor";
    EXPECT_NEAR((point - negative).norm(), std::min(d, 0.95 * beam.norm()), 1e-9);
  }
}

TEST(OccupancyEvaluation, AucOfPerfectReversedRandomAndTiedScorers) {
  ScoredSamples samples;
  std::mt19937_64 random(3);
  for (int i = 0; i < 20000; ++i) {
    samples.positive.push_back(static_cast<std::uint8_t>(i % 2));
    samples.scores.push_back(static_cast<double>(random() >> 11) * 0x1.0p-53 + (i % 2));
  }
  EXPECT_DOUBLE_EQ(areaUnderRoc(samples), 1.0);
  for (double& s : samples.scores) {
    s = -s;
  }
  EXPECT_DOUBLE_EQ(areaUnderRoc(samples), 0.0);
  for (double& s : samples.scores) {
    s = static_cast<double>(random() >> 11) * 0x1.0p-53;
  }
  EXPECT_NEAR(areaUnderRoc(samples), 0.5, 0.02);
  std::fill(samples.scores.begin(), samples.scores.end(), 0.3);
  EXPECT_DOUBLE_EQ(areaUnderRoc(samples), 0.5);
  const auto curve = thresholdCurve(samples, {0.0, 0.5});
  EXPECT_EQ(curve[0].truePositiveRate, 1.0);
  EXPECT_EQ(curve[0].falsePositiveRate, 1.0);
  EXPECT_EQ(curve[0].accuracy, 0.5);
  EXPECT_EQ(curve[1].truePositiveRate, 0.0);
  EXPECT_EQ(curve[1].precision, 1.0) << "nothing called occupied";
}

// A wall 5 m in front of the sensor: occupied at the wall, free in front, unknown behind.
TEST(OctomapOccupancy, RayCastingMarksTheWallOccupiedAndTheBeamsFree) {
  std::vector<Eigen::Vector3d> wall;
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      wall.emplace_back(5.0, 0.05 * i, 0.05 * j);
    }
  }
  const OctomapOccupancy map(cloudOf(wall), Eigen::Vector3d::Zero(), 0.1);
  EXPECT_GT(map.score(Eigen::Vector3d(5.0, 0.3, -0.2)), 0.5);
  EXPECT_LT(map.score(Eigen::Vector3d(2.5, 0.1, 0.05)), 0.5);
  EXPECT_EQ(map.score(Eigen::Vector3d(8.0, 0.0, 0.0)), 0.5);
  EXPECT_GT(map.occupiedLeaves(), 100U);
  EXPECT_THROW(OctomapOccupancy(cloudOf(wall), Eigen::Vector3d::Zero(), 0.0), ParameterError);
}

// The paper's findings on a real single-position scan: NDT-Grid worse at fine cells than at 1 m,
// NDT-Interpolated at least as good as the grid, occupancy precision falling with the cell size.
TEST(OccupancyEvaluation, ReproducesThePapersFindingsOnKitti) {
  const std::string path = test::sharedFile("kitti_seq/0000000000.pcd");
  LIDARSCOPE_REQUIRE_SHARED(path);
  const PointCloud cloud = io::readCloud(path).cloud;
  OccupancyEvaluationOptions options;
  options.cellSizes = {0.25, 1.0};
  options.folds = 3;
  const OccupancyEvaluation report = evaluateOccupancy(cloud, Eigen::Vector3d::Zero(), options);
  const auto result = [&report](OccupancyModelKind kind, double cell) {
    for (const auto& r : report.results) {
      if (r.model == kind && r.cellSize == cell) {
        return r;
      }
    }
    return OccupancyModelResult{};
  };
  EXPECT_LT(result(OccupancyModelKind::NdtGrid, 0.25).auc,
            result(OccupancyModelKind::NdtGrid, 1.0).auc - 0.05);
  for (double cell : {0.25, 1.0}) {
    EXPECT_GE(result(OccupancyModelKind::NdtInterpolated, cell).auc,
              result(OccupancyModelKind::NdtGrid, cell).auc);
    EXPECT_GT(result(OccupancyModelKind::NdtOctree, cell).auc, 0.9);
  }
  EXPECT_GT(result(OccupancyModelKind::Octomap, 0.25).precision,
            result(OccupancyModelKind::Octomap, 1.0).precision + 0.1);
  EXPECT_EQ(report.positives, cloud.size());
}

TEST(OccupancyEvaluation, IsDeterministicAndRefusesBadOptions) {
  const PointCloud cloud = test::flatGround(3000, 10, 10, 0.02, 17);
  OccupancyEvaluationOptions options;
  options.cellSizes = {1.0};
  options.folds = 3;
  options.models = {OccupancyModelKind::NdtGrid, OccupancyModelKind::NdtInterpolated};
  const Eigen::Vector3d sensor(0, 0, 2);
  const auto a = evaluateOccupancy(cloud, sensor, options);
  const auto b = evaluateOccupancy(cloud, sensor, options);
  ASSERT_EQ(a.results.size(), 2U);
  EXPECT_EQ(a.results[0].auc, b.results[0].auc);
  EXPECT_GT(a.results[1].auc, 0.9) << "negatives 1-3 m above the ground are easy";
  options.folds = 1;
  EXPECT_THROW(evaluateOccupancy(cloud, sensor, options), ParameterError);
  options.folds = 3;
  options.cellSizes = {-1.0};
  EXPECT_THROW(evaluateOccupancy(cloud, sensor, options), ParameterError);
}

}  // namespace
}  // namespace lidarscope::core
