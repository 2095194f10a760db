// The closed-form 3x3 solver against Eigen's iterative one, on random covariances and on the
// degenerate shapes lidar supports produce (lines, discs, isotropic, rank one, zero); the
// four-lane AVX2 path gives the scalar path's bits.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "core/common/Cpu.h"
#include "core/features/SymmetricEigen3.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

/// R diag(values) R^T for a random rotation R.
Eigen::Matrix3d withSpectrum(test::Rng& rng, const Eigen::Vector3d& values) {
  const Eigen::Quaterniond q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                             rng.uniform(-1, 1));
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  return r * values.asDiagonal() * r.transpose();
}

/// Checks eigenvalues against Eigen's iterative solver and the vectors by their residuals:
/// |A e - l e| small next to the spread, unit length, e0 orthogonal to e2.
void expectSolves(const Eigen::Matrix3d& a, const char* what) {
  const SymmetricEigen3 s =
      decomposeSymmetric3({a(0, 0), a(0, 1), a(0, 2), a(1, 1), a(1, 2), a(2, 2)});
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> reference(a);  // iterative QL
  const double scale = std::max(1e-300, reference.eigenvalues().cwiseAbs().maxCoeff());
  for (int i = 0; i < 3; ++i) {
    ASSERT_NEAR(s.values[i], reference.eigenvalues()[2 - i], 1e-14 * scale)
        << what << ", value " << i;
  }
  const Eigen::Vector3d e0(s.e0[0], s.e0[1], s.e0[2]);
  const Eigen::Vector3d e2(s.e2[0], s.e2[1], s.e2[2]);
  ASSERT_NEAR(e0.norm(), 1.0, 1e-12) << what;
  ASSERT_NEAR(e2.norm(), 1.0, 1e-12) << what;
  ASSERT_NEAR(e0.dot(e2), 0.0, 1e-9) << what;
  ASSERT_LT((a * e0 - s.values[0] * e0).norm(), 1e-9 * scale) << what << ", e0";
  ASSERT_LT((a * e2 - s.values[2] * e2).norm(), 1e-9 * scale) << what << ", e2";
  // Without the vectors: the cubic's deflated root where the smallest is not the separated one.
  const double smallest =
      smallestEigenvalueSymmetric3({a(0, 0), a(0, 1), a(0, 2), a(1, 1), a(1, 2), a(2, 2)});
  ASSERT_NEAR(smallest, reference.eigenvalues()[0], 1e-8 * scale) << what << ", smallest alone";
}

TEST(SymmetricEigen3, MatchesTheIterativeSolverOnRandomCovariances) {
  test::Rng rng(31);
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::Vector3d values(std::pow(10.0, rng.uniform(-6, 0)),
                                 std::pow(10.0, rng.uniform(-6, 0)),
                                 std::pow(10.0, rng.uniform(-6, 0)));
    expectSolves(withSpectrum(rng, values), "random");
  }
}

TEST(SymmetricEigen3, DegenerateShapes) {
  test::Rng rng(32);
  for (int trial = 0; trial < 2000; ++trial) {
    expectSolves(withSpectrum(rng, {1.0, 1e-4, 1e-4}), "line (l1 = l2)");
    expectSolves(withSpectrum(rng, {0.08, 0.08, 2e-5}), "disc (l0 = l1)");
    expectSolves(withSpectrum(rng, {0.02, 1e-9, 0.0}), "rank one");
    expectSolves(withSpectrum(rng, {0.3, 0.3, 0.3 * (1 + 1e-12)}), "nearly isotropic");
  }
  expectSolves(Eigen::Matrix3d::Identity() * 0.25, "isotropic");
  expectSolves(Eigen::Matrix3d::Zero(), "zero");
  expectSolves(Eigen::Vector3d(3.0, 2.0, 1.0).asDiagonal(), "diagonal");
}

TEST(SymmetricEigen3, FourLanesGiveTheScalarBits) {
  if (!cpuHasAvx2()) {
    GTEST_SKIP() << "this CPU has no AVX2: only the scalar path runs";
  }
  test::Rng rng(33);
  std::vector<SymmetricMatrix3> matrices;
  for (int trial = 0; trial < 4000; ++trial) {  // random spectra mixed with every degenerate shape
    const int shape = trial % 5;
    const Eigen::Vector3d values =
        shape == 0   ? Eigen::Vector3d(1.0, 1e-4, 1e-4)
        : shape == 1 ? Eigen::Vector3d(0.08, 0.08, 2e-5)
        : shape == 2
            ? Eigen::Vector3d(0.2, 0.2, 0.2)
            : Eigen::Vector3d(rng.uniform(0, 1), rng.uniform(0, 1e-2), rng.uniform(0, 1e-4));
    const Eigen::Matrix3d a = shape == 2 && trial % 2 == 0 ? Eigen::Matrix3d(values.asDiagonal())
                                                           : withSpectrum(rng, values);
    matrices.push_back({a(0, 0), a(0, 1), a(0, 2), a(1, 1), a(1, 2), a(2, 2)});
  }
  matrices.push_back({0, 0, 0, 0, 0, 0});
  std::vector<SymmetricEigen3> batched(matrices.size());
  decomposeSymmetric3(matrices.data(), batched.data(), matrices.size());
  for (std::size_t i = 0; i < matrices.size(); ++i) {
    const SymmetricEigen3 one = decomposeSymmetric3(matrices[i]);
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(batched[i].values[c], one.values[c]) << "matrix " << i;
      ASSERT_EQ(batched[i].e0[c], one.e0[c]) << "matrix " << i;
      ASSERT_EQ(batched[i].e2[c], one.e2[c]) << "matrix " << i;
    }
  }
}

}  // namespace
}  // namespace lidarscope::core
