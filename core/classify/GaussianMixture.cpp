#include "core/classify/GaussianMixture.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/classify/MahalanobisLanes.h"
#include "core/common/Cpu.h"
#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;

// SplitMix64: the same stream with every standard library, so fits repeat everywhere.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : m_state(seed) {}
  double uniform() {
    std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t m_state;
};

double logSumExp(const double* values, int count) {
  double top = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    top = std::max(top, values[i]);
  }
  if (!std::isfinite(top)) {
    return top;
  }
  // Terms more than 40 below the largest add under 4e-18 each to a sum of at least 1, below
  // double rounding: skipping their exp (most components of a voxel's mixture) changes nothing
  // but the last bit at most, and the classifier spent most of its time there.
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    if (const double d = values[i] - top; d > -40.0) {
      sum += std::exp(d);
    }
  }
  return top + std::log(sum);
}

// k-means++ seeding followed by a few Lloyd steps: hard assignments for the first M-step.
std::vector<int> kMeansPlusPlus(const Eigen::MatrixXd& x, int k, SeededRandom& random) {
  const Eigen::Index n = x.cols();
  Eigen::MatrixXd centres(x.rows(), k);
  centres.col(0) = x.col(static_cast<Eigen::Index>(random.uniform() * static_cast<double>(n)));
  Eigen::VectorXd nearest = (x.colwise() - centres.col(0)).colwise().squaredNorm().transpose();
  for (int c = 1; c < k; ++c) {
    const double total = nearest.sum();
    Eigen::Index pick = n - 1;
    if (total > 0) {
      double target = random.uniform() * total;
      for (Eigen::Index i = 0; i < n; ++i) {
        target -= nearest[i];
        if (target <= 0) {
          pick = i;
          break;
        }
      }
    } else {
      pick = static_cast<Eigen::Index>(random.uniform() * static_cast<double>(n));
    }
    centres.col(c) = x.col(pick);
    nearest = nearest.cwiseMin((x.colwise() - centres.col(c)).colwise().squaredNorm().transpose());
  }
  std::vector<int> assignment(static_cast<std::size_t>(n), 0);
  for (int step = 0; step < 10; ++step) {
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Index best = 0;
      (centres.colwise() - x.col(i)).colwise().squaredNorm().minCoeff(&best);
      assignment[static_cast<std::size_t>(i)] = static_cast<int>(best);
    }
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(x.rows(), k);
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.col(assignment[static_cast<std::size_t>(i)]) += x.col(i);
      counts[assignment[static_cast<std::size_t>(i)]] += 1;
    }
    for (int c = 0; c < k; ++c) {
      if (counts[c] > 0) {
        centres.col(c) = sums.col(c) / counts[c];
      }
    }
  }
  return assignment;
}
}  // namespace

GaussianMixture::GaussianMixture(std::vector<MixtureComponent> components)
    : m_components(std::move(components)) {
  prepare();
}

void GaussianMixture::prepare() {
  m_packed.clear();
  m_logNormaliser.clear();
  for (const MixtureComponent& c : m_components) {
    const Eigen::LLT<Eigen::MatrixXd> llt(c.covariance);
    if (llt.info() != Eigen::Success || !(c.weight >= 0)) {
      throw ParameterError("a mixture component's covariance is not positive definite");
    }
    Eigen::MatrixXd lower = llt.matrixL();
    const double logDet = 2.0 * lower.diagonal().array().log().sum();
    for (Eigen::Index r = 0; r < lower.rows(); ++r) {
      for (Eigen::Index k = 0; k < r; ++k) {
        m_packed.push_back(lower(r, k));
      }
      m_packed.push_back(1.0 / lower(r, r));
    }
    m_packed.insert(m_packed.end(), c.mean.data(), c.mean.data() + c.mean.size());
    m_logNormaliser.push_back(std::log(c.weight) -
                              0.5 * (static_cast<double>(c.mean.size()) * kLog2Pi + logDet));
  }
}

void GaussianMixture::componentLogDensities(const double* x, double* terms) const {
  // Runs once per sample (or voxel): the models' usual dimensions get unrolled loops.
  const int d = dimension();
  const std::size_t k = m_components.size();
  lanes::withDimension(d, [&](auto dimension) {
    lanes::squaredMahalanobis<decltype(dimension)::value, kMaxDimension>(
        x, m_packed.data(), k, d,
        [&](std::size_t c, double squared) { terms[c] = m_logNormaliser[c] - 0.5 * squared; });
  });
}

void GaussianMixture::componentLogDensities4(const double* x4, double* terms4) const {
  const int d = dimension();
  const std::size_t k = m_components.size();
  if (cpuHasAvx2()) {
    detail::squaredMahalanobisx4Avx2(x4, m_packed.data(), k, d, terms4);
    for (std::size_t c = 0; c < k; ++c) {
      for (int s = 0; s < 4; ++s) {
        terms4[4 * c + s] = m_logNormaliser[c] - 0.5 * terms4[4 * c + s];
      }
    }
    return;
  }
  double x[kMaxDimension];
  double terms[kMaxComponents];
  for (int s = 0; s < 4; ++s) {
    for (int r = 0; r < d; ++r) {
      x[r] = x4[4 * r + s];
    }
    componentLogDensities(x, terms);
    for (std::size_t c = 0; c < k; ++c) {
      terms4[4 * c + s] = terms[c];
    }
  }
}

double GaussianMixture::logLikelihood(const Eigen::VectorXd& x) const {
  double terms[kMaxComponents];
  componentLogDensities(x.data(), terms);
  return logSumExp(terms, static_cast<int>(m_components.size()));
}

