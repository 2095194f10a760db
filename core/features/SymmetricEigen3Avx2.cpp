// The four-lane path of SymmetricEigen3, built with -mavx2 (and no FMA, so every product is
// rounded as in the scalar path). Called only when the CPU has AVX2.

#include "core/features/SymmetricEigen3.h"

#if defined(__x86_64__) && defined(__AVX2__)

#include "core/common/Lane4Avx2.h"
#include "core/features/SymmetricEigen3Lanes.h"

namespace lidarscope::core::detail {

namespace {

using lanes::Lane4;

Lane4 gather(const SymmetricMatrix3* in, double SymmetricMatrix3::*field) {
  return _mm256_set_pd(in[3].*field, in[2].*field, in[1].*field, in[0].*field);
}

void scatter(Lane4 lane, SymmetricEigen3* out, double (SymmetricEigen3::*field)[3], int index) {
  alignas(32) double values[4];
  _mm256_store_pd(values, lane.v);
  for (int i = 0; i < 4; ++i) (out[i].*field)[index] = values[i];
}

}  // namespace

void decomposeSymmetric3x4Avx2(const SymmetricMatrix3* in, SymmetricEigen3* out) noexcept {
  const lanes::Matrix<Lane4> m{
      gather(in, &SymmetricMatrix3::xx), gather(in, &SymmetricMatrix3::xy),
      gather(in, &SymmetricMatrix3::xz), gather(in, &SymmetricMatrix3::yy),
      gather(in, &SymmetricMatrix3::yz), gather(in, &SymmetricMatrix3::zz)};
  const lanes::Result<Lane4> r = lanes::decompose(m);
  for (int i = 0; i < 3; ++i) scatter(r.values[i], out, &SymmetricEigen3::values, i);
  scatter(r.e0.x, out, &SymmetricEigen3::e0, 0);
  scatter(r.e0.y, out, &SymmetricEigen3::e0, 1);
  scatter(r.e0.z, out, &SymmetricEigen3::e0, 2);
  scatter(r.e2.x, out, &SymmetricEigen3::e2, 0);
  scatter(r.e2.y, out, &SymmetricEigen3::e2, 1);
  scatter(r.e2.z, out, &SymmetricEigen3::e2, 2);
}

}  // namespace lidarscope::core::detail

#else  // not built for AVX2: never called (cpuHasAvx2 is then false)

namespace lidarscope::core::detail {
void decomposeSymmetric3x4Avx2(const SymmetricMatrix3* in, SymmetricEigen3* out) noexcept {
  for (int i = 0; i < 4; ++i) out[i] = decomposeSymmetric3(in[i]);
}
}  // namespace lidarscope::core::detail

#endif
