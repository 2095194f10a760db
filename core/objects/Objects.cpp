#include "core/objects/Objects.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "core/common/Error.h"
#include "core/grid/ConnectedVoxels.h"
#include "core/objects/GroundRaster.h"
#include "core/objects/ModelFitting.h"
#include "core/objects/WireCurve.h"

namespace lidarscope::core {

namespace {
constexpr std::string_view kKindNames[] = {"none", "pole", "trunk", "branch", "wire", "facade"};
constexpr double kDegrees = 180.0 / M_PI;

int classIndex(const VoxelClasses& classes, std::string_view name) {
  const auto at = std::find(classes.names.begin(), classes.names.end(), name);
  return at == classes.names.end() ? -1 : static_cast<int>(at - classes.names.begin());
}

/// Voxels of class `label` with keys in [low, high].
std::size_t countInBox(const VoxelGrid& grid, const VoxelClasses& classes, int label,
                       const VoxelKey& low, const VoxelKey& high) {
  std::size_t count = 0;
  for (std::int32_t k = low.k; k <= high.k; ++k) {
    for (std::int32_t j = low.j; j <= high.j; ++j) {
      for (std::int32_t i = low.i; i <= high.i; ++i) {
        const std::optional<std::uint32_t> v = grid.find({i, j, k});
        count += v && classes.label[*v] == label ? 1 : 0;
      }
    }
  }
  return count;
}

VoxelKey keyOf(const Eigen::Vector3d& local, double voxel) {
  return {static_cast<std::int32_t>(std::floor(local.x() / voxel)),
          static_cast<std::int32_t>(std::floor(local.y() / voxel)),
          static_cast<std::int32_t>(std::floor(local.z() / voxel))};
}

/// The principal axis of the voxels of v's component within `window` voxels of it: the line the
/// component runs along there, from its own voxels only (a sparse pole's voxel supports see
/// scan lines across it, and its neighbours' points). None below three voxels.
std::optional<Eigen::Vector3d> localAxis(const VoxelGrid& grid,
                                         const std::vector<std::uint32_t>& component, std::size_t v,
                                         int window) {
  const VoxelKey& centre = grid.key(v);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d squares = Eigen::Matrix3d::Zero();
  double count = 0.0;
  for (int dk = -window; dk <= window; ++dk) {
    for (int dj = -window; dj <= window; ++dj) {
      for (int di = -window; di <= window; ++di) {
        const std::optional<std::uint32_t> w =
            grid.find({centre.i + di, centre.j + dj, centre.k + dk});
        if (w && component[*w] == component[v]) {
          const Eigen::Vector3d d(di, dj, dk);
          sum += d;
          squares += d * d.transpose();
          count += 1.0;
        }
      }
    }
  }
  if (count < 3.0) {
    return std::nullopt;
  }
  const Eigen::Matrix3d scatter = squares / count - (sum / count) * (sum / count).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  return solver.eigenvectors().col(2);
}

/// The points' mean and principal axis (pointing up; vertical for fewer than two points).
std::pair<Eigen::Vector3d, Eigen::Vector3d> principalAxisOf(
    const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : points) {
    mean += p.cast<double>();
  }
  mean /= static_cast<double>(std::max<std::size_t>(points.size(), 1));
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    scatter += d * d.transpose();
  }
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  if (points.size() >= 2) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    axis = solver.eigenvectors().col(2);
    if (axis.z() < 0.0) {
      axis = -axis;
    }
  }
  return {mean, axis};
}

