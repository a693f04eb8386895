#pragma once
// The pieces every options struct's isValid(std::string* why) is written with.

#include <cmath>
#include <string>
#include <utility>

namespace geste {

// Says why in *why (when asked) and returns false: `return fail(why, "the order must be ...");`.
inline bool fail(std::string* why, std::string text) {
  if (why != nullptr) *why = std::move(text);
  return false;
}

inline bool isPositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }
inline bool isNonNegativeFinite(double x) { return std::isfinite(x) && x >= 0.0; }
inline bool isFraction(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }

}  // namespace geste
