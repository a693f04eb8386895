#pragma once
// A section of the left panel (docs/workbench.md, "The main window"): a header that says the section's state in one line and
// folds the content away when clicked ("Each section says its state in one line when
// collapsed"). The summary shows under the title while the section is folded; open, the
// content itself says it (and the header's tooltip).

#include <QWidget>

class QLabel;
class QToolButton;
class QVBoxLayout;

namespace geste::app {

class PanelSection : public QWidget {
  Q_OBJECT

 public:
  PanelSection(const QString& title, QWidget* content, QWidget* parent = nullptr);

  QWidget* content() const { return content_; }
  QString summary() const;
  void setSummary(const QString& summary);
  bool isExpanded() const;
  void setExpanded(bool expanded);
  QToolButton* headerButton() const { return header_; }

 signals:
  void expandedChanged(bool expanded);

 private:
  QToolButton* header_;
  QLabel* summary_;
  QWidget* content_;
};

}  // namespace geste::app
