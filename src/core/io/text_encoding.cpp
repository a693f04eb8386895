#include "core/io/text_encoding.h"

#include <array>
#include <cstdint>

namespace geste::io {
namespace {

// Code points of Windows-1252 bytes 0x80..0x9F (the rest of the code page is Latin-1).
constexpr std::array<std::uint16_t, 32> kCp1252High = {
    0x20AC, 0x0081, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021,  // 80-87
    0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0x008D, 0x017D, 0x008F,  // 88-8F
    0x0090, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014,  // 90-97
    0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0x009D, 0x017E, 0x0178,  // 98-9F
};

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// ASCII spelling of U+00C0..U+00FF ("" for the two signs × and ÷).
constexpr std::array<const char*, 64> kLatin1Fold = {
    "a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i",  "i",   // C0-CF
    "d", "n", "o", "o", "o", "o", "o",  "",  "o", "u", "u", "u", "u", "y", "th", "ss",  // D0-DF
    "a", "a", "a", "a", "a", "a", "ae", "c", "e", "e", "e", "e", "i", "i", "i",  "i",   // E0-EF
    "d", "n", "o", "o", "o", "o", "o",  "",  "o", "u", "u", "u", "u", "y", "th", "y",   // F0-FF
};

}  // namespace

bool isValidUtf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;  // no overlong forms
      if (c == 0xED) hi = 0x9F;  // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
    } else {
      return false;
    }
    if (i + len > n) return false;
    if (s[i + 1] < lo || s[i + 1] > hi) return false;
    for (std::size_t k = 2; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return false;
    }
    i += len;
  }
  return true;
}

std::string windows1252ToUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 4);
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else if (c < 0xA0) {
      appendUtf8(out, kCp1252High[c - 0x80]);
    } else {
      appendUtf8(out, c);
    }
  }
  return out;
}

std::string toUtf8(std::string_view text, TextEncoding encoding) {
  return encoding == TextEncoding::kUtf8 ? std::string(text) : windows1252ToUtf8(text);
}

std::size_t characterColumn(std::string_view line, std::size_t byte_offset, TextEncoding encoding) {
  if (byte_offset > line.size()) byte_offset = line.size();
  if (encoding == TextEncoding::kWindows1252) return byte_offset + 1;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < byte_offset; ++i) {
    // Continuation bytes (10xxxxxx) belong to the character before them.
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++chars;
  }
  return chars + 1;
}

std::optional<std::size_t> findBinaryByte(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c != 0x7F) continue;
    if (c == '\t' || c == '\n' || c == '\r' || c == '\f') continue;
    return i;
  }
  return std::nullopt;
}

bool looksLikeUtf16(std::string_view b) {
  if (b.size() >= 2 && ((b[0] == '\xFF' && b[1] == '\xFE') || (b[0] == '\xFE' && b[1] == '\xFF'))) {
    return true;
  }
  // "T\0i\0m\0e\0" (little-endian) or "\0T\0i\0m\0e" (big-endian) without a mark.
  if (b.size() < 8) return false;
  int zeros_even = 0, zeros_odd = 0;
  const std::size_t n = b.size() < 64 ? b.size() : 64;
  for (std::size_t i = 0; i < n; ++i) {
    if (b[i] == '\0') (i % 2 == 0 ? zeros_even : zeros_odd)++;
  }
  const int half = static_cast<int>(n / 2);
  return zeros_odd >= half - 1 || zeros_even >= half - 1;
}

std::string foldKey(std::string_view utf8) {
  std::string out;
  for (std::size_t i = 0; i < utf8.size(); ++i) {
    const auto c = static_cast<unsigned char>(utf8[i]);
    if (c < 0x80) {
      if (c >= 'A' && c <= 'Z')
        out += static_cast<char>(c - 'A' + 'a');
      else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))
        out += static_cast<char>(c);
    } else if (c == 0xC3 && i + 1 < utf8.size()) {
      const auto d = static_cast<unsigned char>(utf8[i + 1]);
      if (d >= 0x80 && d <= 0xBF) out += kLatin1Fold[d - 0x80];
      ++i;
    } else if (c == 0xC5 && i + 1 < utf8.size() &&
               (utf8[i + 1] == '\x92' || utf8[i + 1] == '\x93')) {
      out += "oe";  // Œ œ
      ++i;
    }
    // Any other non-ASCII character (°, µ, quotes, ...) says nothing about the key.
  }
  return out;
}

}  // namespace geste::io
