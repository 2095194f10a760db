#include "core/scale/PredictedErrorRefinement.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace lidarscope::core {

namespace {
constexpr int kQuadricTerms = 6;       // 1, u, v, u^2, uv, v^2
constexpr int kFewestForQuadric = 12;  // twice the terms: a residual variance worth testing
constexpr double kRungGrowth = 1.25;   // the quadric is tested at k, 1.25 k, 1.56 k, ...

/// Running sums for a least-squares quadric in (u, v): the monomials u^i v^j of degree <= 4 (the
/// normal matrix), h times those of degree <= 2 (the right-hand side) and h^2 (the residual).
/// Named scalars rather than arrays so that the accumulation loop keeps them in registers.
struct QuadricSums {
  double n = 0, u = 0, v = 0, uu = 0, uv = 0, vv = 0;
  double uuu = 0, uuv = 0, uvv = 0, vvv = 0;
  double uuuu = 0, uuuv = 0, uuvv = 0, uvvv = 0, vvvv = 0;
  double h = 0, hu = 0, hv = 0, huu = 0, huv = 0, hvv = 0, hh = 0;

  void accumulate(const double* us, const double* vs, const double* hs, int begin, int end) {
    QuadricSums s = *this;
    for (int i = begin; i < end; ++i) {
      const double a = us[i], b = vs[i], c = hs[i];
      const double aa = a * a, ab = a * b, bb = b * b;
      s.n += 1.0;
      s.u += a;
      s.v += b;
      s.uu += aa;
      s.uv += ab;
      s.vv += bb;
      s.uuu += aa * a;
      s.uuv += aa * b;
      s.uvv += a * bb;
      s.vvv += bb * b;
      s.uuuu += aa * aa;
      s.uuuv += aa * ab;
      s.uuvv += aa * bb;
      s.uvvv += ab * bb;
      s.vvvv += bb * bb;
      s.h += c;
      s.hu += c * a;
      s.hv += c * b;
      s.huu += c * aa;
      s.huv += c * ab;
      s.hvv += c * bb;
      s.hh += c * c;
    }
    *this = s;
  }

  /// The quadric's coefficients (of 1, u, v, u^2, uv, v^2) and its residual variance; false when
  /// the fit is singular.
  bool fit(Eigen::Matrix<double, kQuadricTerms, 1>& coefficients, double& residualVariance) const {
    Eigen::Matrix<double, kQuadricTerms, kQuadricTerms> normal;
    normal << n, u, v, uu, uv, vv,       //
        u, uu, uv, uuu, uuv, uvv,        //
        v, uv, vv, uuv, uvv, vvv,        //
        uu, uuu, uuv, uuuu, uuuv, uuvv,  //
        uv, uuv, uvv, uuuv, uuvv, uvvv,  //
        vv, uvv, vvv, uuvv, uvvv, vvvv;
    Eigen::Matrix<double, kQuadricTerms, 1> rhs;
    rhs << h, hu, hv, huu, huv, hvv;
    const Eigen::LDLT<Eigen::Matrix<double, kQuadricTerms, kQuadricTerms>> solver(normal);
    if (solver.info() != Eigen::Success || !(solver.vectorD().minCoeff() > 0.0)) {
      return false;
    }
    coefficients = solver.solve(rhs);
    const double residual = std::max(0.0, hh - coefficients.dot(rhs));
    residualVariance = residual / (n - kQuadricTerms);
    return std::isfinite(residualVariance);
  }
};

/// Whether the quadric's curved part explains more than noise: under a flat surface the drop from
/// the plane's residual to the quadric's, over sigma^2, is chi-square with 3 degrees of freedom;
/// 11.34 is its 99th percentile.
bool curvatureIsSignificant(const QuadricSums& s,
                            const Eigen::Matrix<double, kQuadricTerms, 1>& quadric,
                            double noiseVariance) {
  Eigen::Matrix3d normal;
  normal << s.n, s.u, s.v, s.u, s.uu, s.uv, s.v, s.uv, s.vv;
  const Eigen::Vector3d rhs(s.h, s.hu, s.hv);
  const Eigen::Vector3d plane = normal.ldlt().solve(rhs);
  Eigen::Matrix<double, kQuadricTerms, 1> quadricRhs;
  quadricRhs << s.h, s.hu, s.hv, s.huu, s.huv, s.hvv;
  const double drop = quadric.dot(quadricRhs) - plane.dot(rhs);  // RSS_plane - RSS_quadric
  return drop > 11.34 * noiseVariance;
}

/// Residual variance consistent with noise sigma^2: within three standard errors of a
/// chi-square variance estimate with `dof` degrees of freedom.
bool fitsWithinNoise(double residualVariance, double noiseVariance, double dof) {
  return residualVariance <= noiseVariance * (1.0 + 3.0 * std::sqrt(2.0 / dof));
}
}  // namespace

