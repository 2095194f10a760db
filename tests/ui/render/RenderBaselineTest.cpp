// Offscreen images against baselines (style.md): fixed size and camera, multisampling off, compared
// by tests/support/ImageComparison (its tolerance, its actual and diff images on failure).

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "core/classify/ThresholdClassifier.h"
#include "core/classify/VoxelClasses.h"
#include "core/common/Error.h"
#include "core/ndt/NdtGrid.h"
#include "core/pipeline/FeaturePipeline.h"
#include "core/scale/ScaleSelection.h"
#include "tests/support/ImageComparison.h"
#include "tests/support/SyntheticClouds.h"
#include "ui/render/OffscreenRender.h"

namespace lidarscope::ui {
namespace {

// A ground square, a wire above it and a bush, classified by the default thresholds.
core::PointCloud classifiedScene() {
  core::PointCloud scene = test::flatGround(20000, 6, 6, 0.005, 201);
  const core::PointCloud wire = test::noisySegment(3000, 5.0, 0.005, 202);
  const core::PointCloud bush = test::uniformBall(5000, 0.8, 203);
  for (std::size_t i = 0; i < wire.size(); ++i) {
    scene.x().push_back(wire.x()[i] + 3.0F);
    scene.y().push_back(wire.y()[i] + 3.0F);
    scene.z().push_back(wire.z()[i] + 2.5F);
  }
  for (std::size_t i = 0; i < bush.size(); ++i) {
    scene.x().push_back(bush.x()[i] + 1.5F);
    scene.y().push_back(bush.y()[i] + 1.5F);
    scene.z().push_back(bush.z()[i] + 1.0F);
  }
  core::FeatureRun run;
  core::AnalysisSettings settings;
  settings.threads = 1;
  run.run(scene, settings);
  core::VoxelClasses classes;
  core::classifyByThresholds(run.features(), {}, 1, classes);
  core::attachClassesToPoints(run.grid(), classes, scene);
  return scene;
}

void compareWithBaseline(const RgbImage& image, const std::string& name) {
  test::PngIo png;
  png.read = [](const std::string& path) -> std::optional<test::Rgb8Image> {
    if (!std::filesystem::exists(path)) {
      return std::nullopt;
    }
    const RgbImage read = readPng(path);
    return test::Rgb8Image{read.width, read.height, read.rgb};
  };
  png.write = [](const test::Rgb8Image& out, const std::string& path) {
    writePng(RgbImage{out.width, out.height, out.rgb, {}}, path);
  };
  test::expectMatchesBaseline({image.width, image.height, image.rgb}, LIDARSCOPE_BASELINE_DIR, name,
                              png);
}

TEST(ImageComparison, ToleratesRoundingAndCatchesAChangedRegion) {
  test::Rgb8Image base{100, 100, std::vector<std::uint8_t>(100 * 100 * 3, 128)};
  test::Rgb8Image rounded = base;
  for (std::size_t i = 0; i < rounded.rgb.size(); i += 7) {
    rounded.rgb[i] = static_cast<std::uint8_t>(rounded.rgb[i] + test::kChannelTolerance);
  }
  EXPECT_TRUE(test::compareImages(rounded, base).matches()) << "rounding within the tolerance";
  test::Rgb8Image changed = base;
  for (int y = 40; y < 45; ++y) {  // a 5 x 5 block: a point drawn larger, a label moved
    for (int x = 40; x < 45; ++x) {
      changed.rgb[static_cast<std::size_t>(3 * (y * 100 + x))] = 255;
    }
  }
  const test::ImageDifference difference = test::compareImages(changed, base);
  EXPECT_EQ(difference.differing, 25U);
  EXPECT_FALSE(difference.matches());
  EXPECT_EQ(difference.diff.rgb[static_cast<std::size_t>(3 * (42 * 100 + 42))], 255)
      << "marked red";
  EXPECT_THROW(test::compareImages(test::Rgb8Image{10, 10, std::vector<std::uint8_t>(300)}, base),
               std::invalid_argument);
}

TEST(RenderBaseline, ClassColoursAndLegend) {
  const core::PointCloud scene = classifiedScene();
  CloudScene view;
  view.setCloud(scene);
  view.setColors(colorPoints(scene, "class"));
  view.setPointSize(2.0F);
  view.setCamera(CameraPreset::Iso);
  compareWithBaseline(renderOffscreen(view, 480, 320), "classes_iso");
}

TEST(RenderBaseline, ElevationColourBarTopView) {
  const core::PointCloud scene = classifiedScene();
  CloudScene view;
  view.setCloud(scene);
  view.setColors(colorPoints(scene, "elevation"));
  view.setPointSize(3.0F);
  view.setCamera(CameraPreset::Top);
  compareWithBaseline(renderOffscreen(view, 480, 320), "elevation_top");
}

TEST(RenderBaseline, ThePaletteReachesThePixels) {
  // Independent of any baseline: a flat surface-class cloud seen from the top fills the centre
  // of the image with the surface colour.
  core::PointCloud ground = test::flatGround(40000, 4, 4, 0.001, 204);
  auto* label = ground.fieldOrAdd("class", core::ScalarType::UInt8).data<std::uint8_t>();
  std::fill(label, label + ground.size(), std::uint8_t{2});
  CloudScene view;
  view.setCloud(ground);
  view.setColors(colorPoints(ground, "class"));
  view.setLegendVisible(false);
  view.setPointSize(4.0F);
  view.setCamera(CameraPreset::Top);
  const RgbImage image = renderOffscreen(view, 200, 200);
  const std::size_t centre = 3 * (100 * 200 + 100);
  const Rgb surface = classColor(2);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(image.rgb[centre + c], surface[c], 3) << "channel " << c;
  }
}

TEST(RenderBaseline, LegendsAreDrawnAboveTheEyeDomeLightingAndFitTheirEntries) {
  const core::PointCloud scene = classifiedScene();
  CloudScene view;
  view.setCloud(scene);
  view.setColors(colorPoints(scene, "class"));
  view.setPointSize(2.0F);
  view.setCamera(CameraPreset::Iso);
  const RgbImage plain = renderOffscreen(view, 480, 320);
  view.setEyeDomeLighting(true);
  const RgbImage shaded = renderOffscreen(view, 480, 320);
  view.setLegendVisible(false);
  const RgbImage shadedBare = renderOffscreen(view, 480, 320);
  view.setEyeDomeLighting(false);
  const RgbImage bare = renderOffscreen(view, 480, 320);
  const auto pixel = [](const RgbImage& image, int x, int y) {
    const std::size_t at = 3 * static_cast<std::size_t>(y * image.width + x);
    return std::array<int, 3>{image.rgb[at], image.rgb[at + 1], image.rgb[at + 2]};
  };
  const auto far = [](const std::array<int, 3>& a, const std::array<int, 3>& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 60;
  };
  // The legend's own pixels (where it changes the picture, over the background: text over
  // points blends with them) keep their colour under the shading, while the points change.
  const std::array<int, 3> background = pixel(bare, 0, 0);
  std::size_t legendPixels = 0;
  std::size_t legendShaded = 0;
  std::size_t pointsShaded = 0;
  int top = plain.height;
  int bottom = -1;
  for (int y = 0; y < plain.height; ++y) {
    for (int x = 0; x < plain.width; ++x) {
      if (far(pixel(plain, x, y), pixel(bare, x, y))) {
        const bool overBackground =
            !far(pixel(bare, x, y), background) && !far(pixel(shadedBare, x, y), background);
        legendPixels += overBackground ? 1 : 0;
        legendShaded += overBackground && far(pixel(plain, x, y), pixel(shaded, x, y)) ? 1 : 0;
        top = std::min(top, y);
        bottom = std::max(bottom, y);
      } else {
        pointsShaded += far(pixel(bare, x, y), pixel(shadedBare, x, y)) ? 1 : 0;
      }
    }
  }
  ASSERT_GT(legendPixels, 200U) << "the legend is drawn";
  EXPECT_LT(legendShaded, legendPixels / 20) << "eye-dome lighting reached the legend";
  EXPECT_GT(pointsShaded, 1000U) << "and it shades the points";
  // Four classes take about a quarter of the view's height, not four fifths.
  EXPECT_LT(bottom - top, plain.height * 35 / 100) << "legend rows " << top << ".." << bottom;
  // A hidden legend stays hidden when the colouring changes.
  view.setColors(colorPoints(scene, "elevation"));
  EXPECT_FALSE(view.legendVisible());
  const RgbImage recoloured = renderOffscreen(view, 480, 320);
  std::size_t ink = 0;
  for (int y = top; y <= bottom; ++y) {
    for (int x = plain.width * 88 / 100; x < plain.width; ++x) {
      ink += far(pixel(recoloured, x, y), pixel(bare, x, y)) ? 1 : 0;
    }
  }
  EXPECT_LT(ink, legendPixels / 4) << "a legend came back";
}

// A floor and a wall along x = 3 as NDT cells: green discs and cyan discs (the paper's figure).
std::vector<Ellipsoid> floorAndWallCells() {
  core::PointCloud scene = test::flatGround(20000, 6, 6, 0.01, 205);
  const core::PointCloud wall = test::flatGround(10000, 6, 3, 0.01, 206);
  for (std::size_t i = 0; i < wall.size(); ++i) {  // the ground rotated upright at x = 3
    scene.x().push_back(3.0F + wall.z()[i]);
    scene.y().push_back(wall.x()[i]);
    scene.z().push_back(wall.y()[i] + 1.5F);
  }
  core::NdtOptions options;
  options.cellSize = 1.0;
  const core::NdtGrid grid(scene, options, 1);
  return ndtEllipsoids(grid.cells(), 1.0);
}

TEST(RenderBaseline, NdtEllipsoidsOfAFloorAndAWall) {
  CloudScene view;
  view.setEllipsoids(floorAndWallCells());
  view.setCamera(CameraPreset::Iso);
  compareWithBaseline(renderOffscreen(view, 480, 320), "ndt_ellipsoids_iso");
}

TEST(RenderBaseline, NdtClassColoursReachThePixels) {
  const std::vector<Ellipsoid> cells = floorAndWallCells();
  CloudScene view;
  view.setEllipsoids(cells);
  EXPECT_EQ(view.ellipsoidCount(), cells.size());
  view.setCamera(CameraPreset::Iso);
  const RgbImage image = renderOffscreen(view, 320, 240);
  // Shading darkens the colours: count pixels by their dominant channels.
  std::size_t green = 0;
  std::size_t cyan = 0;
  std::size_t red = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    const int r = image.rgb[i];
    const int g = image.rgb[i + 1];
    const int b = image.rgb[i + 2];
    green += g > 80 && g > 2 * r && g > 2 * b ? 1 : 0;
    cyan += g > 80 && b > 80 && g > 2 * r && b > 2 * r ? 1 : 0;
    red += r > 80 && r > 2 * g && r > 2 * b ? 1 : 0;
  }
  EXPECT_GT(green, 1000U) << "floor cells are green";
  EXPECT_GT(cyan, 500U) << "wall cells are cyan";
  EXPECT_LT(red, 50U) << "no rough cells on flat patches";
}

