#pragma once
// From components to objects, the last stages of Lalonde et al.'s pipeline: each grouping
// component (voxels of one class and direction, core/classify/Grouping), a linear one cut where
// its voxels' axes turn from vertical to horizontal, becomes an object of a kind, measured from a
// model fitted to its points (ModelFitting, WireCurve). The kinds and their rules
// (docs/algorithms.md, "Objects"):
//   pole:   a vertical linear component that reaches the ground, with no canopy around its top
//   trunk:  the same with a canopy (scatter voxels) around its top
//   branch: a linear component that is neither (floating, oblique, or a wire's shape failing)
//   wire:   a horizontal linear component high above the ground, straight along a hanging
//           curve, and isolated (few scatter voxels touch it)
//   facade: a surface component whose plane is vertical, tall and wide

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/classify/Grouping.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/TaskContext.h"
#include "core/features/EigenFeatures.h"
#include "core/grid/VoxelGrid.h"

namespace lidarscope::core {

enum class ObjectKind : std::uint8_t { None = 0, Pole, Trunk, Branch, Wire, Facade };
std::string_view objectKindName(ObjectKind kind);

/// The rules' thresholds (metres, degrees).
struct ObjectRules {
  std::size_t minPoints = 20;
  int maxGapVoxels = 4;  ///< segments join across gaps as the grouping did (objectGroupingOptions)
  int axisWindowVoxels = 4;             ///< a linear voxel's axis: its component's voxels this near
  double verticalWithinDegrees = 25.0;  ///< pole, trunk: axis within this of vertical
  double pillarJoinRadius = 0.5;        ///< vertical pieces on one axis: centres this near on x, y
  double pillarJoinGap = 3.0;           ///< ... and at most this far apart in height
  /// Pole, trunk: bottom this close to the ground (a parked car hides a foot).
  double reachesGroundWithin = 2.5;
  /// ... or this close when it is at least hiddenFootMinLength long and within
  /// hiddenFootMaxLeanDegrees of vertical (its foot hidden by a hedge or a sign).
  double hiddenFootWithin = 6.0;
  double hiddenFootMinLength = 3.0;
  double hiddenFootMaxLeanDegrees = 10.0;
  double minPoleHeight = 1.5;
  double maxPoleDiameter = 1.5;
  double canopyRadius = 2.0;              ///< trunk: scatter voxels within this of the axis
  std::size_t canopyVoxels = 400;         ///< ... around the top, at least this many
  double horizontalWithinDegrees = 30.0;  ///< wire: direction within this of horizontal
  /// Linear segments: top at least this far above the ground (lower: a curb's edge, a scan
  /// ring on the road).
  double minLinearHeight = 0.5;
  double minWireHeight = 2.5;  ///< wire: lowest point above the ground
  double minWireSpan = 2.0;
  double maxWireResidual = 0.25;       ///< wire: rms about its curve (a bundle's wires)
  double wirePlaneDistance = 0.2;      ///< wire: its vertical plane's inliers, horizontally
  double maxWireNeighbourRatio = 0.5;  ///< wire: scatter voxels touching it per wire voxel
  /// Linear segments: surface voxels touching them per voxel above this are a surface's edge.
  double maxSurfaceNeighbourRatio = 1.5;
  double minFacadeHeight = 2.5;
  double minFacadeWidth = 2.0;
  double maxFacadeTiltDegrees = 20.0;  ///< facade: plane within this of vertical
  double maxFacadeResidual = 0.15;     ///< facade: rms about its plane (foliage is rougher)
  double fitDistance = 0.05;           ///< sample consensus inlier distance
  double groundCell = 0.5;             ///< the ground raster's cells (GroundRaster)
  /// Throws ParameterError naming the rule for fewer than 3 points (a model's least), a negative
  /// or non-finite wire height, or a ground cell that is not positive.
  void validate() const;
};

/// One object and what was measured of it (local frame of the cloud, metres; NaN where the
/// measurement does not apply to its kind).
struct MeasuredObject {
  std::uint32_t id = 0;  ///< 1.., the per-point `object` field
  ObjectKind kind = ObjectKind::None;
  std::uint32_t component = 0;  ///< its grouping component id
  std::size_t points = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< its points' bounds
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  double groundZ = 0.0;  ///< the ground below it (GroundRaster: below its foot, a wire's low point)
  // Pole, trunk, branch: the fitted cylinder.
  double diameter = 0.0;
  double height = 0.0;                             ///< top above the ground
  double leanDegrees = 0.0;                        ///< the axis from vertical
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  ///< the axis at the ground
  Eigen::Vector3d axisTop = Eigen::Vector3d::Zero();
  // Wire: the fitted curve.
  double span = 0.0;
  double sag = 0.0;
  double clearance = 0.0;              ///< the curve's lowest point above the ground below it
  std::vector<Eigen::Vector3d> curve;  ///< 17 points along the fitted curve, for drawing
  // Facade: the fitted plane.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double width = 0.0;
  double fitResidual = 0.0;  ///< rms distance to the model (m)
};

/// The kinds measured by a cylinder (diameter, lean, base): pillars and branches.
bool measuredByCylinder(ObjectKind kind);
/// Where an object is: a pillar's or branch's base, else its bounds' centre.
Eigen::Vector3d objectAnchor(const MeasuredObject& object);
/// A facade's footprint: the ends of its plane's horizontal line across its extent, at the
/// middle of its bounds' height.
std::pair<Eigen::Vector3d, Eigen::Vector3d> facadeFootprint(const MeasuredObject& facade);

/// What was measured of an object, NaN where a measurement does not apply to its kind: height
/// (pillars, branches, facades), diameter and lean (pillars, branches), span, sag and clearance
/// (wires), width (facades). What the CSV and the window's table show.
struct ObjectMeasurements {
  double height = 0.0;
  double diameter = 0.0;
  double leanDegrees = 0.0;
  double span = 0.0;
  double sag = 0.0;
  double clearance = 0.0;
  double width = 0.0;
};
ObjectMeasurements measurementsOf(const MeasuredObject& object);

struct ObjectExtraction {
  std::vector<MeasuredObject> objects;
  std::vector<std::uint32_t> pointObject;  ///< per point: 0 none, else an object id
};

/// What extractObjects reads of a classified run.
struct ObjectInputs {
  const PointCloud* cloud = nullptr;
  const VoxelGrid* grid = nullptr;                      ///< the cloud's (pointVoxel)
  const std::vector<EigenFeature>* features = nullptr;  ///< the grid's (each voxel's axis)
  const VoxelClasses* classes = nullptr;  ///< per voxel, named scatter / linear / surface
  const VoxelGrouping* grouping = nullptr;
};

/// The grouping objects are cut from: gaps of up to 4 voxels, so that a wire sampled by scan
/// lines a few voxels apart, or a facade far from the scanner, stays one component; no direction
/// test for linear voxels, since a sparse wire's voxels' e0 follow the scan lines across it (the
/// segments' axes, from the voxels' positions, cut the components where they turn); surfaces
/// keep it (a building's corner parts its two walls).
GroupingOptions objectGroupingOptions();

/// Objects of every grouping component of at least rules.minPoints points. Throws
/// ParameterError for classes without "linear", inputs of another grid or rules that cannot be.
ObjectExtraction extractObjects(const ObjectInputs& inputs, const ObjectRules& rules = {},
                                TaskContext& task = TaskContext::none());

/// Objects of classes grouped for them (objectGroupingOptions, gaps of rules.maxGapVoxels) rather
/// than by the run's own grouping: the window's, whose grouping follows its panel.
ObjectExtraction findObjects(const PointCloud& cloud, const VoxelGrid& grid,
                             const std::vector<EigenFeature>& features, const VoxelClasses& classes,
                             const ObjectRules& rules = {},
                             TaskContext& task = TaskContext::none());

/// Adds the per-point fields "object" (u32, 0 none) and "object_kind" (u8, ObjectKind).
void attachObjectsToPoints(const ObjectExtraction& objects, PointCloud& cloud);

}  // namespace lidarscope::core
