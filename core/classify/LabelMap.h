#pragma once
// Label code -> class name, read from a CSV such as ../shared/data/oakland/classes.csv (first
// column the code, one column the class). The class "ignore" is left out of training and scoring.

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace lidarscope::core {

class LabelMap {
 public:
  /// Reads `path`; `classColumn` names the class column (empty: the last one). Throws IoError
  /// naming the file and line (missing column, non-integer code, duplicate code).
  static LabelMap read(const std::string& path, const std::string& classColumn = "");
  /// From explicit pairs (tests, programmatic use).
  static LabelMap fromPairs(const std::vector<std::pair<std::int64_t, std::string>>& pairs);

  /// Class names, "ignore" excluded: scatter, linear, surface first (in that order, the class
  /// codes the threshold classifier and the palette use), then any others by first appearance.
  const std::vector<std::string>& classes() const { return m_classes; }
  /// Class index of a code; nullopt for "ignore" and for codes the map does not list.
  std::optional<int> classOf(std::int64_t code) const;
  /// Codes the map does not list that classOf() was asked about are the caller's to report.
  bool knows(std::int64_t code) const { return m_codes.count(code) != 0; }

 private:
  void putGeometricClassesFirst();
  std::vector<std::string> m_classes;
  std::unordered_map<std::int64_t, int> m_codes;  // -1: ignore
};

}  // namespace lidarscope::core
