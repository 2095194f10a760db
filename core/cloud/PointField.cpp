#include "core/cloud/PointField.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lidarscope::core {

PointField::PointField(std::string name, ScalarType type, std::size_t size)
    : m_name(std::move(name)), m_type(type) {
  resizeHuge(m_bytes, size * scalarSize(type));
}

PointField PointField::computed(std::string name, ScalarType type, std::size_t size,
                                std::shared_ptr<const FieldSource> source) {
  if (!source) {
    throw std::logic_error("computed field '" + name + "' needs a source");
  }
  PointField field(std::move(name), type);
  field.m_source = std::move(source);
  field.m_computedSize = size;
  return field;
}

const std::byte* PointField::range(std::size_t first, std::size_t count,
                                   std::vector<std::byte>& scratch) const {
  if (!m_source) {
    return m_bytes.data() + first * elementSize();
  }
  scratch.resize(std::max<std::size_t>(count, 1) * elementSize());
  m_source->fill(first, count, scratch.data());
  return scratch.data();
}

void PointField::materialize() {
  if (!m_source) {
    return;
  }
  std::vector<std::byte, HugePageAllocator<std::byte>> column;
  resizeHuge(column, m_computedSize * elementSize());
  // Chunk by chunk, as the writers read it: a source may be tuned to ranges of that size.
  constexpr std::size_t kChunk = 1 << 16;
  for (std::size_t first = 0; first < m_computedSize; first += kChunk) {
    m_source->fill(first, std::min(kChunk, m_computedSize - first),
                   column.data() + first * elementSize());
  }
  m_bytes = std::move(column);
  m_source.reset();
  m_computedSize = 0;
}

bool PointField::operator==(const PointField& other) const {
  if (m_name != other.m_name || m_type != other.m_type || size() != other.size()) {
    return false;
  }
  if (!m_source && !other.m_source) {
    return m_bytes == other.m_bytes;
  }
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<std::byte> mine;
  std::vector<std::byte> theirs;
  for (std::size_t first = 0; first < size(); first += kChunk) {
    const std::size_t count = std::min(kChunk, size() - first);
    if (std::memcmp(range(first, count, mine), other.range(first, count, theirs),
                    count * elementSize()) != 0) {
      return false;
    }
  }
  return true;
}

double PointField::valueAsDouble(std::size_t index) const {
  std::vector<std::byte> scratch;
  const std::byte* element =
      m_source ? range(index, 1, scratch) : m_bytes.data() + index * elementSize();
  return visitScalarType(m_type, [&](auto tag) {
    using T = decltype(tag);
    T value;
    std::memcpy(&value, element, sizeof(T));
    return static_cast<double>(value);
  });
}

void PointField::setFromDouble(std::size_t index, double value) {
  requireColumn();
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
  materialize();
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
