#include "tests/support/TiledOakland.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/CloudIo.h"
#include "tests/support/TestData.h"

namespace lidarscope::test {

namespace {

/// The label palette of label_colors.tsv: code -> 0xRRGGBB.
std::map<std::int32_t, std::uint32_t> labelColours() {
  std::map<std::int32_t, std::uint32_t> colours;
  std::ifstream in(sharedFile("oakland/label_colors.tsv"));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::int32_t code;
    std::string name;
    unsigned r, g, b;
    if (words >> code >> name >> r >> g >> b) {
      colours[code] = (r << 16) | (g << 8) | b;
    }
  }
  return colours;
}

}  // namespace

core::PointCloud tiledOakland(std::uint64_t target, unsigned format, unsigned columns) {
  std::vector<core::PointCloud> blocks;
  if (oaklandBlocks().empty()) {
    return {};
  }
  double width = 0;
  double depth = 0;
  for (const auto& path : oaklandBlocks()) {
    blocks.push_back(core::io::readCloud(path).cloud);
    width = std::max(width, blocks.back().bounds().extent().x());
    depth = std::max(depth, blocks.back().bounds().extent().y());
  }
  const auto colours = labelColours();
  core::PointCloud cloud;
  cloud.resize(target);
  cloud.setOrigin(blocks.front().origin());
  auto* intensity = cloud.addField("intensity", core::ScalarType::UInt16).data<std::uint16_t>();
  auto* returns = cloud.addField("return_number", core::ScalarType::UInt8).data<std::uint8_t>();
  auto* count = cloud.addField("number_of_returns", core::ScalarType::UInt8).data<std::uint8_t>();
  auto* classification =
      cloud.addField("classification", core::ScalarType::UInt8).data<std::uint8_t>();
  auto* time = cloud.addField("time", core::ScalarType::Float64).data<double>();
  std::uint32_t* rgb =
      format == 3 ? cloud.addField("rgb", core::ScalarType::UInt32).data<std::uint32_t>() : nullptr;
  std::uint64_t i = 0;
  for (std::uint64_t copy = 0; i < target; ++copy) {
    for (const auto& block : blocks) {
      const auto* labels = block.field("label").data<std::int32_t>();
      const auto* confidence = block.field("confidence").data<float>();
      for (std::size_t p = 0; p < block.size() && i < target; ++p, ++i) {
        const std::uint64_t column = columns == 0 ? copy : copy % columns;
        const std::uint64_t row = columns == 0 ? 0 : copy / columns;
        cloud.setWorldPoint(
            i, block.worldPoint(p) + Eigen::Vector3d(width * static_cast<double>(column),
                                                     depth * static_cast<double>(row), 0));
        intensity[i] = static_cast<std::uint16_t>(std::lround(std::abs(confidence[p]) * 1000));
        returns[i] = 1;
        count[i] = 1;
        classification[i] = static_cast<std::uint8_t>(labels[p] % 32);
        time[i] = 1.0e5 + static_cast<double>(i) * 1.0e-5;
        if (rgb != nullptr) {
          const auto colour = colours.find(labels[p]);
          rgb[i] = colour != colours.end() ? colour->second : 0U;
        }
      }
    }
  }
  core::Quantization quantization;
  quantization.scale = Eigen::Vector3d::Constant(0.01);
  cloud.quantization = quantization;
  cloud.las = core::LasMetadata{};
  cloud.las->pointFormat = format;
  return cloud;
}

}  // namespace lidarscope::test
