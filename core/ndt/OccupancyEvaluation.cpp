#include "core/ndt/OccupancyEvaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>

#include "core/cloud/CloudSubset.h"
#include "core/common/Error.h"
#include "core/common/Quantiles.h"
#include "core/ndt/NdtGrid.h"
#include "core/ndt/NdtOctree.h"
#include "core/ndt/OctomapOccupancy.h"

namespace lidarscope::core {

namespace {
double seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::unique_ptr<OccupancyModel> buildModel(OccupancyModelKind kind, const PointCloud& cloud,
                                           const Eigen::Vector3d& sensorLocal,
                                           const NdtOptions& ndt, int threads, TaskContext& task) {
  switch (kind) {
    case OccupancyModelKind::NdtGrid:
      return std::make_unique<NdtGrid>(cloud, ndt, threads, task);
    case OccupancyModelKind::NdtOctree:
      return std::make_unique<NdtOctree>(cloud, ndt, threads, task);
    case OccupancyModelKind::NdtInterpolated:
      return std::make_unique<NdtInterpolated>(cloud, ndt, threads, task);
    case OccupancyModelKind::Octomap:
      return std::make_unique<OctomapOccupancy>(cloud, sensorLocal, ndt.cellSize);
  }
  throw ParameterError("unknown occupancy model");
}
}  // namespace

std::string_view occupancyModelName(OccupancyModelKind kind) noexcept {
  switch (kind) {
    case OccupancyModelKind::NdtGrid:
      return "ndt-grid";
    case OccupancyModelKind::NdtOctree:
      return "ndt-octree";
    case OccupancyModelKind::NdtInterpolated:
      return "ndt-interp";
    case OccupancyModelKind::Octomap:
      return "octomap";
  }
  return "?";
}

std::vector<OccupancyModelKind> allOccupancyModels() {
  return {OccupancyModelKind::NdtGrid, OccupancyModelKind::NdtOctree,
          OccupancyModelKind::NdtInterpolated, OccupancyModelKind::Octomap};
}

OccupancyModelKind parseOccupancyModel(std::string_view name) {
  for (OccupancyModelKind kind : allOccupancyModels()) {
    if (name == occupancyModelName(kind)) {
      return kind;
    }
  }
  throw ParameterError("unknown map model '" + std::string(name) +
                       "' (ndt-grid, ndt-octree, ndt-interp, octomap)");
}

double areaUnderRoc(const ScoredSamples& samples) {
  std::vector<std::size_t> order(samples.scores.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return samples.scores[a] < samples.scores[b]; });
  // Mann-Whitney: sum over positives of (negatives below + half the negatives tied).
  double below = 0.0;  // negatives with a strictly lower score
  double pairs = 0.0;
  std::size_t positives = 0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    std::size_t tiedPositives = 0;
    std::size_t tiedNegatives = 0;
    while (j < order.size() && samples.scores[order[j]] == samples.scores[order[i]]) {
      (samples.positive[order[j]] != 0 ? tiedPositives : tiedNegatives) += 1;
      ++j;
    }
    pairs +=
        static_cast<double>(tiedPositives) * (below + 0.5 * static_cast<double>(tiedNegatives));
    below += static_cast<double>(tiedNegatives);
    positives += tiedPositives;
    i = j;
  }
  const double negatives = below;
  return positives == 0 || negatives == 0 ? 0.5
                                          : pairs / (static_cast<double>(positives) * negatives);
}

std::vector<double> defaultThresholds() {
  std::vector<double> t = {0.0, 1e-6, 1e-5, 1e-4, 1e-3};
  for (int i = 1; i <= 100; ++i) {
    t.push_back(i / 100.0);
  }
  return t;
}

std::vector<ThresholdPoint> thresholdCurve(const ScoredSamples& samples,
                                           const std::vector<double>& thresholds) {
  // Sorted scores per label; counts above a threshold by binary search.
  std::vector<double> positive;
  std::vector<double> negative;
  for (std::size_t i = 0; i < samples.scores.size(); ++i) {
    (samples.positive[i] != 0 ? positive : negative).push_back(samples.scores[i]);
  }
  std::sort(positive.begin(), positive.end());
  std::sort(negative.begin(), negative.end());
  const auto above = [](const std::vector<double>& sorted, double t) {
    return static_cast<double>(sorted.end() - std::upper_bound(sorted.begin(), sorted.end(), t));
  };
  const double p = static_cast<double>(positive.size());
  const double n = static_cast<double>(negative.size());
  std::vector<ThresholdPoint> curve;
  for (double t : thresholds) {
    ThresholdPoint point;
    point.threshold = t;
    const double tp = above(positive, t);
    const double fp = above(negative, t);
    point.truePositiveRate = p > 0 ? tp / p : 0.0;
    point.falsePositiveRate = n > 0 ? fp / n : 0.0;
    point.accuracy = p + n > 0 ? (tp + (n - fp)) / (p + n) : 0.0;
    point.precision = tp + fp > 0 ? tp / (tp + fp) : 1.0;
    curve.push_back(point);
  }
  return curve;
}

Eigen::Vector3d negativeOnBeam(const Eigen::Vector3d& point, const Eigen::Vector3d& sensor,
                               double distance) {
  const Eigen::Vector3d beam = point - sensor;
  const double length = beam.norm();
  if (!(length > 0.0)) {
    return point;
  }
  const double moved = std::min(distance, 0.95 * length);
  return point - beam * (moved / length);
}

