// Writes a big LAS cloud tiled from the Oakland blocks (tests/support/TiledOakland.h), for the
// 20M- and 100M-point measurements of docs/benchmarks.md:
//   make_big_cloud OUT.las POINTS [COLUMNS]   (COLUMNS copies per row; default: a square layout)

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/io/CloudIo.h"
#include "tests/support/TiledOakland.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: make_big_cloud OUT.las POINTS [COLUMNS]\n");
    return 2;
  }
  try {
    const std::uint64_t points = std::strtoull(argv[2], nullptr, 10);
    // About 614,627 points per copy of the seven blocks: a square of copies by default.
    const auto copies = static_cast<double>(points) / 614627.0;
    const unsigned columns = argc == 4 ? static_cast<unsigned>(std::strtoul(argv[3], nullptr, 10))
                                       : static_cast<unsigned>(std::ceil(std::sqrt(copies)));
    const lidarscope::core::PointCloud cloud = lidarscope::test::tiledOakland(points, 3, columns);
    if (cloud.size() == 0) {
      std::fprintf(stderr, "make_big_cloud: the Oakland blocks of ../shared/data are missing\n");
      return 1;
    }
    lidarscope::core::io::writeCloud(argv[1], cloud);
    std::printf("%s: %llu points, %u copies per row\n", argv[1],
                static_cast<unsigned long long>(cloud.size()), columns);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_big_cloud: %s\n", e.what());
    return 1;
  }
  return 0;
}
