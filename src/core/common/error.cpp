#include "core/common/error.h"

#include <cstdio>

namespace geste {

std::string Error::toString() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    out += ": ";
  }
  out += message;
  return out;
}

Error Error::at(std::string_view file, std::size_t line, std::size_t column,
                std::string_view expected, std::string_view found) {
  Error e;
  e.kind = ErrorKind::kInput;
  e.file = std::string(file);
  e.line = line;
  e.column = column;
  e.message = "expected " + std::string(expected) + ", found " + std::string(found);
  return e;
}

Error Error::input(std::string message) {
  Error e;
  e.kind = ErrorKind::kInput;
  e.message = std::move(message);
  return e;
}

Error Error::processing(std::string message) {
  Error e;
  e.kind = ErrorKind::kProcessing;
  e.message = std::move(message);
  return e;
}

Error Error::io(std::string_view file, std::string message) {
  Error e;
  e.kind = ErrorKind::kIo;
  e.file = std::string(file);
  e.message = std::move(message);
  return e;
}

Error Error::usage(std::string message) {
  Error e;
  e.kind = ErrorKind::kUsage;
  e.message = std::move(message);
  return e;
}

Error Error::cancelled() {
  Error e;
  e.kind = ErrorKind::kCancelled;
  e.message = "cancelled";
  return e;
}

namespace {
// Length of the valid UTF-8 sequence starting at s[i], or 0 if it is not valid.
std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = 0;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3;
  else if (c >= 0xF0 && c <= 0xF4) n = 4;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  }
  return n;
}
}  // namespace

std::string quoteFound(std::string_view text, std::size_t max_chars) {
  if (text.empty()) return "nothing";
  std::string out = "\"";
  std::size_t chars = 0;
  std::size_t i = 0;
  while (i < text.size() && chars < max_chars) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      if (c == '"' || c == '\\') out += '\\';
      out += static_cast<char>(c);
      ++i;
    } else if (std::size_t n = c >= 0x80 ? utf8SequenceLength(text, i) : 0; n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      char buf[8];
      switch (c) {
        case '\t': out += "\\t"; break;
        case '\r': out += "\\r"; break;
        case '\n': out += "\\n"; break;
        default:
          std::snprintf(buf, sizeof buf, "\\x%02X", c);
          out += buf;
      }
      ++i;
    }
    ++chars;
  }
  out += '"';
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace geste
