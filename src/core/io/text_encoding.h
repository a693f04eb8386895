#pragma once
// Text encodings of session files: UTF-8 (with or without a byte-order mark) or, when the
// bytes are not valid UTF-8, Windows-1252 (what a French Excel or NI MAX on Windows writes;
// Latin-1 is its subset for every printable character). Names and metadata are converted to
// UTF-8 once, in the header; data rows are ASCII numbers and are never converted.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace geste::io {

enum class TextEncoding { kUtf8, kWindows1252 };

inline constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

// True when every byte sequence of `text` is well-formed UTF-8 (no overlong forms, no
// surrogates, nothing above U+10FFFF).
bool isValidUtf8(std::string_view text);

// Windows-1252 bytes as UTF-8. The five bytes the code page leaves undefined (0x81, 0x8D,
// 0x8F, 0x90, 0x9D) become the C1 controls of the same value, as Windows itself does.
std::string windows1252ToUtf8(std::string_view text);

// `text` (in `encoding`) as UTF-8.
std::string toUtf8(std::string_view text, TextEncoding encoding);

// 1-based character column of byte `byte_offset` in a line of that encoding (Error::column
// counts characters of the decoded line, not bytes).
std::size_t characterColumn(std::string_view line, std::size_t byte_offset, TextEncoding encoding);

// Offset of the first byte that text never contains (NUL and the C0 controls other than
// tab, LF, FF, CR, and DEL), or nullopt. Such a byte means a binary file.
std::optional<std::size_t> findBinaryByte(std::string_view text);

// True when the bytes start like UTF-16 or UTF-32 text (a byte-order mark, or ASCII with a NUL
// every other byte): a spreadsheet's "Unicode text", which these readers do not decode.
bool looksLikeUtf16(std::string_view first_bytes);

// Lower-case ASCII letters and digits of a UTF-8 string, with the accented Latin letters
// folded to their base letter ("Fréquence d'échantillonnage (Hz)" ->
// "frequencedechantillonnagehz"). Used to match header keys written in any European language.
std::string foldKey(std::string_view utf8);

}  // namespace geste::io