GaussianMixture GaussianMixture::fit(const Eigen::MatrixXd& samples,
                                     const MixtureFitOptions& options, std::vector<double>* trace) {
  if (options.restarts < 1) {
    throw ParameterError("mixture restarts must be at least 1");
  }
  GaussianMixture best;
  std::vector<double> bestTrace;
  for (int r = 0; r < options.restarts; ++r) {
    std::vector<double> runTrace;
    GaussianMixture candidate =
        fitOnce(samples, options, options.seed + static_cast<std::uint64_t>(r), &runTrace);
    if (r == 0 || candidate.m_meanLogLikelihood > best.m_meanLogLikelihood) {
      best = std::move(candidate);
      bestTrace = std::move(runTrace);
    }
  }
  if (trace != nullptr) {
    *trace = std::move(bestTrace);
  }
  return best;
}

GaussianMixture GaussianMixture::fitByBic(const Eigen::MatrixXd& samples,
                                          const MixtureFitOptions& options,
                                          std::vector<double>* bicByCount) {
  GaussianMixture best;
  double bestBic = 0.0;
  const auto count = static_cast<std::size_t>(samples.cols());
  for (int k = 1; k <= options.components; ++k) {
    MixtureFitOptions each = options;
    each.components = k;
    GaussianMixture candidate = fit(samples, each);
    const double criterion = candidate.bic(count);
    if (bicByCount != nullptr) {
      bicByCount->push_back(criterion);
    }
    if (k == 1 || criterion < bestBic) {
      best = std::move(candidate);
      bestBic = criterion;
    }
  }
  return best;
}

double GaussianMixture::bic(std::size_t count) const {
  const auto k = static_cast<double>(m_components.size());
  const auto d = static_cast<double>(dimension());
  const double parameters = (k - 1.0) + k * d + k * d * (d + 1.0) / 2.0;
  const auto n = static_cast<double>(count);
  return -2.0 * n * m_meanLogLikelihood + parameters * std::log(n);
}

GaussianMixture GaussianMixture::fitOnce(const Eigen::MatrixXd& samples,
                                         const MixtureFitOptions& options, std::uint64_t seed,
                                         std::vector<double>* trace) {
  const int k = options.components;
  const Eigen::Index n = samples.cols();
  const Eigen::Index d = samples.rows();
  if (k < 1 || k > kMaxComponents) {
    throw ParameterError("mixture components must be 1..64, got " + std::to_string(k));
  }
  if (n < k) {
    throw ParameterError("a mixture of " + std::to_string(k) + " components needs at least " +
                         std::to_string(k) + " samples, got " + std::to_string(n));
  }
  if (samples.rows() < 1 || samples.rows() > kMaxDimension) {
    throw ParameterError("mixture dimension must be 1.." + std::to_string(kMaxDimension));
  }
  if (!samples.allFinite()) {
    throw ParameterError("mixture samples must be finite");
  }
  SeededRandom random(seed);
  const Eigen::MatrixXd floor = options.covarianceFloor * Eigen::MatrixXd::Identity(d, d);

  // Responsibilities (k x n), first from the hard k-means assignment.
  Eigen::MatrixXd resp = Eigen::MatrixXd::Zero(k, n);
  const std::vector<int> assignment = kMeansPlusPlus(samples, k, random);
  for (Eigen::Index i = 0; i < n; ++i) {
    resp(assignment[static_cast<std::size_t>(i)], i) = 1.0;
  }
  const Eigen::VectorXd globalMean = samples.rowwise().mean();
  const Eigen::MatrixXd centred = samples.colwise() - globalMean;
  const Eigen::MatrixXd globalCovariance =
      centred * centred.transpose() / static_cast<double>(n) + floor;

  GaussianMixture model;
  double previous = -std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < options.maxIterations; ++iteration) {
    // M-step.
    std::vector<MixtureComponent> components(static_cast<std::size_t>(k));
    for (int c = 0; c < k; ++c) {
      MixtureComponent& comp = components[static_cast<std::size_t>(c)];
      const double mass = resp.row(c).sum();
      if (mass < 1e-9) {
        // An emptied component restarts on the global spread around a random sample.
        comp.weight = 1.0 / static_cast<double>(n);
        comp.mean =
            samples.col(static_cast<Eigen::Index>(random.uniform() * static_cast<double>(n)));
        comp.covariance = globalCovariance;
        continue;
      }
      comp.weight = mass / static_cast<double>(n);
      comp.mean = samples * resp.row(c).transpose() / mass;
      const Eigen::MatrixXd diff = samples.colwise() - comp.mean;
      comp.covariance = (diff * resp.row(c).asDiagonal() * diff.transpose()) / mass + floor;
    }
    model = GaussianMixture(std::move(components));
    model.m_iterations = iteration + 1;
    // E-step, and the log-likelihood of the model just fitted.
    double total = 0.0;
    double terms[kMaxComponents];
    for (Eigen::Index i = 0; i < n; ++i) {
      model.componentLogDensities(samples.col(i).data(), terms);
      const double logP = logSumExp(terms, k);
      total += logP;
      for (int c = 0; c < k; ++c) {
        resp(c, i) = std::exp(terms[c] - logP);
      }
    }
    const double mean = total / static_cast<double>(n);
    model.m_meanLogLikelihood = mean;
    if (trace != nullptr) {
      trace->push_back(mean);
    }
    if (mean - previous < options.tolerance) {
      model.m_converged = true;
      break;
    }
    previous = mean;
  }
  return model;
}

}  // namespace lidarscope::core
