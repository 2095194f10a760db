#include "core/features/SymmetricEigen3.h"

#include <cmath>

#include "core/common/Cpu.h"
#include "core/common/Lane1.h"
#include "core/features/SymmetricEigen3Lanes.h"

namespace lidarscope::core {

using lanes::Lane1;

SymmetricEigen3 decomposeSymmetric3(const SymmetricMatrix3& a) noexcept {
  const lanes::Matrix<Lane1> m{a.xx, a.xy, a.xz, a.yy, a.yz, a.zz};
  const lanes::Result<Lane1> r = lanes::decompose(m);
  return {{r.values[0].v, r.values[1].v, r.values[2].v},
          {r.e0.x.v, r.e0.y.v, r.e0.z.v},
          {r.e2.x.v, r.e2.y.v, r.e2.z.v}};
}

double smallestEigenvalueSymmetric3(const SymmetricMatrix3& a) noexcept {
  return lanes::smallestValue(lanes::Matrix<Lane1>{a.xx, a.xy, a.xz, a.yy, a.yz, a.zz}).v;
}

void decomposeSymmetric3(const SymmetricMatrix3* in, SymmetricEigen3* out,
                         std::size_t count) noexcept {
  std::size_t i = 0;
  if (cpuHasAvx2()) {
    for (; i + 4 <= count; i += 4) {
      detail::decomposeSymmetric3x4Avx2(in + i, out + i);
    }
  }
  for (; i < count; ++i) {
    out[i] = decomposeSymmetric3(in[i]);
  }
}

}  // namespace lidarscope::core
