#pragma once
// What every reader's fuzz target checks of a session it read: one finite value per row in
// every channel, and a valid time base (a finite positive rate and start, or finite times that
// increase). `check(ok, what)` is the target's own (it names the target and aborts).

#include <cmath>
#include <cstddef>

#include "core/model/session.h"

namespace geste::fuzz {

template <typename Check>
void checkSessionShape(const Session& s, Check check) {
  check(s.rows() > 0 && !s.channels.empty(), "rows and channels");
  for (const Channel& c : s.channels) {
    check(c.values.size() == s.rows(), "every channel has one value per row");
    for (double v : c.values) check(std::isfinite(v), "finite values");
  }
  if (s.time.isUniform()) {
    const auto rate = s.time.rateHz();
    check(rate && *rate > 0.0 && std::isfinite(*rate), "a uniform time base has a finite rate");
    check(std::isfinite(s.time.startS()), "a finite start");
  } else {
    const auto& t = s.time.explicitTimesS();
    for (std::size_t i = 0; i < t.size(); ++i) {
      check(std::isfinite(t[i]), "finite times");
      if (i > 0) check(t[i] > t[i - 1], "explicit times increase");
    }
  }
}

}  // namespace geste::fuzz
