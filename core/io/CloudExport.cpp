#include "core/io/CloudExport.h"

#include <stdexcept>

#include "core/common/Error.h"
#include "core/io/CloudFormat.h"
#include "core/io/CloudIo.h"
#include "core/io/CoordinateSystem.h"

namespace lidarscope::core::io {

namespace {

bool mapsClasses(const std::string& path, const PointCloud& cloud, const ExportOptions& options) {
  const CloudFormat format = formatFromPath(path);
  return (format == CloudFormat::Las || format == CloudFormat::Laz) &&
         !options.classNames.empty() && cloud.findField(cloud.resultName("class")) != nullptr;
}

}  // namespace

bool exportChangesCloud(const std::string& path, const PointCloud& cloud,
                        const ExportOptions& options) {
  return mapsClasses(path, cloud, options) || !options.fields.empty() || !options.crs.empty();
}

void exportCloud(const std::string& path, PointCloud& cloud, const ExportOptions& options,
                 TaskContext& task) {
  if (!options.crs.empty()) {
    setCrs(cloud, options.crs);
  }
  const bool mapClasses = mapsClasses(path, cloud, options);
  if (mapClasses) {
    classesToClassification(cloud, options.classNames,
                            options.classMap ? *options.classMap : LasClassMap::defaults());
  }
  if (!options.fields.empty()) {
    std::vector<std::string> keep;
    for (const std::string& name : options.fields) {
      if (name != "x" && name != "y" && name != "z" && !name.empty()) {
        keep.push_back(name);
      }
    }
    if (mapClasses) {
      keep.push_back("classification");  // the field the classes were just mapped into
    }
    try {
      cloud.keepOnlyFields(keep);
    } catch (const std::invalid_argument& error) {
      throw ParameterError(options.fieldsChosenBy + ": " + error.what());
    }
  }
  writeCloud(path, cloud, task);
}

}  // namespace lidarscope::core::io
