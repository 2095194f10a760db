#include "core/batch/ComponentJoin.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/common/Error.h"
#include "core/grid/ConnectedVoxels.h"
#include "core/io/AtomicFile.h"
#include "core/io/LittleEndian.h"
#include "core/io/MappedFile.h"

namespace lidarscope::core {

namespace {
constexpr char kPartsMagic[8] = {'L', 'S', 'P', 'A', 'R', 'T', 'S', '1'};
constexpr char kJoinedMagic[8] = {'L', 'S', 'J', 'O', 'I', 'N', 'D', '1'};

using Bytes = std::vector<unsigned char>;

void putKey(Bytes& out, const VoxelKey& key) {
  io::storeLittle(out, key.i);
  io::storeLittle(out, key.j);
  io::storeLittle(out, key.k);
}

// Reads what a writer wrote, naming the file and the byte where it ends too soon.
class ByteReader {
 public:
  explicit ByteReader(const std::string& path) : m_file(path) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    const T value = io::loadLittle<T>(m_file.data() + m_at);
    m_at += sizeof(T);
    return value;
  }
  VoxelKey key() {
    const std::int32_t i = get<std::int32_t>();
    const std::int32_t j = get<std::int32_t>();
    return {i, j, get<std::int32_t>()};
  }
  /// A count of records of `recordBytes` each, refused when the file cannot hold them.
  std::uint64_t count(std::size_t recordBytes) {
    const auto n = get<std::uint64_t>();
    if (n > (m_file.size() - m_at) / recordBytes) {
      fail("a count of " + std::to_string(n) + " records the file cannot hold");
    }
    return n;
  }
  void magic(const char (&expected)[8], const char* what) {
    if (m_file.size() < 8 || std::memcmp(m_file.data(), expected, 8) != 0) {
      throw IoError(m_file.path(), "", std::string("not ") + what);
    }
    m_at = 8;
  }
  void end() const {
    if (m_at != m_file.size()) {
      fail(std::to_string(m_file.size() - m_at) + " bytes after the last record");
    }
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(m_file.path(), "byte " + std::to_string(m_at), what);
  }

 private:
  void need(std::size_t bytes) const {
    if (m_file.size() - m_at < bytes) {
      fail("truncated");
    }
  }
  io::MappedFile m_file;
  std::size_t m_at = 0;
};

void putHeader(Bytes& out, const char (&magic)[8], const TileKey& tile,
               const ComponentJoinSettings& settings) {
  out.insert(out.end(), magic, magic + 8);
  io::storeLittle(out, tile.ix);
  io::storeLittle(out, tile.iy);
  io::storeLittle(out, settings.voxelSize);
  io::storeLittle(out, settings.context.cellSize);
  io::storeLittle(out, static_cast<std::int32_t>(settings.context.groundReach));
  io::storeLittle(out, settings.context.objectHeight);
  for (int a = 0; a < 3; ++a) {
    io::storeLittle(out, settings.origin[a]);
  }
  io::storeLittle(out, settings.tileSize);
}

void getHeader(ByteReader& in, const char (&magic)[8], const char* what, TileKey& tile,
               ComponentJoinSettings& settings) {
  in.magic(magic, what);
  tile.ix = in.get<std::int64_t>();
  tile.iy = in.get<std::int64_t>();
  settings.voxelSize = in.get<double>();
  settings.context.cellSize = in.get<double>();
  settings.context.groundReach = in.get<std::int32_t>();
  settings.context.objectHeight = in.get<double>();
  for (int a = 0; a < 3; ++a) {
    settings.origin[a] = in.get<double>();
  }
  settings.tileSize = in.get<double>();
  if (!(settings.voxelSize > 0.0) || !(settings.tileSize > 0.0)) {
    in.fail("a voxel or tile size that is not a positive length");
  }
}

void writeAll(const std::string& path, const Bytes& bytes) {
  io::AtomicFile file(path);
  file.write(bytes.data(), bytes.size());
  file.commit();
}

constexpr std::size_t kKeyBytes = 12;
constexpr std::size_t kPartBytes = kKeyBytes * 4 + 8 * 10 + 8;
constexpr std::size_t kShapeBytes = kKeyBytes + 12;
}  // namespace

std::string ComponentJoinSettings::describe() const {
  std::ostringstream text;
  text << "voxel " << voxelSize << " m, column cell " << context.cellSize << " m, ground reach "
       << context.groundReach << ", object height " << context.objectHeight << " m, frame origin ("
       << origin.x() << ", " << origin.y() << ", " << origin.z() << "), tiles of " << tileSize
       << " m";
  return text.str();
}