/// The cylinder of a linear component's points and what it says of the object.
void measureCylinder(const std::vector<Eigen::Vector3f>& points, const ObjectRules& rules,
                     MeasuredObject& object) {
  ModelFitOptions options;
  options.inlierDistance = rules.fitDistance;
  options.maxRadius = rules.maxPoleDiameter;
  const std::optional<CylinderModel> cylinder =
      fitCylinder(points, estimateNormals(points), options);
  // Without a cylinder (a few points a scan line), the points' own principal axis: the lean is
  // measured either way.
  const auto [mean, principal] = principalAxisOf(points);
  const Eigen::Vector3d axis = cylinder ? cylinder->axis : principal;
  const Eigen::Vector3d through = cylinder ? cylinder->point : mean;
  const auto atHeight = [&](double z) {
    return std::fabs(axis.z()) > 1e-6
               ? Eigen::Vector3d(through + (z - through.z()) / axis.z() * axis)
               : through;
  };
  object.diameter = cylinder ? 2.0 * cylinder->radius : std::nan("");
  object.leanDegrees = std::acos(std::clamp(std::fabs(axis.z()), 0.0, 1.0)) * kDegrees;
  object.base = atHeight(object.groundZ);
  object.axisTop = atHeight(object.max.z());
  object.height = object.max.z() - object.groundZ;
  if (cylinder) {
    double squares = 0.0;
    for (const Eigen::Vector3f& p : points) {
      const Eigen::Vector3d d = p.cast<double>() - through;
      const double off = (d - d.dot(axis) * axis).norm() - cylinder->radius;
      squares += off * off;
    }
    object.fitResidual = std::sqrt(squares / static_cast<double>(points.size()));
  }
}
/// A class's index by name, -1 when the classifier has none.
struct ClassIndices {
  int linear = -1;
  int scatter = -1;
  int surface = -1;
};

enum Orientation : std::uint8_t { Vertical, Horizontal, Oblique, Wall, Flat };

/// A run of one component's voxels of one orientation: one object candidate.
struct Segment {
  std::uint32_t component = 0;
  std::uint8_t orientation = Oblique;
  std::uint32_t lowest = 0;  ///< its lowest voxel: the ground below it
  std::vector<std::uint32_t> voxels;
  std::vector<std::uint32_t> points;
};

/// Cuts every component where its voxels' own axes turn (a pole's vertical voxels from the
/// wire's horizontal ones, a facade's from the street's, that grouping joined through the
/// voxels between them): one segment per connected run of voxels of one orientation.
std::vector<Segment> cutIntoSegments(const ObjectInputs& inputs, const ObjectRules& rules,
                                     const ClassIndices& classes, TaskContext& task) {
  const VoxelGrid& grid = *inputs.grid;
  const VoxelGrouping& grouping = *inputs.grouping;
  const double verticalCos = std::cos(rules.verticalWithinDegrees / kDegrees);
  const double horizontalSin = std::sin(rules.horizontalWithinDegrees / kDegrees);
  const double wallSin = std::sin(rules.maxFacadeTiltDegrees / kDegrees);
  const std::size_t voxelCount = grid.voxelCount();
  std::vector<std::uint8_t> orientation(voxelCount, Oblique);
  for (std::size_t v = 0; v < voxelCount; ++v) {
    if (grouping.voxelComponent[v] == 0) {
      continue;
    }
    if (inputs.classes->label[v] != classes.linear) {
      const EigenFeature& f = (*inputs.features)[v];
      orientation[v] = f.valid && std::fabs(f.e2.normalized().z()) <= wallSin ? Wall : Flat;
      continue;
    }
    const std::optional<Eigen::Vector3d> axis =
        localAxis(grid, grouping.voxelComponent, v, rules.axisWindowVoxels);
    const double rise = axis ? std::fabs(axis->z()) : 0.5;
    orientation[v] = rise >= verticalCos ? Vertical : rise <= horizontalSin ? Horizontal : Oblique;
  }
  DisjointSets sets(voxelCount);
  joinNeighbourVoxels(
      grid, rules.maxGapVoxels, [&](std::size_t v) { return grouping.voxelComponent[v] != 0; },
      [&](std::size_t v, std::size_t w) {
        return grouping.voxelComponent[v] == grouping.voxelComponent[w] &&
               orientation[v] == orientation[w];
      },
      sets, task, "object segments");
  std::vector<Segment> segments;
  std::vector<std::uint32_t> segmentOf(voxelCount, 0);  // 0 none, else index + 1
  for (std::size_t v = 0; v < voxelCount; ++v) {
    if (grouping.voxelComponent[v] == 0) {
      continue;
    }
    const std::uint32_t root = sets.find(static_cast<std::uint32_t>(v));
    if (segmentOf[root] == 0) {
      segments.push_back({grouping.voxelComponent[v], orientation[v], root, {}, {}});
      segmentOf[root] = static_cast<std::uint32_t>(segments.size());
    }
    segmentOf[v] = segmentOf[root];
    Segment& segment = segments[segmentOf[v] - 1];
    segment.voxels.push_back(static_cast<std::uint32_t>(v));
    if (grid.key(v).k < grid.key(segment.lowest).k) {
      segment.lowest = static_cast<std::uint32_t>(v);
    }
  }
  const auto& pointVoxel = grid.pointVoxel();
  for (std::size_t p = 0; p < inputs.cloud->size(); ++p) {
    const std::uint32_t segment = segmentOf[pointVoxel[p]];
    if (segment != 0) {
      segments[segment - 1].points.push_back(static_cast<std::uint32_t>(p));
    }
  }
  return segments;
}

