#pragma once
// Generated clouds with known geometry. The generator is our own (SplitMix64 + Box-Muller), so
// the same seed gives the same cloud with any standard library.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::test {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : m_state(seed) {}
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Standard normal.
  double normal();

 private:
  std::uint64_t m_state;
  bool m_hasSpare = false;
  double m_spare = 0.0;
};

/// Points on the segment [-L/2, L/2] along x with Gaussian noise sigma on y and z.
core::PointCloud noisySegment(std::size_t count, double length, double sigma, std::uint64_t seed);
/// Points uniform on the unit square in z = 0 with noise sigma on z.
core::PointCloud noisySquare(std::size_t count, double sigma, std::uint64_t seed);
/// Points uniform in a ball of radius R.
core::PointCloud uniformBall(std::size_t count, double radius, std::uint64_t seed);
/// Flat ground: width x depth metres at z ~ 0 with noise sigma.
core::PointCloud flatGround(std::size_t count, double width, double depth, double sigma,
                            std::uint64_t seed);
namespace street {
/// What each point of a street is.
enum Truth : std::uint8_t { Ground, Pole, Wire, Trunk, Branch, Leaves, FacadeWall };

struct Scene {
  core::PointCloud cloud;
  std::vector<std::uint8_t> truth;  ///< per point, a Truth
};

/// Ground 40 x 24 m; two poles (0.15 m radius, 7 m, the second's middle hidden) 24 m apart with
/// a wire between them sagging 0.5 m at 6.5 m; a tree beside the wire's middle: a trunk (0.2 m
/// radius, 4 m), a crown of leaves from 3.5 to 8 m, and branches through the crown; a facade
/// 20 m long at y = 20 m. About 110,000 points.
Scene withTree();
}  // namespace street

/// Adds one field of every scalar type with varied values (round-trip tests).
void addEveryFieldType(core::PointCloud& cloud, std::uint64_t seed);

}  // namespace lidarscope::test
