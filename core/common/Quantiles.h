#pragma once
// Median and 90th percentile of a sample, the two figures the analyses report.

#include <vector>

namespace lidarscope::core {

struct Quantiles {
  double median = 0.0;
  double p90 = 0.0;
};

/// The value at rank floor(q (n - 1)) for q = 0.5 and 0.9 (reorders `values`; zeros when empty).
Quantiles quantiles(std::vector<double>& values);

}  // namespace lidarscope::core
