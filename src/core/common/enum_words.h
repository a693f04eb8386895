#pragma once
// An enum's words, as one table: toString() and parse() of an enum whose values are written in
// files, JSON or messages read the same table, so the two cannot disagree.
//
//   constexpr EnumWord<SessionFormat> kWords[] = {{SessionFormat::kNiText, "ni-text"}, ...};
//   std::string_view toString(SessionFormat f) { return wordOf(kWords, f); }
//   std::optional<SessionFormat> parseSessionFormat(std::string_view w) { return valueOf(kWords, w); }

#include <cstddef>
#include <optional>
#include <string_view>

namespace geste {

template <typename E>
struct EnumWord {
  E value;
  std::string_view word;
};

// The word of `value` ("" when the table lacks it, a programming error the tests catch).
template <typename E, std::size_t N>
constexpr std::string_view wordOf(const EnumWord<E> (&table)[N], E value) {
  for (const EnumWord<E>& w : table) {
    if (w.value == value) return w.word;
  }
  return {};
}

// The value written `word` (exactly, case included), or nullopt.
template <typename E, std::size_t N>
constexpr std::optional<E> valueOf(const EnumWord<E> (&table)[N], std::string_view word) {
  for (const EnumWord<E>& w : table) {
    if (w.word == word) return w.value;
  }
  return std::nullopt;
}

}  // namespace geste
