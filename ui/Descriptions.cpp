#include "ui/Descriptions.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/support/SupportSums.h"

namespace lidarscope::ui {

namespace {
// Fixed decimals (or significant digits when general), the way the panels show numbers.
std::string num(double value, int digits = 2, bool general = false) {
  std::ostringstream out;
  if (!general) {
    out << std::fixed;
  }
  out << std::setprecision(digits) << value;
  return out.str();
}
std::string triple(double a, double b, double c, int digits = 2) {
  return num(a, digits) + " " + num(b, digits) + " " + num(c, digits);
}
}  // namespace

std::string describeCloud(const LoadedCloud& loaded) {
  const core::PointCloud& cloud = *loaded.cloud;
  const core::Bounds bounds = cloud.bounds();
  const Eigen::Vector3d extent = bounds.extent();
  std::string text = loaded.path + "\n";
  text += std::to_string(cloud.size()) + " points";
  if (loaded.droppedNonFinite > 0) {
    text += " (" + std::to_string(loaded.droppedNonFinite) + " with NaN/Inf coordinates dropped)";
  }
  text += "\nfields:";
  for (const core::PointField& field : cloud.fields()) {
    text += " " + field.name();
  }
  if (cloud.fields().empty()) {
    text += " (none)";
  }
  text += "\nmin " + triple(bounds.min.x(), bounds.min.y(), bounds.min.z());
  text += "\nmax " + triple(bounds.max.x(), bounds.max.y(), bounds.max.z());
  text += "\nextent " + num(extent.x()) + " x " + num(extent.y()) + " x " + num(extent.z()) + " m";
  const double area = extent.x() * extent.y();
  if (area > 0) {
    text +=
        "\ndensity " + num(static_cast<double>(cloud.size()) / area, 1) + " points/m\u00b2 (xy)";
  }
  return text;
}

std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> supportCube(const Analysis& analysis,
                                                                       std::size_t point) {
  if (!analysis.run || point >= analysis.run->grid().pointVoxel().size()) {
    return std::nullopt;
  }
  const core::VoxelGrid& grid = analysis.run->grid();
  const core::VoxelKey key = grid.key(grid.pointVoxel()[point]);
  const double v = grid.voxelSize();
  const double reach = (core::supportHalfWidth(analysis.settings.supportRadius, v) + 0.5) * v;
  const Eigen::Vector3d centre = grid.centre(key);
  return std::make_pair(Eigen::Vector3d(centre.array() - reach),
                        Eigen::Vector3d(centre.array() + reach));
}

std::string describePoint(const LoadedCloud& loaded, const Analysis* analysis, std::size_t point,
                          std::optional<std::size_t> previous) {
  const core::PointCloud& cloud = *loaded.cloud;
  if (point >= cloud.size()) {
    return "no point";
  }
  const Eigen::Vector3d world = cloud.worldPoint(point);
  std::string text =
      "point " + std::to_string(point) + "\n" + triple(world.x(), world.y(), world.z(), 3);
  if (previous && *previous < cloud.size() && *previous != point) {
    text += "\n" + num((world - cloud.worldPoint(*previous)).norm(), 3) + " m from point " +
            std::to_string(*previous);
  }
  // The file's own fields, a label by its name in the dataset's table.
  for (const core::PointField& field : cloud.fields()) {
    const double value = field.valueAsDouble(point);
    std::string shown =
        core::isFloatingPoint(field.type()) ? num(value, 3) : std::to_string(std::llround(value));
    if (field.name() == "label" && loaded.labelNames) {
      if (const auto index = loaded.labelNames->classOf(std::llround(value))) {
        shown = loaded.labelNames->classes()[static_cast<std::size_t>(*index)] + " (" + shown + ")";
      }
    }
    text += "\n" + field.name() + " " + shown;
  }
  if (analysis == nullptr || !analysis->run) {
    return text + "\n(compute features to inspect its support)";
  }
  const core::VoxelGrid& grid = analysis->run->grid();
  const std::uint32_t voxel = grid.pointVoxel()[point];
  const core::VoxelKey key = grid.key(voxel);
  const core::EigenFeature& f = analysis->run->features()[voxel];
  const int k = 2 * core::supportHalfWidth(analysis->settings.supportRadius, grid.voxelSize()) + 1;
  text += "\nvoxel (" + std::to_string(key.i) + ", " + std::to_string(key.j) + ", " +
          std::to_string(key.k) + "), " + std::to_string(grid.pointsIn(voxel)) + " points";
  text += "\nsupport " + std::to_string(k) + "\u00b3 voxels, " + std::to_string(f.supportPoints) +
          " points";
  if (!f.valid) {
    return text + "\nclass unknown (support below " +
           std::to_string(analysis->settings.minSupportPoints) + " points)";
  }
  text += "\n\u03bb " + num(f.lambda[0], 3, true) + "  " + num(f.lambda[1], 3, true) + "  " +
          num(f.lambda[2], 3, true) + " m\u00b2";
  text += "\nlinearity " + num(core::featureValue(f, core::Feature::Linearity)) + "  planarity " +
          num(core::featureValue(f, core::Feature::Planarity)) + "  scattering " +
          num(core::featureValue(f, core::Feature::Scattering));
  text += "\nnormal " + triple(f.e2.x(), f.e2.y(), f.e2.z());
  text += "\nverticality " + num(core::featureValue(f, core::Feature::Verticality));
  const std::uint8_t label =
      analysis->classes().label.empty() ? core::kUnknownClass : analysis->classes().label[voxel];
  text += "\nclass " + analysis->classes().nameOf(label) + " (confidence " +
          num(analysis->classes().confidence[voxel]) + ")";
  const std::uint32_t component =
      analysis->grouping().voxelComponent.empty() ? 0 : analysis->grouping().voxelComponent[voxel];
  if (component != 0) {
    text += "\ncomponent " + std::to_string(component) + " (" +
            std::to_string(analysis->grouping().components[component - 1].voxels) + " voxels)";
  }
  return text;
}

}  // namespace lidarscope::ui
