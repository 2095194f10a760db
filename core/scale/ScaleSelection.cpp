#include "core/scale/ScaleSelection.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "core/common/Error.h"
#include "core/common/Parallel.h"
#include "core/features/FeatureFields.h"
#include "core/index/PointIndex.h"
#include "core/scale/PredictedErrorRefinement.h"
#include "core/scale/RadiusShells.h"
#include "core/scale/SortedNeighbourhood.h"

namespace lidarscope::core {

namespace {
constexpr int kMinimumNeighbours = 3;

/// Eigenvalues only, descending, clamped at 0 (the argmin searches try tens of k per point).
Eigen::Vector3d eigenvaluesDescending(const Eigen::Matrix3d& covariance) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ascending = solver.eigenvalues().cwiseMax(0.0);
  return {ascending[2], ascending[1], ascending[0]};
}

double entropyOf(const double (&values)[3]) {
  double entropy = 0.0;
  for (double v : values) {
    if (v > 0.0) {
      entropy -= v * std::log(v);
    }
  }
  return entropy;
}

double curvatureOf(SortedNeighbourhood& nb, std::size_t k, const EigenFeature& fit,
                   const ScaleParameters& p) {
  if (p.curvature == CurvatureEstimate::Gumhold) {
    // The query point sits at the origin of nb's frame: its distance to the plane through the
    // neighbours' mean with normal e2.
    const double d = std::fabs(nb.mean(k).dot(fit.e2.cast<double>()));
    const double spread = nb.meanSquaredDistance(k);
    return spread > 0.0 ? 2.0 * d / spread : 0.0;
  }
  const double noise = p.mitra.sensorNoise * p.mitra.sensorNoise;
  const double dof = std::max(1.0, static_cast<double>(k) - 1.0);
  const double excess =
      static_cast<double>(fit.lambda[2]) - noise * (1.0 + 2.0 * std::sqrt(2.0 / dof));
  const double spread = nb.squaredDistanceVariance(k);
  return excess > 0.0 && spread > 0.0 ? 2.0 * std::sqrt(excess / spread) : 0.0;
}

EigenFeature featureAt(SortedNeighbourhood& nb, std::size_t k) {
  EigenFeature f = decompose(nb.covariance(k));
  f.mean = (nb.queryPoint() + nb.mean(k)).cast<float>();
  f.supportPoints = static_cast<std::uint32_t>(k);
  return f;
}

struct Selector {
  const PointIndex& index;
  const ScaleParameters& p;
  SortedNeighbourhood nb;
  RadiusShells shells;
  PredictedErrorRefinement refinement;

