#pragma once
// Big clouds from the seven Oakland part3 blocks (../shared/data/oakland): copies of the blocks
// shifted side by side, as LAS records hold them (intensity from the confidence, single returns,
// the label as classification, GPS time at 100,000 points/s, colour from the label palette in
// point format 3), quantised to 1 cm. The benchmarks' 20M- and 100M-point clouds.

#include <cstdint>

#include "core/cloud/PointCloud.h"

namespace lidarscope::test {

/// `points` points in copies of the blocks, each copy shifted by the widest block's extent: along
/// x only (columns 0, one row) or `columns` copies per row, rows along y. Point format 3 or 6.
/// Empty when the Oakland blocks are absent.
core::PointCloud tiledOakland(std::uint64_t points, unsigned format, unsigned columns);

}  // namespace lidarscope::test
