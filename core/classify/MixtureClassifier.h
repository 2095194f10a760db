#pragma once
// Lalonde et al.'s classifier: one Gaussian mixture per class over the model's features; label =
// argmax log p(F | c) (maximum likelihood) or argmax log p(F | c) + log P(c) (MAP, the training
// frequencies as priors); confidence = the class posterior. Saved as versioned JSON with what it
// needs to be used correctly: features, voxel size, radius, minimum support, class names.

#include <cstdint>
#include <string>
#include <vector>

#include "core/classify/GaussianMixture.h"
#include "core/classify/ModelFeatures.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/TaskContext.h"
#include "core/settings/AnalysisSettings.h"

namespace lidarscope::core {

struct MixtureModel {
  static constexpr int kFormatVersion = 1;
  std::vector<std::string> classNames;
  std::vector<GaussianMixture> mixtures;  ///< one per class
  std::vector<double> priors;             ///< training frequency per class (sums to 1)
  std::vector<std::string> features;      ///< ModelFeatures names
  /// The decision rule the model recommends: MAP (with priors) or maximum likelihood. MAP is the
  /// default: lidar classes are far from balanced (surfaces dominate, linear things are rare).
  bool usePriors = true;
  double voxelSize = 0.1;
  double supportRadius = 0.4;
  int minSupportPoints = 5;
  /// Empty: features of the voxel support at supportRadius. Otherwise the per-point scale
  /// selection the features came from ("mitra", "eigenentropy", "dimensionality", or
  /// "fixed-radius" for exact balls of supportRadius) and, for
  /// mitra, the sensor noise it assumed.
  std::string scaleSelection;
  double sensorNoise = 0.0;
  /// mitra: whether its k was refined by predicted error (ScaleParameters::refineByPredictedError).
  /// Files written before the refinement existed have no such key and mean false.
  bool refineScales = false;
  /// mitra and eigenentropy: the largest k (files from before it was recorded used 100).
  int scaleKMax = 200;
  std::size_t trainingSamples = 0;

  /// Writes atomically. Throws IoError.
  void save(const std::string& path) const;
  /// Throws IoError naming the file and what is wrong (not JSON, other format or version,
  /// missing key, inconsistent sizes).
  static MixtureModel load(const std::string& path);
  /// The model in `text` (a file's content); errors name `path`.
  static MixtureModel parse(const std::string& text, const std::string& path);

  /// Ways in which `settings` differ from the training settings ("voxel 0.2 m, model 0.1 m"); empty
  /// when they match. Callers warn or refuse.
  std::vector<std::string> mismatches(const AnalysisSettings& settings) const;
  /// The analysis settings the model was trained with (method, threads left to the caller).
  AnalysisSettings trainedSettings(AnalysisSettings base = {}) const;
};

/// The class of the largest posterior and that posterior (what classifyByMixtures gives every
/// voxel), one voxel or a batch at a time. Holds its own scratch: one per thread.
class MixturePosterior {
 public:
  /// `model` must outlive it.
  MixturePosterior(const MixtureModel& model, bool usePriors);
  /// kUnknownClass and 0 for features that are not valid.
  void classify(const EigenFeature& feature, std::uint8_t& label, float& confidence);
  /// classify() of each of `count` features into labels[i] and confidences[i], the same bits,
  /// four voxels at a time (one AVX2 lane each, where the CPU has it).
  void classify(const EigenFeature* features, std::size_t count, std::uint8_t* labels,
                float* confidences);

 private:
  /// Four voxels (invalid ones get kUnknownClass and 0).
  void classify4(const EigenFeature* features, std::uint8_t* labels, float* confidences);

  const MixtureModel& m_model;
  ModelFeatures m_vector;
  /// Class c's component terms are [m_classStart[c], m_classStart[c + 1]), class by class.
  std::vector<std::size_t> m_classStart;
  std::vector<double> m_termPrior;  ///< log prior of each term's class (0 for maximum likelihood)
  Eigen::VectorXd m_x;
  std::vector<double> m_terms;   ///< one voxel's terms
  std::vector<double> m_x4;      ///< four voxels' model features, value r of voxel s at 4 r + s
  std::vector<double> m_terms4;  ///< four voxels' terms, term t of voxel s at 4 t + s
};

namespace detail {
/// lanes::classPosterior on four voxels' terms (terms4[4 t + s]) in four-double AVX2 lanes (call
/// only when the CPU has AVX2): best4[s] and confidence4[s].
void classPosteriorx4Avx2(const double* terms4, const std::size_t* classStart, std::size_t classes,
                          double* best4, double* confidence4);
}  // namespace detail

/// Classifies every voxel (parallel, deterministic).
void classifyByMixtures(const MixtureModel& model, const std::vector<EigenFeature>& features,
                        bool usePriors, int threads, VoxelClasses& out,
                        TaskContext& task = TaskContext::none());

}  // namespace lidarscope::core
