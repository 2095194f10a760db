#pragma once
// A computed field whose point p reads values[index[p]]: per-voxel results (classes,
// confidences, components) shown and written per point without a column each. Both vectors are
// shared, not copied, so the field stays valid for as long as a cloud keeps it.

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/cloud/PointField.h"

namespace lidarscope::core {

template <typename T>
class GatherSource final : public FieldSource {
 public:
  GatherSource(std::shared_ptr<const std::vector<T>> values,
               std::shared_ptr<const std::vector<std::uint32_t>> index)
      : m_values(std::move(values)), m_index(std::move(index)) {}
  void fill(std::size_t first, std::size_t count, std::byte* out) const override {
    const std::vector<T>& values = *m_values;
    const std::uint32_t* index = m_index->data() + first;
    for (std::size_t k = 0; k < count; ++k) {
      std::memcpy(out + k * sizeof(T), &values[index[k]], sizeof(T));
    }
  }

 private:
  std::shared_ptr<const std::vector<T>> m_values;
  std::shared_ptr<const std::vector<std::uint32_t>> m_index;
};

template <typename T>
PointField gatheredField(std::string name, std::shared_ptr<const std::vector<T>> values,
                         std::shared_ptr<const std::vector<std::uint32_t>> index) {
  const std::size_t size = index->size();
  return PointField::computed(
      std::move(name), ScalarTypeOf<T>::value, size,
      std::make_shared<GatherSource<T>>(std::move(values), std::move(index)));
}

}  // namespace lidarscope::core
