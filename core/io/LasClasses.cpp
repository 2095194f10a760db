#include "core/io/LasClasses.h"

#include <algorithm>
#include <cstring>

#include "core/cloud/FieldChunks.h"
#include "core/common/Error.h"

namespace lidarscope::core::io {

namespace {
constexpr std::uint16_t kLookupRecord = 0;  // LASF_Spec classification lookup
constexpr std::uint8_t kUnclassified = 1;
constexpr std::uint8_t kFirstUserCode = 65;
}  // namespace

LasClassMap LasClassMap::defaults() {
  LasClassMap map;
  map.m_codes = {{"scatter", 5}, {"vegetation", 5}, {"linear", 14},
                 {"wire", 14},   {"surface", 2},    {"ground", 2},
                 {"facade", 6},  {"pole", 64},      {"unknown", kUnclassified}};
  return map;
}

LasClassMap LasClassMap::parse(const std::string& text) {
  LasClassMap map = defaults();
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string entry = text.substr(start, end - start);
    const std::size_t equals = entry.find('=');
    const std::string name = entry.substr(0, equals);
    const std::string code = equals == std::string::npos ? "" : entry.substr(equals + 1);
    const bool digits =
        !code.empty() && code.size() <= 3 &&
        std::all_of(code.begin(), code.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (name.empty() || !digits || std::stoi(code) > 255) {
      throw ParameterError("--las-classes: '" + entry +
                           "' is not NAME=CODE with a code of 0-255 (e.g. scatter=5,linear=14)");
    }
    map.m_codes[name] = static_cast<std::uint8_t>(std::stoi(code));
    start = end + 1;
  }
  return map;
}

std::uint8_t LasClassMap::codeFor(const std::string& name) const {
  const auto found = m_codes.find(name);
  return found != m_codes.end() ? found->second : kUnclassified;
}

void classesToClassification(PointCloud& cloud, const std::vector<std::string>& names,
                             const LasClassMap& map) {
  const std::string className = cloud.resultName("class");  // the classifier's, not the file's
  const PointField* classField = cloud.findField(className);
  if (classField == nullptr || classField->type() != ScalarType::UInt8) {
    return;
  }
  // Codes per class index; a name the map lacks gets the next user-definable code.
  std::vector<std::uint8_t> codes(256, map.codeFor("unknown"));
  std::map<std::uint8_t, std::string> named = {{map.codeFor("unknown"), "unknown"}};
  std::uint8_t nextUser = kFirstUserCode;
  for (std::size_t c = 0; c < names.size() && c < 255; ++c) {
    const auto found = map.codes().find(names[c]);
    std::uint8_t code;
    if (found != map.codes().end()) {
      code = found->second;
    } else {
      while (named.count(nextUser) != 0 && nextUser < 255) {
        ++nextUser;
      }
      code = nextUser;
    }
    codes[c] = code;
    auto& label = named[code];
    label = label.empty() || label == names[c] ? names[c] : label + "/" + names[c];
  }
  if (const ScalarType type = cloud.field(className).type(); type != ScalarType::UInt8) {
    throw ParameterError("field '" + className + "' is " + std::string(scalarName(type)) +
                         ", not u8 class indices");
  }
  // Adding the field may move the others: look the classes up after it.
  auto* classification = cloud.fieldOrAdd("classification", ScalarType::UInt8).data<std::uint8_t>();
  const PointField& classes = cloud.field(className);
  // In chunks: the classes may be a computed field (per voxel, looked up per point).
  forEachChunk(classes, [&](std::size_t first, std::size_t count, const std::byte* bytes) {
    const auto* chunk = reinterpret_cast<const std::uint8_t*>(bytes);
    for (std::size_t i = 0; i < count; ++i) {
      classification[first + i] = codes[chunk[i]];
    }
  });
  if (!cloud.las) {
    cloud.las = LasMetadata{};
  }
  auto& records = cloud.las->records;
  records.erase(std::remove_if(records.begin(), records.end(),
                               [](const LasRecord& r) {
                                 return r.userId == "LASF_Spec" && r.recordId == kLookupRecord;
                               }),
                records.end());
  LasRecord lookup;
  lookup.userId = "LASF_Spec";
  lookup.recordId = kLookupRecord;
  lookup.description = "Classification lookup";
  for (const auto& [code, name] : named) {
    std::uint8_t entry[16] = {};
    entry[0] = code;
    std::memcpy(entry + 1, name.data(), std::min<std::size_t>(name.size(), 15));
    lookup.data.insert(lookup.data.end(), entry, entry + 16);
  }
  records.push_back(std::move(lookup));
}

}  // namespace lidarscope::core::io
