#include "core/common/Cpu.h"

namespace lidarscope::core {

bool cpuHasAvx2() noexcept {
#if defined(__x86_64__) && defined(LIDARSCOPE_AVX2_FILES)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

}  // namespace lidarscope::core
