#include "ui/views/work_panel.h"

#include <QFileInfo>
#include <QLabel>
#include <QScrollBar>
#include <QStyle>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/models/loaded_session.h"
#include "ui/models/session_summary.h"
#include "ui/views/calibration_panel.h"
#include "ui/views/processing_panel.h"
#include "ui/views/processing_panel_section.h"
#include "ui/views/wheel_guard.h"
#include "ui/workbench.h"

namespace geste::app {

namespace {

constexpr int kMinimumWidthPx = 300;

QString sessionDescription(const LoadedSession& loaded) {
  const Session& s = *loaded.session;
  return WorkPanel::tr("%1\n%2").arg(QFileInfo(QString::fromStdString(s.source_path)).fileName(),
                                     sessionSummary(s));
}

}  // namespace

WorkPanel::WorkPanel(Workbench* workbench, QWidget* parent)
    : QScrollArea(parent),
      session_label_(new QLabel(tr("No session: open one (File > Open)."))),
      calibration_panel_(new CalibrationPanel(workbench->calibrations())),
      processing_panel_(new ProcessingPanel(workbench->processingState(), workbench->processing(),
                                            workbench->evaluations())),
      session_section_(new PanelSection(tr("Session"), session_label_)),
      calibration_section_(new PanelSection(tr("Calibration"), calibration_panel_)),
      processing_section_(new PanelSection(tr("Processing"), processing_panel_)) {
  session_label_->setWordWrap(true);
  session_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  session_label_->setContentsMargins(4, 0, 4, 0);
  session_section_->setObjectName(QStringLiteral("sessionSection"));
  calibration_section_->setObjectName(QStringLiteral("calibrationSection"));
  processing_section_->setObjectName(QStringLiteral("processingSection"));
  session_section_->setSummary(tr("None"));
  calibration_section_->setSummary(calibration_panel_->summary());
  processing_section_->setSummary(processing_panel_->summary());

  auto* content = new QWidget;
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(session_section_);
  layout->addWidget(calibration_section_);
  layout->addWidget(processing_section_);
  layout->addStretch(1);
  setWidget(content);
  setWidgetResizable(true);
  setFrameShape(QFrame::NoFrame);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // Never narrower than the widest row's minimum (a button beside a combo, the site's fields):
  // without a horizontal scroll bar a narrower dock clips them at its right edge.
  const int scroll_bar_px = style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  setMinimumWidth(std::max(kMinimumWidthPx, content->minimumSizeHint().width() + scroll_bar_px));
  (new WheelGuard(this))->guardChildrenOf(content);

  connect(calibration_panel_, &CalibrationPanel::summaryChanged, calibration_section_,
          &PanelSection::setSummary);
  connect(processing_panel_, &ProcessingPanel::summaryChanged, processing_section_,
          &PanelSection::setSummary);
}

void WorkPanel::showSession(const LoadedSession& session) {
  session_label_->setText(sessionDescription(session));
  session_section_->setSummary(
      QFileInfo(QString::fromStdString(session.session->source_path)).fileName());
}

}  // namespace geste::app
