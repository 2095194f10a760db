// lidarscope-cli ndt IN OUT: the cells of one NDT map (mean, covariance, axes, class) as CSV, for
// rendering and inspection.

#include <cstdio>
#include <memory>

#include "app/cli/CliSupport.h"
#include "app/cli/Commands.h"
#include "core/io/AtomicFile.h"
#include "core/ndt/NdtGrid.h"
#include "core/ndt/NdtOctree.h"

namespace lidarscope::app {

namespace {
struct NdtArguments {
  std::string input;
  std::string output;
  std::string variant = "grid";
  core::NdtOptions ndt;
  CommonOptions common;
};

void writeCells(const std::string& path, const std::vector<core::NdtCell>& cells,
                const std::vector<double>* sizes, const Eigen::Vector3d& origin) {
  core::io::AtomicFile file(path);
  file.write("x,y,z,points,class,cell_size,l0,l1,l2,e0x,e0y,e0z,e1x,e1y,e1z,e2x,e2y,e2z\n");
  char line[640];
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const core::NdtCell& cell = cells[c];
    const Eigen::Vector3d mean = cell.mean + origin;
    const Eigen::Matrix3d& a = cell.axes;
    const int n = std::snprintf(
        line, sizeof line,
        "%.4f,%.4f,%.4f,%u,%s,%g,%.6g,%.6g,%.6g,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n",
        mean.x(), mean.y(), mean.z(), cell.points,
        std::string(core::ndtCellClassName(cell.cellClass)).c_str(),
        sizes != nullptr ? (*sizes)[c] : 0.0, cell.eigenvalues[0], cell.eigenvalues[1],
        cell.eigenvalues[2], a(0, 0), a(1, 0), a(2, 0), a(0, 1), a(1, 1), a(2, 1), a(0, 2), a(1, 2),
        a(2, 2));
    file.write(line, static_cast<std::size_t>(n));
  }
  file.commit();
}
}  // namespace

CommandRunner addNdtCommand(CLI::App& cli) {
  auto arguments = std::make_shared<NdtArguments>();
  CLI::App* command =
      cli.add_subcommand("ndt", "3D-NDT cells (mean, covariance axes, class) as CSV");
  command->add_option("input", arguments->input, "Input cloud")->required();
  command->add_option("output", arguments->output, "CSV of the cells")->required();
  command
      ->add_option("--variant", arguments->variant,
                   "grid|octree|interp (interp has the grid's cells)")
      ->check(CLI::IsMember({"grid", "octree", "interp"}));
  command->add_option("--cell", arguments->ndt.cellSize,
                      "Cell size in metres (octree: smallest cell; default 1)");
  command->add_option("--min-points", arguments->ndt.minPoints,
                      "Fewest points per Gaussian (default 5)");
  command->add_option("--root", arguments->ndt.octreeRootSize,
                      "Octree root cell in metres (default 4)");
  command->add_option("--max-points", arguments->ndt.octreeMaxPoints,
                      "Octree: split above this many points (default 10)");
  addCommonFlags(*command, arguments->common);
  addReadFlags(*command, arguments->common);
  return [arguments]() {
    arguments->ndt.octreeRootSize =
        std::max(arguments->ndt.octreeRootSize, arguments->ndt.cellSize);
    arguments->ndt.validate();
    auto task = makeTask(arguments->common);
    auto read = readInputCloud(arguments->input, arguments->common, task);
    const auto start = std::chrono::steady_clock::now();
    std::size_t cells = 0;
    double buildSeconds = 0.0;
    std::array<std::size_t, 4> perClass{};
    const auto count = [&perClass](const std::vector<core::NdtCell>& list) {
      for (const core::NdtCell& c : list) {
        ++perClass[static_cast<std::size_t>(c.cellClass)];
      }
    };
    if (arguments->variant == "octree") {
      const core::NdtOctree tree(read.cloud, arguments->ndt, arguments->common.threads, task);
      buildSeconds = secondsSince(start);
      cells = tree.cellCount();
      count(tree.cells());
      writeCells(arguments->output, tree.cells(), &tree.cellSizes(), read.cloud.origin());
    } else {
      const core::NdtGrid grid(read.cloud, arguments->ndt, arguments->common.threads, task);
      buildSeconds = secondsSince(start);
      cells = grid.cellCount();
      count(grid.cells());
      const std::vector<double> sizes(grid.cells().size(), grid.cellSize());
      writeCells(arguments->output, grid.cells(), &sizes, read.cloud.origin());
    }
    if (arguments->common.json) {
      nlohmann::json classes = nlohmann::json::object();
      for (std::size_t c = 0; c < perClass.size(); ++c) {
        classes[std::string(core::ndtCellClassName(static_cast<core::NdtCellClass>(c)))] =
            perClass[c];
      }
      const nlohmann::json summary = {{"input", arguments->input},
                                      {"output", arguments->output},
                                      {"variant", arguments->variant},
                                      {"cell", arguments->ndt.cellSize},
                                      {"points", read.cloud.size()},
                                      {"cells", cells},
                                      {"classes", classes},
                                      {"build_s", buildSeconds}};
      std::printf("%s\n", summary.dump(2).c_str());
    } else {
      std::printf(
          "%zu points -> %zu NDT cells (%s, %g m) in %.4f s: %zu horizontal, %zu vertical, %zu "
          "inclined, "
          "%zu rough; wrote %s\n",
          read.cloud.size(), cells, arguments->variant.c_str(), arguments->ndt.cellSize,
          buildSeconds, perClass[0], perClass[1], perClass[2], perClass[3],
          arguments->output.c_str());
    }
    return 0;
  };
}

}  // namespace lidarscope::app
