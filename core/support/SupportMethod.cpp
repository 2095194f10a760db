#include "core/support/SupportMethod.h"

namespace lidarscope::core {

std::string_view methodName(SupportMethod method) noexcept {
  switch (method) {
    case SupportMethod::Direct: return "direct";
    case SupportMethod::DefaultScan: return "default";
    case SupportMethod::OptimizedScan: return "optimized";
    case SupportMethod::Fast: return "fast";
  }
  return "?";
}

std::optional<SupportMethod> methodFromName(std::string_view name) noexcept {
  for (auto method : {SupportMethod::Direct, SupportMethod::DefaultScan,
                      SupportMethod::OptimizedScan, SupportMethod::Fast}) {
    if (methodName(method) == name) {
      return method;
    }
  }
  return std::nullopt;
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
