#include "core/features/EigenFeatures.h"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>

#include "core/common/HugePages.h"
#include "core/common/Parallel.h"

namespace lidarscope::core {

namespace {
constexpr std::array<std::string_view, kFeatureCount> kNames = {
    "lambda0",      "lambda1",     "lambda2",     "linearity",         "planarity",
    "scattering",   "omnivariance", "anisotropy", "eigenentropy",      "eigen_sum",
    "surface_variation", "verticality", "saliency_scatter", "saliency_linear", "saliency_surface",
    "normal_x",     "normal_y",    "normal_z",    "tangent_x",         "tangent_y",
    "tangent_z"};
}  // namespace

std::string_view featureName(Feature feature) noexcept {
  return kNames[static_cast<std::size_t>(feature)];
}

float featureValue(const EigenFeature& f, Feature feature) noexcept {
  const double l0 = f.lambda[0];
  const double l1 = f.lambda[1];
  const double l2 = f.lambda[2];
  const double sum = l0 + l1 + l2;
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  double value = 0.0;
  switch (feature) {
    case Feature::Lambda0: value = l0; break;
    case Feature::Lambda1: value = l1; break;
    case Feature::Lambda2: value = l2; break;
    case Feature::Linearity: value = ratio(l0 - l1, l0); break;
    case Feature::Planarity: value = ratio(l1 - l2, l0); break;
    case Feature::Scattering: value = ratio(l2, l0); break;
    case Feature::Omnivariance:
      value = sum > 0 ? std::cbrt((l0 / sum) * (l1 / sum) * (l2 / sum)) : 0.0;
      break;
    case Feature::Anisotropy: value = ratio(l0 - l2, l0); break;
    case Feature::Eigenentropy:
      for (double l : {l0, l1, l2}) {
        const double e = ratio(l, sum);
        value -= e > 0 ? e * std::log(e) : 0.0;  // 0 ln 0 := 0
      }
      break;
    case Feature::EigenSum: value = sum; break;
    case Feature::SurfaceVariation: value = ratio(l2, sum); break;
    case Feature::Verticality: value = f.valid ? 1.0 - std::fabs(f.e2.z()) : 0.0; break;
    case Feature::SaliencyScatter: value = l2; break;
    case Feature::SaliencyLinear: value = l0 - l1; break;
    case Feature::SaliencySurface: value = l1 - l2; break;
    case Feature::NormalX: value = f.e2.x(); break;
    case Feature::NormalY: value = f.e2.y(); break;
    case Feature::NormalZ: value = f.e2.z(); break;
    case Feature::TangentX: value = f.e0.x(); break;
    case Feature::TangentY: value = f.e0.y(); break;
    case Feature::TangentZ: value = f.e0.z(); break;
  }
  return static_cast<float>(value);
}

EigenFeature decompose(const Eigen::Matrix3d& covariance) {
  // Closed form in double: about 10x faster than the iterative solver and, with l0 / l2 below
  // ~1e8 (a 2 m wire with 1 cm noise is 3e3), accurate to far better than the data.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  const Eigen::Vector3d values = solver.eigenvalues();  // ascending
  EigenFeature f;
  for (int i = 0; i < 3; ++i) {
    f.lambda[i] = static_cast<float>(std::max(0.0, values[2 - i]));
  }
  f.e0 = solver.eigenvectors().col(2).cast<float>();
  f.e2 = solver.eigenvectors().col(0).cast<float>();
  // A sign convention so results do not flip between runs or methods: normals point up (+z),
  // tangents towards +x, ties broken by the next axis.
  const auto orient = [](Eigen::Vector3f& v, int axis) {
    const float lead = v[axis] != 0.0F ? v[axis] : (v[(axis + 1) % 3] != 0.0F ? v[(axis + 1) % 3] : v[(axis + 2) % 3]);
    if (lead < 0.0F) {
      v = -v;
    }
  };
  orient(f.e2, 2);
  orient(f.e0, 0);
  f.valid = true;
  return f;
}

float smallestEigenvalue(const Eigen::Matrix3d& covariance) {
  // The same closed form as decompose, without the eigenvectors: the same value, bit for bit.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance, Eigen::EigenvaluesOnly);
  return static_cast<float>(std::max(0.0, solver.eigenvalues()[0]));
}

void computeEigenFeatures(const VoxelGrid& grid, const SupportResult& support,
                          int minSupportPoints, int threads, std::vector<EigenFeature>& out,
                          TaskContext& task) {
  const std::size_t count = grid.voxelCount();
  resizeHuge(out, count);
  parallelChunks(count, 8192, threads, [&](std::size_t begin, std::size_t end) {
    task.checkCancelled();
    for (std::size_t v = begin; v < end; ++v) {
      const Moments m = grid.decode(support.sums[v], grid.key(v));
      if (m.n < static_cast<double>(minSupportPoints)) {
        out[v] = EigenFeature{};
        out[v].supportPoints = static_cast<std::uint32_t>(m.n);
        continue;
      }
      EigenFeature f = decompose(m.covariance());
      f.supportPoints = static_cast<std::uint32_t>(m.n);
      f.mean = (grid.centre(grid.key(v)) + m.mean()).cast<float>();
      out[v] = f;
    }
  });
}

}  // namespace lidarscope::core
