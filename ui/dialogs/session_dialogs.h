#pragma once
// The dialogs of opening a session. All are window-modal and opened with open(), not exec():
// no nested event loop, so a load finishing behind a dialog cannot re-enter a slot.

#include <QString>
#include <functional>

#include "core/common/error.h"

class QMessageBox;
class QWidget;

namespace geste::app {

class SessionController;

// File > Open: a file dialog whose choice goes to sessions->open().
void showOpenSessionDialog(QWidget* parent, SessionController* sessions);

// The failure of a load: what happened and where (FILE:LINE:COLUMN: expected …, found …, in
// the workbench's words) and what to do about it. With `skip_bad_rows` (a damaged data row,
// Error::fixed_by = Option::kSkipBadRows) the box offers "Skip damaged rows and open", which
// calls it. Returns the box (deleted on close).
QMessageBox* showSessionError(QWidget* parent, const Error& error,
                              std::function<void()> skip_bad_rows = {});

// What the user can do about an error of this kind, in one or two sentences.
QString adviceFor(const Error& error);

// The name filters of the open dialog.
QString sessionFileFilter();

}  // namespace geste::app
