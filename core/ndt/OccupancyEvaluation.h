#pragma once
// The ICRA 2011 accuracy protocol (algorithms.md §5): k-fold cross-validation on one scan with a
// known sensor origin. Models are built from k-1 folds; the held-out fold gives the positives,
// and each held-out point moved toward the sensor along its beam by U(1, 3) m (never past the
// origin) gives a negative. Scores over all folds make one ROC per model and cell size.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/ndt/NdtCell.h"

namespace lidarscope::core {

enum class OccupancyModelKind { NdtGrid, NdtOctree, NdtInterpolated, Octomap };
std::string_view occupancyModelName(
    OccupancyModelKind kind) noexcept;  ///< ndt-grid, ndt-octree, ndt-interp, octomap
OccupancyModelKind parseOccupancyModel(std::string_view name);
std::vector<OccupancyModelKind> allOccupancyModels();

/// Scores of positives (label true) and negatives, and the curves made from them.
struct ScoredSamples {
  std::vector<double> scores;
  std::vector<std::uint8_t> positive;
};

/// Area under the ROC curve: P(score of a random positive > a random negative), ties counting one
/// half (Mann-Whitney). 1 for a perfect scorer, 0.5 for a random one.
double areaUnderRoc(const ScoredSamples& samples);

struct ThresholdPoint {
  double threshold = 0.0;
  double truePositiveRate = 0.0;  ///< occupied when score > threshold
  double falsePositiveRate = 0.0;
  double accuracy = 0.0;
  double precision = 1.0;  ///< 1 when nothing is called occupied
};
/// The curve at each threshold (ascending).
std::vector<ThresholdPoint> thresholdCurve(const ScoredSamples& samples,
                                           const std::vector<double>& thresholds);
/// 0, 1e-6 .. 1e-2 in decades, then 0.01 steps to 1: fine where NDT scores crowd near 0.
std::vector<double> defaultThresholds();

/// A negative for `point`: moved toward `sensor` by `distance`, stopping short of the sensor (at
/// most 95 % of the way) so that it stays on the beam.
Eigen::Vector3d negativeOnBeam(const Eigen::Vector3d& point, const Eigen::Vector3d& sensor,
                               double distance);

struct OccupancyEvaluationOptions {
  std::vector<double> cellSizes = {0.5, 1.0, 2.0, 4.0};  ///< octree levels below 4 m roots
  std::vector<OccupancyModelKind> models = allOccupancyModels();
  int folds = 10;
  std::uint64_t seed = 1;
  double negativeMin = 1.0;  ///< metres toward the sensor
  double negativeMax = 3.0;
  NdtOptions ndt;                   ///< cellSize is taken from cellSizes
  double ndtThreshold = 0.1;        ///< the paper's operating threshold for NDT
  double occupancyThreshold = 0.5;  ///< and for OctoMap
  int threads = 0;
  void validate() const;
};

struct OccupancyModelResult {
  OccupancyModelKind model = OccupancyModelKind::NdtGrid;
  double cellSize = 0.0;
  double auc = 0.0;
  double threshold = 0.0;  ///< the operating threshold the next two are taken at
  double accuracy = 0.0;
  double precision = 0.0;
  double buildSeconds = 0.0;      ///< median over folds
  double queriesPerSecond = 0.0;  ///< positives + negatives scored per second (all threads)
  std::size_t cells = 0;          ///< median over folds
  std::vector<ThresholdPoint> curve;
};

struct OccupancyEvaluation {
  std::size_t points = 0;
  std::size_t positives = 0;
  std::size_t negatives = 0;
  std::vector<OccupancyModelResult> results;  ///< per model, per cell size
};

/// Runs the protocol on `cloud` with the sensor at `sensorWorld` (world frame). Progress "folds".
OccupancyEvaluation evaluateOccupancy(const PointCloud& cloud, const Eigen::Vector3d& sensorWorld,
                                      const OccupancyEvaluationOptions& options,
                                      TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
