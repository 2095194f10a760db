#include "core/cloud/CloudSubset.h"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "core/common/Error.h"

namespace lidarscope::core {

PointCloud subsetOf(const PointCloud& cloud, const std::vector<std::uint32_t>& indices,
                    const std::vector<std::string>& fields) {
  PointCloud subset;
  subset.setOrigin(cloud.origin());
  const std::size_t n = indices.empty() ? cloud.size() : indices.size();
  subset.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t i = indices.empty() ? s : indices[s];
    subset.x()[s] = cloud.x()[i];
    subset.y()[s] = cloud.y()[i];
    subset.z()[s] = cloud.z()[i];
  }
  for (const std::string& name : fields) {
    const PointField* from = cloud.findField(name);
    if (from == nullptr) {
      throw ParameterError("the cloud has no '" + name + "' field");
    }
    double* to = subset.addField(name, ScalarType::Float64).data<double>();
    for (std::size_t s = 0; s < n; ++s) {
      to[s] = from->valueAsDouble(indices.empty() ? s : indices[s]);
    }
  }
  subset.sensorOrigin = cloud.sensorOrigin;
  return subset;
}

PointCloud gatherPoints(const PointCloud& cloud, const std::vector<std::uint32_t>& indices) {
  PointCloud out;
  out.setOrigin(cloud.origin());
  out.resize(indices.size());
  for (std::size_t s = 0; s < indices.size(); ++s) {
    out.x()[s] = cloud.x()[indices[s]];
    out.y()[s] = cloud.y()[indices[s]];
    out.z()[s] = cloud.z()[indices[s]];
  }
  std::vector<std::byte> scratch;
  for (const PointField& from : cloud.fields()) {
    PointField& to = out.addField(from.name(), from.type());
    const std::size_t size = from.elementSize();
    const std::byte* values = from.range(0, from.size(), scratch);
    std::byte* target = to.bytes();
    for (std::size_t s = 0; s < indices.size(); ++s) {
      std::memcpy(target + s * size, values + static_cast<std::size_t>(indices[s]) * size, size);
    }
  }
  out.markFieldsAsInput();
  out.sensorOrigin = cloud.sensorOrigin;
  out.quantization = cloud.quantization;
  out.las = cloud.las;
  return out;
}

std::vector<PointCloud> stripsOf(const PointCloud& cloud, std::size_t count,
                                 const std::vector<std::string>& fields) {
  if (count < 2 || cloud.size() < count) {
    throw ParameterError("cutting " + std::to_string(cloud.size()) + " points into " +
                         std::to_string(count) + " strips: at least two, each with points");
  }
  const auto [xLow, xHigh] = std::minmax_element(cloud.x().begin(), cloud.x().end());
  const auto [yLow, yHigh] = std::minmax_element(cloud.y().begin(), cloud.y().end());
  const auto& across = *xHigh - *xLow >= *yHigh - *yLow ? cloud.x() : cloud.y();
  std::vector<std::uint32_t> order(cloud.size());
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(),
                   [&across](std::uint32_t a, std::uint32_t b) { return across[a] < across[b]; });
  std::vector<PointCloud> strips;
  for (std::size_t s = 0; s < count; ++s) {
    std::vector<std::uint32_t> points(
        order.begin() + static_cast<std::ptrdiff_t>(s * order.size() / count),
        order.begin() + static_cast<std::ptrdiff_t>((s + 1) * order.size() / count));
    std::sort(points.begin(), points.end());  // the cloud's own order within a strip
    strips.push_back(subsetOf(cloud, points, fields));
  }
  return strips;
}

}  // namespace lidarscope::core