  /// Mitra et al. as Lalonde et al. iterate it, trace optional.
  void mitra(std::uint32_t position, PointScale& scale, EigenFeature& feature,
             std::vector<ScaleIteration>* trace) {
    const int kHigh =
        static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(p.kMax), index.size()));
    if (kHigh < kMinimumNeighbours) {
      return;
    }
    const int kLow = std::min(std::max(p.kMin, kMinimumNeighbours), kHigh);
    // Up to 320 neighbours one k-nearest gather is cheapest (block-shared, NearestBlocks: k_max 250
    // on 1M dense points 15 s -> 4.4 s); beyond, start small and let smooth regions grow the list
    // by radius queries only when the iteration asks.
    nb.gatherNearest(index, position,
                     static_cast<std::size_t>(kHigh <= 320 ? kHigh : std::max(2 * p.k0, kLow)));
    double k = std::clamp(p.k0, kLow, static_cast<int>(nb.size()));
    int used = static_cast<int>(std::lround(k));
    int iteration = 0;
    bool converged = false;
    double gamma = p.dampening;
    double lastStep = 0.0;
    while (iteration < p.maxIterations) {
      ++iteration;
      used = static_cast<int>(std::lround(k));
      // The normal-variance estimate needs only the smallest eigenvalue (no eigenvectors);
      // Gumhold's needs the normal.
      const Eigen::Matrix3d covariance = nb.covariance(static_cast<std::size_t>(used));
      EigenFeature fit;
      if (p.curvature == CurvatureEstimate::Gumhold) {
        fit = decompose(covariance);
      } else {
        fit.lambda[2] = smallestEigenvalue(covariance);
      }
      const double curvature = curvatureOf(nb, static_cast<std::size_t>(used), fit, p);
      const double density = nb.density(static_cast<std::size_t>(used));
      const double radius = mitraOptimalRadius(curvature, density, p.mitra);
      nb.extendTo(index, position, radius, static_cast<std::size_t>(kHigh));
      const int available = std::min(kHigh, static_cast<int>(nb.size()));
      const int target = std::clamp(static_cast<int>(nb.countWithin(radius)), kLow, available);
      if (trace != nullptr) {
        trace->push_back({used, curvature, density, radius, target});
      }
      const double step = target - k;
      if (p.adaptiveDampening && step * lastStep < 0.0) {
        gamma *= 0.5;
      }
      lastStep = step;
      const double next = k + gamma * step;
      if (std::lround(next) == used) {
        converged = true;
        break;
      }
      k = next;
    }
    used = static_cast<int>(std::lround(k));
    feature = featureAt(nb, static_cast<std::size_t>(used));
    double curvature = curvatureOf(nb, static_cast<std::size_t>(used), feature, p);
    // Flat within the noise at the iteration's k (its curvature reads 0, so it went to the largest
    // k there is): no quadric tilts the plane, nothing to refine.
    if (p.refineByPredictedError && feature.valid && curvature > 0.0) {
      nb.extendTo(index, position, std::numeric_limits<double>::infinity(),
                  static_cast<std::size_t>(kHigh));
      const Eigen::Vector3d normal = feature.e2.cast<double>();
      const Eigen::Vector3d tangent = feature.e0.cast<double>();
      const RefinementFrame frame{tangent, normal.cross(tangent), normal};
      const int refined =
          refinement.refine(nb.offsets(), used, kLow, kHigh, frame, p.mitra.sensorNoise);
      if (refined != used) {
        used = refined;
        feature = featureAt(nb, static_cast<std::size_t>(used));
        curvature = curvatureOf(nb, static_cast<std::size_t>(used), feature, p);
      }
    }
    scale.k = static_cast<std::uint16_t>(used);
    scale.iterations = static_cast<std::uint8_t>(std::min(iteration, 255));
    scale.converged = converged;
    scale.curvature = static_cast<float>(curvature);
    scale.density = static_cast<float>(nb.density(static_cast<std::size_t>(used)));
    scale.radius = static_cast<float>(nb.distance(static_cast<std::size_t>(used)));
  }

  /// Weinmann et al.: the k in [kMin, kMax] whose normalised eigenvalues have the least entropy.
  int eigenentropy(std::uint32_t position) {
    nb.gatherNearest(index, position, static_cast<std::size_t>(p.kMax));
    const auto available = static_cast<int>(nb.size());
    int best = 0;
    double bestEntropy = std::numeric_limits<double>::infinity();
    for (int k = std::max(p.kMin, kMinimumNeighbours); k <= std::min(p.kMax, available);
         k += p.kStep) {
      const Eigen::Vector3d l = eigenvaluesDescending(nb.covariance(static_cast<std::size_t>(k)));
      const double sum = l.sum();
      if (!(sum > 0.0)) {
        continue;
      }
      const double normalised[3] = {l[0] / sum, l[1] / sum, l[2] / sum};
      const double entropy = entropyOf(normalised);
      if (entropy < bestEntropy) {
        bestEntropy = entropy;
        best = k;
      }
    }
    return best;
  }

  /// Demantke et al.: the radius whose dimensionality features (a1D, a2D, a3D) have least entropy.
  void dimensionality(std::uint32_t position, PointScale& scale, EigenFeature& feature) {
    shells.gather(index, position, p.radii);
    std::size_t best = p.radii.size();
    double bestEntropy = std::numeric_limits<double>::infinity();
    for (std::size_t shell = 0; shell < p.radii.size(); ++shell) {
      const Moments& m = shells.within(shell);
      if (m.n < kMinimumNeighbours) {
        continue;
      }
      const Eigen::Vector3d l = eigenvaluesDescending(m.covariance());
      const double s0 = std::sqrt(l[0]);
      if (!(s0 > 0.0)) {
        continue;
      }
      const double s1 = std::sqrt(l[1]);
      const double s2 = std::sqrt(l[2]);
      const double a[3] = {(s0 - s1) / s0, (s1 - s2) / s0, s2 / s0};
      const double entropy = entropyOf(a);
      if (entropy < bestEntropy) {
        bestEntropy = entropy;
        best = shell;
      }
    }
    if (best == p.radii.size()) {
      return;
    }
    const Moments& m = shells.within(best);
    feature = decompose(m.covariance());
    feature.mean = (index.sortedPoint(position).cast<double>() + m.mean()).cast<float>();
    feature.supportPoints = static_cast<std::uint32_t>(m.n);
    scale.k = static_cast<std::uint16_t>(std::min(m.n, 65535.0));
    scale.converged = true;
    scale.radius = static_cast<float>(p.radii[best]);
    scale.density = static_cast<float>(m.n / (M_PI * p.radii[best] * p.radii[best]));
  }

  void select(std::uint32_t position, PointScale& scale, EigenFeature& feature,
              std::vector<ScaleIteration>* trace) {
    scale = PointScale{};
    feature = EigenFeature{};
    int k = 0;
    switch (p.method) {
      case ScaleMethod::Mitra:
        mitra(position, scale, feature, trace);
        return;
      case ScaleMethod::Eigenentropy:
        k = eigenentropy(position);
        break;
      case ScaleMethod::Dimensionality:
        dimensionality(position, scale, feature);
        return;
      case ScaleMethod::FixedRadius:
        nb.gatherWithin(index, position, static_cast<float>(p.fixedRadius));
        k = static_cast<int>(nb.size());
        break;
      case ScaleMethod::FixedCount:
        nb.gatherNearest(index, position, static_cast<std::size_t>(p.fixedCount));
        k = static_cast<int>(nb.size());
        break;
    }
    if (k < kMinimumNeighbours) {
      return;
    }
    feature = featureAt(nb, static_cast<std::size_t>(k));
    scale.k = static_cast<std::uint16_t>(std::min(k, 65535));
    scale.converged = true;
    scale.density = static_cast<float>(nb.density(static_cast<std::size_t>(k)));
    scale.radius = static_cast<float>(nb.distance(static_cast<std::size_t>(k)));
  }
};

