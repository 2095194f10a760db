#include "core/io/AtomicFile.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/common/Error.h"

namespace lidarscope::core::io {

namespace {

std::atomic<bool> g_replaceWriteProtected{false};

/// path with its symbolic links followed (a dangling link gives the file it would create).
std::string followLinks(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path target = path;
  std::error_code error;
  for (int hop = 0; hop < 40 && fs::is_symlink(target, error); ++hop) {
    const fs::path link = fs::read_symlink(target, error);
    if (error) {
      break;
    }
    target = link.is_absolute() ? link : target.parent_path() / link;
  }
  return target.string();
}

/// Whether an existing file refuses writing: no write permission for us, and for root (whom
/// access() always lets through) no write bit at all, as rm and cp treat it.
bool writeProtected(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) {
    return false;
  }
  if (::geteuid() == 0) {
    return (status.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0;
  }
  return ::access(path.c_str(), W_OK) != 0;
}

}  // namespace

void AtomicFile::setReplaceWriteProtected(bool allowed) noexcept {
  g_replaceWriteProtected = allowed;
}

AtomicFile::AtomicFile(std::string path)
    : m_path(std::move(path)), m_targetPath(followLinks(m_path)) {
  if (!g_replaceWriteProtected && writeProtected(m_targetPath)) {
    throw IoError(m_path, "",
                  "is write-protected: not replaced (make it writable, or pass --force)");
  }
  m_temporaryPath = m_targetPath + ".partial-" + std::to_string(::getpid());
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
  if (std::rename(m_temporaryPath.c_str(), m_targetPath.c_str()) != 0) {
    fail("rename into place failed");
  }
  m_committed = true;
}

}  // namespace lidarscope::core::io
