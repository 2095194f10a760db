#include "core/playback/StreamingClassifier.h"

#include <string>

#include "core/common/Error.h"
#include "core/support/CubeReader.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {

std::string_view streamingMethodName(StreamingMethod method) noexcept {
  return method == StreamingMethod::Direct ? "direct" : "incremental";
}

StreamingMethod parseStreamingMethod(std::string_view name) {
  if (name == "direct") {
    return StreamingMethod::Direct;
  }
  if (name == "incremental") {
    return StreamingMethod::Incremental;
  }
  throw ParameterError("unknown streaming method '" + std::string(name) + "' (direct, incremental)");
}

StreamingClassifier::StreamingClassifier(const AnalysisSettings& settings, StreamingMethod method,
                                         const MixtureModel& model)
    : m_settings(settings), m_method(method), m_model(model), m_grid((settings.validate(), settings.voxelSize)) {
  m_halfWidth = supportHalfWidth(settings.supportRadius, settings.voxelSize);
  m_classes.names = model.classNames;
}

bool StreamingClassifier::mark(std::uint32_t v) {
  if (m_stamp[v] == m_generation) {
    return false;
  }
  m_stamp[v] = m_generation;
  return true;
}

const ChunkUpdate& StreamingClassifier::ingest(const float* x, const float* y, const float* z, std::size_t count) {
  m_update = ChunkUpdate{};
  m_update.points = count;
  if (count == 0) {
    return m_update;
  }
  const int h = m_halfWidth;
  // The moments of the existing voxels this chunk will touch, before it (incremental only).
  ++m_generation;
  m_before.clear();
  if (m_method == StreamingMethod::Incremental) {
    for (std::size_t p = 0; p < count; ++p) {
      if (const auto v = m_grid.find(m_grid.keyOf({x[p], y[p], z[p]})); v && mark(*v)) {
        m_before.emplace_back(*v, m_grid.fixedMoments(*v));
      }
    }
  }
  const std::size_t firstPoint = m_grid.pointCount();
  const auto firstNew = static_cast<std::uint32_t>(m_grid.insertPoints(x, y, z, count));
  const std::size_t voxels = m_grid.voxelCount();
  m_sums.resize(voxels);
  m_features.resize(voxels);
  m_classes.label.resize(voxels, kUnknownClass);
  m_classes.confidence.resize(voxels, 0.0F);
  m_stamp.resize(voxels, 0);
  m_update.newVoxels = voxels - firstNew;

  // Touched voxels: every voxel that received a point (new ones included).
  ++m_generation;
  std::vector<std::uint32_t> touched;
  for (std::size_t p = firstPoint; p < m_grid.pointCount(); ++p) {
    const std::uint32_t v = m_grid.pointVoxel()[p];
    if (mark(v)) {
      touched.push_back(v);
    }
  }
  m_update.touchedVoxels = touched.size();

  // Dirty voxels: occupied voxels whose cube holds a touched voxel (the cube is symmetric).
  ++m_generation;
  const auto visitCube = [&](std::uint32_t centre, auto&& onVoxel) {
    const VoxelKey c = m_grid.key(centre);
    for (std::int32_t dk = -h; dk <= h; ++dk) {
      for (std::int32_t dj = -h; dj <= h; ++dj) {
        for (std::int32_t di = -h; di <= h; ++di) {
          ++m_update.reads;
          if (const auto u = m_grid.find({c.i + di, c.j + dj, c.k + dk})) {
            onVoxel(*u);
          }
        }
      }
    }
  };
  if (m_method == StreamingMethod::Incremental) {
    // Old voxels: sums += the change of every touched voxel in their cube. A new voxel's cube is
    // visited once for both: its full moments go to the old voxels around it, and theirs (final,
    // new ones included) make its own sum.
    std::size_t b = 0;
    for (std::uint32_t t : touched) {
      const bool isNew = t >= firstNew;
      FixedMoments delta = m_grid.fixedMoments(t);
      if (!isNew) {
        // Both passes walk the chunk's points in order and keep first visits, so the old touched
        // voxels come in m_before's order.
        delta -= m_before[b++].second;
      }
      FixedMoments own;
      visitCube(t, [&](std::uint32_t u) {
        if (u < firstNew) {
          m_sums[u] += delta;
        }
        if (isNew) {
          own += m_grid.fixedMoments(u);
        }
        if (mark(u)) {
          m_update.dirty.push_back(u);
        }
      });
      if (isNew) {
        m_sums[t] = own;
      }
    }
  } else {
    for (std::uint32_t t : touched) {
      visitCube(t, [&](std::uint32_t u) {
        if (mark(u)) {
          m_update.dirty.push_back(u);
        }
      });
    }
    for (std::uint32_t u : m_update.dirty) {
      FixedMoments sums;
      m_update.reads += detail::accumulateCube(m_grid, m_grid.key(u), h, sums);
      m_sums[u] = sums;
    }
  }
  m_update.dirtyVoxels = m_update.dirty.size();
  updateFeatures();
  return m_update;
}

void StreamingClassifier::updateFeatures() {
  const auto& dirty = m_update.dirty;
  m_scratchFeatures.resize(dirty.size());
  for (std::size_t d = 0; d < dirty.size(); ++d) {
    const std::uint32_t v = dirty[d];
    const Moments m = m_grid.decode(m_sums[v], m_grid.key(v));
    EigenFeature f;
    if (m.n >= static_cast<double>(m_settings.minSupportPoints)) {
      f = decompose(m.covariance());
      f.mean = (m_grid.centre(m_grid.key(v)) + m.mean()).cast<float>();
    }
    f.supportPoints = static_cast<std::uint32_t>(m.n);
    m_features[v] = f;
    m_scratchFeatures[d] = f;
  }
  classifyByMixtures(m_model, m_scratchFeatures, m_model.usePriors, 1, m_scratchClasses);
  m_update.classified.resize(dirty.size());
  for (std::size_t d = 0; d < dirty.size(); ++d) {
    m_classes.label[dirty[d]] = m_scratchClasses.label[d];
    m_classes.confidence[dirty[d]] = m_scratchClasses.confidence[d];
    m_update.classified[d] = m_scratchClasses.label[d] != kUnknownClass ? 1 : 0;
  }
}

}  // namespace lidarscope::core
