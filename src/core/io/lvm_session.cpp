// The second half of the LVM parser: what was read becomes a Session (which columns are
// channels, their names and units, the time base, the warnings about counts and segments).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/io/lvm_parser.h"
#include "core/io/lvm_time.h"
#include "core/model/channel_names.h"
#include "core/common/number_text.h"

namespace geste::io::lvm {
namespace {

std::string number(double v) { return formatSignificant(v, 9); }

std::string nameList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ", ";
    out += names[i];
  }
  return out;
}

}  // namespace

Result<Session> Parser::finish(std::size_t lines_read) {
  if (total_rows_ == 0 && !bad_rows_.empty()) {
    return Error::at(path_, bad_rows_.firstLine(), 1, "at least one data row that reads",
                     "none: all " + std::to_string(bad_rows_.count()) +
                         " were damaged and left out ({skip_bad_rows})");
  }
  const std::size_t eof_line = lines_read + 1;
  if (lines_read == 0) {
    return Error::at(path_, 1, 1, "\"LabVIEW Measurement\" (the first line of an .lvm file)",
                     "an empty file");
  }
  switch (state_) {
    case State::kFileHeader:
      return Error::at(path_, eof_line, 1,
                       std::string("***End_of_Header*** closing the file header"), "end of file");
    case State::kBetween:
      return Error::at(path_, eof_line, 1, "a segment header (Channels, Samples, ...)",
                       "end of file");
    case State::kSegmentHeader:
      return Error::at(path_, eof_line, 1,
                       "***End_of_Header*** closing the segment header of line " +
                           std::to_string(segments_.back().line),
                       "end of file");
    case State::kSpecial:
      return Error::at(
          path_, eof_line, 1,
          "***End_Special*** closing the special block of line " + std::to_string(special_line_),
          "end of file");
    case State::kNames:
    case State::kData:
      break;
  }
  if (total_rows_ == 0) {
    return Error::at(
        path_, eof_line, 1,
        "data rows after the segment header of line " + std::to_string(segments_.back().line),
        "end of file");
  }
  return buildSession(lines_read);
}

Result<Session> Parser::buildSession(std::size_t lines_read) {
  (void)lines_read;
  Session session = std::move(session_);
  session.source_path = path_;
  session.format = toString(SessionFormat::kLvm);

  // Which columns are channels: the value columns, or what --columns names.
  std::vector<std::size_t> kept;
  std::vector<std::string> dropped;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const DataColumn& col = columns_[c];
    const bool channel = options_.columns ? (col.role != "-" && col.role != "time") : !col.is_x;
    if (!channel) continue;
    if (col.has_value) {
      kept.push_back(c);
    } else {
      dropped.push_back(columnName(c));
    }
  }
  if (!dropped.empty()) {
    session.warnings.push_back(std::to_string(dropped.size()) + " empty channel" +
                               (dropped.size() > 1 ? "s" : "") +
                               " dropped (no value in any row): " + nameList(dropped));
  }
  if (kept.empty()) {
    return Error::at(path_, segments_.front().line, 1, "at least one channel with values",
                     "only empty channels");
  }

  std::vector<std::string> names;
  if (options_.columns) {
    for (std::size_t c : kept) names.push_back(columns_[c].role);
  } else {
    std::vector<std::string> headers;
    for (std::size_t c : kept) headers.push_back(columns_[c].header);
    ChannelNaming naming = nameChannels(headers);
    names = std::move(naming.names);
    for (auto& w : naming.warnings) session.warnings.push_back(std::move(w));
  }
  const Segment& first = segments_.front();
  for (std::size_t k = 0; k < kept.size(); ++k) {
    Channel ch;
    ch.name = names[k];
    ch.source_name = columns_[kept[k]].header;
    if (kept[k] < first.units.size()) ch.unit = first.units[kept[k]];
    session.channels.push_back(std::move(ch));
  }

  if (Status s = chooseTime(session, kept); !s) return s.error();
  for (std::size_t k = 0; k < kept.size(); ++k) {
    session.channels[k].values = std::move(columns_[kept[k]].values);
  }

  if (options_.rate_hz && session.time_column) {
    const double file_rate = session.time.rateHz().value_or(
        session.time.meanStepS() > 0.0 ? 1.0 / session.time.meanStepS() : 0.0);
    if (file_rate > 0.0 && std::abs(*options_.rate_hz - file_rate) > 1e-3 * file_rate) {
      session.warnings.push_back("{rate_hz=" + number(*options_.rate_hz) +
                                 " Hz} ignored: the file's time gives " + number(file_rate) + " Hz");
    }
  }
  samplesWarnings(session, kept);
  session.skipped_rows = bad_rows_.count();
  bad_rows_.appendWarnings(session.warnings, time_per_row_);
  return session;
}

