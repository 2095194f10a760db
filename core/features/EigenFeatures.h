#pragma once
// Per-voxel eigen decomposition of the support covariance and every feature derived from it
// (algorithms.md §3).

#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/common/TaskContext.h"
#include "core/grid/VoxelGrid.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {

/// One voxel's support geometry. Eigenvalues of the unbiased covariance (m^2), descending,
/// tiny negatives clamped to 0; e0 the principal (tangent) direction, e2 the normal, unit length.
/// valid is false when the support holds fewer than the minimum points, or when its points
/// coincide (largest eigenvalue below kDegenerateVariance quantum^2): then all values are 0.
struct EigenFeature {
  float lambda[3] = {0, 0, 0};
  Eigen::Vector3f e0 = Eigen::Vector3f::Zero();
  Eigen::Vector3f e2 = Eigen::Vector3f::Zero();
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();  ///< support mean, local frame
  std::uint32_t supportPoints = 0;
  bool valid = false;
};

/// The features of one grid's voxels at each of several support radii, in a model's order (the
/// first at the feature run's own radius). Not owned.
using FeaturesByRadius = std::vector<const std::vector<EigenFeature>*>;

/// Derived features; conventions: li raw eigenvalues, ei = li / (l0 + l1 + l2) normalised.
/// linearity (l0-l1)/l0, planarity (l1-l2)/l0, scattering l2/l0, anisotropy (l0-l2)/l0 (ratios:
/// raw and normalised agree); omnivariance (e0 e1 e2)^(1/3) and eigenentropy -sum ei ln ei on the
/// normalised values; sum = l0 + l1 + l2 (raw, m^2); surface variation e2 (= l2 / sum);
/// verticality 1 - |n . z|. Saliency (Lalonde/Vandapel, raw m^2): scatter l2, linear l0 - l1,
/// surface l1 - l2.
enum class Feature {
  Lambda0,
  Lambda1,
  Lambda2,
  Linearity,
  Planarity,
  Scattering,
  Omnivariance,
  Anisotropy,
  Eigenentropy,
  EigenSum,
  SurfaceVariation,
  Verticality,
  SaliencyScatter,
  SaliencyLinear,
  SaliencySurface,
  NormalX,
  NormalY,
  NormalZ,
  TangentX,
  TangentY,
  TangentZ
};
constexpr int kFeatureCount = 21;
std::string_view featureName(Feature feature) noexcept;
float featureValue(const EigenFeature& f, Feature feature) noexcept;
/// Every feature of f at once, out[i] = featureValue(f, Feature(i)) for i < kFeatureCount (the
/// shared terms computed once).
void featureValues(const EigenFeature& f, float* out) noexcept;

/// A support whose largest eigenvalue is below this many squared grid quanta is degenerate.
constexpr double kDegenerateVariance = 1e-4;

/// Decomposes every voxel's support sums (parallel, deterministic). `out` is reused.
void computeEigenFeatures(const VoxelGrid& grid, const SupportResult& support, int minSupportPoints,
                          int threads, std::vector<EigenFeature>& out,
                          TaskContext& task = TaskContext::none());

/// The features of the listed voxels from their support sums (indexed by voxel), on the calling
/// thread: out[i] for voxels[i], the same records computeEigenFeatures gives them.
void eigenFeaturesOfVoxels(const VoxelGrid& grid, const std::vector<FixedMoments>& sums,
                           const std::uint32_t* voxels, std::size_t count, int minSupportPoints,
                           EigenFeature* out);

/// The decomposition of one covariance (descending; exposed for tests and per-point analyses).
EigenFeature decompose(const Eigen::Matrix3d& covariance);
/// decompose(covariance).lambda[2] without the eigenvectors: cheaper, and the same to within about
/// 1e-9 of lambda[0] (see smallestEigenvalueSymmetric3).
float smallestEigenvalue(const Eigen::Matrix3d& covariance);

}  // namespace lidarscope::core
