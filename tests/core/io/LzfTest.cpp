#include <gtest/gtest.h>

#include <vector>

#include "core/io/Lzf.h"

namespace lidarscope::core::io {
namespace {

TEST(Lzf, LiteralsAndBackReferences) {
  // "abcabcabcX": literal "abc", back-reference distance 3 length 6, literal "X".
  const std::vector<unsigned char> packed = {2, 'a', 'b', 'c', (4U << 5) | 0, 2, 0, 'X'};
  std::vector<unsigned char> out(10);
  ASSERT_TRUE(lzfDecompress(packed.data(), packed.size(), out.data(), out.size()));
  EXPECT_EQ(std::string(out.begin(), out.end()), "abcabcabcX");
}

TEST(Lzf, LongRunUsesTheExtendedLength) {
  // One literal then a run of length 7 + 10 + 2 = 19 at distance 1.
  const std::vector<unsigned char> packed = {0, 'z', (7U << 5) | 0, 10, 0};
  std::vector<unsigned char> out(20);
  ASSERT_TRUE(lzfDecompress(packed.data(), packed.size(), out.data(), out.size()));
  EXPECT_EQ(std::string(out.begin(), out.end()), std::string(20, 'z'));
}

TEST(Lzf, MalformedInputIsRefusedWithoutOverrun) {
  std::vector<unsigned char> out(4);
  const std::vector<unsigned char> farBack = {0, 'a', (1U << 5) | 0, 5};  // distance 6 > 1 written
  EXPECT_FALSE(lzfDecompress(farBack.data(), farBack.size(), out.data(), out.size()));
  const std::vector<unsigned char> tooLong = {9, 'a', 'b'};
  EXPECT_FALSE(lzfDecompress(tooLong.data(), tooLong.size(), out.data(), out.size()));
  const std::vector<unsigned char> shortOutput = {1, 'a', 'b'};
  EXPECT_FALSE(lzfDecompress(shortOutput.data(), shortOutput.size(), out.data(), out.size()));
}

}  // namespace
}  // namespace lidarscope::core::io
