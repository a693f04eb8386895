#include "core/dsp/resample.h"
#include "core/common/number_text.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace geste::dsp {
namespace {

std::string number(double v) { return formatSignificant(v, 9); }

Status checkSeries(const SeriesView& s) {
  const std::size_t n = s.times_s.size();
  if (n < 2) {
    return Error::input(s.name + ": a series needs at least 2 samples to be interpolated, found " +
                        std::to_string(n));
  }
  for (std::size_t c = 0; c < s.channels.size(); ++c) {
    if (s.channels[c].size() != n) {
      return Error::input(s.name + ": channel " + std::to_string(c) + " has " +
                          std::to_string(s.channels[c].size()) + " values for " +
                          std::to_string(n) + " times");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.times_s[i]) || (i > 0 && !(s.times_s[i] > s.times_s[i - 1]))) {
      return Error::input(s.name + ": times must be finite and increase strictly, found " +
                          number(s.times_s[i]) + " s at sample " + std::to_string(i) +
                          (i > 0 ? " after " + number(s.times_s[i - 1]) + " s" : ""));
    }
  }
  if (s.rate_hz && !(std::isfinite(*s.rate_hz) && *s.rate_hz > 0.0)) {
    return Error::input(s.name + ": the rate must be a positive number of Hz, found " +
                        number(*s.rate_hz));
  }
  return {};
}

double rateOf(const SeriesView& s) {
  if (s.rate_hz) return *s.rate_hz;
  return static_cast<double>(s.times_s.size() - 1) / (s.times_s.back() - s.times_s.front());
}

SeriesView viewOf(const Session& session, const std::vector<double>& times, std::string name) {
  SeriesView v;
  v.times_s = times;
  for (const Channel& c : session.channels) v.channels.emplace_back(c.values);
  v.rate_hz = session.time.rateHz();
  v.name = std::move(name);
  return v;
}

Session onCommonBase(const Session& original, const CommonTimeBase& base,
                     std::vector<std::vector<double>>& values) {
  Session s;
  s.source_path = original.source_path;
  s.format = original.format;
  s.time = TimeBase::uniform(base.rate_hz, base.start_s, base.times_s.size());
  s.time_column = true;
  s.metadata = original.metadata;
  s.warnings = original.warnings;
  for (std::size_t c = 0; c < original.channels.size(); ++c) {
    const Channel& from = original.channels[c];
    s.channels.push_back({from.name, from.unit, from.source_name, std::move(values[c])});
  }
  s.warnings.push_back("resampled by linear interpolation to " + number(base.rate_hz) +
                       " Hz on the overlap with the other session, " + number(base.start_s) +
                       " s to " + number(base.times_s.back()) + " s");
  return s;
}

}  // namespace

bool CommonTimeBaseOptions::isValid(std::string* why) const {
  if (rate_hz && !(std::isfinite(*rate_hz) && *rate_hz > 0.0)) {
    if (why != nullptr) *why = "the common rate must be a positive number of Hz, found " +
                               number(*rate_hz);
    return false;
  }
  return true;
}

std::vector<double> interpolateLinear(std::span<const double> x, std::span<const double> xp,
                                      std::span<const double> fp) {
  assert(xp.size() == fp.size() && xp.size() >= 2);
  std::vector<double> out(x.size());
  std::size_t j = 0;  // xp[j] <= x < xp[j + 1]; x increases, so j only moves forward
  const std::size_t last = xp.size() - 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = x[i];
    assert(t >= xp.front() && t <= xp.back());
    while (j + 1 < last && xp[j + 1] <= t) ++j;
    if (t == xp[last]) {
      out[i] = fp[last];
    } else if (t == xp[j]) {
      out[i] = fp[j];
    } else {
      const double slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]);
      out[i] = slope * (t - xp[j]) + fp[j];
    }
  }
  return out;
}

Result<CommonTimeBase> resampleToCommonTimeBase(const SeriesView& a, const SeriesView& b,
                                                const CommonTimeBaseOptions& options) {
  std::string why;
  if (!options.isValid(&why)) return Error::input(why);
  for (const SeriesView* s : {&a, &b}) {
    Status status = checkSeries(*s);
    if (!status.ok()) return status.error();
  }
  const double start_s = std::max(a.times_s.front(), b.times_s.front());
  const double end_s = std::min(a.times_s.back(), b.times_s.back());
  const double rate_hz = options.rate_hz.value_or(std::max(rateOf(a), rateOf(b)));
  const double steps = (end_s - start_s) * rate_hz;
  if (!(steps + 1e-9 >= 1.0)) {
    return Error::input(a.name + " (" + number(a.times_s.front()) + " s to " +
                        number(a.times_s.back()) + " s) and " + b.name + " (" +
                        number(b.times_s.front()) + " s to " + number(b.times_s.back()) +
                        " s) do not overlap by one sample step at " + number(rate_hz) +
                        " Hz: they cannot share a time base (are the clocks aligned?)");
  }
  const double count_d = std::floor(steps + 1e-9) + 1.0;
  if (count_d > static_cast<double>(options.max_samples)) {
    return Error::input("the common time base would have " + number(count_d) +
                        " samples at " + number(rate_hz) + " Hz, more than the limit of " +
                        std::to_string(options.max_samples) + ": choose a lower rate");
  }
  CommonTimeBase base;
  base.rate_hz = rate_hz;
  base.start_s = start_s;
  const auto count = static_cast<std::size_t>(count_d);
  base.times_s.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    // Rounding can put the last point a hair past the end; it is the end then.
    base.times_s[k] = std::min(start_s + static_cast<double>(k) / rate_hz, end_s);
  }
  for (const std::span<const double>& c : a.channels) {
    base.a_values.push_back(interpolateLinear(base.times_s, a.times_s, c));
  }
  for (const std::span<const double>& c : b.channels) {
    base.b_values.push_back(interpolateLinear(base.times_s, b.times_s, c));
  }
  return base;
}

Result<std::pair<Session, Session>> resampleSessions(const Session& a, const Session& b,
                                                     const CommonTimeBaseOptions& options) {
  const std::vector<double> times_a = a.time.materialize();
  const std::vector<double> times_b = b.time.materialize();
  const std::string name_a = a.source_path.empty() ? "the first session" : a.source_path;
  const std::string name_b = b.source_path.empty() ? "the second session" : b.source_path;
  Result<CommonTimeBase> base = resampleToCommonTimeBase(viewOf(a, times_a, name_a),
                                                         viewOf(b, times_b, name_b), options);
  if (!base.ok()) return base.error();
  Session ra = onCommonBase(a, *base, base->a_values);
  Session rb = onCommonBase(b, *base, base->b_values);
  return std::pair<Session, Session>(std::move(ra), std::move(rb));
}

}  // namespace geste::dsp