/// Joins the vertical segments that stand on one axis (their centres within `radius` on x, y,
/// their heights at most `gap` apart): a pole scanned in pieces, its foot hidden by a parked car
/// or its middle by a sign, is one pole.
void joinPillarPieces(const PointCloud& cloud, const VoxelGrid& grid, const ObjectRules& rules,
                      std::vector<Segment>& segments) {
  struct Piece {
    std::size_t segment;
    Eigen::Vector2d centre;
    double low;
    double high;
  };
  std::vector<Piece> pieces;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (segments[s].orientation != Vertical || segments[s].points.empty()) {
      continue;
    }
    Piece piece{s, Eigen::Vector2d::Zero(), std::numeric_limits<double>::infinity(),
                -std::numeric_limits<double>::infinity()};
    for (const std::uint32_t p : segments[s].points) {
      const Eigen::Vector3f at = cloud.localPoint(p);
      piece.centre += at.head<2>().cast<double>();
      piece.low = std::min(piece.low, static_cast<double>(at.z()));
      piece.high = std::max(piece.high, static_cast<double>(at.z()));
    }
    piece.centre /= static_cast<double>(segments[s].points.size());
    pieces.push_back(piece);
  }
  DisjointSets sets(pieces.size());
  for (std::size_t a = 0; a < pieces.size(); ++a) {
    for (std::size_t b = a + 1; b < pieces.size(); ++b) {
      const double gap =
          std::max(pieces[a].low, pieces[b].low) - std::min(pieces[a].high, pieces[b].high);
      if ((pieces[a].centre - pieces[b].centre).norm() <= rules.pillarJoinRadius &&
          gap <= rules.pillarJoinGap) {
        sets.join(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
      }
    }
  }
  for (std::size_t a = 0; a < pieces.size(); ++a) {
    const std::uint32_t root = sets.find(static_cast<std::uint32_t>(a));
    if (root == a) {
      continue;
    }
    Segment& into = segments[pieces[root].segment];
    Segment& from = segments[pieces[a].segment];
    into.voxels.insert(into.voxels.end(), from.voxels.begin(), from.voxels.end());
    into.points.insert(into.points.end(), from.points.begin(), from.points.end());
    if (grid.key(from.lowest).k < grid.key(into.lowest).k) {
      into.lowest = from.lowest;
    }
    from.voxels.clear();
    from.points.clear();
  }
}

/// Voxels of class `label` among the 26 neighbours of the segment's voxels, per segment voxel.
double touchingPerVoxel(const ObjectInputs& inputs, int label, const Segment& segment) {
  if (label < 0 || segment.voxels.empty()) {
    return 0.0;
  }
  std::size_t touching = 0;
  for (const std::uint32_t v : segment.voxels) {
    const VoxelKey& key = inputs.grid->key(v);
    touching += countInBox(*inputs.grid, *inputs.classes, label, {key.i - 1, key.j - 1, key.k - 1},
                           {key.i + 1, key.j + 1, key.k + 1});
  }
  return static_cast<double>(touching) / static_cast<double>(segment.voxels.size());
}

