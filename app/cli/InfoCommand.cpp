// lidarscope-cli info FILE...: points, fields, bounds and density of each file.

#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/io/CoordinateSystem.h"

namespace lidarscope::app {

namespace {

struct InfoArguments {
  std::vector<std::string> files;
  CommonOptions common;
};

nlohmann::json describe(const std::string& path, const core::io::ReadResult& result,
                        double seconds) {
  const auto& cloud = result.cloud;
  const core::Bounds bounds = cloud.bounds();
  const Eigen::Vector3d extent = bounds.extent();
  const double area = extent.x() * extent.y();
  nlohmann::json fields = nlohmann::json::array();
  for (const auto& field : cloud.fields()) {
    fields.push_back(
        {{"name", field.name()}, {"type", std::string(core::scalarName(field.type()))}});
  }
  nlohmann::json entry = {
      {"file", path},
      {"format", std::string(core::io::formatName(result.report.format))},
      {"points", cloud.size()},
      {"records_in_file", result.report.recordsInFile},
      {"dropped_non_finite", result.report.droppedNonFinite},
      {"fields", fields},
      {"bounds", boundsJson(bounds)},
      {"extent", {extent.x(), extent.y(), extent.z()}},
      // Points per square metre of the XY bounding box: a quick, scanner-agnostic density.
      {"density_xy_per_m2", area > 0 ? static_cast<double>(cloud.size()) / area : 0.0},
      {"origin", {cloud.origin().x(), cloud.origin().y(), cloud.origin().z()}},
      {"bytes_per_point", cloud.bytesPerPoint()},
      {"read_s", seconds},
      {"warnings", result.report.warnings},
      {"notes", result.report.notes},
  };
  // LAS/LAZ: the coordinate reference system the file declares (null when none), and the records
  // kept for writing again.
  const auto format = result.report.format;
  if (format == core::io::CloudFormat::Las || format == core::io::CloudFormat::Laz) {
    const auto crs = cloud.las ? core::io::describeCrs(cloud.las->records) : std::nullopt;
    entry["crs"] = crs ? nlohmann::json(*crs) : nlohmann::json(nullptr);
    nlohmann::json records = nlohmann::json::array();
    if (cloud.las) {
      for (const auto& record : cloud.las->records) {
        records.push_back({{"user_id", record.userId},
                           {"record_id", record.recordId},
                           {"bytes", record.data.size()},
                           {"extended", record.extended}});
      }
    }
    entry["las_records"] = records;
  }
  if (cloud.sensorOrigin) {
    entry["sensor_origin"] = {cloud.sensorOrigin->x(), cloud.sensorOrigin->y(),
                              cloud.sensorOrigin->z()};
  }
  return entry;
}

void printHuman(const nlohmann::json& entry) {
  std::printf("%s\n", entry["file"].get<std::string>().c_str());
  std::printf("  format   %s\n", entry["format"].get<std::string>().c_str());
  std::printf("  points   %zu", entry["points"].get<std::size_t>());
  if (entry["dropped_non_finite"].get<std::size_t>() > 0) {
    std::printf(" (%zu with NaN/Inf coordinates dropped)",
                entry["dropped_non_finite"].get<std::size_t>());
  }
  std::printf("\n  fields   x y z");
  for (const auto& field : entry["fields"]) {
    std::printf(" %s:%s", field["name"].get<std::string>().c_str(),
                field["type"].get<std::string>().c_str());
  }
  const auto& low = entry["bounds"]["min"];
  const auto& high = entry["bounds"]["max"];
  std::printf("\n  bounds   [%.3f, %.3f] x [%.3f, %.3f] x [%.3f, %.3f] m\n", low[0].get<double>(),
              high[0].get<double>(), low[1].get<double>(), high[1].get<double>(),
              low[2].get<double>(), high[2].get<double>());
  std::printf("  density  %.1f points/m^2 (XY bounding box)\n",
              entry["density_xy_per_m2"].get<double>());
  if (entry.contains("crs")) {
    std::printf("  crs      %s\n",
                entry["crs"].is_null() ? "none declared" : entry["crs"].get<std::string>().c_str());
  }
  for (const auto& warning : entry["warnings"]) {
    std::printf("  warning  %s\n", warning.get<std::string>().c_str());
  }
  for (const auto& note : entry["notes"]) {
    std::printf("  note     %s\n", note.get<std::string>().c_str());
  }
}

}  // namespace

CommandRunner addInfoCommand(CLI::App& cli) {
  auto arguments = std::make_shared<InfoArguments>();
  CLI::App* command = cli.add_subcommand("info", "Points, fields, bounds and density of clouds");
  command->add_option("files", arguments->files, "Point cloud files")->required();
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  return [arguments]() {
    auto task = makeTask(arguments->common);
    const auto readOptions = readOptionsFrom(arguments->common);
    nlohmann::json files = nlohmann::json::array();
    for (const auto& path : arguments->files) {
      const auto start = std::chrono::steady_clock::now();
      const auto result = core::io::readCloud(path, readOptions, task);
      const auto entry = describe(path, result, secondsSince(start));
      if (!arguments->common.json) {
        printHuman(entry);
      }
      files.push_back(entry);
    }
    if (arguments->common.json) {
      std::printf("%s\n", nlohmann::json{{"files", files}}.dump(2).c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
