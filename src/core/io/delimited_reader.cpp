#include "core/io/delimited_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/io/column_plan.h"
#include "core/io/lvm_reader.h"
#include "core/io/row_streamer.h"
#include "core/io/text_sniffer.h"
#include "core/common/number_text.h"

namespace geste::io {
namespace {

std::string hz(double rate_hz) { return formatShortest(rate_hz) + " Hz"; }

bool sameRate(double a_hz, double b_hz) { return std::abs(a_hz - b_hz) <= 1e-9 * b_hz; }

std::string timeHeaderName(const TextLayout& layout, std::size_t column) {
  if (column < layout.headers.size() && !layout.headers[column].empty()) {
    return "\"" + layout.headers[column] + "\"";
  }
  return "column " + std::to_string(column + 1);
}

// The time base from the time column, with the --rate and header-rate checks of
// docs/cli.md: the file's times win, a disagreeing rate is a warning.
Result<TimeBase> timeFromColumn(RowStreamer& streamer, const TextLayout& layout,
                                const ColumnPlan& plan, const ReadOptions& options,
                                const std::string& path, std::vector<std::string>& warnings) {
  TimeTracker& tracker = streamer.tracker();
  const std::size_t column = *plan.time_column;
  const bool uniform = tracker.uniform();
  const bool rate_fits = options.rate_hz && uniform && tracker.fits(1.0 / *options.rate_hz);
  const bool header_fits =
      layout.header_rate_hz && uniform && tracker.fits(1.0 / *layout.header_rate_hz);
  const double mean_step = tracker.count() >= 2 ? (tracker.last() - tracker.first()) /
                                                      static_cast<double>(tracker.count() - 1)
                                                : 0.0;
  std::vector<double> preferred;
  if (options.rate_hz) preferred.push_back(*options.rate_hz);
  if (layout.header_rate_hz) preferred.push_back(*layout.header_rate_hz);
  const std::optional<std::size_t> irregular_row = tracker.irregularFrom();
  std::optional<TimeBase> base = tracker.finish(preferred);
  if (!base) {
    return Error::at(path, layout.first_data_line, 1,
                     "times that increase in the time column " + timeHeaderName(layout, column),
                     "the same time on every row (use {columns} and {rate_hz} if it is not time)");
  }
  const std::string file_rate =
      base->rateHz() ? hz(*base->rateHz())
                     : (mean_step > 0.0 ? "irregular, about " + hz(1.0 / mean_step) : "irregular");
  if (options.rate_hz && !rate_fits) {
    warnings.push_back("{rate_hz=" + hz(*options.rate_hz) + "} disagrees with the time column " +
                       timeHeaderName(layout, column) + " (" + file_rate +
                       "); the file's times are used");
  }
  if (layout.header_rate_hz && !header_fits) {
    warnings.push_back("the header's \"" + layout.header_rate_key + "\" (" +
                       hz(*layout.header_rate_hz) + ") disagrees with the time column " +
                       timeHeaderName(layout, column) + " (" + file_rate +
                       "); the time column is used");
  }
  if (!base->isUniform() && base->size() >= 2) {
    const std::vector<double>& t = base->explicitTimesS();
    double lo = t[1] - t[0], hi = lo;
    for (std::size_t i = 2; i < t.size(); ++i) {
      lo = std::min(lo, t[i] - t[i - 1]);
      hi = std::max(hi, t[i] - t[i - 1]);
    }
    std::string where;
    if (irregular_row && *irregular_row > 1) {
      where = " from line " + std::to_string(layout.first_data_line + *irregular_row);
    }
    char steps[96];
    std::snprintf(steps, sizeof steps, "steps from %.6g s to %.6g s", lo, hi);
    warnings.push_back("the time column " + timeHeaderName(layout, column) + " is irregular" +
                       where + " (" + steps + "); its times are kept, with no single sample rate");
  }
  return std::move(*base);
}

Result<TimeBase> timeWithoutColumn(std::size_t rows, const TextLayout& layout,
                                   const ReadOptions& options, const std::string& path,
                                   std::vector<std::string>& warnings) {
  if (options.rate_hz) {
    if (layout.header_rate_hz && !sameRate(*layout.header_rate_hz, *options.rate_hz)) {
      warnings.push_back("{rate_hz=" + hz(*options.rate_hz) + "} overrides the header's \"" +
                         layout.header_rate_key + "\" (" + hz(*layout.header_rate_hz) + ")");
    }
    return TimeBase::uniform(*options.rate_hz, 0.0, rows);
  }
  if (layout.header_rate_hz) return TimeBase::uniform(*layout.header_rate_hz, 0.0, rows);
  Error e = Error::usage(
      "no time column and no sample rate in the header: give the sample rate with {rate_hz HZ}");
  e.file = path;
  e.fixed_by = Option::kRateHz;
  return e;
}

}  // namespace

SessionFormat delimitedFormat(const std::string& path, const TextLayout& layout) {
  const bool plain_csv = layout.delimiter == ',' && layout.comment_metadata_only;
  return lowerExtension(path) == ".csv" || plain_csv ? SessionFormat::kCsv
                                                     : SessionFormat::kNiText;
}

Result<Session> readDelimitedText(const std::string& path, const ReadOptions& options,
                                  std::optional<SessionFormat> format,
                                  const DelimitedReadTuning& tuning) {
  auto layout = sniffTextLayout(path, tuning.sniff, tuning.lines);
  if (!layout) return layout.error();
  auto plan = planColumns(*layout, options, path);
  if (!plan) return plan.error();

  RowStreamer streamer(path, *layout, *plan);
  BadRowLog bad_rows;
  if (options.skip_bad_rows) streamer.setBadRowLog(&bad_rows);
  if (Status s = streamer.run(options.progress, tuning.lines,
                              ParallelReadOptions{options.threads, tuning.parallel_min_bytes});
      !s) {
    return s.error();
  }
  if (streamer.rows() == 0 && !bad_rows.empty()) {
    return Error::at(path, bad_rows.firstLine(), 1, "at least one data row that reads",
                     "none: all " + std::to_string(bad_rows.count()) +
                         " were damaged and left out ({skip_bad_rows})");
  }

  Session session;
  session.source_path = path;
  session.format = toString(format ? *format : delimitedFormat(path, *layout));
  session.metadata = layout->metadata;
  session.warnings = plan->warnings;
  auto time = plan->time_column
                  ? timeFromColumn(streamer, *layout, *plan, options, path, session.warnings)
                  : timeWithoutColumn(streamer.rows(), *layout, options, path, session.warnings);
  if (!time) return time.error();
  session.time = std::move(*time);
  session.time_column = plan->time_column.has_value();
  if (streamer.firstDateTime() && plan->time_column == 0u) {
    session.metadata.emplace_back("start_datetime", formatDateTime(*streamer.firstDateTime()));
  }
  session.channels = std::move(plan->channels);
  session.warnings.insert(session.warnings.end(), streamer.warnings().begin(),
                          streamer.warnings().end());
  session.skipped_rows = bad_rows.count();
  bad_rows.appendWarnings(session.warnings, session.time_column);
  return session;
}

}  // namespace geste::io
