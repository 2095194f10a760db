#include "core/classify/RandomForest.h"

#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "core/common/Error.h"
#include "core/common/Parallel.h"

namespace lidarscope::core {

/// The forest as OpenCV grew it: groves of trees, each grown on its own worker.
struct RandomForest::Trees {
  std::vector<cv::Ptr<cv::ml::RTrees>> groves;
};

RandomForest::RandomForest() = default;
RandomForest::~RandomForest() = default;
RandomForest::RandomForest(RandomForest&&) noexcept = default;
RandomForest& RandomForest::operator=(RandomForest&&) noexcept = default;

RandomForest::RandomForest(const RandomForest& other)
    : m_nodes(other.m_nodes),
      m_roots(other.m_roots),
      m_dimension(other.m_dimension),
      m_classes(other.m_classes) {
  prepareWalk();
}

RandomForest& RandomForest::operator=(const RandomForest& other) {
  if (this != &other) {
    *this = RandomForest(other);
  }
  return *this;
}

namespace {
constexpr int kMaxClasses = 255;  // labels are bytes and kUnknownClass is 255
constexpr int kGroves = 4;

/// The grown trees in depth-first order, each split's left child right after it. `labelOf` maps
/// OpenCV's class index (its sorted responses) to our label.
void flatten(const cv::ml::RTrees& forest, const std::vector<int>& labelOf,
             std::vector<ForestNode>& nodes, std::vector<std::uint32_t>& roots) {
  const std::vector<cv::ml::DTrees::Node>& grown = forest.getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = forest.getSplits();
  std::vector<int> pending;
  for (const int root : forest.getRoots()) {
    roots.push_back(static_cast<std::uint32_t>(nodes.size()));
    // (grown node, the flat split whose right child it is, or -1)
    std::vector<std::pair<int, std::int64_t>> stack = {{root, -1}};
    while (!stack.empty()) {
      const auto [index, parent] = stack.back();
      stack.pop_back();
      if (parent >= 0) {
        nodes[static_cast<std::size_t>(parent)].right = static_cast<std::uint32_t>(nodes.size());
      }
      const cv::ml::DTrees::Node& node = grown[static_cast<std::size_t>(index)];
      ForestNode flat;
      if (node.split < 0) {
        flat.label =
            static_cast<std::uint16_t>(labelOf.at(static_cast<std::size_t>(node.classIdx)));
        nodes.push_back(flat);
        continue;
      }
      // Every feature is ordered: OpenCV sends a row left when its value <= c.
      const cv::ml::DTrees::Split& split = splits[static_cast<std::size_t>(node.split)];
      flat.feature = static_cast<std::int16_t>(split.varIdx);
      flat.threshold = split.c;
      const auto self = static_cast<std::int64_t>(nodes.size());
      nodes.push_back(flat);
      stack.emplace_back(node.right, self);  // visited after the whole left subtree
      stack.emplace_back(node.left, -1);
    }
  }
}
}  // namespace

void RandomForest::train(const std::vector<float>& rows, int dimension,
                         const std::vector<int>& labels, int classes,
                         const ForestOptions& options) {
  if (dimension <= 0 || dimension > INT16_MAX || labels.empty() ||
      rows.size() != labels.size() * static_cast<std::size_t>(dimension)) {
    throw ParameterError("the forest needs rows of " + std::to_string(dimension) +
                         " features, one label each");
  }
  if (classes < 1 || classes > kMaxClasses) {
    throw ParameterError("the forest takes 1 to " + std::to_string(kMaxClasses) + " classes, not " +
                         std::to_string(classes));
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
  // OpenCV grows one tree after another on one thread: groves of the trees grow side by side,
  // each seeded apart (OpenCV's random generator is per thread). A fixed number of groves, so
  // the forest is the same whatever the worker count.
  const int groves = std::min(kGroves, std::max(options.trees, 1));
  auto grown = std::make_unique<Trees>();
  grown->groves.resize(static_cast<std::size_t>(groves));
  parallelChunks(
      static_cast<std::size_t>(groves), 1, options.threads,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t g = begin; g < end; ++g) {
          const int trees = options.trees * static_cast<int>(g + 1) / groves -
                            options.trees * static_cast<int>(g) / groves;
          cv::theRNG().state =
              static_cast<std::uint64_t>(options.seed) * kGroves + g;  // repeatable
          auto forest = cv::ml::RTrees::create();
          forest->setMaxDepth(options.maxDepth);
          forest->setMinSampleCount(options.minSamplesLeaf);
          forest->setCVFolds(0);
          forest->setUseSurrogates(false);
          forest->setActiveVarCount(0);  // sqrt(dimension) features tried per split
          forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, trees, 0.0));
          forest->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
          grown->groves[g] = forest;
        }
      });
  // The votes' header row names the class of each of OpenCV's class indices (every grove saw
  // every class, so the same).
  cv::Mat votes;
  grown->groves.front()->getVotes(samples.row(0), votes, 0);
  std::vector<int> labelOf(static_cast<std::size_t>(votes.cols));
  for (int c = 0; c < votes.cols; ++c) {
    labelOf[static_cast<std::size_t>(c)] = votes.at<int>(0, c);
  }
  m_nodes.clear();
  m_roots.clear();
  for (const auto& grove : grown->groves) {
    flatten(*grove, labelOf, m_nodes, m_roots);
  }
  prepareWalk();
  m_openCv = std::move(grown);
  m_dimension = dimension;
  m_classes = classes;
}

