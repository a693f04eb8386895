#include "core/common/number_text.h"

#include <charconv>
#include <cstdio>

namespace geste {

std::string formatSignificant(double value, int significant) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", significant, value);
  return buf;
}

std::string formatShortest(double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

}  // namespace geste
