#include "ui/views/start_page.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace geste::app {

namespace {

struct Sample {
  const char* file;
  const char* title;    // translated in StartPage's context below
  const char* purpose;  // the button's tooltip
};

// docs/workbench.md's three ("The first minute"), the dynamic and the disturbed sessions, then
// the calibration tumble an operator starts from.
constexpr Sample kSamples[] = {
    {"archery-draw.txt", QT_TRANSLATE_NOOP("geste::app::StartPage", "Archery draw"),
     QT_TRANSLATE_NOOP("geste::app::StartPage",
                       "The coach's sample: raise, draw, anchor and release on the drawing wrist")},
    {"static-poses.txt", QT_TRANSLATE_NOOP("geste::app::StartPage", "Static poses"),
     QT_TRANSLATE_NOOP("geste::app::StartPage",
                       "Eight held attitudes: the inclinometer mode of the report")},
    {"guided-lift.txt", QT_TRANSLATE_NOOP("geste::app::StartPage", "Guided lift"),
     QT_TRANSLATE_NOOP("geste::app::StartPage",
                       "Five reps of a 40 kg guided bar: velocity, force and power")},
    {"dynamic-z.txt", QT_TRANSLATE_NOOP("geste::app::StartPage", "Pushes on a table"),
     QT_TRANSLATE_NOOP("geste::app::StartPage",
                       "The dynamic mode: free about z, pushed and stopped — earth-frame "
                       "acceleration, velocity and position")},
    {"magnetic-disturbance.txt", QT_TRANSLATE_NOOP("geste::app::StartPage", "Metal nearby"),
     QT_TRANSLATE_NOOP("geste::app::StartPage",
                       "Holds with the field disturbed up to 2×: what the disturbance shading "
                       "and the refused calibration look like")},
    {"calibration-tumble.txt", QT_TRANSLATE_NOOP("geste::app::StartPage", "Calibration tumble"),
     QT_TRANSLATE_NOOP("geste::app::StartPage",
                       "A 75 s hand tumble to compute a calibration from")},
};

bool holdsSamples(const QString& dir) {
  return !dir.isEmpty() && QFileInfo::exists(QDir(dir).filePath(QLatin1String(kSamples[0].file)));
}

}  // namespace

QString StartPage::sampleDataDirectory() {
  const QString next_to_build =
      QDir(QCoreApplication::applicationDirPath()).absoluteFilePath(QStringLiteral("../data"));
  if (holdsSamples(next_to_build)) return QDir::cleanPath(next_to_build);
#ifdef GESTE_SOURCE_DATA_DIR
  const QString source = QStringLiteral(GESTE_SOURCE_DATA_DIR);
  if (holdsSamples(source)) return source;
#endif
  return {};
}

StartPage::StartPage(QWidget* parent, const QString& sample_dir)
    : QWidget(parent), open_(new QPushButton(tr("Open a session…"), this)) {
  auto* title = new QLabel(tr("Geste workbench"), this);
  QFont title_font = title->font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.8);
  title->setFont(title_font);
  auto* hint =
      new QLabel(tr("Open a recorded session (NI text .txt, LabVIEW .lvm, CSV or a BROAD .hdf5 "
                    "trial) with File > Open (Ctrl+O), or drop the file anywhere on this window."),
                 this);
  hint->setWordWrap(true);
  hint->setAlignment(Qt::AlignCenter);
  hint->setFixedWidth(480);  // a fixed width gives the wrapped text its full height

  auto* layout = new QVBoxLayout(this);
  layout->addStretch(1);
  layout->addWidget(title, 0, Qt::AlignHCenter);
  layout->addWidget(hint, 0, Qt::AlignHCenter);
  layout->addSpacing(12);
  layout->addWidget(open_, 0, Qt::AlignHCenter);
  connect(open_, &QPushButton::clicked, this, &StartPage::openRequested);

  const QString dir = sample_dir.isEmpty() ? sampleDataDirectory() : sample_dir;
  auto* sample_row = new QHBoxLayout;
  sample_row->addStretch(1);
  for (const Sample& sample : kSamples) {
    const QString path = QDir(dir).filePath(QLatin1String(sample.file));
    if (dir.isEmpty() || !QFileInfo::exists(path)) continue;
    auto* button = new QPushButton(tr(sample.title), this);
    button->setObjectName(QStringLiteral("sample-") + QFileInfo(path).completeBaseName());
    button->setToolTip(tr(sample.purpose));
    connect(button, &QPushButton::clicked, this, [this, path] { emit sampleRequested(path); });
    sample_row->addWidget(button);
    samples_.append(button);
  }
  sample_row->addStretch(1);
  if (!samples_.isEmpty()) {
    auto* samples_label =
        new QLabel(tr("Or try a bundled sample session (simulated, with its calibration):"), this);
    samples_label->setAlignment(Qt::AlignCenter);
    layout->addSpacing(24);
    layout->addWidget(samples_label, 0, Qt::AlignHCenter);
    layout->addLayout(sample_row);
  }
  layout->addStretch(2);
}

}  // namespace geste::app
