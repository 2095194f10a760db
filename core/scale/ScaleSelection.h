#pragma once
// Per-point scale selection (algorithms.md §4): which neighbourhood each point's normal and
// features should be computed over. Lalonde et al.'s Mitra iteration with dampening, Weinmann's
// eigenentropy and Demantke's dimensionality beside it, and fixed scales as the baseline.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/PointCloud.h"
#include "core/common/TaskContext.h"
#include "core/features/EigenFeatures.h"
#include "core/scale/MitraRadius.h"

namespace lidarscope::core {

enum class ScaleMethod {
  Mitra,           ///< r* from curvature and density, iterated over k (the seed)
  Eigenentropy,    ///< Weinmann et al. 2015: k minimising the normalised eigenentropy
  Dimensionality,  ///< Demantke et al. 2011: radius minimising the entropy of (a1D, a2D, a3D)
  FixedRadius,     ///< every point within one radius (the baseline)
  FixedCount,      ///< the k nearest for one k (Open3D's estimate_normals style)
};
std::string_view scaleMethodName(ScaleMethod method) noexcept;
/// Parses mitra, eigenentropy, dimensionality, fixed-radius, fixed-count. Throws ParameterError.
ScaleMethod parseScaleMethod(std::string_view name);

/// How the Mitra iteration estimates curvature from the k nearest.
enum class CurvatureEstimate {
  /// Gumhold et al. 2001: kappa = 2 d / <rho^2>, d the point's distance to the fitted plane and
  /// <rho^2> the mean squared distance to the neighbours (exact on a paraboloid; the mean distance
  /// squared would overestimate a disc by 9/8). The query point's own noise enters d directly.
  Gumhold,
  /// From the normal variance: var(h) = kappa^2 var(rho^2) / 4 on a paraboloid, after removing
  /// the known sensor noise sigma_n^2 plus two standard errors of the variance estimate, so pure
  /// noise reads as flat.
  NormalVariance,
};
std::string_view curvatureEstimateName(CurvatureEstimate estimate) noexcept;
CurvatureEstimate parseCurvatureEstimate(std::string_view name);

struct ScaleParameters {
  ScaleMethod method = ScaleMethod::Mitra;
  // Mitra: constants of the bound, dampening gamma in (0, 1] (1 = none), start k0, range, stop.
  MitraConstants mitra;
  CurvatureEstimate curvature = CurvatureEstimate::NormalVariance;
  double dampening = 0.5;
  /// Halve gamma for a point each time its step reverses direction (LidarScope's addition, not
  /// Lalonde et al.'s): with a fixed gamma the iteration can cycle for ever between a k whose
  /// curvature reads as noise (go large) and one where it does not (go small); halving makes the
  /// steps shrink geometrically.
  bool adaptiveDampening = true;
  /// After the iteration, move k to the one whose PCA normal has the least predicted error under a
  /// local quadric fit (LidarScope's; PredictedErrorRefinement.h): Mitra's bound charges every
  /// neighbourhood the worst-case bias of a one-sided one.
  bool refineByPredictedError = true;
  int k0 = 15;
  int kMin = 10;  ///< also the eigenentropy range
  /// The largest k (also the eigenentropy range's), or kMaxFromDensity: the count a flat surface of
  /// the cloud's median density holds within flatRadius, clamped to [kMaxFloor, kMaxCeiling]. A
  /// fixed count suits one density only: it caps a dense cloud's flat parts far below the radius
  /// they deserve (docs/benchmarks.md, the dense synthetic sets).
  int kMax = kMaxFromDensity;
  static constexpr int kMaxFromDensity = 0;
  static constexpr int kMaxFloor = 200;
  static constexpr int kMaxCeiling = 2000;
  /// The radius a flat surface deserves when kMax follows the density (m).
  double flatRadius = 0.8;
  int kStep = 1;  ///< eigenentropy
  /// 30: with k in [10, 200] the halved steps need a few more turns than with 100 (Oakland: 98.9 %
  /// of the points converged within 20, all within 30, at no measurable cost).
  int maxIterations = 30;
  /// Dimensionality: candidate radii (m), ascending.
  std::vector<double> radii = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0};
  double fixedRadius = 0.4;
  int fixedCount = 30;
  /// Normals turn toward this point (world frame) when given; otherwise toward +z.
  std::optional<Eigen::Vector3d> sensorOrigin;
  /// Points whose Mitra iterations are recorded (convergence traces).
  std::vector<std::uint32_t> tracePoints;
  int threads = 0;

