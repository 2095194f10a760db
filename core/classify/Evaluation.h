#pragma once
// Scores of predicted classes against labels: confusion matrix (truth x prediction, with a last
// "unknown" column for voxels without features), accuracy, per-class precision / recall / F1,
// macro-F1. Points whose label maps to "ignore" (or to no class) are left out.

#include <string>
#include <vector>

#include "core/classify/LabelMap.h"
#include "core/classify/VoxelClasses.h"

namespace lidarscope::core {

struct ClassScore {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  std::size_t support = 0;  ///< labelled points of this class
};

class Evaluation {
 public:
  explicit Evaluation(std::vector<std::string> classNames);
  /// Adds the points of `cloud`: truth from its label field through `map`, prediction from
  /// `classes` (whose names must be the evaluation's classes, in any order). Throws ParameterError
  /// otherwise.
  void add(const PointCloud& cloud, const VoxelGrid& grid, const VoxelClasses& classes,
           const LabelMap& map, const std::string& labelField = "label");
  /// The same with per-point classes (classes.label[p] for point p).
  void addPerPoint(const PointCloud& cloud, const VoxelClasses& classes, const LabelMap& map,
                   const std::string& labelField = "label");
  /// truth, predicted: class indices; predicted == classCount() for unknown.
  void count(std::size_t truth, std::size_t predicted, std::size_t times = 1);

  std::size_t classCount() const { return m_names.size(); }
  const std::vector<std::string>& names() const { return m_names; }
  const std::vector<std::vector<std::size_t>>& confusion() const { return m_confusion; }
  std::size_t scored() const;
  double accuracy() const;
  ClassScore score(std::size_t c) const;
  double macroF1() const;

 private:
  void addMapped(const PointCloud& cloud, const std::vector<std::uint32_t>* pointToClass,
                 const VoxelClasses& classes, const LabelMap& map, const std::string& labelField);

  std::vector<std::string> m_names;
  std::vector<std::vector<std::size_t>> m_confusion;
};

}  // namespace lidarscope::core
