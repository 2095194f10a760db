#pragma once
// The CSV tables the CLI writes and the window plots: one writer per table, so a plot of a run
// started in the window and a plot of the CLI's file read the same columns.

#include <string>
#include <vector>

#include "core/ndt/OccupancyEvaluation.h"
#include "core/playback/Playback.h"
#include "core/scale/ScaleSelection.h"
#include "core/support/SupportTiming.h"

namespace lidarscope::core {

/// method,radius,k,voxels,seconds,us_per_voxel,reads_per_voxel,reuse_fraction
std::string supportTimingCsv(const std::vector<SupportTiming>& timings);
/// method,radius,axis,gap,count (gap "none": no previous result within reach). Empty bins left out.
std::string gapHistogramCsv(const std::vector<SupportTiming>& timings);

/// model,cell,threshold,tpr,fpr
std::string rocCsv(const OccupancyEvaluation& report);
/// model,cell,threshold,accuracy
std::string accuracyCsv(const OccupancyEvaluation& report);
/// model,cell,threshold,precision
std::string precisionCsv(const OccupancyEvaluation& report);

/// voxel,created_s,first_classified_s,last_classified_s,latency_ms (empty: never classified)
std::string voxelTimesCsv(const std::vector<VoxelTimes>& times);

/// point,iteration,k,curvature,density,optimal_radius,target_k: the Mitra iterations of each
/// traced point (`traces[t]` belongs to `points[t]`), iteration counted from 1.
std::string scaleTraceCsv(const std::vector<std::uint32_t>& points,
                          const std::vector<std::vector<ScaleIteration>>& traces);

}  // namespace lidarscope::core
