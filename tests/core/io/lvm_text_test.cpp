// Text helpers of the LVM reader: cells and their offsets, character columns in UTF-8 and
// Windows-1252 lines, binary bytes, decoding.

#include "core/io/lvm_text.h"

#include <gtest/gtest.h>

namespace geste::io::lvm {
namespace {

TEST(LvmText, SplitKeepsEmptyCellsAndOffsets) {
  std::vector<Cell> cells;
  splitCells("\t0,914018\t1,204792", '\t', cells);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0].text, "");
  EXPECT_EQ(cells[1].text, "0,914018");
  EXPECT_EQ(cells[1].offset, 1u);
  EXPECT_EQ(cells[2].offset, 10u);
  splitCells("a\t", '\t', cells);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[1].text, "");
  splitCells("", '\t', cells);
  EXPECT_EQ(cells.size(), 1u);
}

TEST(LvmText, BlankLines) {
  EXPECT_TRUE(isBlankLine("", '\t'));
  EXPECT_TRUE(isBlankLine("\t\t \t", '\t'));
  EXPECT_TRUE(isBlankLine(",,", ','));
  EXPECT_FALSE(isBlankLine("\t0", '\t'));
}

TEST(LvmText, CharacterColumns) {
  EXPECT_EQ(charColumn("ab\tc", 3), 4u);
  // "é" is two bytes in UTF-8 but one character.
  EXPECT_EQ(charColumn("\xC3\xA9\tx", 3), 3u);
  // Not UTF-8: Windows-1252, one character per byte.
  EXPECT_EQ(charColumn("\xE9\tx", 2), 3u);
  EXPECT_EQ(charColumn("abc", 99), 4u);
}

TEST(LvmText, BinaryBytes) {
  EXPECT_FALSE(findBinaryByte("a\tb \xE9").has_value());
  EXPECT_EQ(*findBinaryByte(std::string("ab\0c", 4)), 2u);
  EXPECT_EQ(*findBinaryByte("a\x7F"), 1u);
}

TEST(LvmText, DecodesWindows1252AndKeepsUtf8) {
  EXPECT_EQ(toUtf8("Acc\xC3\xA9l\xC3\xA9ration"), "Acc\xC3\xA9l\xC3\xA9ration");
  EXPECT_EQ(toUtf8("Acc\xE9l\xE9ration"), "Acc\xC3\xA9l\xC3\xA9ration");
  EXPECT_EQ(toUtf8("\x80"), "\xE2\x82\xAC");  // the euro sign
  EXPECT_EQ(toUtf8("\xB5m"), "\xC2\xB5m");    // micro
  EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));  // a UTF-16 surrogate
  EXPECT_FALSE(isValidUtf8("\xC0\xAF"));      // overlong
}

}  // namespace
}  // namespace geste::io::lvm