void orientNormal(EigenFeature& f, const Eigen::Vector3f& point, const Eigen::Vector3f& sensor) {
  if (f.valid && f.e2.dot(sensor - point) < 0.0F) {
    f.e2 = -f.e2;
  }
}
}  // namespace

std::string_view scaleMethodName(ScaleMethod method) noexcept {
  switch (method) {
    case ScaleMethod::Mitra:
      return "mitra";
    case ScaleMethod::Eigenentropy:
      return "eigenentropy";
    case ScaleMethod::Dimensionality:
      return "dimensionality";
    case ScaleMethod::FixedRadius:
      return "fixed-radius";
    case ScaleMethod::FixedCount:
      return "fixed-count";
  }
  return "?";
}

ScaleMethod parseScaleMethod(std::string_view name) {
  for (ScaleMethod m : {ScaleMethod::Mitra, ScaleMethod::Eigenentropy, ScaleMethod::Dimensionality,
                        ScaleMethod::FixedRadius, ScaleMethod::FixedCount}) {
    if (name == scaleMethodName(m)) {
      return m;
    }
  }
  throw ParameterError("unknown scale selection '" + std::string(name) +
                       "' (mitra, eigenentropy, dimensionality, fixed-radius, fixed-count)");
}

std::string_view curvatureEstimateName(CurvatureEstimate estimate) noexcept {
  return estimate == CurvatureEstimate::Gumhold ? "gumhold" : "normal-variance";
}

CurvatureEstimate parseCurvatureEstimate(std::string_view name) {
  if (name == "gumhold") {
    return CurvatureEstimate::Gumhold;
  }
  if (name == "normal-variance") {
    return CurvatureEstimate::NormalVariance;
  }
  throw ParameterError("unknown curvature estimate '" + std::string(name) +
                       "' (gumhold, normal-variance)");
}

