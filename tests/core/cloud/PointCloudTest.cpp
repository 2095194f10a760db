#include <gtest/gtest.h>

#include <memory>
#include <utility>

#include "core/cloud/PointCloud.h"
#include "tests/support/SyntheticClouds.h"

namespace lidarscope::core {
namespace {

TEST(PointCloud, OriginRuleKeepsSmallCloudsAtZeroAndShiftsLargeOnes) {
  EXPECT_EQ(PointCloud::chooseOrigin({12.5, -3.0, 100.0}), Eigen::Vector3d::Zero());
  EXPECT_EQ(PointCloud::chooseOrigin({637012.24, 849028.31, 431.66}),
            Eigen::Vector3d(637012.0, 849028.0, 431.0));
}

TEST(PointCloud, ResultsAreNamedApartFromTheInputsOwnFields) {
  PointCloud cloud = test::flatGround(10, 1, 1, 0.01, 12);
  cloud.addField("confidence", ScalarType::Float32);
  EXPECT_EQ(cloud.resultName("confidence"), "confidence") << "nothing marked as input yet";
  cloud.markFieldsAsInput();
  cloud.addField("linearity", ScalarType::Float32);  // a result: replaceable by the next run
  EXPECT_EQ(cloud.resultName("confidence"), "lidarscope_confidence");
  EXPECT_EQ(cloud.resultName("linearity"), "linearity");
  EXPECT_EQ(cloud.resultName("class"), "class");
  const PointCloud copy = cloud;
  EXPECT_EQ(copy.resultName("confidence"), "lidarscope_confidence");
  const PointCloud shared = PointCloud::sharingFields(std::make_shared<const PointCloud>(cloud));
  EXPECT_EQ(shared.resultName("confidence"), "lidarscope_confidence");
}

TEST(PointCloud, FieldsResizeWithThePointsAndCheckTypes) {
  PointCloud cloud;
  cloud.resize(3);
  PointField& label = cloud.addField("label", ScalarType::Int32);
  label.data<std::int32_t>()[2] = 7;
  cloud.resize(5);
  EXPECT_EQ(cloud.field("label").size(), 5U);
  EXPECT_EQ(cloud.field("label").data<std::int32_t>()[2], 7);
  EXPECT_THROW(cloud.field("label").data<float>(), std::logic_error);
  EXPECT_THROW(cloud.addField("label", ScalarType::Float32), std::invalid_argument);
  EXPECT_THROW(cloud.field("missing"), std::out_of_range);
  EXPECT_EQ(cloud.bytesPerPoint(), 16U);
}

TEST(PointCloud, RemoveNonFiniteCompactsEveryField) {
  PointCloud cloud;
  cloud.resize(4);
  PointField& id = cloud.addField("id", ScalarType::UInt16);
  for (std::size_t i = 0; i < 4; ++i) {
    cloud.x()[i] = static_cast<float>(i);
    id.data<std::uint16_t>()[i] = static_cast<std::uint16_t>(i);
  }
  cloud.y()[1] = std::nanf("");
  cloud.z()[3] = INFINITY;
  EXPECT_EQ(cloud.removeNonFinitePoints(), 2U);
  ASSERT_EQ(cloud.size(), 2U);
  EXPECT_EQ(cloud.field("id").data<std::uint16_t>()[1], 2);
  EXPECT_EQ(cloud.x()[0], 0.0F);  // before the first bad point: kept
  EXPECT_EQ(cloud.x()[1], 2.0F);
  EXPECT_EQ(cloud.removeNonFinitePoints(), 0U);  // clean now: nothing moves
  EXPECT_EQ(cloud.size(), 2U);
}

TEST(PointCloud, AppendKeepsWorldCoordinates) {
  PointCloud a;
  a.resize(1);
  a.setOrigin({1000000, 0, 0});
  a.setWorldPoint(0, {1000000.5, 1, 2});
  PointCloud b;
  b.resize(1);
  b.setWorldPoint(0, {1000001.25, 3, 4});
  PointCloud all;
  all.append(a);
  all.append(b);
  ASSERT_EQ(all.size(), 2U);
  EXPECT_EQ(all.worldPoint(1), Eigen::Vector3d(1000001.25, 3, 4));
  EXPECT_EQ(all.origin(), a.origin());
}

TEST(PointCloud, SetFromDoubleSaturatesIntegers) {
  PointField field("v", ScalarType::UInt8, 3);
  field.setFromDouble(0, 300.0);
  field.setFromDouble(1, -5.0);
  field.setFromDouble(2, 41.6);
  EXPECT_EQ(field.data<std::uint8_t>()[0], 255);
  EXPECT_EQ(field.data<std::uint8_t>()[1], 0);
  EXPECT_EQ(field.data<std::uint8_t>()[2], 42);
}

}  // namespace
}  // namespace lidarscope::core

