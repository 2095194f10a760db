#pragma once
// Some points of a cloud as a cloud of their own: a cross-validation fold's training points, one
// strip of a labelled cloud.

#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::core {

/// The points of `cloud` listed in `indices` (all when empty) as a new cloud with the same origin
/// and sensor origin, with the listed `fields` (Float64 values; a missing field throws
/// ParameterError naming it).
PointCloud subsetOf(const PointCloud& cloud, const std::vector<std::uint32_t>& indices,
                    const std::vector<std::string>& fields = {});

/// The points of `cloud` listed in `indices`, in that order, with every field in its own type
/// (computed fields become columns), the origin, sensor origin, quantisation and LAS records:
/// a tile of a batch, or tiles put back in their input's order.
PointCloud gatherPoints(const PointCloud& cloud, const std::vector<std::uint32_t>& indices);

/// `cloud` cut into `count` strips of about equal point counts across its longer horizontal
/// extent (x or y), each strip's points in the cloud's order, with `fields`: neighbouring
/// blocks of one survey, for leave-one-block-out cross-validation on a single cloud. Throws
/// ParameterError for fewer than two strips or fewer points than strips.
std::vector<PointCloud> stripsOf(const PointCloud& cloud, std::size_t count,
                                 const std::vector<std::string>& fields);

}  // namespace lidarscope::core