TileKey tileOfCloud(const PointCloud& cloud, const TileGrid& grid) {
  const PointField* halo = cloud.findField(kTileHaloField);
  if (halo == nullptr || halo->type() != ScalarType::UInt8) {
    throw ParameterError(std::string("the cloud is not a tile: it has no '") + kTileHaloField +
                         "' field (lidarscope-cli tile writes it)");
  }
  const auto* isHalo = halo->data<std::uint8_t>();
  std::map<TileKey, std::size_t> votes;
  std::size_t core = 0;
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    if (isHalo[p] == 0) {
      const Eigen::Vector3d world = cloud.worldPoint(p);
      ++votes[grid.tileOf(world.x(), world.y())];
      ++core;
    }
  }
  if (core == 0) {
    throw ParameterError("the tile has no core points");
  }
  const auto best = std::max_element(
      votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  // Coordinates read back from a tile's file may round a point on a border into its neighbour.
  if (static_cast<double>(best->second) < 0.99 * static_cast<double>(core)) {
    throw ParameterError("the tile's core points lie in " + std::to_string(votes.size()) +
                         " tiles of " + std::to_string(grid.size()) +
                         " m: was it cut with another tile size?");
  }
  return best->first;
}

TileVoxels tileVoxels(const TileKey& tile, const ComponentJoinSettings& settings) {
  double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
  TileGrid(settings.tileSize, 0.0).coreOf(tile, minX, minY, maxX, maxY);
  return TileVoxels::ofCore(minX - settings.origin.x(), minY - settings.origin.y(),
                            maxX - settings.origin.x(), maxY - settings.origin.y(),
                            settings.voxelSize);
}

ComponentJoinSettings componentJoinSettings(const PointCloud& cloud, double voxelSize,
                                            const ColumnContextOptions& context, double tileSize) {
  return {voxelSize, context, cloud.origin(), tileSize};
}

TileComponentParts componentPartsOf(const PointCloud& cloud, const ComponentJoinSettings& settings,
                                    TaskContext& task) {
  TileComponentParts out;
  out.tile = tileOfCloud(cloud, TileGrid(settings.tileSize, 0.0));
  out.settings = settings;
  VoxelGrid grid(settings.voxelSize);
  grid.build(cloud, task, 0, VoxelGrid::Contents::Numbering);
  const TileComponents tile{tileVoxels(out.tile, settings), &out.parts, nullptr};
  VoxelContext().compute(grid, settings.context, &tile);
  return out;
}

TileComponents tileComponentsOf(const TileJoinedComponents& joined, const PointCloud& cloud,
                                const ComponentJoinSettings& settings) {
  if (joined.settings != settings) {
    throw ParameterError("the joined components are of " + joined.settings.describe() +
                         ", this run's " + settings.describe());
  }
  const TileKey tile = tileOfCloud(cloud, TileGrid(settings.tileSize, 0.0));
  if (!(tile == joined.tile)) {
    throw ParameterError("the joined components are " + joined.tile.name() + "'s, the cloud is " +
                         tile.name());
  }
  return {tileVoxels(tile, settings), nullptr, &joined.shapes};
}

void TileComponentParts::save(const std::string& path) const {
  Bytes out;
  putHeader(out, kPartsMagic, tile, settings);
  io::storeLittle(out, static_cast<std::uint64_t>(parts.size()));
  for (const ComponentPart& part : parts) {
    putKey(out, part.root);
    putKey(out, part.sums.origin);
    putKey(out, part.sums.low);
    putKey(out, part.sums.high);
    io::storeLittle(out, part.sums.count);
    for (const std::int64_t sum : part.sums.first) {
      io::storeLittle(out, sum);
    }
    for (const std::int64_t sum : part.sums.second) {
      io::storeLittle(out, sum);
    }
    io::storeLittle(out, static_cast<std::uint64_t>(part.band.size()));
    for (const VoxelKey& key : part.band) {
      putKey(out, key);
    }
  }
  writeAll(path, out);
}

TileComponentParts TileComponentParts::load(const std::string& path) {
  ByteReader in(path);
  TileComponentParts out;
  getHeader(in, kPartsMagic, "a tile's component parts (lidarscope-cli classify --component-parts)",
            out.tile, out.settings);
  out.parts.resize(in.count(kPartBytes));
  for (ComponentPart& part : out.parts) {
    part.root = in.key();
    part.sums.origin = in.key();
    part.sums.low = in.key();
    part.sums.high = in.key();
    part.sums.count = in.get<std::int64_t>();
    for (std::int64_t& sum : part.sums.first) {
      sum = in.get<std::int64_t>();
    }
    for (std::int64_t& sum : part.sums.second) {
      sum = in.get<std::int64_t>();
    }
    part.band.resize(in.count(kKeyBytes));
    for (VoxelKey& key : part.band) {
      key = in.key();
    }
  }
  in.end();
  return out;
}

