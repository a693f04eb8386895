#include "core/model/session.h"

#include <cassert>

#include "core/common/enum_words.h"

namespace geste {

namespace {
constexpr EnumWord<SessionFormat> kFormatWords[] = {{SessionFormat::kNiText, "ni-text"},
                                                    {SessionFormat::kLvm, "lvm"},
                                                    {SessionFormat::kCsv, "csv"},
                                                    {SessionFormat::kSimulated, "simulated"}};
}  // namespace

std::string_view toString(SessionFormat format) { return wordOf(kFormatWords, format); }

std::optional<SessionFormat> parseSessionFormat(std::string_view word) {
  return valueOf(kFormatWords, word);
}

TimeBase TimeBase::uniform(double rate_hz, double start_s, std::size_t count) {
  assert(rate_hz > 0.0);
  TimeBase t;
  t.uniform_ = true;
  t.rate_hz_ = rate_hz;
  t.start_s_ = start_s;
  t.count_ = count;
  return t;
}

TimeBase TimeBase::explicitTimes(std::vector<double> times_s) {
  TimeBase t;
  t.uniform_ = false;
  t.times_s_ = std::move(times_s);
  return t;
}

std::optional<double> TimeBase::rateHz() const {
  if (uniform_ && rate_hz_ > 0.0) return rate_hz_;
  return std::nullopt;
}

double TimeBase::startS() const {
  if (uniform_) return start_s_;
  return times_s_.empty() ? 0.0 : times_s_.front();
}

double TimeBase::at(std::size_t i) const {
  assert(i < size());
  if (uniform_) return start_s_ + static_cast<double>(i) / rate_hz_;
  return times_s_[i];
}

double TimeBase::meanStepS() const {
  if (uniform_) return rate_hz_ > 0.0 ? 1.0 / rate_hz_ : 0.0;
  if (times_s_.size() < 2) return 0.0;
  return (times_s_.back() - times_s_.front()) / static_cast<double>(times_s_.size() - 1);
}

double TimeBase::durationS() const { return meanStepS() * static_cast<double>(size()); }

std::vector<double> TimeBase::materialize() const {
  if (!uniform_) return times_s_;
  std::vector<double> out(count_);
  for (std::size_t i = 0; i < count_; ++i) out[i] = at(i);
  return out;
}

const Channel* Session::find(std::string_view name) const {
  for (const auto& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

Channel* Session::find(std::string_view name) {
  for (auto& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::vector<std::string> Session::channelNames() const {
  std::vector<std::string> names;
  names.reserve(channels.size());
  for (const auto& c : channels) names.push_back(c.name);
  return names;
}

bool Session::hasMedallionChannels() const {
  for (std::size_t k = 0; k < 6; ++k) {
    if (find(kMedallionChannels[k]) == nullptr) return false;
  }
  return true;
}

}  // namespace geste
