#pragma once
// What the window shows before a session is open: how to open one, and the bundled sample
// sessions (data/, docs/workbench.md "The first minute": "Archery draw", "Static poses", "Guided lift") one click away, so a
// new user sees curves before they have a file of their own.

#include <QString>
#include <QStringList>
#include <QWidget>

class QPushButton;

namespace geste::app {

class StartPage : public QWidget {
  Q_OBJECT

 public:
  // `sample_dir` is where the sample sessions are looked for; empty = sampleDataDirectory().
  explicit StartPage(QWidget* parent = nullptr, const QString& sample_dir = {});
  QPushButton* openButton() const { return open_; }
  // One button per sample found, in that order; their objectName is "sample-<file stem>".
  const QList<QPushButton*>& sampleButtons() const { return samples_; }

  // The data/ folder next to the build (build/geste-workbench -> data/), else the source tree's
  // data/ the binary was built from; empty when neither holds the samples.
  static QString sampleDataDirectory();

 signals:
  void openRequested();
  void sampleRequested(const QString& path);

 private:
  QPushButton* open_;
  QList<QPushButton*> samples_;
};

}  // namespace geste::app
