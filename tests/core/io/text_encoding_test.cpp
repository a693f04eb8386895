#include "core/io/text_encoding.h"

#include <gtest/gtest.h>

#include <string>

namespace geste::io {
namespace {

TEST(TextEncoding, Utf8ValidityFollowsTheStandard) {
  EXPECT_TRUE(isValidUtf8("plain ASCII"));
  EXPECT_TRUE(
      isValidUtf8("Fr\xC3\xA9quence d'\xC3\xA9"
                  "chantillonnage"));
  EXPECT_TRUE(isValidUtf8("\xE2\x82\xAC \xF0\x9F\x98\x80"));  // € and an emoji
  EXPECT_FALSE(isValidUtf8("Fr\xE9quence"));                  // Windows-1252 é
  EXPECT_FALSE(isValidUtf8("\xC0\xAF"));                      // overlong '/'
  EXPECT_FALSE(isValidUtf8("\xE0\x80\xAF"));                  // overlong, 3 bytes
  EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));                  // a UTF-16 surrogate
  EXPECT_FALSE(isValidUtf8("\xF4\x90\x80\x80"));              // above U+10FFFF
  EXPECT_FALSE(isValidUtf8("\xC3"));                          // cut short
}

TEST(TextEncoding, Windows1252DecodesToUtf8) {
  EXPECT_EQ(windows1252ToUtf8("Heure de d\xE9"
                              "but"),
            "Heure de d\xC3\xA9"
            "but");
  EXPECT_EQ(windows1252ToUtf8("\x80"), "\xE2\x82\xAC");  // €
  EXPECT_EQ(windows1252ToUtf8("\x9C"), "\xC5\x93");      // œ
  EXPECT_EQ(windows1252ToUtf8("\xB0"
                              "C"),
            "\xC2\xB0"
            "C");                                    // °C
  EXPECT_EQ(windows1252ToUtf8("\x81"), "\xC2\x81");  // undefined: C1 control
  EXPECT_TRUE(isValidUtf8(windows1252ToUtf8(std::string("\x80\x81\x8D\x9F\xA0\xFF"))));
}

TEST(TextEncoding, ColumnsCountCharactersNotBytes) {
  const std::string utf8 =
      "T\xC3\xA2"
      "che\tx";  // "Tâche\tx": 'x' is the 7th character
  EXPECT_EQ(characterColumn(utf8, utf8.find('x'), TextEncoding::kUtf8), 7u);
  const std::string cp1252 =
      "T\xE2"
      "che\tx";
  EXPECT_EQ(characterColumn(cp1252, cp1252.find('x'), TextEncoding::kWindows1252), 7u);
  EXPECT_EQ(characterColumn("abc", 0, TextEncoding::kUtf8), 1u);
  EXPECT_EQ(characterColumn("abc", 3, TextEncoding::kUtf8), 4u);  // just past the end
}

TEST(TextEncoding, BinaryBytesAndUtf16AreRecognised) {
  EXPECT_FALSE(findBinaryByte("Time\tAx\r\n0.0\t1.5\f").has_value());
  EXPECT_EQ(findBinaryByte(std::string("ab\0c", 4)), 2u);
  EXPECT_EQ(findBinaryByte("ab\x7F"), 2u);
  EXPECT_TRUE(looksLikeUtf16("\xFF\xFET\0i\0"));
  EXPECT_TRUE(looksLikeUtf16(std::string("T\0i\0m\0e\0\t\0A\0x\0", 14)));
  EXPECT_FALSE(looksLikeUtf16("Time\tAx\n0\t1\n"));
}

TEST(TextEncoding, KeysFoldAccentsAndPunctuation) {
  EXPECT_EQ(foldKey("Fr\xC3\xA9quence d'\xC3\xA9"
                    "chantillonnage (Hz)"),
            "frequencedechantillonnagehz");
  EXPECT_EQ(foldKey("Sample Rate"), "samplerate");
  EXPECT_EQ(foldKey("C\xC5\x93ur \xC3\x80 \xC3\x9F"), "coeurass");
}

}  // namespace
}  // namespace geste::io
