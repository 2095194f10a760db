#include "core/io/MappedFile.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/common/Error.h"

namespace lidarscope::core::io {

MappedFile::MappedFile(const std::string& path) : m_path(path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    throw IoError(path, "", std::string("cannot open: ") + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) {
    throw IoError(path, "", "is a directory, not a point cloud file");
  }
  if (!S_ISREG(info.st_mode)) {
    throw IoError(path, "", "is not a regular file");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw IoError(path, "", std::string("cannot open: ") + std::strerror(errno));
  }
  m_size = static_cast<std::size_t>(info.st_size);
  if (m_size > 0) {
    void* mapped = ::mmap(nullptr, m_size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapped == MAP_FAILED) {
      const int error = errno;
      ::close(fd);
      throw IoError(path, "", std::string("cannot map: ") + std::strerror(error));
    }
    // Readers walk the file front to back once.
    ::madvise(mapped, m_size, MADV_SEQUENTIAL | MADV_WILLNEED);
    m_data = static_cast<const unsigned char*>(mapped);
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (m_owned && m_data != nullptr) {
    ::munmap(const_cast<unsigned char*>(m_data), m_size);
  }
}

}  // namespace lidarscope::core::io
