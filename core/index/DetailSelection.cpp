#include "core/index/DetailSelection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace lidarscope::core {

namespace {

/// The cell's area on screen in pixels (its corners' bounding rectangle, clipped to the
/// viewport), or 0 when the cell is outside the view frustum. A cell reaching behind the camera
/// counts as the whole viewport.
double projectedArea(const HierarchyNode& node, const ViewFrustum& view) {
  std::array<Eigen::Vector4d, 8> clip;
  for (unsigned corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d offset(corner & 1U, (corner >> 1U) & 1U, (corner >> 2U) & 1U);
    const Eigen::Vector3d p = node.low.cast<double>() + static_cast<double>(node.size) * offset;
    clip[corner] = view.worldToClip * p.homogeneous();
  }
  for (int axis = 0; axis < 3; ++axis) {
    const bool belowAll = std::all_of(
        clip.begin(), clip.end(), [axis](const Eigen::Vector4d& c) { return c[axis] < -c.w(); });
    const bool aboveAll = std::all_of(clip.begin(), clip.end(),
                                      [axis](const Eigen::Vector4d& c) { return c[axis] > c.w(); });
    if (belowAll || aboveAll) {
      return 0.0;
    }
  }
  const double viewport = static_cast<double>(view.width) * static_cast<double>(view.height);
  double xLow = 1.0;
  double xHigh = -1.0;
  double yLow = 1.0;
  double yHigh = -1.0;
  for (const Eigen::Vector4d& c : clip) {
    if (c.w() <= 1e-9) {
      return viewport;
    }
    xLow = std::min(xLow, c.x() / c.w());
    xHigh = std::max(xHigh, c.x() / c.w());
    yLow = std::min(yLow, c.y() / c.w());
    yHigh = std::max(yHigh, c.y() / c.w());
  }
  const double width = (std::min(xHigh, 1.0) - std::max(xLow, -1.0)) * 0.5 * view.width;
  const double height = (std::min(yHigh, 1.0) - std::max(yLow, -1.0)) * 0.5 * view.height;
  // At least a pixel: a far cell still shows as a dot.
  return std::max(1.0, std::max(0.0, width) * std::max(0.0, height));
}

struct VisibleLeaf {
  std::uint32_t node;
  std::uint32_t points;
  double area;
};

}  // namespace

ViewFrustum perspectiveView(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                            const Eigen::Vector3d& up, double fovYDegrees, int width, int height,
                            double nearPlane, double farPlane) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d side = forward.cross(up).normalized();
  const Eigen::Vector3d cameraUp = side.cross(forward);
  Eigen::Matrix4d lookAt = Eigen::Matrix4d::Identity();
  lookAt.block<1, 3>(0, 0) = side.transpose();
  lookAt.block<1, 3>(1, 0) = cameraUp.transpose();
  lookAt.block<1, 3>(2, 0) = -forward.transpose();
  lookAt(0, 3) = -side.dot(eye);
  lookAt(1, 3) = -cameraUp.dot(eye);
  lookAt(2, 3) = forward.dot(eye);
  const double f = 1.0 / std::tan(0.5 * fovYDegrees * 3.14159265358979323846 / 180.0);
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
  projection(2, 3) = 2.0 * farPlane * nearPlane / (nearPlane - farPlane);
  projection(3, 2) = -1.0;
  ViewFrustum view;
  view.worldToClip = projection * lookAt;
  view.width = width;
  view.height = height;
  return view;
}

DetailSelection selectDetail(const PointHierarchy& hierarchy, const ViewFrustum& view,
                             std::size_t budget) {
  DetailSelection selection;
  const auto& nodes = hierarchy.nodes();
  if (nodes.empty()) {
    return selection;
  }
  std::vector<VisibleLeaf> visible;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const std::uint32_t n = stack.back();
    stack.pop_back();
    const HierarchyNode& node = nodes[n];
    const double area = projectedArea(node, view);
    if (area <= 0.0) {
      continue;
    }
    if (node.isLeaf()) {
      visible.push_back({n, node.pointCount(), area});
      selection.visiblePoints += node.pointCount();
      continue;
    }
    for (std::uint32_t c = 0; c < node.childCount; ++c) {
      stack.push_back(node.firstChild + c);
    }
  }
  selection.leaves.reserve(visible.size());
  if (budget == 0 || selection.visiblePoints <= budget) {
    for (const VisibleLeaf& leaf : visible) {
      selection.leaves.push_back({leaf.node, leaf.points});
    }
    selection.points = selection.visiblePoints;
    return selection;
  }
  // The density cap: leaves sparser on screen than the cap are drawn in full, the others at the
  // cap. Walk the leaves from sparsest to densest until the rest at the cap use up the budget.
  std::sort(visible.begin(), visible.end(), [](const VisibleLeaf& a, const VisibleLeaf& b) {
    return a.points * b.area < b.points * a.area;
  });
  double restArea = 0.0;
  for (const VisibleLeaf& leaf : visible) {
    restArea += leaf.area;
  }
  double full = 0.0;
  double cap = 0.0;
  std::size_t fullLeaves = 0;
  for (; fullLeaves < visible.size(); ++fullLeaves) {
    const VisibleLeaf& leaf = visible[fullLeaves];
    cap = (static_cast<double>(budget) - full) / restArea;
    if (cap * leaf.area < leaf.points) {
      break;
    }
    full += leaf.points;
    restArea -= leaf.area;
  }
  selection.pointsPerPixel = cap;
  for (std::size_t i = 0; i < visible.size(); ++i) {
    const VisibleLeaf& leaf = visible[i];
    const auto points =
        i < fullLeaves ? leaf.points
                       : std::min<std::uint32_t>(
                             leaf.points, static_cast<std::uint32_t>(std::floor(cap * leaf.area)));
    if (points > 0) {
      selection.leaves.push_back({leaf.node, points});
      selection.points += points;
    }
  }
  return selection;
}

}  // namespace lidarscope::core
