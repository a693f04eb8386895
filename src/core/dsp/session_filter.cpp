#include "core/dsp/session_filter.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <span>

#include "core/dsp/sos_filter.h"
#include "core/common/number_text.h"

namespace geste::dsp {
namespace {

std::string number(double v) { return formatSignificant(v, 6); }

bool isBand(FilterType type) {
  return type == FilterType::kBandPass || type == FilterType::kBandStop;
}

Error inFile(const Session& session, Error error) {
  if (error.file.empty()) error.file = session.source_path;
  return error;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

bool parsePositive(std::string_view text, double& value) {
  text = trimmed(text);
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(value) && value > 0.0;
}

}  // namespace

ButterworthSpec SessionFilterOptions::spec(double sample_rate_hz) const {
  ButterworthSpec s;
  s.type = type;
  s.order = order;
  s.cutoff_hz = cutoff_hz;
  s.low_hz = low_hz;
  s.high_hz = high_hz;
  s.sample_rate_hz = sample_rate_hz;
  return s;
}

std::string describeFilter(const SessionFilterOptions& options) {
  std::string text = "butterworth " + std::string(toString(options.type)) + " order " +
                     std::to_string(options.order) + ", ";
  text += isBand(options.type) ? number(options.low_hz) + "-" + number(options.high_hz) + " Hz"
                               : number(options.cutoff_hz) + " Hz";
  text += options.zero_phase ? ", zero-phase" : ", causal";
  return text;
}

Result<std::pair<double, double>> parseBandHz(std::string_view text) {
  const std::size_t comma = text.find(',');
  double low = 0.0;
  double high = 0.0;
  if (comma == std::string_view::npos || !parsePositive(text.substr(0, comma), low) ||
      !parsePositive(text.substr(comma + 1), high)) {
    return Error::usage("expected a band LO,HI in Hz (two positive numbers, e.g. 1,20), found \"" +
                        std::string(text) + "\"");
  }
  if (!(low < high)) {
    return Error::usage("expected a band LO,HI with LO below HI, found \"" + std::string(text) +
                        "\"");
  }
  return std::pair<double, double>(low, high);
}

Result<Session> filterSession(const Session& session, const SessionFilterOptions& options) {
  const std::optional<double> rate_hz = session.time.rateHz();
  if (!rate_hz) {
    return inFile(session, Error::input(
        "the session has no constant sample rate (its time column is irregular), which a "
        "Butterworth filter needs: resample it onto a uniform time base first"));
  }
  Result<Sos> sos = designButterworth(options.spec(*rate_hz));
  if (!sos.ok()) return inFile(session, sos.error());

  Session out = session;
  std::vector<Channel*> selected;
  if (options.channels.empty()) {
    for (Channel& c : out.channels) selected.push_back(&c);
  } else {
    for (const std::string& name : options.channels) {
      Channel* c = out.find(name);
      if (c == nullptr) {
        std::string known;
        for (const std::string& n : session.channelNames()) known += (known.empty() ? "" : ", ") + n;
        return inFile(session, Error::input("expected a channel name among " + known +
                                            ", found \"" + name + "\""));
      }
      selected.push_back(c);
    }
  }

  if (options.zero_phase) {
    std::vector<std::span<const double>> in;
    std::vector<std::span<double>> inout;
    for (Channel* c : selected) {
      in.emplace_back(c->values);
      inout.emplace_back(c->values);
    }
    Status status = filtfiltChannels(*sos, in, inout, options.filtfilt, options.progress);
    if (!status.ok()) return inFile(session, status.error());
  } else {
    for (std::size_t k = 0; k < selected.size(); ++k) {
      std::vector<double>& v = selected[k]->values;
      if (v.empty()) continue;
      SosFilter filter(*sos);
      filter.resetToSteadyState(v.front());
      filter.process(v);
      if (!reportProgress(options.progress, static_cast<double>(k + 1) / selected.size())) {
        return Error::cancelled();
      }
    }
  }
  out.metadata.emplace_back("filter", describeFilter(options));
  return out;
}

}  // namespace geste::dsp
