// libFuzzer entry: the first byte picks a reader, the rest is the file. Any input must either
// parse or throw IoError; a crash, a sanitizer report or another exception type is a bug.

#include <cstddef>
#include <cstdint>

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
  const MappedFile file("fuzz-input", data + 1, size - 1);
  ReadReport report;
  ReadOptions options;
  try {
    switch (data[0] % 6) {
      case 0: io::detail::readPcd(file, report, TaskContext::none()); break;
      case 1: io::detail::readPly(file, report, TaskContext::none()); break;
      case 2: io::detail::readLas(file, report, TaskContext::none()); break;
      case 3: io::detail::readText(file, options, report, TaskContext::none()); break;
      case 4: io::detail::readRawFloats(file, CloudFormat::KittiBin, report, TaskContext::none()); break;
      default: io::detail::readRawFloats(file, CloudFormat::NuScenesBin, report, TaskContext::none()); break;
    }
  } catch (const IoError&) {
    // Expected for malformed input.
  }
  return 0;
}
