#include "core/objects/ModelFitting.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <utility>

#include "core/cloud/PointCloud.h"
#include "core/index/PointIndex.h"

namespace lidarscope::core {

namespace {
/// PCL reports a degenerate sample on the console; a fit that finds no model says so itself.
void quietPcl() {
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Eigen::Vector3f>& points) {
  quietPcl();
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const Eigen::Vector3f& p : points) {
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return cloud;
}

std::vector<std::uint32_t> inliersOf(const pcl::PointIndices& indices) {
  return std::vector<std::uint32_t>(indices.indices.begin(), indices.indices.end());
}

template <typename Segmentation>
void configure(Segmentation& segmentation, int model, const ModelFitOptions& options) {
  segmentation.setOptimizeCoefficients(true);
  segmentation.setModelType(model);
  segmentation.setMethodType(pcl::SAC_RANSAC);
  segmentation.setMaxIterations(options.iterations);
  segmentation.setDistanceThreshold(options.inlierDistance);
}

/// One RANSAC segmentation of `points` for `model`: its coefficients (`count` of them) and
/// inliers, or none when no model was found.
std::optional<std::pair<std::vector<float>, std::vector<std::uint32_t>>> segment(
    const std::vector<Eigen::Vector3f>& points, int model, std::size_t count,
    const ModelFitOptions& options) {
  pcl::SACSegmentation<pcl::PointXYZ> segmentation;
  configure(segmentation, model, options);
  segmentation.setInputCloud(toPcl(points));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  segmentation.segment(inliers, coefficients);
  if (inliers.indices.empty() || coefficients.values.size() != count) {
    return std::nullopt;
  }
  return std::make_pair(coefficients.values, inliersOf(inliers));
}
}  // namespace

std::optional<CylinderModel> fitCylinder(const std::vector<Eigen::Vector3f>& points,
                                         const std::vector<Eigen::Vector3f>& normals,
                                         const ModelFitOptions& options) {
  if (points.size() < 10 || normals.size() != points.size()) {
    return std::nullopt;
  }
  auto normalCloud = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  normalCloud->reserve(normals.size());
  for (const Eigen::Vector3f& n : normals) {
    normalCloud->push_back(pcl::Normal(n.x(), n.y(), n.z()));
  }
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> segmentation;
  configure(segmentation, pcl::SACMODEL_CYLINDER, options);
  segmentation.setNormalDistanceWeight(options.normalWeight);
  segmentation.setRadiusLimits(options.minRadius, options.maxRadius);
  segmentation.setInputCloud(toPcl(points));
  segmentation.setInputNormals(normalCloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  segmentation.segment(inliers, coefficients);
  if (inliers.indices.empty() || coefficients.values.size() != 7) {
    return std::nullopt;
  }
  CylinderModel out;
  const auto& c = coefficients.values;
  out.point = {c[0], c[1], c[2]};
  out.axis = Eigen::Vector3d(c[3], c[4], c[5]).normalized();
  if (out.axis.z() < 0.0) {
    out.axis = -out.axis;
  }
  out.radius = c[6];
  out.inliers = inliersOf(inliers);
  return out;
}

std::optional<LineModel> fitLine(const std::vector<Eigen::Vector3f>& points,
                                 const ModelFitOptions& options) {
  if (points.size() < 2) {
    return std::nullopt;
  }
  auto found = segment(points, pcl::SACMODEL_LINE, 6, options);
  if (!found) {
    return std::nullopt;
  }
  const std::vector<float>& c = found->first;
  LineModel out;
  out.point = {c[0], c[1], c[2]};
  out.direction = Eigen::Vector3d(c[3], c[4], c[5]).normalized();
  out.inliers = std::move(found->second);
  return out;
}

std::optional<PlaneModel> fitPlane(const std::vector<Eigen::Vector3f>& points,
                                   const ModelFitOptions& options) {
  if (points.size() < 3) {
    return std::nullopt;
  }
  auto found = segment(points, pcl::SACMODEL_PLANE, 4, options);
  if (!found) {
    return std::nullopt;
  }
  const std::vector<float>& c = found->first;
  const Eigen::Vector3d normal(c[0], c[1], c[2]);
  PlaneModel out;
  out.normal = normal.normalized();
  out.offset = c[3] / normal.norm();
  out.inliers = std::move(found->second);
  return out;
}

std::vector<Eigen::Vector3f> estimateNormals(const std::vector<Eigen::Vector3f>& points,
                                             std::size_t k) {
  PointCloud cloud;
  cloud.resize(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    cloud.x()[p] = points[p].x();
    cloud.y()[p] = points[p].y();
    cloud.z()[p] = points[p].z();
  }
  const PointIndex index(cloud);
  std::vector<Eigen::Vector3f> normals(points.size(), Eigen::Vector3f::UnitZ());
  std::vector<std::uint32_t> near;
  for (std::size_t p = 0; p < points.size(); ++p) {
    index.nearest(points[p], k, near);
    if (near.size() < 3) {
      continue;
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::uint32_t q : near) {
      mean += points[q].cast<double>();
    }
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const std::uint32_t q : near) {
      const Eigen::Vector3d d = points[q].cast<double>() - mean;
      scatter += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    normals[p] = solver.eigenvectors().col(0).cast<float>();
  }
  return normals;
}

}  // namespace lidarscope::core
