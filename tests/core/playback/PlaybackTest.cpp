// Streaming: the incremental result equals the batch result on the same points (sums bit for
// bit, features, classes), for both update methods and any chunking; latency bookkeeping.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/classify/MixtureClassifier.h"
#include "core/common/Error.h"
#include "core/common/Resources.h"
#include "core/io/CloudIo.h"
#include "core/playback/Playback.h"
#include "core/playback/StreamingClassifier.h"
#include "core/playback/SustainableRate.h"
#include "core/support/SupportSums.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"

namespace lidarscope::core {
namespace {

PointCloud scene() {
  PointCloud cloud = test::flatGround(6000, 8, 8, 0.02, 61);
  cloud.append(test::noisySegment(1500, 3.0, 0.01, 62));
  cloud.append(test::uniformBall(1500, 0.8, 63));
  return cloud;
}

/// The scene turned on its side (y and z swapped): a wall, whose rows spread over layers (z).
PointCloud wallScene() {
  const PointCloud ground = scene();
  PointCloud wall;
  wall.resize(ground.size());
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const Eigen::Vector3d p = ground.worldPoint(i);
    wall.setWorldPoint(i, Eigen::Vector3d(p.x(), p.z(), p.y()));
  }
  return wall;
}

/// Playback of the scene at r = 0.3 m: `rate` points/s in chunks of at least `chunk`.
PlaybackOptions sceneOptions(double rate, std::size_t chunk, bool adaptive = false) {
  PlaybackOptions options;
  options.settings.supportRadius = 0.3;
  options.rate = rate;
  options.chunkPoints = chunk;
  options.adaptiveChunks = adaptive;
  return options;
}

/// Streams `cloud` in chunks and compares everything with the batch result; returns the most
/// slabs a chunk was split into.
std::size_t expectSameAsBatch(const PointCloud& cloud, SupportMethod method, std::size_t chunk,
                              int threads = 0) {
  AnalysisSettings settings;
  settings.voxelSize = 0.1;
  settings.supportRadius = 0.3;
  settings.threads = threads;
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  StreamingClassifier stream(settings, method, model);
  std::size_t slabs = 0;
  for (std::size_t begin = 0; begin < cloud.size(); begin += chunk) {
    const std::size_t n = std::min(chunk, cloud.size() - begin);
    slabs = std::max(slabs, stream
                                .ingest(cloud.x().data() + begin, cloud.y().data() + begin,
                                        cloud.z().data() + begin, n)
                                .slabs);
  }
  VoxelGrid batch(settings.voxelSize);
  batch.build(cloud);
  SupportParameters support;
  support.radius = settings.supportRadius;
  support.method = SupportMethod::Direct;
  SupportResult sums;
  computeSupportSums(batch, support, sums);
  std::vector<EigenFeature> features;
  computeEigenFeatures(batch, sums, settings.minSupportPoints, 1, features);
  VoxelClasses classes;
  classifyByMixtures(model, features, model.usePriors, 1, classes);
  EXPECT_EQ(stream.grid().voxelCount(), batch.voxelCount());
  if (stream.grid().voxelCount() != batch.voxelCount()) {
    return slabs;
  }
  for (std::size_t v = 0; v < batch.voxelCount(); ++v) {
    const auto s = stream.grid().find(batch.key(v));
    EXPECT_TRUE(s);
    if (!s || stream.grid().fixedMoments(*s) != batch.fixedMoments(v) ||
        stream.supportSums()[*s] != sums.sums[v] || stream.feature(*s).valid != features[v].valid) {
      ADD_FAILURE() << methodName(method) << ": voxel " << v << " differs from the batch result";
      return slabs;
    }
    if (features[v].valid) {
      EXPECT_EQ(stream.feature(*s).lambda[0], features[v].lambda[0]);
      EXPECT_EQ(stream.classes().label[*s], classes.label[v]);
    }
  }
  return slabs;
}

TEST(Streaming, IncrementalEqualsBatch) {
  const PointCloud cloud = scene();
  for (SupportMethod method :
       {SupportMethod::Incremental, SupportMethod::Direct, SupportMethod::DefaultScan,
        SupportMethod::OptimizedScan, SupportMethod::Fast}) {
    for (std::size_t chunk : {1U, 37U, 1000U, 100000U}) {
      SCOPED_TRACE("chunk " + std::to_string(chunk));
      expectSameAsBatch(cloud, method, chunk);
    }
  }
}

TEST(Streaming, BigChunksUpdateSlabsInParallelAndStillEqualBatch) {
  // Chunks of more than 4096 touched voxels are split into slabs of layers (along y for the
  // ground, along z for the wall) updated two at a time: 1 and 2 threads, both slab axes.
  for (const PointCloud& cloud : {scene(), wallScene()}) {
    for (int threads : {1, 2}) {
      SCOPED_TRACE("threads " + std::to_string(threads));
      EXPECT_GT(expectSameAsBatch(cloud, SupportMethod::Incremental, cloud.size(), threads), 1U);
      expectSameAsBatch(cloud, SupportMethod::Incremental, 5000, threads);
      // Fast and direct write only their own dirty voxels' sums: big chunks on every thread.
      expectSameAsBatch(cloud, SupportMethod::Fast, cloud.size(), threads);
      expectSameAsBatch(cloud, SupportMethod::Direct, cloud.size(), threads);
    }
    VoxelGrid grid(0.1);
    grid.build(cloud);
    EXPECT_GE(grid.voxelCount(), 4096U) << "one chunk of the whole cloud takes the parallel paths";
  }
  // A far outlier (2 km up) leaves thousands of empty slabs between: only occupied ones are listed.
  PointCloud withOutlier = wallScene();
  const std::size_t last = withOutlier.size();
  withOutlier.resize(last + 1);
  withOutlier.setWorldPoint(last, withOutlier.worldPoint(0) + Eigen::Vector3d(0.0, 0.0, 2000.0));
  const std::size_t slabs =
      expectSameAsBatch(withOutlier, SupportMethod::Incremental, withOutlier.size(), 2);
  EXPECT_GT(slabs, 1U);
  EXPECT_LT(slabs, 100U);
  // Points 30 km out along each axis: the chunk's blocks span more than 32 bits of coordinates,
  // which the radix sort of blocks cannot pack (the other sort takes them).
  PointCloud farApart = scene();
  for (const Eigen::Vector3d& out :
       {Eigen::Vector3d(3e4, 0, 0), Eigen::Vector3d(0, 3e4, 0), Eigen::Vector3d(0, 0, 3e4)}) {
    const std::size_t at = farApart.size();
    farApart.resize(at + 1);
    farApart.setWorldPoint(at, farApart.worldPoint(0) + out);
  }
  for (int threads : {1, 2}) {
    expectSameAsBatch(farApart, SupportMethod::Incremental, farApart.size(), threads);
  }
  expectSameAsBatch(farApart, SupportMethod::Incremental, 1000);
}

TEST(Streaming, ABadPointLateInABigChunkChangesNothing) {
  // Big chunks on two workers are hashed in parts beside the row index; a bad point in the last
  // part must still throw before the first part is inserted, and the stream go on as if the
  // chunk had never come.
  PointCloud cloud = test::flatGround(24000, 12, 12, 0.02, 64);
  cloud.append(test::noisySegment(2000, 3.0, 0.01, 65));
  AnalysisSettings settings;
  settings.supportRadius = 0.3;
  settings.threads = 2;
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  StreamingClassifier stream(settings, SupportMethod::Incremental, model);
  const std::size_t half = 2000;  // then a chunk of several parts
  stream.ingest(cloud.x().data(), cloud.y().data(), cloud.z().data(), half);
  const std::size_t voxels = stream.grid().voxelCount();
  const std::size_t points = stream.grid().pointCount();
  std::vector<float> x(cloud.x().begin() + static_cast<std::ptrdiff_t>(half), cloud.x().end());
  std::vector<float> y(cloud.y().begin() + static_cast<std::ptrdiff_t>(half), cloud.y().end());
  std::vector<float> z(cloud.z().begin() + static_cast<std::ptrdiff_t>(half), cloud.z().end());
  const float keep = z.back();
  z.back() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(stream.ingest(x.data(), y.data(), z.data(), x.size()), ParameterError);
  EXPECT_EQ(stream.grid().voxelCount(), voxels);
  EXPECT_EQ(stream.grid().pointCount(), points);
  z.back() = keep;
  stream.ingest(x.data(), y.data(), z.data(), x.size());
  VoxelGrid batch(settings.voxelSize);
  batch.build(cloud);
  ASSERT_EQ(stream.grid().voxelCount(), batch.voxelCount());
  SupportParameters support;
  support.radius = settings.supportRadius;
  SupportResult sums;
  computeSupportSums(batch, support, sums);
  for (std::size_t v = 0; v < batch.voxelCount(); ++v) {
    const auto s = stream.grid().find(batch.key(v));
    ASSERT_TRUE(s);
    ASSERT_EQ(stream.supportSums()[*s], sums.sums[v]) << "voxel " << v;
  }
}

TEST(Streaming, OaklandInAcquisitionOrderEqualsBatch) {
  const std::string path = test::sharedFile("oakland/oakland_part3_am.xyz_label_conf");
  LIDARSCOPE_REQUIRE_SHARED(path);
  const PointCloud cloud = io::readCloud(path).cloud;
  expectSameAsBatch(cloud, SupportMethod::Incremental, 1000);
  EXPECT_GT(expectSameAsBatch(cloud, SupportMethod::Incremental, 30000, 2),
            1U);  // slabs in parallel
  expectSameAsBatch(cloud, SupportMethod::DefaultScan, 1000);
  expectSameAsBatch(cloud, SupportMethod::OptimizedScan, 1000);
  expectSameAsBatch(cloud, SupportMethod::Fast, 1000);
}

TEST(Streaming, TheDefaultScanReusesItsNeighbourAlongTheAxis) {
  // Ground, densely sampled: dirty voxels lie in long rows along x, nearly all one cell apart.
  const PointCloud ground = test::flatGround(20000, 4, 4, 0.005, 71);
  AnalysisSettings settings;
  settings.supportRadius = 0.3;
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  StreamingClassifier scan(settings, SupportMethod::DefaultScan, model);
  const ChunkUpdate& update =
      scan.ingest(ground.x().data(), ground.y().data(), ground.z().data(), ground.size());
  EXPECT_GT(update.reused, update.dirtyVoxels * 9 / 10)
      << "most dirty voxels reuse the previous one";
  const std::uint64_t scanReads = update.reads;
  StreamingClassifier direct(settings, SupportMethod::Direct, model);
  const std::uint64_t directReads =
      direct.ingest(ground.x().data(), ground.y().data(), ground.z().data(), ground.size()).reads;
  EXPECT_LT(scanReads, directReads) << "a slab swap reads fewer rows than a cube";
  const std::size_t defaultReused = update.reused;
  StreamingClassifier optimized(settings, SupportMethod::OptimizedScan, model);
  const ChunkUpdate& o =
      optimized.ingest(ground.x().data(), ground.y().data(), ground.z().data(), ground.size());
  EXPECT_GE(o.reused, defaultReused) << "reuse along any axis finds at least what one axis does";
  EXPECT_EQ(parseSupportMethod("default", true), SupportMethod::DefaultScan);
  EXPECT_EQ(parseSupportMethod("optimized", true), SupportMethod::OptimizedScan);
  EXPECT_EQ(parseSupportMethod("fast", true), SupportMethod::Fast);
  EXPECT_THROW(parseSupportMethod("quick", true), ParameterError);
  // The fast method reads each neighbouring row once per run of dirty voxels along x, and each of
  // its cells once, where direct reads them again for every voxel of the run. (Both find the
  // dirty voxels the same way, by runs of touched ones.)
  StreamingClassifier fast(settings, SupportMethod::Fast, model);
  const ChunkUpdate& f =
      fast.ingest(ground.x().data(), ground.y().data(), ground.z().data(), ground.size());
  EXPECT_EQ(f.dirtyVoxels, o.dirtyVoxels);
  EXPECT_LT(f.reads * 3, directReads) << "fast " << f.reads << " direct " << directReads;
}

TEST(Playback, LatenciesAreOrderedAndBounded) {
  const PointCloud cloud = scene();
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  PlaybackOptions options = sceneOptions(20000.0, 500);
  const PlaybackReport report = playBack(cloud, options, model);
  EXPECT_EQ(report.points, cloud.size());
  EXPECT_GT(report.classifiedVoxels, report.voxels / 2);
  for (const VoxelTimes& t : report.times) {
    if (t.firstClassified >= 0.0) {
      // Classified no earlier than the chunk holding its first point was complete.
      EXPECT_GE(t.firstClassified, t.created);
      EXPECT_GE(t.lastClassified, t.firstClassified);
    }
    EXPECT_LE(t.created, static_cast<double>(cloud.size()) / options.rate);
  }
  EXPECT_LE(report.t50, report.t90);
  // The wait for a chunk to fill is at most 500 / 20000 s; the rest is compute.
  EXPECT_GE(report.t90, 0.0);
  EXPECT_GE(report.wallSeconds, static_cast<double>(cloud.size() - 1) / options.rate);
  options.chunkPoints = 0;
  EXPECT_THROW(playBack(cloud, options, model), ParameterError);
  options.chunkPoints = 500;
  options.adaptiveChunks = true;
  options.rate = 0.0;
  EXPECT_THROW(playBack(cloud, options, model), ParameterError) << "adaptive chunks need a rate";
}

// Adaptive chunks take the whole backlog: at a rate no engine keeps up with, everything after the
// first chunk has arrived when it is done, and the second chunk holds it all.
TEST(Playback, AdaptiveChunksTakeTheBacklog) {
  const PointCloud cloud = scene();
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  PlaybackOptions options = sceneOptions(1e12, 500, true);
  const PlaybackReport adaptive = playBack(cloud, options, model);
  EXPECT_EQ(adaptive.chunks, 2U);
  EXPECT_EQ(adaptive.largestChunk, cloud.size() - 500);
  // A slow sensor: the engine waits, each chunk is the minimum (the last one may be short).
  options.rate = 100.0;
  const PlaybackReport idle = playBack(cloud, options, model);
  EXPECT_EQ(idle.chunks, (cloud.size() + 499) / 500);
  EXPECT_EQ(idle.largestChunk, 500U);
  EXPECT_EQ(idle.voxels, adaptive.voxels);
  EXPECT_EQ(idle.classifiedVoxels, adaptive.classifiedVoxels);
}

// The window steps a session, seeks by replaying: its state at a point count is the batch's.
TEST(Playback, ASteppedSessionEndsAsTheOneShotPlayback) {
  const PointCloud cloud = scene();
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  const PlaybackOptions options = sceneOptions(100000.0, 700);
  PlaybackSession session(cloud, options, model);
  session.advanceTo(2000);
  EXPECT_EQ(session.position(), 2100U) << "whole chunks: the first boundary at or past 2000";
  EXPECT_FALSE(session.finished());
  while (session.step()) {
  }
  EXPECT_TRUE(session.finished());
  EXPECT_FALSE(session.step());
  const PlaybackReport stepped = session.report();
  const PlaybackReport oneShot = playBack(cloud, options, model);
  EXPECT_EQ(stepped.voxels, oneShot.voxels);
  EXPECT_EQ(stepped.classifiedVoxels, oneShot.classifiedVoxels);
  EXPECT_EQ(stepped.reads, oneShot.reads);
  ASSERT_EQ(stepped.times.size(), oneShot.times.size());
  for (std::size_t v = 0; v < stepped.times.size(); ++v) {
    EXPECT_EQ(stepped.times[v].created, oneShot.times[v].created)
        << "creation depends on the rate only";
    EXPECT_EQ(stepped.times[v].firstClassified >= 0.0, oneShot.times[v].firstClassified >= 0.0);
  }
  // Seeking back replays from the start: the same classes at the same point count.
  PlaybackSession first(cloud, options, model);
  first.advanceTo(2000);
  PlaybackSession replay(cloud, options, model);
  replay.advanceTo(2000);
  EXPECT_EQ(replay.engine().grid().voxelCount(), first.engine().grid().voxelCount());
  EXPECT_EQ(replay.engine().classes().label, first.engine().classes().label);
  EXPECT_LT(first.engine().grid().voxelCount(), stepped.voxels);
}

// A replay in the same session (the window's seek back, the rate search's next probe) is a fresh
// playback at the new rate, in the memory of the first run.
TEST(Playback, ARestartedSessionReplaysAsANewOneInItsOldMemory) {
  const PointCloud cloud = scene();
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  PlaybackSession session(cloud, sceneOptions(100000.0, 700),
                          model);  // fixed chunks: the same reads
  session.advanceTo(cloud.size());
  const FixedMoments* sums = session.engine().supportSums().data();
  const VoxelKey* keys = session.engine().grid().keys().data();
  EXPECT_THROW(session.restart(-1.0), ParameterError);
  EXPECT_TRUE(session.finished()) << "a refused restart changes nothing";
  for (const double rate : {300000.0, 50000.0}) {
    session.restart(rate);  // from the end, then from part way
    EXPECT_EQ(session.position(), 0U);
    EXPECT_TRUE(session.times().empty());
    session.advanceTo(2000);
    session.restart(rate);
    session.advanceTo(cloud.size());
    PlaybackSession fresh(cloud, sceneOptions(rate, 700), model);
    fresh.advanceTo(cloud.size());
    const PlaybackReport replayed = session.report();
    const PlaybackReport expected = fresh.report();
    EXPECT_EQ(replayed.voxels, expected.voxels);
    EXPECT_EQ(replayed.classifiedVoxels, expected.classifiedVoxels);
    EXPECT_EQ(replayed.reads, expected.reads);
    EXPECT_EQ(session.engine().supportSums(), fresh.engine().supportSums());
    EXPECT_EQ(session.engine().classes().label, fresh.engine().classes().label);
    ASSERT_EQ(replayed.times.size(), expected.times.size());
    for (std::size_t v = 0; v < replayed.times.size(); ++v) {
      ASSERT_EQ(replayed.times[v].created, expected.times[v].created)
          << "voxel " << v << " at " << rate;
    }
  }
  EXPECT_EQ(session.engine().supportSums().data(), sums) << "the sums grew into their old buffer";
  EXPECT_EQ(session.engine().grid().keys().data(), keys);
}

// Frame by frame: the reused buffers carry nothing from one frame into the next.
TEST(Playback, AFramePlayerGivesEachFrameItsOwnClasses) {
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  AnalysisSettings settings;
  const PointCloud first = scene();
  const PointCloud second = test::flatGround(5000, 5, 5, 0.01, 64);
  FramePlayer player(settings, model);
  const FrameTiming a = player.play(first);
  EXPECT_EQ(a.points, first.size());
  const FrameTiming b = player.play(second);
  const std::vector<std::uint8_t> afterFirst = player.classes().label;
  FramePlayer fresh(settings, model);
  const FrameTiming alone = fresh.play(second);
  EXPECT_EQ(b.voxels, alone.voxels);
  EXPECT_EQ(b.classifiedVoxels, alone.classifiedVoxels);
  EXPECT_EQ(afterFirst, fresh.classes().label);
  EXPECT_GT(b.seconds, 0.0);
}

TEST(Playback, LatencyQuantilesOfKnownTimes) {
  std::vector<VoxelTimes> times(10);
  for (int i = 0; i < 10; ++i) {
    times[static_cast<std::size_t>(i)] = {1.0, 1.0 + 0.01 * (i + 1), 2.0};
  }
  times.push_back({3.0, -1.0, -1.0});  // never classified: left out
  EXPECT_NEAR(latencyQuantile(times, 0.5), 0.05, 1e-12);
  EXPECT_NEAR(latencyQuantile(times, 0.9), 0.09, 1e-12);
  EXPECT_NEAR(latencyQuantile(times, 1.0), 0.10, 1e-12);
  // By creation time: only the voxels created in [from, to).
  times.push_back({5.0, 5.5, 5.5});
  times.push_back({6.0, 6.2, 6.2});
  EXPECT_NEAR(latencyQuantile(times, 1.0, 4.0, 7.0), 0.5, 1e-12);
  EXPECT_NEAR(latencyQuantile(times, 0.5, 4.0, 7.0), 0.2, 1e-12);
  EXPECT_NEAR(latencyQuantile(times, 1.0, 0.0, 5.0), 0.10, 1e-12)
      << "created at 5.0 is outside [0, 5)";
  EXPECT_EQ(latencyQuantile(times, 0.9, 7.0, 8.0), 0.0) << "none created then";
}

TEST(SustainableRate, BoundedMeansTheLateLatencyDidNotGrow) {
  RateProbe probe;
  probe.points = 80000;
  probe.largestChunk = 10000;
  probe.t90Early = 0.020;
  probe.t90Late = 0.040;  // 1.5 x 20 + 10 ms
  EXPECT_TRUE(latencyBounded(probe));
  probe.t90Late = 0.0401;
  EXPECT_FALSE(latencyBounded(probe));
  // Equal latencies, but a chunk swallowed more than an eighth of the stream: not evidence.
  probe.t90Late = 0.020;
  probe.largestChunk = 10001;
  EXPECT_FALSE(latencyBounded(probe));
}

// The search against a fake engine that keeps up to 731,000 points/s: doubling from 100,000
// brackets it in [400,000, 800,000), each bisection halves the bracket's log-ratio.
TEST(SustainableRate, DoublingThenBisectionBracketsTheLimit) {
  const double limit = 731000.0;
  const auto fake = [&](double rate) {
    RateProbe p;
    p.rate = rate;
    p.bounded = rate <= limit;
    return p;
  };
  const SustainableRate found = searchSustainableRate(fake, 100000.0, 5);
  ASSERT_EQ(found.probes.size(), 4U + 5U) << "100k, 200k, 400k, 800k, then five bisections";
  EXPECT_LE(found.rate, limit);
  EXPECT_GE(found.rate, limit / std::pow(2.0, 1.0 / 32.0));
  EXPECT_TRUE(found.probes.front().bounded);
  EXPECT_FALSE(found.probes[3].bounded);
  EXPECT_DOUBLE_EQ(found.probes[3].rate, 800000.0);
  // Nothing sustained: rate 0; everything: stops after 24 doublings.
  EXPECT_EQ(
      searchSustainableRate([](double r) { return RateProbe{r, 0, 0, 0, 0, 0, 0, false}; }, 1e5, 5)
          .rate,
      0.0);
  const SustainableRate all =
      searchSustainableRate([](double r) { return RateProbe{r, 0, 0, 0, 0, 0, 0, true}; }, 1e5, 0);
  EXPECT_EQ(all.probes.size(), 24U);
  EXPECT_THROW(searchSustainableRate(fake, 0.0, 5), ParameterError);
}

// The real search on a small scene: it ends on a bounded probe, and a faster one it tried was not.
TEST(SustainableRate, APlaybackSearchEndsOnABoundedRate) {
  const PointCloud cloud = scene();
  const MixtureModel model = MixtureModel::load(mixturesModelPath());
  const PlaybackOptions options = sceneOptions(100000.0, 200);
  for (const ProbeEngine engine : {ProbeEngine::Warm, ProbeEngine::Cold}) {
    SCOPED_TRACE(engine == ProbeEngine::Warm ? "warm" : "cold");
    const SustainableRate found = findSustainableRate(cloud, options, model, 1e5, 2, engine);
    // The rate itself depends on the machine's load; the search's bookkeeping does not.
    ASSERT_FALSE(found.probes.empty());
    EXPECT_EQ(found.probes.front().rate, 1e5);
    bool sawBounded = found.rate == 0.0;
    for (const RateProbe& p : found.probes) {
      EXPECT_GE(p.largestChunk, 200U);
      EXPECT_GE(p.t90, 0.0);
      EXPECT_EQ(p.points, cloud.size());
      sawBounded = sawBounded || (p.rate == found.rate && p.bounded);
    }
    EXPECT_TRUE(sawBounded);
    EXPECT_FALSE(found.probes.back().rate > found.rate && found.probes.back().bounded);
    EXPECT_LT(found.rate, 1e9)
        << "a rate at which the stream arrives in a few chunks is not sustained";
  }
}

}  // namespace
}  // namespace lidarscope::core
