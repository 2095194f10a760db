#include "core/support/SupportMethod.h"

#include "core/common/Error.h"

namespace lidarscope::core {

std::string_view methodName(SupportMethod method) noexcept {
  switch (method) {
    case SupportMethod::Direct:
      return "direct";
    case SupportMethod::DefaultScan:
      return "default-scan";
    case SupportMethod::OptimizedScan:
      return "optimized-scan";
    case SupportMethod::Fast:
      return "fast";
    case SupportMethod::Incremental:
      return "incremental";
  }
  return "?";
}

std::string_view methodSummary(SupportMethod method) noexcept {
  switch (method) {
    case SupportMethod::Direct:
      return "every cell of each voxel's cube";
    case SupportMethod::DefaultScan:
      return "Lalonde et al.'s scan: each voxel moves the previous one's sums along the scan axis";
    case SupportMethod::OptimizedScan:
      return "Lalonde et al.'s scan reusing the nearest computed voxel along any axis";
    case SupportMethod::Fast:
      return "row prefix sums swept against the neighbouring rows";
    case SupportMethod::Incremental:
      return "each changed voxel's moments added to the sums that contain it (streams only)";
  }
  return "";
}

std::optional<SupportMethod> methodFromName(std::string_view name) noexcept {
  // The earlier names stay accepted: scripts, saved window settings and papers' readers use them.
  if (name == "default") {
    return SupportMethod::DefaultScan;
  }
  if (name == "optimized") {
    return SupportMethod::OptimizedScan;
  }
  for (auto method : supportMethods(true)) {
    if (methodName(method) == name) {
      return method;
    }
  }
  return std::nullopt;
}

SupportMethod parseSupportMethod(std::string_view name, bool streaming) {
  const auto method = methodFromName(name);
  if (!method) {
    throw ParameterError("unknown support method '" + std::string(name) + "' (" +
                         supportMethodNames(streaming) + ")");
  }
  if (*method == SupportMethod::Incremental && !streaming) {
    throw ParameterError("support method 'incremental' updates a stream's sums: playback only (" +
                         supportMethodNames(false) + " compute a whole grid)");
  }
  return *method;
}

std::vector<SupportMethod> supportMethods(bool streaming) {
  if (streaming) {
    return {SupportMethod::Incremental, SupportMethod::Fast, SupportMethod::Direct,
            SupportMethod::DefaultScan, SupportMethod::OptimizedScan};
  }
  return {SupportMethod::Fast, SupportMethod::Direct, SupportMethod::DefaultScan,
          SupportMethod::OptimizedScan};
}

std::string supportMethodNames(bool streaming) {
  std::string names;
  for (auto method : supportMethods(streaming)) {
    names += (names.empty() ? "" : ", ") + std::string(methodName(method));
  }
  return names;
}

std::string_view axisName(ScanAxis axis) noexcept {
  return axis == ScanAxis::X ? "x" : axis == ScanAxis::Y ? "y" : "z";
}

std::optional<ScanAxis> axisFromName(std::string_view name) noexcept {
  if (name == "x") return ScanAxis::X;
  if (name == "y") return ScanAxis::Y;
  if (name == "z") return ScanAxis::Z;
  return std::nullopt;
}

}  // namespace lidarscope::core
