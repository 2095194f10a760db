#pragma once
// A random forest classifier over feature rows: OpenCV's cv::ml::RTrees (Breiman's forest: bagged
// CART trees, a random subset of the features tried at each split), trained on a class-balanced
// subsample so that a class of 1 % of the points (wires, poles) is not outvoted by the ground.
// OpenCV stays inside the .cpp: no OpenCV type in this header.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lidarscope::core {

struct ForestOptions {
  int trees = 100;
  int maxDepth = 25;
  int minSamplesLeaf = 3;
  /// Samples kept per class (strided over acquisition order): the forest sees each class about
  /// equally often, as a balanced class weighting does.
  std::size_t maxSamplesPerClass = 20000;
  int seed = 1;
};

class RandomForest {
 public:
  RandomForest();
  ~RandomForest();
  RandomForest(RandomForest&&) noexcept;
  RandomForest& operator=(RandomForest&&) noexcept;

  /// Trains on `rows` (row-major, `dimension` values each) with labels 0 .. classes-1, each
  /// class subsampled to options.maxSamplesPerClass. Throws ParameterError for no rows, a
  /// label out of range, or a class without samples.
  void train(const std::vector<float>& rows, int dimension, const std::vector<int>& labels,
             int classes, const ForestOptions& options);
  bool trained() const;
  int dimension() const { return m_dimension; }
  /// The class of each of `count` rows, and the share of the trees that voted for it.
  void predict(const float* rows, std::size_t count, std::uint8_t* labels, float* confidence) const;

 private:
  struct Trees;
  std::unique_ptr<Trees> m_trees;
  int m_dimension = 0;
  int m_classes = 0;
};

}  // namespace lidarscope::core
