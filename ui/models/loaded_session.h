#pragma once
// A session as the workbench holds it once read: the immutable Session, shared by every view,
// one MinMaxPyramid per channel (same order as session->channels), built on the worker
// thread right after reading so no view ever scans 3.6 M samples on the GUI thread, and the
// orientation reference the file brings with it (a BROAD trial's optical truth), if any.

#include <QMetaType>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ui/plot/min_max_pyramid.h"
#include "ui/plot/plot_curves.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::app {

// An orientation measured by other means alongside the IMU (a BROAD trial's optical motion
// capture), one sample per session sample: what the fusion's error table scores against.
struct OrientationReference {
  std::vector<std::array<double, 4>> quat_enu;  // w x y z, sensor → ENU (y magnetic north); NaN: unseen
  std::vector<std::uint8_t> scored;             // 1: a sample the benchmark scores (`movement`)
};

// What reading a file gives: the session and, for a BROAD HDF5 trial, its optical truth.
struct SessionFile {
  Session session;
  std::shared_ptr<const OrientationReference> reference;  // null: the file has none
};

struct LoadedSession final : PlotCurves {
  std::shared_ptr<const Session> session;  // never null
  std::vector<MinMaxPyramid> pyramids;     // pyramids[i] indexes session->channels[i].values
  std::shared_ptr<const OrientationReference> reference;  // null: none (see SessionFile)

  const TimeBase& time() const override { return session->time; }
  std::size_t curveCount() const override { return pyramids.size(); }
  const MinMaxPyramid& pyramid(std::size_t index) const override { return pyramids[index]; }
};

// What the views rely on and a reader bug must not turn into a crash: every channel has one
// value per time, and explicit times do not go backwards (the plots search them).
Status checkPlottable(const Session& session);

// Checks the session (and that `reference`, when given, has one sample per session sample),
// then builds the pyramids (progress 0..1 over the channels; false cancels with
// Error::cancelled()).
Result<std::shared_ptr<const LoadedSession>> prepareForPlotting(
    std::shared_ptr<const Session> session, const ProgressCallback& progress = {},
    std::shared_ptr<const OrientationReference> reference = nullptr);

// True when the session has the gyroscope channels gx gy gz: the 9-axis fusion can run on it.
bool hasGyroscope(const Session& session);
// True when the accelerometer channels carry a physical unit (m/s², g): a digital IMU's
// readings, processed with the generic profile, not the medallion's ratiometric voltages.
bool readsPhysicalUnits(const Session& session);

}  // namespace geste::app

Q_DECLARE_METATYPE(std::shared_ptr<const geste::app::LoadedSession>)
