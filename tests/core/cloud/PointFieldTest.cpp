// Computed fields: values read in ranges equal the column they materialize to; column access
// refuses them until then.

#include <gtest/gtest.h>

#include <cstring>

#include "core/cloud/PointCloud.h"
#include "core/cloud/PointField.h"

namespace lidarscope::core {
namespace {

/// Element i is 3 i + 1 (u32), counting how many elements it was asked for.
class Counting : public FieldSource {
 public:
  void fill(std::size_t first, std::size_t count, std::byte* out) const override {
    for (std::size_t k = 0; k < count; ++k) {
      const auto value = static_cast<std::uint32_t>(3 * (first + k) + 1);
      std::memcpy(out + 4 * k, &value, 4);
    }
    filled += count;
  }
  mutable std::size_t filled = 0;
};

TEST(PointField, AComputedFieldReadsInRangesAndEqualsItsColumn) {
  const auto source = std::make_shared<Counting>();
  const PointField computed = PointField::computed("index", ScalarType::UInt32, 200000, source);
  EXPECT_TRUE(computed.isComputed());
  EXPECT_EQ(computed.size(), 200000U);
  std::vector<std::byte> scratch;
  const std::byte* values = computed.range(1000, 5, scratch);
  std::uint32_t third;
  std::memcpy(&third, values + 8, 4);
  EXPECT_EQ(third, 3U * 1002U + 1U);
  EXPECT_EQ(computed.valueAsDouble(7), 22.0);
  EXPECT_THROW(computed.bytes(), std::logic_error);
  EXPECT_THROW(computed.data<std::uint32_t>(), std::logic_error);

  PointField column("index", ScalarType::UInt32, 200000);
  for (std::uint32_t i = 0; i < 200000; ++i) {
    column.data<std::uint32_t>()[i] = 3 * i + 1;
  }
  EXPECT_EQ(computed, column);
  column.data<std::uint32_t>()[199999] = 0;
  EXPECT_NE(computed, column);

  PointField materialized = computed;
  materialized.materialize();
  EXPECT_FALSE(materialized.isComputed());
  EXPECT_EQ(materialized.data<std::uint32_t>()[123456], 3U * 123456U + 1U);
  EXPECT_EQ(materialized, computed);
}

TEST(PointField, CompactingAComputedFieldMaterializesIt) {
  PointCloud cloud;
  cloud.resize(4);
  cloud.putField(
      PointField::computed("index", ScalarType::UInt32, 4, std::make_shared<Counting>()));
  EXPECT_EQ(cloud.removeNonFinitePoints(), 0U);
  EXPECT_TRUE(cloud.field("index").isComputed());  // nothing dropped: it stays computed
  cloud.compact({1, 0, 1, 1});
  const PointField& field = cloud.field("index");
  ASSERT_FALSE(field.isComputed());
  EXPECT_EQ(field.size(), 3U);
  EXPECT_EQ(field.data<std::uint32_t>()[1], 7U);  // element 2 of 1, 4, 7, 10
}

TEST(PointCloud, PutFieldReplacesInPlaceAndChecksTheSize) {
  PointCloud cloud;
  cloud.resize(4);
  cloud.addField("a", ScalarType::UInt8);
  cloud.addField("index", ScalarType::Float32);
  cloud.addField("b", ScalarType::UInt8);
  cloud.putField(
      PointField::computed("index", ScalarType::UInt32, 4, std::make_shared<Counting>()));
  ASSERT_EQ(cloud.fields().size(), 3U);
  EXPECT_EQ(cloud.fields()[1].name(), "index");
  EXPECT_EQ(cloud.fields()[1].type(), ScalarType::UInt32);
  EXPECT_THROW(cloud.putField(PointField("c", ScalarType::UInt8, 5)), std::invalid_argument);
}

}  // namespace
}  // namespace lidarscope::core
