#include "core/io/CloudIo.h"

#include "core/io/MappedFile.h"
#include "core/io/ReaderSupport.h"

namespace lidarscope::core::io {

ReadResult readCloud(const std::string& path, const ReadOptions& options, TaskContext& task) {
  const CloudFormat format = formatFromPath(path);
  const MappedFile file(path);
  ReadResult result;
  result.report.format = format;
  task.reportProgress(0.0, "read");
  switch (format) {
    case CloudFormat::Pcd:
      result.cloud = detail::readPcd(file, options, result.report, task);
      break;
    case CloudFormat::Ply:
      result.cloud = detail::readPly(file, options, result.report, task);
      break;
    case CloudFormat::Las:
    case CloudFormat::Laz:  // the header says which; a .las that is LAZ inside reads too
      result.cloud = detail::readLas(file, options, result.report, task);
      break;
    case CloudFormat::Text:
      result.cloud = detail::readText(file, options, result.report, task);
      break;
    case CloudFormat::KittiBin:
    case CloudFormat::NuScenesBin:
      result.cloud = detail::readRawFloats(file, format, result.report, task);
      break;
  }
  if (!options.columns.empty() && format != CloudFormat::Text) {
    result.report.warnings.push_back("--columns applies to text files only; ignored");
  }
  detail::finishCloud(path, result.cloud, options, result.report);
  result.cloud.markFieldsAsInput();
  task.reportProgress(1.0, "read");
  return result;
}

void writeCloud(const std::string& path, const PointCloud& cloud, TaskContext& task) {
  const CloudFormat format = formatFromPath(path);
  switch (format) {
    case CloudFormat::Pcd:
      detail::writePcd(path, cloud, task);
      return;
    case CloudFormat::Ply:
      detail::writePly(path, cloud, task);
      return;
    case CloudFormat::Las:
      detail::writeLas(path, cloud, false, task);
      return;
    case CloudFormat::Laz:
      detail::writeLas(path, cloud, true, task);
      return;
    case CloudFormat::Text:
      detail::writeText(path, cloud, task);
      return;
    case CloudFormat::KittiBin:
    case CloudFormat::NuScenesBin:
      break;
  }
  throw IoError(path, "",
                std::string("writing ") + std::string(formatName(format)) +
                    " is not supported (write .pcd, .ply, .las, .laz or text)");
}

}  // namespace lidarscope::core::io
