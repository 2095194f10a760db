// Text writer: a typed header comment ("# lidarscope columns: x:f64 ... label:i32") and one line
// per point, every number in the shortest form that reads back to the value stored, so reading
// the file back is lossless.

#include <algorithm>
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

/// A coordinate stored as origin + local (a float): the shortest decimal that a reader turns back
/// into the same float (as PointCloud::setWorldPoint does), not every digit of origin + local,
/// whose tail is the float's rounding ("600010.0012", not "600010.0011997223").
void appendCoordinate(std::string& line, double origin, float local) {
  if (origin == 0.0) {
    appendNumber(line, local);  // the float's own shortest form
    return;
  }
  const double world = origin + static_cast<double>(local);
  // Fixed notation (coordinates read best so) with the fewest decimals that read back to the
  // same float. The float's own shortest fixed form usually has just as many: start there, then
  // drop decimals while the value still reads back (or add up to two when it does not yet).
  char buffer[64];
  const auto fixed =
      std::to_chars(buffer, buffer + sizeof(buffer), local, std::chars_format::fixed);
  const char* dot = std::find(buffer, fixed.ptr, '.');
  const int decimals = dot == fixed.ptr ? 0 : static_cast<int>(fixed.ptr - dot - 1);
  const auto readsBack = [&](int places) {
    const auto result =
        std::to_chars(buffer, buffer + sizeof(buffer), world, std::chars_format::fixed, places);
    double parsed = 0.0;
    std::from_chars(buffer, result.ptr, parsed);
    return static_cast<float>(parsed - origin) == local;
  };
  int places = decimals;
  while (places <= decimals + 2 && !readsBack(places)) {
    ++places;
  }
  if (places <= decimals + 2) {
    while (places > 0 && readsBack(places - 1)) {
      --places;
    }
    const auto result =
        std::to_chars(buffer, buffer + sizeof(buffer), world, std::chars_format::fixed, places);
    line.append(buffer, result.ptr);
    return;
  }
  appendNumber(line, world);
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
  const std::vector<PointField>& fields = cloud.fields();
  std::vector<std::vector<std::byte>> scratch(fields.size());
  std::vector<const std::byte*> values(fields.size());
  constexpr std::size_t kPoints = 1 << 14;
  for (std::size_t start = 0; start < cloud.size(); start += kPoints) {
    const std::size_t end = std::min(cloud.size(), start + kPoints);
    // Each field's values for the chunk (a computed field is filled here).
    for (std::size_t f = 0; f < fields.size(); ++f) {
      values[f] = fields[f].range(start, end - start, scratch[f]);
    }
    for (std::size_t i = start; i < end; ++i) {
      appendCoordinate(chunk, cloud.origin().x(), cloud.x()[i]);
      chunk.push_back(' ');
      appendCoordinate(chunk, cloud.origin().y(), cloud.y()[i]);
      chunk.push_back(' ');
      appendCoordinate(chunk, cloud.origin().z(), cloud.z()[i]);
      for (std::size_t f = 0; f < fields.size(); ++f) {
        chunk.push_back(' ');
        visitScalarType(fields[f].type(), [&](auto tag) {
          using T = decltype(tag);
          T value;
          std::memcpy(&value, values[f] + (i - start) * sizeof(T), sizeof(T));
          if constexpr (sizeof(T) == 1) {
            appendNumber(chunk, static_cast<int>(value));
          } else {
            appendNumber(chunk, value);
          }
        });
      }
      chunk.push_back('\n');
      if (chunk.size() > (1 << 20)) {
        out.write(chunk);
        chunk.clear();
      }
    }
    out.write(chunk);
    chunk.clear();
    task.checkCancelled();
    task.reportProgress(static_cast<double>(end) / static_cast<double>(cloud.size()), "write");
  }
  out.write(chunk);
  out.commit();
}

}  // namespace lidarscope::core::io::detail
