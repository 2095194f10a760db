// Reads a cloud, computes Lalonde et al.'s saliency features with the default settings and prints
// how many points have a defined support and how many of those are surface-like (planarity above
// linearity and scattering): a smallest real use of the installed core.

#include <cmath>
#include <cstdio>
#include <exception>

#include "core/io/CloudIo.h"
#include "core/pipeline/FeaturePipeline.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: count_surfaces CLOUD\n");
    return 2;
  }
  try {
    using namespace lidarscope::core;
    io::ReadResult read = io::readCloud(argv[1]);
    FeatureRun run;
    run.run(read.cloud, AnalysisSettings{});
    run.attachToPoints(read.cloud);
    const float* planarity = read.cloud.field("planarity").data<float>();
    const float* linearity = read.cloud.field("linearity").data<float>();
    const float* scattering = read.cloud.field("scattering").data<float>();
    std::size_t defined = 0;
    std::size_t surface = 0;
    for (std::size_t i = 0; i < read.cloud.size(); ++i) {
      if (std::isnan(planarity[i])) {
        continue;
      }
      ++defined;
      surface += planarity[i] > linearity[i] && planarity[i] > scattering[i] ? 1 : 0;
    }
    std::printf("points %zu defined %zu surface %zu\n", read.cloud.size(), defined, surface);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "count_surfaces: %s\n", error.what());
    return 1;
  }
  return 0;
}
