#pragma once
// The one image comparison of the render and plot tests: an image against its baseline PNG with
// the tolerance stated once (kChannelTolerance, kDifferingShare). A missing baseline or a mismatch
// writes NAME.actual.png (and NAME.diff.png: differing pixels red over a darkened image) into the
// test's working folder and fails; LIDARSCOPE_UPDATE_BASELINES=1 rewrites the baselines instead.
// PNG reading and writing are the caller's (VTK in the render tests, Qt in the plot tests), so
// this helper depends on neither.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lidarscope::test {

/// 8-bit RGB, 3 bytes per pixel, rows in the caller's order (compared as they are).
struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

/// A pixel differs when a channel is off by more than this (software GL and font rounding).
constexpr int kChannelTolerance = 2;
/// At most this share of the pixels may differ (a few antialiased edges); a changed colour,
/// point size, line or label changes far more.
constexpr double kDifferingShare = 0.0005;

struct ImageDifference {
  std::size_t differing = 0;  ///< pixels off by more than kChannelTolerance
  std::size_t pixels = 0;
  Rgb8Image diff;  ///< differing pixels red, the rest darkened
  bool matches() const noexcept;
};

/// Compares two images of the same size (throws std::invalid_argument otherwise).
ImageDifference compareImages(const Rgb8Image& actual, const Rgb8Image& expected);

struct PngIo {
  std::function<std::optional<Rgb8Image>(const std::string& path)> read;  ///< nullopt: missing
  std::function<void(const Rgb8Image& image, const std::string& path)> write;
};

/// The gtest assertion: `image` against baselineDir/name.png (see above).
void expectMatchesBaseline(const Rgb8Image& image, const std::string& baselineDir,
                           const std::string& name, const PngIo& png);

}  // namespace lidarscope::test
