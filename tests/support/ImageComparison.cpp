#include "tests/support/ImageComparison.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace lidarscope::test {

bool ImageDifference::matches() const noexcept {
  return static_cast<double>(differing) <= kDifferingShare * static_cast<double>(pixels);
}

ImageDifference compareImages(const Rgb8Image& actual, const Rgb8Image& expected) {
  if (actual.width != expected.width || actual.height != expected.height ||
      actual.rgb.size() != expected.rgb.size()) {
    throw std::invalid_argument("images of different sizes: " + std::to_string(actual.width) + "x" +
                                std::to_string(actual.height) + " against " +
                                std::to_string(expected.width) + "x" +
                                std::to_string(expected.height));
  }
  ImageDifference result;
  result.pixels = actual.rgb.size() / 3;
  result.diff = actual;
  for (std::size_t i = 0; i < actual.rgb.size(); i += 3) {
    bool off = false;
    for (std::size_t c = 0; c < 3; ++c) {
      off |= std::abs(int{actual.rgb[i + c]} - int{expected.rgb[i + c]}) > kChannelTolerance;
    }
    result.differing += off ? 1 : 0;
    for (std::size_t c = 0; c < 3; ++c) {
      result.diff.rgb[i + c] =
          off ? (c == 0 ? 255 : 0) : static_cast<std::uint8_t>(actual.rgb[i + c] / 4);
    }
  }
  return result;
}

void expectMatchesBaseline(const Rgb8Image& image, const std::string& baselineDir,
                           const std::string& name, const PngIo& png) {
  const std::filesystem::path baseline = std::filesystem::path(baselineDir) / (name + ".png");
  const std::filesystem::path actual = std::filesystem::current_path() / (name + ".actual.png");
  if (std::getenv("LIDARSCOPE_UPDATE_BASELINES") != nullptr) {
    png.write(image, baseline.string());
    GTEST_SKIP() << "baseline written: " << baseline;
  }
  const std::optional<Rgb8Image> expected = png.read(baseline.string());
  if (!expected) {
    png.write(image, actual.string());
    FAIL() << "no baseline " << baseline << "; the image is at " << actual;
  }
  if (expected->width != image.width || expected->height != image.height) {
    png.write(image, actual.string());
    FAIL() << name << ": " << image.width << "x" << image.height << ", the baseline "
           << expected->width << "x" << expected->height << "; the image is at " << actual;
  }
  const ImageDifference difference = compareImages(image, *expected);
  if (!difference.matches()) {
    png.write(image, actual.string());
    const std::filesystem::path diff = std::filesystem::current_path() / (name + ".diff.png");
    png.write(difference.diff, diff.string());
    FAIL() << name << ": " << difference.differing << " of " << difference.pixels
           << " pixels differ from " << baseline << " (more than " << kChannelTolerance
           << " in a channel); see " << actual << " and " << diff;
  }
}

}  // namespace lidarscope::test