/// A vertical segment: a pole or trunk when it stands on the ground, a trunk when a canopy
/// surrounds its top, else a branch.
void classifyPillar(const ObjectInputs& inputs, const ObjectRules& rules,
                    const ClassIndices& classes, const std::vector<Eigen::Vector3f>& points,
                    MeasuredObject& object) {
  measureCylinder(points, rules, object);
  // A long, straight pillar stands on the ground even when its foot is hidden (behind a parked
  // car, a hedge, a sign's board): a branch is neither that long nor that straight.
  const double footGap = object.min.z() - object.groundZ;
  const bool longAndStraight = object.max.z() - object.min.z() >= rules.hiddenFootMinLength &&
                               object.leanDegrees <= rules.hiddenFootMaxLeanDegrees;
  const bool reachesGround = footGap <= rules.reachesGroundWithin ||
                             (longAndStraight && footGap <= rules.hiddenFootWithin);
  const bool pillar = reachesGround && object.height >= rules.minPoleHeight &&
                      !(object.diameter > rules.maxPoleDiameter);
  object.kind = ObjectKind::Branch;
  if (!pillar) {
    return;
  }
  // A canopy around the top: the scatter voxels of a tree's crown.
  const double voxel = inputs.grid->voxelSize();
  const Eigen::Vector3d top = object.axisTop;
  const Eigen::Vector3d reach(rules.canopyRadius, rules.canopyRadius, 0.0);
  const VoxelKey low = keyOf(top - reach - Eigen::Vector3d(0, 0, 1.0), voxel);
  const VoxelKey high = keyOf(top + reach + Eigen::Vector3d(0, 0, 4.0), voxel);
  const std::size_t canopy =
      classes.scatter < 0 ? 0
                          : countInBox(*inputs.grid, *inputs.classes, classes.scatter, low, high);
  object.kind = canopy >= rules.canopyVoxels ? ObjectKind::Trunk : ObjectKind::Pole;
}

/// The ground below `at`; `at` itself where no supported voxel is near.
double groundAt(const GroundRaster& ground, const Eigen::Vector3d& at) {
  const float z = ground.ground(ground.cellOf(at.x(), at.y()));
  return std::isnan(z) ? at.z() : static_cast<double>(z);
}

/// A horizontal segment: a wire when high, long, on a hanging curve and isolated, else a branch.
void classifySpan(const ObjectInputs& inputs, const ObjectRules& rules, const ClassIndices& classes,
                  const Segment& segment, const std::vector<Eigen::Vector3f>& points,
                  const GroundRaster& ground, MeasuredObject& object) {
  object.kind = ObjectKind::Branch;
  object.base = {0.5 * (object.min.x() + object.max.x()), 0.5 * (object.min.y() + object.max.y()),
                 object.groundZ};
  object.height = object.max.z() - object.groundZ;
  object.diameter = std::nan("");
  object.leanDegrees = std::nan("");  // no axis: a span's shape is its curve
  object.axisTop = object.base;
  // The wire's vertical plane: PCL's line through its points' footprint (x, y; a hanging
  // cable's is straight whatever its sag), robust to a branch's or a bundle's stray points; the
  // curve is fitted to the line's inliers when they are most of the points.
  std::vector<Eigen::Vector3f> footprint(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    footprint[p] = {points[p].x(), points[p].y(), 0.0F};
  }
  ModelFitOptions lineOptions;
  lineOptions.inlierDistance = rules.wirePlaneDistance;
  const std::optional<LineModel> line = fitLine(footprint, lineOptions);
  std::vector<Eigen::Vector3f> inPlane;
  if (line && 2 * line->inliers.size() >= points.size()) {
    inPlane.reserve(line->inliers.size());
    for (const std::uint32_t p : line->inliers) {
      inPlane.push_back(points[p]);
    }
  }
  const std::optional<WireCurve> curve = fitWireCurve(inPlane.empty() ? points : inPlane);
  if (!curve) {
    return;
  }
  object.span = curve->span();
  object.sag = curve->sag();
  object.fitResidual = curve->rmsResidual;
  object.groundZ = groundAt(ground, curve->lowestPoint());
  object.clearance = curve->lowestPoint().z() - object.groundZ;
  for (int s = 0; s <= 16; ++s) {
    object.curve.push_back(curve->pointAt(curve->sMin + curve->span() * s / 16.0));
  }
  // Isolation: a branch among leaves touches scatter voxels all along.
  const double ratio = touchingPerVoxel(inputs, classes.scatter, segment);
  if (object.clearance >= rules.minWireHeight && object.span >= rules.minWireSpan &&
      object.fitResidual <= rules.maxWireResidual && ratio <= rules.maxWireNeighbourRatio) {
    object.kind = ObjectKind::Wire;
  }
}

