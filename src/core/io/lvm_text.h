#pragma once
// Text-level helpers of the LVM reader: cells of a line with their positions, the character
// column of a byte (for FILE:LINE:COLUMN), binary bytes, and decoding to UTF-8. Kept apart
// from the format logic so they can be tested on their own.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/text_encoding.h"

namespace geste::io::lvm {

// One cell of a line: its text (not trimmed) and the byte offset where it starts.
struct Cell {
  std::string_view text;
  std::size_t offset = 0;
};

// Splits `line` at every `separator` into `cells` (cleared first). An empty line is one
// empty cell; "a\t" is two cells, the second empty.
void splitCells(std::string_view line, char separator, std::vector<Cell>& cells);

// Without leading and trailing spaces and tabs.
std::string_view trimBlanks(std::string_view text);

// True when the line is empty or holds only separators and blanks (no cell has text).
bool isBlankLine(std::string_view line, char separator);

// The 1-based character column of byte `byte_offset` of `line`. A line that is valid UTF-8
// counts code points; any other line is read as Windows-1252, one character per byte.
std::size_t charColumn(std::string_view line, std::size_t byte_offset);

// The offset of the first byte that no text file holds (a C0 control other than tab, or
// DEL), or nullopt. CR and LF never reach here: the line reader removes them.
std::optional<std::size_t> findBinaryByte(std::string_view line);

// ASCII case-insensitive equality ("tab" == "Tab").
bool equalsIgnoreCase(std::string_view a, std::string_view b);

// True when `text` starts like a number (a digit, a sign or a decimal separator): the first
// cell of a data row, never a header tag.
bool looksNumeric(std::string_view text);

// A whole number written with digits only ("8192"), or nullopt.
std::optional<std::uint64_t> parseCount(std::string_view text);

// The first field of a line, trimmed; split at `separator`, or at the first tab or comma
// when the file header has not said which separator it uses yet.
std::string_view firstField(std::string_view line, std::optional<char> separator);

// A separator for messages: "a tab", "','".
std::string describeChar(char c);

// UTF-8 text as it is; anything else is decoded as Windows-1252 (the encoding LabVIEW on a
// western-European Windows writes), so a name like "Accélération" arrives intact either way.
std::string toUtf8(std::string_view text);

}  // namespace geste::io::lvm
