#pragma once
// The median of the last five values, kept by insertion (LASzip's predictor of a coordinate's
// next difference). Alternately drops the smallest and the largest value, as the format defines.

#include <algorithm>
#include <cstdint>

namespace lidarscope::core::io::laz {

class StreamingMedian5 {
 public:
  void reset() noexcept {
    for (auto& v : m_values) {
      v = 0;
    }
    m_high = true;
  }
  std::int32_t median() const noexcept { return m_values[2]; }
  /// Inserts v, dropping the largest value (in "high" turn) or the smallest: LASzip's rule,
  /// written as min/max selects, since which way each comparison goes is data.
  void add(std::int32_t v) noexcept {
    std::int32_t* s = m_values;
    const bool high = m_high;
    // The sorted four that stay (all but the largest, or all but the smallest), then v in them.
    const std::int32_t u0 = high ? s[0] : s[1];
    const std::int32_t u1 = high ? s[1] : s[2];
    const std::int32_t u2 = high ? s[2] : s[3];
    const std::int32_t u3 = high ? s[3] : s[4];
    m_high = high ? v < s[2] : !(s[2] < v);
    s[0] = std::min(u0, v);
    s[1] = std::max(u0, std::min(u1, v));
    s[2] = std::max(u1, std::min(u2, v));
    s[3] = std::max(u2, std::min(u3, v));
    s[4] = std::max(u3, v);
  }

 private:
  std::int32_t m_values[5] = {0, 0, 0, 0, 0};
  bool m_high = true;
};

}  // namespace lidarscope::core::io::laz