void OccupancyEvaluationOptions::validate() const {
  if (cellSizes.empty()) {
    throw ParameterError("ndt-eval: give at least one cell size");
  }
  for (double c : cellSizes) {
    NdtOptions check = ndt;
    check.cellSize = c;
    check.octreeRootSize = std::max(ndt.octreeRootSize, c);
    check.validate();
  }
  if (folds < 2) {
    throw ParameterError("ndt-eval: cross-validation needs at least 2 folds");
  }
  if (!(negativeMin > 0.0 && negativeMax >= negativeMin)) {
    throw ParameterError("ndt-eval: negatives need 0 < min <= max distance toward the sensor");
  }
  if (models.empty()) {
    throw ParameterError("ndt-eval: give at least one model");
  }
}

OccupancyEvaluation evaluateOccupancy(const PointCloud& cloud, const Eigen::Vector3d& sensorWorld,
                                      const OccupancyEvaluationOptions& options,
                                      TaskContext& task) {
  options.validate();
  if (cloud.size() < static_cast<std::size_t>(options.folds)) {
    throw ParameterError("ndt-eval: the cloud has " + std::to_string(cloud.size()) +
                         " points, fewer than the " + std::to_string(options.folds) + " folds");
  }
  const Eigen::Vector3d sensor = sensorWorld - cloud.origin();
  // Random partition into folds and one negative per point, both from the seed.
  std::mt19937_64 random(options.seed);
  std::vector<std::uint32_t> order(cloud.size());
  std::iota(order.begin(), order.end(), 0U);
  for (std::size_t i = order.size(); i > 1; --i) {  // Fisher-Yates with our own draws
    std::swap(order[i - 1], order[random() % i]);
  }
  std::vector<Eigen::Vector3d> negatives(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;
    negatives[i] =
        negativeOnBeam(cloud.localPoint(i).cast<double>(), sensor,
                       options.negativeMin + u * (options.negativeMax - options.negativeMin));
  }
  const auto folds = static_cast<std::size_t>(options.folds);
  std::vector<int> foldOf(cloud.size());
  for (std::size_t r = 0; r < order.size(); ++r) {
    foldOf[order[r]] = static_cast<int>(r % folds);
  }

  OccupancyEvaluation report;
  report.points = cloud.size();
  const std::size_t runs = options.cellSizes.size() * options.models.size();
  std::vector<ScoredSamples> samples(runs);
  std::vector<std::vector<double>> buildTimes(runs);
  std::vector<std::vector<double>> cellCounts(runs);
  std::vector<double> queryTime(runs, 0.0);
  task.reportProgress(0.0, "folds");
  for (std::size_t fold = 0; fold < folds; ++fold) {
    std::vector<std::uint32_t> training;
    std::vector<Eigen::Vector3d> queries;
    std::vector<std::uint8_t> labels;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (static_cast<std::size_t>(foldOf[i]) == fold) {
        queries.push_back(cloud.localPoint(i).cast<double>());
        labels.push_back(1);
        queries.push_back(negatives[i]);
        labels.push_back(0);
      } else {
        training.push_back(static_cast<std::uint32_t>(i));
      }
    }
    const PointCloud trainingCloud = subsetOf(cloud, training);
    for (std::size_t c = 0; c < options.cellSizes.size(); ++c) {
      NdtOptions ndt = options.ndt;
      ndt.cellSize = options.cellSizes[c];
      ndt.octreeRootSize = std::max(ndt.octreeRootSize, ndt.cellSize);
      for (std::size_t m = 0; m < options.models.size(); ++m) {
        task.checkCancelled();
        const std::size_t run = c * options.models.size() + m;
        const auto buildStart = std::chrono::steady_clock::now();
        const auto model =
            buildModel(options.models[m], trainingCloud, sensor, ndt, options.threads, task);
        buildTimes[run].push_back(seconds(buildStart));
        cellCounts[run].push_back(static_cast<double>(model->cellCount()));
        const auto queryStart = std::chrono::steady_clock::now();
        const std::vector<double> scores = model->scoreAll(queries, options.threads);
        queryTime[run] += seconds(queryStart);
        samples[run].scores.insert(samples[run].scores.end(), scores.begin(), scores.end());
        samples[run].positive.insert(samples[run].positive.end(), labels.begin(), labels.end());
      }
    }
    task.reportProgress(static_cast<double>(fold + 1) / static_cast<double>(folds), "folds");
  }
  const std::vector<double> thresholds = defaultThresholds();
  for (std::size_t c = 0; c < options.cellSizes.size(); ++c) {
    for (std::size_t m = 0; m < options.models.size(); ++m) {
      const std::size_t run = c * options.models.size() + m;
      OccupancyModelResult result;
      result.model = options.models[m];
      result.cellSize = options.cellSizes[c];
      result.auc = areaUnderRoc(samples[run]);
      result.curve = thresholdCurve(samples[run], thresholds);
      result.threshold = result.model == OccupancyModelKind::Octomap ? options.occupancyThreshold
                                                                     : options.ndtThreshold;
      const ThresholdPoint operating = thresholdCurve(samples[run], {result.threshold}).front();
      result.accuracy = operating.accuracy;
      result.precision = operating.precision;
      result.buildSeconds = quantiles(buildTimes[run]).median;
      result.cells = static_cast<std::size_t>(quantiles(cellCounts[run]).median);
      result.queriesPerSecond =
          queryTime[run] > 0.0 ? static_cast<double>(samples[run].scores.size()) / queryTime[run]
                               : 0.0;
      report.results.push_back(std::move(result));
    }
  }
  report.positives = cloud.size();
  report.negatives = cloud.size();
  return report;
}

}  // namespace lidarscope::core
