#include "app/cli/CliSupport.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "app/cli/Commands.h"
#include "core/batch/TileGrid.h"
#include "core/common/Error.h"
#include "core/io/CloudExport.h"
#include "core/io/CloudFormat.h"
#include "core/io/CoordinateSystem.h"
#include "core/io/LasClasses.h"
#include "core/pipeline/FeaturePipeline.h"

namespace lidarscope::app {

namespace {
/// A number above zero, or from zero on when `zeroAllowed`.
CLI::Validator numberFromZero(bool zeroAllowed, const std::string& name) {
  const std::string rule = zeroAllowed ? ">= 0" : "> 0";
  return CLI::Validator(
      [zeroAllowed, rule](std::string& text) -> std::string {
        double value = 0.0;
        std::istringstream in(text);
        in >> value;
        if (in.fail() || !in.eof() || !std::isfinite(value) || value < 0.0 ||
            (!zeroAllowed && value == 0.0)) {
          return "must be a number " + rule + ", got '" + text + "'";
        }
        return {};
      },
      name);
}
}  // namespace

std::string supportMethodHelp(bool streaming) {
  std::string help;
  for (const auto method : core::supportMethods(streaming)) {
    help += (help.empty() ? "" : "; ") + std::string(core::methodName(method)) + ": " +
            std::string(core::methodSummary(method));
  }
  return help;
}

CLI::Validator supportMethodValidator(bool streaming) {
  return CLI::Validator(
      [streaming](std::string& text) -> std::string {
        try {
          core::parseSupportMethod(text, streaming);
        } catch (const core::ParameterError& error) {
          return error.what();
        }
        return {};
      },
      "METHOD");
}

const CLI::Validator kPositive = numberFromZero(false, "POSITIVE");
const CLI::Validator kNonNegative = numberFromZero(true, "NONNEGATIVE");

void addCommonFlags(CLI::App& command, CommonOptions& options) {
  command.add_flag("--json", options.json, "Print one JSON summary of the run on stdout");
  command.add_flag("--progress", options.progress, "Show progress on stderr");
  command.add_option("--threads", options.threads, "Worker threads (0: all cores)")
      ->check(kNonNegative);
}

void addReadFlags(CLI::App& command, CommonOptions& options) {
  command.add_option("--columns", options.columns,
                     "Text files: column names in order, e.g. x,y,z,label,confidence ('_' skips)");
  command
      .add_option("--non-finite", options.nonFinite,
                  "Points with NaN/Inf coordinates: drop (and report) or reject")
      ->check(CLI::IsMember({"drop", "reject"}));
  command.add_option("--frame-origin", options.frameOrigin,
                     "The local frame's origin X,Y,Z in metres (default: from the first point); "
                     "a batch's tiles take their manifest's origin");
}

void addAnalysisFlags(CLI::App& command, AnalysisOptions& options) {
  options.voxelFlag =
      command.add_option("--voxel", options.voxel, "Voxel edge in metres (default 0.1)")
          ->check(kPositive);
  options.radiusFlag =
      command.add_option("--radius", options.radius, "Support radius in metres (default 0.4)")
          ->check(kPositive);
  command
      .add_option("--method", options.method,
                  "Support method (default fast): " + supportMethodHelp(false))
      ->check(supportMethodValidator(false));
  command.add_option("--axis", options.axis, "Scan axis of default-scan: x|y|z")
      ->check(CLI::IsMember({"x", "y", "z"}));
  command.add_flag("--spherical", options.spherical, "Direct method: ball instead of cube");
  options.minSupportFlag = command
                               .add_option("--min-support", options.minSupport,
                                           "Fewest support points for features (default 5)")
                               ->check(kNonNegative);
}

core::AnalysisSettings settingsFrom(const AnalysisOptions& options, const CommonOptions& common) {
  core::AnalysisSettings settings;
  settings.voxelSize = options.voxel;
  settings.supportRadius = options.radius;
  settings.method = core::parseSupportMethod(options.method, false);
  settings.scanAxis = *core::axisFromName(options.axis);
  settings.sphericalDirect = options.spherical;
  settings.minSupportPoints = options.minSupport;
  settings.threads = common.threads;
  try {
    settings.validate();
  } catch (const core::ParameterError& error) {
    // Each option alone passed its own check: their combination (a radius of too many voxels,
    // say) is still the command line's fault, so it is a usage error naming them.
    std::string given;
    const auto name = [&](const CLI::Option* option) {
      if (option != nullptr && option->count() > 0) {
        // As the user typed it.
        given += (given.empty() ? "" : ", ") + option->get_name() + " " + option->results().back();
      }
    };
    name(options.radiusFlag);
    name(options.voxelFlag);
    name(options.minSupportFlag);
    throw UsageError((given.empty() ? std::string() : given + ": ") + error.what());
  }
  return settings;
}

core::io::ReadOptions readOptionsFrom(const CommonOptions& options) {
  core::io::ReadOptions read;
  std::stringstream stream(options.columns);
  std::string name;
  while (std::getline(stream, name, ',')) {
    read.columns.push_back(name);
  }
  read.nonFinite = options.nonFinite == "reject" ? core::io::NonFinitePolicy::Reject
                                                 : core::io::NonFinitePolicy::Drop;
  if (!options.frameOrigin.empty()) {
    read.origin = parsePoint(options.frameOrigin, "--frame-origin");
  }
  return read;
}

namespace {
// The cloud the command read last: an error about its points (GridRangeError) names it.
std::string g_lastInput;
}  // namespace

std::string frameOriginText(const Eigen::Vector3d& origin) {
  char text[128];
  std::snprintf(text, sizeof(text), "%.17g,%.17g,%.17g", origin.x(), origin.y(), origin.z());
  return text;
}

core::io::ReadResult readInputCloud(const std::string& path, const CommonOptions& options,
                                    core::TaskContext& task) {
  g_lastInput = path;
  core::io::ReadResult read = core::io::readCloud(path, readOptionsFrom(options), task);
  for (const auto& warning : read.report.warnings) {
    std::fprintf(stderr, "warning: %s: %s\n", path.c_str(), warning.c_str());
  }
  return read;
}

void addWriteFlags(CLI::App& command, OutputOptions& options) {
  command.add_option("--fields", options.fields,
                     "Write only these fields (comma-separated; x, y, z always), default all");
  command.add_option("--las-classes", options.lasClasses,
                     "LAS/LAZ output: class codes for the classification field, NAME=CODE,... "
                     "(default scatter=5,linear=14,surface=2,unknown=1 and the ASPRS codes of "
                     "the Oakland classes)");
  command.add_option("--crs", options.crs,
                     "LAS/LAZ output: coordinate reference system, EPSG:N or WKT (text or a file)");
}

void addTilingFlag(CLI::App& command, std::size_t& pointsPerTile) {
  command.add_option("--tile-points", pointsPerTile,
                     "Build the grid a tile of about N points at a time: the same results in a "
                     "fraction of the memory (default " +
                         std::to_string(core::kOneShotPointsPerTile) +
                         "; 0: the whole grid at once)");
}

namespace {
std::string crsSpec(const std::string& crs) {
  std::ifstream file(crs);
  if (crs.find('[') == std::string::npos && file) {
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  return crs;
}
}  // namespace

void validateOutputOptions(const OutputOptions& options) {
  if (!options.lasClasses.empty()) {
    core::io::LasClassMap::parse(options.lasClasses);
  }
  if (!options.crs.empty()) {
    core::PointCloud probe;
    core::io::setCrs(probe, crsSpec(options.crs));
  }
}

void checkWritableCloudPath(const std::string& path) {
  const auto format = core::io::formatFromPath(path);
  if (!core::io::canWrite(format)) {
    throw core::IoError(path, "",
                        "writing " + std::string(core::io::formatName(format)) +
                            " is not supported (write .pcd, .ply, .las, .laz or text)");
  }
}

void writeOutputCloud(const std::string& path, core::PointCloud& cloud,
                      const OutputOptions& options, const std::vector<std::string>& classNames,
                      core::TaskContext& task) {
  core::io::ExportOptions exportOptions;
  std::stringstream list(options.fields);
  std::string name;
  while (std::getline(list, name, ',')) {
    exportOptions.fields.push_back(name);
  }
  // A tile's output keeps its points' input indices whatever --fields says: merge needs them.
  if (!exportOptions.fields.empty() && cloud.findField(core::kTileSourceField) != nullptr &&
      std::find(exportOptions.fields.begin(), exportOptions.fields.end(), core::kTileSourceField) ==
          exportOptions.fields.end()) {
    exportOptions.fields.push_back(core::kTileSourceField);
  }
  exportOptions.classNames = classNames;
  if (!options.lasClasses.empty()) {
    exportOptions.classMap = core::io::LasClassMap::parse(options.lasClasses);
  }
  if (!options.crs.empty()) {
    exportOptions.crs = crsSpec(options.crs);
  }
  exportOptions.fieldsChosenBy = "--fields";
  core::io::exportCloud(path, cloud, exportOptions, task);
}

void keepTileCore(core::PointCloud& cloud, const OutputOptions& writing) {
  const core::PointField* halo = cloud.findField(core::kTileHaloField);
  if (halo == nullptr) {
    return;
  }
  // Only the fields to be written are made columns (a tile's every feature field was most of
  // its run); an unknown name is left for the export to name.
  if (!writing.fields.empty()) {
    std::vector<std::string> wanted = splitList(writing.fields);
    wanted.push_back(core::kTileHaloField);
    wanted.push_back(core::kTileSourceField);
    std::vector<std::string> unwanted;
    for (const core::PointField& field : cloud.fields()) {
      if (std::find(wanted.begin(), wanted.end(), field.name()) == wanted.end()) {
        unwanted.push_back(field.name());
      }
    }
    for (const std::string& name : unwanted) {
      cloud.removeField(name);
    }
    halo = cloud.findField(core::kTileHaloField);
  }
  std::vector<unsigned char> keep(cloud.size());
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    keep[p] = halo->valueAsDouble(p) == 0.0 ? 1 : 0;
  }
  cloud.removeField(core::kTileHaloField);
  for (core::PointField& field : cloud.fields()) {
    field.materialize();  // per-voxel results are computed fields: columns before compacting
  }
  cloud.compact(keep);
}

core::CancelToken& cancelToken() {
  static core::CancelToken token;
  return token;
}

namespace {
extern "C" void onSignal(int /*signal*/) { cancelToken().requestCancel(); }
}  // namespace

void installSignalHandlers() {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

core::TaskContext makeTask(const CommonOptions& options) {
  if (!options.progress) {
    return core::TaskContext({}, &cancelToken());
  }
  return core::TaskContext(
      [](double fraction, const std::string& stage) {
        std::fprintf(stderr, "\r%-10s %5.1f %%", stage.c_str(), 100.0 * fraction);
        if (fraction >= 1.0) {
          std::fputc('\n', stderr);
        }
        std::fflush(stderr);
      },
      &cancelToken(), std::chrono::milliseconds(100));
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    if (!item.empty()) {
      items.push_back(item);
    }
  }
  return items;
}

std::vector<double> parseRadii(const std::string& flag, const std::string& text) {
  std::vector<double> radii;
  for (const std::string& item : splitList(text)) {
    std::size_t used = 0;
    double radius = 0.0;
    try {
      radius = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !(radius > 0.0) || !std::isfinite(radius)) {
      throw UsageError(flag + " " + text + ": '" + item + "' is not a positive length");
    }
    radii.push_back(radius);
  }
  return radii;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json boundsJson(const core::Bounds& bounds) {
  return {{"min", {bounds.min.x(), bounds.min.y(), bounds.min.z()}},
          {"max", {bounds.max.x(), bounds.max.y(), bounds.max.z()}}};
}

int runCommandLine(CLI::App& cli, const std::map<std::string, CommandRunner>& runners, int argc,
                   char** argv) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& request) {
    return cli.exit(request);
  } catch (const CLI::CallForAllHelp& request) {
    return cli.exit(request);
  } catch (const CLI::CallForVersion& request) {
    return cli.exit(request);
  } catch (const CLI::ParseError& error) {
    // A usage error: one line, as every other failure, and exit 2 (CLI11's own codes are 100+).
    const auto parsed = cli.get_subcommands();
    const std::string name = parsed.empty() ? "" : " " + parsed.front()->get_name();
    std::fprintf(stderr, "lidarscope-cli%s: %s (see --help)\n", name.c_str(), error.what());
    return 2;
  }
  installSignalHandlers();
  const std::string name = cli.get_subcommands().front()->get_name();
  try {
    return runners.at(name)();
  } catch (const core::CancelledError& error) {
    std::fprintf(stderr, "lidarscope-cli %s: cancelled; no output written\n", name.c_str());
    return 130;
  } catch (const UsageError& error) {
    std::fprintf(stderr, "lidarscope-cli %s: %s (see --help)\n", name.c_str(), error.what());
    return 2;
  } catch (const core::GridRangeError& error) {
    std::fprintf(stderr, "lidarscope-cli %s: %s%s\n", name.c_str(),
                 g_lastInput.empty() ? "" : (g_lastInput + ": ").c_str(), error.what());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "lidarscope-cli %s: %s\n", name.c_str(), error.what());
    return 1;
  }
}

}  // namespace lidarscope::app
