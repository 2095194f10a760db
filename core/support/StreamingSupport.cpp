#include "core/support/StreamingSupport.h"

#include <algorithm>
#include <array>
#include <string>

#include "core/common/Error.h"
#include "core/common/HugePages.h"
#include "core/grid/RowIndex.h"
#include "core/support/detail/IncrementalSupport.h"
#include "core/support/detail/RowCubes.h"
#include "core/support/detail/StreamingMethods.h"
#include "core/support/detail/VoxelMarks.h"

namespace lidarscope::core {

namespace {

std::array<bool, 3> rowAxes(SupportMethod method, ScanAxis scanAxis) {
  std::array<bool, 3> axes = {true, false, false};
  if (method == SupportMethod::DefaultScan) {
    axes[(static_cast<std::size_t>(scanAxis) + 1) % 3] = true;
  } else if (method == SupportMethod::OptimizedScan) {
    axes = {true, true, true};
  }
  return axes;
}

}  // namespace

struct StreamingSupport::State {
  State(SupportMethod supportMethod, int halfWidth, ScanAxis axis, int threadCount)
      : method(supportMethod),
        h(halfWidth),
        scanAxis(axis),
        threads(threadCount),
        rows(rowAxes(supportMethod, axis)) {}

  SupportMethod method;
  int h;
  ScanAxis scanAxis;
  int threads;
  std::uint32_t firstNew = 0;  ///< the current chunk's first new voxel
  /// The grid's occupied cells by row: every method reads cubes as rows along x, the scans' slabs
  /// as rows along the axis after each scanned one.
  RowIndex rows;
  std::vector<FixedMoments> sums;
  detail::VoxelMarks marks;
  std::vector<std::uint32_t> touched;
  detail::IncrementalUpdate incremental;
  detail::RowScratch scratch;  ///< the calling thread's
  std::vector<std::uint32_t> order;
  std::vector<std::uint32_t> runStarts;
  SupportUpdate update;

