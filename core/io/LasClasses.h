#pragma once
// LidarScope's classes in the standard LAS classification field, where GIS tools colour by them:
// a mapping from class names to ASPRS codes (a documented default the user can change) and the
// classification lookup VLR that names the codes.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::core::io {

class LasClassMap {
 public:
  /// ASPRS LAS 1.4 codes: scatter and vegetation 5 (high vegetation), linear and wire 14 (wire
  /// conductor), surface and ground 2, facade 6 (building), pole 64 (user-definable: ASPRS has no
  /// pole), unknown 1 (unclassified). Other names get user-definable codes from 65 in order.
  static LasClassMap defaults();
  /// "NAME=CODE,..." over the defaults; throws ParameterError naming the bad entry.
  static LasClassMap parse(const std::string& text);

  std::uint8_t codeFor(const std::string& name) const;
  const std::map<std::string, std::uint8_t>& codes() const noexcept { return m_codes; }

 private:
  std::map<std::string, std::uint8_t> m_codes;
};

/// Writes the "class" field (indices into names; anything else is unknown) into "classification"
/// by the map, and replaces the cloud's classification lookup VLR with the codes' names.
void classesToClassification(PointCloud& cloud, const std::vector<std::string>& names,
                             const LasClassMap& map);

}  // namespace lidarscope::core::io
