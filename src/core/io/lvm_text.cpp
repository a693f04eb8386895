#include "core/io/lvm_text.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace geste::io::lvm {

void splitCells(std::string_view line, char separator, std::vector<Cell>& cells) {
  cells.clear();
  std::size_t begin = 0;
  while (true) {
    const void* hit = std::memchr(line.data() + begin, separator, line.size() - begin);
    if (hit == nullptr) {
      cells.push_back({line.substr(begin), begin});
      return;
    }
    const auto end = static_cast<std::size_t>(static_cast<const char*>(hit) - line.data());
    cells.push_back({line.substr(begin, end - begin), begin});
    begin = end + 1;
  }
}

std::string_view trimBlanks(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

bool isBlankLine(std::string_view line, char separator) {
  for (char c : line) {
    if (c != separator && c != ' ' && c != '\t') return false;
  }
  return true;
}

namespace {
// Length of the valid UTF-8 sequence starting at s[i] (1 for ASCII), or 0 if invalid.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  }
  const auto c1 = static_cast<unsigned char>(s[i + 1]);
  // Overlong 3- and 4-byte forms, UTF-16 surrogates and code points above U+10FFFF.
  if (c == 0xE0 && c1 < 0xA0) return 0;
  if (c == 0xED && c1 >= 0xA0) return 0;
  if (c == 0xF0 && c1 < 0x90) return 0;
  if (c == 0xF4 && c1 >= 0x90) return 0;
  return n;
}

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

// Windows-1252's 0x80..0x9F; the five unassigned bytes keep their Latin-1 code points, as
// Windows' own MultiByteToWideChar does.
constexpr std::array<std::uint16_t, 32> kCp1252High = {
    0x20AC, 0x0081, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021, 0x02C6, 0x2030, 0x0160,
    0x2039, 0x0152, 0x008D, 0x017D, 0x008F, 0x0090, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022,
    0x2013, 0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0x009D, 0x017E, 0x0178};
}  // namespace

bool isValidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8Length(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::size_t charColumn(std::string_view line, std::size_t byte_offset) {
  if (byte_offset > line.size()) byte_offset = line.size();
  const std::string_view before = line.substr(0, byte_offset);
  bool ascii = true;
  for (char c : line) {
    if (static_cast<unsigned char>(c) >= 0x80) {
      ascii = false;
      break;
    }
  }
  if (ascii || !isValidUtf8(line)) return byte_offset + 1;
  std::size_t chars = 0;
  for (char c : before) {
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++chars;
  }
  return chars + 1;
}

std::optional<std::size_t> findBinaryByte(std::string_view line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7F) return i;
  }
  return std::nullopt;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto x = static_cast<unsigned char>(a[i]);
    const auto y = static_cast<unsigned char>(b[i]);
    if (std::tolower(x) != std::tolower(y)) return false;
  }
  return true;
}

bool looksNumeric(std::string_view text) {
  if (text.empty()) return false;
  const char c = text.front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == ',';
}

std::optional<std::uint64_t> parseCount(std::string_view text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string_view firstField(std::string_view line, std::optional<char> separator) {
  const std::size_t end = separator ? line.find(*separator) : line.find_first_of("\t,");
  return trimBlanks(line.substr(0, end));
}

std::string describeChar(char c) {
  if (c == '\t') return "a tab";
  return std::string("'") + c + "'";
}

std::string toUtf8(std::string_view text) {
  if (isValidUtf8(text)) return std::string(text);
  std::string out;
  out.reserve(text.size() * 2);
  for (char ch : text) {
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

}  // namespace geste::io::lvm
