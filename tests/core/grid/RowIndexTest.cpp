// The row index lists, for every row along each axis, exactly the voxels on it, sorted.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "core/grid/RowIndex.h"

namespace lidarscope::core {
namespace {

/// `count` distinct random keys in [-40, 40]^3 (both sides of zero, over several 16 x 16 tiles),
/// voxels numbered in key order.
void insertRandomKeys(RowIndex& index, std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<std::int32_t> coordinate(-40, 40);
  std::set<std::tuple<int, int, int>> keys;
  while (keys.size() < count) {
    keys.insert({coordinate(random), coordinate(random), coordinate(random)});
  }
  std::uint32_t voxel = 0;
  for (const auto& [i, j, k] : keys) {
    index.insert({i, j, k}, voxel++);
  }
}

TEST(RowIndex, EveryRowHoldsItsVoxelsSortedAlongIt) {
  std::mt19937 random(11);
  std::uniform_int_distribution<std::int32_t> coordinate(-12, 12);
  std::set<std::tuple<int, int, int>> keys;
  while (keys.size() < 3000) {
    keys.insert({coordinate(random), coordinate(random), coordinate(random)});
  }
  std::vector<VoxelKey> voxels;
  RowIndex index;
  for (const auto& [i, j, k] : keys) {
    index.insert({i, j, k}, static_cast<std::uint32_t>(voxels.size()));
    voxels.push_back({i, j, k});
  }
  for (int axis = 0; axis < 3; ++axis) {
    std::size_t listed = 0;
    for (int first = -13; first <= 13; ++first) {
      for (int second = -13; second <= 13; ++second) {
        const RowIndex::Row& row = index.row(axis, first, second);
        listed += row.size();
        EXPECT_TRUE(std::is_sorted(
            row.begin(), row.end(),
            [](const RowIndex::Entry& a, const RowIndex::Entry& b) { return a.at < b.at; }));
        for (const RowIndex::Entry& e : row) {
          const VoxelKey& key = voxels[e.voxel];
          const std::array<std::int32_t, 3> xyz = {key.i, key.j, key.k};
          EXPECT_EQ(xyz[static_cast<std::size_t>(axis)], e.at);
          EXPECT_EQ(xyz[static_cast<std::size_t>((axis + 1) % 3)], first);
          EXPECT_EQ(xyz[static_cast<std::size_t>((axis + 2) % 3)], second);
        }
      }
    }
    EXPECT_EQ(listed, voxels.size()) << "every voxel on exactly one row per axis";
  }
  EXPECT_TRUE(index.row(0, 100, 100).empty());
}

TEST(RowIndex, AWindowHoldsTheRowsAroundItsCentreAcrossTiles) {
  // Keys on both sides of zero and far apart: windows straddle 16 x 16 tiles, negative ones too.
  RowIndex index;
  insertRandomKeys(index, 4000, 5);
  std::vector<const RowIndex::Row*> window;
  for (int axis = 0; axis < 3; ++axis) {
    for (const int h : {1, 4, 9}) {
      for (const auto& [first, second] :
           {std::pair{0, 0}, std::pair{-17, 15}, std::pair{33, -1}, std::pair{-40, -40}}) {
        index.window(axis, first, second, h, window);
        ASSERT_EQ(window.size(), static_cast<std::size_t>((2 * h + 1) * (2 * h + 1)));
        for (int d2 = -h; d2 <= h; ++d2) {
          for (int d1 = -h; d1 <= h; ++d1) {
            const RowIndex::Row& expected = index.row(axis, first + d1, second + d2);
            const RowIndex::Row* got =
                window[static_cast<std::size_t>((d2 + h) * (2 * h + 1) + d1 + h)];
            if (expected.empty()) {
              EXPECT_EQ(got, nullptr);
            } else {
              ASSERT_NE(got, nullptr) << axis << " " << first + d1 << " " << second + d2;
              EXPECT_EQ(got, &expected) << "the same row, not a copy";
            }
          }
        }
      }
    }
  }
}

TEST(RowIndex, ARectangleHoldsItsRowsInRowMajorOrderAcrossTiles) {
  RowIndex index({true, false, false});
  insertRandomKeys(index, 3000, 6);
  std::vector<const RowIndex::Row*> rows;
  // Wide, tall, one row, and rectangles over tile edges (16) on both sides of zero.
  for (const auto& [f0, f1, s0, s1] :
       {std::array{-20, 20, 3, 5}, std::array{7, 7, -33, 31}, std::array{0, 0, 0, 0},
        std::array{15, 16, -17, -15}, std::array{-41, -30, 30, 41}}) {
    index.rectangle(0, f0, f1, s0, s1, rows);
    const auto width = static_cast<std::size_t>(f1 - f0 + 1);
    ASSERT_EQ(rows.size(), width * static_cast<std::size_t>(s1 - s0 + 1));
    for (int s = s0; s <= s1; ++s) {
      for (int f = f0; f <= f1; ++f) {
        const RowIndex::Row& expected = index.row(0, f, s);
        const RowIndex::Row* got =
            rows[static_cast<std::size_t>(s - s0) * width + static_cast<std::size_t>(f - f0)];
        EXPECT_EQ(got, expected.empty() ? nullptr : &expected) << f << " " << s;
      }
    }
  }
}

TEST(RowIndex, KeepsOnlyTheAxesAskedFor) {
  RowIndex xOnly({true, false, false});
  xOnly.insert({3, -2, 7}, 0);
  xOnly.insert({5, -2, 7}, 1);
  ASSERT_EQ(xOnly.row(0, -2, 7).size(), 2U);
  EXPECT_EQ(xOnly.row(0, -2, 7)[1].voxel, 1U);
  EXPECT_EQ(xOnly.rowCount(1), 0U);
  EXPECT_THROW(static_cast<void>(xOnly.row(1, 7, 3)), std::logic_error) << "y rows were not kept";
  std::vector<const RowIndex::Row*> window;
  EXPECT_THROW(xOnly.window(2, 3, -2, 1, window), std::logic_error);
}

}  // namespace
}  // namespace lidarscope::core
