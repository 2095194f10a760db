#pragma once
// Geometric models fitted to one object's points by sample consensus: a cylinder (poles,
// trunks), a line (a wire's direction), a plane (facades). PCL's sample_consensus and
// segmentation modules do the fitting (RANSAC with a fixed seed: the same points give the same
// model); PCL's types stay inside ModelFitting.cpp.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace lidarscope::core {

struct CylinderModel {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< a point on the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit direction, z >= 0
  double radius = 0.0;
  std::vector<std::uint32_t> inliers;  ///< indices into the fitted points
};

struct LineModel {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit
  std::vector<std::uint32_t> inliers;
};

struct PlaneModel {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit
  double offset = 0.0;                                ///< normal . x + offset = 0
  std::vector<std::uint32_t> inliers;
};

struct ModelFitOptions {
  double inlierDistance = 0.05;  ///< metres from the model
  int iterations = 1000;
  double minRadius = 0.02;  ///< cylinders only
  double maxRadius = 1.5;
  double normalWeight = 0.1;  ///< cylinders: weight of the normals' angular distance
};

/// The cylinder with most inliers among `points` with their unit `normals` (the same length);
/// none for fewer than 10 points or no cylinder within the radius bounds.
std::optional<CylinderModel> fitCylinder(const std::vector<Eigen::Vector3f>& points,
                                         const std::vector<Eigen::Vector3f>& normals,
                                         const ModelFitOptions& options = {});
/// The line with most inliers; none for fewer than 2 points.
std::optional<LineModel> fitLine(const std::vector<Eigen::Vector3f>& points,
                                 const ModelFitOptions& options = {});
/// The plane with most inliers; none for fewer than 3 points.
std::optional<PlaneModel> fitPlane(const std::vector<Eigen::Vector3f>& points,
                                   const ModelFitOptions& options = {});

/// Unit normals of `points` from the principal axes of each point's `k` nearest neighbours
/// among them (the smallest axis), for fitCylinder.
std::vector<Eigen::Vector3f> estimateNormals(const std::vector<Eigen::Vector3f>& points,
                                             std::size_t k = 12);

}  // namespace lidarscope::core
