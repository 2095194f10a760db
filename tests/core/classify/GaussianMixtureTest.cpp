// The EM fit of Gaussian mixtures (algorithms.md §4): oracles on blobs of known shape.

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

TEST(GaussianMixture, BicChoosesTheNumberOfBlobs) {
  // Three Gaussian blobs: BIC's lowest is three components, the count that made the data.
  MixtureFitOptions options;
  options.components = 6;
  std::vector<double> bic;
  const Eigen::MatrixXd blobs = threeBlobs(400, 91);
  const GaussianMixture chosen = GaussianMixture::fitByBic(blobs, options, &bic);
  ASSERT_EQ(bic.size(), 6U);
  EXPECT_EQ(chosen.components().size(), 3U);
  EXPECT_EQ(std::min_element(bic.begin(), bic.end()) - bic.begin(), 2);
  EXPECT_DOUBLE_EQ(chosen.bic(static_cast<std::size_t>(blobs.cols())), bic[2]);
  // One blob: one component (more only add parameters).
  const Eigen::MatrixXd one = blobs.leftCols(400);
  EXPECT_EQ(GaussianMixture::fitByBic(one, options).components().size(), 1U);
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

}  // namespace
}  // namespace lidarscope::core
