#include "ui/dialogs/gestures_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QKeySequence>
#include <QTableWidget>
#include <QVBoxLayout>
#include <utility>
#include <vector>

namespace geste::app {

namespace {

// The mouse and the keys of a chart that no menu carries.
std::vector<std::pair<QString, QString>> plotGestures() {
  return {
      {GesturesDialog::tr("Mouse wheel over a chart"),
       GesturesDialog::tr("Zoom the time axis around the pointer (every chart follows)")},
      {GesturesDialog::tr("Shift + mouse wheel"),
       GesturesDialog::tr("Zoom this chart's value axis around the pointer")},
      {GesturesDialog::tr("Left drag on a chart"), GesturesDialog::tr("Zoom into the span drawn")},
      {GesturesDialog::tr("Right or middle drag"), GesturesDialog::tr("Pan the time axis")},
      {GesturesDialog::tr("Horizontal wheel, trackpad swipe"), GesturesDialog::tr("Pan")},
      {GesturesDialog::tr("Click on a chart"), GesturesDialog::tr("Place cursor A there")},
      {GesturesDialog::tr("Ctrl + click"), GesturesDialog::tr("Place cursor B there")},
      {GesturesDialog::tr("Drag a cursor"), GesturesDialog::tr("Move it")},
      {GesturesDialog::tr("Shift + left drag"),
       GesturesDialog::tr("Select a range (its statistics in the Inspector)")},
      {GesturesDialog::tr("Click a legend entry"), GesturesDialog::tr("Hide or show that curve")},
      {GesturesDialog::tr("Left, Right (on a chart)"),
       GesturesDialog::tr("Pan by a tenth of the view")},
      {GesturesDialog::tr("+, − (on a chart)"), GesturesDialog::tr("Zoom in, out")},
      {GesturesDialog::tr("Drag in the overview strip"),
       GesturesDialog::tr("Move the view; a press outside the frame centres it there")},
      {GesturesDialog::tr("Wheel over the overview strip"), GesturesDialog::tr("Zoom")},
      {GesturesDialog::tr("Drop a file on the window"), GesturesDialog::tr("Open it")},
  };
}

}  // namespace

GesturesDialog::GesturesDialog(const QList<QAction*>& actions, QWidget* parent)
    : QDialog(parent), table_(new QTableWidget(this)) {
  setWindowTitle(tr("Keyboard and mouse"));
  setObjectName(QStringLiteral("gesturesDialog"));
  std::vector<std::pair<QString, QString>> rows = plotGestures();
  for (const QAction* action : actions) {
    const QList<QKeySequence> keys = action->shortcuts();
    if (keys.isEmpty()) continue;
    QStringList written;
    for (const QKeySequence& key : keys) written << key.toString(QKeySequence::NativeText);
    rows.emplace_back(written.join(tr(" or ")), action->text().remove(QLatin1Char('&')).remove(
                                                    QStringLiteral("…")));
  }
  table_->setColumnCount(2);
  table_->setHorizontalHeaderLabels({tr("Gesture or key"), tr("What it does")});
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < table_->rowCount(); ++r) {
    table_->setItem(r, 0, new QTableWidgetItem(rows[static_cast<std::size_t>(r)].first));
    table_->setItem(r, 1, new QTableWidgetItem(rows[static_cast<std::size_t>(r)].second));
  }
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_);
  layout->addWidget(buttons);
  resize(640, 560);
}

}  // namespace geste::app
