#pragma once
// A random forest classifier over feature rows. OpenCV's cv::ml::RTrees grows it (Breiman's
// forest: bagged CART trees, a random subset of the features tried at each split), on a
// class-balanced subsample so that a class of 1 % of the points (wires, poles) is not outvoted by
// the ground. The grown trees are then copied into flat arrays that this class walks itself:
// OpenCV's own serialisation is YAML/JSON text of hundreds of bytes per node and its prediction
// walks one row at a time, while a flat node is 12 bytes and rows split across threads.
// OpenCV stays inside the .cpp: no OpenCV type in this header.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lidarscope::core {

/// The defaults: as accurate on Oakland as 100 trees of depth 25 (leave-one-block-out, macro-F1
/// 0.841 against 0.844) and a third of the walk (docs/benchmarks.md).
struct ForestOptions {
  int trees = 60;
  int maxDepth = 14;
  int minSamplesLeaf = 3;  ///< fewest samples a node splits (OpenCV's min sample count)
  /// Samples kept per class (strided over acquisition order): the forest sees each class about
  /// equally often, as a balanced class weighting does.
  std::size_t maxSamplesPerClass = 40000;
  int seed = 1;
  int threads = 0;  ///< training workers (0: all cores); the forest is the same with any count
};

/// One node of a flattened tree. A split sends a row to the next node (its left child) when
/// row[feature] <= threshold, else to node `right`; a leaf (feature == kLeaf) votes for `label`.
struct ForestNode {
  static constexpr std::int16_t kLeaf = -1;
  float threshold = 0.0F;
  std::uint32_t right = 0;
  std::int16_t feature = kLeaf;
  std::uint16_t label = 0;
};

/// How many trees a row's prediction walks.
enum class ForestVoting {
  /// Every tree: the confidence is the share of all the trees that voted for the class.
  Complete,
  /// Until no remaining tree can change the class (the lead over the runner-up exceeds the trees
  /// left): the same class as Complete, the confidence the share of the trees walked.
  UntilDecided,
};

class RandomForest {
 public:
  RandomForest();
  ~RandomForest();
  RandomForest(RandomForest&&) noexcept;
  RandomForest& operator=(RandomForest&&) noexcept;
  /// A copy walks the same trees; OpenCV's own stay with the original (predictByOpenCv).
  RandomForest(const RandomForest& other);
  RandomForest& operator=(const RandomForest& other);

  /// Trains on `rows` (row-major, `dimension` values each) with labels 0 .. classes-1, each
  /// class subsampled to options.maxSamplesPerClass. Throws ParameterError for no rows, a
  /// label out of range, or a class without samples.
  void train(const std::vector<float>& rows, int dimension, const std::vector<int>& labels,
             int classes, const ForestOptions& options);
  /// A forest from flattened trees (a saved model): tree t is nodes[roots[t] .. roots[t + 1]),
  /// the last ending at nodes.size(), each node's children inside its own tree and after it.
  /// Throws ParameterError naming what is inconsistent.
  static RandomForest fromNodes(std::vector<ForestNode> nodes, std::vector<std::uint32_t> roots,
                                int dimension, int classes);

  bool trained() const { return !m_roots.empty(); }
  int dimension() const { return m_dimension; }
  int classes() const { return m_classes; }
  const std::vector<ForestNode>& nodes() const { return m_nodes; }
  const std::vector<std::uint32_t>& roots() const { return m_roots; }

  /// The class of each of `count` rows (the most votes; a tie goes to the lower class), and the
  /// share of the trees walked that voted for it; rows split over `threads` workers (0: all
  /// cores).
  void predict(const float* rows, std::size_t count, std::uint8_t* labels, float* confidence,
               int threads = 1, ForestVoting voting = ForestVoting::UntilDecided) const;
  /// The same from OpenCV's own trees (only right after train(), not for a loaded forest): what
  /// the flattened trees must reproduce vote for vote.
  void predictByOpenCv(const float* rows, std::size_t count, std::uint8_t* labels,
                       float* confidence) const;

 private:
  /// Builds the walk's arrays and m_depth from m_nodes and m_roots.
  void prepareWalk();

  struct Trees;
  std::unique_ptr<Trees> m_openCv;  ///< the trees as grown (null for a loaded forest)
  std::vector<ForestNode> m_nodes;
  std::vector<std::uint32_t> m_roots;
  // The nodes as predict() walks them: a field per array, a leaf a split onto itself.
  std::vector<float> m_threshold;
  std::vector<std::uint32_t> m_right;
  std::vector<std::uint32_t> m_feature;
  std::vector<std::uint16_t> m_label;
  std::vector<std::uint32_t> m_depth;  ///< per tree: splits on its longest path
  int m_dimension = 0;
  int m_classes = 0;
};

}  // namespace lidarscope::core
