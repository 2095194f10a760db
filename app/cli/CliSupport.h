#pragma once
// What every lidarscope-cli command shares: common flags, progress on stderr, JSON on stdout,
// Ctrl-C as cancellation.

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/ParsePoint.h"
#include "core/common/TaskContext.h"
#include "core/io/CloudIo.h"
#include "core/settings/AnalysisSettings.h"

namespace lidarscope::app {

struct CommonOptions {
  bool json = false;
  bool progress = false;
  int threads = 0;  ///< 0: all cores
  std::string columns;
  std::string nonFinite = "drop";
  /// "X,Y,Z": the local frame's origin (a batch's tiles: their manifest's).
  std::string frameOrigin;
};

/// The analysis flags (cli.md's common options) as strings until validated.
struct AnalysisOptions {
  double voxel = 0.1;
  double radius = 0.4;
  std::string method = "fast";
  std::string axis = "x";
  bool spherical = false;
  int minSupport = 5;
  /// The flags that shape the features (so a model's settings apply unless given explicitly).
  CLI::Option* voxelFlag = nullptr;
  CLI::Option* radiusFlag = nullptr;
  CLI::Option* minSupportFlag = nullptr;
  bool shapeGiven() const {
    return voxelFlag->count() + radiusFlag->count() + minSupportFlag->count() > 0;
  }
};

/// Adds --voxel --radius --method --axis --spherical --min-support.
/// A command line whose options pass one by one but not together (exit 2, as a parse error).
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// "name: what it does; ..." for every method a batch grid (or a stream) runs.
std::string supportMethodHelp(bool streaming);
/// Accepts a support method name (earlier names too); streaming also accepts incremental.
CLI::Validator supportMethodValidator(bool streaming);
void addAnalysisFlags(CLI::App& command, AnalysisOptions& options);
/// Settings from the flags; throws ParameterError for invalid combinations.
core::AnalysisSettings settingsFrom(const AnalysisOptions& options, const CommonOptions& common);

/// Option checks whose message names the rule and the value ("must be a number > 0, got -1"):
/// CLI11's own PositiveNumber and NonNegativeNumber print the range up to the largest double.
extern const CLI::Validator kPositive;
extern const CLI::Validator kNonNegative;

/// Adds --json --progress --threads to a subcommand.
void addCommonFlags(CLI::App& command, CommonOptions& options);
/// Adds --columns and --non-finite (reading options).
void addReadFlags(CLI::App& command, CommonOptions& options);
core::io::ReadOptions readOptionsFrom(const CommonOptions& options);
/// Reads an input cloud with the --columns / --non-finite options and prints the reader's
/// warnings (points dropped for NaN/Inf coordinates, ignored properties) on stderr, so no command
/// works on a silently shortened cloud.
/// "X,Y,Z" as --frame-origin reads it back exactly.
std::string frameOriginText(const Eigen::Vector3d& origin);

core::io::ReadResult readInputCloud(const std::string& path, const CommonOptions& options,
                                    core::TaskContext& task);

/// How a command writes its output cloud (cli.md: --fields, --las-classes, --crs).
struct OutputOptions {
  std::string fields;      ///< comma-separated field names to write (x, y, z always); "" = all
  std::string lasClasses;  ///< NAME=CODE,... over the default ASPRS codes
  std::string crs;         ///< EPSG:N, WKT text or a file holding WKT; "" = the input's
};
/// Adds --fields --las-classes --crs to a command that writes a cloud.
void addWriteFlags(CLI::App& command, OutputOptions& options);
/// --tile-points N: a one-shot run builds the grid a tile of about N points at a time
/// (core::FeatureRun::setTiling; the same results, a fraction of the memory); 0: whole.
void addTilingFlag(CLI::App& command, std::size_t& pointsPerTile);
/// Checks the output flags before any work (a bad --crs fails in a second, not after the run).
void validateOutputOptions(const OutputOptions& options);
/// Refuses, before any work, a cloud output whose name is of no format LidarScope writes.
void checkWritableCloudPath(const std::string& path);
/// Writes `cloud` to `path` as the flags say: the CRS set, classes (the "class" field, indices into
/// classNames) into the LAS classification field when the output is LAS or LAZ, only the fields
/// asked for (the others are removed from `cloud`). Throws ParameterError for an unknown field.
void writeOutputCloud(const std::string& path, core::PointCloud& cloud,
                      const OutputOptions& options, const std::vector<std::string>& classNames,
                      core::TaskContext& task);

/// The process-wide cancel token (set by SIGINT/SIGTERM).
core::CancelToken& cancelToken();
void installSignalHandlers();

/// A TaskContext that prints a progress line on stderr when --progress is given.
core::TaskContext makeTask(const CommonOptions& options);

/// A tile of a batch (`tile`; its points carry the halo flag) keeps only its core points, without
/// the flag: what classify and features write of a tile. Other clouds stay as they are.
void keepTileCore(core::PointCloud& cloud, const OutputOptions& writing);

/// Median (the upper one of an even count; 0 when empty), for --repeat and summaries.
double median(std::vector<double> values);
/// The items of a comma-separated list ("a,b,c"), empty items left out.
std::vector<std::string> splitList(const std::string& text);
/// A comma-separated list of positive lengths in metres ("0.2,0.4,0.8"); UsageError naming
/// `flag` and the item that is not one.
std::vector<double> parseRadii(const std::string& flag, const std::string& text);

/// Seconds since start, for the JSON timings.
double secondsSince(std::chrono::steady_clock::time_point start);

using core::parsePoint;  // "X,Y,Z" (core/common/ParsePoint.h)

/// JSON of bounds {min:[x,y,z], max:[x,y,z]}.
nlohmann::json boundsJson(const core::Bounds& bounds);

}  // namespace lidarscope::app
