#pragma once
// The in-memory point cloud every part of LidarScope reads and annotates.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/LasMetadata.h"
#include "core/cloud/PointField.h"

namespace lidarscope::core {

/// Axis-aligned bounds in world coordinates (metres). Empty when the cloud has no points.
struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  bool empty = true;
  Eigen::Vector3d extent() const {
    return empty ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min);
  }
};

/// LAS integer quantisation (world = integer * scale + offset), kept so that LAS -> cloud -> LAS
/// reproduces the integers exactly.
struct Quantization {
  Eigen::Vector3d scale = Eigen::Vector3d::Constant(0.001);
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  bool operator==(const Quantization& other) const {
    return scale == other.scale && offset == other.offset;
  }
};

/// Points as three float columns (structure of arrays) relative to a double-precision origin, plus
/// any number of named typed fields of the same length. Copies of a cloud share its positions
/// until one of them writes to them (copy on write), so a copy that adds fields (the window's
/// analysis of a loaded cloud) costs no position bytes.
///
/// Why an origin: lidar coordinates are often UTM-sized (1e5..1e6 m) where float resolution is
/// 1-6 cm. world = origin + local; the origin is 0 for clouds near the origin and the floor of the
/// first point otherwise (see chooseOrigin), so local coordinates stay small and exact.
/// Memory: 12 bytes per point plus each field's element size (bytesPerPoint()).
/// Not thread-safe for concurrent mutation; concurrent reads are fine. Workers that write
/// positions in parallel do so after one thread has resized the cloud (which gives it its own).
class PointCloud {
 public:
  PointCloud() = default;
  /// A copy of `source`'s positions and metadata whose fields read source's (as computed
  /// fields) instead of copying them: 12 bytes a point. Writing to such a field through
  /// fieldOrAdd() gives it a column of its own first.
  static PointCloud sharingFields(std::shared_ptr<const PointCloud> source);

  std::size_t size() const noexcept { return x().size(); }
  bool empty() const noexcept { return x().empty(); }
  /// Resizes positions and every field (new elements are zero).
  void resize(std::size_t size);
  void reserve(std::size_t size);

  // Writable access gives this cloud its own positions first (copy on write).
  std::vector<float>& x() { return ownPositions().x; }
  std::vector<float>& y() { return ownPositions().y; }
  std::vector<float>& z() { return ownPositions().z; }
  const std::vector<float>& x() const noexcept { return positions().x; }
  const std::vector<float>& y() const noexcept { return positions().y; }
  const std::vector<float>& z() const noexcept { return positions().z; }

  Eigen::Vector3f localPoint(std::size_t i) const {
    const Positions& p = positions();
    return {p.x[i], p.y[i], p.z[i]};
  }
  Eigen::Vector3d worldPoint(std::size_t i) const {
    const Positions& p = positions();
    return m_origin + Eigen::Vector3d(p.x[i], p.y[i], p.z[i]);
  }
  /// Sets point i from world coordinates (origin must already be chosen).
  void setWorldPoint(std::size_t i, const Eigen::Vector3d& world);

  const Eigen::Vector3d& origin() const noexcept { return m_origin; }
  void setOrigin(const Eigen::Vector3d& origin) { m_origin = origin; }
  /// The origin rule every reader applies to the first point it reads.
  static Eigen::Vector3d chooseOrigin(const Eigen::Vector3d& firstWorldPoint);

  /// Adds a zero-filled field; throws std::invalid_argument if the name exists.
  PointField& addField(const std::string& name, ScalarType type);
  /// Returns the field, adding it (zero-filled) if absent; throws if it exists with another type.
  /// A computed field becomes a column (its values kept), so that the caller may write to it.
  PointField& fieldOrAdd(const std::string& name, ScalarType type);
  /// Adds `field` (a column or a computed field of the cloud's size), replacing a field of that
  /// name in its place; throws std::invalid_argument when its size differs.
  PointField& putField(PointField field);
  PointField* findField(std::string_view name) noexcept;
  const PointField* findField(std::string_view name) const noexcept;
  /// Throws std::out_of_range naming the missing field.
  const PointField& field(std::string_view name) const;
  PointField& field(std::string_view name);
  bool removeField(std::string_view name);
  /// Removes every field not named (x, y, z are not fields and always stay). Throws
  /// std::invalid_argument naming a name the cloud lacks, and the fields it has.
  void keepOnlyFields(const std::vector<std::string>& names);
  const std::vector<PointField>& fields() const noexcept { return m_fields; }
  std::vector<PointField>& fields() noexcept { return m_fields; }
  /// Marks the fields the cloud has now as its input's (a reader's last step): results computed
  /// later never take their names (resultName). Copies keep the marks.
  void markFieldsAsInput();
  /// What a computed result called `name` is named in this cloud: `name`, or "lidarscope_" +
  /// name when the input has a field of that name (Oakland's own `confidence` stays beside the
  /// classifier's `lidarscope_confidence`), so a result never shadows the file's data.
  std::string resultName(std::string_view name) const;

  std::size_t bytesPerPoint() const noexcept;
  Bounds bounds() const;

  /// Removes points whose coordinates are NaN or infinite; returns how many were removed.
  std::size_t removeNonFinitePoints();
  /// Keeps points i with keep[i] != 0.
  void compact(const std::vector<unsigned char>& keep);
  /// Appends other's points (world coordinates preserved); fields must match by name and type.
  void append(const PointCloud& other);

  /// Sensor position in world coordinates when the file says (PCD VIEWPOINT, known scanners).
  std::optional<Eigen::Vector3d> sensorOrigin;
  /// Quantisation of the LAS file this cloud came from, reused when writing LAS.
  std::optional<Quantization> quantization;
  /// Records and point format of the LAS/LAZ file this cloud came from, kept when writing LAS/LAZ.
  std::optional<LasMetadata> las;

  /// Same world coordinates bit for bit and identical fields (order included).
  bool sameContent(const PointCloud& other) const;

 private:
  struct Positions {
    std::vector<float> x;
    std::vector<float> y;
    std::vector<float> z;
  };
  const Positions& positions() const noexcept;
  /// This cloud's own positions: created, or copied from those it shares, first.
  Positions& ownPositions();

  Eigen::Vector3d m_origin = Eigen::Vector3d::Zero();
  std::shared_ptr<Positions> m_positions;  // null: no points (a new or moved-from cloud)
  std::vector<PointField> m_fields;
  std::vector<std::string> m_inputFields;  // the names markFieldsAsInput() saw
};

}  // namespace lidarscope::core
