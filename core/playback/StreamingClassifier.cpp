#include "core/playback/StreamingClassifier.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "core/common/HugePages.h"
#include "core/common/Parallel.h"
#include "core/support/SupportSums.h"

namespace lidarscope::core {

namespace {
/// Dirty voxels from which features and classes are computed on all the settings' threads.
constexpr std::size_t kParallelDirtyVoxels = 4096;
/// Chunks from which the insert runs on two workers, and the parts the grid's hash takes them in
/// (the follower takes each part's row index entries, touched voxels and moments while the next is
/// hashed).
constexpr std::size_t kOverlappedInsertPoints = 8192;
constexpr std::size_t kOverlappedInsertPart = 2048;
}  // namespace

StreamingClassifier::StreamingClassifier(const AnalysisSettings& settings, SupportMethod method,
                                         const MixtureModel& model)
    : m_settings(settings),
      m_posterior(model, model.usePriors),
      m_grid((settings.validate(), settings.voxelSize)),
      m_support(method, supportHalfWidth(settings.supportRadius, settings.voxelSize),
                settings.scanAxis, settings.threads) {
  m_classes.names = model.classNames;
}

void StreamingClassifier::reset() {
  m_grid.reset();
  m_support.reset();
  m_classes.label.clear();
  m_classes.confidence.clear();
  clearUpdate();
}

void StreamingClassifier::clearUpdate() {
  // The lists keep their memory from chunk to chunk.
  std::vector<std::uint32_t> dirty = std::move(m_update.dirty);
  std::vector<std::uint8_t> classified = std::move(m_update.classified);
  m_update = ChunkUpdate{};
  m_update.dirty = std::move(dirty);
  m_update.dirty.clear();
  m_update.classified = std::move(classified);
  m_update.classified.clear();
}

EigenFeature StreamingClassifier::feature(std::uint32_t voxel) const {
  EigenFeature out;
  eigenFeaturesOfVoxels(m_grid, m_support.sums(), &voxel, 1, m_settings.minSupportPoints, &out);
  return out;
}

void StreamingClassifier::prefaultAhead(std::size_t newVoxels, std::size_t newPoints) {
  m_prefaulter.keepAhead(m_grid.keys(), newVoxels);
  m_prefaulter.keepAhead(m_grid.allFixedMoments(), newVoxels);
  m_prefaulter.keepAhead(m_grid.pointVoxel(), newPoints);
  m_support.prefaultAhead(m_prefaulter, newVoxels);
  m_prefaulter.keepAhead(m_classes.label, newVoxels);
  m_prefaulter.keepAhead(m_classes.confidence, newVoxels);
}

void StreamingClassifier::followInsert(const float* x, const float* y, const float* z,
                                       std::size_t chunkFirstPoint, std::size_t fromPoint,
                                       std::size_t toPoint, std::size_t fromVoxel,
                                       std::size_t toVoxel, const InsertView& view) {
  m_support.addVoxels(view.keys, fromVoxel, toVoxel);
  m_classes.label.resize(toVoxel, kUnknownClass);
  m_classes.confidence.resize(toVoxel, 0.0F);
  // Touched voxels: every voxel that received a point (new ones included), told to the support
  // before the points' moments are added.
  for (std::size_t p = fromPoint; p < toPoint; ++p) {
    m_support.touch(m_grid, view.pointVoxel[p]);
  }
  const std::size_t offset = fromPoint - chunkFirstPoint;
  m_grid.addMoments(x + offset, y + offset, z + offset, fromPoint, toPoint - fromPoint);
}

std::uint32_t StreamingClassifier::insertChunk(const float* x, const float* y, const float* z,
                                               std::size_t count) {
  // The whole chunk is checked first (its points and their count), so a bad one changes nothing.
  m_grid.checkPoints(x, y, z, count);
  const std::size_t firstPoint = m_grid.pointCount();
  const auto firstNew = static_cast<std::uint32_t>(m_grid.voxelCount());
  m_support.beginChunk(firstNew);
  // Side by side only when nothing the follower reads can move while the grid appends (at most
  // one new voxel per point).
  const bool staysInPlace = m_grid.keys().capacity() >= firstNew + count &&
                            m_grid.allFixedMoments().capacity() >= firstNew + count &&
                            m_grid.pointVoxel().capacity() >= firstPoint + count;
  const InsertView view{m_grid.keys().data(), m_grid.pointVoxel().data()};
  if (count < kOverlappedInsertPoints || effectiveThreads(m_settings.threads) < 2 ||
      !staysInPlace) {
    m_grid.assignVoxels(x, y, z, count);
    const InsertView grown{m_grid.keys().data(), m_grid.pointVoxel().data()};
    followInsert(x, y, z, firstPoint, firstPoint, m_grid.pointCount(), firstNew,
                 m_grid.voxelCount(), grown);
  } else {
    // Finding the points' voxels (the grid's hash) is serial, so the rest follows on the other
    // worker: the grid takes the chunk in parts and publishes its point and voxel counts after
    // each; the follower inserts the new voxels into the row index, lists the touched ones and
    // adds the moments.
    std::atomic<std::size_t> publishedPoints{firstPoint};
    std::atomic<std::size_t> publishedVoxels{firstNew};
    std::atomic<bool> gridDone{false};
    const auto grid = [&] {
      struct Finish {
        std::atomic<bool>& done;
        ~Finish() { done.store(true, std::memory_order_release); }  // also when a part throws
      } finish{gridDone};
      for (std::size_t start = 0; start < count; start += kOverlappedInsertPart) {
        const std::size_t n = std::min(kOverlappedInsertPart, count - start);
        m_grid.assignVoxels(x + start, y + start, z + start, n);
        publishedVoxels.store(m_grid.voxelCount(), std::memory_order_release);
        publishedPoints.store(firstPoint + start + n, std::memory_order_release);
      }
    };
    const auto follow = [&] {
      std::size_t points = firstPoint;
      std::size_t voxels = firstNew;
      for (;;) {
        const bool last = gridDone.load(std::memory_order_acquire);
        const std::size_t pointsUpto = publishedPoints.load(std::memory_order_acquire);
        const std::size_t voxelsUpto = publishedVoxels.load(std::memory_order_acquire);
        if (pointsUpto > points) {
          followInsert(x, y, z, firstPoint, points, pointsUpto, voxels, voxelsUpto, view);
          points = pointsUpto;
          voxels = voxelsUpto;
        }
        if (last) {
          return;  // the counts were read after the grid's last part: nothing more will come
        }
        if (pointsUpto == points) {
          std::this_thread::yield();
        }
      }
    };
    runBeside(grid, follow, m_settings.threads);
  }
  return firstNew;
}

const ChunkUpdate& StreamingClassifier::ingest(const float* x, const float* y, const float* z,
                                               std::size_t count) {
  clearUpdate();
  m_update.points = count;
  if (count == 0) {
    return m_update;
  }
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point from, Clock::time_point to) {
    return std::chrono::duration<double>(to - from).count();
  };
  const Clock::time_point started = Clock::now();
  const std::size_t firstPoint = m_grid.pointCount();
  // Address space for a few million voxels and points up front (at most one new voxel per point):
  // growing by copying would first-touch every page again; reserved pages cost nothing until
  // written.
  if (const std::size_t most = m_grid.voxelCount() + count;
      m_grid.keys().capacity() < most || m_grid.pointVoxel().capacity() < firstPoint + count) {
    const std::size_t room = std::max<std::size_t>(most * 2, std::size_t{1} << 22);
    m_grid.reserve(room, std::max<std::size_t>((firstPoint + count) * 2, std::size_t{1} << 23));
    m_support.reserve(room);
    reserveHuge(m_classes.label, room);
    reserveHuge(m_classes.confidence, room);
  }
  const std::uint32_t firstNew = insertChunk(x, y, z, count);
  const std::size_t voxels = m_grid.voxelCount();
  m_update.newVoxels = voxels - firstNew;
  m_update.touchedVoxels = m_support.touched().size();
  prefaultAhead(voxels - firstNew, count);
  const Clock::time_point inserted = Clock::now();
  m_update.seconds.insert = seconds(started, inserted);
  const SupportUpdate& support = m_support.update(m_grid);
  m_update.dirty = support.dirty;
  m_update.dirtyVoxels = support.dirty.size();
  m_update.reads = support.reads;
  m_update.reused = support.reused;
  m_update.slabs = support.slabs;
  m_update.seconds.support = seconds(inserted, Clock::now());
  updateFeatures();
  return m_update;
}

