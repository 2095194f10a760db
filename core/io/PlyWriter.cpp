// PLY writer: binary_little_endian vertex element with every field. The packed "rgb" field is
// written as the conventional red/green/blue (and alpha, when any alpha is set) uchar properties.
// PLY has no 64-bit integers: such fields are written as double (exact below 2^53).

#include "core/io/AtomicFile.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io::detail {

namespace {
const char* plyTypeName(ScalarType type) {
  switch (type) {
    case ScalarType::Int8:
      return "char";
    case ScalarType::UInt8:
      return "uchar";
    case ScalarType::Int16:
      return "short";
    case ScalarType::UInt16:
      return "ushort";
    case ScalarType::Int32:
      return "int";
    case ScalarType::UInt32:
      return "uint";
    case ScalarType::Float32:
      return "float";
    case ScalarType::Int64:
    case ScalarType::UInt64:
    case ScalarType::Float64:
      break;
  }
  return "double";
}
}  // namespace

void writePly(const std::string& path, const PointCloud& cloud, TaskContext& task) {
  const bool worldDoubles = !cloud.origin().isZero();
  const PointField* rgb = cloud.findField("rgb");
  if (rgb != nullptr && rgb->type() != ScalarType::UInt32) {
    rgb = nullptr;  // not the packed colour: written as an ordinary property
  }
  bool alpha = false;
  if (rgb != nullptr) {
    std::vector<std::byte> colours;
    constexpr std::size_t kChunk = 1 << 16;
    for (std::size_t first = 0; first < cloud.size() && !alpha; first += kChunk) {
      const std::size_t count = std::min(kChunk, cloud.size() - first);
      const std::byte* packed = rgb->range(first, count, colours);
      for (std::size_t i = 0; i < count && !alpha; ++i) {
        std::uint32_t colour;
        std::memcpy(&colour, packed + 4 * i, 4);
        alpha = (colour >> 24) != 0;
      }
    }
  }
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by LidarScope\n";
  header += "element vertex " + std::to_string(cloud.size()) + "\n";
  const char* positionType = worldDoubles ? "double" : "float";
  for (const char* axis : {"x", "y", "z"}) {
    header += std::string("property ") + positionType + " " + axis + "\n";
  }
  for (const auto& field : cloud.fields()) {
    if (&field == rgb) {
      header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
      if (alpha) {
        header += "property uchar alpha\n";
      }
    } else {
      header += std::string("property ") + plyTypeName(field.type()) + " " +
                sanitizeFieldName(field.name()) + "\n";
    }
  }
  header += "end_header\n";
  AtomicFile out(path);
  out.write(header);
  std::vector<unsigned char> buffer;
  constexpr std::size_t kChunk = 1 << 14;
  const std::vector<PointField>& fields = cloud.fields();
  std::vector<std::vector<std::byte>> scratch(fields.size());
  std::vector<const unsigned char*> values(fields.size());
  for (std::size_t start = 0; start < cloud.size(); start += kChunk) {
    task.checkCancelled();
    task.reportProgress(static_cast<double>(start) / static_cast<double>(cloud.size()), "write");
    buffer.clear();
    const std::size_t end = std::min(cloud.size(), start + kChunk);
    // Each field's values for the chunk (a computed field is filled here).
    for (std::size_t f = 0; f < fields.size(); ++f) {
      values[f] =
          reinterpret_cast<const unsigned char*>(fields[f].range(start, end - start, scratch[f]));
    }
    for (std::size_t i = start; i < end; ++i) {
      const std::size_t k = i - start;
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
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const PointField& field = fields[f];
        const unsigned char* value = values[f] + k * field.elementSize();
        if (&field == rgb) {
          std::uint32_t colour;
          std::memcpy(&colour, value, 4);
          buffer.push_back(static_cast<unsigned char>(colour >> 16));
          buffer.push_back(static_cast<unsigned char>(colour >> 8));
          buffer.push_back(static_cast<unsigned char>(colour));
          if (alpha) {
            buffer.push_back(static_cast<unsigned char>(colour >> 24));
          }
        } else if (field.type() == ScalarType::Int64) {
          std::int64_t wide;
          std::memcpy(&wide, value, 8);
          storeLittle(buffer, static_cast<double>(wide));
        } else if (field.type() == ScalarType::UInt64) {
          std::uint64_t wide;
          std::memcpy(&wide, value, 8);
          storeLittle(buffer, static_cast<double>(wide));
        } else {
          buffer.insert(buffer.end(), value, value + field.elementSize());
        }
      }
    }
    out.write(buffer.data(), buffer.size());
  }
  out.commit();
}

}  // namespace lidarscope::core::io::detail