void ScaleParameters::validate() const {
  const auto fail = [](const std::string& what) {
    throw ParameterError("scale selection: " + what);
  };
  if (!(mitra.sensorNoise >= 0.0) || !std::isfinite(mitra.sensorNoise))
    fail("sensor noise must be >= 0 m");
  if (!(mitra.epsilon > 0.0 && mitra.epsilon < 1.0)) fail("eps must be in (0, 1)");
  if (!(mitra.c1 >= 0.0) || !(mitra.c2 >= 0.0)) fail("c1 and c2 must be >= 0");
  if (!(dampening > 0.0 && dampening <= 1.0)) fail("dampening gamma must be in (0, 1]");
  if (kMin < kMinimumNeighbours) fail("k_min must be at least 3");
  if (kMax != kMaxFromDensity && (kMax < kMin || kMax > 65535))
    fail("k_max must be in [k_min, 65535]");
  if (!(flatRadius > 0.0) || !std::isfinite(flatRadius)) fail("flat radius must be > 0 m");
  if (k0 < 1) fail("k0 must be >= 1");
  if (kStep < 1) fail("k step must be >= 1");
  if (maxIterations < 1 || maxIterations > 255) fail("max iterations must be in [1, 255]");
  if (radii.empty() || !std::is_sorted(radii.begin(), radii.end()) || !(radii.front() > 0.0))
    fail("radii must be positive and ascending");
  if (!(fixedRadius > 0.0)) fail("fixed radius must be > 0 m");
  if (fixedCount < kMinimumNeighbours) fail("fixed count must be at least 3");
}

int resolveKMax(const PointIndex& index, const ScaleParameters& parameters) {
  if (parameters.kMax != ScaleParameters::kMaxFromDensity) {
    return parameters.kMax;
  }
  const std::size_t count = index.size();
  const auto k = static_cast<std::size_t>(std::max(parameters.k0, kMinimumNeighbours));
  std::vector<double> densities;
  if (count > k) {
    // Positions are in Morton order: a stride spreads the sample over the whole cloud.
    const std::size_t samples = std::min<std::size_t>(count, 1000);
    SortedNeighbourhood nb;
    for (std::size_t s = 0; s < samples; ++s) {
      nb.gatherNearest(index, static_cast<std::uint32_t>(s * count / samples), k);
      const double density = nb.density(k);
      if (std::isfinite(density) && density > 0.0) {
        densities.push_back(density);
      }
    }
  }
  if (densities.empty()) {
    return std::max(ScaleParameters::kMaxFloor, parameters.kMin);
  }
  std::nth_element(densities.begin(), densities.begin() + densities.size() / 2, densities.end());
  const double median = densities[densities.size() / 2];
  const double flat = median * M_PI * parameters.flatRadius * parameters.flatRadius;
  return std::max(
      parameters.kMin,
      static_cast<int>(std::clamp(std::lround(flat), static_cast<long>(ScaleParameters::kMaxFloor),
                                  static_cast<long>(ScaleParameters::kMaxCeiling))));
}

namespace {
// Every point's selection against `index` (of `cloud`), kMax settled.
ScaleResult selectWith(const PointIndex& index, const PointCloud& cloud,
                       const ScaleParameters& parameters, TaskContext& task) {
  ScaleResult result;
  result.kMax = parameters.kMax;
  const std::size_t count = cloud.size();
  result.scales.resize(count);
  result.features.resize(count);
  result.traces.resize(parameters.tracePoints.size());
  if (count == 0) {
    return result;
  }
  std::vector<std::pair<std::uint32_t, std::size_t>> traced;  // point -> trace slot, sorted
  for (std::size_t t = 0; t < parameters.tracePoints.size(); ++t) {
    if (parameters.tracePoints[t] >= count) {
      throw ParameterError("trace point " + std::to_string(parameters.tracePoints[t]) +
                           " is beyond the cloud's " + std::to_string(count) + " points");
    }
    traced.emplace_back(parameters.tracePoints[t], t);
  }
  std::sort(traced.begin(), traced.end());
  std::optional<Eigen::Vector3f> sensor;
  if (parameters.sensorOrigin) {
    sensor = (*parameters.sensorOrigin - cloud.origin()).cast<float>();
  }
  std::atomic<std::size_t> done{0};
  // Visit the points in the index's Morton order: consecutive queries touch the same leaves.
  parallelChunks(count, 2048, parameters.threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    Selector selector{index, parameters, {}, {}, {}};
    for (std::size_t s = begin; s < end; ++s) {
      const auto position = static_cast<std::uint32_t>(s);
      const std::uint32_t point = index.originalIndex(position);
      const auto slot =
          std::lower_bound(traced.begin(), traced.end(), std::make_pair(point, std::size_t{0}));
      std::vector<ScaleIteration>* trace =
          slot != traced.end() && slot->first == point ? &result.traces[slot->second] : nullptr;
      selector.select(position, result.scales[point], result.features[point], trace);
      if (sensor) {
        orientNormal(result.features[point], cloud.localPoint(point), *sensor);
      }
    }
    const std::size_t finished = done.fetch_add(end - begin) + (end - begin);
    task.reportProgress(static_cast<double>(finished) / static_cast<double>(count), "scales");
  });
  std::size_t iterations = 0;
  for (const PointScale& s : result.scales) {
    result.converged += s.converged ? 1 : 0;
    iterations += s.iterations;
  }
  result.meanIterations = static_cast<double>(iterations) / static_cast<double>(count);
  return result;
}
}  // namespace

