// Colours and legends, without rendering.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>

#include "core/common/Error.h"
#include "tests/support/SyntheticClouds.h"
#include "tests/support/TestData.h"
#include "ui/render/LabelColors.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {
namespace {

TEST(PointColoring, ColourMapEndsAndMonotoneBrightness) {
  EXPECT_EQ(colorMap(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(colorMap(1.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(colorMap(-3.0), colorMap(0.0)) << "clamped";
  int previous = -1;
  for (int i = 0; i <= 20; ++i) {
    const Rgb c = colorMap(i / 20.0);
    const int brightness = c[0] + 2 * c[1] + c[2];
    EXPECT_GE(brightness, previous) << i;
    previous = brightness;
  }
}

TEST(PointColoring, CategoriesGetClearlyDifferentColoursOrTheDatasetsOwn) {
  // Thirty label codes (as Oakland has): every pair of categories far apart in colour.
  core::PointCloud cloud = test::uniformBall(300, 1.0, 305);
  auto* label = cloud.fieldOrAdd("label", core::ScalarType::Int32).data<std::int32_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    label[p] = 1000 + static_cast<std::int32_t>(p % 30) * 100;
  }
  const PointColors colors = colorPoints(cloud, "label");
  ASSERT_TRUE(colors.legend.categorical);
  ASSERT_EQ(colors.legend.categories.size(), 30U);
  int closest = 3 * 255;
  for (std::size_t a = 0; a < 30; ++a) {
    for (std::size_t b = a + 1; b < 30; ++b) {
      const Rgb& ca = colors.legend.categories[a].second;
      const Rgb& cb = colors.legend.categories[b].second;
      closest = std::min(
          closest, std::abs(ca[0] - cb[0]) + std::abs(ca[1] - cb[1]) + std::abs(ca[2] - cb[2]));
    }
  }
  EXPECT_GE(closest, 40) << "two categories look alike";
  // The dataset's own colour wins where it has one; the others keep the palette's.
  const CategoryColorer own = [](std::int64_t code) -> std::optional<Rgb> {
    return code == 1100 ? std::optional<Rgb>(Rgb{255, 255, 0}) : std::nullopt;
  };
  const PointColors tabled = colorPoints(cloud, "label", {}, {}, own);
  EXPECT_EQ(tabled.legend.categories[1].second, (Rgb{255, 255, 0}));
  EXPECT_EQ(tabled.legend.categories[0].second, colors.legend.categories[0].second);
  for (std::size_t p = 1; p < cloud.size(); p += 30) {
    EXPECT_EQ(tabled.rgb[3 * p], 255);
    EXPECT_EQ(tabled.rgb[3 * p + 1], 255);
    EXPECT_EQ(tabled.rgb[3 * p + 2], 0);
  }
}

TEST(LabelColors, ReadsTheDatasetsTableAndNamesABadLine) {
  const std::string table = test::sharedFile("oakland/label_colors.tsv");
  LIDARSCOPE_REQUIRE_SHARED(table);
  const LabelColors oakland = readLabelColors(table);
  EXPECT_GE(oakland.size(), 30U);
  EXPECT_EQ(oakland.at(1004), (Rgb{255, 255, 0})) << "scatter_misc";
  const auto beside =
      labelColorsBeside(test::sharedFile("oakland/oakland_part3_am.xyz_label_conf"));
  ASSERT_TRUE(beside.has_value());
  EXPECT_EQ(beside->size(), oakland.size());
  const std::string dir = test::makeTempDir();
  std::ofstream(dir + "/bad_colors.tsv")
      << "# code name r g b\n7 kerb 10 20 30\n9 hedge 10 300 2\n";
  try {
    readLabelColors(dir + "/bad_colors.tsv");
    ADD_FAILURE() << "a colour above 255 was read";
  } catch (const core::IoError& error) {
    EXPECT_NE(std::string(error.what()).find("line 3"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(labelColorsBeside(dir + "/cloud.xyz").has_value()) << "a bad table is passed over";
}

TEST(PointColoring, ClassesUseTheFixedPaletteAndUnknownIsGrey) {
  core::PointCloud cloud = test::uniformBall(4, 1.0, 301);
  auto* label = cloud.fieldOrAdd("class", core::ScalarType::UInt8).data<std::uint8_t>();
  label[0] = 0;
  label[1] = 1;
  label[2] = 2;
  label[3] = 255;
  const PointColors colors = colorPoints(cloud, "class");
  for (std::size_t p = 0; p < 4; ++p) {
    const Rgb expected = classColor(label[p]);
    EXPECT_EQ((Rgb{colors.rgb[3 * p], colors.rgb[3 * p + 1], colors.rgb[3 * p + 2]}), expected)
        << p;
  }
  EXPECT_EQ(classColor(255), kMissingColor);
  EXPECT_TRUE(colors.legend.categorical);
  ASSERT_EQ(colors.legend.categories.size(), 4U);
  EXPECT_EQ(colors.legend.categories[1].first, "linear");
}

TEST(PointColoring, FewValuedIntegerFieldsAreCategories) {
  core::PointCloud cloud = test::uniformBall(300, 1.0, 303);
  auto* label = cloud.fieldOrAdd("label", core::ScalarType::Int32).data<std::int32_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    label[p] = p % 3 == 0 ? 1400 : (p % 3 == 1 ? 1200 : 1004);
  }
  const PointColors colors = colorPoints(cloud, "label");
  ASSERT_TRUE(colors.legend.categorical);
  ASSERT_EQ(colors.legend.categories.size(), 3U);
  EXPECT_EQ(colors.legend.categories[0].first, "1004");
  const auto rgbOf = [&colors](std::size_t p) {
    return Rgb{colors.rgb[3 * p], colors.rgb[3 * p + 1], colors.rgb[3 * p + 2]};
  };
  EXPECT_EQ(rgbOf(0), rgbOf(3)) << "same code, same colour";
  EXPECT_NE(rgbOf(0), rgbOf(1));
  EXPECT_NE(rgbOf(1), rgbOf(2));
  EXPECT_EQ(rgbOf(2), colors.legend.categories[0].second);
  // Named categories keep their colours and show "name (code)"; unnamed ones the bare code.
  const PointColors named = colorPoints(cloud, "label", {}, [](std::int64_t code) {
    return code == 1400 ? std::string("facade") : std::string();
  });
  EXPECT_EQ(named.legend.categories[2].first, "facade (1400)");
  EXPECT_EQ(named.legend.categories[0].first, "1004");
  EXPECT_EQ(named.rgb, colors.rgb);
  // Many distinct integers are a continuous field again.
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    label[p] = static_cast<std::int32_t>(p);
  }
  EXPECT_FALSE(colorPoints(cloud, "label").legend.categorical);
}

TEST(PointColoring, ContinuousFieldsUseARobustRangeAndGreyForNaN) {
  core::PointCloud cloud = test::uniformBall(1000, 1.0, 302);
  auto* value = cloud.fieldOrAdd("intensity", core::ScalarType::Float32).data<float>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    value[p] = static_cast<float>(p);
  }
  value[999] = 1e9F;  // one outlier must not squash the map
  value[0] = std::nanf("");
  const PointColors colors = colorPoints(cloud, "intensity");
  EXPECT_NEAR(colors.legend.min, 20.0, 2.0);
  EXPECT_NEAR(colors.legend.max, 979.0, 2.0);
  EXPECT_EQ((Rgb{colors.rgb[0], colors.rgb[1], colors.rgb[2]}), kMissingColor);
  EXPECT_EQ((Rgb{colors.rgb[3 * 500], colors.rgb[3 * 500 + 1], colors.rgb[3 * 500 + 2]}),
            colorMap((500.0 - colors.legend.min) / (colors.legend.max - colors.legend.min)));
  const PointColors fixed = colorPoints(cloud, "intensity", ColorScale{std::make_pair(0.0, 10.0)});
  EXPECT_EQ(fixed.legend.max, 10.0);
  EXPECT_THROW(colorPoints(cloud, "nope"), core::ParameterError);
  EXPECT_THROW(colorPoints(cloud, "class"), core::ParameterError);
  EXPECT_EQ(colorChoices(cloud).front(), "elevation");
}

TEST(PointColoring, ARangeSaysWhatItClipsAndThePaletteIsTheScales) {
  core::PointCloud cloud = test::uniformBall(1000, 1.0, 303);
  auto* value = cloud.fieldOrAdd("height", core::ScalarType::Float32).data<float>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    value[p] = static_cast<float>(p);  // 0 .. 999: the clipped counts are known
  }
  const PointColors clipped =
      colorPoints(cloud, "height", ColorScale{std::make_pair(100.0, 849.5), Palette::Greys});
  EXPECT_DOUBLE_EQ(clipped.legend.belowFraction, 0.100);  // 0 .. 99
  EXPECT_DOUBLE_EQ(clipped.legend.aboveFraction, 0.150);  // 850 .. 999
  EXPECT_EQ(clipped.legend.palette, Palette::Greys);
  for (std::size_t p = 0; p < cloud.size(); p += 37) {
    const std::uint8_t* rgb = &clipped.rgb[3 * p];
    EXPECT_TRUE(rgb[0] == rgb[1] && rgb[1] == rgb[2]) << "greys are grey, point " << p;
  }
  // Below the range: the palette's first colour; above: its last.
  EXPECT_EQ((Rgb{clipped.rgb[0], clipped.rgb[1], clipped.rgb[2]}), colorMap(0.0, Palette::Greys));
  EXPECT_EQ((Rgb{clipped.rgb[3 * 999], clipped.rgb[3 * 999 + 1], clipped.rgb[3 * 999 + 2]}),
            colorMap(1.0, Palette::Greys));
  const PointColors whole = colorPoints(cloud, "height", ColorScale{std::make_pair(0.0, 999.0)});
  EXPECT_EQ(whole.legend.belowFraction + whole.legend.aboveFraction, 0.0);
  // The sample a histogram draws: every value of a small cloud; none for categories.
  EXPECT_EQ(clipped.sample.size(), cloud.size());
  EXPECT_EQ(colorPoints(cloud, "elevation").sample.size(), cloud.size());
  EXPECT_THROW(colorPoints(cloud, "nope"), core::ParameterError);
  for (const Palette palette : kPalettes) {
    EXPECT_EQ(paletteNamed(paletteName(palette)), palette);
    EXPECT_NE(colorMap(0.0, palette), colorMap(1.0, palette)) << paletteName(palette);
  }
  EXPECT_FALSE(paletteNamed("jet").has_value());
  // Categories carry the values they stand for (what a click on the legend hides).
  auto* code = cloud.fieldOrAdd("label", core::ScalarType::Int32).data<std::int32_t>();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    code[p] = p % 3 == 0 ? 1100 : 1400;
  }
  EXPECT_EQ(colorPoints(cloud, "label").legend.values, (std::vector<std::int64_t>{1100, 1400}));
  EXPECT_TRUE(colorPoints(cloud, "label").sample.empty());
  EXPECT_EQ(classLegend().values, (std::vector<std::int64_t>{0, 1, 2, 255}));
}

}  // namespace
}  // namespace lidarscope::ui
