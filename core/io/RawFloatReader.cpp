// Headerless float32 records: KITTI Velodyne .bin (x y z intensity) and nuScenes .pcd.bin
// (x y z intensity ring). Sensor at the origin in both.

#include <cmath>

#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

PointCloud readRawFloats(const MappedFile& file, CloudFormat format, ReadReport& report,
                         TaskContext& task) {
  static_cast<void>(report);
  const std::string& path = file.path();
  if (file.size() == 0) {
    throw IoError(path, "", "empty file");
  }
  const bool nuScenes = format == CloudFormat::NuScenesBin;
  const std::size_t floatsPerRecord = nuScenes ? 5 : 4;
  const std::size_t recordBytes = floatsPerRecord * sizeof(float);
  const char* layout = nuScenes ? "nuScenes x,y,z,intensity,ring" : "KITTI x,y,z,intensity";
  if (file.size() % recordBytes != 0) {
    const std::size_t whole = file.size() / recordBytes;
    throw IoError(
        path,
        "record " + std::to_string(whole) + " (byte " + std::to_string(whole * recordBytes) + ")",
        "truncated: file size " + std::to_string(file.size()) + " is not a multiple of the " +
            std::to_string(recordBytes) + "-byte " + layout + " record");
  }
  const std::size_t count = file.size() / recordBytes;
  PointCloud cloud;
  PointField& intensity = cloud.addField("intensity", ScalarType::Float32);
  static_cast<void>(intensity);
  if (nuScenes) {
    cloud.addField("ring", ScalarType::UInt16);
  }
  cloud.resize(count);
  float* intensities = cloud.field("intensity").data<float>();
  std::uint16_t* rings = nuScenes ? cloud.field("ring").data<std::uint16_t>() : nullptr;
  std::size_t implausible = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const unsigned char* record = file.data() + i * recordBytes;
    const float x = loadLittle<float>(record);
    const float y = loadLittle<float>(record + 4);
    const float z = loadLittle<float>(record + 8);
    cloud.x()[i] = x;
    cloud.y()[i] = y;
    cloud.z()[i] = z;
    intensities[i] = loadLittle<float>(record + 12);
    if (rings != nullptr) {
      const float ring = loadLittle<float>(record + 16);
      rings[i] =
          std::isfinite(ring) && ring >= 0 && ring < 65536 ? static_cast<std::uint16_t>(ring) : 0;
    }
    // A sensor-frame scan has no point kilometres away: many such records mean "not a scan".
    const bool plausible = std::fabs(x) < 1e4F && std::fabs(y) < 1e4F && std::fabs(z) < 1e4F;
    implausible += plausible ? 0 : 1;
    recordProgress(task, i, count, "read");
  }
  if (implausible * 10 > count) {
    throw IoError(path, "",
                  std::to_string(implausible) + " of " + std::to_string(count) +
                      " records are NaN or beyond 10 km from the sensor: not a " + layout +
                      " scan");
  }
  cloud.sensorOrigin = Eigen::Vector3d::Zero();
  return cloud;
}

}  // namespace lidarscope::core::io::detail
