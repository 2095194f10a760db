#pragma once
// The support-region range-search methods (algorithms.md §2), one list for the batch grid and the
// streaming engine, selectable by name.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lidarscope::core {

enum class SupportMethod {
  Direct,  ///< every cell of the k^3 cube, one hash probe each (Lalonde et al.'s baseline)
  /// Lalonde et al.'s default scan: voxels row by row along one user-chosen axis, each reusing the
  /// previous voxel's sums by swapping the slabs that left and entered
  DefaultScan,
  /// Lalonde et al.'s optimized scan: each voxel reuses the closest computed voxel along any axis
  OptimizedScan,
  Fast,  ///< LidarScope's: row prefix sums swept against neighbouring rows, no hashing
  /// LidarScope's streaming update: each changed voxel's moment change is added to the sums that
  /// contain it (exact in FixedMoments); streams only, a batch grid has nothing to update
  Incremental,
};

enum class ScanAxis { X = 0, Y = 1, Z = 2 };

/// "direct", "default-scan", "optimized-scan", "fast", "incremental".
std::string_view methodName(SupportMethod method) noexcept;
/// One line saying what the method does, for help texts and tool tips.
std::string_view methodSummary(SupportMethod method) noexcept;
/// The method a name (or the earlier names "default" and "optimized") gives; nullopt otherwise.
std::optional<SupportMethod> methodFromName(std::string_view name) noexcept;
/// methodFromName, throwing ParameterError that lists the choices; a batch computation
/// (streaming false) also refuses Incremental.
SupportMethod parseSupportMethod(std::string_view name, bool streaming);
/// The methods a batch grid runs (every one but Incremental), fastest first, or a stream runs.
std::vector<SupportMethod> supportMethods(bool streaming);
/// Their names, comma separated, for help texts and errors.
std::string supportMethodNames(bool streaming);

std::string_view axisName(ScanAxis axis) noexcept;
std::optional<ScanAxis> axisFromName(std::string_view name) noexcept;

}  // namespace lidarscope::core
