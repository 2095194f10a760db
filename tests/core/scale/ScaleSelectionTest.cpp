// Scale selection (algorithms.md §4): the Mitra formula's oracle and optimality, the edge cases,
// curvature estimates on spheres, the PCA normal error of a disc, traces that follow the stated
// iteration, eigenentropy and dimensionality against brute force, determinism, and the quality
// targets of issue 6 on the synthetic surfaces.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/NormalError.h"
#include "core/analysis/SyntheticSurfaces.h"
#include "core/common/Error.h"
#include "core/grid/Moments.h"
#include "core/index/PointIndex.h"
#include "core/scale/MitraRadius.h"
#include "core/scale/ScaleSelection.h"
#include "core/scale/SortedNeighbourhood.h"

namespace lidarscope::core {
namespace {

MitraConstants unitConstants(double sigma) {
  MitraConstants c;
  c.sensorNoise = sigma;
  c.epsilon = 0.1;
  c.c1 = 1.0;
  c.c2 = 1.0;
  return c;
}

PointCloud synthetic(SyntheticShape shape, std::size_t points, double noise,
                     double densityRatio = 1.0, std::uint64_t seed = 1) {
  SyntheticOptions options;
  options.shape = shape;
  options.points = points;
  options.noise = noise;
  options.densityRatio = densityRatio;
  options.seed = seed;
  return makeSyntheticSurface(options);
}

TEST(MitraRadius, MatchesTheOracle) {
  // algorithms.md: c1 = c2 = 1, kappa = 1, sigma_n = 0.01, rho = 1000, eps = 0.1 -> 0.1032 m.
  EXPECT_NEAR(mitraOptimalRadius(1.0, 1000.0, unitConstants(0.01)), 0.1032, 5e-5);
}

TEST(MitraRadius, MinimisesTheBound) {
  for (double kappa : {0.2, 1.0, 5.0}) {
    for (double rho : {50.0, 1000.0}) {
      const MitraConstants c = unitConstants(0.02);
      const double r = mitraOptimalRadius(kappa, rho, c);
      const double h = 1e-6 * r;
      const double slope =
          (mitraErrorBound(r + h, kappa, rho, c) - mitraErrorBound(r - h, kappa, rho, c)) / (2 * h);
      EXPECT_NEAR(slope, 0.0, 1e-6 * kappa) << "kappa " << kappa << " rho " << rho;
      EXPECT_LT(mitraErrorBound(r, kappa, rho, c), mitraErrorBound(0.9 * r, kappa, rho, c));
      EXPECT_LT(mitraErrorBound(r, kappa, rho, c), mitraErrorBound(1.1 * r, kappa, rho, c));
    }
  }
}

TEST(MitraRadius, EdgeCases) {
  EXPECT_EQ(mitraOptimalRadius(1.0, 100.0, unitConstants(0.0)), 0.0);
  EXPECT_TRUE(std::isinf(mitraOptimalRadius(0.0, 100.0, unitConstants(0.01))));
}

TEST(ScaleSelection, NoNoiseChoosesKMinAndFlatChoosesKMax) {
  ScaleParameters p;
  p.kMin = 12;
  p.kMax = 60;
  p.mitra.sensorNoise = 0.0;  // r* = 0: the smallest neighbourhood
  const PointCloud sphere = synthetic(SyntheticShape::Sphere, 3000, 0.0);
  for (const PointScale& s : selectScales(sphere, p).scales) {
    ASSERT_EQ(s.k, 12);
  }
  p.mitra.sensorNoise = 0.01;  // a noise-free plane reads kappa = 0: the largest
  const PointCloud plane = synthetic(SyntheticShape::Plane, 3000, 0.0);
  const ScaleResult flat = selectScales(plane, p);
  for (const PointScale& s : flat.scales) {
    ASSERT_GE(s.k, 59);  // dampened: settles once a step is under half a point
    ASSERT_TRUE(s.converged);
  }
}

TEST(ScaleSelection, TheLargestKFollowsTheDensity) {
  // The plane is 4 x 4 m: 8,000 points are 500 points/m^2, so 0.8 m holds about 1,005 of them.
  ScaleParameters p;
  const PointCloud dense = synthetic(SyntheticShape::Plane, 8000, 0.0);
  const int k = resolveKMax(PointIndex(dense), p);
  EXPECT_NEAR(k, 500.0 * M_PI * 0.64, 0.15 * 1005) << "the count within 0.8 m";
  const ScaleResult chosen = selectScales(dense, p);
  EXPECT_EQ(chosen.kMax, k);
  const auto largest =
      std::max_element(chosen.scales.begin(), chosen.scales.end(),
                       [](const PointScale& a, const PointScale& b) { return a.k < b.k; });
  EXPECT_GE(largest->k, k - 1) << "the flat plane uses it";
  // Sparse (30 points/m^2) and very dense (20,000) clouds stay within the floor and the ceiling.
  EXPECT_EQ(resolveKMax(PointIndex(synthetic(SyntheticShape::Plane, 480, 0.0)), p),
            ScaleParameters::kMaxFloor);
  EXPECT_EQ(resolveKMax(PointIndex(synthetic(SyntheticShape::Plane, 320000, 0.0)), p),
            ScaleParameters::kMaxCeiling);
  p.kMax = 77;  // an expert's count is kept
  EXPECT_EQ(resolveKMax(PointIndex(dense), p), 77);
}

// Both estimates read 1/R on spheres of radius 1 and 2 (no noise, 40 nearest).
TEST(ScaleSelection, CurvatureOfASphereTendsToOneOverR) {
  for (CurvatureEstimate estimate :
       {CurvatureEstimate::Gumhold, CurvatureEstimate::NormalVariance}) {
    for (double radius : {1.0, 2.0}) {
      PointCloud cloud = synthetic(SyntheticShape::Sphere, 40000, 0.0);
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        cloud.x()[i] *= static_cast<float>(radius);
        cloud.y()[i] *= static_cast<float>(radius);
        cloud.z()[i] *= static_cast<float>(radius);
      }
      ScaleParameters p;
      p.curvature = estimate;
      p.mitra.sensorNoise = 0.0;  // nothing to subtract; k stays at 40 either way
      p.kMin = p.kMax = p.k0 = 40;
      const ScaleResult result = selectScales(cloud, p);
      double sum = 0.0;
      for (const PointScale& s : result.scales) {
        sum += s.curvature;
      }
      const double mean = sum / static_cast<double>(cloud.size());
      EXPECT_NEAR(mean * radius, 1.0, 0.1) << curvatureEstimateName(estimate) << " R " << radius;
    }
  }
}

// algorithms.md: mean angle ~ sqrt(pi/2) 2 sigma / (r sqrt N) for PCA on a noisy disc.
TEST(ScaleSelection, DiscNormalErrorMatchesTheory) {
  const double sigma = 0.01;
  const double r = 0.3;
  const PointCloud plane = synthetic(SyntheticShape::Plane, 64000, sigma, 1.0, 3);  // 4000 / m^2
  ScaleParameters p;
  p.method = ScaleMethod::FixedRadius;
  p.fixedRadius = r;
  const ScaleResult result = selectScales(plane, p);
  const std::vector<double> angles = normalAngles(plane, result.features);
  double sum = 0.0;
  double count = 0.0;
  double neighbours = 0.0;
  for (std::size_t i = 0; i < plane.size(); ++i) {
    if (std::fabs(plane.x()[i]) < 1.6F && std::fabs(plane.y()[i]) < 1.6F) {  // full discs only
      sum += angles[i] * M_PI / 180.0;
      neighbours += result.scales[i].k;
      count += 1.0;
    }
  }
  const double expected = std::sqrt(M_PI / 2.0) * 2.0 * sigma / (r * std::sqrt(neighbours / count));
  EXPECT_NEAR(sum / count, expected, 0.1 * expected);
}

int bruteForceCount(const PointCloud& cloud, std::size_t query, double radius) {
  int count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    count +=
        (cloud.localPoint(i) - cloud.localPoint(query)).squaredNorm() <= radius * radius ? 1 : 0;
  }
  return count;
}