Status Parser::chooseTime(Session& session, const std::vector<std::size_t>& kept) {
  std::optional<std::size_t> time_column;
  std::optional<double> preferred_step;  // the header's Delta_X, exact where X is rounded
  // The channel whose X0 and Delta_X stand for all: the first kept value column (an X column
  // renamed into a channel by --columns has no header values of its own).
  std::size_t reference = kept.front();
  for (std::size_t c : kept) {
    if (!columns_[c].is_x) {
      reference = c;
      break;
    }
  }
  auto headerStep = [&](std::size_t c) -> std::optional<double> {
    const auto* v = segments_.front().delta_x.at(c);
    if (v && *v && **v > 0.0) return **v;
    return std::nullopt;
  };

  if (options_.columns) {
    const auto& roles = options_.columns->roles;
    const auto it = std::find(roles.begin(), roles.end(), "time");
    if (it != roles.end()) {
      const auto t = static_cast<std::size_t>(it - roles.begin());
      if (columns_[t].is_x && x_columns_ == XColumns::kNo) {
        return impliedTimeFrom(session, reference, columnName(reference));
      }
      if (!columns_[t].has_value) {
        return Error::at(path_, segments_.front().line, 1,
                         "values in " + columnName(t) + ", which {columns} makes the time",
                         "an empty column");
      }
      time_column = t;
      if (columns_[t].is_x) preferred_step = headerStep(reference);
    }
  } else if (x_columns_ == XColumns::kOne || x_columns_ == XColumns::kMulti) {
    const std::size_t x = x_columns_ == XColumns::kOne ? 0 : reference - 1;
    if (columns_[x].has_value) {
      time_column = x;
      preferred_step = headerStep(reference);
      if (x_columns_ == XColumns::kMulti) {
        std::vector<std::string> differing;
        for (std::size_t k = 1; k < kept.size(); ++k) {
          const DataColumn& other = columns_[kept[k] - 1];
          if (!other.has_value || other.values != columns_[x].values) {
            differing.push_back(columnName(kept[k]));
          }
        }
        if (!differing.empty()) {
          session.warnings.push_back("the X values of " + nameList(differing) +
                                     " differ from those of " + columnName(reference) +
                                     "; every channel is read on the times of " +
                                     columnName(reference));
        }
      }
    } else {
      session.warnings.push_back("the X_Value column of " + columnName(reference) +
                                 " is empty; the time comes from X0 and Delta_X");
    }
  }
  if (!time_column) return impliedTimeFrom(session, reference, columnName(reference));

  std::vector<SegmentSpan> spans;
  for (const Segment& seg : segments_) spans.push_back({seg.first_row, seg.rows, seg.line});
  DataColumn& col = columns_[*time_column];
  auto time =
      columnTime(std::move(col.values), col.quantum_s, spans, preferred_step, session.warnings);
  if (!time) {
    Error e = time.error();
    e.file = path_;
    return e;
  }
  session.time = std::move(*time);
  session.time_column = true;
  time_per_row_ = true;
  return {};
}

Status Parser::impliedTimeFrom(Session& session, std::size_t reference, const std::string& name) {
  std::vector<SegmentSpan> spans;
  std::vector<SegmentAxis> axes;
  for (const Segment& seg : segments_) {
    if (seg.rows == 0) continue;
    const auto* dx = seg.delta_x.at(reference);
    if (!dx || !*dx || !(**dx > 0.0) || !std::isfinite(1.0 / **dx)) {
      if (options_.rate_hz) {
        session.time = TimeBase::uniform(*options_.rate_hz, 0.0, total_rows_);
        session.time_column = false;
        session.warnings.push_back("the file gives no usable Delta_X for " + name +
                                   "; the time comes from {rate_hz}");
        return {};
      }
      if (seg.delta_x.line == 0) {
        return Error::at(path_, seg.line, 1,
                         "a Delta_X line in this segment header (or {rate_hz} to give the rate)",
                         "none");
      }
      const bool present = reference < seg.delta_x.columns.size();
      return Error::at(path_, seg.delta_x.line, present ? seg.delta_x.columns[reference] : 1,
                       "a positive Delta_X for " + name + " (or {rate_hz} to give the rate)",
                       present && !seg.delta_x.texts[reference].empty()
                           ? quoteFound(seg.delta_x.texts[reference])
                           : "nothing");
    }
    const auto* x0 = seg.x0.at(reference);
    spans.push_back({seg.first_row, seg.rows, seg.line});
    axes.push_back({x0 && *x0 ? **x0 : 0.0, **dx});
  }
  // Channels written at another rate cannot share one time base; say which.
  std::vector<std::string> differing;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c == reference || columns_[c].is_x || !columns_[c].has_value) continue;
    if (options_.columns && (columns_[c].role == "-" || columns_[c].role == "time")) continue;
    const auto* dx = segments_.front().delta_x.at(c);
    if (dx && *dx && std::abs(**dx - axes.front().delta_x_s) > 1e-9 * axes.front().delta_x_s) {
      differing.push_back(columnName(c) + " (" + number(**dx) + ")");
    }
  }
  if (!differing.empty()) {
    session.warnings.push_back("Delta_X differs for " + nameList(differing) + " from " + name +
                               " (" + number(axes.front().delta_x_s) +
                               "); every channel is read on the times of " + name);
  }
  session.time = impliedTime(spans, axes, session.warnings);
  session.time_column = true;
  return {};
}

void Parser::samplesWarnings(Session& session, const std::vector<std::size_t>& kept) const {
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const Segment& seg = segments_[s];
    std::map<std::uint64_t, std::vector<std::string>> disagreeing;  // Samples -> channels
    for (std::size_t c : kept) {
      const auto* v = seg.samples.at(c);
      if (v && *v && **v != seg.rows) disagreeing[**v].push_back(columnName(c));
    }
    for (const auto& [samples, channels] : disagreeing) {
      session.warnings.push_back("segment " + std::to_string(s + 1) + " (line " +
                                 std::to_string(seg.samples.line) + "): Samples says " +
                                 std::to_string(samples) + " for " + nameList(channels) + " but " +
                                 std::to_string(seg.rows) + " rows follow; all " +
                                 std::to_string(seg.rows) + " rows kept");
    }
  }
}

}  // namespace geste::io::lvm
