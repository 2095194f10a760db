#include "core/batch/TileManifest.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/classify/ModelFile.h"
#include "core/common/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/MappedFile.h"

namespace lidarscope::core {

namespace {
constexpr const char* kFormat = "lidarscope-tiles";
}  // namespace

std::string checksumText(std::uint64_t checksum) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(checksum));
  return text;
}

void TileManifest::save(const std::string& path) const {
  nlohmann::json inputList = nlohmann::json::array();
  for (const TileInput& input : inputs) {
    inputList.push_back({{"path", input.path},
                         {"points", input.points},
                         {"fnv1a64", checksumText(input.checksum)}});
  }
  nlohmann::json tileList = nlohmann::json::array();
  const TileGrid grid(tileSize, halo);
  for (const TileEntry& tile : tiles) {
    double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
    grid.coreOf(tile.key, minX, minY, maxX, maxY);
    tileList.push_back({{"name", tile.key.name()},
                        {"ix", tile.key.ix},
                        {"iy", tile.key.iy},
                        {"core", {minX, minY, maxX, maxY}},
                        {"file", tile.file},
                        {"points", tile.points},
                        {"core_points", tile.corePoints},
                        {"fnv1a64", checksumText(tile.checksum)}});
  }
  const nlohmann::json json = {
      {"format", kFormat},     {"version", kFormatVersion},
      {"inputs", inputList},   {"origin", {origin.x(), origin.y(), origin.z()}},
      {"tile_size", tileSize}, {"halo", halo},
      {"points", points},      {"tiles", tileList}};
  io::AtomicFile file(path);
  file.write(json.dump(1) + "\n");
  file.commit();
}

TileManifest TileManifest::load(const std::string& path) {
  const nlohmann::json json = nlohmann::json::parse(readModelFile(path), nullptr, false);
  if (json.is_discarded()) {
    throw IoError(path, "", "not a tile manifest: its text is not JSON");
  }
  try {
    checkModelFormat(json, kFormat, kFormatVersion);
    TileManifest manifest;
    for (const nlohmann::json& input : json.at("inputs")) {
      manifest.inputs.push_back(
          {input.at("path").get<std::string>(), input.at("points").get<std::size_t>(),
           std::stoull(input.value("fnv1a64", std::string("0")), nullptr, 16)});
    }
    const auto origin = json.at("origin").get<std::vector<double>>();
    if (origin.size() != 3) {
      throw std::runtime_error("origin needs three coordinates");
    }
    manifest.origin = {origin[0], origin[1], origin[2]};
    manifest.tileSize = json.at("tile_size").get<double>();
    manifest.halo = json.at("halo").get<double>();
    TileGrid check(manifest.tileSize, manifest.halo);  // throws for a bad size or halo
    manifest.points = json.at("points").get<std::size_t>();
    std::size_t corePoints = 0;
    for (const nlohmann::json& tile : json.at("tiles")) {
      TileEntry entry;
      entry.key = {tile.at("ix").get<std::int64_t>(), tile.at("iy").get<std::int64_t>()};
      entry.file = tile.at("file").get<std::string>();
      entry.points = tile.at("points").get<std::size_t>();
      entry.corePoints = tile.at("core_points").get<std::size_t>();
      entry.checksum = std::stoull(tile.at("fnv1a64").get<std::string>(), nullptr, 16);
      corePoints += entry.corePoints;
      manifest.tiles.push_back(std::move(entry));
    }
    if (corePoints != manifest.points) {
      throw std::runtime_error("the tiles' core points add up to " + std::to_string(corePoints) +
                               ", not the " + std::to_string(manifest.points) + " it lists");
    }
    return manifest;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& error) {
    throw IoError(path, "", std::string("not a valid tile manifest: ") + error.what());
  }
}

std::uint64_t fileChecksum(const std::string& path) {
  const io::MappedFile file(path);
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  const unsigned char* data = file.data();
  for (std::size_t i = 0; i < file.size(); ++i) {
    hash = (hash ^ data[i]) * 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace lidarscope::core
