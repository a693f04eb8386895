#include "core/io/shortest_double.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <dragonbox/dragonbox.h>

namespace geste::io {
namespace {

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

void writePair(char* at, unsigned pair) { std::memcpy(at, kDigitPairs + 2 * pair, 2); }

// x < 10^8 as exactly 8 digits, zero-padded.
void writeEightDigits(char* at, std::uint32_t x) {
  const std::uint32_t high = x / 10000, low = x % 10000;
  writePair(at, high / 100);
  writePair(at + 2, high % 100);
  writePair(at + 4, low / 100);
  writePair(at + 6, low % 100);
}

// Digits in v (0 < v < 10^17).
int digitCount(std::uint64_t v) {
  static constexpr std::uint64_t kPow10[] = {1ull,
                                             10ull,
                                             100ull,
                                             1000ull,
                                             10000ull,
                                             100000ull,
                                             1000000ull,
                                             10000000ull,
                                             100000000ull,
                                             1000000000ull,
                                             10000000000ull,
                                             100000000000ull,
                                             1000000000000ull,
                                             10000000000000ull,
                                             100000000000000ull,
                                             1000000000000000ull,
                                             10000000000000000ull,
                                             100000000000000000ull};
  const int bits = 64 - __builtin_clzll(v);
  const int guess = (bits * 1233) >> 12;  // floor(log10(2^bits)), at most one too small
  return guess + (v >= kPow10[guess] ? 1 : 0);
}

}  // namespace

char* writeShortestDouble(char* out, double value) {
  if (!std::isfinite(value) || value == 0.0 || std::abs(value) >= 0x1p53) {
    return std::to_chars(out, out + kShortestDoubleWriteBytes, value).ptr;
  }
  // value = ±significand · 10^exponent, the significand the fewest digits that read back to
  // value (the nearest to it among those), without trailing zeros: at most 17 digits.
  const auto decimal = jkj::dragonbox::to_decimal(value);
  const std::uint64_t significand = decimal.significand;
  // Its 17 digits, zero-padded, at fixed places: no loop and no branch on the digit count.
  // The copies below read up to 34 bytes from it (digits past the number are scratch): the
  // tail is defined so that nothing reads outside the array or uninitialised bytes.
  char padded[40];
  std::memset(padded + 17, '0', sizeof padded - 17);
  const std::uint64_t high = significand / 100000000;  // < 10^9
  padded[0] = static_cast<char>('0' + high / 100000000);
  writeEightDigits(padded + 1, static_cast<std::uint32_t>(high % 100000000));
  writeEightDigits(padded + 9, static_cast<std::uint32_t>(significand % 100000000));
  const int n = digitCount(significand);
  const char* digits = padded + 17 - n;
  const int e = decimal.exponent;
  const int sci_exponent = e + n - 1;
  const int abs_sci = sci_exponent < 0 ? -sci_exponent : sci_exponent;
  // printf's %e and %f lengths for these digits (%e: at least two exponent digits).
  const int sci_length = n + (n > 1 ? 1 : 0) + 2 + (abs_sci >= 100 ? 3 : 2);
  const int fixed_length = e >= 0 ? n + e : (n + e > 0 ? n + 1 : 2 - e);
  // Written with fixed-size copies (inlined, unlike copies of n bytes), some of which run
  // past the number's end: kShortestDoubleWriteBytes.
  char* p = out;
  *p = '-';  // kept by the step below only for a negative value: no branch on the sign
  p += decimal.is_negative ? 1 : 0;
  if (fixed_length <= sci_length) {
    if (e >= 0) {  // ddd000: n + e <= 16, the value being below 2^53
      std::memcpy(p, digits, 17);
      std::memset(p + n, '0', 16);
      p += n + e;
    } else if (n + e > 0) {  // dd.ddd
      const int whole = n + e;
      std::memcpy(p, digits, 17);
      p[whole] = '.';
      std::memcpy(p + whole + 1, digits + whole, 17);
      p += n + 1;
    } else {  // 0.000ddd: at most 3 zeros, or the scientific form would be shorter
      p[0] = '0';
      p[1] = '.';
      std::memset(p + 2, '0', 4);
      std::memcpy(p + 2 - e - n, digits, 17);
      p += 2 - e;
    }
  } else {  // d.ddde±XX
    p[0] = digits[0];
    p[1] = '.';
    std::memcpy(p + 2, digits + 1, 16);
    p += n > 1 ? n + 1 : 1;
    p[0] = 'e';
    p[1] = sci_exponent < 0 ? '-' : '+';
    if (abs_sci >= 100) {
      p[2] = static_cast<char>('0' + abs_sci / 100);
      writePair(p + 3, static_cast<unsigned>(abs_sci % 100));
      p += 5;
    } else {
      writePair(p + 2, static_cast<unsigned>(abs_sci));
      p += 4;
    }
  }
  return p;
}

}  // namespace geste::io
