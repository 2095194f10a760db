#pragma once
// Error types of the core. Core functions report bad input by throwing one of these; they never
// abort and never return a silently partial result.

#include <stdexcept>
#include <string>

namespace lidarscope::core {

/// Bad or unreadable input: names the file, where in it (line, byte or record) and why.
class IoError : public std::runtime_error {
 public:
  /// position may be empty when the problem concerns the whole file ("is a directory").
  IoError(std::string file, std::string position, std::string reason);

  const std::string& file() const noexcept { return m_file; }
  const std::string& position() const noexcept { return m_position; }
  const std::string& reason() const noexcept { return m_reason; }

 private:
  std::string m_file;
  std::string m_position;
  std::string m_reason;
};

/// A parameter outside its valid range (voxel size <= 0, unknown method name, ...).
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A point the voxel grid cannot index (too far from the cloud's origin for the voxel size): a
/// property of the data, which callers name (the file) when they report it.
class GridRangeError : public ParameterError {
 public:
  using ParameterError::ParameterError;
};

/// Thrown by TaskContext::checkCancelled when the user asked to stop; callers keep the previous
/// result and write no output.
class CancelledError : public std::runtime_error {
 public:
  CancelledError() : std::runtime_error("cancelled by user") {}
};

}  // namespace lidarscope::core
