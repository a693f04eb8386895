#include "core/io/lvm_time.h"
#include "core/common/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace geste::io::lvm {
namespace {

std::string seconds(double t_s) { return formatSignificant(t_s, 9) + " s"; }

// Why a restarting segment is shifted rather than kept or refused: a multi-segment file is
// several calls of LabVIEW's Write-to-Measurement-File VI into one file, and the user expects
// one recording. With Time_Pref Relative every segment's X0 is 0, so the pause between the
// calls is lost; continuing at the segment's own step keeps the time increasing, which
// filtering, integration and plots need. Rejected: keeping the restart (time going back
// breaks every later step), refusing the file (it is a normal LabVIEW file), and rebuilding
// the pause from the segments' Date/Time stamps (wall-clock text, often the same for every
// segment). A segment whose X0 lies after the previous end is a real pause and is kept.
std::string restartWarning(std::size_t segment, const SegmentSpan& span, double start_s,
                           double shift_s) {
  return "segment " + std::to_string(segment + 1) + " (line " + std::to_string(span.line) +
         ") starts its time again at " + seconds(start_s) + "; shifted by +" + seconds(shift_s) +
         " to follow the previous segment without a pause (the file does not say how long "
         "the pause was)";
}

}  // namespace

double printedQuantum(std::string_view text, char decimal_separator) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  long fraction_digits = 0;
  if (i < text.size() && text[i] == decimal_separator) {
    ++i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
      ++i;
      ++fraction_digits;
    }
  }
  long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
      exponent = std::min(exponent * 10 + (text[i] - '0'), 100000L);
      ++i;
    }
    if (negative) exponent = -exponent;
  }
  const long power = std::clamp(exponent - fraction_digits, -320L, 300L);
  return std::pow(10.0, static_cast<double>(power));
}

std::optional<double> uniformStep(const std::vector<double>& times_s, double tolerance_s,
                                  std::optional<double> preferred_step_s) {
  const std::size_t n = times_s.size();
  if (n < 2) {
    if (preferred_step_s && *preferred_step_s > 0.0) return preferred_step_s;
    return std::nullopt;
  }
  const double t0 = times_s.front();
  const double fit = (times_s.back() - t0) / static_cast<double>(n - 1);
  auto fits = [&](double step) {
    if (!(step > 0.0) || !std::isfinite(step)) return false;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(times_s[i] - (t0 + static_cast<double>(i) * step)) > tolerance_s) return false;
    }
    return true;
  };
  if (preferred_step_s && fits(*preferred_step_s)) return preferred_step_s;
  if (fits(fit)) return fit;
  return std::nullopt;
}

TimeBase impliedTime(const std::vector<SegmentSpan>& spans, const std::vector<SegmentAxis>& axes,
                     std::vector<std::string>& warnings) {
  std::vector<double> starts(spans.size(), 0.0);
  std::size_t total = 0;
  bool uniform = true;
  std::optional<std::size_t> first;  // first segment with rows
  double previous_last_s = 0.0;      // time of the last row so far
  for (std::size_t s = 0; s < spans.size(); ++s) {
    if (spans[s].rows == 0) continue;
    const double dx = axes[s].delta_x_s;
    double start = axes[s].x0_s;
    if (first) {
      const SegmentAxis& a0 = axes[*first];
      if (start <= previous_last_s) {
        const double shifted = previous_last_s + dx;
        warnings.push_back(restartWarning(s, spans[s], start, shifted - start));
        start = shifted;
      }
      const double expected = a0.x0_s + static_cast<double>(total) * a0.delta_x_s;
      if (std::abs(dx - a0.delta_x_s) > 1e-9 * a0.delta_x_s ||
          std::abs(start - expected) > 1e-6 * a0.delta_x_s + 1e-12 * std::abs(expected)) {
        uniform = false;
      }
    } else {
      first = s;
    }
    starts[s] = start;
    total += spans[s].rows;
    previous_last_s = start + static_cast<double>(spans[s].rows - 1) * dx;
  }
  if (!first) return TimeBase();
  if (uniform) {
    return TimeBase::uniform(1.0 / axes[*first].delta_x_s, axes[*first].x0_s, total);
  }
  std::vector<double> times;
  times.reserve(total);
  for (std::size_t s = 0; s < spans.size(); ++s) {
    for (std::size_t i = 0; i < spans[s].rows; ++i) {
      times.push_back(starts[s] + static_cast<double>(i) * axes[s].delta_x_s);
    }
  }
  return TimeBase::explicitTimes(std::move(times));
}

Result<TimeBase> columnTime(std::vector<double> times_s, double tolerance_s,
                            const std::vector<SegmentSpan>& spans, std::optional<double> delta_x_s,
                            std::vector<std::string>& warnings) {
  std::optional<double> last_step;  // the latest step seen, to continue a restarting segment
  bool seen_rows = false;
  for (std::size_t s = 0; s < spans.size(); ++s) {
    const SegmentSpan& span = spans[s];
    if (span.rows == 0) continue;
    double* t = times_s.data() + span.first_row;
    std::optional<double> own_step;
    if (span.rows >= 2) own_step = t[1] - t[0];
    if (seen_rows) {
      const double previous_last = t[-1];
      if (t[0] <= previous_last) {
        std::optional<double> step = own_step ? own_step : last_step ? last_step : delta_x_s;
        if (!step || !(*step > 0.0)) {
          return Error::at("", span.line, 0,
                           "an X value after the previous segment's " + seconds(previous_last) +
                               " (a segment of one row cannot continue the time)",
                           seconds(t[0]));
        }
        const double shift = previous_last + *step - t[0];
        warnings.push_back(restartWarning(s, span, t[0], shift));
        for (std::size_t i = 0; i < span.rows; ++i) t[i] += shift;
      }
    }
    if (own_step) last_step = t[span.rows - 1] - t[span.rows - 2];
    seen_rows = true;
  }
  double largest = 0.0;
  for (double t : times_s) largest = std::max(largest, std::abs(t));
  const double tolerance = tolerance_s + 8.0 * std::numeric_limits<double>::epsilon() * largest;
  const auto step = uniformStep(times_s, tolerance, delta_x_s);
  if (step && std::isfinite(1.0 / *step)) {
    const double start = times_s.empty() ? 0.0 : times_s.front();
    return TimeBase::uniform(1.0 / *step, start, times_s.size());
  }
  return TimeBase::explicitTimes(std::move(times_s));
}

}  // namespace geste::io::lvm
