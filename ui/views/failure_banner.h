#pragma once
// The bar over the plots that says why the plots are not what the user asked for — a run that
// failed, or one that cannot start — in the workbench's words, with the buttons that fix it
// ("Use order 4", "Import…", "Load a calibration…"). It is where the user looks: a failure
// written only at the bottom of the scrolled left panel goes unseen.
//
// It only shows and offers: each fix is an action made by whoever knows how to fix (the
// window), triggered by its button; the banner hides itself when a fix is chosen or the user
// closes it, and is cleared by the next successful run.

#include <QFrame>
#include <QList>
#include <QString>

class QAction;
class QHBoxLayout;
class QLabel;
class QToolButton;

namespace geste::app {

class FailureBanner : public QFrame {
  Q_OBJECT

 public:
  enum class Severity { kError, kNotice };

  explicit FailureBanner(QWidget* parent = nullptr);

  // Shown with `text` and one button per fix (their text, tooltip and trigger are the
  // actions'; the actions stay owned by the caller and must outlive the banner's showing).
  void showMessage(const QString& text, const QList<QAction*>& fixes, Severity severity);
  void clear();

  QString text() const;
  QList<QToolButton*> fixButtons() const { return buttons_; }
  QToolButton* closeButton() const { return close_; }

 private:
  QLabel* icon_;
  QLabel* label_;
  QHBoxLayout* fixes_layout_;
  QToolButton* close_;
  QList<QToolButton*> buttons_;
};

}  // namespace geste::app