// Every recorded iteration follows the stated rule: r* from the estimates, k* = points within r*
// (clamped), k(i+1) = k(i) + gamma (k* - k(i)) with gamma halved when the step reverses, stop
// when the rounded k no longer changes.
TEST(ScaleSelection, TracesFollowTheDampenedIteration) {
  const PointCloud cloud = synthetic(SyntheticShape::Cylinder, 4000, 0.02);
  ScaleParameters p;
  p.mitra.sensorNoise = 0.02;
  p.mitra.c1 = 1.0;
  p.dampening = 0.5;
  p.kMax = 80;
  for (std::uint32_t i = 0; i < 4000; i += 397) {
    p.tracePoints.push_back(i);
  }
  const ScaleResult result = selectScales(cloud, p);
  for (std::size_t t = 0; t < p.tracePoints.size(); ++t) {
    const auto& trace = result.traces[t];
    ASSERT_FALSE(trace.empty());
    double k = p.k0;
    double gamma = p.dampening;
    double lastStep = 0.0;
    for (std::size_t i = 0; i < trace.size(); ++i) {
      const ScaleIteration& step = trace[i];
      EXPECT_EQ(step.k, std::lround(k));
      EXPECT_DOUBLE_EQ(step.optimalRadius,
                       mitraOptimalRadius(step.curvature, step.density, p.mitra));
      // 1e-5 relative: the tree compares float distances.
      const int within = bruteForceCount(cloud, p.tracePoints[t], step.optimalRadius * (1 - 1e-5));
      const int withinOuter =
          bruteForceCount(cloud, p.tracePoints[t], step.optimalRadius * (1 + 1e-5));
      EXPECT_GE(step.targetK, std::clamp(within, p.kMin, p.kMax));
      EXPECT_LE(step.targetK, std::clamp(withinOuter, p.kMin, p.kMax));
      const double move = step.targetK - k;
      gamma *= move * lastStep < 0.0 ? 0.5 : 1.0;
      lastStep = move;
      k += gamma * move;
    }
    const PointScale& s = result.scales[p.tracePoints[t]];
    EXPECT_EQ(s.iterations, trace.size());
    ASSERT_TRUE(s.converged);
    EXPECT_EQ(std::lround(k), trace.back().k);
  }
}

