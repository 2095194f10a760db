// Text writer: a typed header comment ("# lidarscope columns: x:f64 ... label:i32") and one line
// per point, every number in its shortest exact form, so reading the file back is lossless.

#include <charconv>

#include "core/io/AtomicFile.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {
template <typename T>
void appendNumber(std::string& line, T value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  line.append(buffer, result.ptr);
}
}  // namespace

void writeText(const std::string& path, const PointCloud& cloud, TaskContext& task) {
  std::string header = "# lidarscope columns: x:f64 y:f64 z:f64";
  for (const auto& field : cloud.fields()) {
    header += " " + sanitizeFieldName(field.name()) + ":" + std::string(scalarName(field.type()));
  }
  header += "\n";
  task.checkCancelled();
  AtomicFile out(path);
  out.write(header);
  std::string chunk;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d world = cloud.worldPoint(i);
    appendNumber(chunk, world.x());
    chunk.push_back(' ');
    appendNumber(chunk, world.y());
    chunk.push_back(' ');
    appendNumber(chunk, world.z());
    for (const auto& field : cloud.fields()) {
      chunk.push_back(' ');
      visitScalarType(field.type(), [&](auto tag) {
        using T = decltype(tag);
        T value;
        std::memcpy(&value, field.bytes() + i * sizeof(T), sizeof(T));
        if constexpr (sizeof(T) == 1) {
          appendNumber(chunk, static_cast<int>(value));
        } else {
          appendNumber(chunk, value);
        }
      });
    }
    chunk.push_back('\n');
    if (chunk.size() > (1 << 20) || (i & 0x3FFF) == 0) {
      out.write(chunk);
      chunk.clear();
      task.checkCancelled();
      task.reportProgress(static_cast<double>(i) / static_cast<double>(cloud.size()), "write");
    }
  }
  out.write(chunk);
  out.commit();
}

}  // namespace lidarscope::core::io::detail
