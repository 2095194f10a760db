#include "core/features/EigenFeatures.h"

#include <array>
#include <cmath>
#include <utility>

#include "core/common/HugePages.h"
#include "core/common/Parallel.h"
#include "core/features/SymmetricEigen3.h"

namespace lidarscope::core {

namespace {
constexpr std::array<std::string_view, kFeatureCount> kNames = {
    "lambda0",           "lambda1",      "lambda2",          "linearity",       "planarity",
    "scattering",        "omnivariance", "anisotropy",       "eigenentropy",    "eigen_sum",
    "surface_variation", "verticality",  "saliency_scatter", "saliency_linear", "saliency_surface",
    "normal_x",          "normal_y",     "normal_z",         "tangent_x",       "tangent_y",
    "tangent_z"};
}  // namespace

std::string_view featureName(Feature feature) noexcept {
  return kNames[static_cast<std::size_t>(feature)];
}

namespace {

/// One record's eigenvalues and their sum, shared by all its features.
struct FeatureInputs {
  explicit FeatureInputs(const EigenFeature& record)
      : f(record),
        l0(record.lambda[0]),
        l1(record.lambda[1]),
        l2(record.lambda[2]),
        sum(l0 + l1 + l2) {}

  double value(Feature feature) const noexcept {
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    double result = 0.0;
    switch (feature) {
      case Feature::Lambda0:
        result = l0;
        break;
      case Feature::Lambda1:
        result = l1;
        break;
      case Feature::Lambda2:
        result = l2;
        break;
      case Feature::Linearity:
        result = ratio(l0 - l1, l0);
        break;
      case Feature::Planarity:
        result = ratio(l1 - l2, l0);
        break;
      case Feature::Scattering:
        result = ratio(l2, l0);
        break;
      case Feature::Omnivariance:
        result = sum > 0 ? std::cbrt((l0 / sum) * (l1 / sum) * (l2 / sum)) : 0.0;
        break;
      case Feature::Anisotropy:
        result = ratio(l0 - l2, l0);
        break;
      case Feature::Eigenentropy:
        for (double l : {l0, l1, l2}) {
          const double e = ratio(l, sum);
          result -= e > 0 ? e * std::log(e) : 0.0;  // 0 ln 0 := 0
        }
        break;
      case Feature::EigenSum:
        result = sum;
        break;
      case Feature::SurfaceVariation:
        result = ratio(l2, sum);
        break;
      case Feature::Verticality:
        result = f.valid ? 1.0 - std::fabs(f.e2.z()) : 0.0;
        break;
      case Feature::SaliencyScatter:
        result = l2;
        break;
      case Feature::SaliencyLinear:
        result = l0 - l1;
        break;
      case Feature::SaliencySurface:
        result = l1 - l2;
        break;
      case Feature::NormalX:
        result = f.e2.x();
        break;
      case Feature::NormalY:
        result = f.e2.y();
        break;
      case Feature::NormalZ:
        result = f.e2.z();
        break;
      case Feature::TangentX:
        result = f.e0.x();
        break;
      case Feature::TangentY:
        result = f.e0.y();
        break;
      case Feature::TangentZ:
        result = f.e0.z();
        break;
    }
    return result;
  }

