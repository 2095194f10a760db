#include "core/io/CloudFormat.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "core/common/Error.h"

namespace lidarscope::core::io {

namespace {
bool endsWith(const std::string& text, std::string_view suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

CloudFormat formatFromPath(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (endsWith(lower, ".pcd.bin")) {
    return CloudFormat::NuScenesBin;
  }
  if (endsWith(lower, ".bin")) {
    return CloudFormat::KittiBin;
  }
  if (endsWith(lower, ".pcd")) {
    return CloudFormat::Pcd;
  }
  if (endsWith(lower, ".ply")) {
    return CloudFormat::Ply;
  }
  if (endsWith(lower, ".las")) {
    return CloudFormat::Las;
  }
  if (endsWith(lower, ".laz")) {
    return CloudFormat::Laz;
  }
  constexpr std::array<std::string_view, 6> kTextEndings{".xyz", ".txt", ".asc",
                                                         ".csv", ".pts", ".xyz_label_conf"};
  for (auto ending : kTextEndings) {
    if (endsWith(lower, ending)) {
      return CloudFormat::Text;
    }
  }
  throw IoError(
      path, "",
      "unknown point cloud format (supported: .pcd .ply .las .laz .xyz .txt .asc .csv .pts "
      ".xyz_label_conf .bin .pcd.bin)");
}

std::string_view formatName(CloudFormat format) noexcept {
  switch (format) {
    case CloudFormat::Pcd:
      return "pcd";
    case CloudFormat::Ply:
      return "ply";
    case CloudFormat::Las:
      return "las";
    case CloudFormat::Laz:
      return "laz";
    case CloudFormat::Text:
      return "text";
    case CloudFormat::KittiBin:
      return "kitti-bin";
    case CloudFormat::NuScenesBin:
      return "nuscenes-bin";
  }
  return "?";
}

bool canWrite(CloudFormat format) noexcept {
  return format == CloudFormat::Pcd || format == CloudFormat::Ply || format == CloudFormat::Las ||
         format == CloudFormat::Laz || format == CloudFormat::Text;
}

}  // namespace lidarscope::core::io