void TileJoinedComponents::save(const std::string& path) const {
  Bytes out;
  putHeader(out, kJoinedMagic, tile, settings);
  io::storeLittle(out, joinId);
  // In key order: the same join writes the same bytes.
  std::vector<std::pair<std::uint64_t, ComponentShape>> sorted;
  sorted.reserve(shapes.size());
  for (const auto& [key, shape] : shapes) {
    sorted.emplace_back(key.packed(), shape);
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  io::storeLittle(out, static_cast<std::uint64_t>(sorted.size()));
  for (const auto& [packed, shape] : sorted) {
    putKey(out, VoxelKey::unpack(packed));
    io::storeLittle(out, shape.verticalExtent);
    io::storeLittle(out, shape.horizontalExtent);
    io::storeLittle(out, shape.verticality);
  }
  writeAll(path, out);
}

TileJoinedComponents TileJoinedComponents::load(const std::string& path) {
  ByteReader in(path);
  TileJoinedComponents out;
  getHeader(in, kJoinedMagic, "a tile's joined components (lidarscope-cli join-components)",
            out.tile, out.settings);
  out.joinId = in.get<std::uint64_t>();
  const std::uint64_t count = in.count(kShapeBytes);
  out.shapes.reserve(count);
  for (std::uint64_t e = 0; e < count; ++e) {
    const VoxelKey key = in.key();
    ComponentShape shape;
    shape.verticalExtent = in.get<float>();
    shape.horizontalExtent = in.get<float>();
    shape.verticality = in.get<float>();
    out.shapes.emplace(key, shape);
  }
  in.end();
  return out;
}

std::vector<TileJoinedComponents> joinComponentParts(const std::vector<TileComponentParts>& tiles,
                                                     std::uint64_t joinId) {
  std::vector<std::size_t> firstPart(tiles.size() + 1, 0);
  std::set<TileKey> seen;
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    if (tiles[t].settings != tiles[0].settings) {
      throw ParameterError(tiles[t].tile.name() + "'s parts were computed with " +
                           tiles[t].settings.describe() + ", " + tiles[0].tile.name() + "'s with " +
                           tiles[0].settings.describe());
    }
    if (!seen.insert(tiles[t].tile).second) {
      throw ParameterError(tiles[t].tile.name() + "'s parts are given twice");
    }
    firstPart[t + 1] = firstPart[t] + tiles[t].parts.size();
  }
  const std::size_t partCount = firstPart.back();
  if (partCount >= std::numeric_limits<std::uint32_t>::max()) {
    throw ParameterError("too many component parts to join: " + std::to_string(partCount));
  }
  // Parts that hold the same band voxel belong to one component: sort the (voxel, part) pairs
  // and unite each run of one voxel.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> bandVoxels;
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    for (std::size_t p = 0; p < tiles[t].parts.size(); ++p) {
      for (const VoxelKey& key : tiles[t].parts[p].band) {
        bandVoxels.emplace_back(key.packed(), static_cast<std::uint32_t>(firstPart[t] + p));
      }
    }
  }
  std::sort(bandVoxels.begin(), bandVoxels.end());
  DisjointSets sets(partCount);
  for (std::size_t e = 1; e < bandVoxels.size(); ++e) {
    if (bandVoxels[e].first == bandVoxels[e - 1].first) {
      sets.join(bandVoxels[e].second, bandVoxels[e - 1].second);
    }
  }
  std::vector<ComponentSums> whole(partCount);
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    for (std::size_t p = 0; p < tiles[t].parts.size(); ++p) {
      const auto part = static_cast<std::uint32_t>(firstPart[t] + p);
      whole[sets.find(part)].merge(tiles[t].parts[p].sums);
    }
  }
  const double voxel = tiles.empty() ? 0.0 : tiles[0].settings.voxelSize;
  std::vector<TileJoinedComponents> out(tiles.size());
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    out[t].tile = tiles[t].tile;
    out[t].settings = tiles[t].settings;
    out[t].joinId = joinId;
    out[t].shapes.reserve(tiles[t].parts.size());
    for (std::size_t p = 0; p < tiles[t].parts.size(); ++p) {
      const auto part = static_cast<std::uint32_t>(firstPart[t] + p);
      out[t].shapes.emplace(tiles[t].parts[p].root, whole[sets.find(part)].shape(voxel));
    }
  }
  return out;
}

}  // namespace lidarscope::core
