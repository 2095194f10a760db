#pragma once
// View-dependent level of detail over a PointHierarchy: which points to draw for a camera within
// a point budget. Every visible leaf draws a prefix of its (shuffled) points; the prefixes are
// sized for an even density on screen, at most `pointsPerPixel` points per pixel of the leaf's
// projected cell, where pointsPerPixel is the largest density the budget allows. Leaves whose
// points are sparser than that on screen (near the camera, or a region that fills the view) are
// drawn in full; far, dense leaves are thinned. Cells outside the view frustum draw nothing.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/index/PointHierarchy.h"

namespace lidarscope::core {

/// What a camera sees: local-frame positions to clip coordinates (OpenGL: a point is in view
/// when -w <= x, y, z <= w), and the viewport in pixels.
struct ViewFrustum {
  Eigen::Matrix4d worldToClip = Eigen::Matrix4d::Identity();
  int width = 1;
  int height = 1;
};

/// A perspective camera (gluLookAt and gluPerspective); the window uses VTK's own camera matrix.
ViewFrustum perspectiveView(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                            const Eigen::Vector3d& up, double fovYDegrees, int width, int height,
                            double nearPlane, double farPlane);

struct LeafDraw {
  std::uint32_t node = 0;    ///< a leaf of the hierarchy
  std::uint32_t points = 0;  ///< draws order()[begin, begin + points) of it
};

struct DetailSelection {
  std::vector<LeafDraw> leaves;
  std::size_t points = 0;         ///< drawn, at most the budget
  std::size_t visiblePoints = 0;  ///< in the leaves in view: what an unlimited budget draws
  /// The density cap on screen; infinity when every visible point fits the budget.
  double pointsPerPixel = std::numeric_limits<double>::infinity();
  bool complete() const { return points == visiblePoints; }
};

/// The points to draw for `view` within `budget` (0: no limit). Visits the nodes in view once and
/// sorts the visible leaves: cheap beside the upload of what it selects.
DetailSelection selectDetail(const PointHierarchy& hierarchy, const ViewFrustum& view,
                             std::size_t budget);

}  // namespace lidarscope::core
