#include "core/common/error.h"

#include <cstdio>

namespace geste {

std::string Error::toString() const { return toString(neutralOptionWords); }

std::string Error::toString(const OptionWords& words) const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) {
      out += ':' + std::to_string(line);
      if (column > 0) out += ':' + std::to_string(column);
    }
    out += ": ";
  }
  out += renderOptions(message, words);
  return out;
}

Error atPath(Error error, std::string_view path) {
  error.file = std::string(path);
  return error;
}

namespace {
Error make(ErrorKind kind, std::string message, std::string_view file = {}) {
  Error e;
  e.kind = kind;
  e.file = std::string(file);
  e.message = std::move(message);
  return e;
}
}  // namespace

Error Error::at(std::string_view file, std::size_t line, std::size_t column,
                std::string_view expected, std::string_view found) {
  Error e = make(ErrorKind::kInput,
                 "expected " + std::string(expected) + ", found " + std::string(found), file);
  e.line = line;
  e.column = column;
  return e;
}

Error Error::input(std::string message) { return make(ErrorKind::kInput, std::move(message)); }

Error Error::processing(std::string message) {
  return make(ErrorKind::kProcessing, std::move(message));
}

Error Error::io(std::string_view file, std::string message) {
  return make(ErrorKind::kIo, std::move(message), file);
}

Error Error::usage(std::string message) { return make(ErrorKind::kUsage, std::move(message)); }

Error Error::cancelled() { return make(ErrorKind::kCancelled, "cancelled"); }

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
