#pragma once
// File formats LidarScope reads and writes, chosen by file name.

#include <optional>
#include <string>
#include <string_view>

namespace lidarscope::core::io {

enum class CloudFormat { Pcd, Ply, Las, Laz, Text, KittiBin, NuScenesBin };

/// From the file name's ending (case-insensitive): .pcd .ply .las .laz .xyz .txt .asc .csv .pts
/// .xyz_label_conf .bin (KITTI) .pcd.bin (nuScenes). Throws IoError for anything else.
CloudFormat formatFromPath(const std::string& path);
std::string_view formatName(CloudFormat format) noexcept;
/// Formats with a writer: PCD, PLY, LAS, LAZ, text.
bool canWrite(CloudFormat format) noexcept;

}  // namespace lidarscope::core::io
