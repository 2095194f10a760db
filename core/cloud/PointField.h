#pragma once
// One named per-point attribute column (intensity, label, a feature, ...), typed as on disk.

#include <cstddef>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cloud/ScalarType.h"
#include "core/common/HugePages.h"

namespace lidarscope::core {

/// Where a computed field's values come from (a per-voxel feature looked up per point, say).
class FieldSource {
 public:
  virtual ~FieldSource() = default;
  /// Writes the elements [first, first + count) to out (the field's type, packed). Called from
  /// any thread at once.
  virtual void fill(std::size_t first, std::size_t count, std::byte* out) const = 0;
};

/// A typed column stored as raw bytes, so readers and writers move it with memcpy and keep the
/// file's type. Typed access checks the type and throws std::logic_error on a mismatch.
///
/// A computed field holds no column, only its source: the feature fields of a big cloud cost the
/// per-voxel records they come from, not a column each. Writers read every field in
/// ranges (range()), which fills a computed one chunk by chunk; column access (bytes(), data(),
/// resize) throws std::logic_error on it until materialize() makes it a column.
class PointField {
 public:
  PointField(std::string name, ScalarType type, std::size_t size = 0);
  /// A computed field of `size` elements whose values `source` gives.
  static PointField computed(std::string name, ScalarType type, std::size_t size,
                             std::shared_ptr<const FieldSource> source);

  const std::string& name() const noexcept { return m_name; }
  ScalarType type() const noexcept { return m_type; }
  std::size_t size() const noexcept {
    return m_source ? m_computedSize : m_bytes.size() / scalarSize(m_type);
  }
  std::size_t elementSize() const noexcept { return scalarSize(m_type); }
  bool isComputed() const noexcept { return m_source != nullptr; }

  void resize(std::size_t size) {
    requireColumn();
    resizeHuge(m_bytes, size * elementSize());
  }
  void reserve(std::size_t size) {
    requireColumn();
    reserveHuge(m_bytes, size * elementSize());
  }

  std::byte* bytes() {
    requireColumn();
    return m_bytes.data();
  }
  const std::byte* bytes() const {
    requireColumn();
    return m_bytes.data();
  }
  /// The elements [first, first + count) as packed bytes: in the column, or filled into scratch
  /// for a computed field (valid until scratch changes).
  const std::byte* range(std::size_t first, std::size_t count,
                         std::vector<std::byte>& scratch) const;
  /// Makes a computed field a column (its values filled once); a column stays as it is.
  void materialize();

  template <typename T>
  T* data() {
    requireType<T>();
    return reinterpret_cast<T*>(bytes());
  }
  template <typename T>
  const T* data() const {
    requireType<T>();
    return reinterpret_cast<const T*>(bytes());
  }

  /// Any element as double (exact for every type but 64-bit integers above 2^53).
  double valueAsDouble(std::size_t index) const;
  /// Stores value converted to the field's type (saturating for integers).
  void setFromDouble(std::size_t index, double value);

  /// Keeps the elements whose keep[i] is non-zero, in order.
  void compact(const std::vector<unsigned char>& keep);

  /// Same name, type and values (a computed field equals the column it would materialize to).
  bool operator==(const PointField& other) const;
  bool operator!=(const PointField& other) const { return !(*this == other); }

 private:
  template <typename T>
  void requireType() const {
    if (ScalarTypeOf<T>::value != m_type) {
      throw std::logic_error("field '" + m_name + "' is " + std::string(scalarName(m_type)) +
                             ", accessed as " + std::string(scalarName(ScalarTypeOf<T>::value)));
    }
  }

  void requireColumn() const {
    if (m_source) {
      throw std::logic_error("field '" + m_name +
                             "' is computed: read it with range() or materialize() it");
    }
  }

  std::string m_name;
  ScalarType m_type;
  std::shared_ptr<const FieldSource> m_source;  ///< set for a computed field
  std::size_t m_computedSize = 0;
  std::vector<std::byte, HugePageAllocator<std::byte>>
      m_bytes;  // the column, in 2 MB pages when large
};

}  // namespace lidarscope::core
