#include "acquisition/source.h"

#include <cmath>
#include <set>
#include <string_view>

#include "core/model/session.h"

namespace geste::acq {

std::string_view eventKindName(EventKind kind) {
  switch (kind) {
    case EventKind::kGap: return "gap";
    case EventKind::kOverflow: return "overflow";
    case EventKind::kWarning: return "warning";
    case EventKind::kDeviceLost: return "device-lost";
    case EventKind::kError: return "error";
    case EventKind::kEnd: return "end";
    case EventKind::kStopped: return "stopped";
  }
  return "unknown";
}

AcquisitionConfig AcquisitionConfig::medallion(double rate_hz) {
  AcquisitionConfig config;
  config.rate_hz = rate_hz;
  for (std::string_view name : kMedallionChannels) {
    ChannelConfig channel;
    channel.name = std::string(name);
    channel.range_V = 10.0;
    channel.terminal = TerminalConfig::kRse;
    config.channels.push_back(channel);
  }
  return config;
}

std::vector<std::string> AcquisitionConfig::channelNames() const {
  std::vector<std::string> names;
  names.reserve(channels.size());
  for (const ChannelConfig& c : channels) names.push_back(c.name);
  return names;
}

bool AcquisitionConfig::isValid(std::string* why) const {
  auto fail = [why](std::string message) {
    if (why) *why = std::move(message);
    return false;
  };
  if (channels.empty()) return fail("no channel to acquire");
  if (channels.size() > kMaxChannels) {
    return fail("at most " + std::to_string(kMaxChannels) + " channels, found " +
                std::to_string(channels.size()));
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelConfig& c = channels[i];
    if (c.name.empty()) return fail("channel " + std::to_string(i + 1) + " has no name");
    if (!names.insert(c.name).second) return fail("channel name '" + c.name + "' appears twice");
    if (!std::isfinite(c.range_V) || c.range_V <= 0.0) {
      return fail("channel '" + c.name + "': the range must be a positive number of volts");
    }
  }
  if (!std::isfinite(rate_hz) || rate_hz < 0.0) {
    return fail("the rate must be a positive number of hertz (0 = the source's own)");
  }
  if (!std::isfinite(block_period_s) || block_period_s <= 0.0 || block_period_s > 1.0) {
    return fail("the block period must be in (0, 1] s");
  }
  return true;
}

}  // namespace geste::acq
