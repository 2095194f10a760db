// libFuzzer entry: the first byte picks a reader, the rest is the file. Any input must either
// parse or throw IoError; a crash, a sanitizer report or another exception type is a bug.
// Readers 0-5 are the cloud formats; 6 is text read with --columns (the first line of the input
// is the comma-separated column list, the rest the file); 7 is the model loader.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/classify/MixtureClassifier.h"
#include "core/common/Error.h"
#include "core/io/CloudIo.h"
#include "core/io/MappedFile.h"
#include "core/io/ReaderSupport.h"

using namespace lidarscope::core;
using namespace lidarscope::core::io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  const auto* body = data + 1;
  std::size_t bodySize = size - 1;
  ReadReport report;
  ReadOptions options;
  if (data[0] % 8 == 6) {
    const std::string text(reinterpret_cast<const char*>(body), bodySize);
    const std::size_t newline = text.find('\n');
    std::size_t start = 0;
    const std::string columns = text.substr(0, newline);
    for (std::size_t comma = 0; start <= columns.size(); start = comma + 1) {
      comma = columns.find(',', start);
      comma = comma == std::string::npos ? columns.size() : comma;
      options.columns.push_back(columns.substr(start, comma - start));
    }
    const std::size_t skip = newline == std::string::npos ? bodySize : newline + 1;
    body += skip;
    bodySize -= skip;
  }
  const MappedFile file("fuzz-input", body, bodySize);
  try {
    switch (data[0] % 8) {
      case 0:
        io::detail::readPcd(file, {}, report, TaskContext::none());
        break;
      case 1:
        io::detail::readPly(file, {}, report, TaskContext::none());
        break;
      case 2:
        io::detail::readLas(file, {}, report, TaskContext::none());
        break;
      case 3:
        io::detail::readText(file, options, report, TaskContext::none());
        break;
      case 4:
        io::detail::readRawFloats(file, CloudFormat::KittiBin, report, TaskContext::none());
        break;
      case 5:
        io::detail::readRawFloats(file, CloudFormat::NuScenesBin, report, TaskContext::none());
        break;
      case 6:
        io::detail::readText(file, options, report, TaskContext::none());
        break;
      default:
        MixtureModel::parse(std::string(reinterpret_cast<const char*>(body), bodySize),
                            "fuzz-model");
        break;
    }
  } catch (const IoError&) {
    // Expected for malformed input.
  }
  return 0;
}