RandomForest RandomForest::fromNodes(std::vector<ForestNode> nodes,
                                     std::vector<std::uint32_t> roots, int dimension, int classes) {
  if (dimension <= 0 || dimension > INT16_MAX || classes < 1 || classes > kMaxClasses) {
    throw ParameterError("a forest of " + std::to_string(dimension) + " features and " +
                         std::to_string(classes) + " classes");
  }
  if (roots.empty() || roots.front() != 0) {
    throw ParameterError("the forest has no trees, or its first tree does not start at node 0");
  }
  for (std::size_t t = 0; t < roots.size(); ++t) {
    const std::size_t begin = roots[t];
    const std::size_t end = t + 1 < roots.size() ? roots[t + 1] : nodes.size();
    if (end <= begin || end > nodes.size()) {
      throw ParameterError("tree " + std::to_string(t) + " has no nodes");
    }
    for (std::size_t n = begin; n < end; ++n) {
      const ForestNode& node = nodes[n];
      const std::string where = "tree " + std::to_string(t) + ", node " + std::to_string(n - begin);
      if (node.feature == ForestNode::kLeaf) {
        if (node.label >= classes) {
          throw ParameterError(where + ": class " + std::to_string(node.label) + " of " +
                               std::to_string(classes));
        }
        continue;
      }
      // Children after their parent and inside the tree: every walk ends at a leaf.
      if (node.feature < 0 || node.feature >= dimension || n + 1 >= end || node.right <= n + 1 ||
          node.right >= end) {
        throw ParameterError(where + ": a split on feature " + std::to_string(node.feature) +
                             " or a child outside the tree");
      }
    }
  }
  RandomForest forest;
  forest.m_nodes = std::move(nodes);
  forest.m_roots = std::move(roots);
  forest.m_dimension = dimension;
  forest.m_classes = classes;
  forest.prepareWalk();
  return forest;
}

void RandomForest::prepareWalk() {
  const std::size_t count = m_nodes.size();
  m_threshold.resize(count);
  m_right.resize(count);
  m_feature.resize(count);
  m_label.resize(count);
  for (std::size_t n = 0; n < count; ++n) {
    const ForestNode& node = m_nodes[n];
    const bool leaf = node.feature == ForestNode::kLeaf;
    m_threshold[n] = leaf ? std::numeric_limits<float>::quiet_NaN() : node.threshold;
    m_right[n] = leaf ? static_cast<std::uint32_t>(n) : node.right;
    m_feature[n] = leaf ? 0U : static_cast<std::uint32_t>(node.feature);
    m_label[n] = node.label;
  }
  // Depth by a pass in node order: children come after their parent.
  m_depth.assign(m_roots.size(), 0U);
  std::vector<std::uint32_t> depth(count, 0U);
  for (std::size_t t = 0; t < m_roots.size(); ++t) {
    const std::size_t end = t + 1 < m_roots.size() ? m_roots[t + 1] : count;
    for (std::size_t n = m_roots[t]; n < end; ++n) {
      if (m_nodes[n].feature != ForestNode::kLeaf) {
        depth[n + 1] = depth[n] + 1;
        depth[m_nodes[n].right] = depth[n] + 1;
      }
      m_depth[t] = std::max(m_depth[t], depth[n]);
    }
  }
}