  /// Throws ParameterError naming the first invalid value.
  void validate() const;
};

/// What was chosen for one point. radius is the distance of the farthest neighbour used.
struct PointScale {
  float radius = 0.0F;
  float curvature = 0.0F;  ///< 1/m (Mitra's estimate at the final k; 0 for other methods)
  float density = 0.0F;    ///< points/m^2 at the final k
  std::uint16_t k = 0;
  std::uint8_t iterations = 0;
  bool converged = false;
};

/// One Mitra iteration: the k used, the estimates, the radius they imply, the k it implies.
struct ScaleIteration {
  int k = 0;
  double curvature = 0.0;
  double density = 0.0;
  double optimalRadius = 0.0;
  int targetK = 0;
};

struct ScaleResult {
  std::vector<PointScale> scales;      ///< per point
  std::vector<EigenFeature> features;  ///< per point, at the chosen scale (e2 = normal, oriented)
  std::vector<std::vector<ScaleIteration>> traces;  ///< per ScaleParameters::tracePoints entry
  std::size_t converged = 0;                        ///< points whose iteration settled
  double meanIterations = 0.0;
  int kMax = 0;  ///< the largest k used (ScaleParameters::kMax, or the one the density gave)
};

class PointIndex;

/// The kMax `parameters` mean on the cloud of `index`: their own, or for kMaxFromDensity the count
/// within flatRadius at the median density of up to 1,000 points spread over the cloud (each
/// point's density: k0 neighbours over the disc they span).
int resolveKMax(const PointIndex& index, const ScaleParameters& parameters);

/// Selects a scale for every point (parallel, deterministic, cancellable, with progress "scales").
/// Points with fewer than 3 neighbours get invalid features.
ScaleResult selectScales(const PointCloud& cloud, const ScaleParameters& parameters,
                         TaskContext& task = TaskContext::none());

/// Scale selection for one point at a time over an index built once: the window's picked point
/// (its radius, normal and convergence trace) without selecting every point again. probe(i) is
/// what selectScales gives point i, trace included.
class ScaleProbe {
 public:
  struct Result {
    PointScale scale;
    EigenFeature feature;               ///< e2 oriented as selectScales orients it
    std::vector<ScaleIteration> trace;  ///< Mitra only
  };
  /// Builds the index (O(n log n)) and settles kMax (resolveKMax); `cloud` must outlive the
  /// probe. Throws ParameterError.
  ScaleProbe(const PointCloud& cloud, ScaleParameters parameters);
  ~ScaleProbe();
  ScaleProbe(const ScaleProbe&) = delete;
  ScaleProbe& operator=(const ScaleProbe&) = delete;

  /// Throws ParameterError for a point beyond the cloud.
  Result probe(std::uint32_t point) const;
  /// selectScales(cloud, parameters) on the probe's index (one index for both).
  ScaleResult selectAll(TaskContext& task = TaskContext::none()) const;
  const PointCloud& cloud() const { return m_cloud; }
  const ScaleParameters& parameters() const { return m_parameters; }

 private:
  const PointCloud& m_cloud;
  ScaleParameters m_parameters;
  std::unique_ptr<PointIndex> m_index;
};

/// Writes the per-point fields: scale_radius, scale_k, scale_iterations, scale_converged,
/// curvature, density, and every feature at the chosen scale (the names of FeatureRun's fields,
/// normal_x/y/z included), replacing fields of the same name.
void attachScales(PointCloud& cloud, const ScaleResult& result, int threads = 0);
/// Only the scale fields (scale_radius, scale_k, scale_iterations, scale_converged, curvature,
/// density): what the window adds beside the voxel features it already shows.
void attachScaleFields(PointCloud& cloud, const ScaleResult& result);

}  // namespace lidarscope::core