TEST(ScaleSelection, AProbeOfOnePointIsWhatTheWholeSelectionChose) {
  // Also on a 5 cm lattice (the Oakland blocks are stored on a 1 cm one), where equal distances
  // abound: the whole selection's block-shared neighbour lists and the probe's tree query order
  // ties alike.
  const PointCloud cloud = synthetic(SyntheticShape::Crease, 3000, 0.01);
  PointCloud lattice = cloud;
  for (std::vector<float>* axis : {&lattice.x(), &lattice.y(), &lattice.z()}) {
    for (float& v : *axis) {
      v = std::round(v * 20.0F) / 20.0F;
    }
  }
  ScaleParameters p;
  p.mitra.sensorNoise = 0.01;
  p.sensorOrigin = Eigen::Vector3d(0, 0, 5);
  for (std::uint32_t i = 0; i < 3000; i += 37) {
    p.tracePoints.push_back(i);
  }
  for (const PointCloud* shown : {static_cast<const PointCloud*>(&lattice), &cloud}) {
    const ScaleResult all = selectScales(*shown, p);
    const ScaleProbe probe(*shown, p);
    for (std::size_t t = 0; t < p.tracePoints.size(); ++t) {
      const std::uint32_t i = p.tracePoints[t];
      const ScaleProbe::Result one = probe.probe(i);
      EXPECT_EQ(one.scale.radius, all.scales[i].radius) << i;
      EXPECT_EQ(one.scale.k, all.scales[i].k);
      EXPECT_EQ(one.scale.iterations, all.scales[i].iterations);
      EXPECT_EQ(one.feature.e2, all.features[i].e2) << "oriented the same way";
      ASSERT_EQ(one.trace.size(), all.traces[t].size());
      for (std::size_t s = 0; s < one.trace.size(); ++s) {
        EXPECT_EQ(one.trace[s].k, all.traces[t][s].k);
        EXPECT_EQ(one.trace[s].targetK, all.traces[t][s].targetK);
      }
    }
  }
  const ScaleResult all = selectScales(cloud, p);
  const ScaleProbe probe(cloud, p);
  EXPECT_THROW(probe.probe(3000), ParameterError);
  const ScaleResult again = probe.selectAll();
  ASSERT_EQ(again.scales.size(), all.scales.size());
  for (std::size_t i = 0; i < all.scales.size(); i += 97) {
    EXPECT_EQ(again.scales[i].radius, all.scales[i].radius)
        << "selectAll on the probe's index is selectScales";
  }
}