TEST(RenderBaseline, OrbitFramesTurnTheCameraAndAreTimed) {
  const core::PointCloud scene = classifiedScene();
  CloudScene view;
  view.setCloud(scene);
  view.setCamera(CameraPreset::Iso);
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  double before[3];
  camera->GetPosition(before);
  const OrbitTiming timing = orbitTiming(view, 160, 120, 18);
  const double seconds = timing.frameSeconds;
  double after[3];
  camera->GetPosition(after);
  EXPECT_GT(seconds, 0.0);
  // 18 frames of 5 degrees: the camera has swung 90 degrees about the focal point.
  double focal[3];
  camera->GetFocalPoint(focal);
  const Eigen::Vector3d a = Eigen::Vector3d(before[0], before[1], before[2]) -
                            Eigen::Vector3d(focal[0], focal[1], focal[2]);
  const Eigen::Vector3d b =
      Eigen::Vector3d(after[0], after[1], after[2]) - Eigen::Vector3d(focal[0], focal[1], focal[2]);
  EXPECT_NEAR(std::acos(a.normalized().dot(b.normalized())) * 180.0 / M_PI, 90.0, 30.0);
  EXPECT_EQ(timing.refineSeconds, 0.0) << "every point drawn: nothing to refine";
  EXPECT_THROW(orbitTiming(view, 160, 120, 0), core::ParameterError);
}