/// A wall segment: a facade when its fitted plane is vertical, smooth, tall and wide.
bool classifyWall(const ObjectRules& rules, const std::vector<Eigen::Vector3f>& points,
                  MeasuredObject& object) {
  ModelFitOptions options;
  options.inlierDistance = rules.fitDistance;
  const std::optional<PlaneModel> plane = fitPlane(points, options);
  if (!plane || std::fabs(plane->normal.z()) > std::sin(rules.maxFacadeTiltDegrees / kDegrees)) {
    return false;
  }
  const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(plane->normal).normalized();
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  double squares = 0.0;
  for (const Eigen::Vector3f& p : points) {
    const double s = p.cast<double>().dot(along);
    low = std::min(low, s);
    high = std::max(high, s);
    const double off = plane->normal.dot(p.cast<double>()) + plane->offset;
    squares += off * off;
  }
  object.normal = plane->normal;
  object.width = high - low;
  object.height = object.max.z() - object.min.z();
  object.fitResidual = std::sqrt(squares / static_cast<double>(points.size()));
  object.kind = ObjectKind::Facade;
  return object.height >= rules.minFacadeHeight && object.width >= rules.minFacadeWidth &&
         object.fitResidual <= rules.maxFacadeResidual;
}
}  // namespace

void ObjectRules::validate() const {
  if (minPoints < 3) {
    throw ParameterError("objects: fewest points " + std::to_string(minPoints) +
                         ": at least 3 (a model needs them)");
  }
  if (!(minWireHeight >= 0.0) || !std::isfinite(minWireHeight)) {
    throw ParameterError("objects: wire height " + std::to_string(minWireHeight) +
                         " m: a height above the ground, 0 or more");
  }
  if (!(groundCell > 0.0) || !std::isfinite(groundCell)) {
    throw ParameterError("objects: ground cell " + std::to_string(groundCell) +
                         " m: must be positive");
  }
}

GroupingOptions objectGroupingOptions() {
  GroupingOptions options;
  options.maxGapVoxels = 4;
  options.linearDirections = false;  // the segments' own axes part the linear components
  return options;
}

std::string_view objectKindName(ObjectKind kind) {
  const auto index = static_cast<std::size_t>(kind);
  return index < std::size(kKindNames) ? kKindNames[index] : std::string_view("unknown");
}

