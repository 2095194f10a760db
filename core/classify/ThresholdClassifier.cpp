#include "core/classify/ThresholdClassifier.h"

#include <algorithm>

#include "core/common/Error.h"
#include "core/common/Parallel.h"

namespace lidarscope::core {

void SaliencyThresholds::validate() const {
  const auto check = [](double value, const char* name) {
    if (!(value >= 0.0 && value <= 1.0)) {
      throw ParameterError(std::string(name) + " must be in [0, 1], got " + std::to_string(value));
    }
  };
  check(linearThreshold, "linear threshold");
  check(surfaceThreshold, "surface threshold");
}

void classifyByThresholds(const std::vector<EigenFeature>& features, const SaliencyThresholds& t,
                          int threads, VoxelClasses& out) {
  t.validate();
  out.names = {"scatter", "linear", "surface"};
  out.label.resize(features.size());
  out.confidence.resize(features.size());
  const auto margin = [](double value, double threshold, bool above) {
    const double room = above ? 1.0 - threshold : threshold;
    const double past = above ? value - threshold : threshold - value;
    return static_cast<float>(room > 0 ? std::clamp(past / room, 0.0, 1.0) : 1.0);
  };
  parallelChunks(features.size(), 1 << 15, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      const EigenFeature& f = features[v];
      if (!f.valid) {
        out.label[v] = kUnknownClass;
        out.confidence[v] = 0.0F;
        continue;
      }
      const double linearity = featureValue(f, Feature::Linearity);
      const double planarity = featureValue(f, Feature::Planarity);
      if (linearity >= t.linearThreshold) {
        out.label[v] = 1;
        out.confidence[v] = margin(linearity, t.linearThreshold, true);
      } else if (planarity >= t.surfaceThreshold) {
        out.label[v] = 2;
        out.confidence[v] = margin(planarity, t.surfaceThreshold, true);
      } else {
        out.label[v] = 0;
        out.confidence[v] = std::min(margin(linearity, t.linearThreshold, false),
                                     margin(planarity, t.surfaceThreshold, false));
      }
    }
  });
}

}  // namespace lidarscope::core