ScaleResult selectScales(const PointCloud& cloud, const ScaleParameters& parameters,
                         TaskContext& task) {
  parameters.validate();
  task.reportProgress(0.0, "scales");
  if (cloud.size() == 0) {
    ScaleResult empty;
    empty.traces.resize(parameters.tracePoints.size());
    return empty;
  }
  const PointIndex index(cloud);
  ScaleParameters settled = parameters;
  settled.kMax = resolveKMax(index, parameters);
  return selectWith(index, cloud, settled, task);
}

ScaleProbe::ScaleProbe(const PointCloud& cloud, ScaleParameters parameters)
    : m_cloud(cloud), m_parameters(std::move(parameters)) {
  m_parameters.validate();
  m_index = std::make_unique<PointIndex>(cloud);
  m_parameters.kMax = resolveKMax(*m_index, m_parameters);
}

ScaleProbe::~ScaleProbe() = default;

ScaleResult ScaleProbe::selectAll(TaskContext& task) const {
  task.reportProgress(0.0, "scales");
  return selectWith(*m_index, m_cloud, m_parameters, task);
}

ScaleProbe::Result ScaleProbe::probe(std::uint32_t point) const {
  if (point >= m_cloud.size()) {
    throw ParameterError("point " + std::to_string(point) + " is beyond the cloud's " +
                         std::to_string(m_cloud.size()) + " points");
  }
  // The index answers in sorted positions: find the point's (one linear pass, far below a query).
  std::uint32_t position = 0;
  while (m_index->originalIndex(position) != point) {
    ++position;
  }
  Result result;
  Selector selector{*m_index, m_parameters, {}, {}, {}};
  selector.select(position, result.scale, result.feature, &result.trace);
  if (m_parameters.sensorOrigin) {
    const Eigen::Vector3f sensor = (*m_parameters.sensorOrigin - m_cloud.origin()).cast<float>();
    orientNormal(result.feature, m_cloud.localPoint(point), sensor);
  }
  return result;
}

void attachScales(PointCloud& cloud, const ScaleResult& result, int threads) {
  if (result.scales.size() != cloud.size()) {
    throw ParameterError("the scales were selected for another cloud");
  }
  writeFeatureFields(cloud, result.features, nullptr, threads);
  attachScaleFields(cloud, result);
}

void attachScaleFields(PointCloud& cloud, const ScaleResult& result) {
  if (result.scales.size() != cloud.size()) {
    throw ParameterError("the scales were selected for another cloud");
  }
  float* radius = replaceOrAddField(cloud, "scale_radius", ScalarType::Float32).data<float>();
  auto* k = replaceOrAddField(cloud, "scale_k", ScalarType::UInt16).data<std::uint16_t>();
  auto* iterations =
      replaceOrAddField(cloud, "scale_iterations", ScalarType::UInt8).data<std::uint8_t>();
  auto* converged =
      replaceOrAddField(cloud, "scale_converged", ScalarType::UInt8).data<std::uint8_t>();
  float* curvature = replaceOrAddField(cloud, "curvature", ScalarType::Float32).data<float>();
  float* density = replaceOrAddField(cloud, "density", ScalarType::Float32).data<float>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const PointScale& s = result.scales[p];
    radius[p] = s.k > 0 ? s.radius : std::nanf("");
    k[p] = s.k;
    iterations[p] = s.iterations;
    converged[p] = s.converged ? 1 : 0;
    curvature[p] = s.curvature;
    density[p] = s.density;
  }
}

}  // namespace lidarscope::core