// Voxel support covariances: on flat ground every ellipsoid is a horizontal disc, coloured green
// (orientation) or by planarity near 1; sigma scales the semi-axes.
TEST(EllipsoidGlyphs, VoxelCovariancesOfGroundAreFlatHorizontalDiscs) {
  const core::PointCloud ground = test::flatGround(20000, 6, 6, 0.005, 211);
  core::FeatureRun run;
  core::AnalysisSettings settings;
  settings.threads = 1;
  run.run(ground, settings);
  std::size_t valid = 0;
  for (const auto& f : run.features()) valid += f.valid ? 1 : 0;
  std::vector<Ellipsoid> discs = featureEllipsoids(run.features(), 2.0);
  ASSERT_EQ(discs.size(), valid);
  const auto green = ndtClassColour(core::NdtCellClass::Horizontal);
  std::size_t horizontal = 0;
  for (const Ellipsoid& e : discs) {
    horizontal += e.rgb == green ? 1 : 0;
    EXPECT_NEAR(e.axes.col(0).norm(), 1.0, 1e-6);
    EXPECT_NEAR(std::fabs(e.axes.col(0).dot(e.axes.col(2))), 0.0, 1e-5) << "orthonormal axes";
  }
  EXPECT_GT(horizontal, discs.size() * 95 / 100);
  const core::EigenFeature& f = *std::find_if(run.features().begin(), run.features().end(),
                                              [](const core::EigenFeature& x) { return x.valid; });
  EXPECT_NEAR(discs[0].radii.x(), 2.0 * std::sqrt(f.lambda[0]), 1e-6)
      << "sigma 2: twice the standard deviation";
  EXPECT_GT(ellipsoidValue(discs[0], EllipsoidValue::Planarity), 0.5);
  EXPECT_LT(ellipsoidValue(discs[0], EllipsoidValue::Verticality), 0.1);
  EXPECT_EQ(ellipsoidValue(discs[0], EllipsoidValue::Points), f.supportPoints);
  const ColorLegend legend = colourEllipsoids(discs, EllipsoidValue::Planarity);
  EXPECT_FALSE(legend.categorical);
  EXPECT_LE(legend.min, legend.max);
  EXPECT_EQ(legend.title, "planarity");
  EXPECT_EQ(parseEllipsoidValue("verticality"), EllipsoidValue::Verticality);
  EXPECT_THROW(parseEllipsoidValue("colour"), core::ParameterError);
}

