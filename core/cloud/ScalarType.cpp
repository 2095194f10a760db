#include "core/cloud/ScalarType.h"

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace lidarscope::core {

namespace {
constexpr std::array<std::pair<ScalarType, std::string_view>, 10> kNames{{
    {ScalarType::Int8, "i8"},
    {ScalarType::UInt8, "u8"},
    {ScalarType::Int16, "i16"},
    {ScalarType::UInt16, "u16"},
    {ScalarType::Int32, "i32"},
    {ScalarType::UInt32, "u32"},
    {ScalarType::Int64, "i64"},
    {ScalarType::UInt64, "u64"},
    {ScalarType::Float32, "f32"},
    {ScalarType::Float64, "f64"},
}};
}  // namespace

std::size_t scalarSize(ScalarType type) noexcept {
  return visitScalarType(type, [](auto value) { return sizeof(value); });
}

bool isFloatingPoint(ScalarType type) noexcept {
  return type == ScalarType::Float32 || type == ScalarType::Float64;
}

bool isSigned(ScalarType type) noexcept {
  return visitScalarType(type, [](auto value) { return std::is_signed_v<decltype(value)>; });
}

std::string_view scalarName(ScalarType type) noexcept {
  for (const auto& [candidate, name] : kNames) {
    if (candidate == type) {
      return name;
    }
  }
  return "?";
}

std::optional<ScalarType> scalarFromName(std::string_view name) noexcept {
  for (const auto& [type, candidate] : kNames) {
    if (candidate == name) {
      return type;
    }
  }
  return std::nullopt;
}

bool fitsScalar(ScalarType type, double value) noexcept {
  return visitScalarType(type, [value](auto tag) {
    using T = decltype(tag);
    if constexpr (std::is_floating_point_v<T>) {
      return true;
    } else {
      return value == std::floor(value) &&
             value >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
             value <= static_cast<double>(std::numeric_limits<T>::max());
    }
  });
}

}  // namespace lidarscope::core
