#pragma once
// A Gaussian mixture with full covariances fitted by expectation-maximisation (algorithms.md §3):
// k-means++ initialisation from a fixed seed, a covariance floor, and a convergence test on the
// mean log-likelihood. Small dimension (the model's features, <= 16), many samples.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace lidarscope::core {

struct MixtureFitOptions {
  int components = 3;
  int maxIterations = 300;
  /// Stop when the mean log-likelihood per sample rises by less than this.
  double tolerance = 1e-6;
  /// Added to every covariance diagonal (in feature units squared): keeps components from
  /// collapsing onto duplicated samples.
  double covarianceFloor = 1e-6;
  std::uint64_t seed = 1;
  /// Independent k-means++ starts (seeds seed, seed + 1, ...); the fit with the highest
  /// log-likelihood is kept. One start can merge two clusters and split a third.
  int restarts = 4;
  /// Choose the number of components by the Bayesian information criterion instead: each count
  /// from 1 to `components` is fitted, the lowest BIC kept (fitByBic).
  bool chooseByBic = false;
};

struct MixtureComponent {
  double weight = 0.0;
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

class GaussianMixture {
 public:
  static constexpr int kMaxDimension = 16;
  static constexpr int kMaxComponents = 64;
  GaussianMixture() = default;
  explicit GaussianMixture(std::vector<MixtureComponent> components);

  /// Fits to the columns of `samples` (dimension x count). Throws ParameterError when there are
  /// fewer samples than components or a sample is not finite.
  static GaussianMixture fit(const Eigen::MatrixXd& samples, const MixtureFitOptions& options,
                             std::vector<double>* meanLogLikelihoodTrace = nullptr);

  /// Fits 1 .. options.components components and keeps the fit of the lowest bic() (Schwarz):
  /// a class of one compact cluster keeps one or two, a class of many shapes (scatter: crowns,
  /// bushes, grass) more. `bicByCount`, when given, gets each count's BIC.
  static GaussianMixture fitByBic(const Eigen::MatrixXd& samples, const MixtureFitOptions& options,
                                  std::vector<double>* bicByCount = nullptr);
  /// Bayesian information criterion of this fit to `count` training samples:
  /// -2 count meanLogLikelihood() + p log(count), p = the free parameters (k - 1 weights, k d
  /// means, k d (d + 1) / 2 covariances).
  double bic(std::size_t count) const;

  /// log p(x) = log sum_c w_c N(x | mu_c, S_c).
  double logLikelihood(const Eigen::VectorXd& x) const;
  int dimension() const {
    return m_components.empty() ? 0 : static_cast<int>(m_components[0].mean.size());
  }
  const std::vector<MixtureComponent>& components() const { return m_components; }
  int iterations() const { return m_iterations; }
  bool converged() const { return m_converged; }
  /// Mean log-likelihood of the training samples under the fit.
  double meanLogLikelihood() const { return m_meanLogLikelihood; }
  /// terms[c] = log w_c + log N(x | mu_c, S_c) for each component c, for x of dimension()
  /// values: logLikelihood(x) is their log-sum-exp.
  void componentLogDensities(const double* x, double* terms) const;
  /// componentLogDensities of four samples at once, bit for bit: x4[4 r + s] is value r of sample
  /// s, terms4[4 c + s] the term of component c for sample s. AVX2 where the CPU has it.
  void componentLogDensities4(const double* x4, double* terms4) const;

 private:
  void prepare();  // caches Cholesky factors and log-normalisers
  static GaussianMixture fitOnce(const Eigen::MatrixXd& samples, const MixtureFitOptions& options,
                                 std::uint64_t seed, std::vector<double>* trace);

  std::vector<MixtureComponent> m_components;
  /// Per component, the rows of the covariance's lower Cholesky factor packed one after the other,
  /// each row's diagonal entry stored as its reciprocal, then the mean: what one density reads,
  /// in the order it reads it.
  std::vector<double> m_packed;
  std::vector<double> m_logNormaliser;  // log w - d/2 log 2pi - 1/2 log det S
  double m_meanLogLikelihood = 0.0;
  int m_iterations = 0;
  bool m_converged = false;
};

namespace detail {
/// The four-lane AVX2 distances of componentLogDensities4 (call only when the CPU has AVX2);
/// squared4[4 c + s] for component c and sample s.
void squaredMahalanobisx4Avx2(const double* x4, const double* packed, std::size_t components, int d,
                              double* squared4) noexcept;
}  // namespace detail

}  // namespace lidarscope::core
