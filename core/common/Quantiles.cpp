#include "core/common/Quantiles.h"

#include <algorithm>

namespace lidarscope::core {

Quantiles quantiles(std::vector<double>& values) {
  Quantiles q;
  if (values.empty()) {
    return q;
  }
  const auto at = [&values](double fraction) {
    const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                     values.end());
    return values[index];
  };
  q.median = at(0.5);
  q.p90 = at(0.9);
  return q;
}

}  // namespace lidarscope::core
