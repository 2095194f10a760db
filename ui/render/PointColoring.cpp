#include "ui/render/PointColoring.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/cloud/FieldChunks.h"
#include "core/common/Error.h"

namespace lidarscope::ui {

namespace {
// Each palette sampled at 9 stops, linear in between (close to the originals to the eye).
using Stops = std::array<Rgb, 9>;
constexpr Stops kViridis = {{{68, 1, 84},
                             {71, 44, 122},
                             {59, 81, 139},
                             {44, 113, 142},
                             {33, 144, 141},
                             {39, 173, 129},
                             {92, 200, 99},
                             {170, 220, 50},
                             {253, 231, 37}}};
// From dark grey, not black, which the view's dark background would swallow.
constexpr Stops kGreys = {{{50, 50, 50},
                           {75, 75, 75},
                           {100, 100, 100},
                           {125, 125, 125},
                           {150, 150, 150},
                           {175, 175, 175},
                           {200, 200, 200},
                           {225, 225, 225},
                           {250, 250, 250}}};
// Google's Turbo, from its published polynomial fit.
constexpr Stops kTurbo = {{{48, 18, 59},
                           {68, 106, 238},
                           {38, 189, 225},
                           {64, 243, 146},
                           {150, 250, 80},
                           {238, 208, 45},
                           {255, 128, 29},
                           {201, 45, 12},
                           {144, 13, 0}}};
// Moreland's diverging cool-warm map.
constexpr Stops kCoolWarm = {{{59, 76, 192},
                              {98, 130, 234},
                              {141, 176, 254},
                              {184, 208, 249},
                              {221, 221, 221},
                              {245, 196, 173},
                              {244, 154, 123},
                              {222, 96, 77},
                              {180, 4, 38}}};

const Stops& stopsOf(Palette palette) {
  switch (palette) {
    case Palette::Greys:
      return kGreys;
    case Palette::Turbo:
      return kTurbo;
    case Palette::CoolWarm:
      return kCoolWarm;
    case Palette::Viridis:
      break;
  }
  return kViridis;
}

constexpr std::size_t kMaxCategories = 32;
/// Values sampled for a continuous colouring's range.
constexpr std::size_t kRangeSample = 200000;

const std::array<std::pair<const char*, Rgb>, 3> kClasses = {
    {{"scatter", {46, 160, 67}}, {"linear", {230, 85, 13}}, {"surface", {70, 130, 180}}}};

// Categories: Kelly's colours of maximum contrast (without black and white, which vanish on the
// view's dark background or read as "nothing", and two yellows too close to a third), then
// Tableau's and a few saturated ones: every pair differs by at least 49 in the sum of its
// channels, so 30 categories (Oakland's labels) get 30 distinct colours.
const std::array<Rgb, 30> kCategories = {{
    {243, 195, 0},   {135, 86, 146},  {243, 132, 0},   {161, 202, 241}, {190, 0, 50},
    {194, 178, 128}, {132, 132, 130}, {0, 136, 86},    {230, 143, 172}, {0, 103, 165},
    {249, 147, 121}, {96, 78, 151},   {179, 68, 108},  {136, 45, 23},   {141, 182, 0},
    {101, 69, 34},   {226, 88, 34},   {43, 61, 38},    {31, 119, 180},  {255, 255, 0},
    {44, 160, 44},   {214, 39, 40},   {148, 103, 189}, {140, 86, 75},   {227, 119, 194},
    {188, 189, 34},  {23, 190, 207},  {0, 255, 127},   {255, 0, 255},   {0, 200, 255},
}};

}  // namespace

const char* paletteName(Palette palette) {
  switch (palette) {
    case Palette::Greys:
      return "greys";
    case Palette::Turbo:
      return "turbo";
    case Palette::CoolWarm:
      return "cool-warm";
    case Palette::Viridis:
      break;
  }
  return "viridis";
}

std::optional<Palette> paletteNamed(const std::string& name) {
  for (const Palette palette : kPalettes) {
    if (name == paletteName(palette)) {
      return palette;
    }
  }
  return std::nullopt;
}

Rgb categoryColor(std::size_t index) {
  if (index < kCategories.size()) {
    return kCategories[index];
  }
  // Beyond the palette: a golden-ratio walk around the continuous map.
  return colorMap(std::fmod(static_cast<double>(index) * 0.618033988749895, 1.0));
}

std::pair<double, double> robustRange(const std::vector<double>& values) {
  std::vector<double> finite;
  finite.reserve(values.size() / 16 + 1);
  // A strided sample is enough for percentiles and keeps this fast on 10M points.
  const std::size_t stride = std::max<std::size_t>(1, values.size() / kRangeSample);
  for (std::size_t i = 0; i < values.size(); i += stride) {
    if (std::isfinite(values[i])) {
      finite.push_back(values[i]);
    }
  }
  if (finite.empty()) {
    return {0.0, 1.0};
  }
  const auto at = [&finite](double q) {
    const auto index = static_cast<std::size_t>(q * static_cast<double>(finite.size() - 1));
    std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(index),
                     finite.end());
    return finite[index];
  };
  double low = at(0.02);
  double high = at(0.98);
  if (!(high > low)) {
    high = low + 1.0;
  }
  return {low, high};
}

