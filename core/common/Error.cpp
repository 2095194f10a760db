#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
std::string composeMessage(const std::string& file, const std::string& position,
                           const std::string& reason) {
  std::string message = file;
  if (!position.empty()) {
    message += ": " + position;
  }
  message += ": " + reason;
  return message;
}
}  // namespace

IoError::IoError(std::string file, std::string position, std::string reason)
    : std::runtime_error(composeMessage(file, position, reason)),
      m_file(std::move(file)),
      m_position(std::move(position)),
      m_reason(std::move(reason)) {}

}  // namespace lidarscope::core