// algorithms.md: with gamma < 1 the k sequence converges. With the seed's fixed gamma it need not
// (c1 = 1 on a noisy sphere: most points cycle between two k); halving on reversal always does.
TEST(ScaleSelection, DampenedIterationConverges) {
  const PointCloud cloud = synthetic(SyntheticShape::Sphere, 3000, 0.02);
  ScaleParameters p;
  p.mitra.sensorNoise = 0.02;
  p.mitra.c1 = 1.0;
  p.dampening = 0.5;
  p.maxIterations = 100;
  const ScaleResult adaptive = selectScales(cloud, p);
  EXPECT_EQ(adaptive.converged, cloud.size());
  p.adaptiveDampening = false;
  const ScaleResult fixed = selectScales(cloud, p);
  EXPECT_LT(fixed.converged, cloud.size() / 2);
}

double entropyOfNormalised(const Eigen::Vector3d& l) {
  double e = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double v = l[i] / l.sum();
    e -= v > 0 ? v * std::log(v) : 0.0;
  }
  return e;
}

std::vector<std::size_t> byDistance(const PointCloud& cloud, std::size_t query) {
  std::vector<std::size_t> order(cloud.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    order[i] = i;
  }
  const Eigen::Vector3f q = cloud.localPoint(query);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (cloud.localPoint(a) - q).squaredNorm() < (cloud.localPoint(b) - q).squaredNorm();
  });
  return order;
}

Eigen::Vector3d eigenvaluesOf(const PointCloud& cloud, const std::vector<std::size_t>& order,
                              std::size_t k, std::size_t query) {
  Moments m;
  for (std::size_t i = 0; i < k; ++i) {
    m.add((cloud.localPoint(order[i]) - cloud.localPoint(query)).cast<double>());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m.covariance(), Eigen::EigenvaluesOnly);
  const Eigen::Vector3d a = solver.eigenvalues().cwiseMax(0.0);
  return {a[2], a[1], a[0]};
}

TEST(ScaleSelection, EigenentropyIsTheArgminOverK) {
  const PointCloud cloud = synthetic(SyntheticShape::Junction, 2000, 0.01);
  ScaleParameters p;
  p.method = ScaleMethod::Eigenentropy;
  p.kMin = 10;
  p.kMax = 60;
  const ScaleResult result = selectScales(cloud, p);
  for (std::size_t q = 0; q < cloud.size(); q += 101) {
    const auto order = byDistance(cloud, q);
    int best = 0;
    double bestEntropy = std::numeric_limits<double>::infinity();
    std::vector<double> entropies(61, 0.0);
    for (int k = 10; k <= 60; ++k) {
      entropies[k] =
          entropyOfNormalised(eigenvaluesOf(cloud, order, static_cast<std::size_t>(k), q));
      if (entropies[k] < bestEntropy) {
        bestEntropy = entropies[k];
        best = k;
      }
    }
    // Equal up to rounding: the chosen k's entropy is the minimum.
    EXPECT_NEAR(entropies[result.scales[q].k], entropies[best], 1e-9) << "point " << q;
  }
}

TEST(ScaleSelection, DimensionalityIsTheArgminOverRadii) {
  const PointCloud cloud = synthetic(SyntheticShape::Crease, 3000, 0.01);
  ScaleParameters p;
  p.method = ScaleMethod::Dimensionality;
  p.radii = {0.15, 0.25, 0.4, 0.6};
  const ScaleResult result = selectScales(cloud, p);
  for (std::size_t q = 0; q < cloud.size(); q += 149) {
    const auto order = byDistance(cloud, q);
    double bestEntropy = std::numeric_limits<double>::infinity();
    double bestRadius = 0.0;
    for (double r : p.radii) {
      const auto k = static_cast<std::size_t>(bruteForceCount(cloud, q, r));
      const Eigen::Vector3d s = eigenvaluesOf(cloud, order, k, q).cwiseSqrt();
      const double a[3] = {(s[0] - s[1]) / s[0], (s[1] - s[2]) / s[0], s[2] / s[0]};
      double e = 0.0;
      for (double v : a) {
        e -= v > 0 ? v * std::log(v) : 0.0;
      }
      if (e < bestEntropy - 1e-12) {
        bestEntropy = e;
        bestRadius = r;
      }
    }
    EXPECT_FLOAT_EQ(result.scales[q].radius, static_cast<float>(bestRadius)) << "point " << q;
  }
}

