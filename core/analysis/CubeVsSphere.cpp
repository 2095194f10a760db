#include "core/analysis/CubeVsSphere.h"

#include <algorithm>
#include <cmath>

#include "core/common/Parallel.h"
#include "core/features/EigenFeatures.h"
#include "core/grid/Moments.h"
#include "core/index/PointIndex.h"

namespace lidarscope::core {

namespace {
struct Sample {
  bool valid = false;
  double ratio = 0.0;
  double spread = 0.0;
  double difference[3] = {0, 0, 0};
  double angle = 0.0;
  bool agree = false;
};
}  // namespace

int dominantSaliency(const float lambda[3]) noexcept {
  const float scatter = lambda[2];
  const float linear = lambda[0] - lambda[1];
  const float surface = lambda[1] - lambda[2];
  if (scatter >= linear && scatter >= surface) {
    return 0;
  }
  return linear >= surface ? 1 : 2;
}

CubeVsSphereReport compareCubeWithSphere(const PointCloud& cloud, const FeatureRun& run,
                                         std::size_t stride, TaskContext& task) {
  stride = std::max<std::size_t>(stride, 1);
  const auto& pointVoxel = run.grid().pointVoxel();
  const auto radius = static_cast<float>(run.settings().supportRadius);
  const auto minPoints = static_cast<std::size_t>(run.settings().minSupportPoints);
  const PointIndex index(cloud);
  const std::size_t count = (cloud.size() + stride - 1) / stride;
  std::vector<Sample> samples(count);
  parallelChunks(count, 1024, run.settings().threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    std::vector<std::uint32_t> ball;
    for (std::size_t s = begin; s < end; ++s) {
      const std::size_t p = s * stride;
      const EigenFeature& cube = run.features()[pointVoxel[p]];
      index.radius(cloud.localPoint(p), radius, ball);
      if (!cube.valid || ball.size() < minPoints) {
        continue;
      }
      // Centred on the query point: small numbers, double sums.
      Moments moments;
      const Eigen::Vector3d centre = cloud.localPoint(p).cast<double>();
      for (std::uint32_t q : ball) {
        moments.add(cloud.localPoint(q).cast<double>() - centre);
      }
      const EigenFeature exact = decompose(moments.covariance());
      Sample& sample = samples[s];
      sample.ratio = static_cast<double>(cube.supportPoints) / static_cast<double>(ball.size());
      const double ballSum =
          static_cast<double>(exact.lambda[0]) + exact.lambda[1] + exact.lambda[2];
      const double cubeSum = static_cast<double>(cube.lambda[0]) + cube.lambda[1] + cube.lambda[2];
      if (ballSum <= 0 || cubeSum <= 0) {
        continue;
      }
      sample.valid = true;
      sample.spread = cubeSum / ballSum;
      for (int i = 0; i < 3; ++i) {
        sample.difference[i] = std::fabs(cube.lambda[i] / cubeSum - exact.lambda[i] / ballSum);
      }
      const double cosine = std::min(1.0, static_cast<double>(std::fabs(cube.e2.dot(exact.e2))));
      sample.angle = std::acos(cosine) * 180.0 / M_PI;
      sample.agree = dominantSaliency(cube.lambda) == dominantSaliency(exact.lambda);
    }
  });
  CubeVsSphereReport report;
  std::vector<double> ratios;
  std::vector<double> spreads;
  std::vector<double> differences[3];
  std::vector<double> angles;
  std::size_t agree = 0;
  for (const Sample& sample : samples) {
    if (!sample.valid) {
      continue;
    }
    ratios.push_back(sample.ratio);
    spreads.push_back(sample.spread);
    for (int i = 0; i < 3; ++i) {
      differences[i].push_back(sample.difference[i]);
    }
    angles.push_back(sample.angle);
    agree += sample.agree ? 1 : 0;
  }
  report.sampled = ratios.size();
  report.cubeToBallPoints = quantiles(ratios).median;
  report.spreadRatio = quantiles(spreads).median;
  for (int i = 0; i < 3; ++i) {
    report.eigenvalueDifference[i] = quantiles(differences[i]);
  }
  report.normalAngleDegrees = quantiles(angles);
  report.saliencyAgreement =
      report.sampled > 0 ? static_cast<double>(agree) / static_cast<double>(report.sampled) : 0.0;
  return report;
}

}  // namespace lidarscope::core