TEST(EllipsoidGlyphs, PointColoursAreAveragedPerVoxel) {
  std::vector<Ellipsoid> two(2);
  two[0].source = 3;
  two[1].source = 7;
  PointColors colours;
  colours.rgb = {10,  20, 30, 30, 40, 50,
                 200, 0,  0,  1,  1,  1};  // points 0, 1 in voxel 3; 2 in 7; 3 elsewhere
  colourEllipsoidsByPoints(two, {3, 3, 7, 5}, colours);
  EXPECT_EQ(two[0].rgb, (std::array<std::uint8_t, 3>{20, 30, 40}));
  EXPECT_EQ(two[1].rgb, (std::array<std::uint8_t, 3>{200, 0, 0}));
  EXPECT_EQ(parseEllipsoidValue("point-colours"), EllipsoidValue::PointColours);
}

TEST(EllipsoidGlyphs, ManyEllipsoidsAreThinnedToTheLevelOfDetail) {
  std::vector<Ellipsoid> many(250000);
  for (std::size_t i = 0; i < many.size(); ++i) {
    many[i].centre =
        Eigen::Vector3d(static_cast<double>(i % 500), static_cast<double>(i / 500), 0.0);
    many[i].radii = Eigen::Vector3d(0.3, 0.2, 0.1 + 1e-6 * static_cast<double>(i));
  }
  CloudScene view;
  view.setEllipsoids(many);
  EXPECT_EQ(view.ellipsoidCount(), 250000U);
  // 1.5M triangles: the 16-triangle sphere on every 3rd (83,334 drawn).
  EXPECT_EQ(view.ellipsoids().trianglesPerGlyph(), 16U);
  EXPECT_EQ(view.drawnEllipsoidCount(), 83334U);
  EXPECT_NEAR(view.ellipsoids().drawnRadii(1).z(), many[3].radii.z(), 1e-6)
      << "the 2nd drawn is the 4th given";
  many.resize(10000);
  view.setEllipsoids(many);
  EXPECT_EQ(view.drawnEllipsoidCount(), 10000U);
  EXPECT_EQ(view.ellipsoids().trianglesPerGlyph(), 100U) << "few: the finest sphere";
  many.resize(30000);
  view.setEllipsoids(many);
  EXPECT_EQ(view.ellipsoids().trianglesPerGlyph(), 36U);
  view.ellipsoids().setTriangleBudget(0);
  view.ellipsoids().setMaxDrawn(0);
  view.setEllipsoids(many);
  EXPECT_EQ(view.drawnEllipsoidCount(), 30000U) << "no limits: all, finest";
  EXPECT_EQ(view.ellipsoids().trianglesPerGlyph(), 100U);
}

// Scale selection's radius as colour: a plane meeting a sphere (small radii at the crease).
TEST(RenderBaseline, ChosenScaleColouring) {
  core::PointCloud scene = test::flatGround(15000, 6, 6, 0.005, 221);
  const core::PointCloud ball = test::uniformBall(4000, 1.0, 222);
  for (std::size_t i = 0; i < ball.size(); ++i) {
    const Eigen::Vector3f p(ball.x()[i], ball.y()[i], ball.z()[i]);
    const Eigen::Vector3f onSphere = p.normalized();  // the ball's directions: a sphere shell
    scene.x().push_back(onSphere.x() + 3.0F);
    scene.y().push_back(onSphere.y() + 3.0F);
    scene.z().push_back(onSphere.z() + 0.5F);
  }
  core::ScaleParameters parameters;
  parameters.mitra.sensorNoise = 0.005;
  parameters.threads = 1;
  core::attachScaleFields(scene, core::selectScales(scene, parameters));
  CloudScene view;
  view.setCloud(scene);
  view.setColors(colorPoints(scene, "scale_radius"));
  view.setCamera(CameraPreset::Iso);
  compareWithBaseline(renderOffscreen(view, 480, 320), "scale_radius_iso");
}

}  // namespace
}  // namespace lidarscope::ui
