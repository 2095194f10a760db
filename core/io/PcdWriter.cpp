// PCD writer: binary, every field. Positions are float when the cloud's origin is zero and double
// world coordinates otherwise (float would lose centimetres at UTM magnitudes).

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "core/common/HugePages.h"
#include "core/io/AtomicFile.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {
/// Copies count elements of `size` bytes, packed in source, to destination + i * stride.
template <std::size_t Size>
void copyAtStride(const unsigned char* source, std::size_t count, unsigned char* destination,
                  std::size_t stride) {
  for (std::size_t i = 0; i < count; ++i) {
    std::memcpy(destination + i * stride, source + i * Size, Size);
  }
}

void copyAtStride(const unsigned char* source, std::size_t size, std::size_t count,
                  unsigned char* destination, std::size_t stride) {
  switch (size) {
    case 1:
      copyAtStride<1>(source, count, destination, stride);
      return;
    case 2:
      copyAtStride<2>(source, count, destination, stride);
      return;
    case 4:
      copyAtStride<4>(source, count, destination, stride);
      return;
    case 8:
      copyAtStride<8>(source, count, destination, stride);
      return;
    default:
      for (std::size_t i = 0; i < count; ++i) {
        std::memcpy(destination + i * stride, source + i * size, size);
      }
  }
}

char pcdTypeLetter(ScalarType type) {
  if (isFloatingPoint(type)) {
    return 'F';
  }
  return isSigned(type) ? 'I' : 'U';
}
}  // namespace

void writePcd(const std::string& path, const PointCloud& cloud, TaskContext& task) {
  const bool worldDoubles = !cloud.origin().isZero();
  const unsigned positionSize = worldDoubles ? 8 : 4;
  std::string names = "x y z";
  std::string sizes = worldDoubles ? "8 8 8" : "4 4 4";
  std::string types = "F F F";
  std::string counts = "1 1 1";
  std::size_t rowBytes = 3 * positionSize;
  for (const auto& field : cloud.fields()) {
    names += " " + sanitizeFieldName(field.name());
    sizes += " " + std::to_string(field.elementSize());
    types += std::string(" ") + pcdTypeLetter(field.type());
    counts += " 1";
    rowBytes += field.elementSize();
  }
  const Eigen::Vector3d viewpoint = cloud.sensorOrigin.value_or(Eigen::Vector3d::Zero());
  char viewpointLine[160];
  std::snprintf(viewpointLine, sizeof(viewpointLine), "VIEWPOINT %.17g %.17g %.17g 1 0 0 0\n",
                viewpoint.x(), viewpoint.y(), viewpoint.z());
  const std::string count = std::to_string(cloud.size());
  const std::string header =
      "# .PCD v0.7 - Point Cloud Data file format (written by LidarScope)\n"
      "VERSION 0.7\nFIELDS " +
      names + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts + "\nWIDTH " + count +
      "\nHEIGHT 1\n" + viewpointLine + "POINTS " + count + "\nDATA binary\n";
  AtomicFile out(path);
  out.write(header);
  // Rows are assembled column by column: each field's elements are copied to their place at the
  // row stride, a fixed-size copy each, instead of appended point by point and field by field
  // (which cost about 3 s of the 5 s a 10M-point, 1 GB file took).
  constexpr std::size_t kChunk = 1 << 14;
  std::vector<unsigned char> buffer;
  resizeHuge(buffer, std::min(kChunk, cloud.size()) * rowBytes);  // mapped at once, reused
  std::vector<std::byte> scratch;  // a computed field's values for one chunk
  for (std::size_t start = 0; start < cloud.size(); start += kChunk) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(start) / static_cast<double>(cloud.size()), "write");
    const std::size_t points = std::min(cloud.size(), start + kChunk) - start;
    unsigned char* rows = buffer.data();
    std::size_t offset = 0;
    if (worldDoubles) {
      for (std::size_t i = 0; i < points; ++i) {
        const Eigen::Vector3d world = cloud.worldPoint(start + i);
        std::memcpy(rows + i * rowBytes, world.data(), 3 * sizeof(double));
      }
      offset = 3 * sizeof(double);
    } else {
      for (const std::vector<float>* column : {&cloud.x(), &cloud.y(), &cloud.z()}) {
        copyAtStride(reinterpret_cast<const unsigned char*>(column->data() + start), sizeof(float),
                     points, rows + offset, rowBytes);
        offset += sizeof(float);
      }
    }
    for (const auto& field : cloud.fields()) {
      const std::size_t size = field.elementSize();
      copyAtStride(reinterpret_cast<const unsigned char*>(field.range(start, points, scratch)),
                   size, points, rows + offset, rowBytes);
      offset += size;
    }
    out.write(rows, points * rowBytes);
  }
  out.commit();
}

}  // namespace lidarscope::core::io::detail
