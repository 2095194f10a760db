#include "core/classify/RandomForest.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "core/common/Error.h"

namespace lidarscope::core {

struct RandomForest::Trees {
  cv::Ptr<cv::ml::RTrees> forest;
};

RandomForest::RandomForest() = default;
RandomForest::~RandomForest() = default;
RandomForest::RandomForest(RandomForest&&) noexcept = default;
RandomForest& RandomForest::operator=(RandomForest&&) noexcept = default;

bool RandomForest::trained() const {
  return m_trees && m_trees->forest && m_trees->forest->isTrained();
}

void RandomForest::train(const std::vector<float>& rows, int dimension,
                         const std::vector<int>& labels, int classes,
                         const ForestOptions& options) {
  if (dimension <= 0 || labels.empty() ||
      rows.size() != labels.size() * static_cast<std::size_t>(dimension)) {
    throw ParameterError("the forest needs rows of " + std::to_string(dimension) +
                         " features, one label each");
  }
  std::vector<std::vector<std::size_t>> byClass(static_cast<std::size_t>(classes));
  for (std::size_t r = 0; r < labels.size(); ++r) {
    if (labels[r] < 0 || labels[r] >= classes) {
      throw ParameterError("label " + std::to_string(labels[r]) + " is not one of the " +
                           std::to_string(classes) + " classes");
    }
    byClass[static_cast<std::size_t>(labels[r])].push_back(r);
  }
  std::vector<std::size_t> kept;
  for (std::size_t c = 0; c < byClass.size(); ++c) {
    const std::vector<std::size_t>& rowsOf = byClass[c];
    if (rowsOf.empty()) {
      throw ParameterError("class " + std::to_string(c) + " has no training samples");
    }
    // A stride over the class's rows: deterministic, spread over the whole acquisition.
    const std::size_t count = std::min(rowsOf.size(), options.maxSamplesPerClass);
    for (std::size_t s = 0; s < count; ++s) {
      kept.push_back(rowsOf[s * rowsOf.size() / count]);
    }
  }
  cv::Mat samples(static_cast<int>(kept.size()), dimension, CV_32F);
  cv::Mat responses(static_cast<int>(kept.size()), 1, CV_32S);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    std::copy_n(rows.data() + kept[i] * static_cast<std::size_t>(dimension), dimension,
                samples.ptr<float>(static_cast<int>(i)));
    responses.at<int>(static_cast<int>(i)) = labels[kept[i]];
  }
  cv::theRNG().state = static_cast<std::uint64_t>(options.seed);  // bagging and splits repeat
  auto forest = cv::ml::RTrees::create();
  forest->setMaxDepth(options.maxDepth);
  forest->setMinSampleCount(options.minSamplesLeaf);
  forest->setCVFolds(0);
  forest->setUseSurrogates(false);
  forest->setActiveVarCount(0);  // sqrt(dimension) features tried per split
  forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0.0));
  forest->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
  m_trees = std::make_unique<Trees>();
  m_trees->forest = forest;
  m_dimension = dimension;
  m_classes = classes;
}

void RandomForest::predict(const float* rows, std::size_t count, std::uint8_t* labels,
                           float* confidence) const {
  if (!trained()) {
    throw ParameterError("the forest is not trained");
  }
  if (count == 0) {
    return;
  }
  const cv::Mat samples(static_cast<int>(count), m_dimension, CV_32F, const_cast<float*>(rows));
  cv::Mat votes;
  m_trees->forest->getVotes(samples, votes, 0);
  // Row 0 names the classes of the columns; row i + 1 counts sample i's votes per class.
  for (std::size_t i = 0; i < count; ++i) {
    const int* row = votes.ptr<int>(static_cast<int>(i) + 1);
    int best = 0;
    int total = 0;
    for (int c = 0; c < votes.cols; ++c) {
      total += row[c];
      best = row[c] > row[best] ? c : best;
    }
    labels[i] = static_cast<std::uint8_t>(votes.at<int>(0, best));
    confidence[i] = total > 0 ? static_cast<float>(row[best]) / static_cast<float>(total) : 0.0F;
  }
}

}  // namespace lidarscope::core
