#include "core/io/lvm_text.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>

#include "core/io/text_encoding.h"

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
  return isValidUtf8(text) ? std::string(text) : windows1252ToUtf8(text);
}

}  // namespace geste::io::lvm
