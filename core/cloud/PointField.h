#pragma once
// One named per-point attribute column (intensity, label, a feature, ...), typed as on disk.

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cloud/ScalarType.h"
#include "core/common/HugePages.h"

namespace lidarscope::core {

/// A typed column stored as raw bytes, so readers and writers move it with memcpy and keep the
/// file's type. Typed access checks the type and throws std::logic_error on a mismatch.
class PointField {
 public:
  PointField(std::string name, ScalarType type, std::size_t size = 0);

  const std::string& name() const noexcept { return m_name; }
  ScalarType type() const noexcept { return m_type; }
  std::size_t size() const noexcept { return m_bytes.size() / scalarSize(m_type); }
  std::size_t elementSize() const noexcept { return scalarSize(m_type); }

  void resize(std::size_t size) { resizeHuge(m_bytes, size * elementSize()); }
  void reserve(std::size_t size) { reserveHuge(m_bytes, size * elementSize()); }

  std::byte* bytes() noexcept { return m_bytes.data(); }
  const std::byte* bytes() const noexcept { return m_bytes.data(); }

  template <typename T>
  T* data() {
    requireType<T>();
    return reinterpret_cast<T*>(m_bytes.data());
  }
  template <typename T>
  const T* data() const {
    requireType<T>();
    return reinterpret_cast<const T*>(m_bytes.data());
  }

  /// Any element as double (exact for every type but 64-bit integers above 2^53).
  double valueAsDouble(std::size_t index) const;
  /// Stores value converted to the field's type (saturating for integers).
  void setFromDouble(std::size_t index, double value);

  /// Keeps the elements whose keep[i] is non-zero, in order.
  void compact(const std::vector<unsigned char>& keep);

  bool operator==(const PointField& other) const {
    return m_name == other.m_name && m_type == other.m_type && m_bytes == other.m_bytes;
  }
  bool operator!=(const PointField& other) const { return !(*this == other); }

 private:
  template <typename T>
  void requireType() const {
    if (ScalarTypeOf<T>::value != m_type) {
      throw std::logic_error("field '" + m_name + "' is " + std::string(scalarName(m_type)) +
                             ", accessed as " + std::string(scalarName(ScalarTypeOf<T>::value)));
    }
  }

  std::string m_name;
  ScalarType m_type;
  std::vector<std::byte, HugePageAllocator<std::byte>>
      m_bytes;  // the column, in 2 MB pages when large
};

}  // namespace lidarscope::core
