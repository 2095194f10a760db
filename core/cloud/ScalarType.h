#pragma once
// The element types a point field can hold: exactly those PCD, PLY and LAS can store.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lidarscope::core {

enum class ScalarType : std::uint8_t {
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/// Bytes one element occupies.
std::size_t scalarSize(ScalarType type) noexcept;
bool isFloatingPoint(ScalarType type) noexcept;
/// True when value is an integer within type's range (always true for floating-point types).
bool fitsScalar(ScalarType type, double value) noexcept;
bool isSigned(ScalarType type) noexcept;
/// Short stable name used in file headers we write ("u8", "i32", "f64", ...).
std::string_view scalarName(ScalarType type) noexcept;
std::optional<ScalarType> scalarFromName(std::string_view name) noexcept;

/// Maps a C++ type to its ScalarType (compile-time).
template <typename T>
struct ScalarTypeOf;
#define LIDARSCOPE_SCALAR_OF(T, E)                     \
  template <>                                          \
  struct ScalarTypeOf<T> {                             \
    static constexpr ScalarType value = ScalarType::E; \
  };
LIDARSCOPE_SCALAR_OF(std::int8_t, Int8)
LIDARSCOPE_SCALAR_OF(std::uint8_t, UInt8)
LIDARSCOPE_SCALAR_OF(std::int16_t, Int16)
LIDARSCOPE_SCALAR_OF(std::uint16_t, UInt16)
LIDARSCOPE_SCALAR_OF(std::int32_t, Int32)
LIDARSCOPE_SCALAR_OF(std::uint32_t, UInt32)
LIDARSCOPE_SCALAR_OF(std::int64_t, Int64)
LIDARSCOPE_SCALAR_OF(std::uint64_t, UInt64)
LIDARSCOPE_SCALAR_OF(float, Float32)
LIDARSCOPE_SCALAR_OF(double, Float64)
#undef LIDARSCOPE_SCALAR_OF

/// Calls f(T{}) with the C++ type that matches `type`; the one switch every generic loop uses.
template <typename F>
decltype(auto) visitScalarType(ScalarType type, F&& f) {
  switch (type) {
    case ScalarType::Int8:
      return f(std::int8_t{});
    case ScalarType::UInt8:
      return f(std::uint8_t{});
    case ScalarType::Int16:
      return f(std::int16_t{});
    case ScalarType::UInt16:
      return f(std::uint16_t{});
    case ScalarType::Int32:
      return f(std::int32_t{});
    case ScalarType::UInt32:
      return f(std::uint32_t{});
    case ScalarType::Int64:
      return f(std::int64_t{});
    case ScalarType::UInt64:
      return f(std::uint64_t{});
    case ScalarType::Float32:
      return f(float{});
    case ScalarType::Float64:
      break;
  }
  return f(double{});
}

}  // namespace lidarscope::core
