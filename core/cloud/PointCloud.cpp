#include "core/cloud/PointCloud.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/common/HugePages.h"

namespace lidarscope::core {

const PointCloud::Positions& PointCloud::positions() const noexcept {
  static const Positions kNone;
  return m_positions ? *m_positions : kNone;
}

PointCloud::Positions& PointCloud::ownPositions() {
  if (!m_positions) {
    m_positions = std::make_shared<Positions>();
  } else if (m_positions.use_count() > 1) {
    m_positions = std::make_shared<Positions>(*m_positions);
  }
  return *m_positions;
}

void PointCloud::resize(std::size_t size) {
  Positions& p = ownPositions();
  resizeHuge(p.x, size);
  resizeHuge(p.y, size);
  resizeHuge(p.z, size);
  for (auto& field : m_fields) {
    field.resize(size);
  }
}

void PointCloud::reserve(std::size_t size) {
  Positions& p = ownPositions();
  reserveHuge(p.x, size);
  reserveHuge(p.y, size);
  reserveHuge(p.z, size);
  for (auto& field : m_fields) {
    field.reserve(size);
  }
}

void PointCloud::setWorldPoint(std::size_t i, const Eigen::Vector3d& world) {
  Positions& p = ownPositions();
  p.x[i] = static_cast<float>(world.x() - m_origin.x());
  p.y[i] = static_cast<float>(world.y() - m_origin.y());
  p.z[i] = static_cast<float>(world.z() - m_origin.z());
}

Eigen::Vector3d PointCloud::chooseOrigin(const Eigen::Vector3d& firstWorldPoint) {
  // Below 10 km float keeps ~1 mm; beyond, shift to an integer origin so local values stay small.
  constexpr double kShiftBeyond = 1.0e4;
  if (!firstWorldPoint.allFinite() || firstWorldPoint.cwiseAbs().maxCoeff() < kShiftBeyond) {
    return Eigen::Vector3d::Zero();
  }
  return firstWorldPoint.array().floor().matrix();
}

PointField& PointCloud::addField(const std::string& name, ScalarType type) {
  if (findField(name) != nullptr) {
    throw std::invalid_argument("field '" + name + "' already exists");
  }
  m_fields.emplace_back(name, type, size());
  return m_fields.back();
}

PointField& PointCloud::fieldOrAdd(const std::string& name, ScalarType type) {
  if (PointField* existing = findField(name)) {
    if (existing->type() != type) {
      throw std::invalid_argument("field '" + name + "' exists with type " +
                                  std::string(scalarName(existing->type())));
    }
    existing->materialize();
    return *existing;
  }
  return addField(name, type);
}

namespace {
/// A field of another cloud, read in place.
class SharedColumn final : public FieldSource {
 public:
  SharedColumn(std::shared_ptr<const PointCloud> cloud, std::size_t field)
      : m_cloud(std::move(cloud)), m_field(field) {}
  void fill(std::size_t first, std::size_t count, std::byte* out) const override {
    const PointField& field = m_cloud->fields()[m_field];
    std::vector<std::byte> scratch;
    std::memcpy(out, field.range(first, count, scratch), count * field.elementSize());
  }

 private:
  std::shared_ptr<const PointCloud> m_cloud;
  std::size_t m_field;
};
}  // namespace

PointCloud PointCloud::sharingFields(std::shared_ptr<const PointCloud> source) {
  PointCloud cloud;  // positions shared too, until either cloud writes to them
  cloud.m_origin = source->m_origin;
  cloud.m_positions = source->m_positions;
  cloud.sensorOrigin = source->sensorOrigin;
  cloud.quantization = source->quantization;
  cloud.las = source->las;
  cloud.m_inputFields = source->m_inputFields;
  for (std::size_t f = 0; f < source->m_fields.size(); ++f) {
    const PointField& field = source->m_fields[f];
    cloud.m_fields.push_back(PointField::computed(field.name(), field.type(), field.size(),
                                                  std::make_shared<SharedColumn>(source, f)));
  }
  return cloud;
}

void PointCloud::markFieldsAsInput() {
  m_inputFields.clear();
  for (const PointField& field : m_fields) {
    m_inputFields.push_back(field.name());
  }
}

std::string PointCloud::resultName(std::string_view name) const {
  const bool taken =
      std::find(m_inputFields.begin(), m_inputFields.end(), name) != m_inputFields.end();
  return taken ? "lidarscope_" + std::string(name) : std::string(name);
}

PointField& PointCloud::putField(PointField field) {
  if (field.size() != size()) {
    throw std::invalid_argument("field '" + field.name() + "' has " + std::to_string(field.size()) +
                                " elements for " + std::to_string(size()) + " points");
  }
  if (PointField* existing = findField(field.name())) {
    *existing = std::move(field);
    return *existing;
  }
  m_fields.push_back(std::move(field));
  return m_fields.back();
}

PointField* PointCloud::findField(std::string_view name) noexcept {
  for (auto& field : m_fields) {
    if (field.name() == name) {
      return &field;
    }
  }
  return nullptr;
}

const PointField* PointCloud::findField(std::string_view name) const noexcept {
  return const_cast<PointCloud*>(this)->findField(name);
}

const PointField& PointCloud::field(std::string_view name) const {
  if (const PointField* found = findField(name)) {
    return *found;
  }
  throw std::out_of_range("the cloud has no field '" + std::string(name) + "'");
}

PointField& PointCloud::field(std::string_view name) {
  return const_cast<PointField&>(static_cast<const PointCloud*>(this)->field(name));
}

void PointCloud::keepOnlyFields(const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (findField(name) == nullptr) {
      std::string available;
      for (const auto& field : m_fields) {
        available += (available.empty() ? "" : ", ") + field.name();
      }
      throw std::invalid_argument("the cloud has no field '" + name + "' (it has " +
                                  (available.empty() ? std::string("none") : available) + ")");
    }
  }
  m_fields.erase(std::remove_if(m_fields.begin(), m_fields.end(),
                                [&names](const PointField& field) {
                                  return std::find(names.begin(), names.end(), field.name()) ==
                                         names.end();
                                }),
                 m_fields.end());
}

