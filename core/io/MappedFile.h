#pragma once
// Read-only view of a whole file, memory-mapped; readers parse straight from it.

#include <cstddef>
#include <string>
#include <utility>

namespace lidarscope::core::io {

/// Opens path read-only; throws IoError for a missing file, a directory or an unreadable file.
/// An empty file maps to size() == 0 (readers then report "empty file").
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  /// A non-owning view of bytes already in memory, named `path` in error messages (fuzzing,
  /// in-memory sources). The bytes must outlive the view.
  MappedFile(std::string path, const unsigned char* data, std::size_t size)
      : m_path(std::move(path)), m_data(data), m_size(size), m_owned(false) {}
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const unsigned char* data() const noexcept { return m_data; }
  std::size_t size() const noexcept { return m_size; }
  const std::string& path() const noexcept { return m_path; }

 private:
  std::string m_path;
  const unsigned char* m_data = nullptr;
  std::size_t m_size = 0;
  bool m_owned = true;
};

}  // namespace lidarscope::core::io
