#include "core/index/NearestBlocks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/index/DistanceKey.h"

namespace lidarscope::core {

namespace {
constexpr std::uint32_t kBlockPoints = 32;
// The gather reaches this many typical k-th distances beyond the block's extent: more means
// fewer fallbacks to the tree, and more candidates to measure for every point.
constexpr float kReachMargin = 1.3F;
// A point's candidates are first cut at this many typical k-th distances.
constexpr float kTightReach = 1.1F;
}  // namespace

void NearestBlocks::gatherBlock(const PointIndex& index, std::uint32_t position, float reach) {
  // Consecutive points while they stay within `reach` of the first (the Morton curve jumps at
  // cell borders; a block across a jump would need a far larger gather).
  const Eigen::Vector3f first = index.sortedPoint(position);
  const auto last = static_cast<std::uint32_t>(
      std::min<std::size_t>(index.size(), std::size_t{position} + kBlockPoints));
  Eigen::Vector3f low = first;
  Eigen::Vector3f high = first;
  std::uint32_t end = position + 1;
  for (; end < last; ++end) {
    const Eigen::Vector3f p = index.sortedPoint(end);
    if ((p - first).squaredNorm() > reach * reach) {
      break;
    }
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  m_index = &index;
  m_begin = position;
  m_end = end;
  m_centre = 0.5F * (low + high);
  m_radius = 0.5F * (high - low).norm() + kReachMargin * reach;
  index.radiusSorted(m_centre, m_radius, m_candidates);
  const std::size_t count = m_candidates.size();
  m_x.resize(count);
  m_y.resize(count);
  m_z.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3f p = index.sortedPoint(m_candidates[i]);
    m_x[i] = p.x();
    m_y[i] = p.y();
    m_z[i] = p.z();
  }
}

void NearestBlocks::sortKeys(float rhoSquared) {
  // A counting pass on the squared distance (about one key per bucket: on a surface, d^2 is
  // uniform up to rho^2), then insertion sort of the nearly sorted result by the whole key.
  // Several times faster than std::sort on a few hundred keys.
  const std::size_t count = m_keys.size();
  const std::size_t buckets = std::clamp<std::size_t>(count, 16, 1024);
  const float scale =
      static_cast<float>(buckets) / std::max(rhoSquared, std::numeric_limits<float>::min());
  m_bucketStart.assign(buckets + 1, 0);
  m_bucketOf.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const float distance = keyDistance(m_keys[i]);
    const auto bucket = std::min(buckets - 1, static_cast<std::size_t>(distance * scale));
    m_bucketOf[i] = static_cast<std::uint32_t>(bucket);
    ++m_bucketStart[bucket + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    m_bucketStart[b + 1] += m_bucketStart[b];
  }
  m_sorted.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    m_sorted[m_bucketStart[m_bucketOf[i]]++] = m_keys[i];
  }
  for (std::size_t i = 1; i < count; ++i) {
    const std::uint64_t key = m_sorted[i];
    std::size_t j = i;
    for (; j > 0 && m_sorted[j - 1] > key; --j) {
      m_sorted[j] = m_sorted[j - 1];
    }
    m_sorted[j] = key;
  }
  m_keys.swap(m_sorted);
}

bool NearestBlocks::nearest(const PointIndex& index, std::uint32_t position, std::size_t k,
                            float reach, std::vector<std::uint32_t>& positions,
                            std::vector<float>& squaredDistances) {
  if (k == 0 || !(reach > 0.0F) || !std::isfinite(reach)) {
    return false;
  }
  if (m_index != &index || position < m_begin || position >= m_end) {
    gatherBlock(index, position, reach);
  }
  const Eigen::Vector3f query = index.sortedPoint(position);
  // Every point within `ball` of the query lies within m_radius of the centre, so it is a
  // candidate; a relative 1e-5 keeps float rounding of the two distances on the safe side.
  const float ball = (m_radius - (query - m_centre).norm()) * (1.0F - 1e-5F);
  if (!(ball > 0.0F)) {
    return false;
  }
  const float ballSquared = ball * ball;
  const std::size_t count = m_candidates.size();
  m_distance.resize(count);
  const float qx = query.x(), qy = query.y(), qz = query.z();
  for (std::size_t i = 0; i < count; ++i) {
    const float dx = qx - m_x[i];
    const float dy = qy - m_y[i];
    const float dz = qz - m_z[i];
    m_distance[i] = dx * dx + dy * dy + dz * dz;  // nanoflann's L2_Simple order
  }
  // Keep the candidates within a radius rho <= ball: when at least k are, the k nearest are the k
  // nearest of those (anything nearer lies within rho too). A rho just past the expected k-th
  // distance leaves few more than k to select from; the whole ball is the second try.
  m_keys.resize(count);
  const auto collect = [&](float rhoSquared) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < count; ++i) {
      m_keys[kept] = distanceKey(m_distance[i], m_candidates[i]);
      kept += m_distance[i] <= rhoSquared ? 1 : 0;  // branch-free: the test is a coin toss
    }
    return kept;
  };
  const float tight = std::min(ball, kTightReach * reach);
  float rhoSquared = tight * tight;
  std::size_t kept = collect(rhoSquared);
  if (kept < k && tight < ball) {
    rhoSquared = ballSquared;
    kept = collect(rhoSquared);
  }
  if (kept < k) {
    return false;
  }
  m_keys.resize(kept);
  sortKeys(rhoSquared);
  unpackDistanceKeys(m_keys, k, positions, squaredDistances);
  return true;
}

}  // namespace lidarscope::core
