#pragma once
// Mitra, Nguyen and Guibas (2004): the support radius that minimises a bound on the normal error
// of a PCA fit to a noisy, curved, sampled surface (algorithms.md §4). Pure formulas, no data.

namespace lidarscope::core {

/// Constants of the bound. sigma_n is the sensor noise (m), eps the failure probability; c1 and c2
/// are the constants of Mitra et al.'s analysis, left as parameters. c1 = 10 is calibrated on one
/// synthetic set (a 0.5 m cylinder, 100 points/m^2, 2 cm noise: mean normal error 4.2 deg at
/// c1 = 1, 3.9 at 10, before the refinement by predicted error existed) and checked on the others
/// (docs/benchmarks.md): the bound's bias term kappa r is a worst case, so unit constants choose
/// radii about half the best ones. With the refinement on top, c1 matters much less.
struct MitraConstants {
  double sensorNoise = 0.01;
  double epsilon = 0.1;
  double c1 = 10.0;
  double c2 = 1.0;
};

/// The error bound B(r) = kappa r + (c1 sigma_n / sqrt(eps rho) + c2 sigma_n^2) / (2 r^2) for
/// curvature kappa (1/m) and surface density rho (points/m^2).
double mitraErrorBound(double radius, double curvature, double density,
                       const MitraConstants& constants);

/// r* = [(c1 sigma_n / sqrt(eps rho) + c2 sigma_n^2) / kappa]^(1/3), the minimiser of the bound.
/// Returns 0 when sigma_n = 0 (no noise: the smallest neighbourhood is best) and +infinity when
/// kappa = 0 (a flat surface: the largest is best); callers clamp to their k range.
double mitraOptimalRadius(double curvature, double density, const MitraConstants& constants);

}  // namespace lidarscope::core