namespace {
/// The flattened forest as the walk reads it: one array per node field.
struct ForestWalk {
  const float* threshold;
  const std::uint32_t* right;
  const std::uint32_t* feature;
  const std::uint16_t* label;  ///< a leaf's class
  const std::uint32_t* roots;
  const std::uint32_t* depth;
  std::size_t classes;
};

/// Adds the votes of trees [firstTree, endTree) for `count` rows (a multiple of kLanes, `width`
/// values each) to votes[row * classes + class]. Rows walk a tree kLanes at a time, each lane
/// the tree's depth in steps (a leaf holds a lane in place): no branch to mispredict, and the
/// lanes' independent loads overlap.
constexpr std::size_t kLanes = 8;
void addVotes(const ForestWalk& walk, std::size_t firstTree, std::size_t endTree, const float* rows,
              std::size_t count, std::size_t width, std::uint32_t* votes) {
  for (std::size_t t = firstTree; t < endTree; ++t) {
    const std::uint32_t depth = walk.depth[t];
    for (std::size_t group = 0; group < count; group += kLanes) {
      const float* base = rows + group * width;
      std::uint32_t at[kLanes];
      std::fill_n(at, kLanes, walk.roots[t]);
      for (std::uint32_t step = 0; step < depth;) {
        // Four steps between looks at whether every lane has reached its leaf.
        for (const std::uint32_t stop = std::min(step + 4, depth); step < stop; ++step) {
          for (std::size_t lane = 0; lane < kLanes; ++lane) {
            // A select by mask, not a branch: which way a row goes is a coin flip to the CPU.
            const std::uint32_t node = at[lane];
            const std::uint32_t left =
                0U - static_cast<std::uint32_t>(base[lane * width + walk.feature[node]] <=
                                                walk.threshold[node]);
            at[lane] = ((node + 1) & left) | (walk.right[node] & ~left);
          }
        }
        bool leaves = true;
        for (std::size_t lane = 0; lane < kLanes; ++lane) {
          leaves = leaves && walk.right[at[lane]] == at[lane];
        }
        if (leaves) {
          break;
        }
      }
      for (std::size_t lane = 0; lane < kLanes; ++lane) {
        ++votes[(group + lane) * walk.classes + walk.label[at[lane]]];
      }
    }
  }
}

/// The class with the most votes (a tie goes to the lower class, as OpenCV's does) and its lead
/// over the runner-up.
std::pair<std::size_t, std::uint32_t> leader(const std::uint32_t* votes, std::size_t classes) {
  std::size_t best = 0;
  std::uint32_t second = 0;
  for (std::size_t c = 1; c < classes; ++c) {
    if (votes[c] > votes[best]) {
      second = votes[best];
      best = c;
    } else {
      second = std::max(second, votes[c]);
    }
  }
  return {best, votes[best] - second};
}
}  // namespace

