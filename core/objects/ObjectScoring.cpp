#include "core/objects/ObjectScoring.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/cloud/CloudSubset.h"
#include "core/grid/ConnectedVoxels.h"

namespace lidarscope::core {

namespace {
constexpr double kReferenceVoxel = 0.1;
constexpr int kReferenceGapVoxels = 10;
constexpr std::size_t kReferenceMinPoints = 20;

struct ReferenceObject {
  ObjectKind kind = ObjectKind::None;
  std::size_t points = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
};

bool isPillar(ObjectKind kind) { return kind == ObjectKind::Pole || kind == ObjectKind::Trunk; }

/// The reference objects, and per point its reference (-1 none).
std::vector<ReferenceObject> referenceObjects(const PointCloud& cloud,
                                              const std::vector<std::int64_t>& labels,
                                              const std::vector<ObjectKind>& kinds,
                                              std::vector<int>& pointReference) {
  std::map<std::int64_t, std::vector<std::uint32_t>> byLabel;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    if (labels[p] >= 0 && kinds[p] != ObjectKind::None) {
      byLabel[labels[p]].push_back(static_cast<std::uint32_t>(p));
    }
  }
  std::vector<ReferenceObject> references;
  pointReference.assign(cloud.size(), -1);
  for (const auto& [label, points] : byLabel) {
    const PointCloud subset = gatherPoints(cloud, points);
    VoxelGrid grid(kReferenceVoxel);
    grid.build(subset, TaskContext::none(), 0, VoxelGrid::Contents::Numbering);
    DisjointSets sets(grid.voxelCount());
    joinNeighbourVoxels(
        grid, kReferenceGapVoxels, [](std::size_t) { return true; },
        [](std::size_t, std::size_t) { return true; }, sets, TaskContext::none(), "references");
    std::map<std::uint32_t, std::vector<std::uint32_t>> groups;
    for (std::size_t i = 0; i < points.size(); ++i) {
      groups[sets.find(grid.pointVoxel()[i])].push_back(points[i]);
    }
    for (const auto& [root, members] : groups) {
      if (members.size() < kReferenceMinPoints) {
        continue;
      }
      ReferenceObject reference;
      reference.kind = kinds[members.front()];
      reference.points = members.size();
      for (const std::uint32_t p : members) {
        const Eigen::Vector3d at = cloud.localPoint(p).cast<double>();
        reference.min = reference.min.cwiseMin(at);
        reference.max = reference.max.cwiseMax(at);
        pointReference[p] = static_cast<int>(references.size());
      }
      references.push_back(reference);
    }
  }
  return references;
}
}  // namespace

ObjectKind referenceKindOf(std::string_view labelName) {
  const auto has = [&](std::string_view part) {
    return labelName.find(part) != std::string_view::npos;
  };
  if (has("wire")) {
    return ObjectKind::Wire;
  }
  if (has("trunk")) {
    return ObjectKind::Trunk;
  }
  if (has("pole") || has("post") || has("support")) {
    return ObjectKind::Pole;
  }
  return ObjectKind::None;
}

ObjectScores scoreObjects(const PointCloud& cloud, const ObjectExtraction& objects,
                          const std::vector<std::int64_t>& labels,
                          const std::vector<ObjectKind>& kinds) {
  std::vector<int> pointReference;
  const std::vector<ReferenceObject> references =
      referenceObjects(cloud, labels, kinds, pointReference);
  ObjectScores scores;
  for (const ReferenceObject& reference : references) {
    ++(isPillar(reference.kind) ? scores.pillars : scores.wires).references;
  }
  // Each detection's points by reference.
  std::vector<std::map<int, std::size_t>> overlap(objects.objects.size());
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const std::uint32_t object = objects.pointObject[p];
    if (object != 0) {
      ++overlap[object - 1][pointReference[p]];
    }
  }
  std::vector<std::uint8_t> found(references.size(), 0);
  for (std::size_t o = 0; o < objects.objects.size(); ++o) {
    const MeasuredObject& object = objects.objects[o];
    const bool pillar = isPillar(object.kind);
    if (!pillar && object.kind != ObjectKind::Wire) {
      continue;
    }
    KindScore& score = pillar ? scores.pillars : scores.wires;
    ++score.detections;
    const auto best =
        std::max_element(overlap[o].begin(), overlap[o].end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    if (best == overlap[o].end() || best->first < 0 || 2 * best->second < object.points) {
      continue;
    }
    const ReferenceObject& reference = references[static_cast<std::size_t>(best->first)];
    if (isPillar(reference.kind) != pillar) {
      continue;
    }
    ++score.matchedDetections;
    found[static_cast<std::size_t>(best->first)] = 1;
    if (pillar) {
      score.heightErrors.push_back(object.height - (reference.max.z() - reference.min.z()));
      if (std::isfinite(object.diameter)) {
        const Eigen::Vector3d extent = reference.max - reference.min;
        score.diameterErrors.push_back(object.diameter - std::max(extent.x(), extent.y()));
      }
    }
  }
  for (std::size_t r = 0; r < references.size(); ++r) {
    if (found[r] != 0) {
      ++(isPillar(references[r].kind) ? scores.pillars : scores.wires).matchedReferences;
    }
  }
  return scores;
}

}  // namespace lidarscope::core