void StreamingClassifier::updateFeatures() {
  const auto started = std::chrono::steady_clock::now();
  const auto& dirty = m_update.dirty;
  m_update.classified.resize(dirty.size());
  // Features and class of each dirty voxel in one pass, written straight to the voxel. Each voxel
  // on its own, so any split over threads gives the same result; small chunks stay on the calling
  // thread, where handing work over would cost more than it saves. The pass's wall time is split
  // between the two phases as the workers' own time was.
  const int threads = dirty.size() < kParallelDirtyVoxels ? 1 : m_settings.threads;
  std::atomic<std::int64_t> featureNanoseconds{0};
  std::atomic<std::int64_t> classNanoseconds{0};
  parallelChunks(dirty.size(), kParallelDirtyVoxels / 2, threads,
                 [&](std::size_t begin, std::size_t end) {
                   using Clock = std::chrono::steady_clock;
                   const auto nanoseconds = [](Clock::time_point from, Clock::time_point to) {
                     return std::chrono::duration_cast<std::chrono::nanoseconds>(to - from).count();
                   };
                   constexpr std::size_t kBatch = 256;
                   EigenFeature batch[kBatch];
                   std::uint8_t labels[kBatch];
                   float confidences[kBatch];
                   MixturePosterior posterior = m_posterior;  // its scratch is its own
                   std::int64_t featureTime = 0;
                   std::int64_t classTime = 0;
                   for (std::size_t first = begin; first < end; first += kBatch) {
                     const std::size_t n = std::min(kBatch, end - first);
                     const Clock::time_point t0 = Clock::now();
                     eigenFeaturesOfVoxels(m_grid, m_support.sums(), dirty.data() + first, n,
                                           m_settings.minSupportPoints, batch);
                     const Clock::time_point t1 = Clock::now();
                     posterior.classify(batch, n, labels, confidences);
                     for (std::size_t i = 0; i < n; ++i) {
                       const std::uint32_t v = dirty[first + i];
                       m_classes.label[v] = labels[i];
                       m_classes.confidence[v] = confidences[i];
                       m_update.classified[first + i] = labels[i] != kUnknownClass ? 1 : 0;
                     }
                     featureTime += nanoseconds(t0, t1);
                     classTime += nanoseconds(t1, Clock::now());
                   }
                   featureNanoseconds += featureTime;
                   classNanoseconds += classTime;
                 });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto both = static_cast<double>(featureNanoseconds + classNanoseconds);
  const double featureShare = both > 0.0 ? static_cast<double>(featureNanoseconds) / both : 0.5;
  m_update.seconds.features = wall * featureShare;
  m_update.seconds.classes = wall - m_update.seconds.features;
}

}  // namespace lidarscope::core
