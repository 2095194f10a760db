// PCD writer: binary, every field. Positions are float when the cloud's origin is zero and double
// world coordinates otherwise (float would lose centimetres at UTM magnitudes).

#include <cstdio>

#include "core/common/HugePages.h"
#include "core/io/AtomicFile.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {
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
  const std::string header = "# .PCD v0.7 - Point Cloud Data file format (written by LidarScope)\n"
                             "VERSION 0.7\nFIELDS " + names + "\nSIZE " + sizes + "\nTYPE " +
                             types + "\nCOUNT " + counts + "\nWIDTH " + count + "\nHEIGHT 1\n" +
                             viewpointLine + "POINTS " + count + "\nDATA binary\n";
  AtomicFile out(path);
  out.write(header);
  constexpr std::size_t kChunk = 1 << 14;
  std::vector<unsigned char> buffer;
  reserveHugeToFill(buffer, std::min(kChunk, cloud.size()) * rowBytes);  // mapped at once, reused
  for (std::size_t start = 0; start < cloud.size(); start += kChunk) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(start) / static_cast<double>(cloud.size()), "write");
    buffer.clear();
    const std::size_t end = std::min(cloud.size(), start + kChunk);
    for (std::size_t i = start; i < end; ++i) {
      if (worldDoubles) {
        const Eigen::Vector3d world = cloud.worldPoint(i);
        storeLittle(buffer, world.x());
        storeLittle(buffer, world.y());
        storeLittle(buffer, world.z());
      } else {
        storeLittle(buffer, cloud.x()[i]);
        storeLittle(buffer, cloud.y()[i]);
        storeLittle(buffer, cloud.z()[i]);
      }
      for (const auto& field : cloud.fields()) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(field.bytes());
        buffer.insert(buffer.end(), bytes + i * field.elementSize(),
                      bytes + (i + 1) * field.elementSize());
      }
    }
    out.write(buffer.data(), buffer.size());
  }
  out.commit();
}

}  // namespace lidarscope::core::io::detail