namespace lidarscope::core {
namespace {

TEST(PointCloud, KeepOnlyFieldsKeepsTheNamedAndRefusesAnUnknownNameChangingNothing) {
  PointCloud cloud;
  cloud.resize(3);
  cloud.addField("a", ScalarType::UInt8);
  cloud.addField("b", ScalarType::Float32);
  cloud.addField("c", ScalarType::Int32);
  EXPECT_THROW(cloud.keepOnlyFields({"a", "nope"}), std::invalid_argument);
  EXPECT_EQ(cloud.fields().size(), 3U);
  cloud.keepOnlyFields({"c", "a"});
  ASSERT_EQ(cloud.fields().size(), 2U);
  EXPECT_EQ(cloud.fields()[0].name(), "a");
  EXPECT_EQ(cloud.fields()[1].name(), "c");
  EXPECT_EQ(cloud.size(), 3U);
}

TEST(PointCloud, CopiesSharePositionsUntilOneWrites) {
  PointCloud original = test::flatGround(1000, 10, 10, 0.1, 33);
  const PointCloud copy = original;
  EXPECT_EQ(copy.x().data(), std::as_const(original).x().data());
  original.x()[5] = 42.0F;  // writing gives the original its own positions
  EXPECT_NE(copy.x().data(), std::as_const(original).x().data());
  EXPECT_NE(copy.x()[5], 42.0F);
  EXPECT_EQ(std::as_const(original).x()[5], 42.0F);
  EXPECT_EQ(copy.size(), original.size());
  // A moved-from cloud is empty and usable.
  PointCloud moved = std::move(original);
  EXPECT_EQ(moved.size(), 1000U);
  EXPECT_EQ(original.size(), 0U);  // NOLINT(bugprone-use-after-move): the state is specified
  original.resize(3);
  EXPECT_EQ(original.x().size(), 3U);
}

TEST(PointCloud, SharingFieldsReadsTheSourceAndWritesItsOwnCopy) {
  auto source = std::make_shared<PointCloud>(test::flatGround(5000, 10, 10, 0.1, 31));
  test::addEveryFieldType(*source, 32);
  source->setOrigin({100.0, 200.0, 3.0});
  PointCloud shared = PointCloud::sharingFields(source);
  EXPECT_TRUE(shared.sameContent(*source)) << "the same positions and values";
  EXPECT_EQ(std::as_const(shared).x().data(), std::as_const(*source).x().data())
      << "the positions are shared, not copied";
  for (const PointField& field : shared.fields()) {
    EXPECT_TRUE(field.isComputed()) << field.name() << ": no column of its own";
  }
  // Writing through fieldOrAdd gives the shared cloud its own column; the source is unchanged.
  const std::string name = shared.fields().front().name();
  const double before = source->field(name).valueAsDouble(7);
  PointField& own = shared.fieldOrAdd(name, shared.fields().front().type());
  EXPECT_FALSE(own.isComputed());
  EXPECT_EQ(own.valueAsDouble(7), before) << "its values kept";
  own.setFromDouble(7, before + 1.0);
  EXPECT_EQ(source->field(name).valueAsDouble(7), before);
  EXPECT_EQ(shared.field(name).valueAsDouble(7), before + 1.0);
  // The source may go: the shared cloud keeps what it reads.
  const PointCloud copy = *source;
  source.reset();
  EXPECT_EQ(shared.fields().back(), copy.fields().back());
}

}  // namespace
}  // namespace lidarscope::core
