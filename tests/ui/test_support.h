#pragma once
// Shared by the workbench's Qt Test suites: in-memory sessions (seeded, so every run is the
// same), loaders to inject into SessionController (instant, failing, slow and cancellable),
// and finders for the dialogs the window opens.

#include <QMessageBox>
#include <QString>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "ui/controllers/session_controller.h"
#include "core/model/session.h"

namespace geste::app::test {

// A medallion session: ax ay az hx hy hz (V) around plausible levels with slow motion and
// noise, and vcc near 5 V; uniform time at rate_hz from start_s.
Session medallionSession(std::size_t rows, double rate_hz, std::uint32_t seed = 42,
                         double start_s = 0.0);
// A session of `channels` channels with names that are not the medallion's ("ch1".."chN").
Session genericSession(std::size_t rows, std::size_t channels, double rate_hz,
                       std::uint32_t seed = 42);

// Returns `session` (with source_path set to the path asked for) at once.
SessionController::Loader fixedLoader(Session session);
// Always fails with `error`.
SessionController::Loader failingLoader(Error error);

// Reports progress in `steps` steps, sleeping step_ms each, honouring cancellation.
// `observed_cancel` (may be null) becomes true when the progress callback answered false.
// `jitter` makes it report a slightly lower fraction now and then (a sloppy reader).
struct SlowLoaderProbe {
  std::atomic<bool> observed_cancel{false};
  std::atomic<int> calls{0};
};
SessionController::Loader slowLoader(Session session, int steps, int step_ms,
                                     std::shared_ptr<SlowLoaderProbe> probe = nullptr,
                                     bool jitter = false);

// Loaders by path: "a.txt" -> session a, anything else -> the Error io "no such file".
SessionController::Loader pathLoader(std::vector<std::pair<std::string, Session>> sessions);

// The visible session-error box, if one is open (null otherwise).
QMessageBox* visibleMessageBox(const QString& object_name);
// Clicks `button` of the window's unsaved-work question (Save / Discard / Cancel) once it
// shows; false if it did not show within the time.
bool answerUnsavedWork(QMessageBox::StandardButton button, int timeout_ms = 20000);
// Closes every visible QMessageBox; returns how many there were.
int closeMessageBoxes();

// This process's own settings file, in a temporary folder removed at exit: ctest runs the test
// functions of one suite as parallel processes, which would otherwise clear and write one
// QSettings file under each other. Call first in initTestCase().
void useOwnSettings();

}  // namespace geste::app::test
