#pragma once
// Help > Keyboard and mouse: every gesture of the plots and every keyboard shortcut of the
// menus, in one table. The shortcuts are read from the window's actions when the page opens,
// so the page never disagrees with the menus.

#include <QDialog>
#include <QList>

class QAction;
class QTableWidget;

namespace geste::app {

class GesturesDialog : public QDialog {
  Q_OBJECT

 public:
  // `actions`: the menus' actions; those with a shortcut are listed after the mouse gestures.
  explicit GesturesDialog(const QList<QAction*>& actions, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }

 private:
  QTableWidget* table_;
};

}  // namespace geste::app
