#pragma once
// Objects scored against labelled reference objects (Oakland's labels name poles, trunks and
// wires): a reference object is a connected group of points of one label (voxels of 0.1 m
// within 10 voxels of each other: a pole hidden in its middle by a sign is one; at least 20
// points); a detected object matches the reference
// holding most of its points, when that is at least half of them and of its kind group (a pole
// or trunk for the pillars, a wire for the wires). Precision: matched detections over
// detections; recall: references with a match over references. The measurements' errors: a
// matched pillar's height (top above its ground) against the reference's vertical extent, its
// diameter against the reference's horizontal extent (the larger of x and y).

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/objects/Objects.h"

namespace lidarscope::core {

struct KindScore {
  std::size_t references = 0;
  std::size_t detections = 0;
  std::size_t matchedReferences = 0;
  std::size_t matchedDetections = 0;
  std::vector<double> heightErrors;    ///< detected minus reference, per matched pillar (m)
  std::vector<double> diameterErrors;  ///< the same for diameters
  double precision() const {
    return detections == 0
               ? 0.0
               : static_cast<double>(matchedDetections) / static_cast<double>(detections);
  }
  double recall() const {
    return references == 0
               ? 0.0
               : static_cast<double>(matchedReferences) / static_cast<double>(references);
  }
};

struct ObjectScores {
  KindScore pillars;  ///< poles and trunks
  KindScore wires;
};

/// The kind of reference object a label names: Wire for a name with "wire", Trunk with "trunk",
/// Pole with "pole", "post" or "support" (Oakland's utility_pole, lamp_support,
/// traffic_lights_support), None for the others (a crossarm, foliage).
ObjectKind referenceKindOf(std::string_view labelName);

/// Scores `objects` of `cloud` against the references that `labels` (per point, a label code;
/// negative for none) and `kinds` (per point, the label's kind: Pole, Trunk, Wire, or None)
/// define.
ObjectScores scoreObjects(const PointCloud& cloud, const ObjectExtraction& objects,
                          const std::vector<std::int64_t>& labels,
                          const std::vector<ObjectKind>& kinds);

}  // namespace lidarscope::core
