#pragma once
// The characters std::to_chars(first, last, value) writes for a double (the shortest form
// that reads back to the same bits, fixed or scientific whichever is shorter, fixed on a tie),
// about three times faster: the digits come from Dragonbox (Debian's libdragonbox-dev, the
// algorithm's reference implementation), only the layout is written here. Why: the CSV writer
// formats millions of numbers and libstdc++'s Ryu-based to_chars was a third of `geste
// attitude` (docs/performance.md). Values whose fixed form would be an integer of 2^53 or
// more (where std::to_chars prints the exact integer, not the shortest digits padded with
// zeros), zero, NaN and infinities go to std::to_chars itself.

namespace geste::io {

// The longest result, "-2.2250738585072014e-308" [chars].
inline constexpr int kMaxShortestDoubleChars = 24;
// The bytes writeShortestDouble may write at `out` [bytes]: it copies whole fixed-size runs
// (inlined moves instead of library calls for n bytes), so the bytes after the returned end,
// up to this many from `out`, are scratch that the next number overwrites.
inline constexpr int kShortestDoubleWriteBytes = 40;

// Writes `value` at `out`, which has room for kShortestDoubleWriteBytes; returns the end of
// the number (at most kMaxShortestDoubleChars from `out`).
char* writeShortestDouble(char* out, double value);

}  // namespace geste::io
