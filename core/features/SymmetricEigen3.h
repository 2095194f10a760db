#pragma once
// Closed-form eigen decomposition of symmetric 3x3 matrices (covariances), one at a time or four
// at once (AVX2 when the CPU has it). Both give the same bits: the same IEEE operations in the
// same order (core/features/SymmetricEigen3Lanes.h), so a voxel's features do not depend on
// which path computed them.
//
// Why our own: it runs once per voxel, and Eigen's computeDirect is a latency-bound scalar chain
// of divisions and square roots, which four lanes share here. The separated eigenvalue
// comes from the depressed cubic x^3 - 3x - 2r = 0 of the shifted, scaled matrix (a quadratic
// start, two Halley steps); its eigenvector is the longest cross product of two rows of
// A - l I; the other two eigenvalues and vectors come from the 2x2 problem in the plane
// orthogonal to it, which stays accurate, defined and orthogonal when two eigenvalues coincide
// (tested against Eigen's iterative solver: within 1e-14 of l0, where computeDirect is 2e-9).

#include <cstddef>

namespace lidarscope::core {

/// The upper triangle of a symmetric matrix: xx, xy, xz, yy, yz, zz.
struct SymmetricMatrix3 {
  double xx, xy, xz, yy, yz, zz;
};

struct SymmetricEigen3 {
  double values[3];  ///< descending
  double e0[3];      ///< unit eigenvector of values[0]
  double e2[3];      ///< unit eigenvector of values[2]
};

SymmetricEigen3 decomposeSymmetric3(const SymmetricMatrix3& a) noexcept;

/// The smallest eigenvalue without the vectors (cheaper): exact to rounding when it is the
/// separated one, else within about 1e-9 of l0 (the accuracy of Eigen's closed form); so not
/// always decomposeSymmetric3's bits.
double smallestEigenvalueSymmetric3(const SymmetricMatrix3& a) noexcept;

/// out[i] = decomposeSymmetric3(in[i]) for i < count, bit for bit, four at a time where the CPU
/// has AVX2.
void decomposeSymmetric3(const SymmetricMatrix3* in, SymmetricEigen3* out,
                         std::size_t count) noexcept;

namespace detail {
/// The four-lane AVX2 path (call only when the CPU has AVX2); exposed for the tests.
void decomposeSymmetric3x4Avx2(const SymmetricMatrix3* in, SymmetricEigen3* out) noexcept;
}  // namespace detail

}  // namespace lidarscope::core
