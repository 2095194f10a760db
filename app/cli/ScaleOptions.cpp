#include "app/cli/ScaleOptions.h"

#include "app/cli/CliSupport.h"
#include "core/common/Error.h"

namespace lidarscope::app {

void addScaleFlags(CLI::App& command, ScaleOptions& options) {
  core::ScaleParameters& p = options.parameters;
  command.add_option("--noise", p.mitra.sensorNoise,
                     "Sensor noise sigma_n in metres (Mitra; default 0.01)");
  command.add_option("--eps", p.mitra.epsilon, "Mitra's failure probability eps (default 0.1)");
  command.add_option("--c1", p.mitra.c1,
                     "Mitra's constant c1 (default 10, calibrated; 1 in the paper's form)");
  command.add_option("--c2", p.mitra.c2, "Mitra's constant c2 (default 1)");
  command.add_option("--gamma", p.dampening, "Dampening gamma in (0, 1]; 1 = none (default 0.5)");
  command.add_flag(
      "!--fixed-gamma", p.adaptiveDampening,
      "Keep gamma fixed (Lalonde et al.'s rule) instead of halving it when a step reverses");
  command.add_flag(
      "!--no-refine", p.refineByPredictedError,
      "Mitra: keep the iteration's k instead of refining it by the predicted normal error");
  command.add_option("--k0", p.k0, "Starting neighbour count (default 15)");
  command.add_option("--k-min", p.kMin, "Smallest neighbour count (default 10)");
  command.add_option("--k-max", p.kMax,
                     "Largest neighbour count (default: what a flat surface of the cloud's median "
                     "density holds within 0.8 m, 200 to 2000)");
  command.add_option("--k-step", p.kStep, "Eigenentropy: step of the k search (default 1)");
  command.add_option("--max-iterations", p.maxIterations, "Mitra: iteration limit (default 30)");
  command.add_option("--radii", p.radii, "Dimensionality: candidate radii in metres")
      ->delimiter(',');
  command
      .add_option("--curvature", options.curvature, "Mitra's curvature: normal-variance|gumhold")
      ->check(CLI::IsMember({"normal-variance", "gumhold"}));
  command.add_option("--origin", options.origin, "Sensor origin X,Y,Z: normals turn toward it");
}

core::ScaleParameters scaleParametersFrom(const ScaleOptions& options, core::ScaleMethod method,
                                          int threads) {
  core::ScaleParameters p = options.parameters;
  p.method = method;
  p.curvature = core::parseCurvatureEstimate(options.curvature);
  p.threads = threads;
  if (!options.origin.empty()) {
    p.sensorOrigin = parsePoint(options.origin, "--origin");
  }
  p.validate();
  return p;
}

}  // namespace lidarscope::app
