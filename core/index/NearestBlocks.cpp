#include "core/index/NearestBlocks.h"

#include <algorithm>
#include <cmath>
#include <cstring>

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
  const auto last = static_cast<std::uint32_t>(std::min<std::size_t>(index.size(), std::size_t{position} + kBlockPoints));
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

bool NearestBlocks::nearest(const PointIndex& index, std::uint32_t position, std::size_t k, float reach,
                            std::vector<std::uint32_t>& positions, std::vector<float>& squaredDistances) {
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
      std::uint32_t bits = 0;
      std::memcpy(&bits, &m_distance[i], sizeof bits);  // non-negative floats order like their bits
      m_keys[kept] = (static_cast<std::uint64_t>(bits) << 32) | m_candidates[i];
      kept += m_distance[i] <= rhoSquared ? 1 : 0;  // branch-free: the test is a coin toss
    }
    return kept;
  };
  const float tight = std::min(ball, kTightReach * reach);
  std::size_t kept = collect(tight * tight);
  if (kept < k && tight < ball) {
    kept = collect(ballSquared);
  }
  if (kept < k) {
    return false;
  }
  m_keys.resize(kept);
  const auto kth = m_keys.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(m_keys.begin(), kth - 1, m_keys.end());
  std::sort(m_keys.begin(), kth);
  positions.resize(k);
  squaredDistances.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    const auto bits = static_cast<std::uint32_t>(m_keys[i] >> 32);
    std::memcpy(&squaredDistances[i], &bits, sizeof bits);
    positions[i] = static_cast<std::uint32_t>(m_keys[i] & 0xFFFFFFFFU);
  }
  return true;
}

}  // namespace lidarscope::core