ObjectExtraction extractObjects(const ObjectInputs& inputs, const ObjectRules& rules,
                                TaskContext& task) {
  rules.validate();
  const PointCloud& cloud = *inputs.cloud;
  const VoxelGrid& grid = *inputs.grid;
  const ClassIndices classes{classIndex(*inputs.classes, "linear"),
                             classIndex(*inputs.classes, "scatter"),
                             classIndex(*inputs.classes, "surface")};
  if (classes.linear < 0) {
    throw ParameterError("objects need a classifier with a 'linear' class");
  }
  if (inputs.grouping->voxelComponent.size() != grid.voxelCount() ||
      inputs.features->size() != grid.voxelCount()) {
    throw ParameterError("objects: the features or grouping are of another grid");
  }
  std::vector<Segment> segments = cutIntoSegments(inputs, rules, classes, task);
  joinPillarPieces(cloud, grid, rules, segments);
  const GroundRaster ground(grid, rules.groundCell);
  ObjectExtraction out;
  out.pointObject.assign(cloud.size(), 0);
  for (std::size_t c = 0; c < segments.size(); ++c) {
    if ((c & 63) == 0) {
      task.checkCancelled();
      task.reportProgress(static_cast<double>(c) / static_cast<double>(segments.size()), "objects");
    }
    const Segment& segment = segments[c];
    if (segment.points.size() < rules.minPoints || segment.orientation == Flat) {
      continue;
    }
    // Linear voxels along a surface's edge (a facade's roofline or corner, a ground patch's
    // border) are the surface's: they touch its voxels all along, a pole only at its foot.
    if (segment.orientation != Wall &&
        touchingPerVoxel(inputs, classes.surface, segment) > rules.maxSurfaceNeighbourRatio) {
      continue;
    }
    std::vector<Eigen::Vector3f> points;
    points.reserve(segment.points.size());
    MeasuredObject object;
    object.component = segment.component;
    object.points = segment.points.size();
    object.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    object.max = -object.min;
    for (const std::uint32_t p : segment.points) {
      const Eigen::Vector3f local = cloud.localPoint(p);
      points.push_back(local);
      object.min = object.min.cwiseMin(local.cast<double>());
      object.max = object.max.cwiseMax(local.cast<double>());
    }
    const Eigen::Vector3d foot = grid.centre(grid.key(segment.lowest));
    object.groundZ = groundAt(ground, foot);
    const bool groundKnown = !std::isnan(ground.ground(ground.cellOf(foot.x(), foot.y())));
    if (segment.orientation != Wall && groundKnown &&
        object.max.z() - object.groundZ < rules.minLinearHeight) {
      continue;  // a curb's edge, a scan ring on the road, a ground patch's border
    }
    if (segment.orientation == Vertical) {
      classifyPillar(inputs, rules, classes, points, object);
    } else if (segment.orientation == Horizontal) {
      classifySpan(inputs, rules, classes, segment, points, ground, object);
    } else if (segment.orientation == Oblique) {
      measureCylinder(points, rules, object);
      object.kind = ObjectKind::Branch;
    } else if (!classifyWall(rules, points, object)) {
      continue;  // the ground, a roof, a car's side, foliage: not an object here
    }
    object.id = static_cast<std::uint32_t>(out.objects.size() + 1);
    for (const std::uint32_t p : segment.points) {
      out.pointObject[p] = object.id;
    }
    out.objects.push_back(std::move(object));
  }
  return out;
}

bool measuredByCylinder(ObjectKind kind) {
  return kind == ObjectKind::Pole || kind == ObjectKind::Trunk || kind == ObjectKind::Branch;
}

ObjectMeasurements measurementsOf(const MeasuredObject& object) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  const bool cylinder = measuredByCylinder(object.kind);
  const bool wire = object.kind == ObjectKind::Wire;
  const bool facade = object.kind == ObjectKind::Facade;
  return {cylinder || facade ? object.height : none,
          cylinder ? object.diameter : none,
          cylinder ? object.leanDegrees : none,
          wire ? object.span : none,
          wire ? object.sag : none,
          wire ? object.clearance : none,
          facade ? object.width : none};
}

Eigen::Vector3d objectAnchor(const MeasuredObject& object) {
  return measuredByCylinder(object.kind) ? object.base
                                         : Eigen::Vector3d(0.5 * (object.min + object.max));
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> facadeFootprint(const MeasuredObject& facade) {
  const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(facade.normal).normalized();
  const Eigen::Vector3d centre = 0.5 * (facade.min + facade.max);
  return {centre - 0.5 * facade.width * along, centre + 0.5 * facade.width * along};
}

ObjectExtraction findObjects(const PointCloud& cloud, const VoxelGrid& grid,
                             const std::vector<EigenFeature>& features, const VoxelClasses& classes,
                             const ObjectRules& rules, TaskContext& task) {
  GroupingOptions options = objectGroupingOptions();
  options.maxGapVoxels = rules.maxGapVoxels;
  VoxelGrouping grouping;
  groupVoxels(grid, features, classes, options, grouping, task);
  return extractObjects({&cloud, &grid, &features, &classes, &grouping}, rules, task);
}

void attachObjectsToPoints(const ObjectExtraction& objects, PointCloud& cloud) {
  auto* id = cloud.fieldOrAdd("object", ScalarType::UInt32).data<std::uint32_t>();
  auto* kind = cloud.fieldOrAdd("object_kind", ScalarType::UInt8).data<std::uint8_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const std::uint32_t object = objects.pointObject[p];
    id[p] = object;
    kind[p] = object == 0 ? 0 : static_cast<std::uint8_t>(objects.objects[object - 1].kind);
  }
}

}  // namespace lidarscope::core
