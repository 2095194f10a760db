#include "tests/support/SyntheticClouds.h"

#include <cmath>

namespace lidarscope::test {

std::uint64_t Rng::next() {
  std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::normal() {
  if (m_hasSpare) {
    m_hasSpare = false;
    return m_spare;
  }
  double u = 0;
  do {
    u = uniform();
  } while (u <= 0.0);
  const double v = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u));
  m_spare = radius * std::sin(2.0 * M_PI * v);
  m_hasSpare = true;
  return radius * std::cos(2.0 * M_PI * v);
}

namespace {
core::PointCloud fromGenerator(std::size_t count, std::uint64_t seed,
                               Eigen::Vector3d (*make)(Rng&, const double*), const double* args) {
  core::PointCloud cloud;
  cloud.resize(count);
  Rng rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    cloud.setWorldPoint(i, make(rng, args));
  }
  return cloud;
}
}  // namespace

core::PointCloud noisySegment(std::size_t count, double length, double sigma, std::uint64_t seed) {
  const double args[2] = {length, sigma};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        return Eigen::Vector3d(rng.uniform(-a[0] / 2, a[0] / 2), a[1] * rng.normal(),
                               a[1] * rng.normal());
      },
      args);
}

core::PointCloud noisySquare(std::size_t count, double sigma, std::uint64_t seed) {
  const double args[1] = {sigma};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        return Eigen::Vector3d(rng.uniform(), rng.uniform(), a[0] * rng.normal());
      },
      args);
}

core::PointCloud uniformBall(std::size_t count, double radius, std::uint64_t seed) {
  const double args[1] = {radius};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        Eigen::Vector3d p;
        do {
          p = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        } while (p.squaredNorm() > 1.0);
        return Eigen::Vector3d(a[0] * p);
      },
      args);
}

core::PointCloud flatGround(std::size_t count, double width, double depth, double sigma,
                            std::uint64_t seed) {
  const double args[3] = {width, depth, sigma};
  return fromGenerator(
      count, seed,
      [](Rng& rng, const double* a) {
        return Eigen::Vector3d(rng.uniform(0, a[0]), rng.uniform(0, a[1]), a[2] * rng.normal());
      },
      args);
}

void addEveryFieldType(core::PointCloud& cloud, std::uint64_t seed) {
  using core::ScalarType;
  Rng rng(seed);
  const std::pair<const char*, ScalarType> kinds[] = {
      {"f_i8", ScalarType::Int8},         {"f_u8", ScalarType::UInt8},
      {"f_i16", ScalarType::Int16},       {"f_u16", ScalarType::UInt16},
      {"f_i32", ScalarType::Int32},       {"label", ScalarType::UInt32},
      {"f_i64", ScalarType::Int64},       {"f_u64", ScalarType::UInt64},
      {"intensity", ScalarType::Float32}, {"time", ScalarType::Float64},
  };
  for (const auto& [name, type] : kinds) {
    core::PointField& field = cloud.addField(name, type);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      std::uint64_t bits = rng.next();
      core::visitScalarType(type, [&](auto tag) {
        using T = decltype(tag);
        T value;
        if constexpr (std::is_floating_point_v<T>) {
          value = static_cast<T>(rng.normal() * 1000.0);
        } else if constexpr (sizeof(T) == 8) {
          // Keep 64-bit integers below 2^53 so formats that go through double stay exact.
          value = static_cast<T>(bits >> 12);
        } else {
          std::memcpy(&value, &bits, sizeof(T));
        }
        std::memcpy(field.bytes() + i * sizeof(T), &value, sizeof(T));
      });
    }
  }
}

namespace street {

Scene withTree() {
  Rng rng(9);
  Scene scene;
  const auto add = [&](double x, double y, double z, Truth truth) {
    scene.cloud.resize(scene.cloud.size() + 1);
    scene.cloud.setWorldPoint(scene.cloud.size() - 1, {x, y, z});
    scene.truth.push_back(truth);
  };
  for (int p = 0; p < 60000; ++p) {
    add(rng.uniform(0.0, 40.0), rng.uniform(0.0, 24.0), 0.01 * rng.normal(), Ground);
  }
  for (const double x : {8.0, 32.0}) {
    for (int p = 0; p < 2500; ++p) {
      const double angle = rng.uniform(0.0, 2.0 * M_PI);
      const double z = rng.uniform(0.0, 7.0);
      if (x > 30.0 && z > 2.0 && z < 2.8) {
        continue;  // a sign hides the second pole's middle: two pieces, one pole
      }
      add(x + 0.15 * std::cos(angle), 6.0 + 0.15 * std::sin(angle), z, Pole);
    }
  }
  for (int p = 0; p < 3000; ++p) {
    const double s = rng.uniform(-12.0, 12.0);
    add(20.0 + s, 6.0 + 0.005 * rng.normal(), 6.5 + 0.5 * (s / 12.0) * (s / 12.0), Wire);
  }
  const double tx = 20.0;
  const double ty = 10.0;
  for (int p = 0; p < 2500; ++p) {
    const double angle = rng.uniform(0.0, 2.0 * M_PI);
    add(tx + 0.2 * std::cos(angle), ty + 0.2 * std::sin(angle), rng.uniform(0.0, 4.0), Trunk);
  }
  for (int p = 0; p < 12000; ++p) {
    const Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    const double r = 2.5 * std::cbrt(rng.uniform());
    const Eigen::Vector3d at = Eigen::Vector3d(tx, ty, 6.0) + r * d.normalized();
    add(at.x(), at.y(), at.z(), Leaves);
  }
  for (int branch = 0; branch < 4; ++branch) {
    const double angle = branch * M_PI / 2.0 + 0.3;
    for (int p = 0; p < 600; ++p) {
      const double t = rng.uniform(0.3, 3.0);
      add(tx + t * std::cos(angle), ty + t * std::sin(angle), 4.0 + 0.25 * t + 0.01 * rng.normal(),
          Branch);
    }
  }
  for (int p = 0; p < 20000; ++p) {
    add(rng.uniform(10.0, 30.0), 20.0 + 0.01 * rng.normal(), rng.uniform(0.0, 6.0), FacadeWall);
  }
  return scene;
}

}  // namespace street

}  // namespace lidarscope::test
