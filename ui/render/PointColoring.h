#pragma once
// Per-point colours for a cloud, coloured by elevation, class, component or any field, with the
// legend that explains them. Plain C++ (no Qt, no VTK): the view, the offscreen renderer and the
// tests share it.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/cloud/PointCloud.h"

namespace lidarscope::ui {

using Rgb = std::array<std::uint8_t, 3>;

/// The continuous colour maps: viridis (perceptually uniform, the default), greys, turbo (a
/// rainbow without its false bands, for fine height steps) and cool-warm (diverging, for signed
/// values around a middle).
enum class Palette { Viridis, Greys, Turbo, CoolWarm };
constexpr Palette kPalettes[] = {Palette::Viridis, Palette::Greys, Palette::Turbo,
                                 Palette::CoolWarm};
/// "viridis", "greys", "turbo", "cool-warm".
const char* paletteName(Palette palette);
/// The palette of that name; nullopt for another.
std::optional<Palette> paletteNamed(const std::string& name);

/// How a continuous field is mapped: the range onto the palette's ends (nullopt: the 2nd..98th
/// percentile), values beyond it clamped to the ends.
struct ColorScale {
  std::optional<std::pair<double, double>> range;
  Palette palette = Palette::Viridis;
};

struct ColorLegend {
  std::string title;
  bool categorical = false;
  double min = 0.0;  ///< continuous: the range mapped to the colour map ends
  double max = 1.0;
  Palette palette = Palette::Viridis;
  /// Continuous: the fractions of the finite values below min and above max (drawn at the ends'
  /// colours), which the legend shows as clipped.
  double belowFraction = 0.0;
  double aboveFraction = 0.0;
  std::vector<std::pair<std::string, Rgb>> categories;  ///< categorical: name and colour
  /// Categorical: the field value each category stands for (a class label, a label code), in
  /// the order of `categories`; empty when the categories are not values (components).
  std::vector<std::int64_t> values;
};

struct PointColors {
  std::vector<std::uint8_t> rgb;  ///< 3 bytes per point
  ColorLegend legend;
  /// Continuous: the values the range was taken from (every point's up to 200,000, else a
  /// strided sample), for a histogram of them; empty for categories.
  std::vector<double> sample;
};

/// "elevation" (world z), "class" (scatter / linear / surface / unknown palette), "component"
/// (hashed colours, 0 grey) or any field name; integer fields with at most 32 distinct values
/// (label codes, rings) get one colour per value from a categorical palette. Continuous fields map
/// their 2nd..98th percentile (or the scale's range) onto the scale's palette; NaN is grey. Throws
/// ParameterError for an unknown field. `categoryName` (optional) names integer categories in the
/// legend ("wire (1100)"): an empty string leaves the bare value. `categoryColor` (optional) gives
/// a category its own colour (the dataset's colour table); nullopt leaves it the categorical
/// palette's.
using CategoryNamer = std::function<std::string(std::int64_t value)>;
using CategoryColorer = std::function<std::optional<Rgb>(std::int64_t value)>;
PointColors colorPoints(const core::PointCloud& cloud, const std::string& by,
                        const ColorScale& scale = {}, const CategoryNamer& categoryName = {},
                        const CategoryColorer& categoryColor = {});

/// What colorPoints accepts for this cloud: elevation first, then its fields.
std::vector<std::string> colorChoices(const core::PointCloud& cloud);

/// The fixed class palette: index 0 scatter, 1 linear, 2 surface; 255 unknown.
Rgb classColor(std::uint8_t label);
/// The legend of the class palette (scatter, linear, surface, unknown).
ColorLegend classLegend();
/// The 2nd and 98th percentiles of the finite values (a strided sample above 200,000), the range
/// continuous colourings map; {0, 1} when none is finite.
std::pair<double, double> robustRange(const std::vector<double>& values);
/// The palette's colour at t in [0, 1] (clamped).
Rgb colorMap(double t, Palette palette = Palette::Viridis);
/// The categorical palette's colour for the category of rank `index` (30 clearly different
/// colours, then a walk around the continuous map).
Rgb categoryColor(std::size_t index);
constexpr Rgb kMissingColor = {128, 128, 128};

}  // namespace lidarscope::ui
