#pragma once
// Little-endian values at unaligned addresses, as every binary format here stores them (the
// host is little-endian x86-64 / arm64; memcpy compiles to one move).

#include <cstring>
#include <vector>

namespace lidarscope::core::io {

template <typename T>
inline T loadLittle(const unsigned char* at) noexcept {
  T value;
  std::memcpy(&value, at, sizeof(T));
  return value;
}

template <typename T>
inline void storeLittle(unsigned char* at, T value) noexcept {
  std::memcpy(at, &value, sizeof(T));
}

template <typename T>
inline void storeLittle(std::vector<unsigned char>& out, T value) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

}  // namespace lidarscope::core::io