  /// Marks dirty every occupied voxel within the cube of a touched one (every method but
  /// Incremental, which marks while it updates). Runs of touched voxels along x rows: each
  /// neighbouring row is read once per run, and a cell is dirty when a voxel of the run lies
  /// within h of it.
  void markAround(const VoxelGrid& grid) {
    detail::sortRowMajor(grid, touched, order);
    for (std::size_t r0 = 0; r0 < order.size();) {
      const std::size_t r1 = detail::runEnd(grid, order, r0, h);
      const VoxelKey& first = grid.key(order[r0]);
      const std::int32_t lo = first.i - h;
      const std::int32_t hi = grid.key(order[r1 - 1]).i + h;
      detail::forCellsInReach(
          rows, first, h, lo, hi, scratch, [&](const RowIndex::Entry* cells, std::size_t n) {
            std::size_t a = r0;  // the first run voxel not left of the cell's reach
            for (std::size_t q = 0; q < n; ++q) {
              while (a < r1 && grid.key(order[a]).i < cells[q].at - h) {
                ++a;
              }
              if (a < r1 && grid.key(order[a]).i <= cells[q].at + h && marks.mark(cells[q].voxel)) {
                update.dirty.push_back(cells[q].voxel);
              }
            }
          });
      r0 = r1;
    }
  }
};

StreamingSupport::StreamingSupport(SupportMethod method, int halfWidth, ScanAxis scanAxis,
                                   int threads)
    : m_state(std::make_unique<State>(method, halfWidth, scanAxis, threads)) {
  if (halfWidth < 1 || halfWidth > 127) {
    throw ParameterError("support half-width must be 1 to 127 voxels (got " +
                         std::to_string(halfWidth) + ")");
  }
}

StreamingSupport::~StreamingSupport() = default;
StreamingSupport::StreamingSupport(StreamingSupport&&) noexcept = default;
StreamingSupport& StreamingSupport::operator=(StreamingSupport&&) noexcept = default;

void StreamingSupport::reset() {
  State& s = *m_state;
  s.rows.reset();
  s.sums.clear();
  s.marks.clear();
  s.touched.clear();
  s.incremental.reset();
  s.update.dirty.clear();
}

void StreamingSupport::reserve(std::size_t voxels) {
  State& s = *m_state;
  reserveHuge(s.sums, voxels);
  reserveHuge(s.marks.stamps(), voxels);
  if (s.method == SupportMethod::Incremental) {
    reserveHuge(s.incremental.changeSlots(), voxels);
  }
  s.rows.reserve(voxels);
}

void StreamingSupport::beginChunk(std::size_t voxelCount) {
  State& s = *m_state;
  s.marks.nextGeneration();
  s.touched.clear();
  s.firstNew = static_cast<std::uint32_t>(voxelCount);
  if (s.method == SupportMethod::Incremental) {
    s.incremental.beginChunk(static_cast<std::uint32_t>(voxelCount));
  }
}

void StreamingSupport::addVoxels(const VoxelKey* keys, std::size_t from, std::size_t to) {
  State& s = *m_state;
  for (std::size_t v = from; v < to; ++v) {
    s.rows.insert(keys[v], static_cast<std::uint32_t>(v));
  }
  s.sums.resize(to);
  s.marks.grow(to);
}

void StreamingSupport::touch(const VoxelGrid& grid, std::uint32_t v) {
  State& s = *m_state;
  if (s.marks.mark(v)) {
    s.touched.push_back(v);
    if (s.method == SupportMethod::Incremental && v < s.firstNew) {
      s.incremental.recordBefore(v, grid.fixedMoments(v));  // no point of this chunk added yet
    }
  }
}

const SupportUpdate& StreamingSupport::update(const VoxelGrid& grid) {
  State& s = *m_state;
  s.update.dirty.clear();
  s.update.reads = 0;
  s.update.reused = 0;
  s.update.slabs = 0;
  // Dirty voxels: occupied voxels whose cube holds a touched voxel (the cube is symmetric).
  s.marks.nextGeneration();
  detail::DirtySumsCounters counters;
  if (s.method == SupportMethod::Incremental) {
    s.incremental.finishChanges(grid, s.touched);
    s.update.slabs = s.incremental.update(grid, s.rows, s.h, s.touched, s.threads, s.marks, s.sums,
                                          s.update.dirty, counters);
  } else {
    s.markAround(grid);
    switch (s.method) {
      case SupportMethod::DefaultScan:
      case SupportMethod::OptimizedScan:
        detail::scanDirtySums(grid, s.rows, s.h, s.method == SupportMethod::OptimizedScan,
                              s.scanAxis, s.update.dirty, s.sums, s.scratch, counters);
        break;
      case SupportMethod::Fast:
        detail::fastDirtySums(grid, s.rows, s.h, s.update.dirty, s.threads, s.sums, s.order,
                              s.runStarts, counters);
        break;
      case SupportMethod::Direct:
      case SupportMethod::Incremental:
        detail::directDirtySums(grid, s.rows, s.h, s.update.dirty, s.threads, s.sums, counters);
        break;
    }
  }
  // Reads through the calling thread's scratch (the scans, the dirty marking).
  s.update.reads = counters.reads + s.scratch.reads;
  s.update.reused = counters.reused;
  s.scratch.reads = 0;
  return s.update;
}

const std::vector<FixedMoments>& StreamingSupport::sums() const noexcept { return m_state->sums; }

const std::vector<std::uint32_t>& StreamingSupport::touched() const noexcept {
  return m_state->touched;
}

void StreamingSupport::prefaultAhead(PagePrefaulter& prefaulter, std::size_t newVoxels) {
  State& s = *m_state;
  prefaulter.keepAhead(s.sums, newVoxels);
  prefaulter.keepAhead(s.marks.stamps(), newVoxels);
  prefaulter.keepAhead(s.incremental.changeSlots(), newVoxels);
}

}  // namespace lidarscope::core