TEST(SortedNeighbourhood, ExtendingEqualsOneLargeQuery) {
  const PointCloud cloud = synthetic(SyntheticShape::Sphere, 5000, 0.01);
  const PointIndex index(cloud);
  SortedNeighbourhood grown;
  SortedNeighbourhood direct;
  for (std::uint32_t s = 0; s < 5000; s += 611) {
    grown.gatherNearest(index, s, 20);
    grown.extendTo(index, s, 10.0, 300);
    direct.gatherNearest(index, s, 300);
    ASSERT_GE(grown.size(), 300U);
    for (std::size_t k : {3, 20, 150, 300}) {
      EXPECT_NEAR(grown.distance(k), direct.distance(k), 1e-6);
      EXPECT_TRUE(grown.covariance(k).isApprox(direct.covariance(k), 1e-6)) << "k " << k;
    }
    // Shrinking k restarts the running sums: same answer as before.
    const Eigen::Matrix3d at150 = grown.covariance(150);
    grown.covariance(300);
    EXPECT_EQ(grown.covariance(150), at150);
  }
}

TEST(ScaleSelection, SameResultWithOneOrTwoThreads) {
  const PointCloud cloud = synthetic(SyntheticShape::Junction, 6000, 0.02, 10.0);
  for (ScaleMethod method :
       {ScaleMethod::Mitra, ScaleMethod::Eigenentropy, ScaleMethod::Dimensionality}) {
    ScaleParameters p;
    p.method = method;
    p.threads = 1;
    const ScaleResult one = selectScales(cloud, p);
    p.threads = 2;
    const ScaleResult two = selectScales(cloud, p);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      ASSERT_EQ(one.scales[i].k, two.scales[i].k);
      ASSERT_EQ(one.scales[i].radius, two.scales[i].radius);
      ASSERT_EQ(one.features[i].e2, two.features[i].e2);
    }
  }
}

TEST(ScaleSelection, NormalsTurnTowardTheSensor) {
  const PointCloud cloud = synthetic(SyntheticShape::Sphere, 3000, 0.01);
  ScaleParameters p;
  p.sensorOrigin = Eigen::Vector3d(0.0, 0.0, 0.0);  // inside the sphere: normals point inward
  const ScaleResult result = selectScales(cloud, p);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_TRUE(result.features[i].valid);
    ASSERT_LT(result.features[i].e2.dot(cloud.localPoint(i)), 0.0F) << "point " << i;
  }
}

TEST(ScaleSelection, RejectsBadParametersAndHonoursCancel) {
  const PointCloud cloud = synthetic(SyntheticShape::Plane, 500, 0.01);
  ScaleParameters p;
  p.dampening = 0.0;
  EXPECT_THROW(selectScales(cloud, p), ParameterError);
  p = ScaleParameters{};
  p.kMax = 5;
  EXPECT_THROW(selectScales(cloud, p), ParameterError);
  p = ScaleParameters{};
  p.tracePoints = {500};
  EXPECT_THROW(selectScales(cloud, p), ParameterError);
  p = ScaleParameters{};
  p.radii = {0.5, 0.2};
  EXPECT_THROW(selectScales(cloud, p), ParameterError);
  CancelToken token;
  token.requestCancel();
  TaskContext task({}, &token);
  EXPECT_THROW(selectScales(cloud, ScaleParameters{}, task), CancelledError);
  EXPECT_TRUE(selectScales(PointCloud{}, ScaleParameters{}).scales.empty());
}

TEST(ScaleSelection, AttachWritesTheScaleFields) {
  PointCloud cloud = synthetic(SyntheticShape::Cylinder, 2000, 0.01);
  const ScaleResult result = selectScales(cloud, ScaleParameters{});
  attachScales(cloud, result);
  const PointField& radius = cloud.field("scale_radius");
  const PointField& nz = cloud.field("normal_z");  // replaced by the estimate
  for (std::size_t i = 0; i < cloud.size(); i += 97) {
    EXPECT_FLOAT_EQ(static_cast<float>(radius.valueAsDouble(i)), result.scales[i].radius);
    EXPECT_FLOAT_EQ(static_cast<float>(nz.valueAsDouble(i)), result.features[i].e2.z());
    EXPECT_EQ(cloud.field("scale_k").valueAsDouble(i), result.scales[i].k);
  }
  PointCloud other = synthetic(SyntheticShape::Plane, 10, 0.0);
  EXPECT_THROW(attachScales(other, result), ParameterError);
}

