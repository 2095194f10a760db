// The legend as drawn: where its entries are (what a click hits), hidden entries dimmed, moved by
// a drag and kept in view, text scaled for large images, clipping swatches, and a transparent
// background that keeps the points' colours.

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>

#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"
#include "ui/render/OffscreenRender.h"

namespace lidarscope::ui {
namespace {

// Two tiers of ground, coloured by a label field of four categories.
core::PointCloud labelledGround() {
  core::PointCloud cloud = test::flatGround(8000, 6, 6, 0.01, 401);
  auto* label = cloud.fieldOrAdd("label", core::ScalarType::Int32).data<std::int32_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    label[p] = 1000 + 100 * static_cast<std::int32_t>(p % 4);
    cloud.z()[p] += cloud.x()[p] > 3.0F ? 1.0F : 0.0F;
  }
  return cloud;
}

std::array<int, 3> pixel(const RgbImage& image, int x, int y) {
  const std::size_t at = 3 * static_cast<std::size_t>(y * image.width + x);
  return {image.rgb[at], image.rgb[at + 1], image.rgb[at + 2]};
}

int distance(const std::array<int, 3>& a, const Rgb& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

TEST(Legend, EachEntryIsWhereItsSwatchIsDrawnAndHiddenOnesAreDimmed) {
  const core::PointCloud cloud = labelledGround();
  CloudScene scene;
  scene.setCloud(cloud);
  scene.setColors(colorPoints(cloud, "label"));
  const ColorLegend& legend = scene.legend();
  ASSERT_EQ(legend.categories.size(), 4U);
  const RgbImage image = renderOffscreen(scene, 640, 480);
  for (std::size_t entry = 0; entry < legend.categories.size(); ++entry) {
    const auto box = scene.legendEntryBox(entry);
    ASSERT_TRUE(box.has_value()) << entry;
    const int x = (*box)[0] + (*box)[2] / 2;
    const int y = (*box)[1] + (*box)[3] / 2;
    EXPECT_LT(distance(pixel(image, x, y), legend.categories[entry].second), 12)
        << "entry " << entry << " at " << x << "," << y;
    EXPECT_EQ(scene.legendEntryAt(x, y), entry);
    EXPECT_TRUE(scene.legendCovers(x, y));
  }
  EXPECT_FALSE(scene.legendEntryAt(5, 5).has_value()) << "the view's corner is no entry";
  EXPECT_FALSE(scene.legendCovers(5, 5));
  scene.setLegendHidden({false, false, true, false});
  const RgbImage dimmed = renderOffscreen(scene, 640, 480);
  const auto box = *scene.legendEntryBox(2);
  const std::array<int, 3> hidden = pixel(dimmed, box[0] + box[2] / 2, box[1] + box[3] / 2);
  const Rgb& colour = legend.categories[2].second;
  EXPECT_LT(distance(hidden, Rgb{static_cast<std::uint8_t>(colour[0] / 5),
                                 static_cast<std::uint8_t>(colour[1] / 5),
                                 static_cast<std::uint8_t>(colour[2] / 5)}),
            12);
  // A continuous colouring has no entries to click.
  scene.setColors(colorPoints(cloud, "elevation"));
  renderOffscreen(scene, 640, 480);
  EXPECT_FALSE(scene.legendEntryBox(0).has_value());
}

TEST(Legend, ADragMovesItAndItStaysInView) {
  const core::PointCloud cloud = labelledGround();
  CloudScene scene;
  scene.setCloud(cloud);
  scene.setColors(colorPoints(cloud, "label"));
  renderOffscreen(scene, 640, 480);
  const auto before = *scene.legendEntryBox(0);
  scene.moveLegend(-200, 60);
  renderOffscreen(scene, 640, 480);
  const auto after = *scene.legendEntryBox(0);
  EXPECT_NEAR(after[0] - before[0], -200, 2);
  EXPECT_NEAR(after[1] - before[1], 60, 2);
  scene.moveLegend(-10000, -10000);
  EXPECT_GE(scene.legendPosition()[0], 0.0);
  EXPECT_GE(scene.legendPosition()[1], 0.0);
  scene.moveLegend(10000, 10000);
  EXPECT_LT(scene.legendPosition()[0], 1.0);
  EXPECT_LT(scene.legendPosition()[1], 1.0);
}

// Pixels of the right fifth of `image` that differ from the background in the corner.
std::size_t legendInk(const RgbImage& image) {
  const std::array<int, 3> background = pixel(image, 0, 0);
  std::size_t ink = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = image.width * 4 / 5; x < image.width; ++x) {
      const std::array<int, 3> here = pixel(image, x, y);
      ink += std::abs(here[0] - background[0]) + std::abs(here[1] - background[1]) +
                         std::abs(here[2] - background[2]) >
                     60
                 ? 1
                 : 0;
    }
  }
  return ink;
}

