#include "core/cloud/PointField.h"

#include <cmath>
#include <limits>

namespace lidarscope::core {

PointField::PointField(std::string name, ScalarType type, std::size_t size)
    : m_name(std::move(name)), m_type(type) {
  resizeHuge(m_bytes, size * scalarSize(type));
}

double PointField::valueAsDouble(std::size_t index) const {
  return visitScalarType(m_type, [&](auto tag) {
    using T = decltype(tag);
    T value;
    std::memcpy(&value, m_bytes.data() + index * sizeof(T), sizeof(T));
    return static_cast<double>(value);
  });
}

void PointField::setFromDouble(std::size_t index, double value) {
  visitScalarType(m_type, [&](auto tag) {
    using T = decltype(tag);
    T converted;
    if constexpr (std::is_floating_point_v<T>) {
      converted = static_cast<T>(value);
    } else {
      // Saturate instead of invoking undefined behaviour on out-of-range conversions.
      const double low = static_cast<double>(std::numeric_limits<T>::lowest());
      const double high = static_cast<double>(std::numeric_limits<T>::max());
      if (std::isnan(value)) {
        converted = 0;
      } else if (value <= low) {
        converted = std::numeric_limits<T>::lowest();
      } else if (value >= high) {
        converted = std::numeric_limits<T>::max();
      } else {
        converted = static_cast<T>(std::round(value));
      }
    }
    std::memcpy(m_bytes.data() + index * sizeof(T), &converted, sizeof(T));
  });
}

void PointField::compact(const std::vector<unsigned char>& keep) {
  const std::size_t width = elementSize();
  std::size_t out = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i] != 0) {
      if (out != i) {
        std::memcpy(m_bytes.data() + out * width, m_bytes.data() + i * width, width);
      }
      ++out;
    }
  }
  m_bytes.resize(out * width);
}

}  // namespace lidarscope::core