bool PointCloud::removeField(std::string_view name) {
  for (auto it = m_fields.begin(); it != m_fields.end(); ++it) {
    if (it->name() == name) {
      m_fields.erase(it);
      return true;
    }
  }
  return false;
}

std::size_t PointCloud::bytesPerPoint() const noexcept {
  std::size_t bytes = 3 * sizeof(float);
  for (const auto& field : m_fields) {
    bytes += field.elementSize();
  }
  return bytes;
}

Bounds PointCloud::bounds() const {
  Bounds result;
  if (empty()) {
    return result;
  }
  Eigen::Vector3f low = localPoint(0);
  Eigen::Vector3f high = low;
  for (std::size_t i = 1; i < size(); ++i) {
    const Eigen::Vector3f p = localPoint(i);
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  result.min = m_origin + low.cast<double>();
  result.max = m_origin + high.cast<double>();
  result.empty = false;
  return result;
}

std::size_t PointCloud::removeNonFinitePoints() {
  const Positions& p = positions();
  const auto finite = [&p](std::size_t i) {
    return std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i]);
  };
  // Clean clouds, the usual case, need no mask (and pay no first touch of one).
  std::size_t first = 0;
  while (first < size() && finite(first)) {
    ++first;
  }
  if (first == size()) {
    return 0;
  }
  std::vector<unsigned char> keep(size(), 1);
  std::size_t removed = 0;
  for (std::size_t i = first; i < size(); ++i) {
    keep[i] = finite(i) ? 1 : 0;
    removed += keep[i] ? 0 : 1;
  }
  compact(keep);
  return removed;
}

void PointCloud::compact(const std::vector<unsigned char>& keep) {
  Positions& p = ownPositions();
  std::size_t out = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i] != 0) {
      p.x[out] = p.x[i];
      p.y[out] = p.y[i];
      p.z[out] = p.z[i];
      ++out;
    }
  }
  p.x.resize(out);
  p.y.resize(out);
  p.z.resize(out);
  for (auto& field : m_fields) {
    field.compact(keep);
  }
}

void PointCloud::append(const PointCloud& other) {
  if (empty()) {
    // An empty cloud adopts the other's origin and schema, so blocks can be concatenated.
    m_origin = other.m_origin;
    m_fields.clear();
    for (const auto& field : other.m_fields) {
      m_fields.emplace_back(field.name(), field.type(), 0);
    }
  }
  if (other.m_fields.size() != m_fields.size()) {
    throw std::invalid_argument("cannot append clouds with different fields");
  }
  for (std::size_t f = 0; f < m_fields.size(); ++f) {
    if (m_fields[f].name() != other.m_fields[f].name() ||
        m_fields[f].type() != other.m_fields[f].type()) {
      throw std::invalid_argument("cannot append: field '" + other.m_fields[f].name() +
                                  "' differs");
    }
  }
  const std::size_t start = size();
  resize(start + other.size());
  for (std::size_t i = 0; i < other.size(); ++i) {
    setWorldPoint(start + i, other.worldPoint(i));
  }
  for (std::size_t f = 0; f < m_fields.size(); ++f) {
    const auto width = m_fields[f].elementSize();
    std::memcpy(m_fields[f].bytes() + start * width, other.m_fields[f].bytes(),
                other.size() * width);
  }
}

bool PointCloud::sameContent(const PointCloud& other) const {
  if (size() != other.size() || m_fields != other.m_fields) {
    return false;
  }
  for (std::size_t i = 0; i < size(); ++i) {
    if (worldPoint(i) != other.worldPoint(i)) {
      return false;
    }
  }
  return true;
}

}  // namespace lidarscope::core
