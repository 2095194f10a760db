#pragma once
// The support-region range-search methods (algorithms.md §2), selectable by name.

#include <optional>
#include <string>
#include <string_view>

namespace lidarscope::core {

enum class SupportMethod {
  Direct,         ///< every cell of the k^3 cube, one hash probe each
  DefaultScan,    ///< Lalonde et al.'s scan along one user-chosen axis, reusing the previous result
  OptimizedScan,  ///< Lalonde et al.'s scan reusing the closest previous result along any axis
  Fast            ///< LidarScope's: row prefix sums swept against neighbouring rows, no hashing
};

enum class ScanAxis { X = 0, Y = 1, Z = 2 };

std::string_view methodName(SupportMethod method) noexcept;
/// "direct", "default", "optimized", "fast"; nullopt otherwise.
std::optional<SupportMethod> methodFromName(std::string_view name) noexcept;
std::string_view axisName(ScanAxis axis) noexcept;
std::optional<ScanAxis> axisFromName(std::string_view name) noexcept;

}  // namespace lidarscope::core
