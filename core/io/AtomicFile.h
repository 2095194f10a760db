#pragma once
// Output that appears all at once or not at all: writes go to a temporary beside the target,
// commit() flushes and renames it; destruction without commit() removes the temporary. A target
// that is a symbolic link is followed (the link stays, its target gets the new content), and a
// write-protected target is refused unless the process allows replacing it (the CLI's --force).

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace lidarscope::core::io {

class AtomicFile {
 public:
  /// Throws IoError when the temporary cannot be created (missing folder, no permission).
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t size);
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// Bytes written so far (the next write's offset).
  std::size_t offset() const noexcept { return m_written; }
  /// Overwrites already-written bytes (headers whose counts are known only at the end).
  void writeAt(std::size_t offset, const void* data, std::size_t size);
  void commit();

  /// Whether outputs may replace write-protected files (default false); process-wide, since it is
  /// the user's choice for every output of a command.
  static void setReplaceWriteProtected(bool allowed) noexcept;

 private:
  [[noreturn]] void fail(const std::string& what);

  std::string m_path;        // as the user named it, for messages
  std::string m_targetPath;  // m_path with symbolic links followed
  std::string m_temporaryPath;
  std::FILE* m_file = nullptr;
  std::size_t m_written = 0;
  bool m_committed = false;
};

}  // namespace lidarscope::core::io
