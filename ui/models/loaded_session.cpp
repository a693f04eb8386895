#include "ui/models/loaded_session.h"

#include <string>

#include "core/fusion/imu_from_session.h"

namespace geste::app {

Status checkPlottable(const Session& session) {
  const std::size_t rows = session.time.size();
  for (const Channel& channel : session.channels) {
    if (channel.values.size() != rows) {
      return Error::processing("channel \"" + channel.name + "\" has " +
                               std::to_string(channel.values.size()) + " values for " +
                               std::to_string(rows) + " sample times");
    }
  }
  if (!session.time.isUniform()) {
    const std::vector<double>& t = session.time.explicitTimesS();
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (!(t[i] >= t[i - 1])) {
        return Error::processing("the sample times go backwards at sample " +
                                 std::to_string(i + 1));
      }
    }
  }
  return {};
}

Result<std::shared_ptr<const LoadedSession>> prepareForPlotting(
    std::shared_ptr<const Session> session, const ProgressCallback& progress,
    std::shared_ptr<const OrientationReference> reference) {
  if (Status plottable = checkPlottable(*session); !plottable) return plottable.error();
  if (reference && (reference->quat_enu.size() != session->rows() ||
                    reference->scored.size() != session->rows())) {
    return Error::processing("the orientation reference has " +
                             std::to_string(reference->quat_enu.size()) + " samples for " +
                             std::to_string(session->rows()) + " IMU samples");
  }
  auto loaded = std::make_shared<LoadedSession>();
  loaded->session = session;
  loaded->reference = std::move(reference);
  const std::size_t count = session->channels.size();
  loaded->pyramids.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double begin = static_cast<double>(i) / static_cast<double>(count);
    const double end = static_cast<double>(i + 1) / static_cast<double>(count);
    loaded->pyramids.push_back(
        MinMaxPyramid::build(session->channels[i].values, subProgress(progress, begin, end)));
    if (loaded->pyramids.back().isCancelled()) return Error::cancelled();
  }
  if (!reportProgress(progress, 1.0)) return Error::cancelled();
  return std::shared_ptr<const LoadedSession>(std::move(loaded));
}

bool hasGyroscope(const Session& session) {
  return session.find("gx") != nullptr && session.find("gy") != nullptr &&
         session.find("gz") != nullptr;
}

bool readsPhysicalUnits(const Session& session) {
  const Channel* ax = session.find("ax");
  return ax != nullptr && !ax->unit.empty() && fusion::accelerationScale(ax->unit).ok();
}

}  // namespace geste::app
