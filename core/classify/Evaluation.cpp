#include "core/classify/Evaluation.h"

#include <algorithm>
#include <cmath>

#include "core/common/Error.h"

namespace lidarscope::core {

Evaluation::Evaluation(std::vector<std::string> classNames)
    : m_names(std::move(classNames)),
      m_confusion(m_names.size(), std::vector<std::size_t>(m_names.size() + 1, 0)) {}

void Evaluation::count(std::size_t truth, std::size_t predicted, std::size_t times) {
  m_confusion.at(truth).at(predicted) += times;
}

void Evaluation::add(const PointCloud& cloud, const VoxelGrid& grid, const VoxelClasses& classes,
                     const LabelMap& map, const std::string& labelField) {
  if (grid.pointVoxel().size() != cloud.size()) {
    throw ParameterError("the classes were computed for another cloud");
  }
  addMapped(cloud, &grid.pointVoxel(), classes, map, labelField);
}

void Evaluation::addPerPoint(const PointCloud& cloud, const VoxelClasses& classes,
                             const LabelMap& map, const std::string& labelField) {
  if (classes.label.size() != cloud.size()) {
    throw ParameterError("the classes were computed for another cloud");
  }
  addMapped(cloud, nullptr, classes, map, labelField);
}

void Evaluation::addMapped(const PointCloud& cloud, const std::vector<std::uint32_t>* pointToClass,
                           const VoxelClasses& classes, const LabelMap& map,
                           const std::string& labelField) {
  const PointField* labels = cloud.findField(labelField);
  if (labels == nullptr) {
    throw ParameterError("the cloud to score has no '" + labelField + "' field");
  }
  // Model class index -> evaluation index, by name; map class index -> evaluation index.
  const auto indexOf = [this](const std::string& name) -> std::size_t {
    const auto found = std::find(m_names.begin(), m_names.end(), name);
    if (found == m_names.end()) {
      throw ParameterError("class '" + name + "' is not among the scored classes");
    }
    return static_cast<std::size_t>(found - m_names.begin());
  };
  std::vector<std::size_t> fromModel;
  for (const std::string& name : classes.names) {
    fromModel.push_back(indexOf(name));
  }
  std::vector<std::size_t> fromMap;
  for (const std::string& name : map.classes()) {
    fromMap.push_back(indexOf(name));
  }
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const std::optional<int> truth = map.classOf(std::llround(labels->valueAsDouble(p)));
    if (!truth) {
      continue;
    }
    const std::uint8_t predicted = classes.label[pointToClass != nullptr ? (*pointToClass)[p] : p];
    count(fromMap[static_cast<std::size_t>(*truth)],
          predicted == kUnknownClass ? classCount() : fromModel.at(predicted));
  }
}

std::size_t Evaluation::scored() const {
  std::size_t total = 0;
  for (const auto& row : m_confusion) {
    for (std::size_t n : row) {
      total += n;
    }
  }
  return total;
}

double Evaluation::accuracy() const {
  std::size_t correct = 0;
  for (std::size_t c = 0; c < classCount(); ++c) {
    correct += m_confusion[c][c];
  }
  const std::size_t total = scored();
  return total > 0 ? static_cast<double>(correct) / static_cast<double>(total) : 0.0;
}

ClassScore Evaluation::score(std::size_t c) const {
  ClassScore s;
  std::size_t predicted = 0;
  for (std::size_t t = 0; t < classCount(); ++t) {
    predicted += m_confusion[t][c];
  }
  for (std::size_t n : m_confusion[c]) {
    s.support += n;
  }
  const auto tp = static_cast<double>(m_confusion[c][c]);
  s.precision = predicted > 0 ? tp / static_cast<double>(predicted) : 0.0;
  s.recall = s.support > 0 ? tp / static_cast<double>(s.support) : 0.0;
  s.f1 = s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
  return s;
}

double Evaluation::macroF1() const {
  double sum = 0.0;
  for (std::size_t c = 0; c < classCount(); ++c) {
    sum += score(c).f1;
  }
  return classCount() > 0 ? sum / static_cast<double>(classCount()) : 0.0;
}

}  // namespace lidarscope::core
