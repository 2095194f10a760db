#include "core/classify/Grouping.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/common/Error.h"
#include "core/grid/ConnectedVoxels.h"

namespace lidarscope::core {

namespace {
enum class DirectionTest { None, Tangent, Normal };
}  // namespace

void GroupingOptions::validate() const {
  if (!(angleDegrees >= 0.0 && angleDegrees <= 90.0)) {
    throw ParameterError("grouping angle must be in [0, 90] degrees, got " +
                         std::to_string(angleDegrees));
  }
  if (maxGapVoxels < 1 || maxGapVoxels > 4) {
    throw ParameterError("grouping gap must be 1..4 voxels, got " + std::to_string(maxGapVoxels));
  }
}

void groupVoxels(const VoxelGrid& grid, const std::vector<EigenFeature>& features,
                 const VoxelClasses& classes, const GroupingOptions& options, VoxelGrouping& out,
                 TaskContext& task) {
  options.validate();
  const std::size_t count = grid.voxelCount();
  if (features.size() != count || classes.label.size() != count) {
    throw ParameterError("grouping needs the features and classes of this grid");
  }
  std::vector<DirectionTest> test(classes.names.size(), DirectionTest::None);
  const bool directions = options.angleDegrees < 90.0;
  for (std::size_t c = 0; c < classes.names.size() && directions; ++c) {
    test[c] = classes.names[c] == "linear"
                  ? (options.linearDirections ? DirectionTest::Tangent : DirectionTest::None)
              : classes.names[c] == "surface" ? DirectionTest::Normal
                                              : DirectionTest::None;
  }
  const float cosine = static_cast<float>(std::cos(options.angleDegrees * M_PI / 180.0));
  const auto direction = [&](std::size_t v, DirectionTest t) -> const Eigen::Vector3f& {
    return t == DirectionTest::Tangent ? features[v].e0 : features[v].e2;
  };

  DisjointSets sets(count);
  joinNeighbourVoxels(
      grid, options.maxGapVoxels, [&](std::size_t v) { return classes.label[v] != kUnknownClass; },
      [&](std::size_t v, std::size_t w) {
        const std::uint8_t label = classes.label[v];
        if (classes.label[w] != label) {
          return false;
        }
        const DirectionTest t = test[label];
        return t == DirectionTest::None ||
               std::fabs(direction(v, t).dot(direction(w, t))) >= cosine;
      },
      sets, task, "grouping");

  // A set's root is its first voxel (the smaller index becomes the root), so one pass in voxel
  // order meets every root before its other voxels: voxelComponent first counts each root's
  // voxels, then holds the ids, which a root gets in that pass when its set is large enough.
  out.voxelComponent.assign(count, 0);
  std::vector<std::uint32_t>& component = out.voxelComponent;
  for (std::size_t v = 0; v < count; ++v) {
    if (classes.label[v] != kUnknownClass) {
      ++component[sets.find(static_cast<std::uint32_t>(v))];
    }
  }
  out.components.clear();
  std::vector<Eigen::Matrix3f> directionScatter;
  const double half = grid.voxelSize() / 2.0;
  const bool counted = grid.hasMoments();
  for (std::size_t v = 0; v < count; ++v) {
    if (classes.label[v] == kUnknownClass) {
      continue;
    }
    const std::uint32_t root = sets.find(static_cast<std::uint32_t>(v));
    if (root == v) {
      const bool large = component[v] >= options.minVoxels;
      component[v] = 0;
      if (large) {
        out.components.emplace_back();
        out.components.back().classLabel = classes.label[v];
        const Eigen::Vector3d c = grid.centre(grid.key(v));
        out.components.back().min = c.array() - half;
        out.components.back().max = c.array() + half;
        directionScatter.push_back(Eigen::Matrix3f::Zero());
        component[v] = static_cast<std::uint32_t>(out.components.size());
      }
    } else {
      component[v] = component[root];
    }
    const std::uint32_t id = component[v];
    if (id == 0) {
      continue;
    }
    VoxelComponent& c = out.components[id - 1];
    ++c.voxels;
    c.points += counted ? grid.count(v) : 0;
    const Eigen::Vector3d centre = grid.centre(grid.key(v));
    c.min = c.min.cwiseMin((centre.array() - half).matrix());
    c.max = c.max.cwiseMax((centre.array() + half).matrix());
    const DirectionTest t = test[classes.label[v]];
    if (t != DirectionTest::None) {
      directionScatter[id - 1] += direction(v, t) * direction(v, t).transpose();
    }
  }
  if (!counted) {
    // A numbering grid keeps no counts: the points are counted through their voxels.
    for (const std::uint32_t voxel : grid.pointVoxel()) {
      if (const std::uint32_t id = component[voxel]; id != 0) {
        ++out.components[id - 1].points;
      }
    }
  }
  for (std::size_t id = 0; id < out.components.size(); ++id) {
    if (!directionScatter[id].isZero()) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver(directionScatter[id]);
      out.components[id].direction = solver.eigenvectors().col(2);
    }
  }
}

void attachComponentsToPoints(const VoxelGrid& grid, const VoxelGrouping& grouping,
                              PointCloud& cloud) {
  const auto& pointVoxel = grid.pointVoxel();
  if (pointVoxel.size() != cloud.size() || grouping.voxelComponent.size() != grid.voxelCount()) {
    throw ParameterError("the components were computed for another cloud");
  }
  const std::string name = cloud.resultName("component");
  if (cloud.findField(name) != nullptr) {
    cloud.removeField(name);
  }
  auto* component = cloud.fieldOrAdd(name, ScalarType::UInt32).data<std::uint32_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    component[p] = grouping.voxelComponent[pointVoxel[p]];
  }
}

}  // namespace lidarscope::core