void RandomForest::predict(const float* rows, std::size_t count, std::uint8_t* labels,
                           float* confidence, int threads, ForestVoting voting) const {
  if (!trained()) {
    throw ParameterError("the forest is not trained");
  }
  const auto width = static_cast<std::size_t>(m_dimension);
  const auto classes = static_cast<std::size_t>(m_classes);
  const std::size_t trees = m_roots.size();
  const ForestWalk walk{m_threshold.data(), m_right.data(), m_feature.data(), m_label.data(),
                        m_roots.data(),     m_depth.data(), classes};
  // A block of rows walks a few trees at a time, one tree after another, so that a tree's nodes
  // stay in the first-level cache while the block passes through it. Between rounds the rows
  // whose class no remaining tree can change leave the block (UntilDecided): none can before
  // more than half the trees have voted.
  constexpr std::size_t kBlockRows = 256;
  constexpr std::size_t kTreesPerRound = 4;
  const std::size_t firstRound = voting == ForestVoting::UntilDecided ? trees / 2 + 1 : trees;
  parallelChunks(count, 4096, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<float> block(kBlockRows * width);
    std::vector<std::uint32_t> votes(kBlockRows * classes);
    std::vector<std::size_t> rowOf(kBlockRows);  // the block's live rows, as indices into `rows`
    const auto finish = [&](std::size_t live, std::size_t row, std::size_t walked) {
      const std::size_t best = leader(votes.data() + live * classes, classes).first;
      labels[row] = static_cast<std::uint8_t>(best);
      confidence[row] =
          static_cast<float>(votes[live * classes + best]) / static_cast<float>(walked);
    };
    for (std::size_t first = begin; first < end; first += kBlockRows) {
      std::size_t live = std::min(kBlockRows, end - first);
      std::copy_n(rows + first * width, live * width, block.begin());
      for (std::size_t i = 0; i < live; ++i) {
        rowOf[i] = first + i;
      }
      std::fill(votes.begin(), votes.end(), 0U);
      std::size_t walked = 0;
      while (live > 0) {
        const std::size_t nextWalked =
            walked == 0 ? firstRound : std::min(trees, walked + kTreesPerRound);
        // A short group walks zeros in its empty lanes; their votes are cleared after.
        const std::size_t padded = (live + kLanes - 1) / kLanes * kLanes;
        std::fill(block.begin() + static_cast<std::ptrdiff_t>(live * width),
                  block.begin() + static_cast<std::ptrdiff_t>(padded * width), 0.0F);
        addVotes(walk, walked, nextWalked, block.data(), padded, width, votes.data());
        std::fill(votes.begin() + static_cast<std::ptrdiff_t>(live * classes),
                  votes.begin() + static_cast<std::ptrdiff_t>(padded * classes), 0U);
        walked = nextWalked;
        if (walked == trees) {
          for (std::size_t i = 0; i < live; ++i) {
            finish(i, rowOf[i], walked);
          }
          break;
        }
        // The decided rows leave; the others move up, their votes with them.
        std::size_t kept = 0;
        for (std::size_t i = 0; i < live; ++i) {
          if (leader(votes.data() + i * classes, classes).second > trees - walked) {
            finish(i, rowOf[i], walked);
            continue;
          }
          if (kept != i) {
            std::copy_n(block.begin() + static_cast<std::ptrdiff_t>(i * width), width,
                        block.begin() + static_cast<std::ptrdiff_t>(kept * width));
            std::copy_n(votes.begin() + static_cast<std::ptrdiff_t>(i * classes), classes,
                        votes.begin() + static_cast<std::ptrdiff_t>(kept * classes));
            rowOf[kept] = rowOf[i];
          }
          ++kept;
        }
        std::fill(votes.begin() + static_cast<std::ptrdiff_t>(kept * classes),
                  votes.begin() + static_cast<std::ptrdiff_t>(live * classes), 0U);
        live = kept;
      }
    }
  });
}

void RandomForest::predictByOpenCv(const float* rows, std::size_t count, std::uint8_t* labels,
                                   float* confidence) const {
  if (!m_openCv) {
    throw ParameterError("OpenCV's trees exist only right after training");
  }
  if (count == 0) {
    return;
  }
  const cv::Mat samples(static_cast<int>(count), m_dimension, CV_32F, const_cast<float*>(rows));
  // Row 0 names the classes of the columns; row i + 1 counts sample i's votes per class.
  cv::Mat votes;
  for (const auto& grove : m_openCv->groves) {
    cv::Mat groveVotes;
    grove->getVotes(samples, groveVotes, 0);
    if (votes.empty()) {
      votes = groveVotes;
    } else {
      votes.rowRange(1, votes.rows) += groveVotes.rowRange(1, groveVotes.rows);
    }
  }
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