// Issue 6's quality targets on one seed of the benchmark's sets (100 points/m^2, 2 cm noise).
struct Errors {
  double mitra = 0.0;  ///< ours: dampened, gamma halved on reversal, k refined by predicted error
  double unrefined = 0.0;  ///< the same iteration, its k as it stands
  double undamped = 0.0;   ///< the seed's iteration with gamma = 1
  double bestFixed = std::numeric_limits<double>::infinity();
};

Errors errorsOn(const PointCloud& cloud, double c1, int kMax = ScaleParameters{}.kMax) {
  ScaleParameters p;
  p.mitra.sensorNoise = 0.02;
  p.mitra.c1 = c1;
  p.kMax = kMax;
  Errors e;
  e.mitra = normalError(cloud, selectScales(cloud, p).features).meanDegrees;
  p.refineByPredictedError = false;
  e.unrefined = normalError(cloud, selectScales(cloud, p).features).meanDegrees;
  p.dampening = 1.0;
  p.adaptiveDampening = false;
  e.undamped = normalError(cloud, selectScales(cloud, p).features).meanDegrees;
  p.method = ScaleMethod::FixedRadius;
  for (double r : {0.2, 0.3, 0.4, 0.5, 0.6, 0.8}) {
    p.fixedRadius = r;
    e.bestFixed =
        std::min(e.bestFixed, normalError(cloud, selectScales(cloud, p).features).meanDegrees);
  }
  return e;
}

TEST(ScaleSelectionQuality, BeatsEveryFixedRadiusWhereDensityVaries) {
  for (auto [shape, area] :
       {std::pair{SyntheticShape::Crease, 18.475}, std::pair{SyntheticShape::Junction, 12.0}}) {
    const PointCloud cloud = synthetic(shape, static_cast<std::size_t>(100 * area), 0.02, 30.0);
    const Errors e = errorsOn(cloud, 10.0);
    EXPECT_LT(e.mitra, e.bestFixed) << syntheticShapeName(shape);
  }
}

TEST(ScaleSelectionQuality, BeatsEveryFixedRadiusOnEveryUniformShape) {
  // The smooth closed shapes are where Mitra's worst-case bias term alone loses to a fixed radius
  // chosen with hindsight; the refinement wins there. The plane needs the default k_max (200):
  // the best fixed radius, 0.8 m, holds about 200 points here.
  const std::pair<SyntheticShape, double> sets[] = {{SyntheticShape::Plane, 16.0},
                                                    {SyntheticShape::Sphere, 12.566},
                                                    {SyntheticShape::Cylinder, 9.425},
                                                    {SyntheticShape::Crease, 18.475},
                                                    {SyntheticShape::Junction, 12.0}};
  for (auto [shape, area] : sets) {
    const PointCloud cloud = synthetic(shape, static_cast<std::size_t>(100 * area), 0.02);
    const Errors e = errorsOn(cloud, 10.0);
    EXPECT_LT(e.mitra, e.bestFixed) << syntheticShapeName(shape);
    if (shape == SyntheticShape::Sphere || shape == SyntheticShape::Cylinder) {
      EXPECT_LT(e.mitra, 0.9 * e.unrefined)
          << syntheticShapeName(shape);  // what the refinement adds
    }
  }
}

TEST(ScaleSelectionQuality, DampeningHalvesTheErrorWithUnitConstants) {
  // The seed's figure (22 -> 12 degrees): with c1 = 1 the undamped iteration collapses to small k
  // after one noisy curvature reading; the dampened one recovers.
  const PointCloud cloud = synthetic(SyntheticShape::Cylinder, 1900, 0.02, 1.0, 2);
  const Errors e = errorsOn(cloud, 1.0);
  EXPECT_LT(e.unrefined, 0.7 * e.undamped);
}

}  // namespace
}  // namespace lidarscope::core
