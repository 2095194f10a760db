#include "core/io/AtomicFile.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/common/Error.h"

namespace lidarscope::core::io {

AtomicFile::AtomicFile(std::string path) : m_path(std::move(path)) {
  m_temporaryPath = m_path + ".partial-" + std::to_string(::getpid());
  m_file = std::fopen(m_temporaryPath.c_str(), "wb");
  if (m_file == nullptr) {
    throw IoError(m_path, "", std::string("cannot create output: ") + std::strerror(errno));
  }
  static_cast<void>(std::setvbuf(m_file, nullptr, _IOFBF, 1 << 20));
}

AtomicFile::~AtomicFile() {
  if (!m_committed) {
    if (m_file != nullptr) {
      std::fclose(m_file);
    }
    std::remove(m_temporaryPath.c_str());
  }
}

void AtomicFile::fail(const std::string& what) {
  const std::string reason = what + ": " + std::strerror(errno);
  if (m_file != nullptr) {
    std::fclose(m_file);
    m_file = nullptr;
  }
  std::remove(m_temporaryPath.c_str());
  m_committed = true;  // nothing left to clean up
  throw IoError(m_path, "byte " + std::to_string(m_written), reason);
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, m_file) != size) {
    fail("write failed");
  }
  m_written += size;
}

void AtomicFile::writeAt(std::size_t offset, const void* data, std::size_t size) {
  if (std::fflush(m_file) != 0 || std::fseek(m_file, static_cast<long>(offset), SEEK_SET) != 0 ||
      std::fwrite(data, 1, size, m_file) != size ||
      std::fseek(m_file, static_cast<long>(m_written), SEEK_SET) != 0) {
    fail("rewrite of header failed");
  }
}

void AtomicFile::commit() {
  if (std::fflush(m_file) != 0 || ::fsync(::fileno(m_file)) != 0) {
    fail("flush failed");
  }
  if (std::fclose(m_file) != 0) {
    m_file = nullptr;
    fail("close failed");
  }
  m_file = nullptr;
  if (std::rename(m_temporaryPath.c_str(), m_path.c_str()) != 0) {
    fail("rename into place failed");
  }
  m_committed = true;
}

}  // namespace lidarscope::core::io