Rgb colorMap(double t, Palette palette) {
  const Stops& stops = stopsOf(palette);
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(stops.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(i);
  Rgb out{};
  for (int c = 0; c < 3; ++c) {
    out[static_cast<std::size_t>(c)] =
        static_cast<std::uint8_t>(std::lround((1.0 - f) * stops[i][static_cast<std::size_t>(c)] +
                                              f * stops[i + 1][static_cast<std::size_t>(c)]));
  }
  return out;
}

Rgb classColor(std::uint8_t label) {
  return label < kClasses.size() ? kClasses[label].second : kMissingColor;
}

ColorLegend classLegend() {
  ColorLegend legend;
  legend.title = "class";
  legend.categorical = true;
  for (const auto& [name, color] : kClasses) {
    legend.categories.emplace_back(name, color);
  }
  legend.categories.emplace_back("unknown", kMissingColor);
  legend.values = {0, 1, 2, 255};
  return legend;
}

std::vector<std::string> colorChoices(const core::PointCloud& cloud) {
  std::vector<std::string> choices = {"elevation"};
  for (const core::PointField& field : cloud.fields()) {
    choices.push_back(field.name());
  }
  return choices;
}

namespace {
/// The continuous colouring's source: a field, or elevation (world z) when null.
const core::PointField* continuousField(const core::PointCloud& cloud, const std::string& by) {
  if (by == "elevation") {
    return nullptr;
  }
  const core::PointField* field = cloud.findField(by);
  if (field == nullptr) {
    throw core::ParameterError("no field '" + by + "' to colour by");
  }
  return field;
}

/// Calls visit(p, value) for every point's value of `field` (elevation when null).
template <typename Visit>
void forEachColorValue(const core::PointCloud& cloud, const core::PointField* field,
                       Visit&& visit) {
  if (field != nullptr) {
    core::forEachValue(*field, visit);
    return;
  }
  const double originZ = cloud.origin().z();
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    visit(p, originZ + cloud.z()[p]);
  }
}

std::vector<double> sampleOf(const core::PointCloud& cloud, const core::PointField* field) {
  const std::size_t stride = std::max<std::size_t>(1, cloud.size() / kRangeSample);
  std::vector<double> sample;
  sample.reserve(cloud.size() / stride + 1);
  if (field == nullptr || !field->isComputed()) {
    const double originZ = cloud.origin().z();
    for (std::size_t p = 0; p < cloud.size(); p += stride) {
      sample.push_back(field != nullptr ? field->valueAsDouble(p) : originZ + cloud.z()[p]);
    }
  } else {  // computed fields are read in order
    std::size_t next = 0;
    core::forEachValue(*field, [&](std::size_t p, double value) {
      if (p == next) {
        sample.push_back(value);
        next += stride;
      }
    });
  }
  return sample;
}
}  // namespace

