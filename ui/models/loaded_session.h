#pragma once
// A session as the workbench holds it once read: the immutable Session, shared by every view,
// and one MinMaxPyramid per channel (same order as session->channels), built on the worker
// thread right after reading so no view ever scans 3.6 M samples on the GUI thread.

#include <QMetaType>
#include <memory>
#include <vector>

#include "ui/plot/min_max_pyramid.h"
#include "ui/plot/plot_curves.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"

namespace geste::app {

struct LoadedSession final : PlotCurves {
  std::shared_ptr<const Session> session;  // never null
  std::vector<MinMaxPyramid> pyramids;     // pyramids[i] indexes session->channels[i].values

  const TimeBase& time() const override { return session->time; }
  std::size_t curveCount() const override { return pyramids.size(); }
  const MinMaxPyramid& pyramid(std::size_t index) const override { return pyramids[index]; }
};

// What the views rely on and a reader bug must not turn into a crash: every channel has one
// value per time, and explicit times do not go backwards (the plots search them).
Status checkPlottable(const Session& session);

// Checks the session, then builds the pyramids (progress 0..1 over the channels; false
// cancels with Error::cancelled()).
Result<std::shared_ptr<const LoadedSession>> prepareForPlotting(
    std::shared_ptr<const Session> session, const ProgressCallback& progress = {});

}  // namespace geste::app

Q_DECLARE_METATYPE(std::shared_ptr<const geste::app::LoadedSession>)
