// The scale refinement by predicted error (PredictedErrorRefinement.h): against brute force over
// k on a surface its quadric describes exactly, on a plane (the largest k), and at a crease (it
// does not reach across).

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/scale/PredictedErrorRefinement.h"

namespace lidarscope::core {
namespace {

/// `count` points uniform on the square [-half, half]^2 with height surface(u, v) plus Gaussian
/// noise, as offsets from the origin (the query point, kept noise-free), nearest first.
template <typename Surface>
std::vector<Eigen::Vector3f> sortedSamples(std::size_t count, double half, double noise,
                                           Surface surface, std::uint32_t seed = 3) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-half, half);
  std::normal_distribution<double> gaussian(0.0, noise);
  std::vector<Eigen::Vector3f> offsets = {Eigen::Vector3f::Zero()};
  for (std::size_t i = 1; i < count; ++i) {
    const double u = uniform(random);
    const double v = uniform(random);
    offsets.emplace_back(
        static_cast<float>(u), static_cast<float>(v),
        static_cast<float>(surface(u, v) + (noise > 0.0 ? gaussian(random) : 0.0)));
  }
  std::sort(offsets.begin(), offsets.end(), [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return a.squaredNorm() < b.squaredNorm();
  });
  return offsets;
}

/// The PCA normal of the k nearest and its angle (radians) to +z.
Eigen::Vector3d pcaNormal(const std::vector<Eigen::Vector3f>& offsets, int k) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < k; ++i) {
    mean += offsets[static_cast<std::size_t>(i)].cast<double>();
  }
  mean /= k;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector3d d = offsets[static_cast<std::size_t>(i)].cast<double>() - mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d n = solver.eigenvectors().col(0);
  return n.z() < 0.0 ? Eigen::Vector3d(-n) : n;
}
double angleToVertical(const std::vector<Eigen::Vector3f>& offsets, int k) {
  return std::acos(std::min(1.0, pcaNormal(offsets, k).z()));
}

RefinementFrame frameAt(const std::vector<Eigen::Vector3f>& offsets, int k) {
  const Eigen::Vector3d n = pcaNormal(offsets, k);
  const Eigen::Vector3d t = n.unitOrthogonal();
  return {t, n.cross(t), n};
}

TEST(PredictedErrorRefinement, OnAQuadricItFindsTheBestKOfBruteForce) {
  // A saddle-free paraboloid with unequal curvatures, barely noisy: the quadric is the surface,
  // so the predicted tilt is the true one and the choice should be (near) the best actual k.
  const double noise = 1e-4;
  const auto offsets =
      sortedSamples(400, 0.5, noise, [](double u, double v) { return u * u + 0.25 * v * v; });
  const int kStart = 40, kLow = 10, kTop = 150;
  PredictedErrorRefinement refinement;
  const int chosen =
      refinement.refine(offsets, kStart, kLow, kTop, frameAt(offsets, kStart), noise);
  ASSERT_GE(chosen, kLow);
  ASSERT_LE(chosen, kTop);
  std::vector<double> errors;
  for (int k = kLow; k <= kTop; ++k) {
    errors.push_back(angleToVertical(offsets, k));
  }
  const double best = *std::min_element(errors.begin(), errors.end());
  std::vector<double> sorted = errors;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 10, sorted.end());
  const double tenthPercentile = sorted[sorted.size() / 10];
  const double got = angleToVertical(offsets, chosen);
  EXPECT_LE(got, tenthPercentile) << "chosen k " << chosen;
  EXPECT_LE(got, 2.0 * best + 1e-4) << "chosen k " << chosen << ", best " << best;
  EXPECT_LT(got, 0.5 * angleToVertical(offsets, kStart));
}

TEST(PredictedErrorRefinement, AFlatSurfaceTakesTheLargestK) {
  const double noise = 0.01;
  const auto offsets = sortedSamples(300, 1.0, noise, [](double, double) { return 0.0; });
  PredictedErrorRefinement refinement;
  EXPECT_EQ(refinement.refine(offsets, 30, 10, 200, frameAt(offsets, 30), noise), 200);
  // Fewer neighbours than asked: the largest there is.
  const std::vector<Eigen::Vector3f> few(offsets.begin(), offsets.begin() + 120);
  EXPECT_EQ(refinement.refine(few, 30, 10, 200, frameAt(few, 30), noise), 120);
}

TEST(PredictedErrorRefinement, KeepsTheStartWithoutNoiseOrAFit) {
  const auto offsets = sortedSamples(300, 1.0, 0.01, [](double, double) { return 0.0; });
  PredictedErrorRefinement refinement;
  EXPECT_EQ(refinement.refine(offsets, 30, 10, 200, frameAt(offsets, 30), 0.0), 30);  // sigma_n = 0
  EXPECT_EQ(refinement.refine(offsets, 8, 5, 200, frameAt(offsets, 8), 0.01),
            8);  // too few for a quadric
  // The noise is ten times what sigma_n claims: no quadric fits, the start stands.
  EXPECT_EQ(refinement.refine(offsets, 30, 10, 200, frameAt(offsets, 30), 0.001), 30);
}

TEST(PredictedErrorRefinement, DoesNotReachAcrossACrease) {
  // A roof ridge at u = 0.3 (30 degree faces); the query point at the origin lies on the near
  // face 0.3 m from it. The quadric fits until the far face enters, so the chosen neighbourhood
  // stays (nearly) on the near face, where a plane has no bias at all.
  const double noise = 0.005;
  const double slope = std::tan(30.0 * M_PI / 180.0);
  const auto offsets = sortedSamples(
      1500, 1.0, noise, [slope](double u, double) { return u < 0.3 ? 0.0 : -slope * (u - 0.3); });
  PredictedErrorRefinement refinement;
  const int chosen = refinement.refine(offsets, 30, 10, 600, frameAt(offsets, 30), noise);
  const double reach = offsets[static_cast<std::size_t>(chosen - 1)].norm();
  EXPECT_LT(reach, 0.36) << "chosen k " << chosen;
  EXPECT_LT(angleToVertical(offsets, chosen), 0.01);
  EXPECT_GT(angleToVertical(offsets, 600), 0.05);  // what reaching across would have cost
}

}  // namespace
}  // namespace lidarscope::core