PointColors colorPoints(const core::PointCloud& cloud, const std::string& by,
                        const ColorScale& scale, const CategoryNamer& categoryName,
                        const CategoryColorer& categoryColorOf) {
  PointColors out;
  out.rgb.resize(cloud.size() * 3);
  const auto paint = [&out](std::size_t p, const Rgb& color) {
    std::copy(color.begin(), color.end(), out.rgb.begin() + static_cast<std::ptrdiff_t>(3 * p));
  };
  // The classifier's classes and components (named apart when the file has fields of those
  // names: the file's own are coloured as any other field).
  if (by == cloud.resultName("class")) {
    const core::PointField* field = cloud.findField(by);
    if (field == nullptr) {
      throw core::ParameterError("no 'class' field yet: run the classifier first");
    }
    out.legend = classLegend();
    core::forEachValue(*field, [&](std::size_t p, double value) {
      paint(p, classColor(static_cast<std::uint8_t>(value)));
    });
    return out;
  }
  if (by == cloud.resultName("component")) {
    const core::PointField* field = cloud.findField(by);
    if (field == nullptr) {
      throw core::ParameterError("no 'component' field yet: run the grouping first");
    }
    out.legend.title = "component";
    out.legend.categorical = true;
    out.legend.categories.emplace_back("none", kMissingColor);
    core::forEachValue(*field, [&](std::size_t p, double value) {
      const auto id = static_cast<std::uint64_t>(value);
      // A golden-ratio walk around the map: neighbouring ids get distant colours.
      paint(p, id == 0 ? kMissingColor
                       : colorMap(std::fmod(static_cast<double>(id) * 0.618033988749895, 1.0)));
    });
    return out;
  }
  // Integer fields with few distinct values (label codes, rings, LAS classifications) are
  // categories: one colour per value, listed in the legend.
  if (const core::PointField* field = cloud.findField(by);
      field != nullptr && !core::isFloatingPoint(field->type())) {
    std::vector<std::int64_t> distinct;
    core::forEachValue(*field, [&](std::size_t, double value) {
      const auto code = static_cast<std::int64_t>(value);
      if (distinct.size() <= kMaxCategories &&
          std::find(distinct.begin(), distinct.end(), code) == distinct.end()) {
        distinct.push_back(code);
      }
    });
    if (distinct.size() <= kMaxCategories) {
      std::sort(distinct.begin(), distinct.end());
      out.legend.title = by;
      out.legend.categorical = true;
      // The data's own colour of a code when it has one, else the palette's by rank; looked up
      // once per code, not per point.
      std::vector<Rgb> colors;
      for (std::size_t i = 0; i < distinct.size(); ++i) {
        const std::optional<Rgb> own =
            categoryColorOf ? categoryColorOf(distinct[i]) : std::nullopt;
        colors.push_back(own ? *own : categoryColor(i));
      }
      const auto colorOf = [&distinct, &colors](std::int64_t value) {
        return colors[static_cast<std::size_t>(
            std::lower_bound(distinct.begin(), distinct.end(), value) - distinct.begin())];
      };
      out.legend.values = distinct;
      for (std::int64_t value : distinct) {
        const std::string name = categoryName ? categoryName(value) : std::string();
        out.legend.categories.emplace_back(
            name.empty() ? std::to_string(value) : name + " (" + std::to_string(value) + ")",
            colorOf(value));
      }
      core::forEachValue(*field, [&](std::size_t p, double value) {
        paint(p, colorOf(static_cast<std::int64_t>(value)));
      });
      return out;
    }
  }
  // Continuous: the range from a strided sample (as robustRange takes it), then the colours.
  const core::PointField* field = continuousField(cloud, by);
  out.legend.title = field == nullptr ? "elevation (m)" : by;
  out.sample = sampleOf(cloud, field);
  const std::vector<double>& sample = out.sample;
  const auto [low, high] = scale.range ? *scale.range : robustRange(sample);
  out.legend.min = low;
  out.legend.max = high;
  out.legend.palette = scale.palette;
  std::size_t finite = 0;
  std::size_t below = 0;
  std::size_t above = 0;
  for (const double value : sample) {
    if (std::isfinite(value)) {
      ++finite;
      below += value < low ? 1 : 0;
      above += value > high ? 1 : 0;
    }
  }
  if (finite > 0) {
    out.legend.belowFraction = static_cast<double>(below) / static_cast<double>(finite);
    out.legend.aboveFraction = static_cast<double>(above) / static_cast<double>(finite);
  }
  const double toUnit = high > low ? 1.0 / (high - low) : 0.0;
  forEachColorValue(cloud, field, [&](std::size_t p, double value) {
    paint(p,
          std::isfinite(value) ? colorMap((value - low) * toUnit, scale.palette) : kMissingColor);
  });
  return out;
}

}  // namespace lidarscope::ui
