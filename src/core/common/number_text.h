#pragma once
// Numbers in messages: printf's %.*g ("0.005", "1e+06"), or the shortest text that reads back
// as the same double (std::to_chars: what the readers quote from a file and the CSV writes).

#include <string>

namespace geste {

// printf's "%.<significant>g" of `value`.
std::string formatSignificant(double value, int significant);
// The shortest round-trip form ("0.1", "200", "1e-07").
std::string formatShortest(double value);

}  // namespace geste