int PredictedErrorRefinement::refine(const std::vector<Eigen::Vector3f>& offsets, int kStart,
                                     int kLow, int kTop, const RefinementFrame& frame,
                                     double sensorNoise) {
  kTop = std::min<int>(kTop, static_cast<int>(offsets.size()));
  kLow = std::max(kLow, 3);
  if (!(sensorNoise > 0.0) || kStart < kFewestForQuadric || kTop < kStart || kLow > kStart) {
    return kStart;
  }
  const double noiseVariance = sensorNoise * sensorNoise;
  const auto top = static_cast<std::size_t>(kTop);
  m_u.resize(top);
  m_v.resize(top);
  m_h.resize(top);
  for (std::size_t i = 0; i < top; ++i) {
    const Eigen::Vector3d d = offsets[i].cast<double>();
    m_u[i] = d.dot(frame.tangent1);
    m_v[i] = d.dot(frame.tangent2);
    m_h[i] = d.dot(frame.normal);
  }
  // Quadrics at k = kStart, 1.25 kStart, ... while they fit within the noise; the last that fits
  // says how far the model holds and gives the curvature.
  QuadricSums sums;
  QuadricSums trustedSums;
  Eigen::Matrix<double, kQuadricTerms, 1> quadric;
  int trusted = 0;
  for (int rung = kStart; rung <= kTop;) {
    sums.accumulate(m_u.data(), m_v.data(), m_h.data(), static_cast<int>(sums.n), rung);
    Eigen::Matrix<double, kQuadricTerms, 1> coefficients;
    double residualVariance = 0.0;
    if (!sums.fit(coefficients, residualVariance) ||
        !fitsWithinNoise(residualVariance, noiseVariance, sums.n - kQuadricTerms)) {
      break;
    }
    quadric = coefficients;
    trusted = rung;
    trustedSums = sums;
    if (rung == kTop) {
      break;
    }
    rung = std::min(kTop, std::max(rung + 1, static_cast<int>(std::lround(rung * kRungGrowth))));
  }
  if (trusted == 0) {
    return kStart;
  }
  if (!curvatureIsSignificant(trustedSums, quadric, noiseVariance)) {
    return trusted;  // flat within the noise up to `trusted`: the most points, the least noise
  }
  // The predicted squared angle error of the PCA normal of the k nearest, for every k up to the
  // trusted one: the tilt of a plane fitted to the quadric's curved part, plus the noise.
  const double qa = quadric[3], qb = quadric[4], qc = quadric[5];
  double su = 0.0, sv = 0.0, suu = 0.0, suv = 0.0, svv = 0.0, sq = 0.0, suq = 0.0, svq = 0.0;
  int best = kStart;
  double bestError = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= trusted; ++k) {
    const double a = m_u[static_cast<std::size_t>(k - 1)];
    const double b = m_v[static_cast<std::size_t>(k - 1)];
    const double q = (qa * a + qb * b) * a + qc * b * b;
    su += a;
    sv += b;
    suu += a * a;
    suv += a * b;
    svv += b * b;
    sq += q;
    suq += a * q;
    svq += b * q;
    if (k < kLow) {
      continue;
    }
    // Central moments times k^2 (one division per k instead of five).
    const double n = static_cast<double>(k);
    const double c00 = n * suu - su * su, c01 = n * suv - su * sv, c11 = n * svv - sv * sv;
    const double b0 = n * suq - su * sq, b1 = n * svq - sv * sq;
    const double det = c00 * c11 - c01 * c01;
    if (!(det > 0.0)) {
      continue;
    }
    const double inverse = 1.0 / det;
    const double tilt0 = (c11 * b0 - c01 * b1) * inverse;
    const double tilt1 = (c00 * b1 - c01 * b0) * inverse;
    // tr(C^-1) / k with C = c / k^2: tr(c^-1) k^2 / k = (c00 + c11) / det * k.
    const double error = tilt0 * tilt0 + tilt1 * tilt1 + noiseVariance * (c00 + c11) * inverse * n;
    if (error < bestError) {
      bestError = error;
      best = k;
    }
  }
  return best;
}

}  // namespace lidarscope::core
