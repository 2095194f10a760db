#include "ui/render/PointColoring.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/cloud/FieldChunks.h"
#include "core/common/Error.h"

namespace lidarscope::ui {

namespace {
// Viridis sampled at 9 stops; linear in between (close to the original to the eye).
constexpr std::array<Rgb, 9> kStops = {{{68, 1, 84},
                                        {71, 44, 122},
                                        {59, 81, 139},
                                        {44, 113, 142},
                                        {33, 144, 141},
                                        {39, 173, 129},
                                        {92, 200, 99},
                                        {170, 220, 50},
                                        {253, 231, 37}}};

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

Rgb colorMap(double t) {
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(kStops.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(i);
  Rgb out{};
  for (int c = 0; c < 3; ++c) {
    out[static_cast<std::size_t>(c)] =
        static_cast<std::uint8_t>(std::lround((1.0 - f) * kStops[i][static_cast<std::size_t>(c)] +
                                              f * kStops[i + 1][static_cast<std::size_t>(c)]));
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
  return legend;
}

std::vector<std::string> colorChoices(const core::PointCloud& cloud) {
  std::vector<std::string> choices = {"elevation"};
  for (const core::PointField& field : cloud.fields()) {
    choices.push_back(field.name());
  }
  return choices;
}

PointColors colorPoints(const core::PointCloud& cloud, const std::string& by,
                        std::optional<std::pair<double, double>> range,
                        const CategoryNamer& categoryName, const CategoryColorer& categoryColorOf) {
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
  const core::PointField* field = nullptr;
  if (by == "elevation") {
    out.legend.title = "elevation (m)";
  } else {
    field = cloud.findField(by);
    if (field == nullptr) {
      throw core::ParameterError("no field '" + by + "' to colour by");
    }
    out.legend.title = by;
  }
  const double originZ = cloud.origin().z();
  const auto forEach = [&](auto&& visit) {
    if (field != nullptr) {
      core::forEachValue(*field, visit);
    } else {
      for (std::size_t p = 0; p < cloud.size(); ++p) {
        visit(p, originZ + cloud.z()[p]);
      }
    }
  };
  const std::size_t stride = std::max<std::size_t>(1, cloud.size() / kRangeSample);
  std::vector<double> sample;
  sample.reserve(cloud.size() / stride + 1);
  if (field == nullptr || !field->isComputed()) {
    for (std::size_t p = 0; p < cloud.size(); p += stride) {
      sample.push_back(field != nullptr ? field->valueAsDouble(p) : originZ + cloud.z()[p]);
    }
  } else {
    std::size_t next = 0;
    forEach([&](std::size_t p, double value) {
      if (p == next) {
        sample.push_back(value);
        next += stride;
      }
    });
  }
  const auto [low, high] = range ? *range : robustRange(sample);
  out.legend.min = low;
  out.legend.max = high;
  const double scale = high > low ? 1.0 / (high - low) : 0.0;
  forEach([&](std::size_t p, double value) {
    paint(p, std::isfinite(value) ? colorMap((value - low) * scale) : kMissingColor);
  });
  return out;
}

}  // namespace lidarscope::ui