TEST(Legend, ClippingSwatchesAndTextScaledForLargeImages) {
  core::PointCloud cloud = labelledGround();
  CloudScene scene;
  scene.setCloud(cloud);
  scene.setCamera(CameraPreset::Top);
  scene.setLegendVisible(true);
  // Hide the points under the legend's side so only the legend inks the right fifth.
  scene.setPointSize(1.0F);
  scene.setColors(colorPoints(cloud, "elevation", ColorScale{std::make_pair(-5.0, 5.0)}));
  scene.setPointMask(std::make_shared<std::vector<std::uint8_t>>(cloud.size(), 0));
  const std::size_t unclipped = legendInk(renderOffscreen(scene, 800, 600));
  scene.setColors(colorPoints(cloud, "elevation", ColorScale{std::make_pair(0.2, 0.8)}));
  ASSERT_GT(scene.legend().belowFraction, 0.3);
  ASSERT_GT(scene.legend().aboveFraction, 0.3);
  const std::size_t clipped = legendInk(renderOffscreen(scene, 800, 600));
  EXPECT_GT(clipped, unclipped + 200) << "the below and above swatches and their notes are drawn";
  // An image twice as wide and high: with the legend scaled too it inks about four times the
  // pixels, as the view does; unscaled, its text and bar keep their on-screen pixel sizes.
  const std::size_t unscaled = legendInk(renderOffscreen(scene, 1600, 1200));
  scene.setLegendScale(2.0);
  const std::size_t scaled = legendInk(renderOffscreen(scene, 1600, 1200));
  EXPECT_GT(scaled, clipped * 3) << "the legend scales with the image";
  EXPECT_GT(scaled, unscaled * 3 / 2);
}

TEST(Legend, ATransparentImageLeavesOutTheBackgroundOnly) {
  const core::PointCloud cloud = labelledGround();
  CloudScene scene;
  scene.setCloud(cloud);
  scene.setColors(colorPoints(cloud, "label"));
  scene.setPointSize(3.0F);
  const RgbImage opaque = renderOffscreen(scene, 320, 240);
  const RgbImage clear = renderOffscreen(scene, 320, 240, true);
  ASSERT_EQ(clear.alpha.size(), static_cast<std::size_t>(320 * 240));
  EXPECT_TRUE(opaque.alpha.empty());
  EXPECT_EQ(clear.alpha[0], 0) << "the corner is background";
  std::size_t points = 0;
  std::size_t same = 0;
  for (std::size_t i = 0; i < clear.alpha.size(); ++i) {
    if (clear.alpha[i] == 255) {
      ++points;
      same += std::abs(clear.rgb[3 * i] - opaque.rgb[3 * i]) <= 1 &&
                      std::abs(clear.rgb[3 * i + 1] - opaque.rgb[3 * i + 1]) <= 1 &&
                      std::abs(clear.rgb[3 * i + 2] - opaque.rgb[3 * i + 2]) <= 1
                  ? 1
                  : 0;
    }
  }
  EXPECT_GT(points, 2000U);
  EXPECT_GE(same, points * 99 / 100) << "opaque pixels keep their colours";
  // The background comes back as the renderer's own.
  const RgbImage again = renderOffscreen(scene, 320, 240);
  EXPECT_EQ(pixel(again, 0, 0), pixel(opaque, 0, 0));
  // A PNG with alpha round-trips.
  const std::string path = test::makeTempDir() + "/clear.png";
  writePng(clear, path);
  const RgbImage read = readPng(path);
  EXPECT_EQ(read.alpha, clear.alpha);
  EXPECT_EQ(read.rgb, clear.rgb);
}

}  // namespace
}  // namespace lidarscope::ui