  const EigenFeature& f;
  const double l0;
  const double l1;
  const double l2;
  const double sum;
};

template <std::size_t... Index>
void allValues(const FeatureInputs& inputs, float* out, std::index_sequence<Index...>) noexcept {
  // Unrolled: each feature's case is chosen at compile time.
  ((out[Index] = static_cast<float>(inputs.value(static_cast<Feature>(Index)))), ...);
}

}  // namespace

float featureValue(const EigenFeature& f, Feature feature) noexcept {
  return static_cast<float>(FeatureInputs(f).value(feature));
}

void featureValues(const EigenFeature& f, float* out) noexcept {
  allValues(FeatureInputs(f), out, std::make_index_sequence<kFeatureCount>{});
}

namespace {

SymmetricMatrix3 upperTriangle(const Eigen::Matrix3d& c) {
  return {c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2)};
}

/// Writes a solved covariance into f (its support count and mean are left as they are):
/// eigenvalues clamped to >= 0, vectors oriented so results do not flip between runs or methods
/// (normals up, +z; tangents towards +x; ties broken by the next axis). A support whose largest
/// eigenvalue is below degenerateBelow has no shape (coincident points): it stays invalid, as a
/// support with too few points does, rather than get ratios of rounding noise.
void setSolution(const SymmetricEigen3& solved, EigenFeature& f, double degenerateBelow = 0.0) {
  if (!(solved.values[0] >= degenerateBelow)) {
    return;
  }
  for (int i = 0; i < 3; ++i) {
    f.lambda[i] = static_cast<float>(std::max(0.0, solved.values[i]));
  }
  f.e0 = Eigen::Vector3d(solved.e0[0], solved.e0[1], solved.e0[2]).cast<float>();
  f.e2 = Eigen::Vector3d(solved.e2[0], solved.e2[1], solved.e2[2]).cast<float>();
  const auto orient = [](Eigen::Vector3f& v, int axis) {
    const float lead = v[axis] != 0.0F
                           ? v[axis]
                           : (v[(axis + 1) % 3] != 0.0F ? v[(axis + 1) % 3] : v[(axis + 2) % 3]);
    if (lead < 0.0F) {
      v = -v;
    }
  };
  orient(f.e2, 2);
  orient(f.e0, 0);
  f.valid = true;
}

}  // namespace

EigenFeature decompose(const Eigen::Matrix3d& covariance) {
  EigenFeature f;
  setSolution(decomposeSymmetric3(upperTriangle(covariance)), f);
  return f;
}

float smallestEigenvalue(const Eigen::Matrix3d& covariance) {
  return static_cast<float>(std::max(0.0, smallestEigenvalueSymmetric3(upperTriangle(covariance))));
}

namespace {

/// The features of `count` voxels: voxelAt(i) names the i-th, out[i] receives its record. The
/// covariances are collected in batches and solved four at a time (one by one the solver is
/// latency bound).
template <typename VoxelAt>
void featuresOfVoxels(const VoxelGrid& grid, const std::vector<FixedMoments>& sums,
                      int minSupportPoints, std::size_t count, VoxelAt voxelAt, EigenFeature* out) {
  constexpr std::size_t kBatch = 64;
  SymmetricMatrix3 matrices[kBatch] =
      {};  // (zeroed: GCC cannot see that only filled ones are read)
  SymmetricEigen3 solved[kBatch];
  std::size_t slots[kBatch];
  std::size_t pending = 0;
  // Coordinates are multiples of the grid's quantum: points that do not all coincide spread by
  // at least one quantum, a variance of order quantum^2 / n, far above this bound.
  const double degenerateBelow = kDegenerateVariance * grid.quantum() * grid.quantum();
  const auto flush = [&] {
    decomposeSymmetric3(matrices, solved, pending);
    for (std::size_t b = 0; b < pending; ++b) {
      setSolution(solved[b], out[slots[b]], degenerateBelow);
    }
    pending = 0;
  };
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t v = voxelAt(i);
    const Moments m = grid.decode(sums[v], grid.key(v));
    out[i] = EigenFeature{};
    out[i].supportPoints = static_cast<std::uint32_t>(m.n);
    if (m.n < static_cast<double>(minSupportPoints)) {
      continue;
    }
    out[i].mean = (grid.centre(grid.key(v)) + m.mean()).cast<float>();
    matrices[pending] = upperTriangle(m.covariance());
    slots[pending++] = i;
    if (pending == kBatch) {
      flush();
    }
  }
  flush();
}

}  // namespace

void computeEigenFeatures(const VoxelGrid& grid, const SupportResult& support, int minSupportPoints,
                          int threads, std::vector<EigenFeature>& out, TaskContext& task) {
  resizeHuge(out, grid.voxelCount());
  parallelChunks(grid.voxelCount(), 8192, threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    featuresOfVoxels(
        grid, support.sums, minSupportPoints, end - begin,
        [begin](std::size_t i) { return begin + i; }, out.data() + begin);
  });
}

void eigenFeaturesOfVoxels(const VoxelGrid& grid, const std::vector<FixedMoments>& sums,
                           const std::uint32_t* voxels, std::size_t count, int minSupportPoints,
                           EigenFeature* out) {
  featuresOfVoxels(
      grid, sums, minSupportPoints, count,
      [voxels](std::size_t i) { return std::size_t{voxels[i]}; }, out);
}

}  // namespace lidarscope::core
