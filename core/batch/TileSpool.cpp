#include "core/batch/TileSpool.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

#include "core/common/Error.h"

namespace lidarscope::core {

namespace {
struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open(const std::string& path, const char* mode) {
  File file(std::fopen(path.c_str(), mode));
  if (!file) {
    throw IoError(path, "", std::string("cannot open the tile spool: ") + std::strerror(errno));
  }
  return file;
}

void put(std::FILE* file, const std::string& path, const void* data, std::size_t bytes) {
  if (bytes > 0 && std::fwrite(data, 1, bytes, file) != bytes) {
    throw IoError(path, "", "cannot write the tile spool (disk full?)");
  }
}

void get(std::FILE* file, const std::string& path, void* data, std::size_t bytes) {
  if (bytes > 0 && std::fread(data, 1, bytes, file) != bytes) {
    throw IoError(path, "", "the tile spool ends too soon");
  }
}

bool sameLayout(const PointCloud& a, const PointCloud& b) {
  if (a.fields().size() != b.fields().size() || a.origin() != b.origin()) {
    return false;
  }
  for (std::size_t f = 0; f < a.fields().size(); ++f) {
    if (a.fields()[f].name() != b.fields()[f].name() ||
        a.fields()[f].type() != b.fields()[f].type()) {
      return false;
    }
  }
  return true;
}
}  // namespace

TileSpool::TileSpool(std::string dir) : m_dir(std::move(dir)) {
  std::error_code error;
  std::filesystem::create_directories(m_dir, error);
  if (error) {
    throw IoError(m_dir, "", "cannot create the tile spool folder: " + error.message());
  }
}

TileSpool::~TileSpool() {
  std::error_code ignored;
  std::filesystem::remove_all(m_dir, ignored);
}

std::string TileSpool::fileOf(const TileKey& tile) const {
  return (std::filesystem::path(m_dir) / (tile.name() + ".spool")).string();
}

void TileSpool::append(const TileKey& tile, const PointCloud& points) {
  if (!m_hasLayout) {
    m_layout = points;
    m_layout.resize(0);
    m_hasLayout = true;
  } else if (!sameLayout(points, m_layout)) {
    throw ParameterError("a spooled share of " + tile.name() +
                         " has other fields or another frame than the first");
  }
  const std::string path = fileOf(tile);
  const File file = open(path, "ab");
  const std::uint64_t count = points.size();
  put(file.get(), path, &count, sizeof(count));
  for (const std::vector<float>* axis : {&points.x(), &points.y(), &points.z()}) {
    put(file.get(), path, axis->data(), axis->size() * sizeof(float));
  }
  for (const PointField& field : points.fields()) {
    put(file.get(), path, field.bytes(), points.size() * field.elementSize());
  }
  if (std::fflush(file.get()) != 0) {
    throw IoError(path, "", "cannot write the tile spool (disk full?)");
  }
  m_points[tile] += points.size();
}

PointCloud TileSpool::take(const TileKey& tile) {
  const auto found = m_points.find(tile);
  if (found == m_points.end()) {
    throw IoError(fileOf(tile), "", "no points were spooled for " + tile.name());
  }
  const std::string path = fileOf(tile);
  PointCloud cloud = m_layout;
  cloud.resize(found->second);
  std::vector<float>* axes[3] = {&cloud.x(), &cloud.y(), &cloud.z()};
  {
    const File file = open(path, "rb");
    std::size_t at = 0;
    while (at < cloud.size()) {
      std::uint64_t count = 0;
      get(file.get(), path, &count, sizeof(count));
      if (count > cloud.size() - at) {
        throw IoError(path, "point " + std::to_string(at), "the tile spool is damaged");
      }
      for (std::vector<float>* axis : axes) {
        get(file.get(), path, axis->data() + at, count * sizeof(float));
      }
      for (PointField& field : cloud.fields()) {
        get(file.get(), path, field.bytes() + at * field.elementSize(),
            count * field.elementSize());
      }
      at += count;
    }
  }
  std::filesystem::remove(path);
  m_points.erase(found);
  return cloud;
}

}  // namespace lidarscope::core
